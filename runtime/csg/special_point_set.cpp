// Collecting the special points of all tlos (section 3) with the tangents of
// the edges leaving them (section 4.1 starts edges there).
#include <algorithm>
#include <cmath>

#include "csg/special_points.h"

namespace mg::csg {

namespace {

void add_stats(BisectionStats* to, const BisectionStats& s) {
  if (to->boxes_per_level.size() < s.boxes_per_level.size())
    to->boxes_per_level.resize(s.boxes_per_level.size(), 0);
  for (size_t i = 0; i < s.boxes_per_level.size(); ++i) to->boxes_per_level[i] += s.boxes_per_level[i];
  to->newton_runs += s.newton_runs;
  to->rejected_ill_conditioned += s.rejected_ill_conditioned;
  to->unresolved += s.unresolved;
  to->duplicates += s.duplicates;
  to->touching += s.touching;
  to->truncated = to->truncated || s.truncated;
}

}  // namespace

bool project_to_curve(const Surface& s1, const Surface& s2, const Vec3& x0, double tol, Vec3* out) {
  Vec3 x = x0;
  for (int it = 0; it < 30; ++it) {
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = s1.gradient(x).transpose();
    J.row(1) = s2.gradient(x).transpose();
    Eigen::Vector2d F(s1.value(x), s2.value(x));
    Eigen::Matrix2d JJ = J * J.transpose();
    if (!(std::abs(JJ.determinant()) > 1e-20 * JJ.squaredNorm())) return false;
    Vec3 step = J.transpose() * JJ.ldlt().solve(F);
    x -= step;
    if (step.norm() <= tol) {
      *out = x;
      return true;
    }
  }
  return false;
}

std::vector<Vec3> edge_directions(const Geometry& g, int tlo, int s1, int s2, const Vec3& p) {
  const Surface& a = g.surface(s1);
  const Surface& b = g.surface(s2);
  const TopLevelObject& t = g.point_object(tlo);
  double scale = t.bbox.diameter() + 1e-300;
  Vec3 dir = a.gradient(p).cross(b.gradient(p));
  std::vector<Vec3> out;
  if (!(dir.norm() > 0)) return out;
  dir.normalize();
  // Short step: small against the geometry, large against the tolerance.
  double step = 1e-4 * scale;
  for (double sgn : {1.0, -1.0}) {
    Vec3 q;
    if (!project_to_curve(a, b, p + sgn * step * dir, 1e-14 * scale, &q)) continue;
    if ((q - p).dot(sgn * dir) <= 0) continue;
    LocalModel lm = localize(g, g.nodes, t.node, Box::around(q, 1e-3 * step));
    std::vector<int> s = lm.surfaces();
    if (std::binary_search(s.begin(), s.end(), s1) && std::binary_search(s.begin(), s.end(), s2))
      out.push_back(sgn * dir);
  }
  return out;
}

SpecialPoints find_special_points(const Geometry& g, const SpecialPointOptions& opt) {
  SpecialPoints r;
  for (int t = 0; t < g.num_point_objects(); ++t) {
    BisectionStats sc, se, sd;
    std::vector<SpecialPoint> pts = find_crosspoints(g, t, opt, &sc);
    for (auto& p : pts) {
      const auto& s = p.surfaces;
      for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}})
        for (const Vec3& d : edge_directions(g, t, s[i], s[j], p.p)) p.tangents.push_back(d);
    }
    std::vector<SpecialPoint> ext = find_extremal_points(g, t, opt, &se);
    for (auto& p : ext) p.tangents = edge_directions(g, t, p.surfaces[0], p.surfaces[1], p.p);
    // The points in the generic direction last (their vertices and the
    // edges' ports after the others'): they start only the closed edges
    // that no other point starts.
    std::vector<SpecialPoint> gen;
    for (size_t i = 0; i < ext.size(); ++i)
      if (ext[i].direction == 3) gen.push_back(ext[i]);
    ext.erase(std::remove_if(ext.begin(), ext.end(), [](const SpecialPoint& p) { return p.direction == 3; }),
              ext.end());
    std::vector<SpecialPoint> deg = find_degenerate_points(g, t, opt, &sd);
    add_touching_crosspoints(g, t, ext);  // section 3.3 touching points on a third surface
    add_touching_crosspoints(g, t, gen);
    std::vector<SpecialPoint> apx = find_apex_points(g, t);  // singular points of a surface
    add_stats(&r.cross, sc);
    add_stats(&r.extremal, se);
    add_stats(&r.degenerate, sd);
    for (auto* list : {&pts, &ext, &deg, &apx, &gen}) {
      for (SpecialPoint& p : *list) {
        double tol = 1e-9 * (g.point_object(t).bbox.diameter() + 1);
        bool dup = false;
        for (const SpecialPoint& q : r.points)
          dup = dup || (q.kind == p.kind && q.surfaces == p.surfaces &&
                        q.direction == p.direction && (q.p - p.p).norm() < tol);
        if (dup) continue;
        for (size_t v = 0; v < r.vertices.size() && p.vertex < 0; ++v)
          if ((r.vertices[v] - p.p).norm() < tol) p.vertex = static_cast<int>(v);
        if (p.vertex < 0) {
          p.vertex = static_cast<int>(r.vertices.size());
          r.vertices.push_back(p.p);
        }
        r.points.push_back(p);
      }
    }
  }
  return r;
}

}  // namespace mg::csg
