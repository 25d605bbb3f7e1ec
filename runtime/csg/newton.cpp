#include "csg/newton.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace mg::csg {

Kantorovich kantorovich(const Vec3& F0, const Mat3& J0, double gamma) {
  Kantorovich k;
  k.gamma = gamma;
  // A numerically singular Jacobian: the crosspoint is not regular.
  double rows = J0.row(0).norm() * J0.row(1).norm() * J0.row(2).norm();
  if (!(std::abs(J0.determinant()) > 1e-14 * rows)) return k;
  Mat3 inv = J0.inverse();
  // Spectral norm of the inverse: sqrt of the largest eigenvalue of inv^T inv.
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inv.transpose() * inv, Eigen::EigenvaluesOnly);
  k.beta = std::sqrt(eig.eigenvalues().maxCoeff());
  k.eta = (inv * F0).norm();
  k.alpha = k.beta * k.gamma * k.eta;
  if (!(k.alpha < 0.5)) return k;
  k.ok = true;
  if (gamma == 0) {
    // F is affine: one step lands on the only root.
    k.t_star = k.eta;
    k.t_star2 = std::numeric_limits<double>::infinity();
  } else {
    double s = std::sqrt(1 - 2 * k.alpha);
    double bg = k.beta * k.gamma;
    // (1 - s) / bg written stably as 2 eta / (1 + s).
    k.t_star = 2 * k.eta / (1 + s);
    k.t_star2 = (1 + s) / bg;
  }
  return k;
}

bool newton(const System& F, const Vec3& x0, double tol, int max_iter, Vec3* root) {
  Vec3 x = x0;
  for (int it = 0; it < max_iter; ++it) {
    Vec3 f;
    Mat3 J;
    F(x, &f, &J);
    Vec3 step = J.partialPivLu().solve(f);
    if (!step.allFinite()) return false;
    x -= step;
    if (step.norm() <= tol) {
      *root = x;
      return true;
    }
  }
  return false;
}

}  // namespace mg::csg
