#include "surface/close_edges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "edges/curve.h"
#include "edges/find_edges.h"

namespace mg::surface {

namespace {

bool joins(const edges::Edge& e, int a, int b) {
  return (e.surfaces[0] == a && e.surfaces[1] == b) || (e.surfaces[0] == b && e.surfaces[1] == a);
}

// The nearest point of the polyline c to x, and its arc length from c[0].
Vec3 nearest_on(const std::vector<Vec3>& c, const Vec3& x, double* arc) {
  double best = std::numeric_limits<double>::infinity(), run = 0;
  Vec3 out = c[0];
  *arc = 0;
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const Vec3 d = c[i + 1] - c[i];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((x - c[i]).dot(d) / l2, 0.0, 1.0) : 0.0;
    const Vec3 p = c[i] + t * d;
    if ((p - x).norm() < best) {
      best = (p - x).norm();
      out = p;
      *arc = run + t * std::sqrt(l2);
    }
    run += std::sqrt(l2);
  }
  return out;
}

// The nearest point of the edge of f and s2 to a, from a guess near it (the
// nearest point of the followed polyline, whose chords put it off by up to
// the gap times their turning angle): projected onto the curve, then moved
// along its tangent by the component of a - x and projected again, until
// a - x is normal to the curve.
Vec3 nearest_on_curve(const csg::Surface& f, const csg::Surface& s2, const Vec3& guess, const Vec3& a,
                      double scale) {
  Vec3 x;
  if (!edges::project_to_edge(f, s2, guess, scale, &x)) return guess;
  for (int it = 0; it < 30; ++it) {
    const Vec3 t = f.gradient(x).cross(s2.gradient(x));
    if (!(t.norm() > 0)) break;
    Vec3 y;
    if (!edges::project_to_edge(f, s2, x + (a - x).dot(t) / t.squaredNorm() * t, scale, &y)) break;
    const double moved = (y - x).norm();
    x = y;
    if (!(moved > 1e-15 * scale)) break;
  }
  return x;
}

std::string head(const csg::Identification& id) {
  return "identify closeedges (at " + std::to_string(id.loc.line) + ":" + std::to_string(id.loc.col) + "): ";
}

// A closed pair: the images of the source's n points (points[n] is
// points[0]), the one nearest the image's vertex replaced by it and the
// image's points starting there, in the direction in which the images'
// positions along the image's curve grow; they must go round once, in
// order (p->shift, p->reversed).
std::string map_closed(const csg::Geometry& g, const csg::Identification& id, double scale, const edges::Edge& src,
                       const Vec3& vertex, edges::Edge* img, CloseEdgePair* p) {
  const size_t n = src.points.size() - 1;
  const std::string bad = head(id) + "the points of the closed edge with '" + id.name1 +
                          "' do not map in order onto the closed edge with '" + id.name2 +
                          "' (its nearest points there); the edges are not close and alike";
  if (n < 3) return bad;
  double len = 0;
  for (size_t i = 0; i + 1 < img->curve.size(); ++i) len += (img->curve[i + 1] - img->curve[i]).norm();
  std::vector<Vec3> proj(n);
  std::vector<double> arc(n);
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 guess = nearest_on(img->curve, src.points[i], &arc[i]);
    proj[i] = nearest_on_curve(g.surface(id.facet), g.surface(id.s2), guess, src.points[i], scale);
    if ((proj[i] - vertex).norm() < (proj[j] - vertex).norm()) j = i;
  }
  // Forward distance along the closed curve from position a to b.
  auto fwd = [&](double a, double b) { return b >= a ? b - a : b - a + len; };
  p->shift = static_cast<int>(j);
  p->reversed = fwd(arc[j], arc[(j + 1) % n]) > 0.5 * len;
  double total = 0;
  for (size_t i = 1; i <= n; ++i) {
    const double a = arc[size_t(p->source_of(static_cast<int>(i - 1), static_cast<int>(n)))];
    const double b = arc[size_t(p->source_of(static_cast<int>(i), static_cast<int>(n)))];
    const double d = p->reversed ? fwd(b, a) : fwd(a, b);
    if (!(d > 0) || !(d < 0.5 * len)) return bad;
    total += d;
  }
  if (!(std::abs(total - len) < 0.5 * len)) return bad;  // once round
  std::vector<Vec3> pts(n + 1);
  std::vector<double> h(n + 1);
  for (size_t i = 0; i <= n; ++i) {
    const size_t k = size_t(p->source_of(static_cast<int>(i), static_cast<int>(n)));
    pts[i] = proj[k];
    h[i] = src.h[k];
  }
  pts.front() = pts.back() = vertex;
  img->points = std::move(pts);
  img->h = std::move(h);
  return "";
}

}  // namespace

std::string match_close_edges(const csg::Geometry& g, edges::EdgeSet& es, std::vector<CloseEdgePair>* pairs) {
  const double scale = edges::geometry_scale(g);
  const int ne = static_cast<int>(es.edges.size());
  const size_t first = pairs->size();
  for (size_t k = 0; k < g.identifications.size(); ++k) {
    const csg::Identification& id = g.identifications[k];
    if (id.kind != csg::Identification::Kind::CloseEdges) continue;
    std::vector<int> sources, images;
    for (int e = 0; e < ne; ++e) {
      const edges::Edge& ed = es.edges[e];
      if (ed.curve.size() < 2 || ed.points.size() < 2) continue;
      if (joins(ed, id.facet, id.s1)) sources.push_back(e);
      if (joins(ed, id.facet, id.s2)) images.push_back(e);
    }
    if (sources.empty()) return head(id) + "the facet and '" + id.name1 + "' have no edge in common";
    if (images.empty()) return head(id) + "the facet and '" + id.name2 + "' have no edge in common";
    std::vector<int> taken(ne, 0);
    for (int a : sources) {
      const edges::Edge& src = es.edges[a];
      // The image: the edge F-S2 (open for an open source, closed for a
      // closed one) nearest to the source's start, middle and end (a closed
      // one: at four quarters of its curve).
      const size_t nc = src.curve.size();
      std::vector<Vec3> probes = {src.points.front(), src.curve[nc / 2], src.points.back()};
      if (src.closed) probes = {src.curve[0], src.curve[nc / 4], src.curve[nc / 2], src.curve[3 * nc / 4]};
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity(), arc = 0;
      for (int b : images) {
        const edges::Edge& img = es.edges[b];
        if (img.closed != src.closed) continue;
        double d = 0;
        for (const Vec3& x : probes) d += (nearest_on(img.curve, x, &arc) - x).norm();
        if (d < best_d) {
          best_d = d;
          best = b;
        }
      }
      if (best < 0)
        return head(id) + "an edge with '" + id.name1 + "' has no " + (src.closed ? "closed" : "open") +
               " edge with '" + id.name2 + "' near it";
      if (taken[best]) return head(id) + "two edges with '" + id.name1 + "' are nearest to one edge with '" + id.name2 + "'";
      taken[best] = 1;
      const edges::Edge& img = es.edges[best];
      const Vec3& s0 = es.vertices[src.start];
      const bool rev = !src.closed && (es.vertices[img.end] - s0).norm() < (es.vertices[img.start] - s0).norm();
      CloseEdgePair pair{static_cast<int>(k), a, best, rev};
      pair.closed = src.closed;
      pairs->push_back(pair);
    }
  }
  // Each image takes its source's points, moved to their nearest points of
  // its curve (projected onto F and S2); its end points stay its vertices.
  for (size_t q = first; q < pairs->size(); ++q) {
    CloseEdgePair& p = (*pairs)[q];
    const csg::Identification& id = g.identifications[p.id];
    const edges::Edge& src = es.edges[p.source];
    edges::Edge& img = es.edges[p.image];
    if (p.closed) {
      const std::string err = map_closed(g, id, scale, src, es.vertices[img.start], &img, &p);
      if (!err.empty()) return err;
      continue;
    }
    const size_t n = src.points.size();
    std::vector<Vec3> pts(n);
    std::vector<double> h(n), arc(n, 0);
    for (size_t i = 0; i < n; ++i) {
      const size_t k = p.reversed ? n - 1 - i : i;
      const Vec3 guess = nearest_on(img.curve, src.points[k], &arc[i]);
      pts[i] = nearest_on_curve(g.surface(id.facet), g.surface(id.s2), guess, src.points[k], scale);
      h[i] = src.h[k];
    }
    pts.front() = es.vertices[img.start];
    pts.back() = es.vertices[img.end];
    arc.front() = 0;
    arc.back() = std::numeric_limits<double>::infinity();
    // In order along the image, none twice: else the rungs of the strip cross.
    for (size_t i = 1; i < n; ++i)
      if (!(arc[i] > arc[i - 1]))
        return head(id) + "the points of the edge with '" + id.name1 + "' do not map in order onto the edge with '" +
               id.name2 + "' (its nearest points there); the edges are not close and alike";
    img.points = std::move(pts);
    img.h = std::move(h);
  }
  return "";
}

std::string mesh_close_edge_strips(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                   const std::vector<CloseEdgePair>& pairs,
                                   std::vector<std::vector<std::array<int, 3>>>& tris, std::vector<char>& made,
                                   std::vector<std::array<int, 3>>* idents) {
  (void)es;
  for (const CloseEdgePair& p : pairs) {
    const csg::Identification& id = g.identifications[p.id];
    const std::vector<int>& P = fs.edge_points[p.source];
    std::vector<int> Q = fs.edge_points[p.image];
    if (P.size() != Q.size() || P.size() < 2) return head(id) + "the two edges have different subdivisions";
    const size_t n = P.size() - 1;
    if (p.closed) {
      // Q[k]: the image of source point k (Q[n] = Q[0]).
      const std::vector<int> img = Q;
      for (size_t i = 0; i < n; ++i) Q[size_t(p.source_of(static_cast<int>(i), static_cast<int>(n)))] = img[i];
      Q[n] = Q[0];
    } else if (p.reversed) {
      std::reverse(Q.begin(), Q.end());
    }
    for (size_t i = 0; i + (p.closed ? 1 : 0) <= n; ++i)
      if (P[i] != Q[i]) idents->push_back({P[i], Q[i], p.id + 1});
    std::set<std::pair<int, int>> rails;  // the segments of the two edges
    for (size_t i = 0; i < n; ++i) {
      rails.insert(std::minmax(P[i], P[i + 1]));
      rails.insert(std::minmax(Q[i], Q[i + 1]));
    }
    for (size_t fi = 0; fi < fs.faces.size(); ++fi) {
      const FaceInfo& f = fs.faces[fi];
      const auto has = [&](int e) { return std::binary_search(f.edges.begin(), f.edges.end(), e); };
      if (f.surface != id.facet || !has(p.source) || !has(p.image)) continue;
      const std::string not_strip = head(id) + "the face of the facet between the edges with '" + id.name1 +
                                    "' and '" + id.name2 + "' is no strip between them";
      if (made[fi]) return not_strip + " (it lies between two pairs of edges)";
      // The other boundary segments: a chain from each end of the source to
      // the same end of the image (none where the two edges meet there).
      std::map<int, std::vector<int>> adj;
      size_t others = 0;
      for (const auto& s : f.boundary) {
        if (rails.count(std::minmax(s[0], s[1]))) continue;
        adj[s[0]].push_back(s[1]);
        adj[s[1]].push_back(s[0]);
        ++others;
      }
      auto chain = [&](int from, int to, std::vector<int>* out) {
        out->assign(1, from);
        int prev = -1, cur = from;
        while (cur != to) {
          auto it = adj.find(cur);
          if (it == adj.end() || out->size() > others + 1) return false;
          int next = -1, count = 0;
          for (int v : it->second)
            if (v != prev) next = v, ++count;
          if (count != 1) return false;
          prev = cur;
          cur = next;
          out->push_back(cur);
        }
        return true;
      };
      // Closed edges: an annulus, bounded by the two alone.
      std::vector<int> c0{P[0], Q[0]}, cn{P[n], Q[n]};
      if (p.closed) {
        if (others != 0) return not_strip + " (other edges bound it too)";
      } else if (!chain(P[0], Q[0], &c0) || !chain(P[n], Q[n], &cn) || c0.size() + cn.size() - 2 != others) {
        return not_strip + " (its other edges do not join their ends)";
      }
      // The quadrilaterals (P_i, P_i+1, Q_i+1, Q_i) in this cyclic order;
      // at an end with a chain of several segments, a fan over the chain.
      std::vector<std::array<int, 3>> t;
      auto fan_first = [&](const std::vector<int>& c, int x, int y) {  // c from P_0 to Q_0
        const size_t m = c.size() - 1, J = m / 2;
        for (size_t j = 0; j < m; ++j) t.push_back(j < J ? std::array<int, 3>{x, c[j + 1], c[j]}
                                                         : std::array<int, 3>{y, c[j + 1], c[j]});
        t.push_back({x, y, c[J]});
      };
      auto fan_last = [&](const std::vector<int>& c, int x, int y) {  // c from P_n to Q_n
        const size_t m = c.size() - 1, J = m / 2;
        for (size_t j = 0; j < m; ++j) t.push_back(j < J ? std::array<int, 3>{x, c[j], c[j + 1]}
                                                         : std::array<int, 3>{c[j], c[j + 1], y});
        t.push_back({x, c[J], y});
      };
      for (size_t i = 0; i < n; ++i) {
        const bool first = i == 0 && c0.size() > 2, last = i + 1 == n && cn.size() > 2;
        if (first && last) return not_strip + " (each edge must have two segments or more)";
        if (first) {
          fan_first(c0, P[1], Q[1]);
        } else if (last) {
          fan_last(cn, P[n - 1], Q[n - 1]);
        } else {
          const Vec3 &a = fs.points[P[i]], &b = fs.points[P[i + 1]], &c = fs.points[Q[i + 1]], &d = fs.points[Q[i]];
          if ((c - a).norm() <= (b - d).norm()) {
            t.push_back({P[i], P[i + 1], Q[i + 1]});
            t.push_back({P[i], Q[i + 1], Q[i]});
          } else {
            t.push_back({P[i], P[i + 1], Q[i]});
            t.push_back({P[i + 1], Q[i + 1], Q[i]});
          }
        }
      }
      // Where the two edges meet, a quadrilateral is a triangle.
      t.erase(std::remove_if(t.begin(), t.end(),
                             [](const std::array<int, 3>& x) { return x[0] == x[1] || x[1] == x[2] || x[0] == x[2]; }),
              t.end());
      // One orientation for all (along grad f when flipped to it): a
      // triangle against the others folds over them.
      const csg::Surface& surf = g.surface(id.facet);
      int pos = 0, neg = 0;
      for (const auto& x : t) {
        const Vec3 &a = fs.points[x[0]], &b = fs.points[x[1]], &c = fs.points[x[2]];
        const double s = (b - a).cross(c - a).dot(surf.gradient((a + b + c) / 3));
        (s > 0 ? pos : neg) += 1;
      }
      if (pos && neg)
        return head(id) + "the strip between the edges with '" + id.name1 + "' and '" + id.name2 +
               "' folds (its matched points do not face each other across it)";
      if (neg)
        for (auto& x : t) std::swap(x[1], x[2]);
      tris[fi] = std::move(t);
      made[fi] = 1;
    }
  }
  return "";
}

}  // namespace mg::surface
