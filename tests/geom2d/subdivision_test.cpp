// Boundary subdivision and the size field: piece lengths follow h, grading
// bounds the ratio of neighbours, loops close and are oriented with the
// domain on the left, shared curves are split once.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "geom2d/boundary_subdivision.h"
#include "geom2d/in2d_reader.h"
#include "geom2d/segment_tests.h"

using namespace mg::geom2d;

namespace {

Geometry2D example(const char* name) {
  return read_in2d(std::string(MESHER_SOURCE_DIR) + "/examples/in2d/" + name);
}

double seg_len(const BoundaryMesh& m, const BoundarySegment& s) {
  return (m.points[s.p1].x - m.points[s.p0].x).norm();
}

// Loops are cycles, every segment of a domain is used once per side, and the
// points of a segment lie on its curve at its parameters.
void expect_consistent(const Geometry2D& g, const BoundaryMesh& m) {
  std::vector<int> uses(m.segments.size(), 0);
  for (const DomainBoundary& d : m.domains) {
    double total = 0;
    for (const auto& loop : d.loops) {
      ASSERT_GE(loop.size(), 3u);
      for (std::size_t i = 0; i < loop.size(); ++i) {
        EXPECT_EQ(loop[i].p1, loop[(i + 1) % loop.size()].p0);
        const BoundarySegment& s = m.segments[loop[i].segment];
        EXPECT_EQ(loop[i].reversed ? s.right : s.left, d.domain);
        ++uses[loop[i].segment];
      }
      total += loop_area(m, loop);
    }
    EXPECT_GT(total, 0) << "domain " << d.domain;
  }
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const BoundarySegment& s = m.segments[i];
    EXPECT_EQ(uses[i], (s.left > 0) + (s.right > 0));
    const Curve& c = g.curves[s.curve].curve;
    EXPECT_LT(s.t0, s.t1);
    EXPECT_NEAR((c.eval(s.t0) - m.points[s.p0].x).norm(), 0, 1e-14);
    EXPECT_NEAR((c.eval(s.t1) - m.points[s.p1].x).norm(), 0, 1e-14);
  }
}

// Every piece is between 0.45 and 1.06 times h at its middle. (Rounding the
// number of pieces up makes them at most about h; a curve with h-length F
// just above an integer gets pieces down to F / ceil(F) ~ 1/2 of h; h
// changes by at most grading * length along a piece. On the examples the
// range is 0.78 .. 1.03.)
void expect_lengths_follow_h(const Geometry2D& g, const BoundaryMesh& m) {
  for (const BoundarySegment& s : m.segments) {
    const Curve& c = g.curves[s.curve].curve;
    const double len = c.length(s.t0, s.t1);
    const double h = m.size->h(c.eval(c.param_at_length(0.5 * (c.length(0, s.t0) + c.length(0, s.t1)))));
    // a curve much shorter than h is a single piece
    if (s.t0 == 0 && s.t1 == 1) {
      EXPECT_LE(len, 1.06 * h);
      continue;
    }
    EXPECT_GE(len / h, 0.45) << "curve " << s.curve << " t " << s.t0;
    EXPECT_LE(len / h, 1.06) << "curve " << s.curve << " t " << s.t0;
  }
}

// Neighbouring pieces along a loop: within a curve their ratio is at most
// 1 + 1.5 * grading (h is Lipschitz with the grading); across a vertex, where
// each curve rounds its own number of pieces, at most 2 (on the examples:
// 1.35 and 1.3 for grading 0.3).
void expect_graded(const BoundaryMesh& m, double grading) {
  for (const DomainBoundary& d : m.domains)
    for (const auto& loop : d.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const BoundarySegment& a = m.segments[loop[i].segment];
        const BoundarySegment& b = m.segments[loop[(i + 1) % loop.size()].segment];
        const double r = std::max(seg_len(m, a) / seg_len(m, b), seg_len(m, b) / seg_len(m, a));
        if (a.curve == b.curve) { EXPECT_LE(r, 1 + 1.5 * grading); }
        else EXPECT_LE(r, 2.0);
      }
}

}  // namespace

TEST(SizeField, GridQueryEqualsScan) {
  PointSourceSizeField f(0.5, 0.3);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0, 1), H(0.001, 0.2);
  for (int i = 0; i < 3000; ++i) {
    const double a = 2 * std::numbers::pi * U(rng);
    f.add(Vec2(0.5 + 0.4 * std::cos(a), 0.5 + 0.3 * std::sin(a)), H(rng));
  }
  f.add(Vec2(0.2, 0.2), 0.0005);
  f.build();
  std::uniform_real_distribution<double> X(-0.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 x(X(rng), X(rng));
    EXPECT_EQ(f.h(x), f.h_brute_force(x));
  }
}

TEST(SizeField, IsLipschitzWithTheGrading) {
  PointSourceSizeField f(1.0, 0.25);
  f.add(Vec2(0, 0), 0.01);
  f.add(Vec2(1, 0), 0.1);
  f.build();
  EXPECT_DOUBLE_EQ(f.h(Vec2(0, 0)), 0.01);
  EXPECT_DOUBLE_EQ(f.h(Vec2(0.4, 0)), 0.11);
  EXPECT_DOUBLE_EQ(f.h(Vec2(10, 10)), 1.0);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> X(-1, 2);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 a(X(rng), X(rng)), b(X(rng), X(rng));
    EXPECT_LE(std::abs(f.h(a) - f.h(b)), 0.25 * (a - b).norm() + 1e-15);
  }
  const CappedSizeField c(std::make_shared<PointSourceSizeField>(f), 0.05);
  EXPECT_DOUBLE_EQ(c.h(Vec2(0.4, 0)), 0.05);
  EXPECT_DOUBLE_EQ(c.h(Vec2(0, 0)), 0.01);
}

TEST(Subdivision, SquareWithHole) {
  const Geometry2D g = example("square_hole.in2d");
  const BoundaryMesh m = subdivide_boundary(g);
  expect_consistent(g, m);
  expect_lengths_follow_h(g, m);
  expect_graded(m, effective_grading(g, {}));
  ASSERT_EQ(m.domains.size(), 1u);
  ASSERT_EQ(m.domains[0].loops.size(), 2u);
  double outer = 0, hole = 0;
  for (const auto& loop : m.domains[0].loops) {
    const double a = loop_area(m, loop);
    (a > 0 ? outer : hole) = a;
  }
  EXPECT_NEAR(outer, 1.0, 1e-15);  // the polygonal boundary is kept exactly
  // hole: an inscribed polygon, a bit smaller than the circle, clockwise
  const double circle = std::numbers::pi * 0.25 * 0.25;
  EXPECT_LT(-hole, circle);
  EXPECT_GT(-hole, 0.97 * circle);
  // the points of the hole are on the circle to rounding
  for (const BoundaryPoint& p : m.points)
    if (g.curves[p.curve].bc == 2) {
      EXPECT_NEAR((p.x - Vec2(0.5, 0.5)).norm(), 0.25, 1e-15);
    }
  // maxh 0.1: the outer sides have 10 pieces each
  int outer_segments = 0;
  for (const BoundarySegment& s : m.segments) outer_segments += s.bc == 1;
  EXPECT_EQ(outer_segments, 40);
}

TEST(Subdivision, SharedCurveSplitOnceAndGraded) {
  const Geometry2D g = example("lshape_two_materials.in2d");
  const BoundaryMesh m = subdivide_boundary(g);
  expect_consistent(g, m);
  expect_lengths_follow_h(g, m);
  expect_graded(m, effective_grading(g, {}));
  // the interface (bc 4) appears in both domains, the same segments
  std::set<int> in1, in2;
  for (const auto& loop : m.domains[0].loops)
    for (const LoopEdge& e : loop)
      if (m.segments[e.segment].bc == 4) in1.insert(e.segment);
  for (const auto& loop : m.domains[1].loops)
    for (const LoopEdge& e : loop)
      if (m.segments[e.segment].bc == 4) {
        in2.insert(e.segment);
        EXPECT_TRUE(e.reversed);
      }
  EXPECT_EQ(in1, in2);
  EXPECT_EQ(in1.size(), 10u);  // length 1 at maxh 0.1 (the smaller of both sides)
  // domain areas exactly: 2 and 1
  double a1 = 0, a2 = 0;
  for (const auto& loop : m.domains[0].loops) a1 += loop_area(m, loop);
  for (const auto& loop : m.domains[1].loops) a2 += loop_area(m, loop);
  EXPECT_NEAR(a1, 2, 1e-14);
  EXPECT_NEAR(a2, 1, 1e-14);
  // domain 2 far from the interface reaches its own maxh 0.25
  double longest = 0;
  for (const BoundarySegment& s : m.segments)
    if (s.bc == 2) longest = std::max(longest, seg_len(m, s));
  EXPECT_GT(longest, 0.2);
  EXPECT_LE(longest, 0.25 * 1.0001);
  // size field of each domain
  EXPECT_DOUBLE_EQ(m.size_field(1).h(Vec2(0.5, 1.0)), 0.1);
  EXPECT_LE(m.size_field(2).h(Vec2(1.9, 0.5)), 0.25);
}

TEST(Subdivision, LensOfSplines) {
  const Geometry2D g = example("lens.in2d");
  const BoundaryMesh m = subdivide_boundary(g);
  expect_consistent(g, m);
  expect_lengths_follow_h(g, m);
  ASSERT_EQ(m.domains[0].loops.size(), 1u);
  EXPECT_GT(loop_area(m, m.domains[0].loops[0]), 0);
  // circle of the upper arc: through (+-1, 0), tangent to the control legs
  // from (0, 0.7): centre (0, -1/0.7 + 0.7) ... radius from the geometry
  const double yc = 0.7 - (1 + 0.49) / 0.7, r = std::hypot(1.0, yc);
  for (int p : m.curve_points[0]) EXPECT_NEAR((m.points[p].x - Vec2(0, yc)).norm(), r, 1e-14);
}

TEST(Subdivision, CurvatureLimitsPieces) {
  // a circle of radius 1 from four splines, no maxh: h = 0.5 * radius
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 1 0\n2 1 1\n3 0 1\n4 -1 1\n5 -1 0\n6 -1 -1\n7 0 -1\n8 1 -1\n"
      "segments\n1 0 3 1 2 3\n1 0 3 3 4 5\n1 0 3 5 6 7\n1 0 3 7 8 1\n";
  const Geometry2D g = parse_in2d(t, "c.in2d");
  for (double f : {0.5, 0.25}) {
    SubdivisionOptions o;
    o.curvature_factor = f;
    const BoundaryMesh m = subdivide_boundary(g, o);
    expect_consistent(g, m);
    const int n = static_cast<int>(m.segments.size());
    // the field exceeds the raw size between its sources by grading / 8
    EXPECT_GE(n, 2 * std::numbers::pi / f / 1.04);
    EXPECT_LE(n, 2 * std::numbers::pi / f + 4);
    for (const BoundarySegment& s : m.segments) EXPECT_LE(seg_len(m, s), 1.04 * f);
  }
}

TEST(Subdivision, PointMaxhRefinesLocally) {
  const Geometry2D g = example("notched_plate.in2d");
  const BoundaryMesh m = subdivide_boundary(g);
  expect_consistent(g, m);
  expect_lengths_follow_h(g, m);
  expect_graded(m, effective_grading(g, {}));
  const Vec2 root(2, 0.5);
  for (const BoundarySegment& s : m.segments) {
    const Vec2 mid = 0.5 * (m.points[s.p0].x + m.points[s.p1].x);
    const double dist = (mid - root).norm();
    // h <= 0.02 + grading * distance, pieces at most 1.25 h
    EXPECT_LE(seg_len(m, s), 1.25 * (0.02 + effective_grading(g, {}) * dist) + 1e-12);
  }
  EXPECT_DOUBLE_EQ(m.size->h(root), 0.02);
}

TEST(Subdivision, AllExamples) {
  for (const char* name : {"square_hole.in2d", "lshape_two_materials.in2d", "lens.in2d", "channel_cylinder.in2d",
                           "airfoil_bspline.in2d", "notched_plate.in2d", "two_squares_new.in2d"}) {
    SCOPED_TRACE(name);
    const Geometry2D g = example(name);
    for (double h : {kNoMaxh, 0.1}) {
      SubdivisionOptions o;
      o.maxh = h;
      const BoundaryMesh m = subdivide_boundary(g, o);
      expect_consistent(g, m);
      expect_lengths_follow_h(g, m);
      expect_graded(m, effective_grading(g, o));
    }
  }
}

TEST(Subdivision, GlobalMaxh) {
  const Geometry2D g = parse_in2d(
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 3 0\n3 3 1\n4 0 1\nsegments\n1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n",
      "r.in2d");
  SubdivisionOptions o;
  o.maxh = 0.25;
  const BoundaryMesh m = subdivide_boundary(g, o);
  EXPECT_EQ(m.segments.size(), 2u * (12 + 4));
  for (const BoundarySegment& s : m.segments) EXPECT_NEAR(seg_len(m, s), 0.25, 1e-12);
  // without any maxh: one piece per side, h = the diameter
  const BoundaryMesh c = subdivide_boundary(g);
  EXPECT_EQ(c.segments.size(), 4u);
}

TEST(Subdivision, DomainArraysForTheFront) {
  const Geometry2D g = example("lshape_two_materials.in2d");
  const BoundaryMesh m = subdivide_boundary(g);
  for (int d = 1; d <= 2; ++d) {
    const DomainArrays a = domain_arrays(m, d);
    ASSERT_EQ(a.segments.size(), 2 * a.bc.size());
    ASSERT_EQ(a.xy.size(), 2 * a.point_ids.size());
    // every local point starts exactly one and ends exactly one segment
    std::vector<int> starts(a.point_ids.size(), 0), ends(a.point_ids.size(), 0);
    double area = 0;
    for (std::size_t s = 0; s < a.bc.size(); ++s) {
      const int p = a.segments[2 * s], q = a.segments[2 * s + 1];
      ++starts[p];
      ++ends[q];
      area += a.xy[2 * p] * a.xy[2 * q + 1] - a.xy[2 * p + 1] * a.xy[2 * q];
      EXPECT_EQ(a.bc[s], m.segments[a.segment_ids[s]].bc);
    }
    for (std::size_t p = 0; p < starts.size(); ++p) {
      EXPECT_EQ(starts[p], 1);
      EXPECT_EQ(ends[p], 1);
    }
    EXPECT_NEAR(0.5 * area, d == 1 ? 2.0 : 1.0, 1e-14);
  }
}

TEST(Subdivision, ChordsKeptApartWhereCurvesComeClose) {
  // a quarter-circle arc (radius sqrt 2, apex y = 0.41421) over a base line,
  // and a small square hole whose top is 0.004 below the apex: coarse chords
  // of the arc would cut through the hole, so the arc is refined there
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 -1 0\n2 1 0\n3 0 1\n"
      "4 -0.05 0.35\n5 0.05 0.35\n6 0.05 0.41\n7 -0.05 0.41\n"
      "segments\n1 0 2 1 2\n1 0 3 2 3 1\n"
      "1 0 2 4 7\n1 0 2 7 6\n1 0 2 6 5\n1 0 2 5 4\n";
  const Geometry2D g = parse_in2d(t, "close.in2d");
  SubdivisionOptions o;
  o.maxh = 0.5;
  const BoundaryMesh m = subdivide_boundary(g, o);
  expect_consistent(g, m);
  for (std::size_t i = 0; i < m.segments.size(); ++i)
    for (std::size_t j = i + 1; j < m.segments.size(); ++j) {
      const BoundarySegment &a = m.segments[i], &b = m.segments[j];
      EXPECT_FALSE(segments_meet_elsewhere(m.points[a.p0].x, m.points[a.p1].x, m.points[b.p0].x, m.points[b.p1].x))
          << i << " " << j;
    }
  // the arc got more pieces than its length asks for (2.22 / 0.5 -> 5)
  EXPECT_GT(m.curve_points[1].size() - 1, 5u);
}
