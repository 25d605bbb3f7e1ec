// Plain arrays of a surface mesh for the surface improvers (paper, section
// 7, on surfaces as in section 5.1): points, oriented triangles with their
// face descriptor, the surface normal at every triangle corner, which points
// may move, and the constrained edges (mesh segments). Adjacency (stars and
// triangle neighbours) is built from these arrays; no per-element heap nodes.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "improve/surface_improve.h"
#include "mesh/mesh.h"

namespace mg::improve {

inline std::uint64_t surface_edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct SurfaceData {
  std::vector<Vec3> x;       // points
  std::vector<Index> tri;    // 3 per triangle, normal (b-a)x(c-a) along the surface normal
  std::vector<Index> face;   // face descriptor per triangle
  std::vector<Vec3> cn;      // 3 per triangle: unit surface normal at the corner (its face)
  // Per point: 1 = may move (not fixed, all its triangles of one face, its
  // star a closed fan of consistently oriented triangles).
  std::vector<char> movable;
  // Per point: its star is one fan (closed, or open between two unshared
  // edges); swaps touch only such points (see fan_has_edge).
  std::vector<char> one_fan;
  std::unordered_set<std::uint64_t> segments;  // never swapped

  Index num_points() const { return Index(x.size()); }
  Index num_triangles() const { return Index(tri.size() / 3); }
  Index v(Index t, int k) const { assert(t >= 0 && t < num_triangles() && k >= 0 && k < 3); return tri[3 * size_t(t) + size_t(k)]; }
  const Vec3& p(Index i) const { assert(i >= 0 && i < num_points()); return x[size_t(i)]; }
};

// Stars (CSR, triangles at each point) and the neighbour of every triangle
// edge: edge k of t runs v(t,k) -> v(t,k+1); nbr[3t+k] is the triangle on
// its other side (sharing it in the opposite direction), or -1 if the edge
// is unshared, shared by more than two triangles, or inconsistently oriented.
struct SurfaceTopology {
  std::vector<Index> star_begin;
  std::vector<Index> star;
  std::vector<Index> nbr;
  Index star_size(Index p) const { return star_begin[size_t(p) + 1] - star_begin[size_t(p)]; }
  const Index* star_of(Index p) const { return star.data() + star_begin[size_t(p)]; }
};

SurfaceTopology build_surface_topology(const SurfaceData& d);
// The stars only (after swaps, which keep nbr current): no sorting.
void rebuild_stars(const SurfaceData& d, SurfaceTopology& topo);

// Arrays of the surface triangles of m; corner normals from project (on a
// copy: no point moves here). movable as described above. The topology
// built on the way is returned in topo_out if given.
SurfaceData surface_data(const Mesh& m, const std::vector<char>& fixed, const FaceProjector& project,
                         SurfaceTopology* topo_out = nullptr);
// Whether edge c-e exists, walking c's fan (d.one_fan[c]) from triangle t
// (which contains c) across the neighbours.
bool fan_has_edge(const SurfaceData& d, const SurfaceTopology& topo, Index t, Index c, Index e);
// Writes points and triangles back (same counts; vertices rewritten, faces kept).
void write_back(const SurfaceData& d, Mesh& m);

// --- geometry (plain floating point; signs that decide validity use pred::),
// in their own namespace so they meet no other stage's helpers.
namespace surf {
Vec3 sub(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
double dot(const Vec3& a, const Vec3& b);
double norm(const Vec3& a);
// Tangent frame (e1, e2) with e1 x e2 = n (n unit).
void tangent_frame(const Vec3& n, Vec3& e1, Vec3& e2);
// Smallest interior angle of triangle abc in degrees (0 if degenerate).
double min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);
// Sine of the smallest angle (monotone in it): 2 area / product of the two
// longer sides; 0 if degenerate.
double min_angle_sine(const Vec3& a, const Vec3& b, const Vec3& c);
// min over the corners of (unit normal of abc) . n_k; -1 if degenerate.
double normal_alignment(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3* n);
}  // namespace surf

double surface_min_angle(const SurfaceData& d);
double surface_min_normal_cos(const SurfaceData& d);

// err = sum_T shape(T) + w sum_e (h/l + l/h) in 3D, each edge once (topo's
// neighbours current); node_h
// per point (may be empty if the edge weight is 0).
double surface_functional(const SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                          const FunctionalOptions& o);
std::vector<double> surface_node_sizes(const SurfaceData& d, const SizeAt& h);

}  // namespace mg::improve
