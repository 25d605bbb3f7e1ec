// The torus factor (`--torus-factor`, README "Tori"): on a torus the radius
// rule is h <= r / (curvature safety x factor), r / 4 at factor 2, and on
// every other surface h <= radius / curvature safety as before; factor 1
// (the default) is the old rule.
//
// The volume bound it gives: a tube of minor radius r (area 4 pi^2 R r,
// volume 2 pi^2 R r^2) meshed by near-equilateral triangles of edge l with
// their corners on it misses about area x mean sag; the linear interpolant
// of u = x^2 / (2 r) (the tube's section; the other curvature is at most
// 1 / (R - r) and is neglected) over a triangle of edges e_i deviates from
// it by (1 / (2 r)) (1 / 12) sum e_i,x^2 = l^2 / (16 r) on average, so the
// relative volume error is 2 l^2 / (16 r^2) = (l / r)^2 / 8: 3.1 % at l = r / 2
// (the old rule; measured 3.2 %), 0.78 % at r / 4.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg_mesh.h"
#include "mesh/element_quality.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
// Seed 91's torus of the random sweep (bench/random_csg_sweep.py) at its h.
constexpr double kR = 1.642892, kr = 0.562617, kH = 1.632711;

std::string torus_geo(double R, double r) {
  return "algebraic3d\nsolid t = torus (0, 0, 0; 0, 0, 1; " + std::to_string(R) + "; " + std::to_string(r) +
         ");\ntlo t;\n";
}

double h_on_surface(const mg::csg::Geometry& g, const mg::csg::Vec3& p, double factor) {
  const mg::edges::EdgeSet es;
  mg::size3d::SizeOptions opt;
  opt.maxh = kH;
  opt.torus_factor = factor;
  const mg::size3d::SizeField3d f(g, es, opt);
  EXPECT_LT(std::abs(g.surface(0).value(p)), 1e-9);
  return f.h_on_face(p, 0, 1, 0);
}

}  // namespace

TEST(TorusSize, RadiusRuleUsesTheTorusFactor) {
  const mg::csg::Geometry g = mg::csg::parse_string(torus_geo(kR, kr), "torus.geo");
  // Outer and inner equator, and the top: the largest curvature is the
  // tube's 1 / r everywhere (R > 2 r); the chordal rule's sqrt(8 0.02 h r)
  // = 0.38 is larger.
  for (const mg::csg::Vec3& p : {mg::csg::Vec3(kR + kr, 0, 0), mg::csg::Vec3(0, kR - kr, 0), mg::csg::Vec3(-kR, 0, kr)}) {
    EXPECT_NEAR(h_on_surface(g, p, mg::edges::kDefaultTorusFactor), kr / (2 * mg::edges::kDefaultTorusFactor), 1e-6)
        << p.transpose();
    EXPECT_NEAR(h_on_surface(g, p, 2.5), kr / 5, 1e-6) << p.transpose();
    EXPECT_NEAR(h_on_surface(g, p, 2), kr / 4, 1e-6) << p.transpose();
    EXPECT_NEAR(h_on_surface(g, p, 1), kr / 2, 1e-6) << p.transpose();
  }
}

TEST(TorusSize, OtherSurfacesKeepTheRadiusRule) {
  // A sphere of the tube's radius: r / 2 whatever the torus factor.
  const mg::csg::Geometry g =
      mg::csg::parse_string("algebraic3d\nsolid s = sphere (0, 0, 0; " + std::to_string(kr) + ");\ntlo s;\n", "s.geo");
  EXPECT_NEAR(h_on_surface(g, mg::csg::Vec3(kr, 0, 0), 4), kr / 2, 1e-6);
}

TEST(TorusSize, VolumeErrorAndCountFollowTheRule) {
  const mg::csg::Geometry g = mg::csg::parse_string(torus_geo(kR, kr), "torus.geo");
  constexpr double kFactor = 2;
  const mg::test::Meshed m = mg::test::mesh_geometry(g, "seed 91 torus", kH, kFactor);
  ASSERT_TRUE(m.vol.ok);
  ASSERT_TRUE(m.report.ok);
  double vol = 0;
  for (const mg::Tet& t : m.mesh.tets())
    vol += mg::tet_volume(m.mesh.point(t.v[0]), m.mesh.point(t.v[1]), m.mesh.point(t.v[2]), m.mesh.point(t.v[3]));
  const double exact = 2 * kPi * kPi * kR * kr * kr;
  const double h = kr / (2 * kFactor);
  const double predicted = (h / kr) * (h / kr) / 8;
  const double err = (exact - vol) / exact;
  std::printf("  torus volume %.6f exact %.6f error %.3f%% (rule: %.3f%%), %zu triangles, %lld tets\n", vol, exact,
              100 * err, 100 * predicted, m.mesh.triangles().size(), m.q.tets);
  // Inscribed in a convex section: the mesh lies inside the tube.
  EXPECT_GT(err, 0);
  // Edges up to ~1.2 h: within 1.5 x the rule's 0.78 % (the old r / 2:
  // 3.2 %).
  EXPECT_LT(err, 1.5 * predicted);
  // Counts: triangles of the tube's area at edge h (equilateral: area
  // sqrt(3) / 4 h^2); tets of its volume at h^3 / (6 sqrt 2) each (regular)
  // with h between the surface's and the largest the grading 0.3 allows
  // at the tube's core, h + 0.3 r.
  const double area = 4 * kPi * kPi * kR * kr;
  const double tris = area / (std::sqrt(3.0) / 4 * h * h);
  EXPECT_GT(static_cast<double>(m.mesh.triangles().size()), 0.7 * tris);
  EXPECT_LT(static_cast<double>(m.mesh.triangles().size()), 2.0 * tris);
  auto regular = [&](double l) { return exact / (l * l * l / (6 * std::sqrt(2.0))); };
  EXPECT_GT(static_cast<double>(m.q.tets), regular(h + 0.3 * kr));
  EXPECT_LT(static_cast<double>(m.q.tets), 1.5 * regular(h));
}
