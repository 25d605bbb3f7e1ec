// The smoothing functional of the paper, section 7, in 3D:
//   err = sum_T shape(T)^p + w * sum_e (h/l_e + l_e/h)
// with the scale-free shape(T) = (sum of the six squared edge lengths)^(3/2)
// / (72 sqrt(3) volume): 1 for the regular tet, +inf as a tet flattens (the
// 3D analogue of circumference^2 / area of plane_functional), so a
// minimiser never flattens one (the exact orientation test guards the rest).
// Value and gradient are computed element by element. h of an edge is the
// mean of the sizes at its end points, taken once per sweep (node_sizes).
#pragma once

#include <vector>

#include "improve/size_at.h"
#include "improve/volume_data.h"

namespace mg::improve {

struct VolumeFunctionalOptions {
  double shape_power = 1.0;  // p >= 1: weights the worst tets more
  double edge_weight = 0.3;  // w; 0 drops the edge-length term
};

// shape(a, b, c, d)^p; +inf if the floating volume is <= 0.
double tet_shape(const double* a, const double* b, const double* c, const double* d, double power);
// Adds d shape^p / d a to g[0..2]; returns the value (+inf, g untouched, if
// the volume is <= 0). (a, b, c, d) positively oriented.
double tet_shape_grad_a(const double* a, const double* b, const double* c, const double* d, double power,
                        double* g);
// h/l + l/h of edge a-b; the _grad_a form adds its gradient w.r.t. a to g.
double edge_term(const double* a, const double* b, double h);
double edge_term_grad_a(const double* a, const double* b, double h, double* g);

// h at every point (0 for points in no tet).
std::vector<double> node_sizes(const VolumeData& d, const SizeAt& h);
// err of the whole mesh (each edge once). node_h may be empty if w == 0.
double total_functional(const VolumeData& d, const std::vector<double>& node_h, const VolumeFunctionalOptions& o);
// The part of err that depends on point p, with p at q: its star's tets and
// the edges from p (nbrs: p's neighbours). grad (if not null) gets d/dq.
double star_functional(const VolumeData& d, const std::vector<Index>& nbrs, const std::vector<double>& node_h,
                       const VolumeFunctionalOptions& o, Index p, const double* q, double* grad);
// neighbours(d, p, out): volume_data.h.

// star_functional of one point p at many places q while every other point
// stays where it is (a Gauss-Seidel visit, issue 18): what does not depend
// on q (the corners opposite p, the normals of the faces opposite p, their
// squared edges, the edge sizes) is taken once. eval gives the same bits as
// star_functional: the same operations in the same order.
class StarTerms {
 public:
  void build(const VolumeData& d, const std::vector<Index>& nbrs, const std::vector<double>& node_h,
             const VolumeFunctionalOptions& o, Index p);
  double eval(const double* q, double* grad) const;
  // eval(q[j], grad[j]) for j = 0..3 in one sweep over the star (a Newton
  // step's gradient and its three differences); false, with f and grad
  // undefined, if any of them is not finite.
  bool eval4(const double (*q)[3], double* f, double (*grad)[3]) const;

 private:
  struct Tet {
    const double *b, *c, *d;  // p's star tet as (p, b, c, d), positively oriented
    double n[3];              // -(c - b) x (d - b) = 6 dV/dp
    double bc, bd, cd;        // squared lengths of the edges opposite p
  };
  struct Edge {
    const double* x;
    double h;
  };
  std::vector<Tet> tets_;
  std::vector<Edge> edges_;
  double power_ = 1, weight_ = 0;
};

}  // namespace mg::improve
