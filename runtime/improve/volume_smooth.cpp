#include "improve/volume_smooth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mg::improve {
namespace {

double tet_volume6(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// |(b - a) x (c - a)|^2 = (2 area)^2.
double face_area2(const double* a, const double* b, const double* c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
}

// Smallest measure of p's star with p at q; or, as soon as some tet's is
// <= `enough`, that one (the caller then rejects q whatever the rest are:
// most candidates of a search fail on one tet). The search starts at star
// position `first` and leaves there the tet that stopped it, which is
// likely to stop the next candidate too. each[i] gets the measure of star
// tet i (all of them if nothing stopped the search: then they are what
// the cache would compute once p is at q).
double star_measure_with(const VolumeData& d, Index p, const double* q, TetMeasure m, double enough, size_t& first,
                         std::vector<double>& each) {
  const std::vector<Index>& star = d.star[size_t(p)];
  const size_t n = star.size();
  if (first >= n) first = 0;
  if (each.size() < n) each.resize(n);
  double lo = 1e300;
  for (size_t i = 0, j = first; i < n; ++i, j = j + 1 == n ? 0 : j + 1) {
    const TetV& v = d.t(star[j]);
    const double* c[4];
    for (int k = 0; k < 4; ++k) c[k] = v[size_t(k)] == p ? q : d.p(v[size_t(k)]);
    each[j] = tet_measure(c[0], c[1], c[2], c[3], m);
    lo = std::min(lo, each[j]);
    if (lo <= enough) {
      first = j;
      break;
    }
  }
  return lo;
}

// Solves H x = r for a symmetric 3x3 H by Cholesky; false if H is not
// (numerically) positive definite.
bool solve_spd(const double H[3][3], const double* r, double* x) {
  double L[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) {
      double s = H[i][j];
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      if (i == j) {
        if (!(s > 1e-12 * std::abs(H[i][i]))) return false;
        L[i][i] = std::sqrt(s);
      } else {
        L[i][j] = s / L[j][j];
      }
    }
  double y[3];
  for (int i = 0; i < 3; ++i) {
    double s = r[i];
    for (int k = 0; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s / L[i][i];
  }
  for (int i = 2; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < 3; ++k) s -= L[k][i] * x[k];
    x[i] = s / L[i][i];
  }
  return true;
}

}  // namespace

namespace {

// One Newton step with backtracking for point p (see smooth_gauss_seidel);
// true if p moved, from local err f0 to f1; m_cur is the star's worst
// measure at p (NaN: not known yet), updated.
bool newton_move(VolumeData& d, Index p, const StarTerms& star, const VolumeSmoothOptions& o, double len, double& f0,
                 double& f1, double& m_cur, std::vector<double>& each) {
  const double q0[3] = {d.p(p)[0], d.p(p)[1], d.p(p)[2]};
  // The gradient at q0 and, for the Hessian by forward differences, at q0
  // moved by eps along each axis (all four in one sweep over the star; any
  // of them not finite gives up the point, as one at a time did).
  const double eps = 1e-6 * len;
  double qs[4][3], fs[4], gs[4][3];
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 3; ++k) qs[j][k] = q0[k];
  for (int k = 0; k < 3; ++k) qs[k + 1][k] += eps;
  if (!star.eval4(qs, fs, gs)) return false;
  f0 = fs[0];
  const double* g = gs[0];
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(gn > 0)) return false;
  double H[3][3];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) H[i][k] = (gs[k + 1][i] - g[i]) / eps;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) H[i][j] = H[j][i] = 0.5 * (H[i][j] + H[j][i]);
  double dir[3];
  const double mg[3] = {-g[0], -g[1], -g[2]};
  if (!solve_spd(H, mg, dir) || dir[0] * g[0] + dir[1] * g[1] + dir[2] * g[2] >= 0)
    for (int k = 0; k < 3; ++k) dir[k] = -0.1 * len * g[k] / gn;
  // No step longer than a third of the local edge length.
  const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (dn > len / 3)
    for (int k = 0; k < 3; ++k) dir[k] *= len / 3 / dn;
  // The star's worst measure at p (m_cur, NaN if not known yet: it is
  // needed only once a candidate lowers err).
  double need = std::numeric_limits<double>::quiet_NaN();
  size_t first = 0;
  double step = 1;
  for (int s = 0; s < o.line_search_steps; ++s, step *= 0.5) {
    const double q[3] = {q0[0] + step * dir[0], q0[1] + step * dir[1], q0[2] + step * dir[2]};
    if (q[0] == q0[0] && q[1] == q0[1] && q[2] == q0[2]) break;
    const double f = star.eval(q, nullptr);
    if (!(f < f0)) continue;
    if (!(m_cur == m_cur)) m_cur = d.star_measure(p, o.measure);
    if (!(need == need)) need = std::min(m_cur, o.quality_floor);
    // Below `need` is a rejection: the search may stop at the first such tet.
    const double mq = star_measure_with(d, p, q, o.measure, std::nextafter(need, -1e300), first, each);
    if (mq < need) continue;
    if (!star_valid_with(d, p, q)) continue;
    for (int k = 0; k < 3; ++k) d.p(p)[k] = q[k];
    d.moved(p, o.measure, each.data());  // nothing stopped the measures: all of them
    f1 = f;
    m_cur = mq;
    return true;
  }
  return false;
}

}  // namespace

long long smooth_gauss_seidel(VolumeData& d, const std::vector<double>& node_h, const VolumeSmoothOptions& o) {
  long long moved = 0;
  StarTerms star;
  std::vector<double> each;
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || d.is_settled(p) || d.star[size_t(p)].empty() || d.is_calm(p, kCalmSmooth)) continue;
    const std::vector<Index>& nb = d.neighbours_of(p);  // p's visit changes no star
    const double* x0 = d.p(p);
    double len = 0;
    for (Index n : nb) {
      const double* x = d.p(n);
      len += std::sqrt((x[0] - x0[0]) * (x[0] - x0[0]) + (x[1] - x0[1]) * (x[1] - x0[1]) +
                       (x[2] - x0[2]) * (x[2] - x0[2]));
    }
    len /= double(nb.size());
    if (!(len > 0)) continue;
    // Only p moves during its visit: what the others give is taken once.
    star.build(d, nb, node_h, o.functional, p);
    // Newton steps while err falls by more than a per mille.
    bool any = false;
    double m_cur = std::numeric_limits<double>::quiet_NaN();
    for (int it = 0; it < o.newton_steps; ++it) {
      double f0 = 0, f1 = 0;
      if (!newton_move(d, p, star, o, len, f0, f1, m_cur, each)) break;
      any = true;
      if (!(f1 < (1.0 - 1e-3) * f0)) break;
    }
    moved += any;
    if (!any) d.set_calm(p, kCalmSmooth);
  }
  return moved;
}

long long smooth_jacobi(VolumeData& d, const std::vector<double>& node_h, const VolumeSmoothOptions& o) {
  const size_t np = size_t(d.num_points());
  const VolumeFunctionalOptions& fo = o.functional;
  const double we = fo.edge_weight / 5.0;
  std::vector<double> grad(3 * np, 0.0), hess(np, 0.0), old = d.xyz;
  static const int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::vector<double> qual(size_t(d.num_slots()), 0.0);
  // The defect, tet by tet.
  for (Index t = 0; t < d.num_slots(); ++t) {
    if (!d.alive[size_t(t)]) continue;
    const TetV& v = d.t(t);
    qual[size_t(t)] = d.measure(t, o.measure);
    const double* P[4] = {d.p(v[0]), d.p(v[1]), d.p(v[2]), d.p(v[3])};
    // Even permutations with vertex k first (orientation kept).
    static const int perm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    const double vol6 = tet_volume6(P[0], P[1], P[2], P[3]);
    for (int k = 0; k < 4; ++k) {
      const size_t vk = size_t(v[size_t(k)]);
      if (d.fixed[vk] || d.is_settled(Index(vk))) continue;
      const int* pm = perm[k];
      const double f = tet_shape_grad_a(P[pm[0]], P[pm[1]], P[pm[2]], P[pm[3]], fo.shape_power, &grad[3 * vk]);
      // shape ~ 1 / V near flat: its second derivative along the height
      // h_k of vertex k is about 2 shape / h_k^2; (4/3) shape / h_k^2 is
      // the exact 2 shape / L^2 at the regular tet, and grows like the
      // barrier as the tet flattens, so steps shrink there.
      if (std::isfinite(f) && vol6 > 0) {
        const double area2 = face_area2(P[pm[1]], P[pm[2]], P[pm[3]]);  // (2 A_k)^2
        const double h2 = vol6 * vol6 / area2;                           // h_k^2 = (6V / 2A_k)^2
        hess[vk] += (4.0 / 3.0) * fo.shape_power * f / h2;
      }
    }
    if (we != 0)
      for (auto& e : edges)
        for (int s = 0; s < 2; ++s) {
          const size_t a = size_t(v[size_t(e[s])]), b = size_t(v[size_t(e[1 - s])]);
          if (d.fixed[a] || d.is_settled(Index(a))) continue;
          const double h = 0.5 * (node_h[a] + node_h[b]);
          double ge[3] = {0, 0, 0};
          edge_term_grad_a(d.p(Index(a)), d.p(Index(b)), h, ge);
          for (int c = 0; c < 3; ++c) grad[3 * a + size_t(c)] += we * ge[c];
          hess[a] += 2.0 * we / (h * h);
        }
  }
  std::vector<double> step(np, 0.0);
  auto place = [&](size_t v) {
    for (int c = 0; c < 3; ++c)
      d.xyz[3 * v + size_t(c)] = old[3 * v + size_t(c)] - step[v] * grad[3 * v + size_t(c)] / hess[v];
  };
  for (size_t v = 0; v < np; ++v)
    if (!d.fixed[v] && !d.is_settled(Index(v)) && hess[v] > 0 && std::isfinite(hess[v])) {
      step[v] = o.jacobi_damping;
      place(v);
    }
  // Back off where a tet got inverted or fell below min(old, floor); every
  // round shrinks some step, and zero steps restore the valid input, so
  // this ends.
  const double smallest = o.jacobi_damping / double(1 << std::max(0, o.jacobi_backoff_rounds));
  for (bool again = true; again;) {
    again = false;
    for (Index t = 0; t < d.num_slots(); ++t) {
      if (!d.alive[size_t(t)]) continue;
      const TetV& v = d.t(t);
      bool moved = false;
      for (Index x : v) moved |= step[size_t(x)] != 0;
      if (!moved) continue;
      if (positive(d, v) && tet_measure(d, v, o.measure) >= std::min(qual[size_t(t)], o.quality_floor)) continue;
      for (Index x : v) {
        const size_t k = size_t(x);
        if (step[k] == 0) continue;
        step[k] = step[k] <= smallest ? 0.0 : 0.5 * step[k];
        if (step[k] == 0)
          for (int c = 0; c < 3; ++c) d.xyz[3 * k + size_t(c)] = old[3 * k + size_t(c)];
        else
          place(k);
        again = true;
      }
    }
  }
  long long moved = 0;
  for (size_t v = 0; v < np; ++v)
    if (d.xyz[3 * v] != old[3 * v] || d.xyz[3 * v + 1] != old[3 * v + 1] || d.xyz[3 * v + 2] != old[3 * v + 2]) {
      ++moved;
      d.moved(Index(v));
    }
  return moved;
}

long long polish_worst(VolumeData& d, const VolumeSmoothOptions& o, double below) {
  long long moved = 0;
  std::vector<double> each;
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || d.star[size_t(p)].empty() || d.is_calm(p, kCalmPolish)) continue;
    double q[3] = {d.p(p)[0], d.p(p)[1], d.p(p)[2]};
    double best = d.star_measure(p, o.measure);
    if (!(best < below)) {
      d.set_calm(p, kCalmPolish);
      continue;
    }
    const std::vector<Index>& nb = d.neighbours_of(p);
    double len = 0;
    for (Index n : nb) {
      const double* x = d.p(n);
      len += std::sqrt((x[0] - q[0]) * (x[0] - q[0]) + (x[1] - q[1]) * (x[1] - q[1]) + (x[2] - q[2]) * (x[2] - q[2]));
    }
    len /= double(nb.size());
    bool any = false;
    size_t first = 0;
    for (double step = 0.2 * len; step > 0.01 * len; step *= 0.5) {
      for (bool improved = true; improved;) {
        improved = false;
        for (int k = 0; k < 6; ++k) {
          double c[3] = {q[0], q[1], q[2]};
          c[k / 2] += k % 2 ? -step : step;
          // Not above best is a rejection: the search may stop there.
          const double m = star_measure_with(d, p, c, o.measure, best, first, each);
          if (!(m > best) || !star_valid_with(d, p, c)) continue;
          best = m;
          for (int j = 0; j < 3; ++j) q[j] = d.p(p)[j] = c[j];
          d.moved(p, o.measure, each.data());  // above best throughout: all measured
          improved = any = true;
        }
      }
    }
    moved += any;
    if (!any) d.set_calm(p, kCalmPolish);
  }
  return moved;
}

}  // namespace mg::improve
