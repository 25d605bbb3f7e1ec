// Rigid motions x -> Q x + t of the transformations translate, rotate,
// multitranslate and multirotate (applied to a solid's primitives by the
// builder; rotations and translations map every primitive to one of its
// own kind).
#pragma once

#include <array>
#include <cmath>

#include "csg/box.h"

namespace mg::csg {

struct Motion {
  Mat3 q = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  bool identity = true;  // exactly the identity: primitives are left untouched

  Vec3 point(const Vec3& x) const { return q * x + t; }
  Vec3 vector(const Vec3& v) const { return q * v; }

  // This motion after `inner`: x -> this(inner(x)).
  Motion after(const Motion& inner) const {
    if (identity) return inner;
    if (inner.identity) return *this;
    Motion m;
    m.q = q * inner.q;
    m.t = q * inner.t + t;
    m.identity = false;
    return m;
  }

  static Motion translation(const Vec3& v) {
    Motion m;
    m.t = v;
    m.identity = false;
    return m;
  }

  // rotate (c; alpha, beta, gamma; s) as Netgen 6.2 does it (measured: its
  // manual does not define it): x -> c + Rz(-gamma) Rx(-beta) Rz(-alpha)
  // (x - c), angles in radians, Rz(a) and Rx(a) turning counterclockwise
  // by a about the z and x axes.
  static Motion rotation(const Vec3& c, double alpha, double beta, double gamma) {
    auto rz = [](double a) {
      Mat3 r;
      r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
      return r;
    };
    Mat3 rx;
    rx << 1, 0, 0, 0, std::cos(-beta), -std::sin(-beta), 0, std::sin(-beta), std::cos(-beta);
    Motion m;
    m.q = rz(-gamma) * rx * rz(-alpha);
    m.t = c - m.q * c;
    m.identity = false;
    return m;
  }

  // The key of a motion for memoising the copies of a solid.
  std::array<double, 12> key() const {
    return {q(0, 0), q(0, 1), q(0, 2), q(1, 0), q(1, 1), q(1, 2),
            q(2, 0), q(2, 1), q(2, 2), t[0],    t[1],    t[2]};
  }
};

}  // namespace mg::csg
