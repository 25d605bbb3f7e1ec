#include "csg/round_quadric.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mg::csg {

RoundQuadric classify_quadric(const Surface& s) {
  RoundQuadric out;
  Surface::TorusShape t;
  if (s.torus(&t)) {
    out.kind = RoundQuadric::Kind::Torus;
    out.centre = t.c;
    out.axis = t.n;
    out.major = t.R;
    out.radius = t.r;
    return out;
  }
  if (!s.is_quadric()) return out;
  // f = x^T A x + b.x + c, scaled to max |coefficient| = 1 (Surface::quadric).
  const std::array<double, 10> q = s.quadric();
  Mat3 A;
  A << q[0], q[3] / 2, q[4] / 2, q[3] / 2, q[1], q[5] / 2, q[4] / 2, q[5] / 2, q[2];
  const Vec3 b(q[6], q[7], q[8]);
  const double c = q[9];
  if (A.cwiseAbs().maxCoeff() == 0) {
    if (b.norm() > 0) out.kind = RoundQuadric::Kind::Plane;
    return out;
  }
  // Relative to the largest coefficient (1): rounding of the primitives'
  // constructions is ~1e-16; anything beyond 1e-10 is another surface.
  const double tol = 1e-10;
  Eigen::SelfAdjointEigenSolver<Mat3> es(A);
  Vec3 ev = es.eigenvalues();  // ascending
  const Mat3 V = es.eigenvectors();
  double sign = 1;
  if (ev[2] <= 0) {  // f's sign: the inside f < 0 of a sphere has A > 0
    sign = -1;
    ev = -ev;
    std::swap(ev[0], ev[2]);
  }
  const double a = ev[2];
  const Vec3 lam = es.eigenvalues();  // of A itself
  // The centre, where grad f = 2 A x + b vanishes: x0 = -A^-1 b / 2 by the
  // eigen decomposition (A invertible).
  auto centre = [&] {
    Vec3 w = V.transpose() * (-b / 2);
    for (int k = 0; k < 3; ++k) w[k] /= lam[k];
    return Vec3(V * w);
  };
  const bool round = std::abs(ev[1] - a) <= tol * a && std::abs(ev[0] - a) <= tol * a;
  if (ev[0] > tol * a && !round) {
    // An ellipsoid (A definite, f < 0 at its centre): the quadric map.
    const Vec3 x0 = centre();
    if (sign * (c - x0.dot(A * x0)) < 0) {
      out.kind = RoundQuadric::Kind::Ellipsoid;
      out.centre = x0;
    }
    return out;
  }
  if (ev[0] < -tol * a) {
    // Indefinite. A circular cone: A = l (I - (1 + k^2) d d^T) up to
    // sign, two equal eigenvalues l and a third -l k^2 of the other sign,
    // and f vanishing at the centre (the apex); else a hyperboloid or an
    // elliptic cone.
    const bool low = std::abs(ev[0] - ev[1]) <= tol * a;  // the pair is ev[0], ev[1]
    if (!low && std::abs(ev[1] - a) > tol * a) return out;
    const double l = low ? ev[0] : a, mu = low ? a : ev[0];
    const Vec3 x0 = centre();
    if (!x0.allFinite()) return out;
    const double quad = x0.dot(A * x0);
    // f (x0) = c - x0^T A x0: zero to rounding at a cone's apex (the
    // coefficients are scaled to max 1; 1e-13 is far below any waist).
    if (std::abs(c - quad) > 1e-10 * std::max(std::abs(c), std::abs(quad)) + 1e-13) return out;
    out.kind = RoundQuadric::Kind::Cone;
    out.centre = x0;
    // The axis: the eigenvector of the odd eigenvalue (sign mu of A).
    for (int k = 0; k < 3; ++k)
      if (std::abs(lam[k] - sign * mu) <= tol * a) out.axis = V.col(k).normalized();
    out.half_angle = std::atan(std::sqrt(-mu / l));
    return out;
  }
  const bool sphere = std::abs(ev[0] - a) <= tol * a;
  const bool cylinder = std::abs(ev[0]) <= tol * a;
  if (!sphere && !cylinder) return out;
  Vec3 d = Vec3::Zero();
  if (cylinder) {
    d = (sign > 0 ? V.col(0) : V.col(2)).normalized();
    // A paraboloid: b along the axis.
    if (std::abs(b.dot(d)) > tol * std::max(1.0, b.norm())) return out;
  }
  // A (x - x0) = -b / 2: x0 = -(b - (b.d) d) / (2 a sign) for A = sign a (I - d d^T) (d = 0: a sphere).
  const Vec3 bb = b - b.dot(d) * d;
  const Vec3 x0 = -bb / (2 * sign * a);
  // f = sign a rho^2 + c - sign a |x0|^2 with rho the distance to x0 (sphere) or the axis.
  const double r2 = x0.squaredNorm() - c / (sign * a);
  if (!(r2 > 0)) return out;
  out.kind = sphere ? RoundQuadric::Kind::Sphere : RoundQuadric::Kind::Cylinder;
  out.centre = x0;
  out.axis = cylinder ? d : Vec3::UnitZ();
  out.radius = std::sqrt(r2);
  return out;
}

const char* describe_kind(RoundQuadric::Kind k) {
  switch (k) {
    case RoundQuadric::Kind::Plane: return "a plane";
    case RoundQuadric::Kind::Sphere: return "a sphere";
    case RoundQuadric::Kind::Cylinder: return "a cylinder";
    case RoundQuadric::Kind::Cone: return "a cone";
    case RoundQuadric::Kind::Torus: return "a torus";
    case RoundQuadric::Kind::Ellipsoid: return "an ellipsoid";
    default: return "neither a plane, a sphere, a cylinder, a cone, a torus nor an ellipsoid";
  }
}

}  // namespace mg::csg
