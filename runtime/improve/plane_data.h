// Plain arrays of a 2D mesh for the improvers (paper, section 7): points,
// ccw triangles with their domain, which points are fixed, and which edges
// are constrained (boundary segments and interfaces). Adjacency is built
// once per sweep from these arrays (PlaneTopology); no per-element heap nodes.
#pragma once

#include <array>
#include <cassert>
#include <vector>

#include "mesh/mesh.h"

namespace mg::improve {

struct PlaneData {
  std::vector<double> xy;   // 2 per point
  std::vector<Index> tri;   // 3 per triangle, counterclockwise
  std::vector<int> domain;  // per triangle
  // Per point: 1 = stays where it is (on a segment, on the mesh boundary, or
  // between triangles of different domains).
  std::vector<char> fixed;
  // Constrained edges (never swapped): the mesh's segments.
  std::vector<std::array<Index, 2>> segments;

  Index num_points() const { return Index(xy.size() / 2); }
  Index num_triangles() const { return Index(tri.size() / 3); }
  const double* p(Index i) const { assert(i >= 0 && i < num_points()); return &xy[2 * size_t(i)]; }
  double* p(Index i) { assert(i >= 0 && i < num_points()); return &xy[2 * size_t(i)]; }
  Index v(Index t, int k) const { assert(t >= 0 && t < num_triangles() && k >= 0 && k < 3); return tri[3 * size_t(t) + size_t(k)]; }
};

// Arrays of a 2D mesh (dim 2). Fixed: every segment end point, every point on
// an edge with one triangle only, every point whose triangles belong to more
// than one domain, and points in no triangle.
PlaneData plane_data(const Mesh& m);
// Writes points and triangles back (same counts; triangles may have been
// swapped, so vertices and domains are rewritten; face stays -1).
void write_back(const PlaneData& d, Mesh& m);

// Adjacency of the current triangles: the star of every point (CSR) and the
// neighbour of every triangle edge. Edge k of triangle t runs from v(t, k) to
// v(t, k+1); nbr[3t+k] is the triangle on its other side, or -1.
struct PlaneTopology {
  std::vector<Index> star_begin;  // num_points + 1
  std::vector<Index> star;        // triangle indices
  std::vector<Index> nbr;         // 3 per triangle

  Index star_size(Index p) const { return star_begin[size_t(p) + 1] - star_begin[size_t(p)]; }
  const Index* star_of(Index p) const { return star.data() + star_begin[size_t(p)]; }
};

PlaneTopology build_topology(const PlaneData& d);

// Exact orientation (geom/predicates.h) of triangle t, or of t with point
// `moved` placed at q instead.
bool positive(const PlaneData& d, Index t);
bool positive_with(const PlaneData& d, Index t, Index moved, const double* q);
// True iff every triangle of p's star stays positive with p at q.
bool star_valid_with(const PlaneData& d, const PlaneTopology& topo, Index p, const double* q);

// Smallest angle of triangle t in degrees, and of the whole mesh.
double triangle_min_angle(const PlaneData& d, Index t);
double min_angle(const PlaneData& d);

}  // namespace mg::improve
