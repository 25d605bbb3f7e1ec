// Planes, spheres and circular cylinders recognised from a surface's
// quadric coefficients (Surface::quadric), whatever primitive made them
// (a sphere, an ellipsoid with equal axes, a moved cylinder): identify
// closesurfaces maps a sphere onto a concentric one and a cylinder onto a
// coaxial one by the radial projection (csg::Identification::image).
#pragma once

#include "csg/surface.h"

namespace mg::csg {

struct RoundQuadric {
  enum class Kind { Other, Plane, Sphere, Cylinder };
  Kind kind = Kind::Other;
  Vec3 centre = Vec3::Zero();  // Sphere: the centre; Cylinder: the axis point nearest the origin
  Vec3 axis = Vec3::UnitZ();   // Cylinder: unit direction of the axis
  double radius = 0;           // Sphere, Cylinder
};

RoundQuadric classify_quadric(const Surface& s);

// "a plane", "a sphere", "a cylinder", "neither a plane, a sphere nor a
// cylinder", for messages.
const char* describe_kind(RoundQuadric::Kind k);

}  // namespace mg::csg
