// An `extrusion` along a general space path of lines and circular arcs
// (Netgen's 3-point splines of equal legs) in any planes, G1 at the joints:
// a helix-like path of tilted arcs. The profile twists along it: at a path
// point of unit tangent t Netgen 6.2's frame (csg/extrusion.h) has the
// profile's y axis Y = d made normal to t (d - (d.t) t, normalised) and its
// x axis X = t x Y, and both turn with t.
//
// A point x's profile coordinates are those at its nearest path point P:
// (u, v) = (X.(x - P), Y.(x - P)), |x - P| = rho the distance to the path.
// Along the path the frame (t, X, Y) moves by
//   t' = kX X + kY Y,  X' = -kX t + tau Y,  Y' = -kY t - tau X
// (kX, kY the curvature vector's components, tau = (d.t) kX / |e| the
// frame's twist, e = d - (d.t) t, d unit), so the tube map
// (s, u, v) -> P(s) + u X + v Y has ds = t.dx / m, m = 1 - u kX - v kY,
// and grad u = X + (v tau / m) t, grad v = Y - (u tau / m) t; their
// Hessians follow by differentiating those in (s, u, v) (sweep3d.cpp).
// Where the nearest point is unique (rho below the path's reach, `width`,
// checked by sampling as csg/sweep.h's fit_profile does) the coordinates
// are smooth, C1 across the joints (the curvature jumps there).
//
// Beyond the reach the nearest point jumps between distant parts of the
// path, so each surface g(u, v) = 0 (a profile line's is unbounded in the
// profile's plane) is torn there. The solid is therefore also cut by a
// tube rho < `cut` (between the profile's radius and the reach): that
// surface never meets the solid, but it keeps every box test outside the
// reach a plain "outside".
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "csg/box.h"
#include "csg/curve2d.h"
#include "csg/curve3d.h"
#include "csg/surface.h"

namespace mg::csg {

struct TwistPiece {
  bool line = true;
  // A line from a along the unit t over length.
  Vec3 a = Vec3::Zero(), t = Vec3::UnitX();
  double length = 0;
  // An arc: centre c, radius R, counterclockwise about the unit normal n
  // from the unit radial direction a0 through angle (radians).
  Vec3 c = Vec3::Zero(), n = Vec3::UnitZ(), a0 = Vec3::UnitX();
  double R = 0, angle = 0;
  // The radial direction at half the angle and the cosine of half the
  // angle: a direction q lies within the arc iff q.mid >= cos_half |q|.
  Vec3 mid = Vec3::UnitX();
  double cos_half = 1;
  // Bounds along the piece (zero on a line), as TwistPath's below.
  double kmax = 0, taumax = 0, k1max = 0, tau1max = 0;
};

// Bounds of the frame's rates over some pieces.
struct TwistRates {
  double kmax = 0, taumax = 0, k1max = 0, tau1max = 0;
  // A lower bound of m = 1 - u kX - v kY over the region where known
  // (a box: its centre's m less the box's radius times |grad m|), used
  // where above the worst case 1 - kmax r.
  double mlo = 0;
  double m_at(double r) const { return std::max(1 - kmax * r, mlo); }
};

// The frame at a path point (arc length s from the piece's start) and its
// rates along the path: kX, kY, tau as above, kX1, kY1, tau1 their
// derivatives in s.
struct TwistFrame {
  Vec3 P, t, X, Y;
  double kX = 0, kY = 0, tau = 0, kX1 = 0, kY1 = 0, tau1 = 0;
};

struct TwistPath {
  std::vector<TwistPiece> pieces;
  Vec3 d = Vec3::UnitZ();  // unit
  bool closed = true;
  Vec3 start = Vec3::Zero(), start_t = Vec3::UnitX(), end = Vec3::Zero(), end_t = Vec3::UnitX();
  // The profile's radius (its control points' largest |(x, y)|), the
  // reach below which the nearest point is unique, the cutting tube's
  // radius between them (fit_twisted_profile). An open path's end caps
  // act within the balls of radius cap_ball (between cut and width) about
  // its ends: there the tube lies behind the end planes.
  double ext = 0, width = 0, cut = 0, cap_ball = 0;
  // Bounds over the path (sampled, with margins): |t'|, |tau|, and the
  // rates |kX'|, |kY'|, |tau'|.
  double kmax = 0, taumax = 0, k1max = 0, tau1max = 0;
  // Joints where the curvature jumps (arcs of different circles, a line
  // and an arc): point and unit tangent.
  std::vector<std::pair<Vec3, Vec3>> joints;

  TwistFrame frame_at(int piece, double s) const;
  // The same on an arc from its unit radial direction r there.
  TwistFrame frame_at_radial(int piece, const Vec3& r) const;
  double piece_length(int piece) const;
  // x's nearest path point: its piece and arc length there; clamped says it
  // lies beyond an open path's end (x - P not normal to t).
  struct Foot {
    int piece = 0;
    double s = 0, dist = INFINITY;
    bool clamped = false;
    Vec3 radial = Vec3::UnitX();  // on an arc: the unit radial direction there
  };
  Foot nearest(const Vec3& x) const;
  // u, v, rho of x, and (if du is given) the gradients and (if hu is
  // given) the Hessians of u and v.
  struct Coords {
    double u = 0, v = 0, rho = 0, m = 1;  // m = 1 - u kX - v kY at the foot
    Vec3 du = Vec3::Zero(), dv = Vec3::Zero(), drho = Vec3::Zero();
    Mat3 hu = Mat3::Zero(), hv = Mat3::Zero(), hrho = Mat3::Zero();
  };
  // The surfaces of one path ask for the same points in turn: the last
  // answer per thread is kept (id tells the paths apart).
  Coords coords(const Vec3& x, bool derivatives, bool hessians) const;
  uint64_t id = 0;  // set by make_twisted_path
  Coords compute(const Vec3& x, bool derivatives, bool hessians) const;
  // The Lipschitz constant of (u, v) where rho <= r (below the reach):
  // sqrt(1 + (tau r / m)^2), m = 1 - kmax r.
  double lipschitz(double r) const { return lipschitz(r, rates()); }
  double lipschitz(double r, const TwistRates& k) const;
  // A bound of |Hess u| and |Hess v| where rho <= r.
  double coord_hessian_bound(double r, const TwistRates& k) const;
  // The path's bounds, and those of the pieces that may hold the feet of
  // a box's points (within rho(c) + 2 rad of its centre c: rho is
  // 1-Lipschitz): along lines only no twist, plain planes' Hessians.
  TwistRates rates() const { return {kmax, taumax, k1max, tau1max}; }
  TwistRates rates_near(const Vec3& c, double rho_c, double rad) const;
  double piece_distance(int piece, const Vec3& x) const;
  bool straddles_joint(const Box& b) const;
  Box bounds(double grow) const;  // the path's box grown by grow
};

// Does the path leave every plane normal to d while not being straight
// (then it is a TwistPath's: make_twisted_path)?
bool path_twists(const Curve3d& path, const Vec3& d);

// Builds the path (a chain without kinks: classify_path's check_chain
// first); returns what is wrong or not supported, or "".
std::string make_twisted_path(const Curve3d& path, const Vec3& d, TwistPath* out);

// Sets the profile's radius, the reach, the cutting tube's radius and the
// caps' balls; an open path's tube must lie between its end planes within
// those balls. Returns what is wrong, or "".
std::string fit_twisted_profile(TwistPath* path, const Curve2d& profile);

// The surface g(u, v) = 0 along the path (g < 0 inside).
std::unique_ptr<Surface> make_twist_surface(std::shared_ptr<const TwistPath> path, const Quadratic2& g,
                                            const std::string& what);
// The cutting tube rho < cut.
std::unique_ptr<Surface> make_twist_tube(std::shared_ptr<const TwistPath> path);

}  // namespace mg::csg
