// The tetrahedral advancing front (paper, sections 5.1 and 5.2, in three
// dimensions) on the generated tetrahedron rules (rules/tetrahedra.rules):
// meshes every domain of a closed surface mesh with tets.
//
//   mg::Mesh m = ...;   // surface triangles + face descriptors (mesh.h)
//   auto r = mg::front3d::mesh_volumes(m, [](const mg::Vec3&) { return 0.1; });
//   if (!r.ok) std::cerr << r.error;   // names the domain and the place
//
// For domain k the front is the triangles with domain_out == k as they are
// and those with domain_in == k reversed: every face's normal points into the
// domain, as the rules' base (z > 0) expects. Points and tets (with their
// domain number) are appended to the mesh; surface triangles are untouched.
#pragma once

#include <string>
#include <vector>

#include "front3d/volume_options.h"
#include "mesh/mesh.h"

namespace mg::front3d {

struct VolumeResult {
  bool ok = false;
  std::string error;   // on failure: what, domain, where
  Vec3 where{0, 0, 0};
  int domain = 0;
  std::vector<int> domains;             // meshed domains, ascending
  std::vector<long long> tets_per_domain;
  VolumeStats stats;
};

// Meshes every domain (number > 0) named by the face descriptors of m's
// triangles. On failure the mesh keeps the tets of the domains finished
// before (all valid), and none of the failed domain.
VolumeResult mesh_volumes(Mesh& m, const SizeField3& h, const VolumeOptions& opt = {});

}  // namespace mg::front3d
