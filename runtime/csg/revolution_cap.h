// The surface of revolution of a spline that reaches the axis at a right
// angle without being symmetric about it (a cap whose conic is tilted).
//
// The segment's implicit g(u, r) composed with r = |x - axis| has the odd
// term c (u - u0) r: f = g(u, |q|) has a kink across the whole axis line,
// its gradient jumping there, although the surface itself is smooth at the
// axis point (u0, 0). Near the axis the segment is a graph u = u0 + psi(r)
// over r with psi'(0) = 0 (it is vertical there), and the surface is the
// zero set of f = sigma (u - u0 - psi(|q|)), a function of |q| only through
// psi: psi(r) = psi2 r^2 + psi3 r^3 + ..., so f is C2 on the axis (|q|^2 is
// smooth, |q|^3 is C2 with bounded third derivatives), its gradient never
// below 1, and it has no other zero near the axis (the conic's second
// branch is gone). The graph holds along the whole segment when its radius
// grows monotonically (no tangent parallel to the axis): then the surface
// is this one function, exact on the conic up to past the segment's far
// end, continued by psi's second-order Taylor polynomial beyond (C2; the
// node uses the surface only next to its segment, csg/revolution.h).
#pragma once

#include <memory>
#include <string>

#include "csg/curve2d.h"
#include "csg/surface.h"

namespace mg::csg {

// For a spline s whose end `end` (0 or 2) lies on the axis with the tangent
// there at a right angle to it: "" if the segment is a graph over the
// radius (its radius grows along it from that end), else why not.
std::string revolution_cap_check(const CurveSegment& s, int end);

// The cap surface of s (checked by revolution_cap_check) about (p1, e),
// f < 0 where g < 0 next to the segment (g the segment's implicit, already
// oriented as the node needs).
std::unique_ptr<Surface> make_revolution_cap(const Vec3& p1, const Vec3& e, const CurveSegment& s,
                                             int end, const Quadratic2& g, const std::string& what);

}  // namespace mg::csg
