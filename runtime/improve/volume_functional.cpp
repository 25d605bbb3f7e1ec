#include "improve/volume_functional.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mg::improve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNorm = 1.0 / (72.0 * std::sqrt(3.0));

inline double d2(const double* a, const double* b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

// 6 V for (a, b, c, d), and if n is given: -(c-b) x (d-b) = 6 dV/da.
inline double vol6(const double* a, const double* b, const double* c, const double* d, double* n) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double r = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
                   u[2] * (v[0] * w[1] - v[1] * w[0]);
  if (n) {
    const double e[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
    const double f[3] = {d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    n[0] = -(e[1] * f[2] - e[2] * f[1]);
    n[1] = -(e[2] * f[0] - e[0] * f[2]);
    n[2] = -(e[0] * f[1] - e[1] * f[0]);
  }
  return r;
}

inline double sum_l2(const double* a, const double* b, const double* c, const double* d) {
  return d2(a, b) + d2(a, c) + d2(a, d) + d2(b, c) + d2(b, d) + d2(c, d);
}


// One tet's term of StarTerms at a (eval and eval4 share it, so both give
// the same bits): tet_shape(a, b, c, d)^power in fp, its gradient in a
// added to g if g; false if a inverts the tet or the term is not finite.
template <class Tet>
inline bool star_tet_term(const double* a, const Tet& x, double power, double& fp, double* g) {
  const double *b = x.b, *c = x.c, *d = x.d;
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double v6 = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
                    u[2] * (v[0] * w[1] - v[1] * w[0]);
  if (!(v6 > 0)) return false;
  const double S = d2(a, b) + d2(a, c) + d2(a, d) + x.bc + x.bd + x.cd;
  const double f = kNorm * S * std::sqrt(S) / (v6 / 6.0);
  fp = power == 1.0 ? f : std::pow(f, power);
  if (g) {
    const double s = power * fp;
    for (int k = 0; k < 3; ++k) {
      const double dS = 2.0 * (3.0 * a[k] - b[k] - c[k] - d[k]);
      g[k] += s * (1.5 * dS / S - x.n[k] / v6);
    }
  }
  return std::isfinite(fp);
}

// One edge's term h/l + l/h at a, its gradient in a added to g if g.
template <class Edge>
inline double star_edge_term(const double* a, const Edge& x, double* g) {
  const double h = x.h;
  const double l = std::sqrt(d2(a, x.x));
  if (!(l > 0)) return kInf;
  if (g) {
    const double s = (1.0 / h - h / (l * l)) / l;
    for (int k = 0; k < 3; ++k) g[k] += s * (a[k] - x.x[k]);
  }
  return h / l + l / h;
}

}  // namespace

double tet_shape(const double* a, const double* b, const double* c, const double* d, double power) {
  const double v6 = vol6(a, b, c, d, nullptr);
  if (!(v6 > 0)) return kInf;
  const double S = sum_l2(a, b, c, d);
  const double f = kNorm * S * std::sqrt(S) / (v6 / 6.0);
  return power == 1.0 ? f : std::pow(f, power);
}

double tet_shape_grad_a(const double* a, const double* b, const double* c, const double* d, double power,
                        double* g) {
  double n[3];
  const double v6 = vol6(a, b, c, d, n);
  if (!(v6 > 0)) return kInf;
  const double S = sum_l2(a, b, c, d);
  const double f = kNorm * S * std::sqrt(S) / (v6 / 6.0);
  // d f = f (1.5 dS / S - dV / V); dS/da = 2 (3a - b - c - d), dV/da = n / 6.
  const double fp = power == 1.0 ? f : std::pow(f, power);
  const double s = power * fp;  // d(f^p) = p f^p (d f / f)
  for (int k = 0; k < 3; ++k) {
    const double dS = 2.0 * (3.0 * a[k] - b[k] - c[k] - d[k]);
    g[k] += s * (1.5 * dS / S - n[k] / v6);
  }
  return fp;
}

double edge_term(const double* a, const double* b, double h) {
  const double l = std::sqrt(d2(a, b));
  if (!(l > 0)) return kInf;
  return h / l + l / h;
}

double edge_term_grad_a(const double* a, const double* b, double h, double* g) {
  const double l = std::sqrt(d2(a, b));
  if (!(l > 0)) return kInf;
  const double s = (1.0 / h - h / (l * l)) / l;
  for (int k = 0; k < 3; ++k) g[k] += s * (a[k] - b[k]);
  return h / l + l / h;
}

std::vector<double> node_sizes(const VolumeData& d, const SizeAt& h) {
  std::vector<double> out(size_t(d.num_points()), 0.0);
  for (Index p = 0; p < d.num_points(); ++p)
    if (!d.star[size_t(p)].empty()) out[size_t(p)] = h(Vec3{d.p(p)[0], d.p(p)[1], d.p(p)[2]});
  return out;
}

double total_functional(const VolumeData& d, const std::vector<double>& node_h, const VolumeFunctionalOptions& o) {
  double e = 0;
  for (Index i = 0; i < d.num_slots(); ++i) {
    if (!d.alive[size_t(i)]) continue;
    const TetV& v = d.t(i);
    e += tet_shape(d.p(v[0]), d.p(v[1]), d.p(v[2]), d.p(v[3]), o.shape_power);
  }
  if (o.edge_weight == 0) return e;
  std::vector<Index> nb;
  for (Index p = 0; p < d.num_points(); ++p) {
    neighbours(d, p, nb);
    for (Index q : nb)
      if (q > p) e += o.edge_weight * edge_term(d.p(p), d.p(q), 0.5 * (node_h[size_t(p)] + node_h[size_t(q)]));
  }
  return e;
}

double star_functional(const VolumeData& d, const std::vector<Index>& nbrs, const std::vector<double>& node_h,
                       const VolumeFunctionalOptions& o, Index p, const double* q, double* grad) {
  double e = 0;
  if (grad) grad[0] = grad[1] = grad[2] = 0;
  for (Index t : d.star[size_t(p)]) {
    const TetV& v = d.t(t);
    // An even permutation of v with p first keeps the orientation.
    const double *a = q, *b, *c, *dd;
    auto P = [&](int k) { return d.p(v[size_t(k)]); };
    if (v[0] == p) b = P(1), c = P(2), dd = P(3);
    else if (v[1] == p) b = P(0), c = P(3), dd = P(2);
    else if (v[2] == p) b = P(3), c = P(0), dd = P(1);
    else b = P(2), c = P(1), dd = P(0);
    const double s = grad ? tet_shape_grad_a(a, b, c, dd, o.shape_power, grad) : tet_shape(a, b, c, dd, o.shape_power);
    if (!std::isfinite(s)) return kInf;
    e += s;
  }
  if (o.edge_weight != 0) {
    double ge[3] = {0, 0, 0};
    for (Index n : nbrs) {
      const double h = 0.5 * (node_h[size_t(p)] + node_h[size_t(n)]);
      e += o.edge_weight * (grad ? edge_term_grad_a(q, d.p(n), h, ge) : edge_term(q, d.p(n), h));
    }
    if (grad)
      for (int k = 0; k < 3; ++k) grad[k] += o.edge_weight * ge[k];
  }
  return e;
}

void StarTerms::build(const VolumeData& d, const std::vector<Index>& nbrs, const std::vector<double>& node_h,
                      const VolumeFunctionalOptions& o, Index p) {
  power_ = o.shape_power;
  weight_ = o.edge_weight;
  tets_.clear();
  edges_.clear();
  for (Index t : d.star[size_t(p)]) {
    const TetV& v = d.t(t);
    Tet x;
    // The even permutation of star_functional.
    auto P = [&](int k) { return d.p(v[size_t(k)]); };
    if (v[0] == p) x.b = P(1), x.c = P(2), x.d = P(3);
    else if (v[1] == p) x.b = P(0), x.c = P(3), x.d = P(2);
    else if (v[2] == p) x.b = P(3), x.c = P(0), x.d = P(1);
    else x.b = P(2), x.c = P(1), x.d = P(0);
    const double *b = x.b, *c = x.c, *dd = x.d;
    // As vol6 and sum_l2 compute them.
    const double e[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
    const double f[3] = {dd[0] - b[0], dd[1] - b[1], dd[2] - b[2]};
    x.n[0] = -(e[1] * f[2] - e[2] * f[1]);
    x.n[1] = -(e[2] * f[0] - e[0] * f[2]);
    x.n[2] = -(e[0] * f[1] - e[1] * f[0]);
    x.bc = d2(b, c), x.bd = d2(b, dd), x.cd = d2(c, dd);
    tets_.push_back(x);
  }
  if (weight_ != 0)
    for (Index n : nbrs) edges_.push_back({d.p(n), 0.5 * (node_h[size_t(p)] + node_h[size_t(n)])});
}

double StarTerms::eval(const double* a, double* grad) const {
  double e = 0;
  if (grad) grad[0] = grad[1] = grad[2] = 0;
  for (const Tet& x : tets_) {
    double fp;
    if (!star_tet_term(a, x, power_, fp, grad)) return kInf;
    e += fp;
  }
  if (weight_ != 0) {
    double ge[3] = {0, 0, 0};
    for (const Edge& x : edges_) e += weight_ * star_edge_term(a, x, grad ? ge : nullptr);
    if (grad)
      for (int k = 0; k < 3; ++k) grad[k] += weight_ * ge[k];
  }
  return e;
}

bool StarTerms::eval4(const double (*q)[3], double* f, double (*grad)[3]) const {
  for (int j = 0; j < 4; ++j) f[j] = 0, grad[j][0] = grad[j][1] = grad[j][2] = 0;
  for (const Tet& x : tets_)
    for (int j = 0; j < 4; ++j) {
      double fp;
      if (!star_tet_term(q[j], x, power_, fp, grad[j])) return false;
      f[j] += fp;
    }
  if (weight_ != 0) {
    double ge[4][3] = {};
    for (const Edge& x : edges_)
      for (int j = 0; j < 4; ++j) f[j] += weight_ * star_edge_term(q[j], x, ge[j]);
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) grad[j][k] += weight_ * ge[j][k];
  }
  for (int j = 0; j < 4; ++j)
    if (!std::isfinite(f[j])) return false;
  return true;
}

}  // namespace mg::improve
