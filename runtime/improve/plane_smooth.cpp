#include "improve/plane_smooth.h"

#include <algorithm>
#include <cmath>

namespace mg::improve {

double spring_energy(const PlaneData& d) {
  double e = 0;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double *a = d.p(d.v(t, k)), *b = d.p(d.v(t, (k + 1) % 3));
      e += 0.5 * ((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
    }
  return e;
}

long long laplace_gauss_seidel(PlaneData& d, const PlaneTopology& topo) {
  long long moved = 0;
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || topo.star_size(p) == 0) continue;
    // Each neighbour of a closed star is in two of its triangles, so the
    // mean over the triangles' other corners is the centre of the neighbours.
    double cx = 0, cy = 0;
    const Index* s = topo.star_of(p);
    for (Index j = 0; j < topo.star_size(p); ++j)
      for (int k = 0; k < 3; ++k) {
        const Index v = d.v(s[j], k);
        if (v == p) continue;
        cx += d.p(v)[0];
        cy += d.p(v)[1];
      }
    const double n = 2.0 * topo.star_size(p);
    const double x0 = d.p(p)[0], y0 = d.p(p)[1];
    const double dx = cx / n - x0, dy = cy / n - y0;
    double step = 1;
    for (int tries = 0; tries < 5; ++tries, step *= 0.5) {
      const double q[2] = {x0 + step * dx, y0 + step * dy};
      if (q[0] == x0 && q[1] == y0) break;
      if (star_valid_with(d, topo, p, q)) {
        d.p(p)[0] = q[0];
        d.p(p)[1] = q[1];
        ++moved;
        break;
      }
    }
  }
  return moved;
}

long long laplace_jacobi(PlaneData& d, double damping) {
  const size_t np = size_t(d.num_points());
  std::vector<double> sum(2 * np, 0.0), old = d.xy;
  std::vector<int> count(np, 0);
  // The defect, triangle by triangle.
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const size_t v = size_t(d.v(t, k));
      for (int j = 1; j < 3; ++j) {
        const double* o = d.p(d.v(t, (k + j) % 3));
        sum[2 * v] += o[0];
        sum[2 * v + 1] += o[1];
      }
      count[v] += 2;
    }
  std::vector<double> step(np, damping);
  auto place = [&](size_t v) {
    d.xy[2 * v] = old[2 * v] + step[v] * (sum[2 * v] / count[v] - old[2 * v]);
    d.xy[2 * v + 1] = old[2 * v + 1] + step[v] * (sum[2 * v + 1] / count[v] - old[2 * v + 1]);
  };
  for (size_t v = 0; v < np; ++v)
    if (!d.fixed[v] && count[v] > 0) place(v);
    else step[v] = 0;
  // Back off where a triangle got inverted; every round shrinks some step,
  // and zero steps restore the valid input, so this ends.
  for (bool again = true; again;) {
    again = false;
    for (Index t = 0; t < d.num_triangles(); ++t) {
      if (positive(d, t)) continue;
      for (int k = 0; k < 3; ++k) {
        const size_t v = size_t(d.v(t, k));
        if (step[v] == 0) continue;
        step[v] = step[v] < damping / 8 ? 0.0 : 0.5 * step[v];
        if (step[v] == 0) {
          d.xy[2 * v] = old[2 * v];
          d.xy[2 * v + 1] = old[2 * v + 1];
        } else {
          place(v);
        }
        again = true;
      }
    }
  }
  long long moved = 0;
  for (size_t v = 0; v < np; ++v) moved += (d.xy[2 * v] != old[2 * v] || d.xy[2 * v + 1] != old[2 * v + 1]);
  return moved;
}

long long optimize_points(PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                          const FunctionalOptions& o) {
  long long moved = 0;
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || topo.star_size(p) == 0) continue;
    const double q0[2] = {d.p(p)[0], d.p(p)[1]};
    double g[2];
    const double f0 = star_functional(d, topo, node_h, o, p, q0, g);
    if (!std::isfinite(f0)) continue;
    // Local length scale: mean distance to the star's corners.
    double len = 0;
    const Index* s = topo.star_of(p);
    for (Index j = 0; j < topo.star_size(p); ++j)
      for (int k = 0; k < 3; ++k) {
        const double dx = d.p(d.v(s[j], k))[0] - q0[0], dy = d.p(d.v(s[j], k))[1] - q0[1];
        len += std::sqrt(dx * dx + dy * dy);  // 0 for p itself
      }
    len /= 2.0 * topo.star_size(p);
    const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1]);
    if (!(gn > 0) || !(len > 0)) continue;
    // Hessian by forward differences of the gradient.
    const double eps = 1e-6 * len;
    double gx[2], gy[2];
    const double qx[2] = {q0[0] + eps, q0[1]}, qy[2] = {q0[0], q0[1] + eps};
    const double fx = star_functional(d, topo, node_h, o, p, qx, gx);
    const double fy = star_functional(d, topo, node_h, o, p, qy, gy);
    double dir[2] = {-g[0] / gn * 0.1 * len, -g[1] / gn * 0.1 * len};
    if (std::isfinite(fx) && std::isfinite(fy)) {
      const double h00 = (gx[0] - g[0]) / eps, h11 = (gy[1] - g[1]) / eps;
      const double h01 = 0.5 * ((gx[1] - g[1]) / eps + (gy[0] - g[0]) / eps);
      const double det = h00 * h11 - h01 * h01;
      if (h00 > 0 && det > 0) {
        dir[0] = -(h11 * g[0] - h01 * g[1]) / det;
        dir[1] = -(h00 * g[1] - h01 * g[0]) / det;
      }
    }
    // Never jump further than the star's size.
    const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1]);
    if (dn > len) {
      dir[0] *= len / dn;
      dir[1] *= len / dn;
    }
    double alpha = 1;
    for (int tries = 0; tries < 12; ++tries, alpha *= 0.5) {
      const double q[2] = {q0[0] + alpha * dir[0], q0[1] + alpha * dir[1]};
      if (q[0] == q0[0] && q[1] == q0[1]) break;
      const double f = star_functional(d, topo, node_h, o, p, q, nullptr);
      if (f < f0 && star_valid_with(d, topo, p, q)) {
        d.p(p)[0] = q[0];
        d.p(p)[1] = q[1];
        ++moved;
        break;
      }
    }
  }
  return moved;
}

namespace {

// Smallest angle (degrees) of p's star with p at q; -1 if a triangle of it
// is not positive by the exact test.
//
// With tan_floor > 0 it may give up early, returning -1, once a triangle's
// smallest angle has a tangent below tan_floor: the caller then only needs
// to know that the star's minimum is not above the angle whose tangent,
// enlarged by a relative margin, tan_floor is (see polish_min_angle). The
// loop and the result are otherwise the same as without it.
double star_min_angle(const PlaneData& d, const PlaneTopology& topo, Index p, const double* q,
                      double tan_floor = 0) {
  // A triangle's smallest angle is the one opposite its shortest side (at
  // most 60 degrees, so its dot product is positive); the star's minimum is
  // found comparing tangents cross/dot by cross multiplication, and atan2 is
  // taken once, of the winner (atan2 per corner was 14% of all instructions).
  double best_cross = 0, best_dot = 1;
  bool any = false;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    const double* c[3];
    for (int k = 0; k < 3; ++k) c[k] = d.v(s[j], k) == p ? q : d.p(d.v(s[j], k));
    int k = 0;  // corner opposite the shortest side c[k+1] c[k+2]
    double lmin = 1e300;
    for (int i = 0; i < 3; ++i) {
      const double* b = c[(i + 1) % 3];
      const double* e = c[(i + 2) % 3];
      const double l = (e[0] - b[0]) * (e[0] - b[0]) + (e[1] - b[1]) * (e[1] - b[1]);
      if (l < lmin) lmin = l, k = i;
    }
    const double* a = c[k];
    const double* b = c[(k + 1) % 3];
    const double* e = c[(k + 2) % 3];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = e[0] - a[0], vy = e[1] - a[1];
    const double cross = std::abs(ux * vy - uy * vx), dot = ux * vx + uy * vy;
    // Cheap test first: a rejected star is rejected whatever the reason (an
    // inverted triangle or a small angle), so the exact orientation is only
    // needed when the angle does not decide.
    if (cross < tan_floor * dot) return -1;
    if (!positive_with(d, s[j], p, q)) return -1;
    if (!any || cross * best_dot < best_cross * dot) best_cross = cross, best_dot = dot, any = true;
  }
  return any ? std::atan2(best_cross, best_dot) * 180.0 / M_PI : 180.0;
}

}  // namespace

long long polish_min_angle(PlaneData& d, const PlaneTopology& topo, double below) {
  static const double kDir[8][2] = {{1, 0}, {0.7071067811865476, 0.7071067811865476}, {0, 1},
                                    {-0.7071067811865476, 0.7071067811865476}, {-1, 0},
                                    {-0.7071067811865476, -0.7071067811865476}, {0, -1},
                                    {0.7071067811865476, -0.7071067811865476}};
  long long moved = 0;
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || topo.star_size(p) == 0) continue;
    double q[2] = {d.p(p)[0], d.p(p)[1]};
    double best = star_min_angle(d, topo, p, q);
    if (!(best >= 0) || best >= below) continue;
    double len = 1e300;  // shortest edge from p
    const Index* s = topo.star_of(p);
    for (Index j = 0; j < topo.star_size(p); ++j)
      for (int k = 0; k < 3; ++k) {
        const Index v = d.v(s[j], k);
        if (v != p) len = std::min(len, std::sqrt((d.p(v)[0] - q[0]) * (d.p(v)[0] - q[0]) + (d.p(v)[1] - q[1]) * (d.p(v)[1] - q[1])));
      }
    const double start = best;
    // A candidate is taken iff its star's minimum is above best. A triangle
    // whose smallest angle has tangent t < tan(best) (1 - 1e-9) settles
    // "not above": the star's computed minimum is within a few ulps of the
    // smallest t, far inside the margin. So star_min_angle may stop there,
    // and the moves are the same as with the full evaluation.
    auto floor_of = [](double deg) { return deg > 0 ? std::tan(deg * M_PI / 180.0) * (1 - 1e-9) : 0.0; };
    double tan_floor = floor_of(best);
    for (double step = 0.25 * len; step > 1e-3 * len; step *= 0.5) {
      bool better = true;
      for (int rounds = 0; better && rounds < 4; ++rounds) {
        better = false;
        for (const auto& dir : kDir) {
          const double c[2] = {q[0] + step * dir[0], q[1] + step * dir[1]};
          const double a = star_min_angle(d, topo, p, c, tan_floor);
          if (a > best) {
            best = a;
            tan_floor = floor_of(best);
            q[0] = c[0], q[1] = c[1];
            better = true;
          }
        }
      }
    }
    if (best > start) {
      d.p(p)[0] = q[0];
      d.p(p)[1] = q[1];
      ++moved;
    }
  }
  return moved;
}

}  // namespace mg::improve
