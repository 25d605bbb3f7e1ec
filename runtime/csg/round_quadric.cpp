#include "csg/round_quadric.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mg::csg {

RoundQuadric classify_quadric(const Surface& s) {
  RoundQuadric out;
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
  if (std::abs(ev[1] - a) > tol * a) return out;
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
    default: return "neither a plane, a sphere nor a cylinder";
  }
}

}  // namespace mg::csg
