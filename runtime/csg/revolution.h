// Netgen's `revolution (p1; p2; curve)`: the solid swept by the region of
// a curve2d turned about the axis from p1 to p2, the curve's x the length
// along the axis from p1, its y the distance from the axis.
//
// Each segment gives one boundary surface, the segment's implicit g (line
// or conic, csg/curve2d.h) composed with (u, r) = (axial, radial)
// coordinates: a plane, cylinder, cone or a surface of revolution of a
// conic. Those zero sets reach beyond their segments, so the solid is not a
// Boolean tree of them: it is one tree node (Node::Kind::Revolution) whose
// point test is the 2D ray test of the closed curve, and whose local model
// in a box lists only the surfaces of the segments that may meet the box's
// image in the half plane (section 3.1.1), so the surfaces only matter
// where their segments are, and the edges between two segments are the
// circles where both are active.
//
// A straight `extrusion` (csg/extrusion.h) is the same kind of node with
// kind Slide: the curve's region in the plane coordinates (X.y, Y.y), y =
// x - p1, swept along e from p1 over [0, length], closed by two end caps;
// its surfaces are the segments' (planes and elliptic cylinders) and then
// the caps'.
//
// An `extrusion` along a plane path of several pieces (csg/sweep.h) whose
// profile is neither convex nor a polygon (segments joined tangentially, a
// rounded rectangle; arcs bulging inward) is the same kind of node with
// kind Path: the curve's region in the path's coordinates (u, v), defined
// everywhere and 1-Lipschitz, so the same point test and local model hold;
// an open path's end caps are separate half spaces (builder).
#pragma once

#include <memory>
#include <vector>

#include "csg/box.h"
#include "csg/curve2d.h"
#include "csg/surface.h"
#include "csg/tri.h"

namespace mg::csg {

struct SweepPath;

struct Revolution {
  enum class Kind { Turn, Slide, Path };
  Kind kind = Kind::Turn;
  Vec3 p1 = Vec3::Zero(), e = Vec3::UnitX();  // axis (path) origin and unit direction
  Vec3 X = Vec3::UnitY(), Y = Vec3::UnitZ();  // Slide: the curve's x and y axes (unit, normal to e)
  double length = 0;                           // Slide: the path's length along e
  std::shared_ptr<const SweepPath> path;       // Path: the plane path (csg/sweep.h)
  Curve2d curve;
  // Per segment its surface in the Geometry; for a Slide then the caps at
  // length 0 and at length (parts curve.segments.size() and that + 1).
  std::vector<int> surface;
  // Per part: 1 where its surface is a chain's (csg/revolution_chain.h),
  // active in a box only if also its own box test leaves it (sound: its
  // distance bound is below the distance to the chain). A chain's surface
  // is active along all its segments' control polygons, where off the
  // curve the extremal-point system (3) would have roots of f3 alone.
  std::vector<char> box_tested;

  // May part k (a segment, or a Slide's cap) meet the box, r = rect(b)?
  // False only if it certainly does not.
  bool may_meet(size_t k, const Box& b, const Rect2& r) const;

  // (u, r) of x: the length along the axis from p1 and the distance from
  // it (a Slide: the curve's coordinates (X.y, Y.y); a Path: the path's
  // (u, v), SweepPath::local).
  Vec2 to_plane(const Vec3& x) const;
  // A rectangle of the half plane holding the (u, r) of every box point.
  Rect2 rect(const Box& b) const;
  // Yes inside, No outside, Maybe on the curve (the curve closed along the
  // axis when it ends there: that part never meets the ray up from r >= 0)
  // or on a Slide's cap.
  Tri inside(const Vec3& x) const;
  // A box holding the solid (the cylinder of the curve's u and r range; a
  // Slide: the prism of the curve's bounds; a Path: the path's box grown
  // by the curve's reach, SweepPath::bounds).
  Box bounding_box() const;
};

// Checks the curve for a revolution (a chain, closed or with both ends on
// the axis, no point below it, segments meeting the axis at a right angle
// and smooth there); returns what is wrong, or "".
std::string check_revolution_curve(const Curve2d& c);

// The surface of segment s of a revolution about (p1, e): f = g(u, r) with
// g = s.implicit() (negative left of the segment's direction), negated if
// inside_right (a clockwise curve), so that f < 0 inside the solid near the
// segment; planes and cylinders (segments across or along the axis) as the
// quadric primitives.
std::unique_ptr<Surface> make_revolution_surface(const Vec3& p1, const Vec3& e,
                                                 const CurveSegment& s, bool inside_right,
                                                 const std::string& what);

}  // namespace mg::csg
