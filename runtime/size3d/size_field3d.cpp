#include "size3d/size_field3d.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <array>
#include <limits>
#include <unordered_map>
#include <vector>

#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/surface_projection.h"

namespace mg::size3d {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kCosTangent = std::cos(30.0 * M_PI / 180);

double box_dist(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return (x.cwiseMax(lo).cwiseMin(hi) - x).norm();
}
}  // namespace

// Pattern search on the surface from x for a local maximum of the largest
// principal curvature among the places where s is a face (ok(x)): the grid
// samples pass beside the tips of an ellipsoid or an elliptic cylinder, and
// the tip's curvature is what the radius rule must see. Steps in the tangent
// plane, each projected back onto s; the step halves when no move gains.
static void climb_curvature(const csg::Surface& s, Vec3& x, double& kappa, double step, double tol,
                            const std::function<bool(const Vec3&)>& ok) {
  for (int it = 0; it < 200 && step > tol; ++it) {
    const Vec3 n = s.gradient(x).normalized();
    const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 t1 = n.cross(a).normalized(), t2 = n.cross(t1);
    bool moved = false;
    for (const Vec3& d : {t1, Vec3(-t1), t2, Vec3(-t2)}) {
      Vec3 y = x + step * d;
      if (!project_to_surface(s, y, tol)) continue;
      const double k = max_curvature(s, y);
      if (k > kappa && ok(y)) {
        x = y;
        kappa = k;
        moved = true;
        break;
      }
    }
    if (!moved) step *= 0.5;
  }
}

bool on_sheet(const csg::Geometry& g, int s, const Vec3& x, const Vec3& offset) {
  for (const csg::SheetObject& o : g.sheets)
    if (o.surface == s &&
        (g.inside(o.region, x - offset) == csg::Tri::Yes || g.inside(o.region, x + offset) == csg::Tri::Yes))
      return true;
  return false;
}

int domain_at(const csg::Geometry& g, const Vec3& x) {
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (g.inside(g.tlos[t].node, x) == csg::Tri::Yes) return static_cast<int>(t) + 1;
  return 0;
}

double max_curvature(const csg::Surface& s, const Vec3& x) {
  const Vec3 gr = s.gradient(x);
  const double gn = gr.norm();
  if (!(gn > 0)) return 0;
  const Vec3 n = gr / gn;
  // Tangent basis t1, t2 of the plane normal to n.
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = n.cross(a).normalized();
  const Vec3 t2 = n.cross(t1);
  const csg::Mat3 H = s.hessian(x);
  const double a11 = t1.dot(H * t1) / gn, a12 = t1.dot(H * t2) / gn, a22 = t2.dot(H * t2) / gn;
  // Eigenvalues of the symmetric 2x2 shape operator.
  const double m = 0.5 * (a11 + a22), d = std::sqrt(0.25 * (a11 - a22) * (a11 - a22) + a12 * a12);
  return std::max(std::abs(m + d), std::abs(m - d));
}

double SizeField3d::edge_kappa(const csg::Surface& s, int surface, const Vec3& x) const {
  const double kap = std::min(max_curvature(s, x), curvature_cap_[surface]);
  const double t = cone_tan_.empty() ? 0 : cone_tan_[surface];
  if (!(t > 0) || !(kap > 0)) return kap;
  // kappa = cos(alpha) / r at distance r from the axis, and r falls by
  // sin(alpha) per unit along a generator: d kappa / ds = kappa^2 tan(alpha).
  const double h = std::min(rules_.global, rules_.curvature_h(kap, surface));
  if (!std::isfinite(h)) return kap;
  return std::min(kap * (1 + curvature_reach_ * h * kap * t), curvature_cap_[surface]);
}

SizeField3d::SizeField3d(const csg::Geometry& g, const edges::EdgeSet& es, const SizeOptions& opt)
    : g_(&g), curvature_reach_(opt.curvature_reach), grading_(opt.grading), main_(opt.grading) {
  const double scale = edges::geometry_scale(g);
  edges::EdgeOptions eo;
  eo.maxh = opt.maxh;
  eo.curvature_safety = opt.curvature_safety;
  eo.torus_factor = opt.torus_factor;
  eo.chordal_error = opt.chordal_error;
  eo.segments_per_edge = opt.segments_per_edge;
  rules_ = edges::SizeRules::from(g, eo, scale);
  for (double v : rules_.domain_maxh) domain_limits_ = domain_limits_ || v < rules_.global;
  surface_curvature_h_.assign(g.num_surfaces(), kInf);
  curvature_cap_.assign(g.num_surfaces(), kInf);
  cone_tan_.assign(g.num_surfaces(), 0);
  // A surface with two tips (a lens) grows its curvature towards either:
  // the wider tip's rate (the larger tan) bounds both.
  for (int k = 0; k < g.num_surfaces(); ++k)
    for (const csg::Surface::Apex& ap : g.surface(k).apexes())
      cone_tan_[k] = std::max(cone_tan_[k], std::tan(ap.half_angle));
  for (int t = 0; t < static_cast<int>(g.tlos.size()); ++t)
    for (const csg::SpecialPoint& a : csg::find_apex_points(g, t)) {
      csg::Surface::Apex ap;
      if (!csg::apex_at(g.surface(a.surfaces[0]), a.p, 0, &ap)) continue;
      const double r = opt.apex_radius * rules_.global;
      if (r > 0 && std::isfinite(r))
        curvature_cap_[a.surfaces[0]] = std::min(curvature_cap_[a.surfaces[0]], 1 / (r * std::tan(ap.half_angle)));
    }
  if (opt.meshsize) add_meshsize_sources(*opt.meshsize);
  // Edge points with their subdivision h.
  for (const edges::Edge& e : es.edges)
    for (size_t i = 0; i < e.points.size(); ++i)
      if (i < e.h.size() && e.h[i] < rules_.global) add_source(e.points[i], e.h[i]);
  if (opt.close_edge_factor > 0) {
    // identify closesurfaces: an edge that lies in or ends on S1 and one
    // that lies in or ends on S2 are measured across the gap, which a prism
    // layer spans: no close-edge source between them (Netgen 6.2 makes
    // one prism over the gap at the global h). side: the plane an edge lies
    // in (2 id + 0 or 1), ends: the planes its end points lie on.
    std::vector<int> side(es.edges.size(), -1);
    std::vector<std::array<int, 2>> ends(es.edges.size(), {-1, -1});
    const double tol = 1e-8 * (rules_.global > 0 && std::isfinite(rules_.global) ? rules_.global : 1.0);
    for (size_t id = 0; id < g.identifications.size(); ++id) {
      const csg::Identification& ident = g.identifications[id];
      if (ident.kind != csg::Identification::Kind::CloseSurfaces) continue;
      for (size_t e = 0; e < es.edges.size(); ++e) {
        for (int s : es.edges[e].surfaces)
          if (s == ident.s1 || s == ident.s2) side[e] = 2 * static_cast<int>(id) + (s == ident.s2);
        const int v[2] = {es.edges[e].start, es.edges[e].end};
        for (int k = 0; k < 2; ++k)
          for (int j = 0; j < 2; ++j) {
            const csg::Surface& sf = g.surface(j == 0 ? ident.s1 : ident.s2);
            const Vec3& x = es.vertices[size_t(v[k])];
            if (std::abs(sf.value(x)) <= tol * sf.gradient(x).norm()) ends[e][size_t(k)] = 2 * static_cast<int>(id) + j;
          }
      }
    }
    add_close_edge_sources(g, es, opt.close_edge_factor, opt.close_edge_aspect, opt.close_edge_min_fraction, side,
                           ends);
  }
  // Face samples: grid nodes projected onto each surface that could ask for
  // less than the global h (curved, or with a -maxh on it or its domains).
  if (g.num_point_objects() == 0) return;
  const Vec3 lo = g.objects_box().lo, hi = g.objects_box().hi;  // tlos and sheets
  add_singular_sources(g, es, lo, hi);
  if (opt.samples_per_axis < 2) return;
  const int n = opt.samples_per_axis;
  const Vec3 step = (hi - lo) / (n - 1);
  const double cell = step.norm();
  double dom_min = kInf;
  for (double v : rules_.domain_maxh) dom_min = std::min(dom_min, v);
  std::vector<CloseCandidate> close_candidates;  // face samples of curved surfaces
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const csg::Surface& surf = g.surface(s);
    // Planes (zero Hessian) without a -maxh on them or their domains ask for
    // nothing below the global h: no samples. (The Hessian bound is no
    // curvature bound for every surface, e.g. the ellipsoid's scaling, so
    // every curved surface is sampled.)
    const bool curved = surf.hessian_bound(csg::Box(lo, hi)) > 0;
    if (!curved && rules_.surface_maxh[s] >= rules_.global && dom_min >= rules_.global) continue;
    // --curvature-scope surface: the face samples of s are kept with their
    // curvature until the largest over the surface is known (below).
    const bool whole = opt.surface_curvature && curved;
    struct FaceSample {
      Vec3 x;
      double h, kappa;
    };
    std::vector<FaceSample> face_samples;
    double best_kappa = 0;  // the most curved face sample of s
    Vec3 best_x = Vec3::Zero();
    // Blocks of B^3 nodes whose box (padded by a cell) the surface misses
    // (sound box test: f of one sign on it) are skipped whole.
    const int B = 5;
    for (int bi = 0; bi < n; bi += B)
      for (int bj = 0; bj < n; bj += B)
        for (int bk = 0; bk < n; bk += B) {
          const Vec3 blo = lo + Vec3(bi * step.x(), bj * step.y(), bk * step.z()) - Vec3::Constant(cell);
          const Vec3 bhi = lo + Vec3(std::min(bi + B - 1, n - 1) * step.x(), std::min(bj + B - 1, n - 1) * step.y(),
                                     std::min(bk + B - 1, n - 1) * step.z()) +
                           Vec3::Constant(cell);
          if (surf.box_test(csg::Box(blo, bhi)) != csg::Tri::Maybe) continue;
    for (int i = bi; i < std::min(bi + B, n); ++i)
      for (int j = bj; j < std::min(bj + B, n); ++j)
        for (int k = bk; k < std::min(bk + B, n); ++k) {
          const Vec3 x0 = lo + Vec3(i * step.x(), j * step.y(), k * step.z());
          if (std::abs(surf.distance_bound(x0)) > 0.5 * cell) continue;
          Vec3 x = x0;
          if (!project_to_surface(surf, x, 1e-12 * scale) || (x - x0).norm() > 0.5 * cell) continue;
          double hs = std::min(rules_.global, rules_.surface_maxh[s]);
          const double kap = std::min(max_curvature(surf, x), curvature_cap_[s]);
          hs = std::min(hs, rules_.curvature_h(edge_kappa(surf, s, x), s));
          // Nothing below the global h here even with a domain's -maxh: no
          // source, and no need for the (costlier) domain tests.
          if (!whole && hs >= rules_.global && dom_min >= rules_.global) continue;
          const Vec3 nrm = surf.gradient(x).normalized();
          const double eps = 1e-7 * scale;
          const int din = domain_at(g, x - eps * nrm), dout = domain_at(g, x + eps * nrm);
          if (din == dout && !on_sheet(g, s, x, eps * nrm)) continue;  // not a face here
          hs = std::min({hs, rules_.domain_maxh[din], rules_.domain_maxh[dout]});
          if (curved && opt.close_surfaces) close_candidates.push_back({x, s, hs});
          if (kap > best_kappa) {
            best_kappa = kap;
            best_x = x;
          }
          if (whole)
            face_samples.push_back({x, hs, kap});
          else if (hs < rules_.global)
            add_source(x, hs);
        }
        }
    // The largest curvature of s: climbed from its most curved face sample,
    // a source there with the rules' h (the grid may miss a tip by a cell).
    if (curved && best_kappa > 0) {
      const double eps = 1e-7 * scale;
      // Within a cell of the sample, and at most 4 times its curvature: a
      // smooth maximum (a tip), not a singular point such as a cone's apex.
      const Vec3 x0 = best_x;
      const double k0 = best_kappa;
      auto is_face = [&](const Vec3& y) {
        if ((y - x0).norm() > cell || max_curvature(surf, y) > 4 * k0) return false;
        const Vec3 nrm = surf.gradient(y).normalized();
        return domain_at(g, y - eps * nrm) != domain_at(g, y + eps * nrm);
      };
      climb_curvature(surf, best_x, best_kappa, 0.25 * cell, 1e-4 * cell, is_face);
      best_kappa = std::min(best_kappa, curvature_cap_[s]);
      double hs = std::min({rules_.global, rules_.surface_maxh[s], rules_.curvature_h(best_kappa, s)});
      const Vec3 nrm = surf.gradient(best_x).normalized();
      hs = std::min({hs, rules_.domain_maxh[domain_at(g, best_x - eps * nrm)],
                     rules_.domain_maxh[domain_at(g, best_x + eps * nrm)]});
      if (hs < rules_.global) add_source(best_x, hs);
      if (whole) face_samples.push_back({best_x, kInf, best_kappa});  // its source is added
    }
    if (!whole || face_samples.empty()) continue;
    // The curvature of the whole surface (Netgen 6.2's limit on a quadric):
    // its largest over the face samples and the edge points on s, in the
    // radius rule on every face of s. Only where the curvature over the faces stays within
    // kSurfaceCurvatureRange of its smallest (a cone face reaching its apex,
    // where it grows without bound, keeps the pointwise rule).
    double kmax = 0, kmin = kInf;
    for (const FaceSample& f : face_samples) {
      kmax = std::max(kmax, f.kappa);
      kmin = std::min(kmin, f.kappa);
    }
    for (const edges::Edge& e : es.edges)
      if (e.surfaces[0] == s || e.surfaces[1] == s)
        for (const Vec3& p : e.points) kmax = std::max(kmax, max_curvature(surf, p));
    // Constant curvature (a sphere, a cylinder, a torus whose largest
    // curvature is its tube's): the pointwise rule is the same; left to it.
    // A cone reaching its apex keeps the pointwise rule (its curvature is
    // capped there, not bounded).
    // A circular cone (a surface with an apex) only within kConeCurvatureRange.
    const double range = surf.apexes().empty() ? kSurfaceCurvatureRange : kConeCurvatureRange;
    const bool bounded = kmin > 0 && kmax <= range * kmin && kmax > 1.05 * kmin && !std::isfinite(curvature_cap_[s]);
    // The radius rule only: the chordal rule stays pointwise (its h at the
    // largest curvature would refine the flatter faces for no gain).
    const double hsurf = bounded ? 1 / (kmax * rules_.safety(s)) : kInf;
    if (bounded) surface_curvature_h_[s] = hsurf;
    for (const FaceSample& f : face_samples)
      if (std::isfinite(f.h) && std::min(f.h, hsurf) < rules_.global) add_source(f.x, std::min(f.h, hsurf));
  }
  if (!close_candidates.empty())
    add_close_surface_sources(g, es, close_candidates, lo, hi, opt.close_edge_min_fraction);
}

// Signed principal curvatures of s at x (the shape operator's eigenvalues,
// with n = grad f / |grad f|): the surface bends away from n where k > 0,
// so a chord there lies on the -n side of it (a sphere's, inside).
static bool principal_curvatures(const csg::Surface& s, const Vec3& x, Vec3& n, double& k1, double& k2) {
  const Vec3 gr = s.gradient(x);
  const double gn = gr.norm();
  if (!(gn > 0)) return false;
  n = gr / gn;
  const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = n.cross(a).normalized();
  const Vec3 t2 = n.cross(t1);
  const csg::Mat3 H = s.hessian(x);
  const double a11 = t1.dot(H * t1) / gn, a12 = t1.dot(H * t2) / gn, a22 = t2.dot(H * t2) / gn;
  const double m = 0.5 * (a11 + a22), d = std::sqrt(0.25 * (a11 - a22) * (a11 - a22) + a12 * a12);
  k1 = m + d;
  k2 = m - d;
  return true;
}

// See SizeOptions::close_surfaces. The other surfaces near a sample come
// from blocks of 5^3 grid cells (padded by half the global h, farther
// than any gap that matters): each surface is box-tested once per block.
void SizeField3d::add_close_surface_sources(const csg::Geometry& g, const edges::EdgeSet& es,
                                            const std::vector<CloseCandidate>& cand, const Vec3& lo, const Vec3& hi,
                                            double min_fraction) {
  const double H = rules_.global;
  if (!(H > 0) || !std::isfinite(H) || g.num_surfaces() < 2) return;
  const double scale = edges::geometry_scale(g);
  const double cos_max = std::cos(20.0 * M_PI / 180);
  const int nb = 8;  // blocks per axis
  const Vec3 bstep = (hi - lo) / nb;
  const double pad = 0.5 * H;
  std::vector<std::vector<int>> near(nb * nb * nb);
  auto block_of = [&](const Vec3& x) {
    int b[3];
    for (int a = 0; a < 3; ++a)
      b[a] = bstep[a] > 0 ? std::clamp(static_cast<int>(std::floor((x[a] - lo[a]) / bstep[a])), 0, nb - 1) : 0;
    return (b[0] * nb + b[1]) * nb + b[2];
  };
  std::vector<char> used(nb * nb * nb, 0);
  for (const CloseCandidate& c : cand) used[block_of(c.x)] = 1;
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j)
      for (int k = 0; k < nb; ++k) {
        const int b = (i * nb + j) * nb + k;
        if (!used[b]) continue;
        const Vec3 blo = lo + Vec3(i * bstep.x(), j * bstep.y(), k * bstep.z()) - Vec3::Constant(pad);
        const Vec3 bhi = blo + bstep + Vec3::Constant(2 * pad);
        for (int s = 0; s < g.num_surfaces(); ++s)
          if (g.surface(s).box_test(csg::Box(blo, bhi)) == csg::Tri::Maybe) near[b].push_back(s);
      }
  const double eps = 1e-7 * scale;
  for (const CloseCandidate& c : cand) {
    const csg::Surface& surf = g.surface(c.surface);
    Vec3 n;
    double k1, k2;
    if (!principal_curvatures(surf, c.x, n, k1, k2)) continue;
    double best = c.h;
    for (int s2 : near[block_of(c.x)]) {
      if (s2 == c.surface) continue;
      const csg::Surface& other = g.surface(s2);
      // A lower bound of the distance: no gap below h / 2 there.
      if (std::abs(other.distance_bound(c.x)) >= 0.5 * c.h) continue;
      Vec3 y = c.x;
      if (!project_to_surface(other, y, 1e-12 * scale)) continue;
      const Vec3 gap = y - c.x;
      const double d = gap.norm();
      if (!(d > 0) || d >= 0.5 * c.h) continue;
      const Vec3 n2 = other.gradient(y).normalized();
      // Across the gap, the faces near parallel (not two faces meeting at
      // an edge at an angle, which the edge's own sizes handle).
      if (std::abs(n.dot(n2)) < cos_max || std::abs(n.dot(gap)) < cos_max * d) continue;
      if (domain_at(g, y - eps * n2) == domain_at(g, y + eps * n2)) continue;  // no face of s2 there
      // The two surfaces meet at an edge nearby: not a gap.
      bool meet = false;
      for (const edges::Edge& e : es.edges) {
        if (!((e.surfaces[0] == c.surface && e.surfaces[1] == s2) || (e.surfaces[0] == s2 && e.surfaces[1] == c.surface)))
          continue;
        for (const Vec3& p : e.curve)
          if ((p - c.x).squaredNorm() < 4 * c.h * c.h) {
            meet = true;
            break;
          }
        if (meet) break;
      }
      if (meet) continue;
      // Chords of surf sag towards -sign(k) n; towards the gap where the
      // gap's side t and k have opposite signs.
      const double t = n.dot(gap) > 0 ? 1 : -1;
      const double kappa = std::max(-t * k1, -t * k2);
      if (!(kappa > 0)) continue;
      best = std::min(best, std::sqrt(2 * d / kappa));
    }
    if (!(best < c.h)) continue;
    const double hs = std::max(best, min_fraction * H);
    add_source(c.x, hs);
    if (close_start_.empty()) close_start_.resize(static_cast<size_t>(g.num_surfaces()));
    CloseStart& cs = close_start_[static_cast<size_t>(c.surface)];
    if (hs < cs.h) cs = {hs, c.x};
  }
}

bool SizeField3d::close_surface_start(int s, Vec3* x) const {
  if (s < 0 || static_cast<size_t>(s) >= close_start_.size() || !std::isfinite(close_start_[static_cast<size_t>(s)].h))
    return false;
  *x = close_start_[static_cast<size_t>(s)].x;
  return true;
}

// Samples along every edge's followed curve, at most a tenth of the global h
// apart; for each, the nearest sample of an edge that shares no vertex with
// its own (a hash grid of cell global h: only gaps below h matter). Edges
// that meet at a vertex are left out, or every corner would ask for h -> 0.
void SizeField3d::add_close_edge_sources(const csg::Geometry& g, const edges::EdgeSet& es, double factor,
                                         double aspect, double min_fraction,
                                         const std::vector<int>& layer_side,
                                         const std::vector<std::array<int, 2>>& layer_ends) {
  const double H = rules_.global;
  if (!(H > 0) || !std::isfinite(H)) return;
  struct Sample {
    Vec3 p;
    int edge;
  };
  std::vector<Sample> samples;
  for (int e = 0; e < static_cast<int>(es.edges.size()); ++e) {
    const std::vector<Vec3>& c = es.edges[e].curve;
    if (c.empty()) continue;
    samples.push_back({c[0], e});
    Vec3 last = c[0];
    for (size_t i = 1; i < c.size(); ++i) {
      // Subdivide long polyline pieces; skip points closer than the spacing.
      const Vec3 d = c[i] - last;
      const double len = d.norm();
      if (len < 0.1 * H && i + 1 < c.size()) continue;
      const int n = std::max(1, static_cast<int>(std::ceil(len / (0.1 * H))));
      for (int k = 1; k <= n; ++k) samples.push_back({last + d * (double(k) / n), e});
      last = c[i];
    }
  }
  if (samples.size() < 2 || samples.size() > 4000000) return;
  auto adjacent = [&](int a, int b) {
    if (a == b) return true;
    // Touching one plane (lying in it or ending on it) and its partner.
    const int ca[3] = {layer_side[a], layer_ends[a][0], layer_ends[a][1]};
    const int cb[3] = {layer_side[b], layer_ends[b][0], layer_ends[b][1]};
    for (int x : ca)
      for (int y : cb)
        if (x >= 0 && y >= 0 && (x ^ 1) == y) return true;
    const edges::Edge &ea = es.edges[a], &eb = es.edges[b];
    return ea.start == eb.start || ea.start == eb.end || ea.end == eb.start || ea.end == eb.end;
  };
  struct KeyHash {
    size_t operator()(const std::array<long long, 3>& k) const {
      return std::hash<long long>()(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  auto key = [&](const Vec3& x) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(x.x() / H)),
                                    static_cast<long long>(std::floor(x.y() / H)),
                                    static_cast<long long>(std::floor(x.z() / H))};
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> grid;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) grid[key(samples[i].p)].push_back(i);
  // Two parts of the model facing each other across empty space (two
  // boxes or a cylinder and a box a gap apart): nothing is meshed in the
  // gap, so neither side's triangles or tets need to fit across it. The
  // gap is empty where points along it are outside every tlo; never with
  // sheets, nor between edges on a common surface (a face strip between
  // them: its points are on the face only to rounding, and a chord of a
  // curved strip leaves it; random seed 57's half shell lost its rim's
  // sizes and the surface front ran on without them).
  auto empty_gap = [&](const Vec3& a, int ea, const Vec3& b, int eb) {
    if (!g.sheets.empty()) return false;
    for (int sa : es.edges[size_t(ea)].surfaces)
      for (int sb : es.edges[size_t(eb)].surfaces)
        if (sa == sb) return false;
    for (double t : {0.25, 0.5, 0.75}) {
      const Vec3 x = a + t * (b - a);
      for (const csg::TopLevelObject& o : g.tlos)
        if (g.inside(o.node, x) != csg::Tri::No) return false;
    }
    return true;
  };
  for (const Sample& s : samples) {
    const auto k = key(s.p);
    double best = H;
    int partner = -1;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            const double d = (samples[j].p - s.p).norm();
            if (d < best && !adjacent(s.edge, samples[j].edge) && !empty_gap(s.p, s.edge, samples[j].p, samples[j].edge)) {
              best = d;
              partner = j;
            }
          }
        }
    if (partner < 0) continue;
    // Across the gap h = factor d; along it up to aspect d, where the
    // chords allow: a triangle of edge l on a surface of curvature kappa
    // deviates from it by about l^2 kappa / 6, within d / 3 for
    // l <= sqrt(2 d / kappa) (as close surfaces), so the faces on the two
    // edges cannot cross (two curved faces meeting at a small angle).
    // An edge whose two faces meet nearly tangentially (a sharp wedge or a
    // cusp, normals within 30 degrees of colinear: random seed 32's plane
    // and sphere at 7.7 degrees) keeps h = d: there the faces are closer
    // than d near the edge, and flat triangles on them crossed.
    // Curved walls too (random seeds 5 and 57, half spherical shells 0.022
    // and 0.03 thick: 37186 and 24676 tets with h = d along their rims,
    // 19980 and 13381 with the aspect; 57's rim strip then takes sliver
    // triangles that the volume front closes by its last grown star,
    // DomainMesher::run).
    double kappa = 0;
    bool tangent = false;
    const Sample& other = samples[size_t(partner)];
    for (const Sample* q : {&s, &other}) {
      const std::array<int, 2>& sf = es.edges[size_t(q->edge)].surfaces;
      for (int f : sf) {
        const double k = max_curvature(g.surface(f), q->p);
        kappa = std::max(kappa, k);
      }
      const Vec3 n0 = g.surface(sf[0]).gradient(q->p).normalized(), n1 = g.surface(sf[1]).gradient(q->p).normalized();
      if (std::abs(n0.dot(n1)) > kCosTangent) tangent = true;
    }
    double hs = factor * best;
    if (aspect > factor && !tangent) {
      const double along = kappa > 0 ? std::min(aspect * best, std::sqrt(2 * best / kappa)) : aspect * best;
      hs = std::max(hs, along);
    }
    if (hs < H) add_source(s.p, std::max(hs, min_fraction * H));
  }
}

void SizeField3d::add_source(const Vec3& p, double h) { main_.add(p, h); }

// Only what asks for less than the global h (a source cannot raise h).
void SizeField3d::add_meshsize_sources(const MeshSizeFile& m) {
  for (const MeshSizeFile::Point& p : m.points)
    if (p.h < rules_.global) add_source(p.p, p.h);
  for (const MeshSizeFile::Segment& s : m.segments) {
    if (!(s.h < rules_.global)) continue;
    const double len = (s.b - s.a).norm();
    const long n = std::clamp(static_cast<long>(std::ceil(len / (0.5 * s.h))), 1L, 10000000L);
    for (long k = 0; k <= n; ++k) add_source(s.a + (s.b - s.a) * (static_cast<double>(k) / n), s.h);
  }
}

long SizeField3d::num_singular_sources() const {
  long n = 0;
  for (const Sources& t : singular_) n += t.size();
  return n;
}

int SizeField3d::Sources::build(int begin, int end, int depth) const {
  Node nd;
  nd.lo = nd.hi = src_[begin].p;
  nd.min_h = kInf;
  for (int i = begin; i < end; ++i) {
    nd.lo = nd.lo.cwiseMin(src_[i].p);
    nd.hi = nd.hi.cwiseMax(src_[i].p);
    nd.min_h = std::min(nd.min_h, src_[i].h);
  }
  nd.begin = begin;
  nd.end = end;
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(nd);
  if (end - begin > 8 && depth < 60) {
    int axis = 0;
    const Vec3 ext = nd.hi - nd.lo;
    if (ext.y() > ext[axis]) axis = 1;
    if (ext.z() > ext[axis]) axis = 2;
    const int mid = (begin + end) / 2;
    std::nth_element(src_.begin() + begin, src_.begin() + mid, src_.begin() + end,
                     [axis](const Source& a, const Source& b) { return a.p[axis] < b.p[axis]; });
    const int c0 = build(begin, mid, depth + 1);
    const int c1 = build(mid, end, depth + 1);
    nodes_[id].child[0] = c0;
    nodes_[id].child[1] = c1;
  }
  return id;
}

double SizeField3d::Sources::query(const Vec3& x, double best) const {
  if (dirty_) {
    nodes_.clear();
    if (!src_.empty()) build(0, static_cast<int>(src_.size()), 0);
    dirty_ = false;
  }
  if (nodes_.empty()) return best;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    if (nd.min_h + slope_ * box_dist(x, nd.lo, nd.hi) >= best) continue;
    if (nd.child[0] < 0) {
      for (int i = nd.begin; i < nd.end; ++i)
        best = std::min(best, src_[i].h + slope_ * (x - src_[i].p).norm());
      continue;
    }
    // Nearer child last, so it is searched first.
    const Node& c0 = nodes_[nd.child[0]];
    const Node& c1 = nodes_[nd.child[1]];
    const bool first0 = box_dist(x, c0.lo, c0.hi) <= box_dist(x, c1.lo, c1.hi);
    stack[top++] = first0 ? nd.child[1] : nd.child[0];
    stack[top++] = first0 ? nd.child[0] : nd.child[1];
  }
  return best;
}

double SizeField3d::graded(const Vec3& x, double best) const {
  for (const Sources& t : singular_) best = t.query(x, best);
  return main_.query(x, best);
}

double SizeField3d::h(const Vec3& x) const {
  double best = rules_.global;
  if (g_ && domain_limits_) best = std::min(best, rules_.domain_maxh[domain_at(*g_, x)]);
  return graded(x, best);
}

double SizeField3d::h_on_face(const Vec3& x, int surface, int din, int dout) const {
  double best = std::min({rules_.global, rules_.surface_maxh[surface], rules_.domain_maxh[din],
                          rules_.domain_maxh[dout]});
  best = std::min({best, rules_.curvature_h(edge_kappa(g_->surface(surface), surface, x), surface),
                   surface_curvature_h_[surface]});
  return graded(x, best);
}

}  // namespace mg::size3d
