// Segments of a revolution's (or straight extrusion's) curve joined
// tangentially (G1) across different conics: a line running into a
// circular arc (a cylinder meeting a torus or a sphere), two arcs of
// different radii (a fillet). A surface per segment would give two
// surfaces touching along the joint's circle, where n1 x n2 vanishes and
// the edge tracing of section 4 has no direction (section 3.3's touching
// surfaces). So each maximal chain of such segments is one surface: the
// signed distance U in the curve's plane to the chain (csg/sweep.h's
// SweepPath in the plane z = 0 of (u, r), the machinery of the plane
// sweeps, whose profile segments are one surface along a path of tangent
// lines and arcs) composed with the node's plane coordinates.
//
// U is C1 across the joints' normal lines (its Hessian jumps from a
// line's to an arc's there) and smooth elsewhere within the chain's reach
// (width). Turned about the axis, f = U(u, |q|) adds the azimuthal
// curvature U_r / r, bounded by 1 / r away from the axis; on the axis
// only pieces even in r keep f smooth (a line across the axis: a plane;
// an arc centred on it: a sphere, U_r / r = 1 / rho), so those are the
// only pieces of a chain that may reach the axis at a right angle. One
// reaching it at an angle (a bullet's ogive nose, a cone's tip) is a tip:
// a singular point, the surface's apex (its tangent cone the piece's
// tangent turned), meshed by the faces' fans as a lone spline's or a
// cone's apex is; next to it U_r / r is unbounded and so are the bounds.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "csg/curve2d.h"
#include "csg/surface.h"

namespace mg::csg {

struct SweepPath;

// Per segment of c the chain it belongs to (0, 1, ...; -1 alone): maximal
// runs of segments meeting tangentially with at least one joint between
// different conics (arcs of one conic, collinear lines already share one
// surface). *err: what such a chain cannot be (a piece reaching the axis
// at a right angle that is not a plane or a sphere there, a tilted cap),
// naming its segments, or "".
std::vector<int> tangent_chains(const Curve2d& c, bool slide, std::string* err);

// The surface of chain `chain` (segments with that id, in curve order,
// wrapping around for a closed curve): f = s U(u, r), s = -1 when the
// curve runs clockwise (inside right), so that f < 0 inside. Turn: (u, r)
// the axial and radial coordinates about (p1, e); Slide: (X.y, Y.y), y =
// x - p1 (a straight extrusion's profile plane).
std::unique_ptr<Surface> make_chain_surface(bool slide, const Vec3& p1, const Vec3& e, const Vec3& X,
                                            const Vec3& Y, const Curve2d& c, const std::vector<int>& chains,
                                            int chain, bool inside_right, const std::string& what,
                                            std::shared_ptr<const SweepPath> outer = nullptr);

// The same chain swept along a plane path of several pieces (csg/sweep.h,
// a Path node's profile): f = s U(u(x), v(x)), (u, v) the path's
// coordinates, 1-Lipschitz and smooth within its tube (width), C1 across
// its joints' normal planes; the Hessian adds U_u Hess u.
std::unique_ptr<Surface> make_chain_sweep_surface(std::shared_ptr<const SweepPath> path, const Curve2d& c,
                                                  const std::vector<int>& chains, int chain, bool inside_right,
                                                  const std::string& what);

}  // namespace mg::csg
