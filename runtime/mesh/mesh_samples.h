// Small constructed meshes with known counts and volumes, for tests and
// demonstrations of the writers and the checker.
#pragma once

#include "mesh/mesh.h"

namespace mg::samples {

// Unit cube [0,1]^3 cut into 5 tets (one central, four corners); 12 surface
// triangles, one face descriptor per cube side (surface = bc = 1..6, domain 1).
Mesh cube5();
// Unit cube cut into 6 tets around the diagonal (0,0,0)-(1,1,1).
Mesh cube6();
// The block [0,2]x[0,1]x[0,1] as two unit cubes of 6 tets each: domain 1
// (x < 1, named "left") and domain 2 (x > 1, "right"); the interface x = 1
// is one face descriptor (domain_in 1, domain_out 2), its normals along +x.
Mesh two_domain_block();
// The regular tet with unit edges and its 4 boundary triangles.
Mesh regular_tet();
// The unit cube as n^3 cells of 6 tets each (6 n^3 tets), with the interior
// points moved by up to `jitter` * (1/n) per coordinate (pseudo-random from
// `seed`; jitter <= 0.1 keeps every tet positive). For larger tests.
Mesh grid_cube(int n, double jitter = 0, unsigned seed = 1);
// 2D: the unit square cut into n x n squares of two ccw triangles each,
// domain 1, with boundary segments bc 1..4 (bottom, right, top, left).
Mesh unit_square(int n);
// 2D: [0,2]x[0,1] as domain 1 (x < 1) and domain 2 (x > 1), n x n cells per
// unit square, with an interface segment chain at x = 1 (bc 5).
Mesh two_domain_rectangle(int n);

// Adds the boundary triangles of the tets of m: a face with a tet on one
// side only, or with tets of different domains on its sides. Each gets the
// face descriptor (surface s, bc s, in, out) where s = surface_of(normal,
// centroid) is a caller's classification; interfaces get the lower domain
// as domain_in. Normals follow the convention in mesh.h.
template <class F>
void add_boundary_triangles(Mesh& m, F surface_of);

}  // namespace mg::samples

#include "mesh/mesh_samples_impl.h"
