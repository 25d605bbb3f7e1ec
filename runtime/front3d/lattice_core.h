// A lattice core for the volume front (issue 18): where the size field is
// flat deep inside a domain, its interior is filled by the tetrahedra of a
// body-centred cubic lattice before the front starts, and the front (paper,
// section 5.1) meshes only the shell between the surface and the core. The
// lattice's tets are 12 per cube, congruent, with dihedral angles of 60 and
// 90 degrees (better than the front's best rule), and cost no step: the
// front's steps per tet are ~2.4 and its time is ~85 % of a run, so a core
// of the domain's volume saves that share of the front.
//
// Cubes of side spacing * h tile the domain's box, and a test grid of
// cells of half their side: a cell is in the core when its box, grown by
// `gap` h, meets no face of the domain's front (the surface), the size
// field at its corners is within `flat` of the largest size, and it lies
// inside the domain (one parity test of three rays per connected set of
// such cells). The core's tets join pairs of face-adjacent cubes: the
// centres of the two cubes with an edge of their common face; a tet is in
// when its box (2 x 2 x 1 cells) is, and when it is neither on a
// non-manifold edge of the boundary nor has three faces on it. The
// boundary faces are handed to the front with the normal into the shell.
#pragma once

#include <array>
#include <vector>

#include "front3d/volume_options.h"
#include "mesh/mesh.h"

namespace mg::front3d {


struct LatticeCore {
  std::vector<Vec3> points;                  // new points (after the domain's own)
  std::vector<std::array<Index, 4>> tets;    // positive; ids: the domain's points, then points
  std::vector<std::array<Index, 3>> front;   // boundary faces, normal into the shell
  long long cubes = 0;
};

// The core of the domain bounded by the closed front `faces` (oriented with
// the domain on the normal side, as the front's faces) with points of m.
// New points are numbered from m.num_points(). Empty if no cube qualifies.
// `threads`: its grid loops side by side (h is called from them); the core
// is the same for any count.
LatticeCore lattice_core(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                         const SizeField3& h, const LatticeOptions& opt, int threads = 1);

}  // namespace mg::front3d
