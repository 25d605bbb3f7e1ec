// Independent exact reference for the predicate tests: a tiny signed big
// integer (base 2^16 limbs held in int64, carries resolved lazily) and the
// determinants evaluated by the Leibniz formula on integers obtained by
// scaling all coordinates by one common power of two. Deliberately shares no
// code and no formula layout with runtime/geom.
#pragma once

#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace mgtest {

class BigInt {
 public:
  BigInt() = default;
  explicit BigInt(std::int64_t v) {
    l_.push_back(v);
    norm();
  }
  // m * 2^k, k >= 0.
  static BigInt shifted(std::int64_t m, int k) {
    BigInt p;
    p.l_.assign(static_cast<std::size_t>(k / 16), 0);
    p.l_.push_back(std::int64_t{1} << (k % 16));
    return BigInt(m) * p;
  }
  friend BigInt operator+(BigInt a, const BigInt& b) {
    // Limbs are plain signed digits, so zero-extension keeps the value.
    if (a.l_.size() < b.l_.size()) a.l_.resize(b.l_.size(), 0);
    for (std::size_t i = 0; i < b.l_.size(); ++i) a.l_[i] += b.l_[i];
    a.norm();
    return a;
  }
  friend BigInt operator-(const BigInt& a, const BigInt& b) { return a + b * BigInt(-1); }
  friend BigInt operator*(const BigInt& a, const BigInt& b) {
    BigInt r;
    r.l_.assign(a.l_.size() + b.l_.size() + 1, 0);
    for (std::size_t i = 0; i < a.l_.size(); ++i)
      for (std::size_t j = 0; j < b.l_.size(); ++j) r.l_[i + j] += a.l_[i] * b.l_[j];
    r.norm();
    return r;
  }
  int sign() const {
    if (!l_.empty() && l_.back() < 0) return -1;
    for (auto v : l_)
      if (v != 0) return 1;
    return 0;
  }

 private:
  // Two's-complement-like: limbs in [0, 2^16) except a final -1 for negatives.
  void norm() {
    // Value = sum l_i 2^(16 i); the last limb may carry any signed value.
    std::int64_t carry = 0;
    for (auto& v : l_) {
      std::int64_t x = v + carry;
      v = x & 0xFFFF;
      carry = x >> 16;  // floor division (arithmetic shift)
    }
    while (carry != 0 && carry != -1) {
      l_.push_back(carry & 0xFFFF);
      carry >>= 16;
    }
    if (carry == -1) l_.push_back(-1);
    while (l_.size() > 1 && l_.back() == 0) l_.pop_back();
    // Collapse "... 0xFFFF, -1" into "... -1" (same value).
    while (l_.size() > 1 && l_.back() == -1 && l_[l_.size() - 2] == 0xFFFF) {
      l_.pop_back();
      l_.back() = -1;
    }
  }
  std::vector<std::int64_t> l_;
};

// Converts doubles to integers n_i with x_i = n_i * 2^E for a common E.
class Grid {
 public:
  explicit Grid(const std::vector<double>& xs) {
    for (double x : xs) {
      if (x == 0) continue;
      int e;
      std::frexp(x, &e);
      emin_ = std::min(emin_, e - 53);
    }
  }
  BigInt operator()(double x) const {
    if (x == 0) return BigInt(0);
    int e;
    double m = std::frexp(x, &e);
    auto mi = static_cast<std::int64_t>(std::ldexp(m, 53));
    return BigInt::shifted(mi, e - 53 - emin_);
  }

 private:
  int emin_ = 1 << 20;
};

// Determinant of an n x n matrix of BigInts by the Leibniz formula.
inline BigInt leibniz(const std::vector<std::vector<BigInt>>& m) {
  const int n = static_cast<int>(m.size());
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  BigInt sum(0);
  do {
    int inv = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) inv += perm[i] > perm[j];
    BigInt t(inv % 2 ? -1 : 1);
    for (int i = 0; i < n; ++i) t = t * m[i][perm[i]];
    sum = sum + t;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return sum;
}

// Reference signs with the contracts of predicates.h.
inline int ref_orient2d(const double* a, const double* b, const double* c) {
  Grid g({a[0], a[1], b[0], b[1], c[0], c[1]});
  std::vector<std::vector<BigInt>> m;
  for (const double* p : {a, b, c}) m.push_back({g(p[0]), g(p[1]), BigInt(1)});
  return leibniz(m).sign();  // det[[p,1]] = det[b-a, c-a]
}

inline int ref_orient3d(const double* a, const double* b, const double* c, const double* d) {
  Grid g({a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2]});
  std::vector<std::vector<BigInt>> m;
  for (const double* p : {a, b, c, d}) m.push_back({g(p[0]), g(p[1]), g(p[2]), BigInt(1)});
  return -leibniz(m).sign();  // det[[p,1]] = -det[b-a, c-a, d-a]
}

inline int ref_incircle(const double* a, const double* b, const double* c, const double* d) {
  Grid g({a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]});
  std::vector<std::vector<BigInt>> m;
  for (const double* p : {a, b, c}) {
    BigInt x = g(p[0]) - g(d[0]), y = g(p[1]) - g(d[1]);
    m.push_back({x, y, x * x + y * y});
  }
  return leibniz(m).sign();
}

inline int ref_insphere(const double* a, const double* b, const double* c, const double* d,
                        const double* e) {
  std::vector<double> all;
  for (const double* p : {a, b, c, d, e}) all.insert(all.end(), p, p + 3);
  Grid g(all);
  std::vector<std::vector<BigInt>> m;
  for (const double* p : {a, b, c, d}) {
    BigInt x = g(p[0]) - g(e[0]), y = g(p[1]) - g(e[1]), z = g(p[2]) - g(e[2]);
    m.push_back({x, y, z, x * x + y * y + z * z});
  }
  return -leibniz(m).sign();
}

}  // namespace mgtest
