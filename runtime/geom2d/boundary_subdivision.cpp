#include "geom2d/boundary_subdivision.h"

#include "geom2d/segment_tests.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

namespace mg::geom2d {

double effective_grading(const Geometry2D& g, const SubdivisionOptions& opt) {
  double s = opt.grading;
  if (g.grading > 0) s = std::min(s, 1 / g.grading);
  return s;
}

namespace {

// The loops of domain d: trace the edges with d on their left. At a vertex
// with several outgoing edges (loops touching there) take the first one
// clockwise from the edge we came along, which keeps to the same piece of
// the domain.
std::vector<std::vector<LoopEdge>> trace_loops(const BoundaryMesh& m, int d) {
  std::vector<LoopEdge> edges;
  for (std::size_t s = 0; s < m.segments.size(); ++s) {
    const BoundarySegment& seg = m.segments[s];
    if (seg.left == d) edges.push_back({seg.p0, seg.p1, static_cast<int>(s), false});
    if (seg.right == d) edges.push_back({seg.p1, seg.p0, static_cast<int>(s), true});
  }
  std::map<int, std::vector<int>> out;
  for (std::size_t e = 0; e < edges.size(); ++e) out[edges[e].p0].push_back(static_cast<int>(e));
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<LoopEdge>> loops;
  for (std::size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    std::vector<LoopEdge> loop;
    int e = static_cast<int>(first);
    while (true) {
      if (used[e]) throw std::logic_error("geom2d: boundary loops are inconsistent");
      used[e] = 1;
      loop.push_back(edges[e]);
      const int v = edges[e].p1;
      const std::vector<int>& cand = out[v];
      if (cand.empty()) throw std::logic_error("geom2d: open boundary loop");
      int next = cand[0];
      if (cand.size() > 1) {
        const Vec2 r = m.points[edges[e].p0].x - m.points[v].x;
        double best = 10;
        for (int c : cand) {
          const Vec2 o = m.points[edges[c].p1].x - m.points[v].x;
          // clockwise angle from r to o in (0, 2 pi]
          double a = std::atan2(r.x() * o.y() - r.y() * o.x(), r.dot(o));  // ccw from r to o
          double cw = -a;
          if (cw <= 0) cw += 2 * std::numbers::pi;
          if (cw < best && !(used[c] && c != static_cast<int>(first))) {
            best = cw;
            next = c;
          }
        }
      }
      if (next == static_cast<int>(first)) break;
      e = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

// The chords must not cross where the curves do not: where two curves come
// closer than the sagitta of their pieces, or one bends back near another,
// halve the curved pieces whose chords meet other than at a common end point
// (exact tests), until no chords meet. Straight pieces are never split
// (their chords are the curves, which check_crossings keeps apart).
void separate_chords(const Geometry2D& g, std::vector<std::vector<double>>& ts) {
  struct Chord {
    int curve, k;
    Vec2 a, b;
  };
  for (int round = 0; round < 30; ++round) {
    std::vector<Chord> ch;
    for (std::size_t ci = 0; ci < ts.size(); ++ci) {
      const Curve& c = g.curves[ci].curve;
      for (std::size_t k = 0; k + 1 < ts[ci].size(); ++k)
        ch.push_back({static_cast<int>(ci), static_cast<int>(k), c.eval(ts[ci][k]), c.eval(ts[ci][k + 1])});
    }
    std::sort(ch.begin(), ch.end(),
              [](const Chord& p, const Chord& q) { return std::min(p.a.x(), p.b.x()) < std::min(q.a.x(), q.b.x()); });
    std::set<std::pair<int, int>> split;
    for (std::size_t i = 0; i < ch.size(); ++i) {
      const Chord& p = ch[i];
      const double pxmax = std::max(p.a.x(), p.b.x());
      for (std::size_t j = i + 1; j < ch.size() && std::min(ch[j].a.x(), ch[j].b.x()) <= pxmax; ++j) {
        const Chord& q = ch[j];
        if (std::max(p.a.y(), p.b.y()) < std::min(q.a.y(), q.b.y()) ||
            std::max(q.a.y(), q.b.y()) < std::min(p.a.y(), p.b.y()))
          continue;
        if (!segments_meet_elsewhere(p.a, p.b, q.a, q.b)) continue;
        for (const Chord* c : {&p, &q})
          if (g.curves[c->curve].curve.kind() != CurveKind::Line) split.insert({c->curve, c->k});
      }
    }
    if (split.empty()) return;
    for (auto it = split.rbegin(); it != split.rend(); ++it) {
      const auto [ci, k] = *it;
      const Curve& c = g.curves[ci].curve;
      std::vector<double>& t = ts[ci];
      const double s = 0.5 * (c.length(0, t[k]) + c.length(0, t[k + 1]));
      t.insert(t.begin() + k + 1, c.param_at_length(s));
    }
  }
}

}  // namespace

BoundaryMesh subdivide_boundary(const Geometry2D& g, const SubdivisionOptions& opt) {
  BoundaryMesh m;
  const std::size_t nc = g.curves.size();

  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  for (std::size_t i = 0; i < nc; ++i) {
    Vec2 a, b;
    g.curves[i].curve.bbox(a, b);
    if (i == 0) lo = a, hi = b;
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  const double diam = std::max((hi - lo).norm(), 1e-300);
  const double hglob = std::isfinite(opt.maxh) ? opt.maxh : diam;
  const double slope = effective_grading(g, opt);

  auto dom_maxh = [&](int d) { return d >= 1 && d <= g.num_domains() ? g.domain(d).maxh : kNoMaxh; };
  auto raw_h = [&](const GeomCurve& c, double t) {
    double h = std::min({hglob, c.maxh, dom_maxh(c.left), dom_maxh(c.right)});
    const double k = std::abs(c.curve.curvature(t));
    if (k > 0) h = std::min(h, opt.curvature_factor / k);
    return std::max(h, opt.hmin);
  };

  // ---- the size field: sources at points with maxh and along every curve
  m.size = std::make_shared<PointSourceSizeField>(std::max(hglob, opt.hmin), slope);
  for (const GeomPoint& p : g.points)
    if (std::isfinite(p.maxh)) m.size->add(p.x, std::max(p.maxh, opt.hmin));
  for (const GeomCurve& c : g.curves) {
    const Curve& k = c.curve;
    const double L = k.length();
    double s = 0;
    while (true) {
      const double t = k.param_at_length(s);
      const double h = raw_h(c, t);
      m.size->add(k.eval(t), h);
      if (s >= L) break;
      // a quarter of the local size, looking ahead once for growing
      // curvature: between two sources the cones exceed the requested size
      // by at most grading * step / 2 = grading / 8 of it
      double step = h / 4;
      step = std::min(step, raw_h(c, k.param_at_length(std::min(L, s + step))) / 4);
      s = std::min(L, s + std::max(step, 1e-6 * L));
    }
  }
  m.size->build();

  // ---- how many pieces each curve needs at least: a closed curve 3, two
  // curves between the same two vertices 2 each (else the loop collapses)
  std::vector<int> nmin(nc, 1);
  {
    std::map<std::pair<int, int>, std::vector<int>> by_ends;
    for (std::size_t i = 0; i < nc; ++i) {
      const GeomCurve& c = g.curves[i];
      if (c.v0 == c.v1) nmin[i] = 3;
      else by_ends[{std::min(c.v0, c.v1), std::max(c.v0, c.v1)}].push_back(static_cast<int>(i));
    }
    for (auto& [ends, list] : by_ends)
      if (list.size() > 1)
        for (int i : list) nmin[i] = std::max(nmin[i], 2);
  }

  // ---- split the curves: parameters of the cuts, 0 and 1 included
  std::vector<std::vector<double>> ts(nc);
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const Curve& k = g.curves[ci].curve;
    const double L = k.length();
    // tabulate G(s) = integral of ds / h on a grid fine against h (uniform
    // in t; arc lengths by quadrature on the small steps)
    double hlo = m.size->h(k.start());
    for (int j = 0; j <= 64; ++j) hlo = std::min(hlo, m.size->h(k.eval(j / 64.0)));
    const int M = static_cast<int>(std::clamp(std::ceil(16 * L / hlo), 64.0, 400000.0));
    std::vector<double> S(M + 1), G(M + 1), T(M + 1);
    double hprev = 0;
    for (int j = 0; j <= M; ++j) {
      T[j] = static_cast<double>(j) / M;
      S[j] = j == 0 ? 0.0 : j == M ? L : S[j - 1] + k.length(T[j - 1], T[j]);
      const double h = m.size->h(k.eval(T[j]));
      G[j] = j == 0 ? 0.0 : G[j - 1] + 0.5 * (S[j] - S[j - 1]) * (1 / h + 1 / hprev);
      hprev = h;
    }
    const double F = G[M];
    // round up (as Netgen does), so pieces are at most about h long
    const int n = std::max(nmin[ci], static_cast<int>(std::ceil(F - 1e-9)));
    ts[ci].push_back(0.0);
    int j = 0;
    for (int p = 1; p < n; ++p) {
      const double target = F * p / n;
      while (j + 1 < M && G[j + 1] < target) ++j;
      const double f = G[j + 1] > G[j] ? (target - G[j]) / (G[j + 1] - G[j]) : 0.5;
      ts[ci].push_back(k.param_at_length(S[j] + f * (S[j + 1] - S[j])));
    }
    ts[ci].push_back(1.0);
  }
  separate_chords(g, ts);

  // ---- points and segments
  std::vector<int> vertex_point(g.points.size(), -1);
  auto vertex = [&](int v, int curve, double t) {
    if (vertex_point[v] < 0) {
      vertex_point[v] = static_cast<int>(m.points.size());
      m.points.push_back({g.points[v].x, curve, t, v});
    }
    return vertex_point[v];
  };
  m.curve_points.resize(nc);
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const GeomCurve& c = g.curves[ci];
    const int ic = static_cast<int>(ci);
    const std::vector<double>& t = ts[ci];
    std::vector<int>& pts = m.curve_points[ci];
    pts.push_back(vertex(c.v0, ic, 0.0));
    for (std::size_t q = 1; q + 1 < t.size(); ++q) {
      pts.push_back(static_cast<int>(m.points.size()));
      m.points.push_back({c.curve.eval(t[q]), ic, t[q], -1});
    }
    pts.push_back(vertex(c.v1, ic, 1.0));
    for (std::size_t q = 0; q + 1 < pts.size(); ++q) {
      BoundarySegment seg;
      seg.p0 = pts[q];
      seg.p1 = pts[q + 1];
      seg.curve = ic;
      seg.t0 = t[q];
      seg.t1 = t[q + 1];
      seg.bc = c.bc;
      seg.left = c.left;
      seg.right = c.right;
      m.segments.push_back(seg);
    }
  }

  // ---- loops per domain
  m.domains.resize(g.num_domains());
  for (int d = 1; d <= g.num_domains(); ++d) {
    DomainBoundary& db = m.domains[d - 1];
    db.domain = d;
    db.maxh = std::max(std::min(hglob, g.domain(d).maxh), opt.hmin);
    db.loops = trace_loops(m, d);
  }
  return m;
}

}  // namespace mg::geom2d
