// Kantorovich's test (Theorem 1, Remark 1) and Newton's method.
#include <gtest/gtest.h>

#include "csg/box.h"
#include "csg/newton.h"

using namespace mg::csg;

namespace {
// F(x) = (x0^2 - 2, x1^2 - 3, x0 x1 + x2): F' is Lipschitz with gamma = 2*sqrt(2)
// at most (Hessians 2 e0 e0^T, 2 e1 e1^T, and the symmetric x0 x1 part).
void eval(const Vec3& x, Vec3* F, Mat3* J) {
  *F = Vec3(x[0] * x[0] - 2, x[1] * x[1] - 3, x[0] * x[1] + x[2]);
  *J << 2 * x[0], 0, 0, 0, 2 * x[1], 0, x[1], x[0], 1;
}
const double kGamma = std::sqrt(4.0 + 4.0 + 2.0);
}  // namespace

TEST(CsgNewton, KantorovichBallContainsTheRoot) {
  const Vec3 root(std::sqrt(2.0), std::sqrt(3.0), -std::sqrt(6.0));
  for (double off : {0.005, 0.01, 0.02, 0.03}) {
    Vec3 x0 = root + Vec3(off, -off, off);
    Vec3 F;
    Mat3 J;
    eval(x0, &F, &J);
    Kantorovich k = kantorovich(F, J, kGamma);
    ASSERT_TRUE(k.ok) << off;
    EXPECT_LT(k.alpha, 0.5);
    EXPECT_LE(k.t_star, k.t_star2);
    EXPECT_LE((root - x0).norm(), k.t_star * (1 + 1e-12)) << off;
    Vec3 r = Vec3::Zero();
    ASSERT_TRUE(newton(System(eval), x0, 1e-14, 50, &r));
    EXPECT_LT((r - root).norm(), 1e-12);
  }
}

TEST(CsgNewton, RejectsFarStartAndSingularJacobian) {
  Vec3 F;
  Mat3 J;
  eval(Vec3(5, 5, 0), &F, &J);
  EXPECT_FALSE(kantorovich(F, J, kGamma).ok);  // alpha >= 1/2
  eval(Vec3(0, 1, 0), &F, &J);                 // dF0/dx0 = 0: singular
  EXPECT_FALSE(kantorovich(F, J, kGamma).ok);
  // An affine system is always accepted and solved in one step.
  Mat3 A;
  A << 1, 2, 0, 0, 1, 0, 1, 0, 3;
  Kantorovich k = kantorovich(Vec3(1, 2, 3), A, 0.0);
  EXPECT_TRUE(k.ok);
  EXPECT_TRUE(std::isinf(k.t_star2));
}
