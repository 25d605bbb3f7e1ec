// Planes, spheres, circular cylinders and circular cones recognised from a
// surface's quadric coefficients (Surface::quadric), whatever primitive
// made them (a sphere, an ellipsoid with equal axes, a moved cylinder), and
// tori from Surface::torus: identify closesurfaces maps a sphere onto a
// concentric one, a cylinder onto a coaxial one, a cone onto a coaxial one
// of the same half-angle and a torus onto one of the same core circle along
// S1's normals (csg::Identification::image).
#pragma once

#include "csg/surface.h"

namespace mg::csg {

struct RoundQuadric {
  // Ellipsoid: one that is not a sphere (centre only).
  enum class Kind { Other, Plane, Sphere, Cylinder, Cone, Torus, Ellipsoid };
  Kind kind = Kind::Other;
  // Sphere, Torus, Ellipsoid: the centre; Cylinder: the axis point nearest the origin;
  // Cone: the apex.
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // Cylinder, Cone, Torus: unit direction of the axis (either sign)
  double radius = 0;          // Sphere, Cylinder; Torus: the minor (tube) radius
  double major = 0;           // Torus: the core circle's radius
  double half_angle = 0;      // Cone: radians, in (0, pi/2)
};

RoundQuadric classify_quadric(const Surface& s);

// "a plane", "a sphere", "a cylinder", "a cone", "a torus", "neither ...",
// for messages.
const char* describe_kind(RoundQuadric::Kind k);

}  // namespace mg::csg
