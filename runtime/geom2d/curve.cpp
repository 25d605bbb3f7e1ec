#include "geom2d/curve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace mg::geom2d {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// de Boor evaluation of a B-spline of degree p with knots U and control
// points P at u (U clamped, u in [U[p], U[n]]).
Vec2 de_boor(int p, const std::vector<double>& U, const std::vector<Vec2>& P, double u) {
  const int n = static_cast<int>(P.size());
  if (p < 0 || n == 0) return Vec2::Zero();
  // span s with U[s] <= u < U[s+1], s in [p, n-1]
  auto it = std::upper_bound(U.begin() + p, U.begin() + n, u);
  int s = static_cast<int>(it - U.begin()) - 1;
  s = std::clamp(s, p, n - 1);
  Vec2 d[8];
  assert(p < 8);
  for (int j = 0; j <= p; ++j) d[j] = P[j + s - p];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const int i = j + s - p;
      const double alpha = (u - U[i]) / (U[i + p - r + 1] - U[i]);
      d[j] = (1 - alpha) * d[j - 1] + alpha * d[j];
    }
  return d[p];
}

// Derivative of a B-spline: control points and knots of degree p-1.
void derive(int p, const std::vector<double>& U, const std::vector<Vec2>& P,
            std::vector<double>& U1, std::vector<Vec2>& P1) {
  P1.clear();
  U1.clear();
  if (p <= 0 || P.size() < 2) return;
  for (std::size_t i = 0; i + 1 < P.size(); ++i)
    P1.push_back(p * (P[i + 1] - P[i]) / (U[i + p + 1] - U[i + 1]));
  U1.assign(U.begin() + 1, U.end() - 1);
}

// 8-point Gauss-Legendre on [-1, 1].
constexpr double kGx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                           0.9602898564975363};
constexpr double kGw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                           0.1012285362903763};

}  // namespace

const char* to_string(CurveKind k) {
  switch (k) {
    case CurveKind::Line: return "line";
    case CurveKind::Spline3: return "spline3";
    case CurveKind::Circle: return "circle arc";
    case CurveKind::BSpline: return "bspline";
    case CurveKind::Polyline: return "polyline";
  }
  return "?";
}

Curve Curve::line(const Vec2& a, const Vec2& b) {
  Curve c;
  c.kind_ = CurveKind::Line;
  c.pts_ = {a, b};
  c.finish();
  return c;
}

Curve Curve::spline3(const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  const double legs = std::sqrt(0.5 * ((p2 - p1).squaredNorm() + (p3 - p2).squaredNorm()));
  const double w = legs > 0 ? 0.5 * (p3 - p1).norm() / legs : 1.0;
  return spline3(p1, p2, p3, w);
}

Curve Curve::spline3(const Vec2& p1, const Vec2& p2, const Vec2& p3, double w) {
  assert(w > 0);
  Curve c;
  c.kind_ = CurveKind::Spline3;
  c.pts_ = {p1, p2, p3};
  c.w_ = w;
  c.finish();
  return c;
}

Curve Curve::circle_arc(const Vec2& p1, const Vec2& centre, const Vec2& p3) {
  Curve c;
  c.kind_ = CurveKind::Circle;
  c.pts_ = {p1, centre, p3};
  c.radius_ = (p1 - centre).norm();
  c.a0_ = std::atan2(p1.y() - centre.y(), p1.x() - centre.x());
  double a1 = std::atan2(p3.y() - centre.y(), p3.x() - centre.x());
  double sweep = a1 - c.a0_;
  // the shorter way round, as Netgen's CircleSeg does
  if (sweep > std::numbers::pi) sweep -= 2 * std::numbers::pi;
  if (sweep < -std::numbers::pi) sweep += 2 * std::numbers::pi;
  c.sweep_ = sweep;
  c.finish();
  return c;
}

Curve Curve::bspline(std::vector<Vec2> pts, int order) {
  assert(order >= 2 && static_cast<int>(pts.size()) >= order);
  Curve c;
  c.kind_ = CurveKind::BSpline;
  c.order_ = order;
  c.pts_ = std::move(pts);
  // Clamped uniform knots 0 (ORDER times), 1, 2, ..., N-ORDER+1 (ORDER times),
  // so the curve starts at the first and ends at the last point.
  const int n = static_cast<int>(c.pts_.size());
  const int m = n + order;
  c.knots_.resize(m);
  for (int i = 0; i < m; ++i) c.knots_[i] = std::clamp(i - order + 1, 0, n - order + 1);
  derive(order - 1, c.knots_, c.pts_, c.knots1_, c.dpts_);
  derive(order - 2, c.knots1_, c.dpts_, c.knots2_, c.ddpts_);
  c.finish();
  return c;
}

Curve Curve::polyline(std::vector<Vec2> pts) {
  assert(pts.size() >= 2);
  Curve c;
  c.kind_ = CurveKind::Polyline;
  c.pts_ = std::move(pts);
  c.finish();
  return c;
}

Vec2 Curve::eval(double t) const {
  switch (kind_) {
    case CurveKind::Line:
      if (t <= 0) return pts_[0];
      if (t >= 1) return pts_[1];
      return pts_[0] + t * (pts_[1] - pts_[0]);
    case CurveKind::Spline3: {
      if (t <= 0) return pts_[0];
      if (t >= 1) return pts_[2];
      // relative to p1, so that small curves far from the origin lose no digits
      const double b0 = (1 - t) * (1 - t), b1 = 2 * w_ * t * (1 - t), b2 = t * t;
      return pts_[0] + (b1 * (pts_[1] - pts_[0]) + b2 * (pts_[2] - pts_[0])) / (b0 + b1 + b2);
    }
    case CurveKind::Circle: {
      if (t <= 0) return pts_[0];
      if (t >= 1) return pts_[2];
      const double a = a0_ + t * sweep_;
      return pts_[1] + radius_ * Vec2(std::cos(a), std::sin(a));
    }
    case CurveKind::BSpline: {
      if (t <= 0) return pts_.front();
      if (t >= 1) return pts_.back();
      return de_boor(order_ - 1, knots_, pts_, t * knots_.back());
    }
    case CurveKind::Polyline: {
      if (t <= 0) return pts_.front();
      if (t >= 1) return pts_.back();
      const double x = t * (pts_.size() - 1);
      const std::size_t i = std::min(static_cast<std::size_t>(x), pts_.size() - 2);
      return pts_[i] + (x - i) * (pts_[i + 1] - pts_[i]);
    }
  }
  return Vec2::Zero();
}

Vec2 Curve::d1(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind_) {
    case CurveKind::Line: return pts_[1] - pts_[0];
    case CurveKind::Spline3: {
      // C = N / D with N, D quadratic polynomials: C' = (N' - C D') / D
      const double b0 = (1 - t) * (1 - t), b1 = 2 * w_ * t * (1 - t), b2 = t * t;
      const double db0 = -2 * (1 - t), db1 = 2 * w_ * (1 - 2 * t), db2 = 2 * t;
      const double D = b0 + b1 + b2, dD = db0 + db1 + db2;
      // in coordinates relative to p1 (the constant drops out of C')
      const Vec2 q1 = pts_[1] - pts_[0], q2 = pts_[2] - pts_[0];
      const Vec2 N = b1 * q1 + b2 * q2;
      const Vec2 dN = db1 * q1 + db2 * q2;
      (void)b0;
      (void)db0;
      return (dN - (N / D) * dD) / D;
    }
    case CurveKind::Circle: {
      const double a = a0_ + t * sweep_;
      return radius_ * sweep_ * Vec2(-std::sin(a), std::cos(a));
    }
    case CurveKind::BSpline: {
      const double um = knots_.back();
      return um * de_boor(order_ - 2, knots1_, dpts_, t * um);
    }
    case CurveKind::Polyline: {
      const double x = t * (pts_.size() - 1);
      const std::size_t i = std::min(static_cast<std::size_t>(x), pts_.size() - 2);
      return static_cast<double>(pts_.size() - 1) * (pts_[i + 1] - pts_[i]);
    }
  }
  return Vec2::Zero();
}

Vec2 Curve::d2(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind_) {
    case CurveKind::Line:
    case CurveKind::Polyline: return Vec2::Zero();
    case CurveKind::Spline3: {
      // C'' = (N'' - 2 C' D' - C D'') / D
      const double b0 = (1 - t) * (1 - t), b1 = 2 * w_ * t * (1 - t), b2 = t * t;
      const double db0 = -2 * (1 - t), db1 = 2 * w_ * (1 - 2 * t), db2 = 2 * t;
      const double ddb0 = 2, ddb1 = -4 * w_, ddb2 = 2;
      const double D = b0 + b1 + b2, dD = db0 + db1 + db2, ddD = ddb0 + ddb1 + ddb2;
      const Vec2 q1 = pts_[1] - pts_[0], q2 = pts_[2] - pts_[0];
      const Vec2 N = b1 * q1 + b2 * q2;
      const Vec2 ddN = ddb1 * q1 + ddb2 * q2;
      (void)ddb0;
      const Vec2 C = N / D;  // relative to p1
      const Vec2 dC = d1(t);
      return (ddN - 2 * dC * dD - C * ddD) / D;
    }
    case CurveKind::Circle: {
      const double a = a0_ + t * sweep_;
      return -radius_ * sweep_ * sweep_ * Vec2(std::cos(a), std::sin(a));
    }
    case CurveKind::BSpline: {
      if (order_ < 3) return Vec2::Zero();
      const double um = knots_.back();
      return um * um * de_boor(order_ - 3, knots2_, ddpts_, t * um);
    }
  }
  return Vec2::Zero();
}

Vec2 Curve::unit_tangent(double t) const {
  Vec2 d = d1(t);
  const double n = d.norm();
  if (n > 0) return d / n;
  // degenerate parametrisation (e.g. repeated control points): look nearby
  const double e = 1e-7;
  d = eval(std::min(1.0, t + e)) - eval(std::max(0.0, t - e));
  return d.norm() > 0 ? Vec2(d / d.norm()) : Vec2(1, 0);
}

double Curve::curvature(double t) const {
  if (kind_ == CurveKind::Circle) return (sweep_ > 0 ? 1.0 : -1.0) / radius_;
  const Vec2 a = d1(t), b = d2(t);
  const double s = a.norm();
  if (s == 0) return 0;
  return cross(a, b) / (s * s * s);
}

double Curve::gauss_length(double a, double b) const {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += kGw[i] * (speed(m - r * kGx[i]) + speed(m + r * kGx[i]));
  return sum * r;
}

double Curve::adaptive_length(double a, double b, double whole, int depth) const {
  const double m = 0.5 * (a + b);
  const double l = gauss_length(a, m), r = gauss_length(m, b);
  // depth is capped: where rounding noise exceeds the tolerance (nearly
  // degenerate parametrisations) halving cannot help any more
  if (depth >= 12 || std::abs(l + r - whole) <= 1e-14 * std::max(l + r, 1e-300)) return l + r;
  return adaptive_length(a, m, l, depth + 1) + adaptive_length(m, b, r, depth + 1);
}

void Curve::finish() {
  breaks_ = {0.0};
  if (kind_ == CurveKind::BSpline) {
    const double um = knots_.back();
    for (double k : knots_)
      if (k > 0 && k < um && k / um > breaks_.back()) breaks_.push_back(k / um);
  } else if (kind_ == CurveKind::Polyline) {
    const std::size_t n = pts_.size() - 1;
    for (std::size_t i = 1; i < n; ++i) breaks_.push_back(double(i) / n);
  }
  breaks_.push_back(1.0);

  // cumulative arc length table, 16 steps per smooth piece
  table_t_ = {0.0};
  table_s_ = {0.0};
  const int steps = (kind_ == CurveKind::Line || kind_ == CurveKind::Polyline) ? 1 : 16;
  for (std::size_t b = 0; b + 1 < breaks_.size(); ++b) {
    const double ta = breaks_[b], tb = breaks_[b + 1];
    for (int k = 1; k <= steps; ++k) {
      const double t0 = table_t_.back();
      const double t1 = k == steps ? tb : ta + (tb - ta) * k / steps;
      double ds;
      if (kind_ == CurveKind::Line || kind_ == CurveKind::Polyline)
        ds = (eval(t1) - eval(t0)).norm();
      else if (kind_ == CurveKind::Circle)
        ds = radius_ * std::abs(sweep_) * (t1 - t0);
      else
        ds = adaptive_length(t0, t1, gauss_length(t0, t1), 0);
      table_t_.push_back(t1);
      table_s_.push_back(table_s_.back() + ds);
    }
  }
  length_ = table_s_.back();
  if (kind_ == CurveKind::Line) length_ = (pts_[1] - pts_[0]).norm();
  if (kind_ == CurveKind::Circle) length_ = radius_ * std::abs(sweep_);
  table_s_.back() = length_;
}

double Curve::length(double t0, double t1) const {
  t0 = std::clamp(t0, 0.0, 1.0);
  t1 = std::clamp(t1, 0.0, 1.0);
  if (kind_ == CurveKind::Line || kind_ == CurveKind::Circle) return (t1 - t0) * length_;
  if (t0 < t1 && kind_ != CurveKind::Polyline) {
    // both in one interval of the table: integrate directly
    auto it = std::upper_bound(table_t_.begin(), table_t_.end(), t0);
    if (it != table_t_.end() && t1 <= *it) return adaptive_length(t0, t1, gauss_length(t0, t1), 0);
  }
  auto s_at = [&](double t) {
    t = std::clamp(t, 0.0, 1.0);
    if (kind_ == CurveKind::Line || kind_ == CurveKind::Circle) return t * length_;
    auto it = std::upper_bound(table_t_.begin(), table_t_.end(), t);
    std::size_t k = std::min<std::size_t>(it - table_t_.begin(), table_t_.size() - 1) - 1;
    if (t == table_t_[k]) return table_s_[k];
    if (kind_ == CurveKind::Polyline) return table_s_[k] + (eval(t) - eval(table_t_[k])).norm();
    return table_s_[k] + adaptive_length(table_t_[k], t, gauss_length(table_t_[k], t), 0);
  };
  return s_at(t1) - s_at(t0);
}

double Curve::param_at_length(double s) const {
  if (s <= 0) return 0;
  if (s >= length_) return 1;
  if (kind_ == CurveKind::Line || kind_ == CurveKind::Circle) return s / length_;
  auto it = std::upper_bound(table_s_.begin(), table_s_.end(), s);
  const std::size_t k = static_cast<std::size_t>(it - table_s_.begin()) - 1;
  double lo = table_t_[k], hi = table_t_[k + 1];
  const double slo = table_s_[k], shi = table_s_[k + 1];
  double t = lo + (hi - lo) * (s - slo) / (shi - slo);
  if (kind_ == CurveKind::Polyline) return t;  // linear inside a piece
  // Newton on s(t) - s, kept inside the bracket [lo, hi]
  for (int it2 = 0; it2 < 60; ++it2) {
    const double f = slo + length(table_t_[k], t) - s;
    if (std::abs(f) <= 1e-15 * length_) break;
    if (f > 0) hi = t; else lo = t;
    const double v = speed(t);
    double tn = v > 0 ? t - f / v : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    if (tn == t) break;
    t = tn;
  }
  return t;
}

Curve::Projection Curve::project(const Vec2& p) const {
  if (kind_ == CurveKind::Line) {
    const Vec2 d = pts_[1] - pts_[0];
    const double dd = d.squaredNorm();
    const double t = dd > 0 ? std::clamp((p - pts_[0]).dot(d) / dd, 0.0, 1.0) : 0.0;
    const Vec2 q = eval(t);
    return {t, q, (q - p).norm()};
  }
  Projection best{0, start(), (start() - p).norm()};
  auto consider = [&](double t) {
    const Vec2 q = eval(t);
    const double d = (q - p).norm();
    if (d < best.dist) best = {t, q, d};
  };
  consider(1);
  for (std::size_t b = 0; b + 1 < breaks_.size(); ++b) {
    const double a = breaks_[b], e = breaks_[b + 1];
    constexpr int kSamples = 16;
    double tbest = a, dbest = (eval(a) - p).squaredNorm();
    for (int k = 1; k <= kSamples; ++k) {
      const double t = a + (e - a) * k / kSamples;
      const double d = (eval(t) - p).squaredNorm();
      if (d < dbest) { dbest = d; tbest = t; }
    }
    // Newton on g(t) = C'(t) . (C(t) - p), the derivative of |C - p|^2 / 2
    double t = tbest;
    for (int it = 0; it < 30; ++it) {
      const Vec2 c = eval(t) - p, c1 = d1(t), c2 = d2(t);
      const double g = c1.dot(c), dg = c2.dot(c) + c1.squaredNorm();
      if (dg <= 0) break;
      const double tn = std::clamp(t - g / dg, a, e);
      if (std::abs(tn - t) < 1e-16) { t = tn; break; }
      t = tn;
    }
    consider(t);
  }
  return best;
}

void Curve::bbox(Vec2& lo, Vec2& hi) const {
  lo = hi = start();
  auto add = [&](const Vec2& q) { lo = lo.cwiseMin(q); hi = hi.cwiseMax(q); };
  if (kind_ == CurveKind::Circle) {
    add(end());
    // the axis extremes that lie inside the swept angle range
    for (int k = -4; k <= 4; ++k) {
      const double a = k * std::numbers::pi / 2;
      const double rel = sweep_ > 0 ? a - a0_ : a0_ - a;
      if (rel > 0 && rel < std::abs(sweep_))
        add(pts_[1] + radius_ * Vec2(std::cos(a), std::sin(a)));
    }
    return;
  }
  for (const Vec2& q : pts_) add(q);
}

}  // namespace mg::geom2d
