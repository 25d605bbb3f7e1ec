// Edge splitting of the worst tets (section 7, topological improvement in
// 3D): a sliver whose four points all lie on the surface mesh cannot be
// mended by smoothing (those points are fixed) and often not by swaps. Its
// longest interior edge is split by a new free point: every tet of the
// edge's ring (a, b, ...) becomes (m, b, ...) and (a, m, ...), and m is placed
// at the best of a few candidates (the midpoint, the ring's vertex centroid,
// and blends) by the worst measure of the new tets.
//
// Kept invariants: only interior edges are split (no surface triangle
// contains the edge, so its ring is closed and of one domain); every new tet
// is positive by the exact orient3d; a split is made only if the worst
// measure of the ring rises by at least min_gain. Surface triangles and
// points are untouched.
#pragma once

#include "improve/volume_data.h"

namespace mg::improve {

struct VolumeSplitOptions {
  TetMeasure measure = TetMeasure::MinSinDihedral;
  double below = 0.36;     // tets below this measure are worked on (~20 deg min dihedral)
  double min_gain = 1e-3;  // required rise of the ring's worst measure
  int max_ring = 12;       // rings larger than this are left alone
};

// One pass over the tets below o.below, worst first. Returns the splits made.
long long split_worst(VolumeData& d, const VolumeSplitOptions& o);

}  // namespace mg::improve
