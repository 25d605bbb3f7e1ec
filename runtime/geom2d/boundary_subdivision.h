// Splitting the curves of a geometry into boundary segments whose lengths
// follow the local mesh size h(x).
//
// The raw size at a curve point is the smallest of: the global maxh (-h),
// the curve's -maxh, the -maxh of the domains on both sides, and
// curvature_factor * radius of curvature; points with -maxh add their own
// requests. All these become sources of a PointSourceSizeField with slope
// `grading`, so h changes by at most that rate along and between curves.
// Each curve is then cut where the integral of ds / h(x(s)) reaches equal
// steps (the number of pieces rounded up), which makes the pieces about h
// long where h varies slowly.
#pragma once

#include "geom2d/boundary_mesh.h"
#include "geom2d/geometry2d.h"

namespace mg::geom2d {

struct SubdivisionOptions {
  double maxh = kNoMaxh;  // the global -h (infinite: the geometry's diameter)
  // Largest slope of h. The file's grading number g (Netgen's "elto0": h grows
  // like distance / g along a curve) also limits it: slope = min(grading, 1/g).
  double grading = 0.3;
  // h <= curvature_factor * radius of curvature (1 / Netgen's curvaturesafety).
  double curvature_factor = 0.5;
  double hmin = 0;  // no size below this (0: none)
};

BoundaryMesh subdivide_boundary(const Geometry2D& g, const SubdivisionOptions& opt = {});

// The slope of h the subdivision uses for g and opt.
double effective_grading(const Geometry2D& g, const SubdivisionOptions& opt);

}  // namespace mg::geom2d
