// polyhedron (csg/polyhedron.h): the solid tree built from its face planes
// classifies points exactly as the winding number of its triangles does,
// for the convex tetrahedron and the non-convex L-shaped prism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "csg/parse.h"
#include "csg/polyhedron.h"

namespace {
const std::string kFile = std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/polyhedron.geo";
}

TEST(Polyhedron, TreeClassifiesLikeTheWindingNumber) {
  const mg::csg::Geometry g = mg::csg::parse_file(kFile);
  ASSERT_EQ(g.tlos.size(), 2u);
  // The L-prism has 8 face planes (the 4 bottom and 4 top triangles share
  // one plane each), the tetrahedron 4; of both, no other surfaces.
  EXPECT_EQ(g.surfaces_of(g.tlos[0].node).size(), 8u);
  EXPECT_EQ(g.surfaces_of(g.tlos[1].node).size(), 4u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 4.5);
  int inside[2] = {0, 0};
  for (int i = 0; i < 20000; ++i) {
    const mg::csg::Vec3 x(u(rng), u(rng) * 0.6, u(rng) * 0.4);
    // L-prism: inside iff in [0,2]x[0,2]x[0,1] and not in (1,2]x(1,2].
    const bool in_l = x.x() > 0 && x.x() < 2 && x.y() > 0 && x.y() < 2 && x.z() > 0 && x.z() < 1 &&
                      !(x.x() > 1 && x.y() > 1);
    const bool in_t = x.x() > 3 && x.y() > 0 && x.z() > 0 && (x.x() - 3) + x.y() + x.z() < 1;
    EXPECT_EQ(g.inside(g.tlos[0].node, x) == mg::csg::Tri::Yes, in_l) << x.transpose();
    EXPECT_EQ(g.inside(g.tlos[1].node, x) == mg::csg::Tri::Yes, in_t) << x.transpose();
    inside[0] += in_l;
    inside[1] += in_t;
  }
  EXPECT_GT(inside[0], 500);
  EXPECT_GT(inside[1], 20);
}

TEST(Polyhedron, WindingNumberOfTheTetrahedron) {
  const std::vector<mg::csg::Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}};
  EXPECT_NEAR(mg::csg::winding_number(p, t, {0.1, 0.1, 0.1}), 1.0, 1e-12);
  EXPECT_NEAR(mg::csg::winding_number(p, t, {1, 1, 1}), 0.0, 1e-12);
  const mg::csg::PolyhedronSolid s = mg::csg::make_polyhedron(p, t);
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(s.planes.size(), 4u);
}

// A prism over a five-pointed star (five reflex edges; top and bottom each
// ten coplanar triangles): the tree against point-in-polygon.
TEST(Polyhedron, StarPrismClassifiesExactly) {
  const int m = 10;
  const double H = 0.7;
  std::vector<std::array<double, 2>> poly;
  for (int k = 0; k < m; ++k) {
    const double a = M_PI * k / 5, r = k % 2 ? 0.4 : 1.0;
    poly.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::string text = "algebraic3d\nsolid s = polyhedron (";
  char buf[160];
  for (int z = 0; z < 2; ++z)
    for (const auto& p : poly) {
      std::snprintf(buf, sizeof buf, "%.17g, %.17g, %g; ", p[0], p[1], z * H);
      text += buf;
    }
  text += "0, 0, 0; 0, 0, 0.7;";
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    std::snprintf(buf, sizeof buf, "; %d, %d, %d; %d, %d, %d; %d, %d, %d; %d, %d, %d", 2 * m + 1, j + 1, i + 1,
                  2 * m + 2, i + 1 + m, j + 1 + m, i + 1, j + 1, j + 1 + m, i + 1, j + 1 + m, i + 1 + m);
    text += buf;
  }
  text += ");\ntlo s;\n";
  const mg::csg::Geometry g = mg::csg::parse_string(text, "star.geo");
  EXPECT_EQ(g.surfaces_of(g.tlos[0].node).size(), 12u);  // 10 sides, top, bottom
  auto in_polygon = [&](double x, double y) {
    bool in = false;
    for (int i = 0, j = m - 1; i < m; j = i++)
      if ((poly[i][1] > y) != (poly[j][1] > y) &&
          x < (poly[j][0] - poly[i][0]) * (y - poly[i][1]) / (poly[j][1] - poly[i][1]) + poly[i][0])
        in = !in;
    return in;
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.1, 1.1);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const mg::csg::Vec3 x(u(rng), u(rng), 0.5 * (u(rng) + 1.1) * 0.8 - 0.05);
    const bool in = x.z() > 0 && x.z() < H && in_polygon(x.x(), x.y());
    EXPECT_EQ(g.inside(g.tlos[0].node, x) == mg::csg::Tri::Yes, in) << x.transpose();
    inside += in;
  }
  EXPECT_GT(inside, 2000);
}
