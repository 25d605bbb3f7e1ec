// Second-order (quadratic) elements on top of a linear Mesh (issue 21): one
// node on every element edge, so tets have 10 nodes, triangles 6 and
// segments 3. The linear Mesh stays as it is (its checks, its quality
// figures); the mid-edge nodes live here and the writers add them.
//
// Node ids: 0 .. m.num_points()-1 are the mesh's points (the corners), id
// m.num_points() + k is mid node k. Every edge has one mid node, shared by
// all the elements around it.
//
// Local edge order (VTK's and Medit's; the writers permute for Gmsh and
// Netgen): tet (0,1) (1,2) (0,2) (0,3) (1,3) (2,3); triangle (0,1) (1,2)
// (0,2); a segment's one node lies between v[0] and v[1].
#pragma once

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace mg {

inline constexpr int kTetEdges[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
inline constexpr int kTriangleEdges[3][2] = {{0, 1}, {1, 2}, {0, 2}};

struct SecondOrder {
  std::vector<Vec3> nodes;                      // mid node k has id num_points() + k
  std::vector<std::array<Index, 2>> ends;       // per mid node: its edge's two corner points
  std::vector<std::array<Index, 6>> tet;        // per tet: node id of each edge
  std::vector<std::array<Index, 3>> triangle;   // per triangle
  std::vector<Index> segment;                   // per segment

  Index num_nodes() const { return Index(nodes.size()); }
  bool empty() const { return tet.empty() && triangle.empty() && segment.empty(); }
};

// One mid node per distinct edge of m's tets, triangles and segments (in
// that order of first appearance, so the numbering is deterministic), at
// the straight midpoint.
SecondOrder make_second_order(const Mesh& m);

// Position of node id (a corner or a mid node).
inline const Vec3& node_position(const Mesh& m, const SecondOrder& so, Index id) {
  return id < m.num_points() ? m.point(id) : so.nodes[size_t(id - m.num_points())];
}
// The straight midpoint of mid node k's edge.
Vec3 straight_midpoint(const Mesh& m, const SecondOrder& so, Index k);

// The 10 / 6 / 3 node positions of an element, corners first, then the mid
// nodes in the local edge order above.
std::array<Vec3, 10> tet_nodes(const Mesh& m, const SecondOrder& so, Index t);
std::array<Vec3, 6> triangle_nodes(const Mesh& m, const SecondOrder& so, Index t);

// Jacobian determinant of the quadratic map at barycentric point l (l[0] =
// 1 - l[1] - l[2] - l[3]), divided by the straight element's (constant)
// determinant: 1 everywhere for a straight element, <= 0 where the curved
// element folds.
double tet_jacobian_ratio(const std::array<Vec3, 10>& x, const std::array<double, 4>& l);
// A triangle in the xy-plane (2D meshes): det of the 2x2 Jacobian. In 3D
// (surface triangles): (d x/d l1 x d x/d l2) . n0 / |n0|^2 with n0 the
// straight triangle's normal, so <= 0 where the curved normal turns over.
double triangle_jacobian_ratio(const std::array<Vec3, 6>& x, const std::array<double, 3>& l, bool planar);

// The smallest ratio over the points where validity is tested: the
// element's nodes (corners and mid nodes), the 4-point degree-2 and the
// 5-point degree-3 quadrature rules of the tet (triangle: the 3-point
// degree-2 rule, the centroid and the 6-point degree-4 rule).
double min_tet_jacobian_ratio(const std::array<Vec3, 10>& x);
double min_triangle_jacobian_ratio(const std::array<Vec3, 6>& x, bool planar);

// Volume of a curved tet: the integral of det J (a cubic), exact by the
// degree-3 rule. Area of a curved triangle in the xy-plane (det J is
// quadratic): exact by the degree-2 rule.
double curved_tet_volume(const std::array<Vec3, 10>& x);
double curved_triangle_area_2d(const std::array<Vec3, 6>& x);

}  // namespace mg
