// 2D mesh improvement (paper, section 7; issue 3): edge swapping and point
// smoothing of a finished plane mesh, each step switchable and repeatable.
// Boundary points (segment ends, unshared edges, points between domains)
// stay fixed; no step ever inverts a triangle (every move and every swap is
// accepted only if the exact orient2d of all touched triangles is positive).
//
//   mg::improve::PlaneImproveOptions opt;   // opt.sweeps = 3
//   auto st = mg::improve::improve_plane(mesh, [&](double x, double y, int dom) { return h(x, y); }, opt);
//   // st.min_angle_before, st.min_angle_after, st.functional_before, ...
#pragma once

#include <functional>
#include <string>

#include "improve/plane_functional.h"
#include "improve/plane_swap.h"
#include "mesh/mesh.h"

namespace mg::improve {

struct PlaneImproveOptions {
  int sweeps = 3;               // the program's --optimize-steps; 0 = off
  // The steps of one sweep, in this order:
  bool swap_valence = true;     // swaps towards valence six (repeated passes)
  bool swap_angle = true;       // max-min angle swaps (repeated passes)
  bool laplace = false;         // one Gauss-Seidel Laplace sweep
  bool jacobi = false;          // one Jacobi Laplace sweep
  bool optimize = true;         // node-wise minimisation of err
  // More passes per sweep gained little on the shipped examples (min angle
  // within 1 degree) at 2-3 times the cost.
  // polish_below 45 (was 34) lifts channel/notched_plate/lens above
  // Netgen's min angle for ~17% more instructions.
  bool polish = true;           // min-angle polishing of the worst stars
  double polish_below = 45.0;   // ... of points with a triangle below this (degrees)
  int optimize_passes = 1;      // passes of the minimisation per sweep
  int swap_passes = 3;          // at most this many passes per swap step
  // If not empty, the steps of one sweep instead of the flags above, one
  // letter each, in order and repeatable: v (valence swaps), a (angle swaps),
  // l (Gauss-Seidel Laplace), j (Jacobi Laplace), o (minimisation of err),
  // m (min-angle polishing). E.g. "aoaoa". Without it a final angle-swap step follows the sweeps.
  std::string sequence;
  double jacobi_damping = 0.5;
  FunctionalOptions functional{ShapeTerm::ScaleFree, 1.0, 0.3};  // err's form, edge-length weight
  SwapOptions swap;
};

struct PlaneImproveStats {
  double functional_before = 0, functional_after = 0;  // err (with the options' form)
  double min_angle_before = 0, min_angle_after = 0;    // degrees
  long long valence_defect_before = 0, valence_defect_after = 0;
  long long moves = 0;      // accepted point moves, all steps
  long long swaps = 0;      // accepted edge swaps
  int sweeps = 0;
};

PlaneImproveStats improve_plane(Mesh& m, const PlaneSizeFunction& h, const PlaneImproveOptions& o = {});
// With one size function for all domains.
PlaneImproveStats improve_plane(Mesh& m, const std::function<double(double, double)>& h,
                                const PlaneImproveOptions& o = {});

}  // namespace mg::improve
