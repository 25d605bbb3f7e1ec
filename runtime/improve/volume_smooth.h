// Node smoothing of a tet mesh (paper, section 7, in 3D): minimisation of
// err = sum_T shape(T)^p + w sum_e (h/l + l/h) (volume_functional.h), point
// by point (Gauss-Seidel) or simultaneously on plain element data (Jacobi).
// Fixed points never move; a move is kept only if every tet of the moved
// point's star stays positive by the exact pred::orient3d, so no tet ever
// inverts.
#pragma once

#include <vector>

#include "improve/volume_data.h"
#include "improve/volume_functional.h"

namespace mg::improve {

struct VolumeSmoothOptions {
  VolumeFunctionalOptions functional;
  TetMeasure measure = TetMeasure::MinSinDihedral;
  // A move may lower the worst measure of the touched tets only while it
  // stays >= this floor: new_min >= min(old_min, floor).
  double quality_floor = 0.5;
  int line_search_steps = 8;   // halvings of the step before giving up on a point
  int newton_steps = 4;        // Newton steps per point and pass (while err falls by > 0.1%)
  double jacobi_damping = 0.5;
  int jacobi_backoff_rounds = 6;  // halvings of a point's Jacobi step before it stays
};

// One Gauss-Seidel pass: for every free point Newton steps on its local
// err (Hessian by differences of the element-wise gradient; steepest descent
// scaled by the local size where it is not positive definite), with
// backtracking until err falls, the star is positive and the floor holds.
// Returns the number of points moved.
long long smooth_gauss_seidel(VolumeData& d, const std::vector<double>& node_h, const VolumeSmoothOptions& o);

// One Jacobi pass on element data only (no stars, no neighbours): a loop
// over the tets accumulates at every free point the gradient of err (each
// tet carries its six edges with weight w / 5: an interior edge of a good
// tet mesh lies in about five tets) and a diagonal Hessian estimate
// (4/3) p shape^p / h_k^2 per tet, h_k the height of the point over its
// opposite face (exact for the regular tet, and growing like the 1/V
// barrier as a tet flattens), + 2 w / (5 h^2) per edge; then all free
// points move at once by -damping * g / H. Tets that became non-positive, or fell below min(old, floor), make
// their points' steps halve (back-off) until none is left. Returns the
// number of points moved.
long long smooth_jacobi(VolumeData& d, const std::vector<double>& node_h, const VolumeSmoothOptions& o);

// Max-min polishing: every free point with a tet of its star below `below`
// (measure) does a compass search (the six axis directions, step from a
// fifth of the local edge length down by halves) that only accepts moves
// raising the smallest measure of its star, with the star positive by the
// exact orient3d. Aims at the worst tets directly, which the sum in err
// does not. Returns the number of points moved.
long long polish_worst(VolumeData& d, const VolumeSmoothOptions& o, double below);

}  // namespace mg::improve
