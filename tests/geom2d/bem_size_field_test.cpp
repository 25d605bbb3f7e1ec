// The BEM size field of section 6: reproduction of harmonic functions (with
// the convergence order), the maximum principle after clamping, the cache
// against direct evaluation, and the field of a real subdivided boundary.
#include "geom2d/bem_size_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "geom2d/boundary_subdivision.h"
#include "geom2d/in2d_reader.h"

using namespace mg::geom2d;

namespace {

using Loops = std::vector<std::vector<Vec2>>;
using Fn = std::function<double(const Vec2&)>;

// Unit square, n segments (n/4 per side), counterclockwise.
Loops square(int n) {
  const int k = n / 4;
  std::vector<Vec2> p;
  const Vec2 c[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < k; ++i) p.push_back(c[s] + (c[s + 1] - c[s]) * (double(i) / k));
  return {p};
}

std::vector<Vec2> circle(Vec2 c, double r, int n, bool ccw) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n * (ccw ? 1 : -1);
    p.push_back(c + r * Vec2(std::cos(t), std::sin(t)));
  }
  return p;
}

Loops disc(int n) { return {circle({0, 0}, 1, n, true)}; }

// Square [-1, 1]^2 with a circular hole of radius 0.4: n segments in all.
Loops holed(int n) {
  Loops l;
  const int outer = (n * 2 / 3) / 4 * 4;
  const int k = outer / 4;
  std::vector<Vec2> p;
  const Vec2 c[5] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < k; ++i) p.push_back(c[s] + (c[s + 1] - c[s]) * (double(i) / k));
  l.push_back(p);
  l.push_back(circle({0, 0}, 0.4, n - outer, false));
  return l;
}

std::vector<std::vector<double>> sample(const Loops& loops, const Fn& f) {
  std::vector<std::vector<double>> v;
  for (const auto& p : loops) {
    v.emplace_back();
    for (size_t i = 0; i < p.size(); ++i) v.back().push_back(f(0.5 * (p[i] + p[(i + 1) % p.size()])));
  }
  return v;
}

double dist_to_boundary(const Loops& loops, const Vec2& x) {
  double d = 1e300;
  for (const auto& p : loops)
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * (b - a) - x).norm());
    }
  return d;
}

double winding(const Loops& loops, const Vec2& x) {
  double s = 0;
  for (const auto& p : loops)
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i] - x, b = p[(i + 1) % p.size()] - x;
      s += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
  return s / (2 * M_PI);
}

// Grid points inside the domain at least `margin` from the boundary.
std::vector<Vec2> interior(const Loops& loops, double margin) {
  std::vector<Vec2> xs;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const Vec2 x(-1 + 2.0 * i / 40, -1 + 2.0 * j / 40);
      if (winding(loops, x) > 0.5 && dist_to_boundary(loops, x) > margin) xs.push_back(x);
    }
  return xs;
}

double max_rel_error(const Loops& loops, const Fn& f, double margin) {
  BemOptions o;
  o.cache = false;
  o.clamp = false;
  const BemSizeField bem(loops, sample(loops, f), o);
  const auto xs = interior(loops, margin);
  EXPECT_GT(xs.size(), 20u);
  double e = 0;
  for (const Vec2& x : xs) e = std::max(e, std::abs(bem.u(x) - f(x)) / std::abs(f(x)));
  return e;
}

struct Case {
  const char* name;
  Loops (*domain)(int);
  double seglen200;  // segment length at n = 200
};
const Case kDomains[] = {{"square", square, 1.0 / 50}, {"disc", disc, 2 * M_PI / 200}, {"holed", holed, 8.0 / 132}};

const Fn kLinear = [](const Vec2& x) { return 1 + 0.3 * x.x() + 0.2 * x.y(); };
const Fn kQuadratic = [](const Vec2& x) { return x.x() * x.x() - x.y() * x.y() + 3; };
// Re(1/(z - z0)) + 4 with z0 = (-1.6, 0.3): outside every test domain.
const Fn kPole = [](const Vec2& x) {
  const Vec2 d = x - Vec2(-1.6, 0.3);
  return d.x() / d.squaredNorm() + 4;
};

}  // namespace

// Stated accuracy: for 200 segments the relative error at interior points
// more than 2 segment lengths from the boundary is below 1e-3.
TEST(BemSizeField, ReproducesHarmonicFunctions) {
  for (const Case& c : kDomains) {
    const Loops l = c.domain(200);
    for (const Fn* f : {&kLinear, &kQuadratic, &kPole}) {
      const double e = max_rel_error(l, *f, 2 * c.seglen200);
      std::printf("%s: max relative error %.2g\n", c.name, e);
      EXPECT_LT(e, 1e-3) << c.name;
    }
  }
}

// The log sources of the holes: log|z| (z = 0 inside the hole) has nonzero
// flux around the hole, which a pure double layer cannot represent.
TEST(BemSizeField, HoleWithFlux) {
  const Loops l = holed(300);
  const Fn f = [](const Vec2& x) { return std::log(x.norm()) + 2; };
  EXPECT_LT(max_rel_error(l, f, 0.1), 1e-3);
  const Fn g = [](const Vec2& x) { return x.x() / x.squaredNorm() + 4; };  // Re(1/z), pole in the hole
  EXPECT_LT(max_rel_error(l, g, 0.1), 1e-3);
}

// Error at points 0.15 away from the boundary for n = 100, 200, 400, 800:
// roughly second order (midpoint collocation of a piecewise constant density).
TEST(BemSizeField, ConvergesSecondOrder) {
  for (const Case& c : kDomains) {
    std::vector<double> e;
    for (int n : {100, 200, 400, 800}) e.push_back(max_rel_error(c.domain(n), kPole, 0.15));
    for (size_t i = 0; i + 1 < e.size(); ++i) {
      const double order = std::log2(e[i] / e[i + 1]);
      std::printf("%s n=%d err=%.3g order=%.2f\n", c.name, 100 << i, e[i + 1], order);
      EXPECT_GT(order, 1.5) << c.name << " step " << i;
    }
  }
}

TEST(BemSizeField, ConstantsExactly) {
  const Loops l = holed(150);
  BemOptions o;
  o.clamp = false;
  o.cache = false;
  const BemSizeField bem(l, sample(l, [](const Vec2&) { return 0.7; }), o);
  for (const Vec2& x : interior(l, 0.0)) EXPECT_NEAR(bem.u(x), 0.7, 1e-12);
}

// Rough (non-harmonic) boundary data: every query, cached or direct, inside,
// near the boundary or outside, lies in [min, max] of the data and under the cap.
TEST(BemSizeField, MaximumPrincipleAfterClamp) {
  const Loops l = holed(240);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.1, 1.0);
  std::vector<std::vector<double>> v;
  for (const auto& p : l) {
    v.emplace_back();
    for (size_t i = 0; i < p.size(); ++i) v.back().push_back(u01(rng));
  }
  const BemSizeField bem(l, v);
  BemOptions capped;
  capped.cap = 0.5;
  const BemSizeField bem_capped(l, v, capped);
  std::uniform_real_distribution<double> box(-1.2, 1.2);
  int outside_raw = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 x(box(rng), box(rng));
    for (double h : {bem.h(x), bem.h_direct(x)}) {
      EXPECT_GE(h, bem.min_boundary_value());
      EXPECT_LE(h, bem.max_boundary_value());
    }
    EXPECT_LE(bem_capped.h(x), 0.5);
    const double r = bem.u(x);
    if (r < bem.min_boundary_value() || r > bem.max_boundary_value()) ++outside_raw;
  }
  // the raw sum does leave the range (outside the domain at least), so the clamp is tested
  EXPECT_GT(outside_raw, 0);
}

// Stated cache accuracy: |h - h_direct| <= 2 cache_tol * h_direct at random
// points (the tolerance is enforced at check points; between them the
// bilinear error of a smooth field is of the same size).
TEST(BemSizeField, CacheMatchesDirect) {
  for (const Case& c : kDomains) {
    const Loops l = c.domain(400);
    const BemSizeField bem(l, sample(l, kPole));
    EXPECT_GT(bem.cache_leaves(), bem.cache_direct_leaves());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> box(-1.0, 1.0);
    int inside = 0;
    for (int k = 0; k < 4000; ++k) {
      const Vec2 x(box(rng), box(rng));
      if (winding(l, x) < 0.5) continue;
      ++inside;
      const double d = bem.h_direct(x);
      EXPECT_NEAR(bem.h(x), d, 2e-3 * d) << c.name << " at " << x.transpose();
    }
    EXPECT_GT(inside, 1000);
  }
}

// The treecode (multipole expansion of far clusters) against the exact sum,
// at points anywhere (inside, outside, on the segment scale next to the
// boundary): stated error below 1e-6 of the boundary value scale (measured
// up to 1e-8: 20 terms, clusters used when their radius is at most half the
// distance).
TEST(BemSizeField, TreecodeMatchesExactSum) {
  for (const Case& c : kDomains) {
    const Loops l = c.domain(1000);
    BemOptions o;
    o.cache = false;
    const BemSizeField bem(l, sample(l, kPole), o);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> box(-1.2, 1.2), near(-0.01, 0.01);
    for (int k = 0; k < 3000; ++k) {
      Vec2 x(box(rng), box(rng));
      if (k % 2) x = l[0][k % l[0].size()] + Vec2(near(rng), near(rng));  // next to the boundary
      EXPECT_NEAR(bem.u_tree(x), bem.u(x), 1e-6 * bem.max_boundary_value()) << c.name << " at " << x.transpose();
    }
  }
}

// The field of a shipped example: between the shortest and longest boundary
// segment, and close to the local segment length next to the boundary.
TEST(BemSizeField, FromSubdividedBoundary) {
  const Geometry2D g = read_in2d(std::string(MESHER_SOURCE_DIR) + "/examples/in2d/square_hole.in2d");
  SubdivisionOptions so;
  so.maxh = 0.1;
  const BoundaryMesh m = subdivide_boundary(g, so);
  int checked = 0;
  for (const DomainBoundary& d : m.domains) {
    if (d.loops.empty()) continue;
    const auto bem = make_bem_size_field(m, d.domain);
    EXPECT_EQ(bem->segments(), domain_segment_count(m, d.domain));
    for (const auto& loop : d.loops)
      for (const LoopEdge& e : loop) {
        const Vec2 p = m.points[e.p0].x, q = m.points[e.p1].x;
        const double len = (q - p).norm();
        const Vec2 t = (q - p) / len;
        const Vec2 inward(-t.y(), t.x());
        const double h = bem->h(0.5 * (p + q) + 0.25 * len * inward);
        EXPECT_GE(h, bem->min_boundary_value());
        EXPECT_LE(h, std::min(bem->max_boundary_value(), d.maxh) + 1e-15);
        EXPECT_NEAR(h, len, 0.3 * len);
        ++checked;
      }
  }
  EXPECT_GT(checked, 20);
}

// The optional limit field bounds h from above everywhere, cached or direct.
TEST(BemSizeField, LimitField) {
  const Loops l = disc(200);
  auto ps = std::make_shared<PointSourceSizeField>(10.0, 0.3);
  ps->add(Vec2(1, 0), 0.5);
  ps->build();
  BemOptions o;
  o.limit = ps;
  const BemSizeField bem(l, sample(l, kQuadratic), o);
  int limited = 0;
  for (int i = -9; i <= 9; ++i)
    for (int j = -9; j <= 9; ++j) {
      const Vec2 x(0.1 * i, 0.1 * j);
      if (x.norm() > 0.95) continue;
      EXPECT_LE(bem.h(x), ps->h(x));
      EXPECT_LE(bem.h_direct(x), ps->h(x));
      if (ps->h(x) < bem.u(x) - 1e-9) ++limited;
    }
  EXPECT_GT(limited, 10);
}
