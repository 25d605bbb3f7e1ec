// The local curvilinear system of section 6 (CurvilinearMap): the map's own
// properties, and on a strongly graded square (|grad h| = 0.5 >= 0.3) the
// mesh it gives against the locally constant h: valid, and the element
// sizes follow h better.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "check/mesh_check.h"
#include "front2d/local_frame.h"
#include "front2d/mesher2d.h"
#include "polygons.h"

namespace mg::front2d {
namespace {

// Round trip, base in reference position, and unit length = h: for the cone
// h = g |x - c| the map is exact, so a short step dx anywhere near the base
// has reference length |dx| / h(x).
TEST(Front2dCurvilinear, MapIsConformalWithUnitLengthH) {
  const double g = 0.5, c[2] = {-0.3, 0.1};
  const CurvilinearMap::Field h = [&](double x, double y) { return g * std::hypot(x - c[0], y - c[1]); };
  CurvilinearMap map(h);
  const double a[2] = {0.5, 0.4}, b[2] = {0.52, 0.62};
  const double hm = h(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
  map.set(a, b, hm);
  ASSERT_TRUE(map.curved());
  // one-sided differences over h/2 on a cone whose h/r is 0.5: within 12 %
  EXPECT_NEAR(map.gradient(), g, 0.06);
  double ra[2], rb[2];
  map.to_ref(a, ra);
  map.to_ref(b, rb);
  EXPECT_NEAR(ra[0], 0, 1e-12);
  EXPECT_NEAR(ra[1], 0, 1e-12);
  EXPECT_NEAR(rb[1], 0, 1e-12);
  EXPECT_GT(rb[0], 0);
  for (int k = 0; k < 50; ++k) {
    const double x[2] = {0.3 + 0.01 * k, 0.2 + 0.013 * (k % 17)};
    double r[2], y[2];
    map.to_ref(x, r);
    map.from_ref(r, y);
    EXPECT_NEAR(y[0], x[0], 1e-12);
    EXPECT_NEAR(y[1], x[1], 1e-12);
    // unit length = h, in every direction (orthogonal system)
    for (double t : {0.0, 1.0, 2.5}) {
      const double e = 1e-6, x2[2] = {x[0] + e * std::cos(t), x[1] + e * std::sin(t)};
      double r2[2];
      map.to_ref(x2, r2);
      const double want = e / h(x[0], x[1]);
      // the map is built from that gradient estimate: within 12 %
      EXPECT_NEAR(std::hypot(r2[0] - r[0], r2[1] - r[1]), want, 0.12 * want);
    }
  }
  // The disc of reference radius R around the base midpoint lies within
  // real_radius(R) of the real midpoint.
  const double m[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const double R = 3.5, rr = map.real_radius(R);
  for (int k = 0; k < 720; ++k)
    for (double f : {0.3, 0.7, 1.0}) {
      const double t = 2 * M_PI * k / 720;
      const double r[2] = {0.5 * rb[0] + f * R * std::cos(t), f * R * std::sin(t)};
      double x[2];
      map.from_ref(r, x);
      EXPECT_LE(std::hypot(x[0] - m[0], x[1] - m[1]), rr);
    }
  // Below the threshold it is the similarity.
  const CurvilinearMap::Field flat = [](double x, double) { return 0.1 + 0.1 * x; };
  CurvilinearMap sim(flat);
  sim.set(a, b, 0.15);
  EXPECT_FALSE(sim.curved());
}

// A front segment across the branch cut (behind the apex) gets the
// continued branch: its two ends stay close in reference coordinates.
TEST(Front2dCurvilinear, BranchCutIsContinued) {
  const CurvilinearMap::Field h = [](double x, double) { return 0.05 + 0.5 * x; };
  CurvilinearMap map(h);
  const double a[2] = {0.5, 0.5}, b[2] = {0.5, 0.6};
  map.set(a, b, h(0.5, 0.55));
  ASSERT_TRUE(map.curved());
  // apex near x = 0.5 - 0.3 / 0.5 = -0.1 (h = 0 there); the cut runs to -x
  const double p[2] = {-0.5, 0.56}, q[2] = {-0.5, 0.54};
  double rp[2], rq[2], rq2[2];
  map.to_ref(p, rp);
  map.to_ref(q, rq);
  EXPECT_GT(std::hypot(rp[0] - rq[0], rp[1] - rq[1]), 5.0);  // the plain map jumps
  ASSERT_TRUE(map.branch_ref(p, q, rq2));
  EXPECT_LT(std::hypot(rp[0] - rq2[0], rp[1] - rq2[1]), 0.5);
  EXPECT_FALSE(map.branch_ref(a, b, rq2));
}

struct SizeFollow {
  double mean_dev = 0;       // mean |log(edge length / h at its midpoint)|
  double neighbour_dev = 0;  // mean over interior edges |log(s1/s2) - log(h1/h2)|
  size_t triangles = 0;
};

SizeFollow size_follow(const Result& r, const SizeFunction& h) {
  SizeFollow f;
  const auto& xy = r.xy;
  const size_t nt = r.triangles.size() / 3;
  f.triangles = nt;
  std::vector<double> size(nt), hc(nt);
  std::map<std::pair<int, int>, int> edge_tri;
  double sum = 0;
  int edges = 0;
  for (size_t t = 0; t < nt; ++t) {
    const int* v = &r.triangles[3 * t];
    double cx = 0, cy = 0, l = 0;
    for (int k = 0; k < 3; ++k) {
      const double* p = &xy[2 * v[k]];
      const double* q = &xy[2 * v[(k + 1) % 3]];
      const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
      l += len / 3;
      cx += p[0] / 3, cy += p[1] / 3;
      sum += std::abs(std::log(len / h(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]))));
      ++edges;
    }
    size[t] = l;
    hc[t] = h(cx, cy);
    for (int k = 0; k < 3; ++k) edge_tri[{v[k], v[(k + 1) % 3]}] = static_cast<int>(t);
  }
  f.mean_dev = sum / edges;
  double nsum = 0;
  int pairs = 0;
  for (const auto& [e, t] : edge_tri) {
    auto it = edge_tri.find({e.second, e.first});
    if (it == edge_tri.end() || it->second < t) continue;
    nsum += std::abs(std::log(size[t] / size[it->second]) - std::log(hc[t] / hc[it->second]));
    ++pairs;
  }
  f.neighbour_dev = nsum / pairs;
  return f;
}

struct GradedRun {
  Result res;
  SizeFollow follow;
};

GradedRun graded_square(double slope, bool curvilinear) {
  const SizeFunction h = [slope](double x, double) { return 0.015 + slope * x; };
  const Input in = test::graded_polygon_input({test::rectangle(0, 0, 1, 1)}, h);
  Options opt;
  opt.curvilinear = curvilinear;
  GradedRun g;
  g.res = mesh_domain(in, h, opt);
  if (!g.res.ok) return g;
  Mesh m = to_mesh(in, g.res);
  const check::Report rep = check::check_plane_mesh(m, {});
  EXPECT_TRUE(rep.ok) << rep.to_string();
  g.follow = size_follow(g.res, h);
  std::printf("slope %.2f %-12s %5zu triangles, mean |log(l/h)| %.3f, neighbour size-ratio error %.3f, "
              "repairs %lld, curved steps %lld of %lld\n",
              slope, curvilinear ? "curvilinear" : "constant h", g.follow.triangles, g.follow.mean_dev,
              g.follow.neighbour_dev, g.res.stats.repairs, g.res.stats.curved_steps, g.res.stats.steps);
  return g;
}

// |grad h| = 0.35: both succeed; the curvilinear edges follow h closer.
TEST(Front2dCurvilinear, GradedSquareFollowsHBetter) {
  const GradedRun c = graded_square(0.35, true);
  const GradedRun f = graded_square(0.35, false);
  ASSERT_TRUE(c.res.ok) << c.res.error;
  ASSERT_TRUE(f.res.ok) << f.res.error;
  EXPECT_GT(c.res.stats.curved_steps, c.res.stats.steps / 2);
  EXPECT_EQ(f.res.stats.curved_steps, 0);
  EXPECT_LT(c.follow.mean_dev, 0.9 * f.follow.mean_dev);  // measured 0.104 vs 0.199
  EXPECT_LT(c.follow.neighbour_dev, f.follow.neighbour_dev);  // measured 0.088 vs 0.112
}

// |grad h| = 0.5: with a locally constant h the layers keep the short edges
// of the fine side and cannot close against the coarse side (the front
// fails there, see the .in2d sweep); the curvilinear system grows the
// layers with h and needs no repair.
TEST(Front2dCurvilinear, SteepGradingNeedsNoRepair) {
  const GradedRun c = graded_square(0.5, true);
  ASSERT_TRUE(c.res.ok) << c.res.error;
  EXPECT_EQ(c.res.stats.repairs, 0);
  EXPECT_LT(c.follow.mean_dev, 0.2);
}

}  // namespace
}  // namespace mg::front2d
