// The smoothing functional of the paper, section 7:
//   err = sum_T shape(T) + w * sum_e (h/l_e + l_e/h)
// with shape(T) = circumference/area (the paper's, for graded meshes) or its
// scale-free form circumference^2 / (12 sqrt(3) area) (1 for the equilateral
// triangle, independent of the triangle's size), optionally raised to a
// power p >= 1 to weight the worst triangles more. Both terms and their
// gradients with respect to a point are computed element by element; shape
// goes to infinity as a triangle degenerates, so a minimiser never flattens
// one (the exact orientation test guards the rest).
// h of an edge is the mean of the sizes at its end points, taken once per
// sweep (node_sizes) and frozen while a point moves.
#pragma once

#include <functional>
#include <vector>

#include "improve/plane_data.h"

namespace mg::improve {

// Mesh size at (x, y) in the given domain.
using PlaneSizeFunction = std::function<double(double x, double y, int domain)>;

enum class ShapeTerm {
  Paper,      // circumference / area
  ScaleFree,  // circumference^2 / (12 sqrt(3) area)
};

struct FunctionalOptions {
  ShapeTerm shape = ShapeTerm::ScaleFree;
  double shape_power = 1.0;  // p: shape(T)^p
  double edge_weight = 0.0;  // w; 0 drops the edge-length term
};

// shape(a, b, c)^p for a ccw triangle; +inf if its (floating) area is <= 0.
double shape_value(const double* a, const double* b, const double* c, const FunctionalOptions& o);
// Adds d shape^p / d a to g[0..1]; returns the value (+inf, g untouched, if
// the area is <= 0).
double shape_grad_a(const double* a, const double* b, const double* c, const FunctionalOptions& o,
                    double* g);
// h/l + l/h of the edge a-b, and its gradient with respect to a (added to g).
double edge_value(const double* a, const double* b, double h);
double edge_grad_a(const double* a, const double* b, double h, double* g);

// h at every point (for a point between domains, the smallest of its
// domains'); 0 for points in no triangle.
std::vector<double> node_sizes(const PlaneData& d, const PlaneTopology& topo, const PlaneSizeFunction& h);

// err of the whole mesh (each edge once). node_h may be empty if
// o.edge_weight == 0.
double total_functional(const PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                        const FunctionalOptions& o);
// The part of err that depends on point p, with p placed at q: its star's
// triangles and the edges from p. If grad is not null it receives d/dq.
// Only for points whose star is closed (not fixed).
double star_functional(const PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                       const FunctionalOptions& o, Index p, const double* q, double* grad);

}  // namespace mg::improve
