// Surface mesh improvement (paper, section 7; issue 5 "Surface
// improvement"): the 2D steps of plane_improve carried to the surface
// triangles of a 3D mesh. Every point works in the tangent plane of its
// surface (paper, section 5.1: "the local system spans the tangential
// plane"), and every moved point is projected back onto its surface.
//
//   auto st = mg::improve::improve_surface(mesh, fixed,
//       [&](int face, mg::Vec3& p) { /* Newton onto face's surface */ return normal; },
//       [&](const mg::Vec3& p) { return h(p); });
//   // st.min_angle_before, st.min_angle_after, st.swaps, st.moves, ...
//
// Rules every step keeps:
// - fixed[p] != 0 never moves, nor a point of triangles of two face
//   descriptors, nor a point whose star is not one closed fan of
//   consistently oriented triangles (open or non-manifold spots);
// - an edge that is a mesh segment is never swapped; a swap joins two
//   triangles of one face descriptor, only between points whose stars are
//   one fan each, never creates an edge that exists already, and only where
//   the quadrilateral is nearly coplanar relative to its size, so the
//   topology stays a closed manifold wherever it was one;
// - a move or swap is accepted only if every touched triangle stays
//   positive in the tangent plane (exact pred::orient2d of the projected
//   star), its normal keeps pointing along the surface normals at its
//   corners (cosine >= min(before, min_normal_cos)), and it does not
//   degenerate.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "improve/plane_functional.h"
#include "mesh/mesh.h"

namespace mg::improve {

// Moves p onto the surface of face descriptor `face` (Newton, machine
// precision) and returns the unit normal there, oriented like the normals
// (b-a)x(c-a) of that face's triangles.
using FaceProjector = std::function<Vec3(int face, Vec3& p)>;
// Mesh size at p (for the edge term h/l + l/h).
using SizeAt = std::function<double(const Vec3& p)>;

struct SurfaceImproveOptions {
  int sweeps = 3;
  bool smooth = true;           // the point moves of a sweep (optimize, polish, laplace below)
  bool swap = true;             // the edge swaps of a sweep (valence, angle)
  // Steps of one sweep, in this order (only those of an enabled group):
  bool swap_valence = true;     // towards valence six
  bool swap_angle = true;       // max-min angle swaps
  bool laplace = false;         // Laplace in the tangent plane (Gauss-Seidel)
  bool optimize = true;         // node-wise minimisation of err in the tangent plane
  bool polish = true;           // min-angle compass search of the worst stars
  double polish_below = 45.0;   // ... of points with a triangle below this (degrees)
  int swap_passes = 3;          // at most this many passes per swap step
  // If not empty, the steps of one sweep instead of the flags above, one
  // letter each, in order and repeatable: v (valence swaps), a (angle
  // swaps), l (Laplace), o (minimisation of err), m (min-angle polishing).
  // Without it a final angle-swap step follows the sweeps.
  std::string sequence;
  FunctionalOptions functional{ShapeTerm::ScaleFree, 1.0, 0.3};  // err: shape + w (h/l + l/h)
  // A swap is done only if the quadrilateral a, b, c, e of the two
  // triangles is nearly coplanar relative to its size: the diagonals ab and
  // ce pass within this fraction of the longer one of each other (measured
  // as 6 vol(a,b,c,e) / (|ab| |ce| max(|ab|, |ce|))). The swap moves the
  // surface by about that distance, so it does not leave the surface and
  // never swaps across a crease. On a sphere of radius R, quads of size l
  // measure at most about l / (8 R).
  double max_swap_gap = 0.1;
  // Touched triangles keep (unit normal . surface normal at each corner) >=
  // min(this, its value before the step).
  double min_normal_cos = 0.8;
  // Valence swaps keep the pair's smaller min angle >= min(before, this).
  double valence_angle_floor = 25.0;
  // Angle swaps that raise the valence defect only for pairs with a min
  // angle below this (degrees); better angles elsewhere come from moves.
  double angle_swap_valence_guard = 20.0;
  // The point moves of the faces side by side (surface_smooth.h; the swaps
  // stay on one thread: a swap changes the valence of edge points that
  // other faces' swaps read). The mesh is the same for any count.
  int threads = 1;
};

struct SurfaceImproveStats {
  double min_angle_before = 0, min_angle_after = 0;    // degrees, all triangles
  double functional_before = 0, functional_after = 0;  // err with the options' form
  double min_normal_cos_before = 0, min_normal_cos_after = 0;  // smallest corner alignment
  long long valence_defect_before = 0, valence_defect_after = 0;
  long long swaps = 0, moves = 0;
  int sweeps = 0;
};

// fixed has one entry per point (a shorter vector counts missing entries as
// not fixed). Triangle::face indexes the face descriptors passed to project.
SurfaceImproveStats improve_surface(Mesh& m, const std::vector<char>& fixed, const FaceProjector& project,
                                    const SizeAt& h, const SurfaceImproveOptions& opt = {});

}  // namespace mg::improve
