// One domain meshed by several threads (issue 18): a decomposition of space
// that does not depend on the thread count, cells advanced side by side,
// seams closed after.
//
// Phase 1 cuts the domain's box into `regions` slabs across its longest
// axis, phase 2 across its second longest; in each phase every slab runs
// the front of its faces as a Cell (domain_mesher.h): it takes only steps
// whose reach cube lies inside the open slab and cancels no face outside
// it, so what one slab makes, removes or sees lies inside it, and no slab
// sees another's work. The slabs' results are taken in slab order (new
// points numbered slab by slab), so the mesh is the same whether the slabs
// ran one after another or side by side: it depends on `regions`, never on
// `threads`. What no slab could take (faces near a cut, faces that failed
// in the widest class) goes on to the next phase; phase 3 is the whole
// domain's usual run on what is left (cavity fills and repairs included),
// with every tet made so far.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "front3d/volume_options.h"
#include "mesh/mesh.h"

namespace mg::front3d {

struct SplitRun {
  bool ok = false;
  std::string error;
  Vec3 where{0, 0, 0};
  std::vector<std::array<Index, 4>> tets;
  std::vector<char> alive;
  // The last phase stopped at LatticeOptions::max_shell_repairs (a core's
  // shell in trouble: the caller meshes the domain again without it).
  bool budget_spent = false;
};

// Meshes domain `domain` of the front `faces` (oriented into the domain) in
// `work`, whose points are the surface's; new points are appended to it.
// max_steps bounds every run (cells and the last phase), as the caller's
// estimate for the whole domain. Counters go to stats, the steps of each
// cell to stats.cell_steps (phase by phase) and of phase 3 to
// stats.serial_steps. `core`: tets made before (a lattice core, counted by
// the caller), whose points are in work; the last phase may remove them.
SplitRun mesh_split_domain(Mesh& work, int domain, const std::vector<std::array<Index, 3>>& faces,
                           const SizeField3& h, const VolumeOptions& opt, int regions, int threads,
                           long long max_steps, VolumeStats& stats,
                           std::vector<std::array<Index, 4>> core = {});

}  // namespace mg::front3d
