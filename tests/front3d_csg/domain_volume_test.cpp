// Issue 6, "Quality and correctness bars": the volume of each domain lies
// within the chordal-error bound of the exact volume. Each geometry with a
// known exact volume is meshed through the library as `mesher` does it
// (runtime/app/volume_stage.cpp: special points, edges, one size field for
// surfaces and tets, surface mesh, tetrahedral front, 3D improvement, the
// mesher's own check), and the tet volume of every domain is compared with
// the exact one.
//
// The bound (why |V_mesh - V_exact| <= B):
//   Every surface triangle T has its corners on the surface S it meshes
//   (checked by the surface stage), so the part of the solid's symmetric
//   difference with the polyhedron that lies at T is the sliver between T
//   and the patch of S over it: volume <= area(T) * delta(T), delta(T) the
//   largest distance from a point of T to S. Plane triangles give delta = 0
//   (a cap's polygon lies in its plane; the missing circle segments are the
//   slivers of the curved triangles beside it).
//   delta(T): in local coordinates over T's plane, S is the graph of a
//   function u with u = 0 at the three corners and |u''| <= kappa, the
//   largest principal curvature of S near T. The linear interpolant of u is
//   0, and the interpolation error is at most kappa/2 (rho^2 - |x - c|^2) for
//   the smallest disc (centre c, radius rho) holding T, so delta <=
//   kappa rho^2 / 2. By Jung's theorem rho <= l / sqrt(3), l the longest
//   edge of T. We take the exact sphere version of the same estimate,
//   delta = R - sqrt(R^2 - rho^2), R = 1/kappa (equal to kappa rho^2 / 2 to
//   second order, and exact for a sphere whose circle through the corners
//   is the smallest disc), with kappa the largest principal curvature at T's
//   three corners (size3d::max_curvature).
//   B(domain) = sum over the triangles bounding the domain of area * delta.
// On a sphere with equal edges l the mean deviation over a triangle is
// l^2 / (8R) against the bound's l^2 / (6R): the bound is tight within a
// factor of about 1.3 times (l_max / l_mean)^2, so a lost tet, a hole or a
// point off its surface fails it. For convex domains we also check the
// sign: a polyhedron with its corners on a convex surface lies inside it.
//
// Netgen 6.2 at the same h, for comparison (not a test: measured once with
//   /usr/bin/python3 -c 'from netgen.csg import CSGeometry; ...
//   m = CSGeometry(FILE).GenerateMesh(maxh=H)', volumes per domain from
//   m.Elements3D() and m.Points()), see the table at the end of this file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "check/mesh_check.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "front3d/volume_mesher.h"
#include "improve/volume_improve.h"
#include "mesh/element_quality.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace {

const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";
constexpr double kPi = 3.14159265358979323846;

struct DomainVolumes {
  bool ok = false;
  std::map<int, double> mesh;   // sum of tet volumes per domain
  std::map<int, double> bound;  // chordal bound per domain (see above)
  std::map<int, long long> tets;
};

double dist(const mg::Vec3& a, const mg::Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The pipeline of runtime/app/volume_stage.cpp with the program's defaults
// (grading 0.3, curvature safety 2, chordal error 0.02, 3 improvement
// sweeps, curvature scope surface); chordal_error < 0: the default;
// scope 0: point, 1: surface, -1: the default.
DomainVolumes mesh_domains(const mg::csg::Geometry& g, double h, double chordal_error = -1, int scope = -1) {
  DomainVolumes out;
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  if (chordal_error >= 0) eo.chordal_error = chordal_error;
  const mg::edges::EdgeSet es = mg::edges::find_edges(g, sp, eo);
  EXPECT_TRUE(es.problems.empty());
  mg::size3d::SizeOptions zo;
  zo.maxh = h;
  zo.chordal_error = eo.chordal_error;
  if (scope >= 0) zo.surface_curvature = scope == 1;
  const mg::size3d::SizeField3d field(g, es, zo);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.chordal_error = eo.chordal_error;
  so.surface_curvature = zo.surface_curvature;
  mg::surface::SurfaceResult sr = mg::surface::mesh_surfaces(g, es, field, so);
  EXPECT_TRUE(sr.ok) << sr.error;
  if (!sr.ok) return out;
  mg::Mesh& m = sr.mesh;
  const auto hf = [&field](const mg::Vec3& x) { return field.h(mg::csg::Vec3(x[0], x[1], x[2])); };
  const mg::front3d::VolumeResult vr = mg::front3d::mesh_volumes(m, hf);
  EXPECT_TRUE(vr.ok) << vr.error;
  if (!vr.ok) return out;
  mg::improve::improve_volume(m, hf);
  const mg::check::Report cr = mg::check::check_volume_mesh(m);
  EXPECT_TRUE(cr.ok) << cr.to_string();
  if (!cr.ok) return out;

  for (const mg::Tet& t : m.tets()) {
    out.mesh[t.domain] += mg::tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
    ++out.tets[t.domain];
  }
  for (const mg::Triangle& t : m.triangles()) {
    const mg::FaceDescriptor& f = m.face_descriptor(t.face);
    const mg::csg::Surface& s = g.surface(f.surface);
    const mg::Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
    double kappa = 0;
    for (const mg::Vec3& p : {a, b, c})
      kappa = std::max(kappa, mg::size3d::max_curvature(s, mg::csg::Vec3(p[0], p[1], p[2])));
    if (!(kappa > 1e-12)) continue;  // a plane: the triangle lies in it
    const double l = std::max({dist(a, b), dist(b, c), dist(c, a)});
    const double rho = l / std::sqrt(3.0), r = 1 / kappa;
    const double delta = rho < r ? r - std::sqrt(r * r - rho * rho) : rho;
    const double area = mg::triangle_area(a, b, c);
    for (int d : {f.domain_in, f.domain_out})
      if (d > 0) out.bound[d] += area * delta;
  }
  out.ok = true;
  return out;
}

enum class Shape { Convex, Any, ConvexHole };  // ConvexHole: the domain is a block minus a convex ball

struct Expect {
  int domain;
  double exact;
  Shape shape;
};

// Returns the relative error of the first expected domain (for the
// chordal-rule tests below).
double expect_volumes(const std::string& name, const mg::csg::Geometry& g, double h, const std::vector<Expect>& want,
                      double chordal_error = -1, int scope = -1) {
  SCOPED_TRACE(name);
  const DomainVolumes v = mesh_domains(g, h, chordal_error, scope);
  double first = 0;
  EXPECT_TRUE(v.ok);
  if (!v.ok) return 1;
  EXPECT_EQ(v.mesh.size(), want.size());
  for (const Expect& e : want) {
    EXPECT_TRUE(v.mesh.count(e.domain)) << "domain " << e.domain << " has no tets";
    if (!v.mesh.count(e.domain)) return 1;
    const double vm = v.mesh.at(e.domain);
    const double b = v.bound.count(e.domain) ? v.bound.at(e.domain) : 0.0;
    const double err = vm - e.exact;
    if (&e == &want.front()) first = err / e.exact;
    std::printf("  %s h %g domain %d: %lld tets, volume %.6f, exact %.6f, error %.4f (%.3f%%), bound %.4f "
                "(error/bound %.2f)\n",
                name.c_str(), h, e.domain, v.tets.at(e.domain), vm, e.exact, err, 100 * err / e.exact, b,
                b > 0 ? std::abs(err) / b : 0.0);
    // Rounding of the tet volumes: a few ulps per tet.
    const double eps = 1e-10 * e.exact;
    EXPECT_LE(std::abs(err), b + eps) << "domain " << e.domain;
    if (e.shape == Shape::Convex) {
      EXPECT_LE(vm, e.exact + eps) << "domain " << e.domain;
    } else if (e.shape == Shape::ConvexHole) {
      EXPECT_GE(vm, e.exact - eps) << "domain " << e.domain;
    }
  }
  return first;
}

mg::csg::Geometry file(const std::string& name) { return mg::csg::parse_file(kGeo + name); }
mg::csg::Geometry text(const std::string& geo, const std::string& name) { return mg::csg::parse_string(geo, name); }

}  // namespace

TEST(DomainVolume, CubeIsExact) {
  // Plane faces only: the bound is 0, the volume exact up to rounding.
  expect_volumes("cube.geo", file("cube.geo"), 4, {{1, 1000.0, Shape::Convex}});
}

TEST(DomainVolume, Cylinder) {
  // radius 5 between z = 0 and z = 20
  expect_volumes("cylinder_planes.geo", file("cylinder_planes.geo"), 4, {{1, kPi * 25 * 20, Shape::Convex}});
}

TEST(DomainVolume, Sphere) {
  expect_volumes("sphere r 5", text("algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n", "sphere.geo"), 2.5,
                 {{1, 4.0 / 3 * kPi * 125, Shape::Convex}});
}

TEST(DomainVolume, CutEllipsoid) {
  // Semi-axes a, b, c = 20, 10, 5 below the plane z = 2:
  // V = pi a b int_{-c}^{2} (1 - z^2 / c^2) dz = pi a b [z - z^3 / (3 c^2)]_{-5}^{2}.
  const double a = 20, b = 10, c = 5;
  auto F = [&](double z) { return z - z * z * z / (3 * c * c); };
  // The pointwise curvature scope: the surface scope (the default) makes
  // ~30000 tets here (SurfaceScopeEllipsoid below checks it).
  expect_volumes("ellipsoid.geo", file("ellipsoid.geo"), 5, {{1, kPi * a * b * (F(2) - F(-c)), Shape::Convex}}, -1,
                 0);
}

TEST(DomainVolume, Torus) {
  // V = 2 pi^2 R r^2, R = 10, r = 3 (not convex: no sign check).
  expect_volumes("torus.geo", file("torus.geo"), 4, {{1, 2 * kPi * kPi * 10 * 9, Shape::Any}});
}

TEST(DomainVolume, ConeFrustum) {
  // Radii 10 and 4, height 12: V = pi H (R^2 + R r + r^2) / 3.
  expect_volumes("cone.geo", file("cone.geo"), 4, {{1, kPi * 12 * (100 + 40 + 16) / 3, Shape::Convex}});
}

TEST(DomainVolume, BallInBlockBothDomains) {
  // examples/csg/ball_in_block.geo without the ball's -maxh=1 (which makes
  // ~10^4 tets): domain 1 the block [-10, 10]^3 minus the ball, domain 2 the
  // ball of radius 5. The interface triangles count for both bounds.
  const double ball = 4.0 / 3 * kPi * 125;
  expect_volumes("ball_in_block (no maxh)",
                 text("algebraic3d\nsolid block = orthobrick (-10, -10, -10; 10, 10, 10);\n"
                      "solid ball = sphere (0, 0, 0; 5);\nsolid rest = block and not ball;\ntlo rest;\ntlo ball;\n",
                      "ball_in_block_coarse.geo"),
                 3, {{1, 8000 - ball, Shape::ConvexHole}, {2, ball, Shape::Convex}});
}

// A union of two solids cut by the same two planes whose circles on the
// lower plane touch at a point (a cone frustum of radii 1, 0.5 and a
// cylinder of radius 0.8, height 2, touching at (1, 0, 0)): the touching
// crosspoint there splits both circles (csg/special_points.cpp), so the
// two faces on the plane meet at a vertex. Before it, the circles ran past
// the point unsplit and the surface mesh failed its own check (4 triangles
// on an edge; tilted, a boundary not closed). Netgen 6.2 stops without a
// mesh here (measured). V = pi 2 (1 + 0.5 + 0.25) / 3 + pi 0.64 2.
TEST(DomainVolume, UnionTouchingOnSharedPlane) {
  const std::string base =
      "algebraic3d\n"
      "solid a = cone (0, 0, 0; 1; 0, 0, 2; 0.5) and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 2; 0, 0, 1);\n"
      "solid b = cylinder (1.8, 0, 0; 1.8, 0, 2; 0.8) and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 2; 0, 0, 1);\n"
      "solid u0 = a or b;\n";
  const double exact = kPi * 2 * 1.75 / 3 + kPi * 0.64 * 2;
  expect_volumes("touching union", text(base + "solid u = u0;\ntlo u;\n", "touching.geo"), 0.3,
                 {{1, exact, Shape::Any}});
  expect_volumes("touching union, tilted",
                 text(base + "solid u = rotate (0, 0, 0; 0.3, 0.5, 0.4; u0);\ntlo u;\n", "touching_tilted.geo"), 0.3,
                 {{1, exact, Shape::Any}});
}

// A revolution whose profile has a concave arc (curve2d segment 3 with its
// middle control point): the rectangle 0 <= x <= 2, 1 <= y <= 2 whose top
// side is the arc from (2, 2) over (1, 1.5) to (0, 2), of the circle
// about (1, 4) of radius sqrt(5), turned about z. Pappus: V = 2 pi (3 -
// A_s y_s), A_s = 5/2 (t - sin t), t = 2 asin(1/sqrt(5)), the segment's
// centroid y_s = 4 - 4 sqrt(5) sin^3(t/2) / (3 (t - sin t)). Measured at h
// 0.2: ours +0.13 % (12834 tets), Netgen 6.2 +0.23 % (8756 tets; the
// curve's segments reversed, Netgen meshes clockwise curves only).
TEST(DomainVolume, RevolutionConcaveArc) {
  const double t = 2 * std::asin(1 / std::sqrt(5.0));
  const double seg = 2.5 * (t - std::sin(t));
  const double ys = 4 - 4 * std::sqrt(5.0) * std::pow(1 / std::sqrt(5.0), 3) / (3 * (t - std::sin(t)));
  const double exact = 2 * kPi * (3 - seg * ys);
  expect_volumes("revolution, concave arc",
                 text("algebraic3d\ncurve2d c = (5; 0, 1; 2, 1; 2, 2; 1, 1.5; 0, 2; 4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; "
                      "2, 5, 1);\nsolid r = revolution (0, 0, 0; 0, 0, 1; c);\ntlo r;\n",
                      "revolution_concave.geo"),
                 0.25, {{1, exact, Shape::Any}});
}

// Pappus' volume of a curve of rational quadratic splines (Netgen's middle
// weight |P0 P2| / sqrt(2 (|P0 P1|^2 + |P1 P2|^2))) from the axis back to
// it, closed along it, turned: pi |int r^2 du| along the splines, by
// 3-point Gauss-Legendre on 400 pieces of the parameter (converged to
// 1e-12 relative, far below the chordal bounds). Each spline {P0, P1, P2}
// as (u, r) pairs.
double spline_revolution_volume(const std::vector<std::array<double, 6>>& splines) {
  double sum = 0;
  for (const std::array<double, 6>& s : splines) {
    const double l0 = std::hypot(s[2] - s[0], s[3] - s[1]), l1 = std::hypot(s[4] - s[2], s[5] - s[3]);
    const double w = std::hypot(s[4] - s[0], s[5] - s[1]) / std::sqrt(2 * (l0 * l0 + l1 * l1));
    const int n = 400;
    const double gx[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double t = (i + 0.5 + 0.5 * gx[k]) / n;
        const double b0 = (1 - t) * (1 - t), b1 = 2 * w * t * (1 - t), b2 = t * t, D = b0 + b1 + b2;
        const double d0 = -2 * (1 - t), d1 = 2 * w * (1 - 2 * t), d2 = 2 * t, dD = d0 + d1 + d2;
        const double U = b0 * s[0] + b1 * s[2] + b2 * s[4], dU = d0 * s[0] + d1 * s[2] + d2 * s[4];
        const double r = (b0 * s[1] + b1 * s[3] + b2 * s[5]) / D, du = (dU * D - U * dD) / (D * D);
        sum += 0.5 * gw[k] / n * r * r * du;
      }
  }
  return kPi * std::abs(sum);
}

// One spline with a tip on the axis at both ends: one surface with two
// singular points (csg::Surface::apexes), each a special point whose face
// closes onto it by a fan, no edges. examples/csg/language/revolution_lens.geo
// (the circular arc from (0, 0) over (1, 1) to (2, 0), 45 degrees at both
// tips; pi (10/3 - pi) in closed form) and a lens of unequal legs (an
// elliptic arc from (0, 0) over (1, 1.5) to (4, 0): tips of 56.3 and 26.6
// degrees). Netgen 6.2 meshes neither at h 0.1 (0 tets; the circular one
// about x at h 0.05: 0.599833, 25724 tets).
TEST(DomainVolume, RevolutionLens) {
  const double lens = kPi * (10.0 / 3 - kPi);
  EXPECT_NEAR(spline_revolution_volume({{0, 0, 1, 1, 2, 0}}), lens, 1e-12);
  expect_volumes("revolution_lens.geo", file("language/revolution_lens.geo"), 0.1, {{1, lens, Shape::Convex}});
  expect_volumes("revolution, lens of unequal legs",
                 text("algebraic3d\ncurve2d c = (3; 0, 0; 1, 1.5; 4, 0; 1; 3, 1, 2, 3);\n"
                      "solid r = revolution (0, 0, 0; 1, 0, 0; c);\ntlo r;\n",
                      "revolution_lens_unequal.geo"),
                 0.2, {{1, spline_revolution_volume({{0, 0, 1, 1.5, 4, 0}}), Shape::Convex}});
}

// Two splines, each with a tip on the axis, meeting at a kink off it (a
// circle edge at (1.5, 1), the curve concave there): each surface has one
// apex. Netgen 6.2 meshes nothing at h 0.1, 0.2 and 0.3 (no point found).
TEST(DomainVolume, RevolutionTwoTipsKink) {
  expect_volumes("revolution, two tips and a kink",
                 text("algebraic3d\ncurve2d c = (5; 0, 0; 0.5, 1.2; 1.5, 1; 2.5, 1.2; 3, 0; 2; 3, 1, 2, 3; "
                      "3, 3, 4, 5);\nsolid r = revolution (0, 0, 0; 0, 0, 1; c);\ntlo r;\n",
                      "revolution_two_tips_kink.geo"),
                 0.2,
                 {{1, spline_revolution_volume({{0, 0, 0.5, 1.2, 1.5, 1}, {1.5, 1, 2.5, 1.2, 3, 0}}), Shape::Any}});
}

// The chordal rule (h <= sqrt(8 R delta), delta = chordal_error * h; see
// edges/subdivide.h) at the bench's h (bench/compare_peers_3d.py): the
// volume error of the cone frustum is no worse than Netgen 6.2's at the same
// h (-0.866 %, 1135 tets), which the radius rule alone did not reach
// (-1.106 %, 1715 tets; now -0.81 %, about 2200 tets).
TEST(DomainVolume, ChordalRuleConeNoWorseThanNetgen) {
  const double exact = kPi * 12 * (100 + 40 + 16) / 3;
  const double with = expect_volumes("cone.geo", file("cone.geo"), 2, {{1, exact, Shape::Convex}});
  const double without = expect_volumes("cone.geo (no chordal rule)", file("cone.geo"), 2,
                                        {{1, exact, Shape::Convex}}, 0.0);
  EXPECT_LE(std::abs(with), 0.00866);
  EXPECT_GT(std::abs(without), 0.00866);  // the rule makes the difference
}

// examples/csg/cylinder_planes.geo at its listed h 1 (R 5): Netgen 6.2 gives
// -0.513 % (11.8k tets, 31 segments per circle, measured 2026-12-13). With a
// chordal error of 0.025 the rule allows h 1.0 there, we also put 31
// segments on a circle and lose -0.519 %; the default 0.02 allows 0.89
// (35 segments) and gives about -0.41 % (13.3k tets).
TEST(DomainVolume, ChordalRuleCylinderListedHNoWorseThanNetgen) {
  const double exact = kPi * 25 * 20;
  const double with = expect_volumes("cylinder_planes.geo", file("cylinder_planes.geo"), 1,
                                     {{1, exact, Shape::Convex}});
  const double looser = expect_volumes("cylinder_planes.geo (chordal error 0.025)", file("cylinder_planes.geo"), 1,
                                       {{1, exact, Shape::Convex}}, 0.025);
  EXPECT_LE(std::abs(with), 0.00513);
  EXPECT_GT(std::abs(looser), 0.00513);  // the default's margin matters here
}

// The cut ellipsoid at h 2 with the pointwise curvature scope: the chordal
// rule takes the error from -1.26 % (4207 tets) to about -0.88 % (~5200).
TEST(DomainVolume, ChordalRuleEllipsoidPointScope) {
  const double a = 20, b = 10, c = 5;
  auto F = [&](double z) { return z - z * z * z / (3 * c * c); };
  const double exact = kPi * a * b * (F(2) - F(-c));
  const double with = expect_volumes("ellipsoid.geo (point scope)", file("ellipsoid.geo"), 2,
                                     {{1, exact, Shape::Convex}}, -1, 0);
  EXPECT_LE(std::abs(with), 0.0100);
}

// The curvature scope "surface" (size3d::SizeOptions::surface_curvature,
// the default): the elliptic cylinder (semi-axes 6 and 3, radius 1.5 at the
// x tips) at h 1 is no worse than Netgen 6.2 (-0.386 %, 4214 tets; ours
// about -0.36 %, ~5200 tets), which the pointwise scope is not (-0.49 %).
TEST(DomainVolume, SurfaceScopeEllipticCylinderNoWorseThanNetgen) {
  const double exact = 144 * kPi;  // pi 6 3 (4 + 4)
  const double surface = expect_volumes("elliptic_cylinder.geo", file("elliptic_cylinder.geo"), 1,
                                        {{1, exact, Shape::Convex}}, -1, 1);
  const double point = expect_volumes("elliptic_cylinder.geo (point scope)", file("elliptic_cylinder.geo"), 1,
                                      {{1, exact, Shape::Convex}}, -1, 0);
  EXPECT_LE(std::abs(surface), 0.00386);
  EXPECT_GT(std::abs(point), 0.00386);
}

// The cut ellipsoid at h 2 with the surface scope: the tips' radius 1.25
// sets h 0.625 on the whole ellipsoid, as in Netgen 6.2 (-0.1866 %, 23089
// tets; ours -0.1862 %, ~30000 tets: a tie, so the bound here is 0.25 %,
// five times below the pointwise scope's -1.26 % before the chordal rule).
TEST(DomainVolumeSlow, SurfaceScopeEllipsoid) {
  const double a = 20, b = 10, c = 5;
  auto F = [&](double z) { return z - z * z * z / (3 * c * c); };
  const double exact = kPi * a * b * (F(2) - F(-c));
  const double with = expect_volumes("ellipsoid.geo", file("ellipsoid.geo"), 2, {{1, exact, Shape::Convex}}, -1, 1);
  EXPECT_LE(std::abs(with), 0.0025);
}

// Netgen 6.2 at the same h (python3-netgen, default options, measured
// 2026-12-13 beside our run of this test; relative error of the domain
// volume, ours | Netgen, and the tet counts; ours with the chordal rule at
// its default 0.025 and the default curvature scope, before both in brackets):
//   cube.geo h 4               0        (732)                  | 0        (734)
//   cylinder_planes.geo h 4   -2.00%   (1260) [-2.98%,  588]   | -2.89%   (354)
//   sphere r 5 h 2.5          -3.90%    (746) [-9.10%,  240]   | -8.43%   (126)
//   ellipsoid.geo h 5         -1.64%   (2842) [-1.64%, 2878]   | -0.19% (22626: Netgen refines the tips far more)
//     (point scope; the default surface scope: -0.186 %, 29693 tets)
//   torus.geo h 4             -3.29%   (3336) [-3.29%, 3190]   | -8.22%  (1473)
//   cone.geo h 4              -1.79%    (696) [-2.84%,  389]   | -3.15%   (277; "plain" written "plane" for Netgen)
//   ball_in_block h 3, block  +0.32%   (3183) [+0.64%, 2317]   | +0.59%  (1207)
//                      ball   -4.57%    (565) [-9.10%,  196]   | -8.41%   (126)
// So: within the bound everywhere; better than Netgen except on the cut
// ellipsoid with the point scope (Netgen's uniform refinement to the tips'
// radius; the surface scope ties it, see SurfaceScopeEllipsoid above).
