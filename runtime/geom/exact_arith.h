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
#pragma once

#include <cstdint>
#include <vector>

namespace mg::pred {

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
  // Double nearest-ish to the value (sum of components, largest last); for
  // diagnostics only.
  double estimate() const;
  const std::vector<double>& components() const { return c_; }

 private:
  // Adds b into this expansion in place (grow-expansion).
  void grow(double b);
  std::vector<double> c_;
};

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
