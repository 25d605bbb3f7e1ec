// Exact arithmetic for the predicates' fallback paths (predicates.cpp).
//
// Expansion: a real number as an unevaluated sum of doubles, nonoverlapping
// and sorted by increasing magnitude, zero components removed (Priest /
// Shewchuk expansion arithmetic built on the error-free transforms two-sum
// and two-product). Exact as long as no operation underflows or overflows;
// predicates.cpp guarantees that by scaling its input into a safe exponent
// window first (see the comment there).
//
// BigFloat: sign, arbitrary-length binary magnitude and a binary exponent.
// Exact for any finite doubles (no exponent range limit), slower; used when
// the input spans too many orders of magnitude for expansions.
//
// Both offer +, -, * and sign(): exactly what the determinant formulas need.
//
// det3_sign: the sign of a 3x3 determinant of doubles on fixed-size stack
// expansions (no heap, no scaling), for the predicates' common exact cases.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace mg::pred {

// Growable array of doubles with inline storage: the exact stage builds many
// short-lived expansions, and heap allocation would dominate its cost.
class SmallDoubles {
 public:
  static constexpr std::size_t kInline = 16;
  SmallDoubles() = default;
  SmallDoubles(const SmallDoubles& o) { *this = o; }
  SmallDoubles& operator=(const SmallDoubles& o) {
    if (this != &o) {
      n_ = 0;
      reserve(o.n_);
      for (std::size_t i = 0; i < o.n_; ++i) p_[i] = o.p_[i];
      n_ = o.n_;
    }
    return *this;
  }
  SmallDoubles(SmallDoubles&& o) noexcept { *this = std::move(o); }
  SmallDoubles& operator=(SmallDoubles&& o) noexcept {
    if (this == &o) return *this;
    if (o.heap_) {
      heap_ = std::move(o.heap_);
      p_ = heap_.get();
      cap_ = o.cap_;
      n_ = o.n_;
      o.p_ = o.buf_;
      o.cap_ = kInline;
      o.n_ = 0;
    } else {
      *this = static_cast<const SmallDoubles&>(o);
    }
    return *this;
  }
  void reserve(std::size_t k) {
    if (k <= cap_) return;
    auto h = std::make_unique<double[]>(k);
    for (std::size_t i = 0; i < n_; ++i) h[i] = p_[i];
    heap_ = std::move(h);
    p_ = heap_.get();
    cap_ = k;
  }
  void push_back(double x) {
    if (n_ == cap_) reserve(2 * cap_);
    p_[n_++] = x;
  }
  void shrink_to(std::size_t k) { n_ = k; }  // precondition: k <= size()
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  double& operator[](std::size_t i) { return p_[i]; }
  double operator[](std::size_t i) const { return p_[i]; }
  double back() const { return p_[n_ - 1]; }
  const double* begin() const { return p_; }
  const double* end() const { return p_ + n_; }

 private:
  double buf_[kInline];
  double* p_ = buf_;
  std::size_t n_ = 0, cap_ = kInline;
  std::unique_ptr<double[]> heap_;
};

class Expansion {
 public:
  Expansion() = default;
  explicit Expansion(double x) {
    if (x != 0) c_.push_back(x);
  }
  friend Expansion operator+(const Expansion& a, const Expansion& b);
  friend Expansion operator-(const Expansion& a, const Expansion& b);
  friend Expansion operator*(const Expansion& a, const Expansion& b);
  // Sign of the exact value: the sign of the largest component.
  int sign() const { return c_.empty() ? 0 : (c_.back() > 0 ? 1 : -1); }

 private:
  // Adds b into this expansion in place (grow-expansion).
  void grow(double b);
  SmallDoubles c_;
};

// Sign of the determinant of the 3x3 matrix m (row-major: rows m[0..2],
// m[3..5], m[6..8]), exact as if in real numbers, or 2 (undecided).
// Decides whenever every nonzero entry has magnitude in [2^-240, 2^240)
// (then no operation under- or overflows, see exact_arith.cpp); returns 2 if
// one does not (also for inf or NaN), or if the sign of the final expansion
// cannot be certified (not expected: the expansion algorithms keep it
// nonoverlapping; the check makes the sign rest on exactness alone).
// A row or column with two zeros reduces to one 2x2 minor (~30 flops); else
// the three minors of row 0 are expanded exactly (up to 24 components).
int det3_sign(const double* m);

class BigFloat {
 public:
  BigFloat() = default;
  explicit BigFloat(double x);  // precondition: x finite
  friend BigFloat operator+(const BigFloat& a, const BigFloat& b);
  friend BigFloat operator-(const BigFloat& a, const BigFloat& b);
  friend BigFloat operator*(const BigFloat& a, const BigFloat& b);
  int sign() const { return mag_.empty() ? 0 : (neg_ ? -1 : 1); }

 private:
  void normalize();
  // value = (neg_ ? -1 : 1) * mag_ * 2^exp_, mag_ little-endian 32-bit limbs,
  // no leading (high) zero limbs; empty means zero.
  bool neg_ = false;
  int exp_ = 0;
  std::vector<std::uint32_t> mag_;
};

}  // namespace mg::pred
