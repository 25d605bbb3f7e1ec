#include "improve/volume_functional.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// StarTerms::eval4 for power 1 with two places per SSE2 register (lanes
// (q0, q1) and (q2, q3)): each lane does star_tet_term's and
// star_edge_term's operations in their order (IEEE add, mul, div, sqrt
// round the same packed as scalar; contraction is off), so every f and
// gradient has the same bits; only the checks move to the end (issue 18:
// a Gauss-Seidel visit's four gradients were its largest cost). A tet
// that a place inverts clears its lane; a non-finite term (an infinite
// shape, a zero edge) makes that place's sum non-finite, which the end
// check sees as star_tet_term's and star_edge_term's own checks would.
template <class Tet, class Edge>
bool eval4_packed(const std::vector<Tet>& tets, const std::vector<Edge>& edges, double weight,
                  const double (*q)[3], double* f, double (*grad)[3]) {
  const __m128d zero = _mm_setzero_pd();
  __m128d A[2][3], F[2], G[2][3], ok[2];
  for (int h = 0; h < 2; ++h) {
    for (int k = 0; k < 3; ++k) A[h][k] = _mm_set_pd(q[2 * h + 1][k], q[2 * h][k]), G[h][k] = zero;
    F[h] = zero;
    ok[h] = _mm_cmpeq_pd(zero, zero);
  }
  const __m128d norm = _mm_set1_pd(kNorm), six = _mm_set1_pd(6.0), two = _mm_set1_pd(2.0),
                three = _mm_set1_pd(3.0), one_half = _mm_set1_pd(1.5);
  auto d2 = [](const __m128d* a, const __m128d* b) {
    const __m128d x = _mm_sub_pd(a[0], b[0]), y = _mm_sub_pd(a[1], b[1]), z = _mm_sub_pd(a[2], b[2]);
    return _mm_add_pd(_mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y)), _mm_mul_pd(z, z));
  };
  for (const Tet& x : tets) {
    const __m128d b[3] = {_mm_set1_pd(x.b[0]), _mm_set1_pd(x.b[1]), _mm_set1_pd(x.b[2])};
    const __m128d c[3] = {_mm_set1_pd(x.c[0]), _mm_set1_pd(x.c[1]), _mm_set1_pd(x.c[2])};
    const __m128d d[3] = {_mm_set1_pd(x.d[0]), _mm_set1_pd(x.d[1]), _mm_set1_pd(x.d[2])};
    const __m128d bc = _mm_set1_pd(x.bc), bd = _mm_set1_pd(x.bd), cd = _mm_set1_pd(x.cd);
    const __m128d n[3] = {_mm_set1_pd(x.n[0]), _mm_set1_pd(x.n[1]), _mm_set1_pd(x.n[2])};
    for (int h = 0; h < 2; ++h) {
      const __m128d* a = A[h];
      __m128d u[3], v[3], w[3];
      for (int k = 0; k < 3; ++k)
        u[k] = _mm_sub_pd(b[k], a[k]), v[k] = _mm_sub_pd(c[k], a[k]), w[k] = _mm_sub_pd(d[k], a[k]);
      const __m128d c0 = _mm_sub_pd(_mm_mul_pd(v[1], w[2]), _mm_mul_pd(v[2], w[1]));
      const __m128d c1 = _mm_sub_pd(_mm_mul_pd(v[2], w[0]), _mm_mul_pd(v[0], w[2]));
      const __m128d c2 = _mm_sub_pd(_mm_mul_pd(v[0], w[1]), _mm_mul_pd(v[1], w[0]));
      const __m128d v6 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(u[0], c0), _mm_mul_pd(u[1], c1)), _mm_mul_pd(u[2], c2));
      ok[h] = _mm_and_pd(ok[h], _mm_cmpgt_pd(v6, zero));
      const __m128d S = _mm_add_pd(
          _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_add_pd(d2(a, b), d2(a, c)), d2(a, d)), bc), bd), cd);
      const __m128d fp = _mm_div_pd(_mm_mul_pd(_mm_mul_pd(norm, S), _mm_sqrt_pd(S)), _mm_div_pd(v6, six));
      F[h] = _mm_add_pd(F[h], fp);
      for (int k = 0; k < 3; ++k) {
        const __m128d dS = _mm_mul_pd(two, _mm_sub_pd(_mm_sub_pd(_mm_sub_pd(_mm_mul_pd(three, a[k]), b[k]), c[k]), d[k]));
        G[h][k] = _mm_add_pd(G[h][k], _mm_mul_pd(fp, _mm_sub_pd(_mm_div_pd(_mm_mul_pd(one_half, dS), S),
                                                                 _mm_div_pd(n[k], v6))));
      }
    }
  }
  if (weight != 0) {
    const __m128d one = _mm_set1_pd(1.0), wt = _mm_set1_pd(weight);
    __m128d GE[2][3];
    for (int h = 0; h < 2; ++h)
      for (int k = 0; k < 3; ++k) GE[h][k] = zero;
    for (const Edge& e : edges) {
      const __m128d x[3] = {_mm_set1_pd(e.x[0]), _mm_set1_pd(e.x[1]), _mm_set1_pd(e.x[2])};
      const __m128d hh = _mm_set1_pd(e.h);
      for (int h = 0; h < 2; ++h) {
        const __m128d* a = A[h];
        const __m128d l = _mm_sqrt_pd(d2(a, x));
        const __m128d s = _mm_div_pd(_mm_sub_pd(_mm_div_pd(one, hh), _mm_div_pd(hh, _mm_mul_pd(l, l))), l);
        for (int k = 0; k < 3; ++k) GE[h][k] = _mm_add_pd(GE[h][k], _mm_mul_pd(s, _mm_sub_pd(a[k], x[k])));
        F[h] = _mm_add_pd(F[h], _mm_mul_pd(wt, _mm_add_pd(_mm_div_pd(hh, l), _mm_div_pd(l, hh))));
      }
    }
    for (int h = 0; h < 2; ++h)
      for (int k = 0; k < 3; ++k) G[h][k] = _mm_add_pd(G[h][k], _mm_mul_pd(wt, GE[h][k]));
  }
  for (int h = 0; h < 2; ++h) {
    if (_mm_movemask_pd(ok[h]) != 3) return false;
    _mm_storel_pd(&f[2 * h], F[h]);
    _mm_storeh_pd(&f[2 * h + 1], F[h]);
    for (int k = 0; k < 3; ++k) _mm_storel_pd(&grad[2 * h][k], G[h][k]), _mm_storeh_pd(&grad[2 * h + 1][k], G[h][k]);
  }
  for (int j = 0; j < 4; ++j)
    if (!std::isfinite(f[j])) return false;
  return true;
}

// StarTerms::eval without a gradient for power 1 (the line search), two
// tets or two edges per register: each lane as star_tet_term and
// star_edge_term compute it, the sum taken in their order in scalar, the
// checks per term as theirs, so the same value.
template <class Tet, class Edge>
double eval_packed(const std::vector<Tet>& tets, const std::vector<Edge>& edges, double weight, const double* q) {
  const __m128d zero = _mm_setzero_pd(), six = _mm_set1_pd(6.0), norm = _mm_set1_pd(kNorm);
  const __m128d a[3] = {_mm_set1_pd(q[0]), _mm_set1_pd(q[1]), _mm_set1_pd(q[2])};
  auto d2 = [](const __m128d* x, const __m128d* y) {
    const __m128d u = _mm_sub_pd(x[0], y[0]), v = _mm_sub_pd(x[1], y[1]), w = _mm_sub_pd(x[2], y[2]);
    return _mm_add_pd(_mm_add_pd(_mm_mul_pd(u, u), _mm_mul_pd(v, v)), _mm_mul_pd(w, w));
  };
  auto lo_of = [](__m128d x) { return _mm_cvtsd_f64(x); };
  auto hi_of = [](__m128d x) { return _mm_cvtsd_f64(_mm_unpackhi_pd(x, x)); };
  double e = 0;
  size_t i = 0;
  for (; i + 1 < tets.size(); i += 2) {
    const Tet &x = tets[i], &y = tets[i + 1];
    const __m128d b[3] = {_mm_set_pd(y.b[0], x.b[0]), _mm_set_pd(y.b[1], x.b[1]), _mm_set_pd(y.b[2], x.b[2])};
    const __m128d c[3] = {_mm_set_pd(y.c[0], x.c[0]), _mm_set_pd(y.c[1], x.c[1]), _mm_set_pd(y.c[2], x.c[2])};
    const __m128d d[3] = {_mm_set_pd(y.d[0], x.d[0]), _mm_set_pd(y.d[1], x.d[1]), _mm_set_pd(y.d[2], x.d[2])};
    __m128d u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k)
      u[k] = _mm_sub_pd(b[k], a[k]), v[k] = _mm_sub_pd(c[k], a[k]), w[k] = _mm_sub_pd(d[k], a[k]);
    const __m128d c0 = _mm_sub_pd(_mm_mul_pd(v[1], w[2]), _mm_mul_pd(v[2], w[1]));
    const __m128d c1 = _mm_sub_pd(_mm_mul_pd(v[2], w[0]), _mm_mul_pd(v[0], w[2]));
    const __m128d c2 = _mm_sub_pd(_mm_mul_pd(v[0], w[1]), _mm_mul_pd(v[1], w[0]));
    const __m128d v6 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(u[0], c0), _mm_mul_pd(u[1], c1)), _mm_mul_pd(u[2], c2));
    if (_mm_movemask_pd(_mm_cmpgt_pd(v6, zero)) != 3) return kInf;
    const __m128d S = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_add_pd(d2(a, b), d2(a, c)), d2(a, d)),
                                                       _mm_set_pd(y.bc, x.bc)),
                                            _mm_set_pd(y.bd, x.bd)),
                                 _mm_set_pd(y.cd, x.cd));
    const __m128d fp = _mm_div_pd(_mm_mul_pd(_mm_mul_pd(norm, S), _mm_sqrt_pd(S)), _mm_div_pd(v6, six));
    const double f0 = lo_of(fp), f1 = hi_of(fp);
    if (!std::isfinite(f0) || !std::isfinite(f1)) return kInf;
    e += f0;
    e += f1;
  }
  if (i < tets.size()) {
    double fp;
    if (!star_tet_term(q, tets[i], 1.0, fp, nullptr)) return kInf;
    e += fp;
  }
  if (weight != 0) {
    size_t j = 0;
    for (; j + 1 < edges.size(); j += 2) {
      const Edge &x = edges[j], &y = edges[j + 1];
      const __m128d p[3] = {_mm_set_pd(y.x[0], x.x[0]), _mm_set_pd(y.x[1], x.x[1]), _mm_set_pd(y.x[2], x.x[2])};
      const __m128d h = _mm_set_pd(y.h, x.h);
      const __m128d l = _mm_sqrt_pd(d2(a, p));
      const __m128d t = _mm_add_pd(_mm_div_pd(h, l), _mm_div_pd(l, h));
      e += weight * (lo_of(l) > 0 ? lo_of(t) : kInf);
      e += weight * (hi_of(l) > 0 ? hi_of(t) : kInf);
    }
    if (j < edges.size()) e += weight * star_edge_term(q, edges[j], nullptr);
  }
  return e;
}
#endif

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
#if defined(__SSE2__)
  if (!grad && power_ == 1.0) return eval_packed(tets_, edges_, weight_, a);
#endif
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
#if defined(__SSE2__)
  if (power_ == 1.0) return eval4_packed(tets_, edges_, weight_, q, f, grad);
#endif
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
