#include "geom2d/geometry_check.h"

#include <sstream>

namespace mg::geom2d {

std::string describe_point(const GeomPoint& p) {
  std::ostringstream s;
  s.precision(12);
  s << "point ";
  if (p.number > 0) s << p.number << ' ';
  s << '(' << p.x.x() << ", " << p.x.y() << ')';
  return s.str();
}

double area_contribution(const Curve& c) {
  if (c.kind() == CurveKind::Line || c.kind() == CurveKind::Polyline) {
    double a = 0;
    const auto& b = c.breaks();
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const Vec2 p = c.eval(b[i]), q = c.eval(b[i + 1]);
      a += 0.5 * (p.x() * q.y() - p.y() * q.x());
    }
    return a;
  }
  // 8-point Gauss-Legendre on 16 pieces of every smooth part: the integrand
  // is smooth there, so this is accurate to rounding for our curves.
  static constexpr double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  auto f = [&](double t) {
    const Vec2 p = c.eval(t), d = c.d1(t);
    return 0.5 * (p.x() * d.y() - p.y() * d.x());
  };
  double a = 0;
  const auto& b = c.breaks();
  for (std::size_t i = 0; i + 1 < b.size(); ++i)
    for (int k = 0; k < 16; ++k) {
      const double t0 = b[i] + (b[i + 1] - b[i]) * k / 16, t1 = b[i] + (b[i + 1] - b[i]) * (k + 1) / 16;
      const double m = 0.5 * (t0 + t1), r = 0.5 * (t1 - t0);
      for (int j = 0; j < 4; ++j) a += r * gw[j] * (f(m - r * gx[j]) + f(m + r * gx[j]));
    }
  return a;
}

void check_closed(const Geometry2D& g) {
  const std::size_t np = g.points.size();
  for (int d = 1; d <= g.num_domains(); ++d) {
    // balance[v] = (curves of d leaving v) - (curves of d arriving at v),
    // each curve oriented so that d is on its left
    std::vector<int> balance(np, 0);
    auto oriented = [&](const GeomCurve& c, int& from, int& to) {
      if (c.left == d) { from = c.v0; to = c.v1; return true; }
      if (c.right == d) { from = c.v1; to = c.v0; return true; }
      return false;
    };
    for (const GeomCurve& c : g.curves) {
      int a, b;
      if (oriented(c, a, b)) { ++balance[a]; --balance[b]; }
    }
    for (const GeomCurve& c : g.curves) {
      int a, b;
      if (oriented(c, a, b) && balance[b] < 0)
        throw InputError(c.loc, "the boundary of domain " + std::to_string(d) +
                                    " is not closed: this segment ends at " + describe_point(g.points[b]) +
                                    ", where no other segment of domain " + std::to_string(d) + " continues");
    }
    for (const GeomCurve& c : g.curves) {
      int a, b;
      if (oriented(c, a, b) && balance[a] > 0)
        throw InputError(c.loc, "the boundary of domain " + std::to_string(d) +
                                    " is not closed: this segment starts at " + describe_point(g.points[a]) +
                                    ", where no other segment of domain " + std::to_string(d) + " ends");
    }
  }
}

void check_orientation(const Geometry2D& g) {
  for (int d = 1; d <= g.num_domains(); ++d) {
    double area = 0, scale = 0;
    const GeomCurve* first = nullptr;
    for (const GeomCurve& c : g.curves) {
      if (c.left != d && c.right != d) continue;
      if (!first) first = &c;
      const double a = area_contribution(c.curve);
      area += c.left == d ? a : -a;
      scale = std::max(scale, c.curve.length());
    }
    if (first && !(area > 1e-12 * scale * scale))
      throw InputError(first->loc, "domain " + std::to_string(d) +
                                       " lies on the right of its boundary (its signed area is " +
                                       [&] { std::ostringstream s; s.precision(6); s << area; return s.str(); }() +
                                       "); the left domain number comes first on a segment line");
  }
}

void check_geometry(const Geometry2D& g) {
  check_closed(g);
  check_orientation(g);
  check_crossings(g);
}

}  // namespace mg::geom2d
