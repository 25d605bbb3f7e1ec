// An `extrusion` along a plane path of lines, arcs of circles and arcs of
// ellipses (Netgen's 3-point splines with unequal legs: any such conic
// arc) normal to d, closed (a stadium, an ellipse) or open: one surface
// per profile segment along the whole path. A union of a piece per run
// (a Slide per line, a revolution per arc) would have two tangent surfaces
// meeting along each joint (a plane and a cylinder touching, section 3.3)
// and the edges along the path would find no end there.
//
// The path lies in a plane normal to Y = d / |d|, so the frame of Netgen
// 6.2 (csg/extrusion.h: the profile's y axis d made normal to the tangent
// t, its x axis t x y) is Y and X = t x Y at every path point: the profile
// does not twist. Its coordinates at x are those at the nearest path point
// P: (u, v) = (X.(x - P), Y.(x - P)). For a closed path u is the signed
// distance in the plane to the path (X always points to the same side), so
// (u, v) is defined everywhere and 1-Lipschitz in x, and smooth where the
// nearest point is unique (|u| below the path's reach, `width`); across
// the normal planes at the joints it is C1 (second derivatives jump from a
// line's to an arc's). Along a conic arc the nearest point comes from
// Newton's method on the arc's parameter (bracketed by samples), and Hess
// u = kappa / (1 + kappa u) T T^T, kappa the arc's curvature there.
//
// As (u, v) is defined everywhere, the sweep of a region {g < 0} of the
// profile's plane is {x : g(u(x), v(x)) < 0}, and a convex profile (the
// intersection of its segments' insides) gives the solid as the
// intersection of those sweeps: plain primitives, no node of its own.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "csg/box.h"
#include "csg/curve2d.h"
#include "csg/polyhedron.h"
#include "csg/surface.h"

namespace mg::csg {

struct SweepPiece {
  bool line = true;
  // A conic arc (line false, conic true): Netgen's 3-point spline with
  // unequal legs, the rational quadratic Bezier q[0], q[1] (weight w),
  // q[2] in the path's plane (an ellipse arc: w < 1 for any legs). Its
  // nearest point by Newton's method on the parameter, bracketed by
  // samples; kmax bounds |kappa|, kpos and kneg the signed curvature
  // kappa = -X.dT/ds (positive turning away from X) and k1max |dkappa/ds|
  // (sampled, with a margin). A line's length is also set for a conic
  // (its chord): the scale of its tolerances.
  bool conic = false;
  std::array<Vec3, 3> q{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  double w = 1, kmax = 0, kpos = 0, kneg = 0, k1max = 0;
  Vec3 mid = Vec3::Zero();  // the control points' centre and radius about it (a sphere holding the arc)
  double rho = 0;
  // A line from a along the unit tangent t over length (then a + length t).
  Vec3 a = Vec3::Zero(), t = Vec3::UnitX();
  double length = 0;
  // An arc: centre c, radius R, from the unit radial direction a0 through
  // angle (radians) counterclockwise about n = sigma Y; X = sigma times the
  // radial direction (away from the centre for sigma = +1).
  Vec3 c = Vec3::Zero(), a0 = Vec3::UnitX();
  double R = 0, angle = 0, sigma = 1;
};

struct SweepPath {
  std::vector<SweepPiece> pieces;
  Vec3 Y = Vec3::UnitZ();  // unit normal of the path's plane (d)
  double height = 0;       // Y.P for the path's points P
  // The path runs counterclockwise about Y (its arcs' signed angles sum to
  // 2 pi), so X points out of the region it encloses and u < 0 inside.
  bool x_outward = true;
  // An open path ends at the normal planes at its two ends (caps); the
  // whole tube lies behind both (fit_profile checks it).
  bool closed = true;
  Vec3 start = Vec3::Zero(), start_t = Vec3::UnitX(), end = Vec3::Zero(), end_t = Vec3::UnitX();
  // Where |u| < width the nearest path point is unique (checked by
  // sampling, fit_profile): there the coordinates are smooth (C1 across
  // the joints).
  double width = 0;

  // The nearest point is kept per thread for the next call at the same x
  // (id tells the paths apart).
  uint64_t id = next_id();
  static uint64_t next_id();
  // The piece of x's nearest point and, on a conic, its parameter there.
  int nearest(const Vec3& x, double* t) const;
  // (u, v) of x; *piece (if given) the piece of its nearest point.
  Vec2 local(const Vec3& x, int* piece = nullptr) const;
  // u, v and grad u (grad v = Y) at x, and the Hessian of u.
  void frame(const Vec3& x, double* u, double* v, Vec3* du, Mat3* hu) const;
  // The largest curvature 1 / r of the coordinate lines u = const over the
  // box (r its smallest distance from an arc's centre line; 0 for lines
  // only; kappa / (1 + kappa u) along a conic), +inf where the box may
  // reach the centre line (a conic's centre of curvature).
  double curvature_bound(const Box& b) const;
  // A bound of the rate of change of that curvature in space over the box
  // (0 along lines and circles; along a conic |dkappa/ds| / (1 - kmax
  // |u|)^3), +inf where curvature_bound is.
  double curvature_rate_bound(const Box& b) const;
  // The two bounds' shared reach test and denominator (sweep.cpp).
  double conic_den(const SweepPiece& p, const Vec3& c, double rad, double& uc) const;
  // Fills a conic piece's curvature figures and bounding sphere (q, w and
  // the path's Y set).
  static void setup_conic(SweepPiece* p, const Vec3& Y);
  // The joints where the second derivatives jump (a line meeting an arc,
  // arcs of different circles, a conic meeting anything): point and unit tangent there. Set by
  // find_joints.
  std::vector<std::pair<Vec3, Vec3>> joints;
  void find_joints();
  // Does the box reach across the normal plane of such a joint within the
  // tube |u| < width?
  bool straddles_joint(const Box& b) const;
  // A box holding the sweep of the profile rectangle [-umax, umax] x [vlo, vhi].
  Box bounds(double umax, double vlo, double vhi) const;
};

// Checks that the profile fits the path: no point of it (its segments'
// points) as far as an arc's radius towards the arc's centre, and sets the
// path's width to a value above the profile's reach in u at which samples
// offset from the path map back to their own path points (no other part
// of the path nearer); an open path's tube must lie behind both caps
// (sampled: the path must not turn back across them). Returns what is
// wrong, or "".
std::string fit_profile(SweepPath* path, const Curve2d& profile);

// Is the profile the intersection of its segments' insides (convex, each
// arc bulging outward with the whole profile inside its conic's ellipse)?
// Returns what is wrong, or "". Sampled: 16 points per segment.
std::string convex_profile(const Curve2d& profile);

// A profile of lines only, convex or not: its region as a formula over
// the half planes of its lines (g < 0 behind line k), by the polyhedron's
// binary space partition (csg/polyhedron.h) of the profile's prism in
// (x, y, w), its caps' literals then constants. Collinear sides share a
// line.
struct PolygonFormula {
  std::vector<Quadratic2> lines;  // g = n.p + c, |n| = 1, g < 0 behind
  PolyFormula formula;            // over the prism's planes
  // Per plane of the prism: its line, or -1 for a cap (whose "behind" is
  // true on the slab 0 < w < 1, "in front" false).
  std::vector<int> line_of;
  std::string error;
};
PolygonFormula polygon_formula(const Curve2d& profile);

// The surface of profile segment s swept along the path: f = g(u, v) with
// g = s.implicit(), negated if inside_right (a clockwise profile), so f < 0
// inside next to the segment.
std::unique_ptr<Surface> make_sweep_surface(std::shared_ptr<const SweepPath> path,
                                            const CurveSegment& s, bool inside_right,
                                            const std::string& what);
// The same for the region g < 0 of a quadratic g of the profile's plane.
std::unique_ptr<Surface> make_sweep_surface(std::shared_ptr<const SweepPath> path, const Quadratic2& g,
                                            const std::string& what);

}  // namespace mg::csg
