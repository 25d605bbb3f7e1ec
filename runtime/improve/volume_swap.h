// Topological improvement of a tet mesh (paper, section 7 "edge swapping",
// in 3D; issue 6): 2-3 face swaps, 3-2 edge swaps and edge removal over the
// ring of n tets around an interior edge, where the ring's polygon is
// retriangulated to maximise the worst measure (dynamic programming over
// the triangulations of the polygon: best[i][j] = max over k of
// min(q(i, k, j), best[i][k], best[k][j])).
//
// A change is made only if
// - all tets it replaces belong to one domain and none of the faces it
//   removes is protected (a surface triangle: boundary or interface),
// - the edge of an edge removal is interior (its ring of tets is closed),
// - every new tet is positive by the exact pred::orient3d,
// - the worst measure of the new tets exceeds that of the old ones by more
//   than min_gain, or (with sum_criterion) it is not lower and the sum of
//   (shape - 1) over the new tets (shape: err's scale-free term,
//   volume_functional.h; 0 for the regular tet) is lower than over the old
//   ones by more than the factor 1 - sum_gain. Both orders are strict, so
//   swaps cannot cycle.
// Points never move, so domains and their volumes stay as they were.
#pragma once

#include "improve/volume_data.h"

namespace mg::improve {

struct VolumeSwapOptions {
  TetMeasure measure = TetMeasure::MinSinDihedral;
  bool face_swaps = true;      // 2-3
  bool edge_swaps = true;      // 3-2 and edge removal (n = 3 .. max_ring)
  int max_ring = 7;            // largest ring of an edge removal
  double min_gain = 1e-6;      // required rise of the worst measure
  bool sum_criterion = true;   // also swaps that keep the worst and lower the sum
  double sum_gain = 1e-3;
  // Only tets below this measure start a search (the others are left alone
  // unless a neighbour's swap involves them). 1 visits every tet.
  double work_below = 0.6;
};

struct VolumeSwapCounts {
  long long swaps23 = 0, swaps32 = 0, edge_removals = 0;
  long long total() const { return swaps23 + swaps32 + edge_removals; }
};

// One pass over the tets (including those a swap creates during the pass):
// for each tet below work_below, its edges (edge removal, the 3-2 swap for
// rings of three) and then its faces (2-3 swap), the first improving change
// taken.
VolumeSwapCounts swap_pass(VolumeData& d, const VolumeSwapOptions& o);

// The single operations (also used by the tests). They return true and
// change d only if the change is allowed and improves (see above).
// 2-3: the face (a, b, c) of tet t opposite its vertex `opposite`
// (0..3) and the tet on the face's other side become three tets around
// the new edge between the two apices.
bool try_face_swap(VolumeData& d, Index t, int opposite, const VolumeSwapOptions& o, VolumeSwapCounts& c);
// Edge removal of edge (a, b) (3-2 for a ring of three tets).
bool try_edge_removal(VolumeData& d, Index a, Index b, const VolumeSwapOptions& o, VolumeSwapCounts& c);

}  // namespace mg::improve
