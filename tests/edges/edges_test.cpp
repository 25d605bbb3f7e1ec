// Known answers of the edge stage (section 4) on the example geometries:
// edge counts and total lengths worked out analytically, edge points on
// both surfaces, pieces of about h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/curve.h"
#include "edges/edge_output.h"
#include "edges/find_edges.h"


namespace csg = mg::csg;
using namespace mg::edges;
using csg::Geometry;

namespace {

const double kPi = std::acos(-1.0);

Geometry example(const std::string& name) {
  return csg::parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + name);
}

struct EdgeRun {
  Geometry g;
  csg::SpecialPoints sp;
  EdgeSet es;
};

EdgeRun run(Geometry g, double h = 0) {
  EdgeRun r{std::move(g), {}, {}};
  r.sp = csg::find_special_points(r.g);
  EdgeOptions o;
  o.maxh = h;
  r.es = find_edges(r.g, r.sp, o);
  for (const auto& p : r.es.problems) std::printf("problem: %s\n", p.c_str());
  return r;
}

// Perimeter of an ellipse with semi-axes a, b: the trapezoid rule on the
// periodic integrand converges geometrically (to rounding with 4000 nodes).
double ellipse_perimeter(double a, double b) {
  const int n = 4000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n;
    sum += std::hypot(a * std::sin(t), b * std::cos(t));
  }
  return sum * 2 * kPi / n;
}

// Every edge point lies on both surfaces to 1e-12 of the geometry's size,
// pieces are about h, ends are the vertices.
void check_edges(const EdgeRun& r) {
  const double scale = geometry_scale(r.g);
  (void)scale;
  for (const Edge& e : r.es.edges) {
    ASSERT_GE(e.points.size(), 2u);
    EXPECT_EQ(e.points.front(), r.es.vertices[e.start]);
    EXPECT_EQ(e.points.back(), r.es.vertices[e.end]);
    EXPECT_GE(e.faces.size(), 2u);
    for (const Vec3& p : e.points)
      for (int s : e.surfaces) {
        const csg::Surface& S = r.g.surface(s);
        EXPECT_LE(std::abs(S.value(p)) / S.gradient(p).norm(), 1e-12 * scale) << p.transpose();
      }
    for (size_t i = 0; i + 1 < e.points.size(); ++i) {
      const double len = (e.points[i + 1] - e.points[i]).norm();
      const double h = std::min(e.h[i], e.h[i + 1]);
      EXPECT_LE(len, 1.5 * std::max(e.h[i], e.h[i + 1])) << "edge piece longer than h";
      if (e.points.size() > 4) {
        EXPECT_GE(len, 0.5 * h) << "edge piece much shorter than h";
      }
    }
  }
}

}  // namespace

TEST(Edges, CubeHasTwelveEdgesOfTotalLength12a) {
  EdgeRun r = run(example("cube.geo"));  // edge 10, -maxh=2
  check_edges(r);
  EXPECT_TRUE(r.es.problems.empty());
  ASSERT_EQ(r.es.edges.size(), 12u);
  EXPECT_NEAR(r.es.total_length(), 120, 1e-9);
  for (const Edge& e : r.es.edges) {
    EXPECT_NEAR(e.length, 10, 1e-9);
    EXPECT_FALSE(e.closed);
    ASSERT_EQ(e.points.size(), 6u);  // 10 / maxh 2 = 5 pieces
    for (size_t i = 0; i + 1 < e.points.size(); ++i)
      EXPECT_NEAR((e.points[i + 1] - e.points[i]).norm(), 2, 1e-9);
    ASSERT_EQ(e.faces.size(), 2u);
    EXPECT_EQ(e.domains(), std::vector<int>{1});
  }
  // Each corner has three edges.
  std::vector<int> degree(r.es.vertices.size(), 0);
  for (const Edge& e : r.es.edges) ++degree[e.start], ++degree[e.end];
  for (int d : degree) EXPECT_EQ(d, 3);
}

TEST(Edges, CylinderCutByTwoPlanesHasTwoCircles) {
  EdgeRun r = run(example("cylinder_planes.geo"));  // r = 5
  check_edges(r);
  ASSERT_EQ(r.es.edges.size(), 2u);
  for (const Edge& e : r.es.edges) {
    EXPECT_TRUE(e.closed);
    EXPECT_NEAR(e.length, 2 * kPi * 5, 1e-6);
    // h <= radius / curvature_safety = 2.5 gives 13 pieces of 2.42.
    EXPECT_EQ(e.points.size(), 14u);
  }
}

// Section 3.4 / figure 4: cube [0,100]^3 and sphere(75) minus sphere(60),
// centre (50,50,50). Each face plane cuts the outer sphere in a circle of
// radius ro = sqrt(75^2 - 50^2) of which 4 arcs (one per corner of the
// face) lie in the face: 24 arcs, 3 in each of the 8 corners, each from
// angle acos(50/ro) to asin(50/ro). Each cube edge keeps the piece inside
// the outer sphere, |z - 50| <= sqrt(75^2 - 2 * 50^2) = 25: 12 segments of
// length 50. The inner sphere cuts each face in a full circle of radius
// sqrt(60^2 - 50^2): 6 closed edges, whose 24 extremal points are their
// only special points. 24 + 12 + 6 = 42 edges.
TEST(Edges, PaperSection34CubeSpheres) {
  EdgeRun r = run(example("p3_cubespheres.geo"), 8);
  check_edges(r);
  EXPECT_TRUE(r.es.problems.empty());
  const double ro = std::sqrt(75.0 * 75 - 50 * 50), ri = std::sqrt(60.0 * 60 - 50 * 50);
  const double arc = ro * (std::asin(50 / ro) - std::acos(50 / ro));
  int arcs = 0, lines = 0, circles = 0;
  for (const Edge& e : r.es.edges) {
    if (e.closed) {
      ++circles;
      EXPECT_NEAR(e.length, 2 * kPi * ri, 1e-6);
    } else if (std::abs(e.length - 50) < 1e-6) {
      ++lines;
    } else {
      ++arcs;
      EXPECT_NEAR(e.length, arc, 1e-6);
    }
    EXPECT_EQ(e.faces.size(), 2u);
  }
  EXPECT_EQ(arcs, 24);
  EXPECT_EQ(lines, 12);
  EXPECT_EQ(circles, 6);
  ASSERT_EQ(r.es.edges.size(), 42u);
  EXPECT_NEAR(r.es.total_length(), 24 * arc + 12 * 50 + 6 * 2 * kPi * ri, 1e-5);
  // Every crosspoint ends three edges: its cube-edge segment and two arcs.
  std::vector<int> degree(r.es.vertices.size(), 0);
  for (const Edge& e : r.es.edges)
    if (!e.closed) ++degree[e.start], ++degree[e.end];
  for (const auto& p : r.sp.points) {
    if (p.kind == csg::SpecialPoint::Kind::Cross) {
      EXPECT_EQ(degree[p.vertex], 3);
    }
  }
}

// Section 5.3, first example: (cylinder r=50 or ball r=70.71) between the
// planes x = +-100. Four circles of radius 50: two on the planes, two where
// the cylinder enters the ball (x = +-sqrt(70.71^2 - 50^2)).
TEST(Edges, PaperCylinderSphere) {
  EdgeRun r = run(example("p1_cylsphere.geo"), 25);
  check_edges(r);
  ASSERT_EQ(r.es.edges.size(), 4u);
  for (const Edge& e : r.es.edges) {
    EXPECT_TRUE(e.closed);
    EXPECT_NEAR(e.length, 2 * kPi * 50, 1e-6);
    const double x = std::abs(e.points[0][0]), x0 = std::sqrt(70.71 * 70.71 - 50 * 50);
    EXPECT_TRUE(std::abs(x - 100) < 1e-9 || std::abs(x - x0) < 1e-9) << x;
    for (const Vec3& p : e.points) EXPECT_NEAR(std::abs(p[0]), x, 1e-9);
  }
  EXPECT_NEAR(r.es.total_length(), 8 * kPi * 50, 1e-5);
}

// Section 5.3, second example (the "abstract tool"). Its 4 crosspoints
// each end 3 edges; the two circles of the shaft (r = 50, on x = -100 and
// where the shaft enters the ball) are closed; the reentrant edge x = 50,
// y = 0 runs from the ball (z = -R) up to the drill, which it meets at
// z = 100 - sqrt(2700) (distance 30 from the drill's axis).
TEST(Edges, PaperTool) {
  EdgeRun r = run(example("p2_tool.geo"), 20);
  check_edges(r);
  EXPECT_TRUE(r.es.problems.empty());
  ASSERT_EQ(r.es.edges.size(), 8u);
  const double R = 70.71067812;
  int closed = 0, line = 0, ball_arcs = 0;
  std::vector<int> degree(r.es.vertices.size(), 0);
  for (const Edge& e : r.es.edges) {
    if (e.closed) {
      ++closed;
      EXPECT_NEAR(e.length, 2 * kPi * 50, 1e-6);
      continue;
    }
    ++degree[e.start], ++degree[e.end];
    const Vec3 a = r.es.vertices[e.start], b = r.es.vertices[e.end];
    if (std::abs(a[0] - 50) < 1e-9 && std::abs(b[0] - 50) < 1e-9 && std::abs(a[1]) < 1e-9 &&
        std::abs(b[1]) < 1e-9) {
      ++line;
      EXPECT_NEAR(e.length, 100 - std::sqrt(2700.0) + R, 1e-6);
    }
    // Arcs of the ball on the planes x = 50 and y = 0 (radius R about
    // (50, 0, 0), both shorter than half a circle): length R times the
    // angle between the end points.
    const Vec3 c(50, 0, 0);
    bool on_ball = true;
    for (const Vec3& p : e.points) on_ball = on_ball && std::abs((p - c).norm() - R) < 1e-6;
    const bool with_plane = r.g.surface(e.surfaces[0]).hessian(a).norm() == 0 ||
                            r.g.surface(e.surfaces[1]).hessian(a).norm() == 0;
    if (on_ball && with_plane) {
      ++ball_arcs;
      EXPECT_NEAR(e.length, R * std::acos((a - c).dot(b - c) / (R * R)), 1e-6);
    }
  }
  EXPECT_EQ(ball_arcs, 2);
  EXPECT_EQ(closed, 2);
  EXPECT_EQ(line, 1);
  // Open edges run between crosspoints (the 10 extremal points on them are
  // dropped, 4.1); each closed circle starts at one of its extremal points.
  std::vector<int> kind(r.es.vertices.size(), -1);
  for (const auto& p : r.sp.points)
    if (kind[p.vertex] != 0) kind[p.vertex] = p.kind == csg::SpecialPoint::Kind::Cross ? 0 : 1;
  for (const Edge& e : r.es.edges) {
    EXPECT_EQ(kind[e.start], e.closed ? 1 : 0);
    EXPECT_EQ(kind[e.end], e.closed ? 1 : 0);
  }
  for (const auto& p : r.sp.points) {
    if (p.kind == csg::SpecialPoint::Kind::Cross) {
      EXPECT_EQ(degree[p.vertex], 3);
    }
  }
}

// Rotational and quadric cases: the cone (circles r = 10 and 4), the cut
// torus (two meridian circles r = 3), the cut ellipsoid (one ellipse), the
// elliptic cylinder (two ellipses 6 x 3), the smooth torus (no edges).
TEST(Edges, ConeTorusEllipsoidExamples) {
  EdgeRun cone = run(example("cone.geo"));
  check_edges(cone);
  ASSERT_EQ(cone.es.edges.size(), 2u);
  EXPECT_NEAR(cone.es.total_length(), 2 * kPi * (10 + 4), 1e-5);

  EdgeRun tc = run(example("torus_cut.geo"));
  check_edges(tc);
  ASSERT_EQ(tc.es.edges.size(), 2u);
  for (const Edge& e : tc.es.edges) EXPECT_NEAR(e.length, 2 * kPi * 3, 1e-6);

  EdgeRun t = run(example("torus.geo"));
  EXPECT_EQ(t.es.edges.size(), 0u);
  EXPECT_TRUE(t.es.problems.empty());

  // z = 2 cuts x^2/400 + y^2/100 + z^2/25 = 1 in semi-axes 20 s, 10 s, s = sqrt(1 - 4/25).
  EdgeRun el = run(example("ellipsoid.geo"));
  check_edges(el);
  ASSERT_EQ(el.es.edges.size(), 1u);
  const double s = std::sqrt(1 - 4.0 / 25);
  const double pe = ellipse_perimeter(20 * s, 10 * s);
  EXPECT_NEAR(el.es.edges[0].length, pe, 1e-6 * pe);
  for (const Vec3& p : el.es.edges[0].points) EXPECT_NEAR(p[2], 2, 1e-12);

  EdgeRun ec = run(example("elliptic_cylinder.geo"));
  check_edges(ec);
  ASSERT_EQ(ec.es.edges.size(), 2u);
  EXPECT_NEAR(ec.es.total_length(), 2 * ellipse_perimeter(6, 3), 1e-5);
}

// The named block (issue 20): the box's 12 edges; the ball inside has none.
TEST(Edges, NamedBlockExample) {
  EdgeRun r = run(example("named_block.geo"));
  check_edges(r);
  EXPECT_EQ(r.sp.count(csg::SpecialPoint::Kind::Cross), 8);
  EXPECT_EQ(r.sp.count(csg::SpecialPoint::Kind::Extremal), 0);
  EXPECT_EQ(r.es.edges.size(), 12u);
  EXPECT_NEAR(r.es.total_length(), 4 * (20 + 10 + 10), 1e-9);
}

// Two equal cylinders crossing at right angles (section 3.3): the edges are
// the ellipses x = +-y, z^2 + x^2 = 100, semi-axes 10 sqrt 2 and 10, which
// cross at the two degenerated points (0, 0, +-10): 4 half-ellipses, each
// from one degenerated point to the other; the 8 extremal points on them
// are dropped.
TEST(Edges, TwoCylindersMeetAtDegeneratedPoints) {
  EdgeRun r = run(example("two_cylinders.geo"));
  check_edges(r);
  EXPECT_TRUE(r.es.problems.empty());
  ASSERT_EQ(r.sp.count(csg::SpecialPoint::Kind::Degenerate), 2);
  ASSERT_EQ(r.es.edges.size(), 4u);
  const double half = 0.5 * ellipse_perimeter(10 * std::sqrt(2.0), 10);
  for (const Edge& e : r.es.edges) {
    EXPECT_FALSE(e.closed);
    EXPECT_NE(e.start, e.end);
    for (int v : {e.start, e.end}) {
      EXPECT_NEAR(std::abs(r.es.vertices[v][2]), 10, 1e-9);
      EXPECT_NEAR(r.es.vertices[v].head<2>().norm(), 0, 1e-9);
    }
    EXPECT_NEAR(e.length, half, 1e-6);
    // The edge stays in one of the planes x = y, x = -y.
    const Vec3 m = e.points[e.points.size() / 2];
    EXPECT_NEAR(std::abs(m[0]), std::abs(m[1]), 1e-9);
  }
}

// Several tlos: two unit cubes sharing the face x = 1. The 4 edges of the
// shared face are one edge each with three faces and both domains.
TEST(Edges, EdgeSharedByTwoDomainsIsOneEdge) {
  EdgeRun r = run(csg::parse_string("algebraic3d\n"
                                    "solid a = orthobrick (0, 0, 0; 1, 1, 1);\n"
                                    "solid b = orthobrick (1, 0, 0; 2, 1, 1);\n"
                                    "tlo a -maxh=0.25;\ntlo b;\n",
                                    "two_cubes.geo"),
                  0.5);
  check_edges(r);
  EXPECT_TRUE(r.es.problems.empty());
  ASSERT_EQ(r.es.edges.size(), 20u);
  EXPECT_NEAR(r.es.total_length(), 20, 1e-9);
  int shared = 0;
  for (const Edge& e : r.es.edges) {
    const bool at_x1 = std::abs(r.es.vertices[e.start][0] - 1) < 1e-12 &&
                       std::abs(r.es.vertices[e.end][0] - 1) < 1e-12;
    if (at_x1) {
      ++shared;
      EXPECT_EQ(e.faces.size(), 3u);
      EXPECT_EQ(e.domains(), (std::vector<int>{1, 2}));
    } else {
      EXPECT_EQ(e.faces.size(), 2u);
      EXPECT_EQ(e.domains().size(), 1u);
    }
    // tlo a's -maxh=0.25 applies to its edges, the global 0.5 to b's.
    const bool in_a = e.domains().front() == 1;
    EXPECT_EQ(e.points.size(), in_a ? 5u : 3u);
  }
  EXPECT_EQ(shared, 4);
}

// h follows the curvature rule h <= radius / curvature_safety, and the
// pieces have equal length for constant h.
TEST(Edges, PieceLengthsFollowH) {
  Geometry g = example("cylinder_planes.geo");  // r = 5
  csg::SpecialPoints sp = csg::find_special_points(g);
  for (double cs : {1.0, 2.0, 4.0}) {
    EdgeOptions o;
    o.maxh = 100;
    o.curvature_safety = cs;
    EdgeSet es = find_edges(g, sp, o);
    ASSERT_EQ(es.edges.size(), 2u);
    for (const Edge& e : es.edges) {
      const long n = std::lround(2 * kPi * 5 / (5 / cs));
      ASSERT_EQ(static_cast<long>(e.points.size()) - 1, n) << cs;
      for (size_t i = 0; i + 1 < e.points.size(); ++i)
        EXPECT_NEAR((e.points[i + 1] - e.points[i]).norm(), 2 * 5 * std::sin(kPi / n), 1e-4);
    }
  }
  // A global h below the radius rule's limit wins (the chordal rule off).
  EdgeOptions o;
  o.maxh = 1;
  o.chordal_error = 0;
  EdgeSet es = find_edges(g, sp, o);
  for (const Edge& e : es.edges) EXPECT_EQ(static_cast<long>(e.points.size()) - 1, 31);
  // With the default chordal rule, h <= sqrt(8 R chordal_error maxh) = 0.89.
  o.chordal_error = kDefaultChordalError;
  es = find_edges(g, sp, o);
  const long nc = std::lround(2 * kPi * 5 / std::sqrt(8 * 5 * kDefaultChordalError * 1.0));
  for (const Edge& e : es.edges) EXPECT_EQ(static_cast<long>(e.points.size()) - 1, nc);
}

TEST(Edges, VtuHasVertexAndLineCellsAndMeshHasSegments) {
  EdgeRun r = run(example("cube.geo"));
  std::ostringstream os;
  write_edges_vtu(os, r.sp, r.es.edges);
  const std::string s = os.str();
  // 8 vertices + 60 segments; 8 + 4 * 12 inner points... 8 + 12 * 4 points.
  EXPECT_NE(s.find("NumberOfPoints=\"56\" NumberOfCells=\"68\""), std::string::npos);
  EXPECT_NE(s.find("Name=\"edge\""), std::string::npos);
  mg::Mesh m = edges_to_mesh(r.es, r.g.surface_bc);
  EXPECT_EQ(m.num_points(), 56);
  ASSERT_EQ(m.num_segments(), 60);
  ASSERT_EQ(m.num_face_descriptors(), 6);  // one per cube face, domain 1 inside
  for (const auto& seg : m.segments()) {
    EXPECT_GE(seg.index, 1);
    EXPECT_LE(seg.index, 12);
    ASSERT_GE(seg.left, 0);
    ASSERT_GE(seg.right, 0);
    const auto &fl = m.face_descriptor(seg.left), &fr = m.face_descriptor(seg.right);
    EXPECT_NE(fl.surface, fr.surface);
    EXPECT_EQ(fl.domain_in, 1);
    EXPECT_EQ(fl.domain_out, 0);
    const auto& es = r.es.edges[seg.index - 1].surfaces;
    EXPECT_TRUE((fl.surface == es[0] && fr.surface == es[1]) || (fl.surface == es[1] && fr.surface == es[0]));
    const auto &a = m.point(seg.v[0]), &b = m.point(seg.v[1]);
    EXPECT_NEAR(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 2, 1e-9);
  }
}

// A curve where only one surface bounds the solid is no edge: the plane
// z = 0 splits the ball but both halves belong to it.
TEST(Edges, CurveInsideAFaceIsNoEdge) {
  EdgeRun r = run(csg::parse_string("algebraic3d\n"
                                    "solid up = sphere (0, 0, 0; 5) and plane (0, 0, 0; 0, 0, 1);\n"
                                    "solid down = sphere (0, 0, 0; 5) and plane (0, 0, 0; 0, 0, -1);\n"
                                    "solid ball = up or down;\ntlo ball;\n",
                                    "split.geo"));
  EXPECT_TRUE(r.es.problems.empty());
  EXPECT_EQ(r.es.edges.size(), 0u);
  // With the lower half as a second domain the circle is an edge of both.
  EdgeRun two = run(csg::parse_string("algebraic3d\n"
                                      "solid up = sphere (0, 0, 0; 5) and plane (0, 0, 0; 0, 0, 1);\n"
                                      "solid down = sphere (0, 0, 0; 5) and plane (0, 0, 0; 0, 0, -1);\n"
                                      "tlo up;\ntlo down;\n",
                                      "halves.geo"));
  check_edges(two);
  ASSERT_EQ(two.es.edges.size(), 1u);
  EXPECT_NEAR(two.es.edges[0].length, 2 * kPi * 5, 1e-6);
  EXPECT_EQ(two.es.edges[0].faces.size(), 3u);  // two sphere halves and the disc
  EXPECT_EQ(two.es.edges[0].domains(), (std::vector<int>{1, 2}));
}

// Curve following keeps the curve with a step far too long for it (the
// step-length control halves it) and projects to machine precision.
TEST(Edges, FollowingWithAnOverlongStepStaysOnTheCurve) {
  Geometry g = example("ellipsoid.geo");  // ellipse at z = 2, semi-axes 20 s, 10 s
  const csg::Surface &a = g.surface(0), &b = g.surface(1);
  const double s = std::sqrt(1 - 4.0 / 25);
  Vec3 p;
  ASSERT_TRUE(project_to_edge(a, b, Vec3(7, 7, 7), 40, &p));
  EXPECT_LE(std::abs(a.value(p)), 1e-14 * 40);
  EXPECT_LE(std::abs(b.value(p)), 1e-14 * 40);
  const Vec3 x0(20 * s, 0, 2);
  const Vec3 t = curve_tangent(a, b, x0);
  std::vector<FollowTarget> back = {{7, x0, -t}};
  FollowResult r = follow_curve(a, b, x0, t, back, 1000, 40, EdgeOptions{});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.target, 7);
  EXPECT_GT(r.rejected, 0);
  double ymax = 0, ymin = 0;
  for (const Vec3& q : r.curve) {
    EXPECT_NEAR(q[2], 2, 1e-12);
    EXPECT_NEAR(q[0] * q[0] / 400 + q[1] * q[1] / 100, s * s, 1e-12);
    ymax = std::max(ymax, q[1]);
    ymin = std::min(ymin, q[1]);
  }
  EXPECT_GT(ymax, 9 * s);  // once around
  EXPECT_LT(ymin, -9 * s);
  const double pe = ellipse_perimeter(20 * s, 10 * s);
  EXPECT_NEAR(curve_length(a, b, r.curve, 40, nullptr), pe, 1e-6 * pe);
}

// Walking every edge of a face of the cube so that the face is on its left
// (Edge::runs_ccw) gives a loop whose vector area is the face's area times
// its outward normal.
TEST(Edges, FaceBoundariesRunCounterclockwise) {
  for (const char* file : {"cube.geo", "p3_cubespheres.geo"}) {
    EdgeRun r = run(example(file), 2);
    std::map<int, Vec3> area;  // per surface: sum over faces' boundary pieces of a x b / 2
    for (const Edge& e : r.es.edges)
      for (const EdgeFace& f : e.faces) {
        if (f.domain_in != 1) continue;  // faces of the solid with grad f outward
        const bool ccw = e.runs_ccw(f);
        area.try_emplace(f.surface, Vec3::Zero());
        for (size_t i = 0; i + 1 < e.points.size(); ++i) {
          const Vec3 &a = e.points[i], &b = e.points[i + 1];
          area[f.surface] += 0.5 * (ccw ? a.cross(b) : b.cross(a));
        }
      }
    for (const auto& [s, A] : area) {
      const csg::Surface& S = r.g.surface(s);
      if (S.hessian(Vec3::Zero()).norm() != 0) continue;  // planes only
      const Vec3 n = S.gradient(Vec3::Zero()).normalized();
      // Projected area of the face loop: positive, the loop is traversed ccw about n.
      EXPECT_GT(A.dot(n), 0) << file << " surface " << s;
      EXPECT_NEAR(A.cross(n).norm(), 0, 1e-6 * A.norm()) << file << " surface " << s;
    }
    if (std::string(file) == "cube.geo") {
      ASSERT_EQ(area.size(), 6u);
      for (const auto& [s, A] : area) EXPECT_NEAR(A.norm(), 100, 1e-9);
    } else {
      // A face of p3: the square of side 100 cut by the disc of radius ro
      // (4 segments beyond the sides removed), minus the inner disc; the
      // polygon of the pieces misses O((h / r)^2) of the curved parts.
      const double ro = std::sqrt(75.0 * 75 - 50 * 50), ri = std::sqrt(60.0 * 60 - 50 * 50);
      const double face = kPi * ro * ro - 4 * (ro * ro * std::acos(50 / ro) - 50 * std::sqrt(ro * ro - 2500)) -
                          kPi * ri * ri;
      int planes = 0;
      for (const auto& [s, A] : area) {
        if (s >= 6) continue;
        ++planes;
        EXPECT_NEAR(A.norm(), face, 1e-3 * face) << s;
      }
      EXPECT_EQ(planes, 6);
    }
  }
}

// Every face's boundary is made of closed loops: with each edge directed
// counterclockwise about its face (runs_ccw), at every vertex as many
// pieces of a (surface, domain) arrive as leave, in every example.
TEST(Edges, FaceBoundariesCloseInEveryExample) {
  for (const char* file : {"cube.geo", "p1_cylsphere.geo", "p2_tool.geo", "p3_cubespheres.geo",
                           "cone.geo", "torus_cut.geo", "ellipsoid.geo", "elliptic_cylinder.geo",
                           "ball_in_block.geo", "two_cylinders.geo", "cylinder_planes.geo"}) {
    EdgeRun r = run(example(file));
    EXPECT_TRUE(r.es.problems.empty()) << file;
    std::map<std::array<int, 3>, int> flow;  // (surface, domain_in, vertex) -> out - in
    for (const Edge& e : r.es.edges)
      for (const EdgeFace& f : e.faces) {
        const bool ccw = e.runs_ccw(f);
        flow[{f.surface, f.domain_in, ccw ? e.start : e.end}] += 1;
        flow[{f.surface, f.domain_in, ccw ? e.end : e.start}] -= 1;
      }
    for (const auto& [key, n] : flow)
      EXPECT_EQ(n, 0) << file << ": surface " << key[0] << " domain " << key[1] << " vertex " << key[2];
  }
}

// More closed forms: a drilled cube, a cube with a corner cut off by a
// sphere, a pyramid (4 planes through the apex), a half cylinder, a block
// with a second domain inside.
TEST(Edges, MoreKnownAnswers) {
  struct Case {
    const char* text;
    size_t edges;
    double length;
  };
  const Case cases[] = {
      {"solid c = orthobrick (0, 0, 0; 10, 10, 10) and not cylinder (5, 5, -1; 5, 5, 1; 2);\ntlo c;\n",
       14, 120 + 2 * 2 * kPi * 2},
      {"solid c = orthobrick (0, 0, 0; 10, 10, 10) and not sphere (10, 10, 10; 4);\ntlo c;\n",
       15, 9 * 10 + 3 * 6 + 3 * kPi / 2 * 4},
      {"solid p = plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 5; 1, 0, 1) and plane (0, 0, 5; -1, 0, 1)\n"
       "  and plane (0, 0, 5; 0, 1, 1) and plane (0, 0, 5; 0, -1, 1);\ntlo p;\n",
       8, 4 * 10 + 4 * std::sqrt(75.0)},
      {"solid c = cylinder (0, 0, 0; 0, 0, 1; 5) and plane (0, 0, 0; 0, 0, -1)\n"
       "  and plane (0, 0, 10; 0, 0, 1) and plane (0, 0, 0; 0, -1, 0);\ntlo c;\n",
       6, 2 * 5 * kPi + 2 * 10 + 2 * 10},
      {"solid outer = orthobrick (0, 0, 0; 4, 4, 4);\nsolid inner = orthobrick (1, 1, 1; 3, 3, 3);\n"
       "solid shell = outer and not inner;\ntlo shell;\ntlo inner;\n",
       24, 12 * 4 + 12 * 2},
  };
  for (const Case& c : cases) {
    EdgeRun r = run(csg::parse_string(std::string("algebraic3d\n") + c.text, "case.geo"), 1);
    check_edges(r);
    EXPECT_TRUE(r.es.problems.empty()) << c.text;
    EXPECT_EQ(r.es.edges.size(), c.edges) << c.text;
    EXPECT_NEAR(r.es.total_length(), c.length, 1e-6) << c.text;
  }
}

// Section 3.3, colinear normals along a curve: the Netgen manual's
// degenerated edge, a sphere of radius 0.5 on the end of a cylinder of
// radius 0.5. The sphere touches the cylinder along the end circle, where
// the end plane is no face; the circle is the edge between the cylinder's
// face and the sphere's, found once (from the cylinder's and the sphere's
// curve with the plane), with the sphere's face standing in for the
// cylinder's half beyond the plane. Its faces close with the other circle's.
TEST(Edges, TangentSphereOnACylindersEnd) {
  for (const double c : {1.0, 1.5}) {  // on the end; and away from it (no tangency)
    std::ostringstream t;
    t << "algebraic3d\nsolid cyl = cylinder (0, 0, 0; 1, 0, 0; 0.5) and plane (0, 0, 0; -1, 0, 0)"
         " and plane (1, 0, 0; 1, 0, 0);\nsolid main = cyl or sphere ("
      << c << ", 0, 0; 0.5);\ntlo main;\n";
    EdgeRun r = run(csg::parse_string(t.str(), "degenerated_edge.geo"), 0.2);
    check_edges(r);
    EXPECT_TRUE(r.es.problems.empty());
    if (c == 1.5) {
      // The sphere crosses the end plane inside the cylinder: two circles
      // and nothing tangent.
      for (const Edge& e : r.es.edges)
        for (const EdgeFace& f : e.faces) EXPECT_EQ(f.tangent_to, -1);
      continue;
    }
    ASSERT_EQ(r.es.edges.size(), 2u);
    EXPECT_NEAR(r.es.total_length(), 2 * (2 * kPi * 0.5), 1e-6);  // the two end circles
    int tangent = 0;
    for (const Edge& e : r.es.edges) {
      ASSERT_EQ(e.faces.size(), 2u);
      EXPECT_TRUE(e.closed);
      for (const EdgeFace& f : e.faces) {
        EXPECT_EQ(f.domain_in, 1);
        EXPECT_EQ(f.domain_out, 0);
        if (f.tangent_to < 0) continue;
        ++tangent;
        // The sphere (surface 3), standing in for the cylinder (surface 0).
        EXPECT_EQ(f.surface, 3);
        EXPECT_EQ(e.surfaces[static_cast<size_t>(f.tangent_to)], 0);
        EXPECT_FALSE(f.flipped);
        for (const Vec3& p : e.points) EXPECT_NEAR(p[0], 1, 1e-12);
      }
    }
    EXPECT_EQ(tangent, 1);
    std::map<std::array<int, 2>, int> flow;  // (surface, vertex) -> out - in
    for (const Edge& e : r.es.edges)
      for (const EdgeFace& f : e.faces) {
        const bool ccw = e.runs_ccw(f);
        flow[{f.surface, ccw ? e.start : e.end}] += 1;
        flow[{f.surface, ccw ? e.end : e.start}] -= 1;
      }
    for (const auto& [key, n] : flow) EXPECT_EQ(n, 0) << "surface " << key[0] << " vertex " << key[1];
  }
}

// Issue 19, random seed 67: a cone's end disc crosses the box face y = 4 by
// 0.012, so that face has a lens 0.32 long between the cone's arc and the
// disc's line, two edges with the same two ends. In one piece each they
// were the same segment (no lens, no hole in the face around it, the faces
// on both edges crossing it); the curved one gets two pieces, so the two
// polylines bound the lens.
TEST(Edges, TwoEdgesWithTheSameEndsDiffer) {
  Geometry g = csg::parse_string(
      "algebraic3d\nsolid c = orthobrick (-4, -4, -4; 4, 4, 4);\n"
      "solid i0 = (cone (-0.196280, 0.460979, -1.525692; 0.965144; -1.682908, 3.650129, 0.193030; 0.623906) "
      "and plane (-1.682908, 3.650129, 0.193030; -0.379633, 0.814398, 0.438902) "
      "and plane (-0.196280, 0.460979, -1.525692; 0.379633, -0.814398, -0.438902));\n"
      "solid inc = c and i0;\nsolid rest = c and not i0;\ntlo inc;\ntlo rest;\n",
      "seed67.geo");
  csg::SpecialPoints sp = csg::find_special_points(g);
  EdgeOptions o;
  o.maxh = 1.632778;
  const EdgeSet es = find_edges(g, sp, o);
  int pairs = 0;
  for (size_t i = 0; i < es.edges.size(); ++i)
    for (size_t j = i + 1; j < es.edges.size(); ++j) {
      const Edge &a = es.edges[i], &b = es.edges[j];
      if (a.closed || b.closed || std::minmax(a.start, a.end) != std::minmax(b.start, b.end)) continue;
      ++pairs;
      EXPECT_GT(a.points.size() + b.points.size(), 4u) << "edges " << i << " and " << j << " are one segment";
    }
  EXPECT_GE(pairs, 1);  // the lens on y = 4 (and the others of this cut)
}
