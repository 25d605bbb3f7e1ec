// Plane curves of the .in2d format, parametrised over t in [0, 1]:
//   Line     "2 p1 p2"                straight segment
//   Spline3  "3 p1 p2 p3"             rational quadratic Bezier, p2 the
//                                     control (tangent intersection) point
//   Circle   "4 p1 p2 p3"             circular arc from p1 to p3 around the
//                                     centre p2, the shorter way
//   BSpline  "bsplinepoints N ORDER"  clamped uniform B-spline (Netgen reads
//                                     N coordinate pairs, ORDER 2..4)
//   Polyline "discretepoints N"       N coordinate pairs joined by lines
// Evaluation at t = 0 and t = 1 returns the end points bit for bit, so curves
// that share an end point join exactly.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mg::geom2d {

using Vec2 = Eigen::Vector2d;

enum class CurveKind { Line, Spline3, Circle, BSpline, Polyline };

const char* to_string(CurveKind k);

class Curve {
 public:
  // A degenerate line at the origin; assign one made by a factory below.
  Curve() : pts_{Vec2::Zero(), Vec2::Zero()} { finish(); }
  static Curve line(const Vec2& a, const Vec2& b);
  // Weight as Netgen defines it: w = |p1 p3| / (2 sqrt((|p1 p2|^2 + |p2 p3|^2) / 2)),
  // the standard rational Bezier weight of the middle point. For a symmetric
  // control polygon this is cos(opening angle / 2), so circular arcs are exact.
  static Curve spline3(const Vec2& p1, const Vec2& p2, const Vec2& p3);
  // Rational quadratic with an explicit weight w (> 0) of the middle point:
  // C(t) = ((1-t)^2 p1 + 2 w t (1-t) p2 + t^2 p3) / ((1-t)^2 + 2 w t (1-t) + t^2).
  static Curve spline3(const Vec2& p1, const Vec2& p2, const Vec2& p3, double w);
  static Curve circle_arc(const Vec2& p1, const Vec2& centre, const Vec2& p3);
  static Curve bspline(std::vector<Vec2> pts, int order);
  static Curve polyline(std::vector<Vec2> pts);

  CurveKind kind() const { return kind_; }
  // Defining points: line 2, spline3 3 (p1, control, p3), circle 3 (p1,
  // centre, p3), B-spline and polyline N.
  const std::vector<Vec2>& control() const { return pts_; }
  double weight() const { return w_; }
  int order() const { return order_; }
  const std::vector<double>& knots() const { return knots_; }
  const Vec2& start() const { return pts_.front(); }
  const Vec2& end() const { return kind_ == CurveKind::Circle ? pts_[2] : pts_.back(); }

  Vec2 eval(double t) const;
  Vec2 d1(double t) const;  // dC/dt (not unit)
  Vec2 d2(double t) const;  // d2C/dt2
  Vec2 unit_tangent(double t) const;
  // Signed curvature (positive when the curve turns left); 0 for lines.
  double curvature(double t) const;

  // Arc length; exact for lines and arcs, adaptive Gauss-Legendre (relative
  // accuracy about 1e-14) between the break points of the others.
  double length() const { return length_; }
  double length(double t0, double t1) const;
  // Parameter where the arc length from the start equals s (clamped).
  double param_at_length(double s) const;

  // Parameters where the curve is only piecewise smooth (0, knots,
  // polyline vertices, 1), ascending.
  const std::vector<double>& breaks() const { return breaks_; }

  struct Projection {
    double t;
    Vec2 point;
    double dist;
  };
  // Closest point of the curve to p (global: sampled start, Newton refined).
  Projection project(const Vec2& p) const;

  // Axis-aligned box containing the curve (from the control polygon, which
  // bounds lines, splines and B-splines; exact for arcs).
  void bbox(Vec2& lo, Vec2& hi) const;

 private:
  void finish();  // breaks, length table
  double speed(double t) const { return d1(t).norm(); }
  double gauss_length(double a, double b) const;
  double adaptive_length(double a, double b, double whole, int depth) const;

  CurveKind kind_ = CurveKind::Line;
  std::vector<Vec2> pts_;
  double w_ = 1;           // spline3
  int order_ = 0;          // bspline
  std::vector<double> knots_;  // bspline, in the parameter u = t * (N - ORDER + 1)
  std::vector<Vec2> dpts_, ddpts_;  // bspline derivative control points (w.r.t. u)
  std::vector<double> knots1_, knots2_;  // and their knots
  double radius_ = 0, a0_ = 0, sweep_ = 0;  // circle
  std::vector<double> breaks_;
  std::vector<double> table_t_, table_s_;  // cumulative arc length
  double length_ = 0;
};

}  // namespace mg::geom2d
