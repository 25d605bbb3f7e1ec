// Netgen's `extrusion (path; profile; d)`: the region of a closed curve2d
// (the profile) swept along a curve3d (the path). As in Netgen 6.2
// (measured, README "CSG language"), at each path point with unit tangent
// t the profile's y axis is d made normal to t and its x axis is t x y.
//
// A path is cut into runs of two kinds; a path of one run is a node with
// the profile's 2D ray test as its point test (csg/revolution.h), a closed
// plane path of several a Sweep node (csg/sweep.h):
// - a straight path (collinear lines, one direction): a Slide node, the
//   profile's prism between the normal planes at the path's two ends, its
//   surfaces planes (profile lines) and elliptic cylinders (profile arcs);
// - arcs of one circle with d normal to its plane: there the frame only
//   turns about the circle's axis, so the sweep is the revolution of the
//   profile about that axis (axial coordinate the profile's y, radius R
//   plus or minus its x); an open path is that revolution cut to the
//   path's sector by the two half planes at its ends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "csg/box.h"
#include "csg/curve2d.h"
#include "csg/curve3d.h"
#include "csg/surface.h"
#include "csg/sweep.h"
#include "csg/sweep3d.h"

namespace mg::csg {

struct ExtrusionPath {
  enum class Kind { Straight, Circle };
  Kind kind = Kind::Straight;
  // Straight: from a along the unit t over length; X, Y the profile's axes.
  Vec3 a = Vec3::Zero(), t = Vec3::UnitZ(), X = Vec3::UnitX(), Y = Vec3::UnitY();
  double length = 0;
  // Circle: centre c, radius R, unit normal n (the path runs
  // counterclockwise about n), the profile's y axis along the unit axis
  // (n or -n, as d), its x at radius R + sigma x (sigma = +-1). Closed, or
  // from the radial direction a0 through angle (radians, below 2 pi).
  Vec3 c = Vec3::Zero(), n = Vec3::UnitZ(), axis = Vec3::UnitZ(), a0 = Vec3::UnitX();
  double R = 0, sigma = 1, angle = 0;
  bool closed = false;
};

// Checks the path (a chain, no kink, d fit for it) and cuts it into runs,
// each of one of the two kinds above (the straight runs' frames and the
// circles' agree where they join, as the joints are smooth); returns what
// is wrong, or "". A path of one run fills runs; a closed path of several
// (lines and arcs, arcs of different circles), or any path with a
// spline of unequal legs (an ellipse arc), in a plane normal to d fills
// sweep instead (csg/sweep.h: a surface per profile segment along the
// whole path, an open path cut by its end planes). A path of arcs that
// leaves every plane normal to d fills twisted instead (csg/sweep3d.h:
// the profile twists along it).
std::string classify_path(const Curve3d& path, const Vec3& d, std::vector<ExtrusionPath>* runs,
                          SweepPath* sweep, TwistPath* twisted);

// The profile as the curve of a revolution about the circle's axis:
// (x, y) -> (y, R + sigma x). Distances are kept, so the splines' weights
// stay as they are. Returns what is wrong (the profile reaching the axis:
// the sweep would cross itself), or "".
std::string profile_about_axis(const Curve2d& profile, const ExtrusionPath& p, Curve2d* out);

// The surface of profile segment s swept along a straight path from o
// with the profile's axes X, Y: f = g(X.y, Y.y), y = x - o, g =
// s.implicit() negated if inside_right (a clockwise profile), so f < 0
// inside next to the segment. A plane for a line, an elliptic cylinder
// (as a general quadric) for a spline.
std::unique_ptr<Surface> make_slide_surface(const Vec3& o, const Vec3& X, const Vec3& Y,
                                            const CurveSegment& s, bool inside_right,
                                            const std::string& what);

}  // namespace mg::csg
