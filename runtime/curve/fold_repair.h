// Keeping curved elements valid (issue 21): after the mid nodes have been
// moved onto the geometry, every element with a moved mid node must keep a
// positive Jacobian determinant at its nodes and quadrature points
// (mesh/high_order.h: min_*_jacobian_ratio). Where it does not, the mid
// nodes of that element are pulled back towards their straight midpoints by
// bisection (half the displacement per round, none after 6 halvings), until
// every element passes. A straight element always passes (its ratio is 1),
// so this ends within 8 rounds.
#pragma once

#include <string>

#include "mesh/high_order.h"

namespace mg::curve {

// An element passes when its smallest Jacobian ratio (curved determinant
// over the straight one) is above this: positive, with a margin for the
// places between the test points.
inline constexpr double kMinJacobianRatio = 0.05;

struct CurveStats {
  long long mid_nodes = 0;
  long long on_surface = 0;           // projected onto one surface (or a 2D curve)
  long long on_edge = 0;              // projected onto two surfaces
  long long projection_failures = 0;  // Newton failed or went far: left straight
  long long corrected_tets = 0, corrected_triangles = 0;  // had a mid node pulled back
  long long straightened_tets = 0, straightened_triangles = 0;  // of those, ended straight
  long long pulled_back_nodes = 0;    // mid nodes not where the projection put them
  int rounds = 0;                     // bisection rounds
  double min_jacobian_ratio = 1;      // over all curved elements, after the repair
  double volume = 0;                  // 3D: sum of curved tet volumes; 2D: curved area
  long long corrected() const { return corrected_tets + corrected_triangles; }
  long long straightened() const { return straightened_tets + straightened_triangles; }
  std::string to_json() const;
};

// `target` holds the projected positions in so.nodes on entry; on return a
// node is its straight midpoint + s (projected - straight) with s in
// {1, 1/2, ..., 1/64, 0}. Fills the counters from corrected_tets on.
void repair_folds(const Mesh& m, SecondOrder& so, CurveStats& st, double min_ratio = kMinJacobianRatio);

// The smallest Jacobian ratio over all tets (3D) or triangles (2D), and
// the curved volume / area. For the mesher's own check before writing.
double min_jacobian_ratio(const Mesh& m, const SecondOrder& so);
double curved_measure(const Mesh& m, const SecondOrder& so);

}  // namespace mg::curve
