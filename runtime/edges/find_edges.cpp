#include "edges/find_edges.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <sstream>

#include "edges/curve.h"
#include "edges/local_faces.h"
#include "edges/subdivide.h"

namespace mg::edges {

using csg::SpecialPoint;

namespace {

struct Port {
  int vertex = -1;
  std::array<int, 2> pair{-1, -1};
  Vec3 dir = Vec3::Zero();
  bool conditional = false;
  bool used = false;
  // Where a face lies on a surface tangent to one of the pair (section
  // 3.3), the surfaces carrying the faces: the same edge is then also the
  // curve of other pairs (the cylinder's and the sphere's with the end
  // plane), found once.
  std::vector<int> tangent_faces;
};

std::array<int, 2> sorted_pair(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

class EdgeFinder {
 public:
  EdgeFinder(const csg::Geometry& g, const csg::SpecialPoints& sp, const EdgeOptions& opt)
      : g_(g), sp_(sp), opt_(opt), scale_(geometry_scale(g)), rules_(SizeRules::from(g, opt, scale_)) {
    out_.vertices = sp.vertices;
  }

  EdgeSet run() {
    make_ports();
    // Unconditional starts first (4.1).
    for (size_t i = 0; i < ports_.size(); ++i)
      if (!ports_[i].conditional && !ports_[i].used) {
        if (covered_by_tangent_edge(ports_[i])) {
          ports_[i].used = true;
          continue;
        }
        start_at(static_cast<int>(i));
      }
    // Conditional points on edges already found are dropped; each other one
    // starts a closed edge.
    for (size_t i = 0; i < ports_.size(); ++i) {
      Port& p = ports_[i];
      if (!p.conditional || p.used) continue;
      if (on_some_edge(p) || covered_by_tangent_edge(p)) {
        p.used = true;
        continue;
      }
      start_at(static_cast<int>(i));
    }
    split_digons();
    return std::move(out_);
  }

 private:
  // A short step along dir, back onto the curve: does the curve bound a
  // domain there? The surfaces of its faces if some face lies on a tangent
  // surface.
  bool really_bounds(const std::array<int, 2>& pr, const Vec3& v, const Vec3& dir,
                     std::vector<int>* tangent_faces) const {
    const double delta = 1e-4 * scale_;
    Vec3 q;
    if (!project_to_edge(g_.surface(pr[0]), g_.surface(pr[1]), v + delta * dir, scale_, &q))
      return false;
    if ((q - v).dot(dir) < 0.5 * delta) return false;
    const LocalFaces lf = local_faces(g_, pr[0], pr[1], q, 1e-4 * delta, probe());
    if (lf.tangent) *tangent_faces = lf.face_surfaces();
    return lf.is_edge();
  }

  // The distance at which a face is told from a surface tangent to it.
  double probe() const { return 1e-3 * scale_; }

  // Is a port with faces on tangent surfaces on an edge found already with
  // the same faces (the vertex and a short step along its direction)?
  bool covered_by_tangent_edge(const Port& p) const {
    if (p.tangent_faces.empty()) return false;
    const Vec3& v = sp_.vertices[p.vertex];
    const Vec3 w = v + 1e-4 * scale_ * p.dir;
    for (size_t i = 0; i < out_.edges.size(); ++i)
      if (edge_faces_[i] == p.tangent_faces && lies_on_edge(out_.edges[i], v, scale_) &&
          lies_on_edge(out_.edges[i], w, scale_))
        return true;
    return false;
  }

  // A point of the curve (polyline through it) at a fraction of its arc
  // length, projected back onto the curve.
  Vec3 curve_point(const csg::Surface& s1, const csg::Surface& s2, const std::vector<Vec3>& c,
                   double fraction) const {
    double total = 0;
    for (size_t i = 1; i < c.size(); ++i) total += (c[i] - c[i - 1]).norm();
    double want = fraction * total;
    Vec3 x = c[c.size() / 2];
    for (size_t i = 1; i < c.size(); ++i) {
      const double l = (c[i] - c[i - 1]).norm();
      if (want <= l || i + 1 == c.size()) {
        x = c[i - 1] + (l > 0 ? std::min(want / l, 1.0) : 0.0) * (c[i] - c[i - 1]);
        break;
      }
      want -= l;
    }
    Vec3 q;
    return project_to_edge(s1, s2, x, scale_, &q) ? q : x;
  }

  // The first of a few points along the curve (its middle first) farther
  // than clearance from every special point; the middle if none is.
  Vec3 face_sample_point(const csg::Surface& s1, const csg::Surface& s2, const std::vector<Vec3>& c,
                         double clearance) const {
    Vec3 first = Vec3::Zero();
    bool have_first = false;
    for (const double f : {0.5, 0.375, 0.625, 0.3, 0.7}) {
      const Vec3 x = curve_point(s1, s2, c, f);
      if (!have_first) first = x, have_first = true;
      bool clear = true;
      for (const Vec3& v : sp_.vertices)
        if ((v - x).norm() <= clearance) {
          clear = false;
          break;
        }
      if (clear) return x;
    }
    return first;
  }

  void add_port(int vertex, const std::array<int, 2>& pr, const Vec3& dir, bool conditional) {
    for (const Port& p : ports_)
      if (p.vertex == vertex && p.pair == pr && p.dir.dot(dir) > 1 - 1e-9) return;
    std::vector<int> tangent_faces;
    if (!really_bounds(pr, sp_.vertices[vertex], dir, &tangent_faces)) return;
    ports_.push_back({vertex, pr, dir, conditional, false, std::move(tangent_faces)});
  }

  void make_ports() {
    const int nv = static_cast<int>(sp_.vertices.size());
    std::vector<std::vector<const SpecialPoint*>> at(nv);
    for (const SpecialPoint& p : sp_.points) at[p.vertex].push_back(&p);
    for (int v = 0; v < nv; ++v) {
      bool uncond = false;
      for (const SpecialPoint* p : at[v]) uncond = uncond || p->unconditional();
      const Vec3& x = sp_.vertices[v];
      for (const SpecialPoint* p : at[v]) {
        if (p->unconditional() != uncond) continue;
        // A cone's apex alone (no second surface): no edge starts there.
        if (p->kind == SpecialPoint::Kind::Apex) continue;
        std::vector<std::array<int, 2>> pairs;
        if (p->kind == SpecialPoint::Kind::Cross) {
          const auto& s = p->surfaces;
          pairs = {sorted_pair(s[0], s[1]), sorted_pair(s[0], s[2]), sorted_pair(s[1], s[2])};
        } else {
          pairs = {sorted_pair(p->surfaces[0], p->surfaces[1])};
        }
        for (const auto& pr : pairs) {
          const Vec3 t = curve_tangent(g_.surface(pr[0]), g_.surface(pr[1]), x);
          const Vec3 c = g_.surface(pr[0]).gradient(x).cross(g_.surface(pr[1]).gradient(x));
          const double sin = c.norm() / (g_.surface(pr[0]).gradient(x).norm() *
                                         g_.surface(pr[1]).gradient(x).norm());
          if (sin > 1e-6) {
            for (double sg : {1.0, -1.0}) add_port(v, pr, sg * t, !uncond);
          } else if (p->kind == SpecialPoint::Kind::Degenerate) {
            // Colinear normals (3.3): the tangents come from the form (7).
            for (const Vec3& d : p->tangents) add_port(v, pr, d, false);
          }
        }
      }
    }
  }

  bool on_some_edge(const Port& p) const {
    for (const Edge& e : out_.edges)
      if (e.surfaces == p.pair && lies_on_edge(e, sp_.vertices[p.vertex], scale_)) return true;
    return false;
  }

  void start_at(int pi) {
    Port& P = ports_[pi];
    P.used = true;
    std::vector<FollowTarget> targets;
    for (size_t k = 0; k < ports_.size(); ++k) {
      const Port& q = ports_[k];
      if (q.used || q.pair != P.pair) continue;
      // Conditional ends only where this edge started (a closed edge).
      if (q.conditional && q.vertex != P.vertex) continue;
      targets.push_back({static_cast<int>(k), sp_.vertices[q.vertex], q.dir});
    }
    const double step = opt_.max_step_over_h * rules_.global;
    const csg::Surface& s1 = g_.surface(P.pair[0]);
    const csg::Surface& s2 = g_.surface(P.pair[1]);
    FollowResult r = follow_curve(s1, s2, sp_.vertices[P.vertex], P.dir, targets, step, scale_, opt_);
    out_.follow_steps += r.steps;
    out_.rejected_steps += r.rejected;
    if (!r.ok) {
      std::ostringstream m;
      const Vec3& x = sp_.vertices[P.vertex];
      m << "edge of surfaces " << P.pair[0] << " (" << s1.describe() << ") and " << P.pair[1] << " ("
        << s2.describe() << ") from (" << x[0] << ", " << x[1] << ", " << x[2] << ") along ("
        << P.dir[0] << ", " << P.dir[1] << ", " << P.dir[2] << "): " << r.error;
      out_.problems.push_back(m.str());
      return;
    }
    Port& Q = ports_[r.target];
    Q.used = true;
    Edge e;
    e.surfaces = P.pair;
    e.start = P.vertex;
    e.end = Q.vertex;
    e.closed = e.start == e.end;
    e.sign = r.sign;
    e.curve = std::move(r.curve);
    // The faces and domains at a point inside the edge (they cannot change
    // between special points). Not at a special point of other surfaces
    // that the edge passes through without ending there (a cylinder lying
    // on a box face touches the edge of that face at one point: there the
    // face is no boundary, and the edge would get the wrong faces).
    const double chord = (e.curve.back() - e.curve.front()).norm();
    const double eps = std::min(1e-6 * scale_, 1e-4 * (e.closed ? scale_ : chord));
    const Vec3 mid = face_sample_point(s1, s2, e.curve, 1e-3 * (e.closed ? scale_ : chord));
    const LocalFaces lf = local_faces(g_, e.surfaces[0], e.surfaces[1], mid, eps, probe());
    e.faces = lf.faces;
    subdivide_edge(g_, rules_, scale_, &e);
    out_.edges.push_back(std::move(e));
    edge_faces_.push_back(lf.tangent ? lf.face_surfaces() : std::vector<int>{});
    // Conditional points met on the way are dropped (4.1).
    for (Port& q : ports_)
      if (q.conditional && !q.used && q.pair == P.pair &&
          lies_on_edge(out_.edges.back(), sp_.vertices[q.vertex], scale_))
        q.used = true;
    // And the ports of other pairs on this edge where a face is tangent.
    for (Port& q : ports_)
      if (!q.used && covered_by_tangent_edge(q)) q.used = true;
  }

  // Two edges between the same two vertices (a face bounded by both, a
  // lens: random seed 67, where a cone's end disc crosses a box face by
  // 0.012 and the face y = 4 gets a lens 0.32 long between the cone's arc
  // and the disc's line) subdivided in one piece each would be the same
  // segment: the lens has no area, the face around it no hole, and the
  // faces on both edges cross it. A curved edge of such a pair gets two
  // pieces at least, so the two polylines differ.
  void split_digons() {
    std::map<std::pair<int, int>, int> ends;  // open edges per pair of end vertices
    for (const Edge& e : out_.edges)
      if (!e.closed) ++ends[std::minmax(e.start, e.end)];
    for (Edge& e : out_.edges) {
      if (e.closed || e.points.size() != 2 || ends[std::minmax(e.start, e.end)] < 2) continue;
      const Vec3 a = e.curve.front(), b = e.curve.back();
      double off = 0;
      for (const Vec3& p : e.curve) off = std::max(off, segment_distance(p, a, b));
      if (off > 1e-9 * scale_ + 1e-6 * (b - a).norm()) {
        e.min_pieces = 2;
        subdivide_edge(g_, rules_, scale_, &e);
      }
    }
  }

  const csg::Geometry& g_;
  const csg::SpecialPoints& sp_;
  EdgeOptions opt_;
  double scale_;
  SizeRules rules_;
  std::vector<Port> ports_;
  EdgeSet out_;
  std::vector<std::vector<int>> edge_faces_;  // per edge: tangent_faces as for a Port
};

}  // namespace

double geometry_scale(const csg::Geometry& g) {
  if (g.num_point_objects() == 0) return 1;
  const Vec3 lo = g.objects_box().lo, hi = g.objects_box().hi;  // tlos and sheets
  const double d = (hi - lo).norm();
  return d > 0 ? d : 1;
}

bool lies_on_edge(const Edge& e, const Vec3& p, double scale) {
  for (size_t i = 0; i + 1 < e.curve.size(); ++i) {
    const double len = (e.curve[i + 1] - e.curve[i]).norm();
    if (segment_distance(p, e.curve[i], e.curve[i + 1]) <= 0.05 * len + 1e-9 * scale) return true;
  }
  return false;
}

EdgeSet find_edges(const csg::Geometry& g, const csg::SpecialPoints& sp, const EdgeOptions& opt) {
  return EdgeFinder(g, sp, opt).run();
}

}  // namespace mg::edges
