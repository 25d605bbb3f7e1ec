#include "improve/volume_improve.h"

#include <algorithm>

#include "check/quality.h"
#include "improve/volume_improve_split.h"

namespace mg::improve {
namespace {

void quality(const Mesh& m, double& mind, double& maxd, double& rrmean, double& rrmin, double& pct) {
  const check::TetQuality q = check::tet_mesh_quality(m);
  mind = q.min_dihedral, maxd = q.max_dihedral, rrmean = q.radius_ratio_mean, rrmin = q.radius_ratio_min;
  pct = q.pct_min_dihedral_below_20;
}

VolumeSmoothOptions smooth_options(const VolumeImproveOptions& o) {
  VolumeSmoothOptions so;
  so.functional = {o.shape_power, o.edge_weight};
  so.measure = o.measure;
  so.quality_floor = o.quality_floor;
  so.jacobi_damping = o.jacobi_damping;
  return so;
}

}  // namespace

void improve_data(VolumeData& d, const SizeAt& h, const VolumeImproveOptions& o, VolumeImproveStats& st) {
  VolumeSmoothOptions so = smooth_options(o);
  VolumeSwapOptions wo = o.swap_options;
  wo.measure = o.measure;
  // Points do not move during swaps and h is frozen per sweep, so sizes are
  // taken once per sweep.
  std::vector<double> node_h;
  auto swap_step = [&] {
    VolumeSwapCounts c = swap_pass(d, wo);
    st.swaps23 += c.swaps23, st.swaps32 += c.swaps32, st.edge_removals += c.edge_removals;
    return c.total();
  };
  long long changes_before_sweep = -1;
  std::string seq = o.sequence;
  if (seq.empty()) {
    if (o.swap) seq.append(size_t(std::max(0, o.swap_passes)), 'S');
    if (o.smooth) seq.append(size_t(std::max(0, o.smooth_passes)), o.jacobi ? 'j' : 'g');
    if (o.polish) seq += 'm';
  }
  int sweeps = 0;
  for (int s = 0; s < o.sweeps; ++s) {
    const long long changes = st.moves + st.swaps23 + st.swaps32 + st.edge_removals;
    if (s > 0 && changes == changes_before_sweep) break;  // the last sweep changed nothing
    changes_before_sweep = changes;
    node_h = node_sizes(d, h);
    bool swaps_done = false;  // consecutive 'S' stop once a pass changes nothing
    for (char c : seq) {
      if (c != 'S') swaps_done = false;
      switch (c) {
        case 'S':
          if (!swaps_done) swaps_done = swap_step() == 0;
          break;
        case 's': swap_step(); break;
        case 'g': st.moves += smooth_gauss_seidel(d, node_h, so); break;
        case 'j': st.moves += smooth_jacobi(d, node_h, so); break;
        case 'm': st.moves += polish_worst(d, so, o.polish_below); break;
        default: break;
      }
      if (o.progress) o.progress(std::max(st.sweeps, sweeps));
    }
    ++sweeps;
  }
  st.sweeps = std::max(st.sweeps, sweeps);
  if (o.sequence.empty() && o.swap && o.sweeps > 0)
    for (int k = 0; k < o.swap_passes && swap_step() > 0; ++k) {
    }
  if (o.split) improve_splits(d, o, st);
}

void improve_splits(VolumeData& d, const VolumeImproveOptions& o, VolumeImproveStats& st) {
  const VolumeSmoothOptions so = smooth_options(o);
  VolumeSwapOptions wo = o.swap_options;
  wo.measure = o.measure;
  auto swap_step = [&] {
    VolumeSwapCounts c = swap_pass(d, wo);
    st.swaps23 += c.swaps23, st.swaps32 += c.swaps32, st.edge_removals += c.edge_removals;
    return c.total();
  };
  if (o.sequence.empty() && o.split && o.sweeps > 0) {
    VolumeSplitOptions po = o.split_options;
    po.measure = o.measure;
    // Split, then let swaps and polishing use the new points; a few rounds
    // (a split ring's neighbours may be next).
    for (int round = 0; round < 3; ++round) {
      const long long n = split_worst(d, po);
      st.splits += n;
      if (n == 0) break;
      for (int k = 0; k < std::max(1, o.swap_passes) && o.swap && swap_step() > 0; ++k) {
      }
      if (o.polish) st.moves += polish_worst(d, so, o.polish_below);
      if (o.progress) o.progress(st.sweeps);
    }
  }
}

VolumeImproveStats improve_volume(Mesh& m, const SizeAt& h, const VolumeImproveOptions& o) {
  VolumeImproveStats st;
  quality(m, st.min_dihedral_before, st.max_dihedral_before, st.radius_ratio_mean_before,
          st.radius_ratio_min_before, st.pct_below_20_before);
  st.tets_before = m.num_tets();
  VolumeData d = volume_data(m);
  for (Index p : o.fixed_points) d.fixed[size_t(p)] = 1;  // the CSG `point`s stay where they are
  const VolumeFunctionalOptions fo = smooth_options(o).functional;
  st.functional_before = total_functional(d, node_sizes(d, h), fo);
  if (o.regions > 1)
    improve_data_split(d, h, o, st);
  else
    improve_data(d, h, o, st);
  st.functional_after = total_functional(d, node_sizes(d, h), fo);
  write_back(d, m);
  st.tets_after = m.num_tets();
  quality(m, st.min_dihedral_after, st.max_dihedral_after, st.radius_ratio_mean_after, st.radius_ratio_min_after,
          st.pct_below_20_after);
  return st;
}

}  // namespace mg::improve
