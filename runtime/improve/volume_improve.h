// 3D mesh improvement (paper, section 7; issue 6 "3D mesh improvement"):
// node smoothing and topological swaps of a tet mesh, each step switchable
// and repeatable.
//
//   mg::improve::VolumeImproveOptions opt;   // opt.sweeps = 3
//   auto st = mg::improve::improve_volume(mesh, [&](const mg::Vec3& p) { return h(p); }, opt);
//   // st.min_dihedral_before/after, st.radius_ratio_mean_before/after, ...
//
// On a 3D mesh with tets and surface triangles:
// - points used by any surface triangle never move (the boundary stays
//   exactly the surface mesh);
// - faces that are surface triangles are never swapped; swaps never cross
//   domains, so every domain keeps its volume;
// - every move and swap is accepted only if every touched tet is positive by
//   the exact pred::orient3d: no step ever inverts a tet.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "improve/size_at.h"
#include "improve/volume_smooth.h"
#include "improve/volume_split.h"
#include "improve/volume_swap.h"
#include "mesh/mesh.h"

namespace mg::improve {

struct VolumeImproveOptions {
  int sweeps = 3;               // at most; stops after a sweep that changed nothing
  // The steps of one sweep, in this order:
  bool swap = true;             // swap passes (2-3, 3-2, edge removal)
  bool smooth = true;           // Gauss-Seidel minimisation of err
  bool jacobi = false;          // the Jacobi variant instead of Gauss-Seidel
  bool polish = true;           // max-min polishing of the points of the worst tets
  double polish_below = 0.5;    // ... of tets below this measure
  int swap_passes = 3;          // at most this many swap passes per sweep (stops when none changes)
  int smooth_passes = 2;        // smoothing passes per sweep
  // Smoothing passes between the swaps and a second round of swaps, before
  // the smooth_passes (0: one round of swaps). Swaps after a smoothing find
  // what the moved points allow (the mesher uses 1).
  int smooth_between = 0;
  // If not empty, the steps of one sweep instead of the flags above, one
  // letter each, in order and repeatable: s (swap pass), g (Gauss-Seidel
  // pass), j (Jacobi pass), m (max-min polishing). E.g. "sgsgm". Without it a final swap step
  // follows the sweeps (if swap is on).
  std::string sequence;
  double edge_weight = 0.3;     // w of err's edge term h/l + l/h
  double shape_power = 1.0;     // p of err's shape term
  TetMeasure measure = TetMeasure::MinSinDihedral;  // swap criterion and smoothing floor
  double quality_floor = 0.5;   // see VolumeSmoothOptions
  // Free points whose star is, when the sweeps start, the 24 congruent tets
  // of a body-centred cubic lattice (a lattice core's inner points,
  // front3d/lattice_core.h: each tet of the lattice's measure) are left out
  // of the smoothing; polishing and splits still see them. They need no
  // move, yet the Gauss-Seidel wave from the shell would move every one of
  // them by ~1e-3 of an edge, each at the cost of any other point (issue 18).
  bool settle_lattice = true;
  double jacobi_damping = 0.5;
  VolumeSwapOptions swap_options;  // its measure is set from `measure`
  // After the sweeps: split the longest interior edge of tets below
  // split_options.below (volume_split.h: slivers of fixed surface points),
  // then swaps and polishing once more (with the flags above, not with a
  // `sequence`).
  bool split = true;
  VolumeSplitOptions split_options;  // its measure is set from `measure`
  // Parts improved side by side (volume_improve_split.h): slabs of equal
  // tet counts, each improved on its own with the points it shares frozen,
  // then the seam between them. The mesh depends on `regions`, never on
  // `threads`; 1 improves the whole mesh at once.
  int regions = 1;
  int threads = 1;
  // false: improve_volume leaves out err before and after and the quality
  // after (the *_after figures and functional_* stay 0), for a caller that
  // measures the result itself (the mesher; each is a pass over all tets).
  bool full_stats = true;
  // Interior points that must not move (the CSG `point` statement's).
  std::vector<Index> fixed_points;
  // Called after every pass with the sweeps finished so far (nullptr: off),
  // always on the calling thread (with regions > 1 also while the parts run
  // on other threads, about every 20 ms). It may throw: the parts stop at
  // their next pass, and as the mesh is written back only at the end, it is
  // left as it was.
  std::function<void(int sweeps)> progress;
};

struct VolumeImproveStats {
  double min_dihedral_before = 0, min_dihedral_after = 0;   // degrees
  double max_dihedral_before = 0, max_dihedral_after = 0;
  double radius_ratio_mean_before = 0, radius_ratio_mean_after = 0;
  double radius_ratio_min_before = 0, radius_ratio_min_after = 0;
  double pct_below_20_before = 0, pct_below_20_after = 0;   // % tets with min dihedral < 20
  double functional_before = 0, functional_after = 0;       // err with the options' form
  long long tets_before = 0, tets_after = 0;
  long long moves = 0, swaps23 = 0, swaps32 = 0, edge_removals = 0, splits = 0;
  int sweeps = 0;
};

// Precondition: m is a valid volume mesh (check::check_volume_mesh ok);
// then so is the result, with the same surface triangles and points, the
// same domains and volumes, and its tets renumbered.
VolumeImproveStats improve_volume(Mesh& m, const SizeAt& h, const VolumeImproveOptions& o = {});

// The sweeps, the final swaps and the splits of improve_volume on plain
// data (o.regions is not looked at); adds its counts to st (sweeps: the
// larger). Fixed points never move and protected faces stay.
void improve_data(VolumeData& d, const SizeAt& h, const VolumeImproveOptions& o, VolumeImproveStats& st);
// Its last step alone (if o.split): edge splits of the worst tets, each
// round followed by swaps and polishing.
void improve_splits(VolumeData& d, const VolumeImproveOptions& o, VolumeImproveStats& st);

}  // namespace mg::improve
