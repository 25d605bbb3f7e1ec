// Axis-parallel box, the cell of all bisection algorithms (sections 3.1, 3.2).
#pragma once

#include <Eigen/Dense>
#include <cassert>

namespace mg::csg {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  Box() = default;
  Box(const Vec3& l, const Vec3& h) : lo(l), hi(h) { assert((lo.array() <= hi.array()).all()); }
  static Box around(const Vec3& c, double r) { return {c - Vec3::Constant(r), c + Vec3::Constant(r)}; }

  Vec3 center() const { return 0.5 * (lo + hi); }
  // Radius of the circumscribed ball (half the diameter).
  double radius() const { return 0.5 * (hi - lo).norm(); }
  double diameter() const { return (hi - lo).norm(); }
  bool contains(const Vec3& p, double tol = 0) const {
    return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
  }
  // Child i (0..7) of the octree subdivision: bit k of i picks the upper half in axis k.
  Box child(int i) const {
    assert(i >= 0 && i < 8);
    Vec3 c = center(), l, h;
    for (int k = 0; k < 3; ++k) {
      bool up = (i >> k) & 1;
      l[k] = up ? c[k] : lo[k];
      h[k] = up ? hi[k] : c[k];
    }
    return {l, h};
  }
  // Euclidean distance from p to the box (0 inside) and to its farthest corner.
  double min_dist(const Vec3& p) const {
    return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
  }
  double max_dist(const Vec3& p) const {
    return (p - lo).cwiseAbs().cwiseMax((p - hi).cwiseAbs()).norm();
  }
};

}  // namespace mg::csg
