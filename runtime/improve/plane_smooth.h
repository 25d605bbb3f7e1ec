// Point moves of the 2D improvement (paper, section 7): Laplacian smoothing
// in its Gauss-Seidel and Jacobi forms, and node-wise minimisation of the
// functional of plane_functional.h. Fixed points never move, and every move
// is accepted only if all triangles it touches stay positively oriented by
// the exact orient2d (geom/predicates.h), so no step inverts an element.
#pragma once

#include <vector>

#include "improve/plane_data.h"
#include "improve/plane_functional.h"

namespace mg::improve {

// Laplace's own functional: E = 1/2 sum_T sum_{edges ij of T} |x_i - x_j|^2
// (interior edges count twice). A Gauss-Seidel step minimises E exactly in
// one point (the centre of its neighbours); a Jacobi step with damping in
// (0, 1) lowers E for any subset of points moved (L <= 2D, Gershgorin).
double spring_energy(const PlaneData& d);

// One Gauss-Seidel sweep: each free point in turn moves to the centre of its
// neighbours; if that inverts a triangle the step is halved (up to 4 times),
// else the point stays. Returns the number of points moved.
long long laplace_gauss_seidel(PlaneData& d, const PlaneTopology& topo);

// One Jacobi sweep on plain element data (no point neighbours): the defect
// (centre of the neighbours minus the point, accumulated triangle by
// triangle) for all points, then the simultaneous correction x += damping *
// defect. Points of a triangle that the correction inverts get their step
// halved (up to 4 times, then they stay), until no triangle is inverted.
// Returns the number of points moved.
long long laplace_jacobi(PlaneData& d, double damping = 0.5);

// One sweep of node-wise minimisation of err: for each free point a Newton
// step on its star's functional (Hessian by differences of the analytic
// gradient; steepest descent where it is not positive definite), with a
// backtracking line search that accepts the first point that lowers err and
// keeps the star valid. Returns the number of points moved.
long long optimize_points(PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                          const FunctionalOptions& o);

// One sweep of min-angle polishing: every free point whose star has a
// triangle with a minimum angle below `below` degrees moves, by a compass
// search (8 directions, step halved on failure), to where the smallest
// angle of its star is largest. The minimisation of err averages over the
// triangles and can leave a single poor triangle in strongly graded meshes;
// this step works on the worst one directly. A move is accepted only if it
// raises the star's smallest angle and keeps the star valid, so the mesh's
// minimum angle never falls. Returns the number of points moved.
long long polish_min_angle(PlaneData& d, const PlaneTopology& topo, double below = 34.0);

}  // namespace mg::improve
