#include "csg/curve3d.h"

#include <cmath>
#include <cstdio>

namespace mg::csg {

std::string make_curve3d(const std::string& name, const std::vector<std::vector<double>>& g,
                         Curve3d* out) {
  using V = Eigen::Vector3d;
  auto integer = [](double v) { return v == std::floor(v) && std::abs(v) < 1e9; };
  const std::string form = "(np; x1, y1, z1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...)";
  if (g.empty() || g[0].size() != 1 || !integer(g[0][0]) || g[0][0] < 2)
    return "the number of points np must be an integer of at least 2: " + form;
  const size_t np = static_cast<size_t>(g[0][0]);
  if (g.size() < np + 2) return "expected " + std::to_string(np) + " points and then ns: " + form;
  Curve3d c;
  c.name = name;
  for (size_t i = 1; i <= np; ++i) {
    if (g[i].size() != 3) return "point " + std::to_string(i) + " needs three numbers x, y, z: " + form;
    c.points.emplace_back(g[i][0], g[i][1], g[i][2]);
  }
  const std::vector<double>& ns_group = g[np + 1];
  if (ns_group.size() != 1 || !integer(ns_group[0]) || ns_group[0] < 1)
    return "the number of segments ns must be a positive integer: " + form;
  const size_t ns = static_cast<size_t>(ns_group[0]);
  if (g.size() != np + 2 + ns)
    return "expected " + std::to_string(ns) + " segments, found " + std::to_string(g.size() - np - 2) +
           ": " + form;
  for (size_t k = 0; k < ns; ++k) {
    const std::vector<double>& s = g[np + 2 + k];
    const std::string which = "segment " + std::to_string(k + 1);
    if (s.empty() || !(s[0] == 2 || s[0] == 3) || s.size() != static_cast<size_t>(s[0]) + 1)
      return which + " must be 2, i1, i2 (a line) or 3, i1, i2, i3 (a spline)";
    std::vector<int> idx;
    for (size_t j = 1; j < s.size(); ++j) {
      if (!integer(s[j]) || s[j] < 1 || s[j] > static_cast<double>(np)) {
        char num[32];
        std::snprintf(num, sizeof num, "%g", s[j]);
        return which + ": point number " + num + " is not one of 1.." + std::to_string(np);
      }
      idx.push_back(static_cast<int>(s[j]));
    }
    CurveSegment3 seg;
    seg.line = s[0] == 2;
    const V a = c.points[size_t(idx.front() - 1)], b = c.points[size_t(idx.back() - 1)];
    if (a == b) return which + ": its two ends are the same point";
    if (seg.line) {
      seg.p = {a, 0.5 * (a + b), b};
      seg.index = {idx[0], -1, idx[1]};
    } else {
      const V m = c.points[size_t(idx[1] - 1)];
      const double l0 = (m - a).norm(), l1 = (b - m).norm();
      if (!((m - a).cross(b - a).norm() > 1e-12 * l0 * (b - a).norm()))
        return which + ": its three points are collinear";
      seg.p = {a, m, b};
      seg.index = {idx[0], idx[1], idx[2]};
      seg.w = (b - a).norm() / std::sqrt(2 * (l0 * l0 + l1 * l1));
    }
    c.segments.push_back(seg);
  }
  *out = std::move(c);
  return "";
}

}  // namespace mg::csg
