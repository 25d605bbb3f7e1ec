// Edge swaps: towards valence six and by the max-min angle criterion, never
// across a segment or between domains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "improve/plane_swap.h"
#include "improve_meshes.h"

namespace mg::improve {
namespace {

using test::jittered;
using test::valid;

Mesh to_mesh(const PlaneData& d, Mesh m) {
  write_back(d, m);
  return m;
}

// Directed edges of all triangles, with the triangle's domain.
std::set<std::array<long, 3>> directed_edges(const PlaneData& d) {
  std::set<std::array<long, 3>> e;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) e.insert({d.v(t, k), d.v(t, (k + 1) % 3), d.domain[size_t(t)]});
  return e;
}

// Every segment is still an edge with its left domain on its left and its
// right domain on its right.
void expect_segments_kept(const PlaneData& d, const Mesh& m) {
  const auto e = directed_edges(d);
  for (const Segment& s : m.segments()) {
    if (s.left > 0) {
      EXPECT_TRUE(e.count({s.v[0], s.v[1], s.left})) << s.v[0] << "-" << s.v[1];
    }
    if (s.right > 0) {
      EXPECT_TRUE(e.count({s.v[1], s.v[0], s.right})) << s.v[0] << "-" << s.v[1];
    }
  }
}

long long swap_until_done(PlaneData& d, PlaneTopology& topo, bool angle, const std::vector<int>& ideal) {
  long long all = 0;
  for (int pass = 0; pass < 50; ++pass) {
    const long long n = angle ? swap_angle_pass(d, topo) : swap_valence_pass(d, topo, ideal);
    all += n;
    if (n == 0) break;
  }
  return all;
}

TEST(PlaneSwap, ValenceSwapsLowerTheDefect) {
  const Mesh m = test::union_jack(8);
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  const std::vector<int> ideal = ideal_valence(d, topo);
  EXPECT_EQ(ideal[size_t(9 * 4 + 4)], 6);  // an interior point
  EXPECT_EQ(ideal[0], 2);                  // a corner: 90 degrees
  EXPECT_EQ(ideal[4], 3);                  // on a side: 180 degrees
  const long long before = valence_defect(d, ideal);
  ASSERT_GT(before, 0);
  const long long swaps = swap_until_done(d, topo, false, ideal);
  EXPECT_GT(swaps, 0);
  EXPECT_LT(valence_defect(d, ideal), before);
  EXPECT_TRUE(valid(to_mesh(d, m)));
  expect_segments_kept(d, m);
  // The kept neighbours are those of the new triangles.
  EXPECT_EQ(topo.nbr, build_topology(d).nbr);
}

TEST(PlaneSwap, ValenceSwapsOnAFrontMesh) {
  const Mesh m = test::front_mesh({{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, 0.1);
  ASSERT_GT(m.num_triangles(), 100);
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  const std::vector<int> ideal = ideal_valence(d, topo);
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.p(p)[0] == 0 && d.p(p)[1] == 0) {
      EXPECT_EQ(ideal[size_t(p)], 2);  // 90 degrees
    }
    if (d.p(p)[0] == 1 && d.p(p)[1] == 1) {  // the re-entrant corner: 270 degrees
      EXPECT_TRUE(ideal[size_t(p)] == 4 || ideal[size_t(p)] == 5) << ideal[size_t(p)];
    }
  }
  const long long before = valence_defect(d, ideal);
  if (swap_until_done(d, topo, false, ideal) > 0) {
    EXPECT_LT(valence_defect(d, ideal), before);
  }
  EXPECT_TRUE(valid(to_mesh(d, m)));
  expect_segments_kept(d, m);
}

TEST(PlaneSwap, AngleSwapsRaiseTheMinimumAngle) {
  // Sheared cells whose diagonal is the long one, and a jittered grid.
  Mesh sheared = samples::unit_square(6);
  for (Index p = 0; p < sheared.num_points(); ++p) sheared.point(p)[0] += 1.5 * sheared.point(p)[1];
  const Mesh front = test::front_mesh({front2d::test::regular_polygon(0, 0, 1, 13)}, 0.1);
  ASSERT_GT(front.num_triangles(), 100);
  for (const Mesh& m : {sheared, jittered(samples::unit_square(10), 0.3 / 10, 2), front}) {
    PlaneData d = plane_data(m);
    PlaneTopology topo = build_topology(d);
    const double before = min_angle(d);
    EXPECT_GT(swap_until_done(d, topo, true, {}), 0);
    EXPECT_GE(min_angle(d), before);
    EXPECT_TRUE(valid(to_mesh(d, m)));
    expect_segments_kept(d, m);
    EXPECT_EQ(topo.nbr, build_topology(d).nbr);
    // The result is max-min angle optimal for every single edge.
    EXPECT_EQ(swap_angle_pass(d, topo), 0);
  }
  // Sheared cells (0,0) (1,0) (2.5,1) (1.5,1) (times 1/6): the long diagonal
  // leaves an angle of atan(1/4.75) = 11.9 degrees at (2.5,1). Local max-min
  // swaps end in the constrained Delaunay triangulation, which maximises the
  // smallest angle, so they reach at least the short-diagonal triangulation's
  // 180 - atan(1/1.5) - (90 + atan(1/2)) = 29.7 degrees.
  PlaneData d = plane_data(sheared);
  PlaneTopology topo = build_topology(d);
  EXPECT_NEAR(min_angle(d), std::atan(1 / 4.75) * 180 / M_PI, 1e-9);
  swap_until_done(d, topo, true, {});
  EXPECT_GE(min_angle(d), 90 - (std::atan(1 / 1.5) + std::atan(0.5)) * 180 / M_PI - 1e-9);
}

TEST(PlaneSwap, NeverSwapsSegmentsOrInterfaces) {
  // Two domains: the interface x = 1 is a segment and its two sides differ.
  const Mesh m = jittered(samples::two_domain_rectangle(6), 0.3 / 6, 4);
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double* a = d.p(d.v(t, k));
      const double* b = d.p(d.v(t, (k + 1) % 3));
      if (a[0] == 1 && b[0] == 1) {
        EXPECT_FALSE(swappable(d, topo, t, k));
      }
    }
  std::vector<int> per_domain_before(3, 0);
  for (int dom : d.domain) per_domain_before[size_t(dom)]++;
  swap_until_done(d, topo, false, ideal_valence(d, topo));
  swap_until_done(d, topo, true, {});
  std::vector<int> per_domain_after(3, 0);
  for (int dom : d.domain) per_domain_after[size_t(dom)]++;
  EXPECT_EQ(per_domain_before, per_domain_after);
  EXPECT_TRUE(valid(to_mesh(d, m)));  // includes the area balance per domain
  expect_segments_kept(d, m);
}

// A quadrilateral whose diagonal makes two needles: without a segment there
// the angle swap fixes it, with a segment (same domain on both sides) and
// with different domains it does not.
TEST(PlaneSwap, ConstrainedDiagonalStays) {
  Mesh m(2);
  for (Vec3 p : std::vector<Vec3>{{0, 0, 0}, {1, -0.1, 0}, {2, 0, 0}, {1, 0.1, 0}}) m.add_point(p);
  m.add_triangle({{0, 1, 2}, -1, 1});
  m.add_triangle({{0, 2, 3}, -1, 1});
  for (Index k = 0; k < 4; ++k) m.add_segment({{k, Index((k + 1) % 4)}, 1, 1, 0});
  {
    PlaneData d = plane_data(m);
    PlaneTopology topo = build_topology(d);
    EXPECT_EQ(swap_angle_pass(d, topo), 1);
    EXPECT_TRUE(valid(to_mesh(d, m)));
  }
  {
    Mesh c = m;
    c.add_segment({{0, 2}, 7, 1, 1});
    PlaneData d = plane_data(c);
    PlaneTopology topo = build_topology(d);
    EXPECT_EQ(swap_angle_pass(d, topo), 0);
  }
  {
    Mesh c = m;
    c.triangle(1).domain = 2;
    PlaneData d = plane_data(c);
    PlaneTopology topo = build_topology(d);
    EXPECT_EQ(swap_angle_pass(d, topo), 0);
  }
}

// A non-convex quadrilateral (an arrowhead A B C D with the notch C): the
// other diagonal B-D runs outside and would make inverted triangles, so it
// is not swapped although both criteria would want it.
TEST(PlaneSwap, NonConvexQuadrilateralIsNotSwapped) {
  Mesh m(2);
  for (Vec3 p : std::vector<Vec3>{{0, 0, 0}, {2, -1, 0}, {0.5, 0, 0}, {2, 1, 0}}) m.add_point(p);
  m.add_triangle({{0, 1, 2}, -1, 1});
  m.add_triangle({{0, 2, 3}, -1, 1});
  for (Index k = 0; k < 4; ++k) m.add_segment({{k, Index((k + 1) % 4)}, 1, 1, 0});
  ASSERT_TRUE(valid(m));
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  // A and C have two triangles, B and D one; with these ideals the swap
  // would lower the defect from 4 to 0.
  EXPECT_EQ(swap_valence_pass(d, topo, {1, 2, 1, 2}, SwapOptions{0}), 0);
  EXPECT_EQ(swap_angle_pass(d, topo), 0);
  EXPECT_TRUE(valid(to_mesh(d, m)));
}

}  // namespace
}  // namespace mg::improve
