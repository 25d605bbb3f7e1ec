// A thin box wall (random_csg seed 1: a box minus a box leaving a wall of
// 0.0052 of the model's size against h 1.5) through surface and volume: a
// face across the wall takes the flat tet before the grown star's search
// next to a place that needed one (front3d/domain_mesher.cpp): the failed
// searches, each costing more than all the rule steps around it, are few.
#include <gtest/gtest.h>

#include "csg_mesh.h"

namespace {

TEST(CsgThinWall, FlatTetsBeforeTheGrownStarAcrossAWall) {
  const char* text =
      "algebraic3d\n"
      "solid m = orthobrick (-4, -4, -4; 4, 4, 4) and not orthobrick (-1.743571, -2.267157, -0.815125; "
      "3.256429, 2.732843, 3.947400);\n"
      "tlo m;\n";
  const mg::test::Meshed r =
      mg::test::mesh_geometry(mg::csg::parse_string(text, "thin_wall.geo"), "thin_wall", 1.495139);
  ASSERT_TRUE(r.vol.ok);
  EXPECT_TRUE(r.report.ok);
  const auto& s = r.vol.stats;
  EXPECT_GT(s.flat_tets, 20);  // the wall is there: flat tets across it
  // Most flat tets come without a failed search first (before: 92 failed
  // searches for 147 flat tets; now 14 for 153).
  EXPECT_LE(5 * s.failed_fills, s.flat_tets) << "flat tets " << s.flat_tets << ", repairs " << s.repairs;
}

}  // namespace
