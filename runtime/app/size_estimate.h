// Element-count estimate before meshing (issue 9, "an h a thousand times
// smaller than the object"): a mesh that would need more elements than
// --max-elements (default 50 million) is refused at once with the estimate,
// instead of running out of memory hours later; --force meshes anyway.
#pragma once

#include <string>

#include "app/options.h"
#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/mesh.h"
#include "size3d/size_field3d.h"
#include "geom2d/geometry2d.h"

namespace mg::app {

// About how many elements a mesh of h would have: per tlo its box volume /
// h^3 (volume stage) or box surface / h^2 (surface stage), h the smallest of
// -h and the tlo's and its solid's -maxh (none: the box's diameter).
double estimate_csg_elements(const csg::Geometry& g, double maxh, bool volume);
// The geometry's box area / h^2, h the smallest of -h and the domains' -maxh.
double estimate_plane_elements(const geom2d::Geometry2D& g, double maxh);

// "" if the estimate is within o.max_elements (or o.force); else the error
// message: the estimate, the limit and the way out.
std::string element_limit_error(double estimate, const Options& o, const std::string& elements);

// Estimates from the size field (issue 20), before the stage they bound:
// the triangles of the surface stage, 2.31 (one over an equilateral
// triangle's area, 0.433 h^2) times the integral of 1 / h^2 over the faces,
// and the tets of the volume stage, 8.5 (one over a regular tet's volume,
// 0.118 h^3) times the integral of 1 / h^3 over the domains. The integrals
// are sampled on a 24^3 grid over the tlos' box (a face: the nodes within
// half a cell of its surface, each standing for the area cell volume /
// slab thickness), plus the graded band the grid is too coarse to see: h
// grows from h0 at an edge (faces) or a surface triangle (domains) by the
// grading g up to the global H, which adds (1/h0 - 1/H) / g of 1 / h^2 per
// length of edge and face at it, (1/h0^2 - 1/H^2) / (2g) of 1 / h^3 per area
// of triangle and domain at it.
double estimate_surface_triangles(const csg::Geometry& g, const edges::EdgeSet& es,
                                  const size3d::SizeField3d& field);
double estimate_tets(const csg::Geometry& g, const Mesh& surface, const size3d::SizeField3d& field);

// A stage's element limit: 10 x its estimate, plus 1000 for meshes too
// small for a grid to see (a cube at h 1000); at most --max-elements; 0
// (none) with --force or --max-elements 0. A run past it is a size field
// that keeps shrinking (a cone's apex, a face that runs away along a surface
// whose bounding edge was not found) and stops with an error naming the
// face or domain and the place (surface/face_mesher.h, front3d/domain_mesher.h).
inline constexpr double kRunawayFactor = 10;
long long element_run_limit(double estimate, const Options& o);
// What the error says after "more than LIMIT triangles": which limit and why.
std::string run_limit_why(double estimate, long long limit, const Options& o);

}  // namespace mg::app
