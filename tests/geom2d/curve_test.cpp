// Curves: exact circles from rational quadratic splines, B-splines against
// the textbook basis functions, derivatives, arc length, projection.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geom2d/curve.h"

using namespace mg::geom2d;

namespace {

// Cox-de Boor recursion for the basis function N_{i,p}(u), written out
// directly as the reference for the de Boor evaluation in curve.cpp.
double basis(int i, int p, const std::vector<double>& U, double u) {
  if (p == 0) {
    const bool last = u == U.back() && U[i] < U[i + 1] && U[i + 1] == U.back();
    return (U[i] <= u && (u < U[i + 1] || last)) ? 1.0 : 0.0;
  }
  double a = 0, b = 0;
  if (U[i + p] > U[i]) a = (u - U[i]) / (U[i + p] - U[i]) * basis(i, p - 1, U, u);
  if (U[i + p + 1] > U[i + 1]) b = (U[i + p + 1] - u) / (U[i + p + 1] - U[i + 1]) * basis(i + 1, p - 1, U, u);
  return a + b;
}

// Quarter arcs of the circle with centre c and radius r, counterclockwise,
// as Netgen files write them: end points and the corner of the
// circumscribed square as control point.
std::vector<Curve> circle(const Vec2& c, double r) {
  std::vector<Curve> q;
  const Vec2 e(r, 0), n(0, r);
  q.push_back(Curve::spline3(c + e, c + e + n, c + n));
  q.push_back(Curve::spline3(c + n, c + n - e, c - e));
  q.push_back(Curve::spline3(c - e, c - e - n, c - n));
  q.push_back(Curve::spline3(c - n, c - n + e, c + e));
  return q;
}

}  // namespace

TEST(Curve, LineIsExact) {
  const Curve l = Curve::line(Vec2(1, 2), Vec2(4, 6));
  EXPECT_EQ(l.length(), 5.0);
  EXPECT_EQ(l.eval(0), Vec2(1, 2));
  EXPECT_EQ(l.eval(1), Vec2(4, 6));
  EXPECT_EQ(l.curvature(0.3), 0.0);
  EXPECT_DOUBLE_EQ(l.length(0.2, 0.6), 2.0);
  EXPECT_DOUBLE_EQ(l.param_at_length(2.5), 0.5);
  const auto pr = l.project(Vec2(4, 2));  // foot at t = 9/25
  EXPECT_NEAR(pr.t, 9.0 / 25, 1e-15);
  EXPECT_NEAR(pr.dist, 12.0 / 5, 1e-14);  // |(3,0) x (3,4)| / 5
}

TEST(Curve, RationalQuadraticCircleIsExact) {
  const Vec2 c(0.3, -1.7);
  for (double r : {1e-3, 0.25, 1.0, 40.0}) {
    const auto q = circle(c, r);
    double total = 0;
    for (const Curve& k : q) {
      EXPECT_NEAR(k.weight(), std::sqrt(0.5), 1e-16);
      for (int i = 0; i <= 64; ++i) {
        const double t = i / 64.0;
        EXPECT_NEAR((k.eval(t) - c).norm(), r, 4e-16 * (r + c.norm()));
        EXPECT_NEAR(k.curvature(t), 1 / r, 1e-12 / r);
        // tangent is orthogonal to the radius
        EXPECT_NEAR(k.unit_tangent(t).dot((k.eval(t) - c).normalized()), 0, 1e-15 * (1 + c.norm() / r));
      }
      EXPECT_NEAR(k.length(), 2 * std::numbers::pi * r / 4, 1e-12 * r);
      total += k.length();
    }
    EXPECT_NEAR(total, 2 * std::numbers::pi * r, 4e-12 * r);
    // consecutive quarters join bit for bit
    for (int i = 0; i < 4; ++i) EXPECT_EQ(q[i].eval(1), q[(i + 1) % 4].eval(0));
  }
}

TEST(Curve, NonSymmetricArcFromWeight) {
  // a 120 degree arc: control point at the tangent intersection, weight
  // cos(60 deg) = 1/2, from the Netgen formula
  const double r = 2;
  const Vec2 a(r * std::cos(-std::numbers::pi / 3), r * std::sin(-std::numbers::pi / 3));
  const Vec2 b(a.x(), -a.y());
  const Vec2 ctrl(r / std::cos(std::numbers::pi / 3), 0);
  const Curve k = Curve::spline3(a, ctrl, b);
  EXPECT_NEAR(k.weight(), 0.5, 1e-15);
  for (int i = 0; i <= 20; ++i) EXPECT_NEAR(k.eval(i / 20.0).norm(), r, 1e-15 * r * 4);
  EXPECT_NEAR(k.length(), r * 2 * std::numbers::pi / 3, 1e-12 * r);
}

TEST(Curve, BezierBSplineMatchesBernstein) {
  const std::vector<Vec2> P = {{0, 0}, {1, 2}, {3, 2}, {4, 0}};
  const Curve b = Curve::bspline(P, 4);
  for (int i = 0; i <= 50; ++i) {
    const double t = i / 50.0, s = 1 - t;
    const Vec2 ref = s * s * s * P[0] + 3 * s * s * t * P[1] + 3 * s * t * t * P[2] + t * t * t * P[3];
    EXPECT_NEAR((b.eval(t) - ref).norm(), 0, 1e-14);
    const Vec2 dref = 3 * (s * s * (P[1] - P[0]) + 2 * s * t * (P[2] - P[1]) + t * t * (P[3] - P[2]));
    EXPECT_NEAR((b.d1(t) - dref).norm(), 0, 1e-13);
    const Vec2 ddref = 6 * (s * (P[2] - 2 * P[1] + P[0]) + t * (P[3] - 2 * P[2] + P[1]));
    EXPECT_NEAR((b.d2(t) - ddref).norm(), 0, 1e-12);
  }
}

TEST(Curve, BSplineMatchesCoxDeBoor) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int order = 2; order <= 5; ++order) {
    std::vector<Vec2> P;
    for (int i = 0; i < 9; ++i) P.push_back(Vec2(i + 0.3 * U(rng), U(rng)));
    const Curve b = Curve::bspline(P, order);
    const std::vector<double>& K = b.knots();
    ASSERT_EQ(K.size(), P.size() + order);
    EXPECT_EQ(b.eval(0), P.front());
    EXPECT_EQ(b.eval(1), P.back());
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0, u = t * K.back();
      Vec2 ref = Vec2::Zero();
      for (std::size_t j = 0; j < P.size(); ++j) ref += basis(static_cast<int>(j), order - 1, K, u) * P[j];
      EXPECT_NEAR((b.eval(t) - ref).norm(), 0, 1e-13) << "order " << order << " t " << t;
      if (order >= 3 && i > 0 && i < 200) {  // derivative against a central difference
        const double h = 1e-6;
        const Vec2 fd = (b.eval(t + h) - b.eval(t - h)) / (2 * h);
        EXPECT_NEAR((b.d1(t) - fd).norm(), 0, 1e-6 * (1 + fd.norm()));
      }
    }
  }
}

TEST(Curve, Spline3DerivativesMatchDifferences) {
  const Curve k = Curve::spline3(Vec2(0, 0), Vec2(2, 3), Vec2(5, 1), 0.8);
  for (int i = 1; i < 40; ++i) {
    const double t = i / 40.0, h = 1e-5;
    const Vec2 fd1 = (k.eval(t + h) - k.eval(t - h)) / (2 * h);
    const Vec2 fd2 = (k.d1(t + h) - k.d1(t - h)) / (2 * h);
    EXPECT_NEAR((k.d1(t) - fd1).norm(), 0, 1e-8 * fd1.norm());
    EXPECT_NEAR((k.d2(t) - fd2).norm(), 0, 1e-7 * (1 + fd2.norm()));
  }
}

TEST(Curve, ArcLengthAndItsInverse) {
  const std::vector<Vec2> P = {{0, 0}, {1, 2}, {2, -1}, {3, 3}, {5, 0}, {6, 1}};
  const Curve b = Curve::bspline(P, 4);
  // reference: a very fine polyline (error ~ L * h^2 * kappa^2 / 24)
  const int n = 200000;
  double ref = 0;
  for (int i = 0; i < n; ++i) ref += (b.eval((i + 1.0) / n) - b.eval(double(i) / n)).norm();
  EXPECT_NEAR(b.length(), ref, 1e-8 * ref);
  EXPECT_GT(b.length(), ref);  // chords are shorter than the curve
  for (double f : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    const double s = f * b.length();
    const double t = b.param_at_length(s);
    EXPECT_NEAR(b.length(0, t), s, 1e-12 * b.length());
  }
  EXPECT_NEAR(b.length(0.2, 0.7) + b.length(0.7, 1) + b.length(0, 0.2), b.length(), 1e-12 * b.length());
}

TEST(Curve, CircleArcType4) {
  const Curve a = Curve::circle_arc(Vec2(1.5, 0), Vec2(2, 0), Vec2(2, 0.5));  // clockwise quarter
  EXPECT_NEAR(a.length(), std::numbers::pi / 4, 1e-15);
  EXPECT_EQ(a.eval(1), Vec2(2, 0.5));
  EXPECT_NEAR(a.curvature(0.5), -2, 1e-14);  // turns right
  EXPECT_NEAR((a.eval(0.5) - Vec2(2, 0)).norm(), 0.5, 1e-15);
  Vec2 lo, hi;
  a.bbox(lo, hi);
  EXPECT_NEAR(lo.x(), 1.5, 1e-15);
  EXPECT_NEAR(hi.y(), 0.5, 1e-15);
}

TEST(Curve, ProjectionOntoCircleIsRadial) {
  const Vec2 c(1, 1);
  const auto q = circle(c, 0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> A(0.05, std::numbers::pi / 2 - 0.05), R(0.1, 2);
  for (int i = 0; i < 50; ++i) {
    const double a = A(rng), rr = R(rng);
    const Vec2 p = c + rr * Vec2(std::cos(a), std::sin(a));
    const auto pr = q[0].project(p);
    EXPECT_NEAR(pr.dist, std::abs(rr - 0.5), 1e-12);
    EXPECT_NEAR((pr.point - (c + 0.5 * Vec2(std::cos(a), std::sin(a)))).norm(), 0, 1e-9);
    EXPECT_NEAR((q[0].eval(pr.t) - pr.point).norm(), 0, 1e-15);
  }
  // beyond the end of the arc the closest point is the end point
  const auto end = q[0].project(c + Vec2(-0.1, 2));
  EXPECT_EQ(end.t, 1.0);
}

TEST(Curve, PolylineDiscretePoints) {
  const Curve p = Curve::polyline({{0, 0}, {1, 0}, {1, 1}});
  EXPECT_DOUBLE_EQ(p.length(), 2);
  EXPECT_EQ(p.eval(0.75), Vec2(1, 0.5));
  EXPECT_DOUBLE_EQ(p.param_at_length(1.5), 0.75);
  EXPECT_EQ(p.breaks().size(), 3u);
}
