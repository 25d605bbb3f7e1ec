// Edge swapping of the 2D improvement (paper, section 7): the diagonal of
// the quadrilateral of two triangles is replaced by the other one when that
// brings the points' valences closer to six (ideal triangle count at a
// boundary point: its angle / 60 degrees), or raises the smaller of the two
// triangles' minimum angles (the max-min angle criterion; on a convex
// quadrilateral it is the Delaunay criterion). Only edges between two
// triangles of the same domain are swapped, never a segment (boundary or
// interface), and only if both new triangles are positively oriented by
// the exact orient2d.
// The triangle neighbours (PlaneTopology::nbr) are kept up to date while
// swapping; the stars are stale afterwards (rebuild before smoothing).
#pragma once

#include <vector>

#include "improve/plane_data.h"

namespace mg::improve {

struct SwapOptions {
  // Valence swaps must keep the new pair's smaller minimum angle at least
  // min(old one, angle_floor) degrees.
  double angle_floor = 25.0;
};

// The number of triangles each point should have: 6 inside, round(angle/60)
// (at least 1) on the boundary.
std::vector<int> ideal_valence(const PlaneData& d, const PlaneTopology& topo);
// sum over points of (triangles - ideal)^2.
long long valence_defect(const PlaneData& d, const std::vector<int>& ideal);

// One pass over all edges; returns the number of swaps made. Each accepted
// swap strictly lowers valence_defect (resp. raises the pair's minimum
// angle), so repeated passes end.
long long swap_valence_pass(PlaneData& d, PlaneTopology& topo, const std::vector<int>& ideal,
                            const SwapOptions& o = {});
long long swap_angle_pass(PlaneData& d, PlaneTopology& topo);

// True iff the edge k of triangle t may be swapped at all (interior to one
// domain, not a segment).
bool swappable(const PlaneData& d, const PlaneTopology& topo, Index t, int k);

}  // namespace mg::improve
