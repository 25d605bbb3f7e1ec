// Direct checks of the exact number types behind the predicates.
#include "geom/exact_arith.h"

#include <gtest/gtest.h>

#include <cmath>

using mg::pred::BigFloat;
using mg::pred::Expansion;

namespace {

template <class T>
void check_exact_identities() {
  // (1 + 2^-52)^2 = 1 + 2^-51 + 2^-104 exactly.
  T a(1 + 0x1p-52);
  T sq = a * a;
  EXPECT_EQ((sq - T(1 + 0x1p-51)).sign(), 1);
  EXPECT_EQ((sq - T(1 + 0x1p-51) - T(0x1p-104)).sign(), 0);
  EXPECT_EQ((T(1 + 0x1p-51) - sq).sign(), -1);
  // Many components: sum of 2^(-60 k) minus the same terms in another order.
  T s, r;
  for (int k = 0; k < 12; ++k) s = s + T(std::ldexp(1.0, -60 * k));
  for (int k = 11; k >= 0; --k) r = r + T(std::ldexp(1.0, -60 * k));
  EXPECT_EQ((s - r).sign(), 0);
  EXPECT_EQ((s - r + T(std::ldexp(1.0, -700))).sign(), 1);
  EXPECT_EQ(T(0.0).sign(), 0);
  EXPECT_EQ((T(-3.0) * T(5.0) + T(15.0)).sign(), 0);
}

TEST(ExactArith, ExpansionIdentities) { check_exact_identities<Expansion>(); }
TEST(ExactArith, BigFloatIdentities) { check_exact_identities<BigFloat>(); }

TEST(ExactArith, BigFloatExtremeRange) {
  // Products far outside the double range stay exact.
  BigFloat tiny(0x1p-1074), huge(0x1.fffffffffffffp1023);
  EXPECT_EQ((tiny * tiny).sign(), 1);
  EXPECT_EQ((huge * huge - huge * huge).sign(), 0);
  EXPECT_EQ((huge * huge * tiny - huge * (huge * tiny)).sign(), 0);
  EXPECT_EQ((huge + tiny - huge).sign(), 1);
  EXPECT_EQ((huge - (huge + tiny)).sign(), -1);
  EXPECT_EQ((BigFloat(-0x1p-1074) * huge).sign(), -1);
}

}  // namespace
