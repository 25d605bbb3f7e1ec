// Newton's method for 3x3 systems with the convergence test of Kantorovich
// (section 3.1.3, Theorem 1 and Remark 1).
#pragma once

#include <functional>

#include "csg/box.h"

namespace mg::csg {

struct Kantorovich {
  bool ok = false;        // alpha < 1/2 and F'(x0) regular
  double beta = 0;        // |F'(x0)^-1| (spectral norm)
  double eta = 0;         // |F'(x0)^-1 F(x0)|, the first Newton step
  double gamma = 0;       // Lipschitz constant of F' on D
  double alpha = 0;       // beta * gamma * eta
  double t_star = 0;      // the root lies in B(x0, t_star)
  double t_star2 = 0;     // and is the only one in B(x0, t_star2) (Remark 1)
};

// Theorem 1 at x0 with F(x0) = F0, F'(x0) = J0 and Lipschitz constant gamma.
Kantorovich kantorovich(const Vec3& F0, const Mat3& J0, double gamma);

// F(x, &value, &jacobian).
using System = std::function<void(const Vec3&, Vec3*, Mat3*)>;

// Plain Newton iteration from x0; returns false if it does not converge to
// |step| <= tol within max_iter steps. Meant to run after a successful
// Kantorovich test, which guarantees convergence.
bool newton(const System& F, const Vec3& x0, double tol, int max_iter, Vec3* root);

}  // namespace mg::csg
