#include "improve/surface_smooth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "mesh/parallel_for.h"

namespace mg::improve {

using namespace surf;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Triangle t = (p, b, c) rotated so that p comes first (orientation kept);
// k = p's corner.
struct Corner { Index b, c; int k; };
Corner corner_of(const SurfaceData& d, Index t, Index p) {
  for (int k = 0; k < 3; ++k)
    if (d.v(t, k) == p) return {d.v(t, (k + 1) % 3), d.v(t, (k + 2) % 3), k};
  assert(false && "point not in triangle");
  return {-1, -1, -1};
}

// p's surface normal (its corners all carry the same: one face).
const Vec3& point_normal(const SurfaceData& d, const SurfaceTopology& topo, Index p) {
  const Index t = topo.star_of(p)[0];
  return d.cn[3 * size_t(t) + size_t(corner_of(d, t, p).k)];
}

// Mean distance from p to its neighbours (each counted twice in a closed fan).
double star_length(const SurfaceData& d, const SurfaceTopology& topo, Index p, double* shortest = nullptr) {
  double len = 0, m = kInf;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    const double l = norm(sub(d.p(corner_of(d, s[j], p).b), d.p(p)));
    len += l;
    m = std::min(m, l);
  }
  if (shortest) *shortest = m;
  return len / topo.star_size(p);
}

// Commits p at q with normal nq.
void place(SurfaceData& d, const SurfaceTopology& topo, Index p, const Vec3& q, const Vec3& nq) {
  d.x[size_t(p)] = q;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) d.cn[3 * size_t(s[j]) + size_t(corner_of(d, s[j], p).k)] = nq;
}

// Projects the tangent-plane candidate p + a e1 + b e2 and commits it if
// valid and accept(q) says so. Returns whether it moved.
// floor: the star's normal-alignment floor min(option, value before the
// move); NaN until first needed (most candidates fail on the objective).
template <class Accept>
bool try_candidate(SurfaceData& d, const SurfaceTopology& topo, Index p, const Vec3& q0, double option_cos,
                   double& floor, const FaceProjector& project, Accept&& accept) {
  Vec3 q = q0;
  const Vec3 nq = project(d.face[size_t(topo.star_of(p)[0])], q);
  if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]) || q == d.p(p)) return false;
  // A projection that jumps out of the star (to another part of the
  // surface) is no local move.
  double reach = 0;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) reach = std::max(reach, norm(sub(d.p(corner_of(d, s[j], p).b), d.p(p))));
  if (!(norm(sub(q, d.p(p))) < reach)) return false;
  // The objective first: it is cheaper and rejects most candidates.
  if (!accept(q)) return false;
  if (std::isnan(floor)) floor = std::min(option_cos, surface_star_alignment(d, topo, p));
  if (!surface_star_valid(d, topo, p, q, nq, floor)) return false;
  place(d, topo, p, q, nq);
  return true;
}

// Sine of the smallest angle of p's star with p at q (monotone in the
// angle, which is at most 60 degrees); stops early once it is <= floor.
double star_min_sine(const SurfaceData& d, const SurfaceTopology& topo, Index p, const Vec3& q, double floor = -1) {
  double m = 1;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p) && m > floor; ++j) {
    const Corner c = corner_of(d, s[j], p);
    m = std::min(m, min_angle_sine(q, d.p(c.b), d.p(c.c)));
  }
  return m;
}

// Runs move(p) for every movable point, in increasing order within each
// face, the faces side by side on up to `threads` threads (largest first);
// returns the number of moves (move(p) true). A move reads and writes only
// its point's star, all of one face (a point of two faces never moves, so
// two neighbours that move are on one face): the faces are independent, and
// this is the loop over all points, for any thread count.
template <class Move>
long long by_face(const SurfaceData& d, const SurfaceTopology& topo, int threads, Move&& move) {
  long long moved = 0;
  if (threads <= 1) {
    for (Index p = 0; p < d.num_points(); ++p)
      if (d.movable[size_t(p)]) moved += move(p);
    return moved;
  }
  std::vector<std::vector<Index>> group;
  std::vector<Index> group_of;  // face descriptor -> group
  for (Index p = 0; p < d.num_points(); ++p) {
    if (!d.movable[size_t(p)]) continue;
    const Index f = d.face[size_t(topo.star_of(p)[0])];
    if (Index(group_of.size()) <= f) group_of.resize(size_t(f) + 1, -1);
    if (group_of[size_t(f)] < 0) group_of[size_t(f)] = Index(group.size()), group.emplace_back();
    group[size_t(group_of[size_t(f)])].push_back(p);
  }
  std::stable_sort(group.begin(), group.end(),
                   [](const std::vector<Index>& a, const std::vector<Index>& b) { return a.size() > b.size(); });
  std::vector<long long> count(group.size(), 0);
  parallel_for(static_cast<long long>(group.size()), threads, [&](long long g) {
    for (Index p : group[size_t(g)]) count[size_t(g)] += move(p);
  });
  for (long long c : count) moved += c;
  return moved;
}

}  // namespace

bool surface_star_valid(const SurfaceData& d, const SurfaceTopology& topo, Index p, const Vec3& q, const Vec3& nq,
                        double min_cos) {
  Vec3 e1, e2;
  tangent_frame(nq, e1, e2);
  const double o[2] = {0, 0};
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    const Corner c = corner_of(d, s[j], p);
    const Vec3 ub = sub(d.p(c.b), q), uc = sub(d.p(c.c), q);
    const double b2[2] = {dot(ub, e1), dot(ub, e2)}, c2[2] = {dot(uc, e1), dot(uc, e2)};
    if (pred::orient2d(o, b2, c2) <= 0) return false;
    const size_t t3 = 3 * size_t(s[j]);
    const Vec3 n[3] = {nq, d.cn[t3 + size_t((c.k + 1) % 3)], d.cn[t3 + size_t((c.k + 2) % 3)]};
    if (!(normal_alignment(q, d.p(c.b), d.p(c.c), n) >= min_cos)) return false;
  }
  return true;
}

double surface_star_alignment(const SurfaceData& d, const SurfaceTopology& topo, Index p) {
  double m = 1;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    const Index t = s[j];
    m = std::min(m, normal_alignment(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2)), &d.cn[3 * size_t(t)]));
  }
  return m;
}

double surface_star_functional(const SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                               const FunctionalOptions& o, Index p, const Vec3& q) {
  const double kScaleFree = 1.0 / (12.0 * std::sqrt(3.0));
  double err = 0;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    const Corner c = corner_of(d, s[j], p);
    const Vec3 &b = d.p(c.b), &e = d.p(c.c);
    const double area = 0.5 * norm(cross(sub(b, q), sub(e, q)));
    if (!(area > 0)) return kInf;
    const double lb = norm(sub(b, q));
    const double perim = lb + norm(sub(e, b)) + norm(sub(q, e));
    double v = o.shape == ShapeTerm::Paper ? perim / area : kScaleFree * perim * perim / area;
    if (o.shape_power != 1.0) v = std::pow(v, o.shape_power);
    err += v;
    // Edge p-b: each neighbour is the b of exactly one triangle of a closed fan.
    if (o.edge_weight != 0) {
      const double he = 0.5 * (node_h[size_t(p)] + node_h[size_t(c.b)]);
      if (!(lb > 0) || !(he > 0)) return kInf;
      err += o.edge_weight * (he / lb + lb / he);
    }
  }
  return err;
}

long long surface_laplace(SurfaceData& d, const SurfaceTopology& topo, const SurfaceMoveContext& ctx) {
  return by_face(d, topo, ctx.threads, [&](Index p) {
    const Vec3 x0 = d.p(p);
    Vec3 c{0, 0, 0};
    const Index* s = topo.star_of(p);
    for (Index j = 0; j < topo.star_size(p); ++j) {
      const Vec3& b = d.p(corner_of(d, s[j], p).b);
      for (int i = 0; i < 3; ++i) c[size_t(i)] += b[size_t(i)];
    }
    const Vec3& n = point_normal(d, topo, p);
    Vec3 dir = sub({c[0] / topo.star_size(p), c[1] / topo.star_size(p), c[2] / topo.star_size(p)}, x0);
    const double dn = dot(dir, n);
    for (int i = 0; i < 3; ++i) dir[size_t(i)] -= dn * n[size_t(i)];  // tangential part
    double floor = std::numeric_limits<double>::quiet_NaN();
    double step = 1;
    for (int tries = 0; tries < 5; ++tries, step *= 0.5) {
      const Vec3 q{x0[0] + step * dir[0], x0[1] + step * dir[1], x0[2] + step * dir[2]};
      if (try_candidate(d, topo, p, q, ctx.min_normal_cos, floor, ctx.project, [](const Vec3&) { return true; }))
        return true;
    }
    return false;
  });
}

long long surface_optimize(SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                           const FunctionalOptions& o, const SurfaceMoveContext& ctx) {
  const double options_skip = 1e-4;  // relative decrease of the star's err not worth a move
  return by_face(d, topo, ctx.threads, [&](Index p) {
    thread_local std::vector<double> ring;  // 2D coordinates of (b, c) per star triangle
    thread_local std::vector<double> ring_h;
    const Vec3 x0 = d.p(p);
    // The star mapped into the tangent plane at p (orthogonal projection).
    Vec3 e1, e2;
    tangent_frame(point_normal(d, topo, p), e1, e2);
    const Index ns = topo.star_size(p);
    const Index* s = topo.star_of(p);
    ring.resize(4 * size_t(ns));
    ring_h.resize(size_t(ns));
    for (Index j = 0; j < ns; ++j) {
      const Corner c = corner_of(d, s[j], p);
      const Vec3 ub = sub(d.p(c.b), x0), uc = sub(d.p(c.c), x0);
      ring[4 * size_t(j)] = dot(ub, e1), ring[4 * size_t(j) + 1] = dot(ub, e2);
      ring[4 * size_t(j) + 2] = dot(uc, e1), ring[4 * size_t(j) + 3] = dot(uc, e2);
      ring_h[size_t(j)] = o.edge_weight != 0 ? 0.5 * (node_h[size_t(p)] + node_h[size_t(c.b)]) : 0.0;
    }
    auto grad2d = [&](const double* a, double* g) {
      g[0] = g[1] = 0;
      double f = 0;
      for (Index j = 0; j < ns; ++j) {
        f += shape_grad_a(a, &ring[4 * size_t(j)], &ring[4 * size_t(j) + 2], o, g);
        if (o.edge_weight != 0) {
          double ge[2] = {0, 0};
          f += o.edge_weight * edge_grad_a(a, &ring[4 * size_t(j)], ring_h[size_t(j)], ge);
          g[0] += o.edge_weight * ge[0], g[1] += o.edge_weight * ge[1];
        }
      }
      return f;
    };
    const double len = star_length(d, topo, p);
    const double a0[2] = {0, 0};
    double g[2];
    const double f2 = grad2d(a0, g);
    if (!std::isfinite(f2)) return false;
    const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1]);
    if (!(gn > 0) || !(len > 0)) return false;
    // Newton with the Hessian from forward differences of the gradient.
    const double eps = 1e-6 * len;
    double gx[2], gy[2];
    const double ax[2] = {eps, 0}, ay[2] = {0, eps};
    double dir[2] = {-g[0] / gn * 0.1 * len, -g[1] / gn * 0.1 * len};
    if (std::isfinite(grad2d(ax, gx)) && std::isfinite(grad2d(ay, gy))) {
      const double h00 = (gx[0] - g[0]) / eps, h11 = (gy[1] - g[1]) / eps;
      const double h01 = 0.5 * ((gx[1] - g[1]) / eps + (gy[0] - g[0]) / eps);
      const double det = h00 * h11 - h01 * h01;
      if (h00 > 0 && det > 0) {
        dir[0] = -(h11 * g[0] - h01 * g[1]) / det;
        dir[1] = -(h00 * g[1] - h01 * g[0]) / det;
      }
    }
    // Nearly at the minimum (the model's decrease -g.dir/2 is tiny, as for
    // most points in later sweeps): no projection, no 3D evaluation.
    if (-(g[0] * dir[0] + g[1] * dir[1]) < 2 * options_skip * f2) return false;
    const double dn = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1]);
    if (dn > 0.5 * len) dir[0] *= 0.5 * len / dn, dir[1] *= 0.5 * len / dn;  // stay inside the star
    const double f0 = surface_star_functional(d, topo, node_h, o, p, x0);
    if (!std::isfinite(f0)) return false;
    double floor = std::numeric_limits<double>::quiet_NaN();
    double alpha = 1;
    for (int tries = 0; tries < 8; ++tries, alpha *= 0.5) {
      Vec3 q;
      for (int i = 0; i < 3; ++i)
        q[size_t(i)] = x0[size_t(i)] + alpha * (dir[0] * e1[size_t(i)] + dir[1] * e2[size_t(i)]);
      if (try_candidate(d, topo, p, q, ctx.min_normal_cos, floor, ctx.project,
                        [&](const Vec3& y) { return surface_star_functional(d, topo, node_h, o, p, y) < f0; }))
        return true;
    }
    return false;
  });
}

long long surface_polish(SurfaceData& d, const SurfaceTopology& topo, double below, const SurfaceMoveContext& ctx) {
  static const double kDir[8][2] = {{1, 0}, {0.7071067811865476, 0.7071067811865476}, {0, 1},
                                    {-0.7071067811865476, 0.7071067811865476}, {-1, 0},
                                    {-0.7071067811865476, -0.7071067811865476}, {0, -1},
                                    {0.7071067811865476, -0.7071067811865476}};
  const double below_sine = std::sin(std::min(below, 60.0) * M_PI / 180.0);
  return by_face(d, topo, ctx.threads, [&](Index p) {
    const double start = star_min_sine(d, topo, p, d.p(p));
    if (start >= below_sine) return false;
    double best = start, shortest = 0;
    star_length(d, topo, p, &shortest);
    double floor = std::numeric_limits<double>::quiet_NaN();
    // Each accepted candidate is committed (projected, valid), so the
    // search walks on the surface.
    for (double step = 0.25 * shortest; step > 2e-3 * shortest; step *= 0.5) {
      bool better = true;
      for (int rounds = 0; better && rounds < 4; ++rounds) {
        better = false;
        Vec3 e1, e2;
        tangent_frame(point_normal(d, topo, p), e1, e2);
        const Vec3 x0 = d.p(p);
        for (const auto& dir : kDir) {
          Vec3 q;
          for (int i = 0; i < 3; ++i) q[size_t(i)] = x0[size_t(i)] + step * (dir[0] * e1[size_t(i)] + dir[1] * e2[size_t(i)]);
          double a = 0;
          if (try_candidate(d, topo, p, q, ctx.min_normal_cos, floor, ctx.project, [&](const Vec3& y) {
                a = star_min_sine(d, topo, p, y, best);
                return a > best;
              })) {
            best = a;
            better = true;
            break;
          }
        }
      }
    }
    return best > start;
  });
}

}  // namespace mg::improve
