// polyhedron (csg/polyhedron.h): the solid tree built from its face planes
// classifies points exactly as the winding number of its triangles does,
// for the convex tetrahedron and the non-convex L-shaped prism.
#include <gtest/gtest.h>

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
