#include "csg/curve2d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace mg::csg {

namespace {

double cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }

// Bernstein weights of the rational quadratic at t (unnormalised).
std::array<double, 3> bern(double t, double w) {
  return {(1 - t) * (1 - t), 2 * w * t * (1 - t), t * t};
}

// Roots of c0 + c1 t + c2 t^2 in [0, 1] (none if the polynomial is 0).
std::vector<double> roots01(double c0, double c1, double c2) {
  std::vector<double> r;
  const double scale = std::abs(c0) + std::abs(c1) + std::abs(c2);
  if (scale == 0) return r;
  if (std::abs(c2) <= 1e-14 * scale) {
    if (c1 != 0) r.push_back(-c0 / c1);
  } else {
    const double disc = c1 * c1 - 4 * c2 * c0;
    if (disc >= 0) {
      // The stable pair: q = -(c1 + sign(c1) sqrt(disc)) / 2.
      const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
      r.push_back(q / c2);
      if (q != 0) r.push_back(c0 / q);
    }
  }
  std::vector<double> in;
  for (double t : r)
    if (t >= 0 && t <= 1) in.push_back(t);
  std::sort(in.begin(), in.end());
  return in;
}

// Do the convex polygon poly (counterclockwise or clockwise) and the
// rectangle overlap? Separating axes: the rectangle's two and the
// polygon's edge normals; touching counts as overlapping.
bool polygon_meets_rect(const std::vector<Vec2>& poly, const Rect2& r) {
  Vec2 lo = poly[0], hi = poly[0];
  for (const Vec2& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo[0] > r.hi[0] || hi[0] < r.lo[0] || lo[1] > r.hi[1] || hi[1] < r.lo[1]) return false;
  const Vec2 corners[4] = {r.lo, {r.hi[0], r.lo[1]}, r.hi, {r.lo[0], r.hi[1]}};
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    const Vec2 nrm(b[1] - a[1], a[0] - b[0]);
    if (nrm.squaredNorm() == 0) continue;
    double pmin = 0, pmax = 0;  // the polygon's extent along nrm, relative to a
    for (const Vec2& p : poly) {
      const double d = nrm.dot(p - a);
      pmin = std::min(pmin, d);
      pmax = std::max(pmax, d);
    }
    double cmin = INFINITY, cmax = -INFINITY;
    for (const Vec2& c : corners) {
      const double d = nrm.dot(c - a);
      cmin = std::min(cmin, d);
      cmax = std::max(cmax, d);
    }
    if (cmin > pmax || cmax < pmin) return false;
  }
  return true;
}

}  // namespace

Vec2 CurveSegment::eval(double t) const {
  const auto b = bern(t, w);
  return (b[0] * p[0] + b[1] * p[1] + b[2] * p[2]) / (b[0] + b[1] + b[2]);
}

Vec2 CurveSegment::tangent(double t) const {
  const auto b = bern(t, w);
  const std::array<double, 3> db = {-2 * (1 - t), 2 * w * (1 - 2 * t), 2 * t};
  const double D = b[0] + b[1] + b[2], dD = db[0] + db[1] + db[2];
  const Vec2 N = b[0] * p[0] + b[1] * p[1] + b[2] * p[2];
  const Vec2 dN = db[0] * p[0] + db[1] * p[1] + db[2] * p[2];
  return (dN * D - N * dD) / (D * D);
}

Quadratic2 CurveSegment::implicit() const {
  Quadratic2 q;
  const Vec2 d = p[2] - p[0];
  if (line) {
    // g = n.(x - P0), n the right normal: negative on the left.
    const Vec2 n = Vec2(d[1], -d[0]) / d.norm();
    q.b = n;
    q.c = -n.dot(p[0]);
    return q;
  }
  // Barycentric coordinates tau_k = alpha_k.x + beta_k of the control
  // triangle; the arc is tau1^2 = 4 w^2 tau0 tau2 (B(t) has barycentric
  // coordinates proportional to the Bernstein weights). g > 0 at P1.
  Eigen::Matrix3d M;
  M << p[0][0], p[1][0], p[2][0], p[0][1], p[1][1], p[2][1], 1, 1, 1;
  const Eigen::Matrix3d Mi = M.inverse();
  Vec2 al[3];
  double be[3];
  for (int k = 0; k < 3; ++k) {
    al[k] = Vec2(Mi(k, 0), Mi(k, 1));
    be[k] = Mi(k, 2);
  }
  const double w4 = 4 * w * w;
  q.A = al[1] * al[1].transpose() - 0.5 * w4 * (al[0] * al[2].transpose() + al[2] * al[0].transpose());
  q.b = 2 * be[1] * al[1] - w4 * (be[0] * al[2] + be[2] * al[0]);
  q.c = be[1] * be[1] - w4 * be[0] * be[2];
  // The chord side (g < 0) is the left one when P1 lies to the right.
  double s = cross2(d, p[1] - p[0]) < 0 ? 1 : -1;
  s /= q.gradient(eval(0.5)).norm();
  return q.scaled(s);
}

Rect2 CurveSegment::bounds() const {
  Rect2 r{p[0].cwiseMin(p[2]), p[0].cwiseMax(p[2])};
  if (!line) {
    r.lo = r.lo.cwiseMin(p[1]);
    r.hi = r.hi.cwiseMax(p[1]);
  }
  return r;
}

bool CurveSegment::may_meet(const Rect2& r) const {
  if (line) return polygon_meets_rect({p[0], p[2]}, r);
  return polygon_meets_rect({p[0], p[1], p[2]}, r);
}

int ray_crossings(const CurveSegment& s, const Vec2& q) {
  const double x0 = q[0], y0 = q[1];
  if (s.line) {
    const Vec2 a = s.p[0], b = s.p[2];
    if (a[0] == b[0]) {
      const bool on = a[0] == x0 && y0 >= std::min(a[1], b[1]) && y0 <= std::max(a[1], b[1]);
      return on ? -1 : 0;
    }
    if ((a[0] > x0) == (b[0] > x0)) {
      if (q == a || q == b) return -1;
      return 0;
    }
    const double y = a[1] + (x0 - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
    if (y == y0) return -1;
    return y > y0 ? 1 : 0;
  }
  // x(t) = x0 where N(t) = sum_k b_k(t) (x_k - x0) vanishes (the
  // denominator is positive). The side x > x0 changes at some of its
  // roots; each change above q is a crossing, as for lines (x > x0 half-open).
  const double d0 = s.p[0][0] - x0, d1 = s.p[1][0] - x0, d2 = s.p[2][0] - x0;
  const double c0 = d0, c1 = -2 * d0 + 2 * s.w * d1, c2 = d0 - 2 * s.w * d1 + d2;
  auto N = [&](double t) { return c0 + t * (c1 + t * c2); };
  std::vector<double> knots = roots01(c0, c1, c2);
  for (double t : knots)
    if (s.eval(t)[1] == y0) return -1;
  knots.insert(knots.begin(), 0.0);
  knots.push_back(1.0);
  int count = 0;
  bool state = c0 > 0;  // at t = 0, as for lines: x > x0
  for (size_t i = 0; i + 1 < knots.size(); ++i) {
    const double a = knots[i], b = knots[i + 1];
    if (!(b > a)) continue;
    const bool next = N(0.5 * (a + b)) > 0;  // the side changes at a
    if (next != state && s.eval(a)[1] > y0) ++count;
    state = next;
  }
  if ((d2 > 0) != state && s.p[2][1] > y0) ++count;
  return count;
}

std::string self_crossing(const Curve2d& c) {
  const size_t ns = c.segments.size();
  std::vector<std::vector<Vec2>> poly(ns);
  for (size_t k = 0; k < ns; ++k) {
    const CurveSegment& s = c.segments[k];
    const int n = s.line ? 1 : 16;
    for (int i = 0; i <= n; ++i) poly[k].push_back(s.eval(static_cast<double>(i) / n));
  }
  auto proper = [](const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q) {
    const double o1 = cross2(b - a, p - a), o2 = cross2(b - a, q - a);
    const double o3 = cross2(q - p, a - p), o4 = cross2(q - p, b - p);
    return ((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0));
  };
  for (size_t i = 0; i < ns; ++i) {
    const Rect2 bi = c.segments[i].bounds();
    for (size_t j = i + 1; j < ns; ++j) {
      const Rect2 bj = c.segments[j].bounds();
      if (bi.lo[0] > bj.hi[0] || bj.lo[0] > bi.hi[0] || bi.lo[1] > bj.hi[1] || bj.lo[1] > bi.hi[1]) continue;
      for (size_t a = 0; a + 1 < poly[i].size(); ++a)
        for (size_t b = 0; b + 1 < poly[j].size(); ++b)
          if (proper(poly[i][a], poly[i][a + 1], poly[j][b], poly[j][b + 1]))
            return "segments " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                   " cross: the curve must not cross itself";
    }
  }
  return "";
}

std::string check_closed_chain(const Curve2d& c) {
  const auto& seg = c.segments;
  for (size_t k = 0; k + 1 < seg.size(); ++k)
    if (seg[k].index[2] != seg[k + 1].index[0])
      return "segment " + std::to_string(k + 2) + " does not start where segment " +
             std::to_string(k + 1) + " ends (point " + std::to_string(seg[k].index[2]) + ")";
  if (seg.back().index[2] != seg.front().index[0])
    return "the curve is not closed: segment " + std::to_string(seg.size()) + " ends at point " +
           std::to_string(seg.back().index[2]) + ", segment 1 starts at point " +
           std::to_string(seg.front().index[0]);
  return self_crossing(c);
}

double signed_area(const Curve2d& c) {
  double a = 0;
  for (const CurveSegment& s : c.segments) {
    if (s.line) {
      a += 0.5 * cross2(s.p[0], s.p[2]);
      continue;
    }
    // Simpson's rule on x y' - y x' along the rational arc: plenty for a sign.
    const int n = 64;
    double part = 0;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      part += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * cross2(s.eval(t), s.tangent(t));
    }
    a += 0.5 * part / (3.0 * n);
  }
  return a;
}

std::string make_curve2d(const std::string& name, const std::vector<std::vector<double>>& g,
                         Curve2d* out) {
  auto integer = [](double v) { return v == std::floor(v) && std::abs(v) < 1e9; };
  const std::string form = "(np; x1, y1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...)";
  if (g.empty() || g[0].size() != 1 || !integer(g[0][0]) || g[0][0] < 2)
    return "the number of points np must be an integer of at least 2: " + form;
  const size_t np = static_cast<size_t>(g[0][0]);
  if (g.size() < np + 2) return "expected " + std::to_string(np) + " points and then ns: " + form;
  Curve2d c;
  c.name = name;
  for (size_t i = 1; i <= np; ++i) {
    if (g[i].size() != 2)
      return "point " + std::to_string(i) + " needs two numbers x, y: " + form;
    c.points.emplace_back(g[i][0], g[i][1]);
  }
  const std::vector<double>& ns_group = g[np + 1];
  if (ns_group.size() != 1 || !integer(ns_group[0]) || ns_group[0] < 1)
    return "the number of segments ns must be a positive integer: " + form;
  const size_t ns = static_cast<size_t>(ns_group[0]);
  if (g.size() != np + 2 + ns)
    return "expected " + std::to_string(ns) + " segments, found " +
           std::to_string(g.size() - np - 2) + ": " + form;
  for (size_t k = 0; k < ns; ++k) {
    const std::vector<double>& s = g[np + 2 + k];
    const std::string which = "segment " + std::to_string(k + 1);
    if (s.empty() || !(s[0] == 2 || s[0] == 3) || s.size() != static_cast<size_t>(s[0]) + 1)
      return which + " must be 2, i1, i2 (a line) or 3, i1, i2, i3 (a spline)";
    CurveSegment seg;
    seg.line = s[0] == 2;
    std::vector<int> idx;
    for (size_t j = 1; j < s.size(); ++j) {
      if (!integer(s[j]) || s[j] < 1 || s[j] > static_cast<double>(np)) {
        char num[32];
        std::snprintf(num, sizeof num, "%g", s[j]);
        return which + ": point number " + num + " is not one of 1.." + std::to_string(np);
      }
      idx.push_back(static_cast<int>(s[j]));
    }
    const Vec2 a = c.points[size_t(idx.front() - 1)], b = c.points[size_t(idx.back() - 1)];
    if (a == b) return which + ": its two ends are the same point";
    if (seg.line) {
      seg.p = {a, 0.5 * (a + b), b};
      seg.index = {idx[0], -1, idx[1]};
    } else {
      const Vec2 m = c.points[size_t(idx[1] - 1)];
      const double l0 = (m - a).norm(), l1 = (b - m).norm();
      if (!(std::abs(cross2(m - a, b - a)) > 1e-12 * l0 * (b - a).norm()))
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
