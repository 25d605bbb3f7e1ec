// Edge swaps on a surface (paper, section 7: "the optimal number of
// triangles according to one node is six"). A swap replaces the edge a-b of
// triangles (a,b,c), (b,a,e) by c-e. It is done only inside one face
// descriptor, never on a mesh segment, only between points whose stars are
// one fan each, never if c-e is an edge already (that would make the
// surface non-manifold; found by walking around c), only if the
// quadrilateral is nearly coplanar relative to its size (the diagonals ab
// and ce pass within max_gap times the longer of each other: the swap
// moves the surface by about that, see surface_swap.cpp), both new
// triangles are positive by the exact orient2d in the pair's tangent plane,
// and their normals stay along the surface normals at their corners.
// Points do not move, so the surface is not left.
#pragma once

#include <vector>

#include "improve/surface_data.h"

namespace mg::improve {

struct SurfaceSwapRules {
  double max_gap;  // SurfaceImproveOptions::max_swap_gap
  double min_normal_cos;
  double valence_floor_sine;  // sine of the valence swaps' angle floor
  // An angle swap that raises the valence defect is made only if the
  // pair's smaller min angle is below this (sine): otherwise smoothing
  // fixes the angles without spoiling the valences.
  double angle_valence_guard_sine;
};

// Ideal triangle count of every (point, face) pair: 6 for a movable point,
// else round(angle sum of the face's triangles at it / 60 degrees), >= 1.
struct SurfaceValence {
  std::vector<Index> begin;  // per point, into the arrays below
  std::vector<Index> face;
  std::vector<int> count, ideal;
  int& count_of(Index p, Index f);
  int ideal_of(Index p, Index f) const;
};
SurfaceValence surface_valence(const SurfaceData& d);
SurfaceValence surface_valence(const SurfaceData& d, const SurfaceTopology& topo);  // topo's stars current
long long valence_defect(const SurfaceValence& val);

// One pass over all edges; neighbours in topo and the counts in val stay
// current, stars do not.
long long surface_swap_valence_pass(SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val,
                                    const SurfaceSwapRules& r);
long long surface_swap_angle_pass(SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val,
                                  const SurfaceSwapRules& r);

}  // namespace mg::improve
