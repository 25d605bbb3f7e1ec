#include "improve/volume_improve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check/quality.h"
#include "improve/volume_improve_split.h"

namespace mg::improve {
namespace {

void quality(const Mesh& m, int threads, double& mind, double& maxd, double& rrmean, double& rrmin, double& pct) {
  const check::TetQuality q = check::tet_mesh_quality(m, threads);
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

// The sizes at the points (as node_sizes), evaluated anew only where a point
// is not where it was at the last call (`at`: the places then).
void update_node_sizes(const VolumeData& d, const SizeAt& h, std::vector<double>& node_h, std::vector<double>& at) {
  const size_t np = size_t(d.num_points());
  node_h.resize(np, 0.0);
  at.resize(3 * np, std::numeric_limits<double>::quiet_NaN());
  for (size_t p = 0; p < np; ++p) {
    const double* x = &d.xyz[3 * p];
    if (d.star[p].empty()) {
      node_h[p] = 0.0;
      continue;
    }
    if (x[0] == at[3 * p] && x[1] == at[3 * p + 1] && x[2] == at[3 * p + 2]) continue;
    node_h[p] = h(Vec3{x[0], x[1], x[2]});
    at[3 * p] = x[0], at[3 * p + 1] = x[1], at[3 * p + 2] = x[2];
  }
}

// The measure of a tet of the body-centred cubic lattice: the centres of two
// face-adjacent cubes and an edge of their common face.
double lattice_tet_measure(TetMeasure m) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0.5, 0.5, 0.5}, e[3] = {0.5, 0.5, -0.5};
  return std::max(tet_measure(a, b, c, e, m), tet_measure(b, a, c, e, m));  // the positive order
}

// Marks the free points whose star is 24 tets of the lattice tet's measure
// (to 1e-9: a front's star of 24 so regular tets does not occur) and whose
// neighbours are all such points: the ring of lattice points next to the
// shell stays free, so the shell's smoothing can still spread into the
// core by one layer (with it settled too, the mean radius ratio of the
// sphere at h 0.8 fell by 0.0004, with it free by 0.00005).
void settle_lattice_points(VolumeData& d, TetMeasure m) {
  const double q = lattice_tet_measure(m);
  std::vector<char> lattice(size_t(d.num_points()), 0);
  for (Index p = 0; p < d.num_points(); ++p) {
    const auto& s = d.star[size_t(p)];
    if (d.fixed[size_t(p)] || s.size() != 24) continue;
    bool all = true;
    for (Index t : s) all = all && std::abs(d.measure(t, m) - q) <= 1e-9;
    lattice[size_t(p)] = all;
  }
  d.settled = lattice;
  for (Index p = 0; p < d.num_points(); ++p)
    if (lattice[size_t(p)])
      for (Index t : d.star[size_t(p)])
        for (Index x : d.t(t))
          if (!lattice[size_t(x)]) d.settled[size_t(p)] = 0;
}

}  // namespace

void improve_data(VolumeData& d, const SizeAt& h, const VolumeImproveOptions& o, VolumeImproveStats& st) {
  VolumeSmoothOptions so = smooth_options(o);
  VolumeSwapOptions wo = o.swap_options;
  wo.measure = o.measure;
  // Cached measures and skipped settled points from here on (exact), afresh:
  // what a pass may skip depends on its options.
  d.tracking = false;
  d.track(o.measure);
  if (o.settle_lattice) settle_lattice_points(d, o.measure);
  // Points do not move during swaps and h is frozen per sweep, so sizes are
  // taken once per sweep (and again only at the points that moved).
  std::vector<double> node_h, node_h_at;
  auto swap_step = [&] {
    VolumeSwapCounts c = swap_pass(d, wo);
    st.swaps23 += c.swaps23, st.swaps32 += c.swaps32, st.edge_removals += c.edge_removals;
    return c.total();
  };
  long long changes_before_sweep = -1;
  std::string seq = o.sequence;
  if (seq.empty()) {
    if (o.swap) seq.append(size_t(std::max(0, o.swap_passes)), 'S');
    if (o.swap && o.smooth && o.smooth_between > 0) {
      seq.append(size_t(o.smooth_between), o.jacobi ? 'j' : 'g');
      seq.append(size_t(std::max(0, o.swap_passes)), 'S');
    }
    if (o.smooth) seq.append(size_t(std::max(0, o.smooth_passes)), o.jacobi ? 'j' : 'g');
    if (o.polish) seq += 'm';
  }
  int sweeps = 0;
  for (int s = 0; s < o.sweeps; ++s) {
    const long long changes = st.moves + st.swaps23 + st.swaps32 + st.edge_removals;
    if (s > 0 && changes == changes_before_sweep) break;  // the last sweep changed nothing
    changes_before_sweep = changes;
    update_node_sizes(d, h, node_h, node_h_at);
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
  d.track(o.measure);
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
  // The figures before: with parts on several threads, on one thread
  // beside the seam (m is not written before write_back; the figures are
  // the same for any thread count).
  const bool quality_beside_seam = o.regions > 1 && o.threads > 1;
  auto quality_before = [&](int threads) {
    quality(m, threads, st.min_dihedral_before, st.max_dihedral_before, st.radius_ratio_mean_before,
            st.radius_ratio_min_before, st.pct_below_20_before);
  };
  if (!quality_beside_seam) quality_before(o.threads);
  st.tets_before = m.num_tets();
  VolumeData d = o.regions > 1 ? volume_data(m, o.threads) : volume_data(m);
  for (Index p : o.fixed_points) d.fixed[size_t(p)] = 1;  // the CSG `point`s stay where they are
  const VolumeFunctionalOptions fo = smooth_options(o).functional;
  if (o.full_stats) st.functional_before = total_functional(d, node_sizes(d, h), fo);
  if (o.regions > 1)
    improve_data_split(d, h, o, st, quality_beside_seam ? std::function<void()>([&] { quality_before(1); })
                                                        : std::function<void()>());
  else
    improve_data(d, h, o, st);
  if (o.full_stats) st.functional_after = total_functional(d, node_sizes(d, h), fo);
  write_back(d, m, o.threads);
  st.tets_after = m.num_tets();
  if (o.full_stats)
    quality(m, o.threads, st.min_dihedral_after, st.max_dihedral_after, st.radius_ratio_mean_after,
            st.radius_ratio_min_after, st.pct_below_20_after);
  return st;
}

}  // namespace mg::improve
