// Exact arithmetic for the predicates (see exact_arith.h). Compiled with the
// same strict floating-point flags as predicates.cpp: the error-free
// transforms below are exact only if every operation is rounded once, to
// nearest, in double precision, exactly in the order written.
#include "geom/exact_arith.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

namespace mg::pred {
namespace {

// x + y == a + b exactly, x = fl(a + b) (Knuth's two-sum; no precondition on
// the magnitudes).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  double bv = x - a;
  double av = x - bv;
  double br = b - bv;
  double ar = a - av;
  y = ar + br;
}

// Dekker's split: a = hi + lo with hi, lo of at most 26 significant bits each
// (2^27 + 1 is the splitter for 53-bit doubles).
inline void split(double a, double& hi, double& lo) {
  double c = 134217729.0 * a;
  double abig = c - a;
  hi = c - abig;
  lo = a - hi;
}

// x + y == a * b exactly, x = fl(a * b) (Dekker / Veltkamp), provided no
// underflow or overflow; predicates.cpp scales inputs so that none occurs.
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  double err1 = x - ahi * bhi;
  double err2 = err1 - alo * bhi;
  double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
}

// ---- fixed-size expansions for det3_sign ----------------------------------
// Window: every nonzero entry x has 2^-240 <= |x| < 2^240, so it is an integer
// multiple of 2^-292 (53-bit significand), every exact product of k entries
// a multiple of 2^(-292 k) >= 2^-876, and every two-sum or two-product of
// such multiples (and their error terms) again one: no value below 2^-876
// other than 0 is ever formed, and none reaches 2^730 (products of three
// entries are below 2^720; the sums add a few bits; Dekker's split
// multiplies by 2^27 + 1). Hence no underflow or overflow, and two_sum and
// two_product are exact throughout (they need nothing else).

// h = e + f for expansions e, f (components by increasing magnitude):
// merge by magnitude, then one two-sum chain, zeros dropped (Shewchuk 1997,
// Fast-Expansion-Sum, with Two-Sum for Fast-Two-Sum so that every step is
// exact without any ordering precondition). Returns the length of h; h must
// have room for ne + nf components and may not alias e or f.
int sum_fixed(const double* e, int ne, const double* f, int nf, double* h) {
  if (ne == 0 || nf == 0) {
    const double* g = ne == 0 ? f : e;
    const int n = ne == 0 ? nf : ne;
    for (int i = 0; i < n; ++i) h[i] = g[i];
    return n;
  }
  int i = 0, j = 0;
  auto next = [&] {  // the remaining component of least magnitude
    if (j == nf || (i < ne && std::fabs(e[i]) <= std::fabs(f[j]))) return e[i++];
    return f[j++];
  };
  double q = next();
  int n = 0;
  for (int t = 1; t < ne + nf; ++t) {
    double err;
    two_sum(q, next(), q, err);
    if (err != 0) h[n++] = err;
  }
  if (q != 0) h[n++] = q;
  return n;
}

// h = e * b (Shewchuk 1997, Scale-Expansion, Two-Sum for Fast-Two-Sum),
// zeros dropped; h has room for 2 ne components.
int scale_fixed(const double* e, int ne, double b, double* h) {
  if (ne == 0 || b == 0) return 0;
  double q, err;
  int n = 0;
  two_product(e[0], b, q, err);
  if (err != 0) h[n++] = err;
  for (int i = 1; i < ne; ++i) {
    double t, tt, s;
    two_product(e[i], b, t, tt);
    two_sum(q, tt, s, err);
    if (err != 0) h[n++] = err;
    two_sum(t, s, q, err);
    if (err != 0) h[n++] = err;
  }
  if (q != 0) h[n++] = q;
  return n;
}

// p*s - q*r as an expansion of up to 4 components: (x1 + y1) - (x2 + y2)
// by two-sum steps (Shewchuk 1997, Two-Two-Diff), zeros dropped.
int minor_fixed(double p, double s, double q, double r, double* h) {
  double x1, y1, x2, y2;
  two_product(p, s, x1, y1);
  two_product(q, r, x2, y2);
  double i, j, k, c0, c1, c2, c3;
  two_sum(y1, -y2, i, c0);
  two_sum(x1, i, j, k);
  two_sum(k, -x2, i, c1);
  two_sum(j, i, c3, c2);
  int n = 0;
  if (c0 != 0) h[n++] = c0;
  if (c1 != 0) h[n++] = c1;
  if (c2 != 0) h[n++] = c2;
  if (c3 != 0) h[n++] = c3;
  return n;
}

// Sign of the exact sum of expansion h (n components by increasing
// magnitude), or 2 if the largest does not provably dominate the rest: the
// rest's absolute values, summed in floating point (no underflow: all are
// multiples of 2^-876), are at most (1 + n u) times the computed sum, so
// |h[n-1]| >= 2 * that sum certifies the sign.
int certified_sign(const double* h, int n) {
  if (n == 0) return 0;
  double rest = 0;
  for (int i = 0; i + 1 < n; ++i) rest += std::fabs(h[i]);
  const double top = h[n - 1];
  if (std::fabs(top) < 2 * rest) return 2;
  return top > 0 ? 1 : -1;
}

inline int sign_of(double x) { return (x > 0) - (x < 0); }

}  // namespace

int det3_sign(const double* m) {
  // On the bits (the float compares cost several times more here): x is 0
  // iff its bits without the sign are 0, and 2^-240 <= |x| < 2^240 iff its
  // biased exponent is in [1023 - 240, 1023 + 239] (inf, NaN: 2047).
  unsigned zero = 0;  // bit i: m[i] == 0
  bool bad = false;
  for (int i = 0; i < 9; ++i) {
    const std::uint64_t b = std::bit_cast<std::uint64_t>(m[i]) << 1;
    zero |= unsigned(b == 0) << i;
    bad |= b != 0 && (b >> 53) - (1023 - 240) > 479;
  }
  if (bad) return 2;
  // A row or column whose only nonzero entry is m[r][c]: the determinant is
  // (-1)^(r+c) m[r][c] times the complementary 2x2 minor p s - q t, whose
  // sign is exact from two products: rounding is monotone, so fl(ps) >
  // fl(qt) implies ps > qt; if fl(ps) == fl(qt) the minor is the difference
  // of the two exact error terms, whose one rounded subtraction keeps its
  // sign.
  for (int l = 0; zero != 0 && l < 6; ++l) {
    const int i0 = l < 3 ? 3 * l : l - 3, step = l < 3 ? 1 : 3;  // row l, column l - 3
    const unsigned z = ((zero >> i0) & 1) | ((zero >> (i0 + step)) & 1) << 1 |
                       ((zero >> (i0 + 2 * step)) & 1) << 2;
    if (z == 7) return 0;
    if (z != 3 && z != 5 && z != 6) continue;
    const int k = z == 6 ? 0 : z == 5 ? 1 : 2;  // the nonzero one's place on the line
    const int r = l < 3 ? l : k, c = l < 3 ? k : l - 3;
    // The other two rows and columns, in increasing order.
    const int r1 = r == 0 ? 1 : 0, r2 = r == 2 ? 1 : 2;
    const int c1 = c == 0 ? 1 : 0, c2 = c == 2 ? 1 : 2;
    double x1, y1, x2, y2;
    two_product(m[3 * r1 + c1], m[3 * r2 + c2], x1, y1);
    two_product(m[3 * r1 + c2], m[3 * r2 + c1], x2, y2);
    const int minor = x1 != x2 ? (x1 > x2 ? 1 : -1) : sign_of(y1 - y2);
    return ((r + c) % 2 ? -1 : 1) * sign_of(m[3 * r + c]) * minor;
  }
  // Laplace along row 0: m00 (m11 m22 - m12 m21) + m01 (m12 m20 - m10 m22)
  // + m02 (m10 m21 - m11 m20).
  double mi[4], t0[8], t1[8], t2[8], s01[16], det[24];
  int n = minor_fixed(m[4], m[8], m[5], m[7], mi);
  const int n0 = scale_fixed(mi, n, m[0], t0);
  n = minor_fixed(m[5], m[6], m[3], m[8], mi);
  const int n1 = scale_fixed(mi, n, m[1], t1);
  n = minor_fixed(m[3], m[7], m[4], m[6], mi);
  const int n2 = scale_fixed(mi, n, m[2], t2);
  const int n01 = sum_fixed(t0, n0, t1, n1, s01);
  return certified_sign(det, sum_fixed(s01, n01, t2, n2, det));
}

// Grow-expansion: adding one double to a nonoverlapping expansion sorted by
// increasing magnitude keeps it nonoverlapping and sorted once zeros are
// dropped (Shewchuk 1997, Theorem 10). In place: writes trail the reads.
void Expansion::grow(double b) {
  if (b == 0) return;
  double q = b;
  std::size_t k = 0;
  for (std::size_t i = 0; i < c_.size(); ++i) {
    double h;
    two_sum(q, c_[i], q, h);
    if (h != 0) c_[k++] = h;
  }
  c_.shrink_to(k);
  if (q != 0) c_.push_back(q);
}

Expansion operator+(const Expansion& a, const Expansion& b) {
  const Expansion& big = a.c_.size() >= b.c_.size() ? a : b;
  const Expansion& small = a.c_.size() >= b.c_.size() ? b : a;
  Expansion r = big;
  r.c_.reserve(a.c_.size() + b.c_.size() + 1);
  for (double x : small.c_) r.grow(x);
  return r;
}

Expansion operator-(const Expansion& a, const Expansion& b) {
  Expansion r = a;
  r.c_.reserve(a.c_.size() + b.c_.size() + 1);
  for (double x : b.c_) r.grow(-x);
  return r;
}

Expansion operator*(const Expansion& a, const Expansion& b) {
  Expansion r;
  if (a.c_.empty() || b.c_.empty()) return r;
  r.c_.reserve(2 * a.c_.size() * b.c_.size() + 1);
  if (a.c_.size() == 1 && b.c_.size() == 1) {
    // |y| <= ulp(x)/2, so (y, x) is already nonoverlapping and sorted.
    double x, y;
    two_product(a.c_[0], b.c_[0], x, y);
    if (y != 0) r.c_.push_back(y);
    r.c_.push_back(x);
    return r;
  }
  for (double ai : a.c_) {
    for (double bj : b.c_) {
      double x, y;
      two_product(ai, bj, x, y);
      r.grow(y);
      r.grow(x);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------
// BigFloat

namespace {

using Limbs = std::vector<std::uint32_t>;

Limbs shift_left(const Limbs& m, int bits) {
  assert(bits >= 0);
  const std::size_t limbs = static_cast<std::size_t>(bits / 32);
  const int rem = bits % 32;
  Limbs r(m.size() + limbs + 1, 0);
  for (std::size_t i = 0; i < m.size(); ++i) {
    std::uint64_t v = static_cast<std::uint64_t>(m[i]) << rem;
    r[i + limbs] |= static_cast<std::uint32_t>(v);
    r[i + limbs + 1] |= static_cast<std::uint32_t>(v >> 32);
  }
  return r;
}

// -1, 0, +1 as a <, ==, > b (magnitudes, possibly with high zero limbs).
int compare(const Limbs& a, const Limbs& b) {
  std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = n; i-- > 0;) {
    std::uint32_t x = i < a.size() ? a[i] : 0;
    std::uint32_t y = i < b.size() ? b[i] : 0;
    if (x != y) return x < y ? -1 : 1;
  }
  return 0;
}

Limbs add_mag(const Limbs& a, const Limbs& b) {
  std::size_t n = std::max(a.size(), b.size());
  Limbs r(n + 1, 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t s = carry;
    if (i < a.size()) s += a[i];
    if (i < b.size()) s += b[i];
    r[i] = static_cast<std::uint32_t>(s);
    carry = s >> 32;
  }
  r[n] = static_cast<std::uint32_t>(carry);
  return r;
}

// a - b for a >= b.
Limbs sub_mag(const Limbs& a, const Limbs& b) {
  Limbs r(a.size(), 0);
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t d = static_cast<std::int64_t>(a[i]) - borrow -
                     (i < b.size() ? static_cast<std::int64_t>(b[i]) : 0);
    borrow = d < 0 ? 1 : 0;
    if (d < 0) d += (std::int64_t{1} << 32);
    r[i] = static_cast<std::uint32_t>(d);
  }
  assert(borrow == 0);
  return r;
}

}  // namespace

BigFloat::BigFloat(double x) {
  assert(std::isfinite(x));
  if (x == 0) return;
  neg_ = x < 0;
  int e = 0;
  double m = std::frexp(std::fabs(x), &e);  // m in [0.5, 1), exact
  auto mant = static_cast<std::uint64_t>(std::ldexp(m, 53));  // exact integer
  exp_ = e - 53;
  mag_ = {static_cast<std::uint32_t>(mant), static_cast<std::uint32_t>(mant >> 32)};
  normalize();
}

void BigFloat::normalize() {
  while (!mag_.empty() && mag_.back() == 0) mag_.pop_back();
  std::size_t low = 0;
  while (low < mag_.size() && mag_[low] == 0) ++low;
  if (low > 0) {
    mag_.erase(mag_.begin(), mag_.begin() + static_cast<std::ptrdiff_t>(low));
    exp_ += 32 * static_cast<int>(low);
  }
  if (mag_.empty()) {
    neg_ = false;
    exp_ = 0;
  }
}

BigFloat operator+(const BigFloat& a, const BigFloat& b) {
  if (a.mag_.empty()) return b;
  if (b.mag_.empty()) return a;
  const int e = std::min(a.exp_, b.exp_);
  Limbs am = shift_left(a.mag_, a.exp_ - e);
  Limbs bm = shift_left(b.mag_, b.exp_ - e);
  BigFloat r;
  r.exp_ = e;
  if (a.neg_ == b.neg_) {
    r.mag_ = add_mag(am, bm);
    r.neg_ = a.neg_;
  } else if (compare(am, bm) >= 0) {
    r.mag_ = sub_mag(am, bm);
    r.neg_ = a.neg_;
  } else {
    r.mag_ = sub_mag(bm, am);
    r.neg_ = b.neg_;
  }
  r.normalize();
  return r;
}

BigFloat operator-(const BigFloat& a, const BigFloat& b) {
  BigFloat nb = b;
  if (!nb.mag_.empty()) nb.neg_ = !nb.neg_;
  return a + nb;
}

BigFloat operator*(const BigFloat& a, const BigFloat& b) {
  BigFloat r;
  if (a.mag_.empty() || b.mag_.empty()) return r;
  r.mag_.assign(a.mag_.size() + b.mag_.size(), 0);
  for (std::size_t i = 0; i < a.mag_.size(); ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.mag_.size(); ++j) {
      std::uint64_t t = static_cast<std::uint64_t>(a.mag_[i]) * b.mag_[j] +
                        r.mag_[i + j] + carry;
      r.mag_[i + j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    r.mag_[i + b.mag_.size()] = static_cast<std::uint32_t>(carry);
  }
  r.exp_ = a.exp_ + b.exp_;
  r.neg_ = a.neg_ != b.neg_;
  r.normalize();
  return r;
}

}  // namespace mg::pred
