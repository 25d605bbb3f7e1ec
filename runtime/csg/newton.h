// Newton's method with the convergence test of Kantorovich (section 3.1.3,
// Theorem 1 and Remark 1), for small fixed-size systems (3 unknowns for
// crosspoints and extremal points, 4 for degenerated points).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>

namespace mg::csg {

struct Kantorovich {
  bool ok = false;    // F'(x0) regular and alpha < 1/2
  double beta = 0;    // |F'(x0)^-1| (spectral norm)
  double eta = 0;     // |F'(x0)^-1 F(x0)|, the first Newton step
  double gamma = 0;   // Lipschitz constant of F' on D
  double alpha = 0;   // beta * gamma * eta
  double t_star = 0;  // the root lies in B(x0, t_star)
  double t_star2 = 0; // and is the only one in B(x0, t_star2) (Remark 1)
};

// Theorem 1 at x0 with F(x0) = F0, F'(x0) = J0 and Lipschitz constant gamma.
template <int N>
Kantorovich kantorovich(const Eigen::Matrix<double, N, 1>& F0,
                        const Eigen::Matrix<double, N, N>& J0, double gamma) {
  Kantorovich k;
  k.gamma = gamma;
  // A numerically singular Jacobian: the root is not regular.
  double rows = 1;
  for (int i = 0; i < N; ++i) rows *= J0.row(i).norm();
  if (!(std::abs(J0.determinant()) > 1e-14 * rows)) return k;
  Eigen::Matrix<double, N, N> inv = J0.inverse();
  // Spectral norm of the inverse: sqrt of the largest eigenvalue of inv^T inv.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(inv.transpose() * inv,
                                                                 Eigen::EigenvaluesOnly);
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
    // t* = (1 - s) / (beta gamma), written stably as 2 eta / (1 + s).
    k.t_star = 2 * k.eta / (1 + s);
    k.t_star2 = (1 + s) / (k.beta * k.gamma);
  }
  return k;
}

// F(x, &value, &jacobian).
template <int N>
using SystemN = std::function<void(const Eigen::Matrix<double, N, 1>&, Eigen::Matrix<double, N, 1>*,
                                   Eigen::Matrix<double, N, N>*)>;
using System = SystemN<3>;

// Plain Newton iteration from x0 until |step| <= tol (false if that takes
// more than max_iter steps). Meant to run after a successful Kantorovich
// test, which guarantees quadratic convergence: the returned point is then
// far more accurate than tol.
template <int N>
bool newton(const SystemN<N>& F, const Eigen::Matrix<double, N, 1>& x0, double tol, int max_iter,
            Eigen::Matrix<double, N, 1>* root) {
  Eigen::Matrix<double, N, 1> x = x0, f;
  Eigen::Matrix<double, N, N> J;
  for (int it = 0; it < max_iter; ++it) {
    F(x, &f, &J);
    Eigen::Matrix<double, N, 1> step = J.partialPivLu().solve(f);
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
