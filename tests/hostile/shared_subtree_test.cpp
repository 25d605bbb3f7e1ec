// Solids that refer to one solid twice (issue 9, hostile input): s_k =
// s_{k-1} and s_{k-1} (alternating with or) over 60 levels is a DAG of 61
// named solids whose tree has 2^60 leaves. Every walk over a solid tree
// (localisation to a box, section 3.1.1; the point test; the copies of
// local trees) must visit each node once. Regression: `mesher FILE --stage
// edges` on such a file did not finish (localize and inside recursed once
// per path). The bound is by construction: a work counter
// (csg::dag_node_visits) must stay linear in the number of nodes.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../app/run_mesher.h"
#include "csg/dag_eval.h"
#include "csg/localize.h"
#include "csg/parse.h"

namespace {

using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;

constexpr int kLevels = 60;
const char* const kBase = "orthobrick(0, 0, 0; 1, 1, 1) and sphere(0, 0, 0; 1.3)";

// The base solid alone (levels = 0) or under `levels` shared levels.
std::string dag_geo(int levels) {
  std::string t = "algebraic3d\nsolid s0 = " + std::string(kBase) + ";\n";
  for (int i = 1; i <= levels; ++i)
    t += "solid s" + std::to_string(i) + " = s" + std::to_string(i - 1) + (i % 2 ? " and s" : " or s") +
         std::to_string(i - 1) + ";\n";
  return t + "tlo s" + std::to_string(levels) + ";\n";
}

TEST(SharedSubtrees, LocalizeAndInsideVisitEachNodeOnce) {
  const mg::csg::Geometry g = mg::csg::parse_string(dag_geo(kLevels), "dag.geo");
  ASSERT_EQ(g.tlos.size(), 1u);
  const int root = g.tlos[0].node;
  const std::uint64_t n = g.nodes.size();
  ASSERT_LT(n, 200u);  // 7 primitives, their ands, one node per level

  // A box around the corner (1, 1, 1) (outside the sphere of radius 1.3:
  // |(1,1,1)| = 1.73) that the sphere crosses: the local tree keeps the
  // sphere and the planes x = 1, y = 1, z = 1.
  const mg::csg::Box box(mg::csg::Vec3(0.7, 0.7, 0.7), mg::csg::Vec3(1.1, 1.1, 1.1));
  std::uint64_t before = mg::csg::dag_node_visits();
  const mg::csg::LocalModel m = mg::csg::localize(g, g.nodes, root, box);
  EXPECT_LE(mg::csg::dag_node_visits() - before, n);
  ASSERT_EQ(m.state, mg::csg::Tri::Maybe);
  EXPECT_LE(m.nodes.size(), n);  // shared nodes stay shared in the copy
  EXPECT_EQ(m.surfaces().size(), 4u);

  // Localised again (the bisection's sub-boxes): linear in the local tree.
  before = mg::csg::dag_node_visits();
  const mg::csg::LocalModel sub = mg::csg::localize(g, m, box.child(0));
  EXPECT_LE(mg::csg::dag_node_visits() - before, m.nodes.size());
  EXPECT_LE(sub.nodes.size(), m.nodes.size());

  // Point tests give the base solid's answer with one visit per node.
  const mg::csg::Geometry base = mg::csg::parse_string(dag_geo(0), "base.geo");
  for (const mg::csg::Vec3& x : {mg::csg::Vec3(0.5, 0.5, 0.5), mg::csg::Vec3(0.9, 0.9, 0.9),
                                 mg::csg::Vec3(-0.1, 0.5, 0.5), mg::csg::Vec3(1, 0.5, 0.5)}) {
    before = mg::csg::dag_node_visits();
    const mg::csg::Tri t = g.inside(root, x);
    EXPECT_LE(mg::csg::dag_node_visits() - before, n);
    EXPECT_EQ(t, base.inside(base.tlos[0].node, x)) << x.transpose();
  }
  // The local tree agrees with the whole one inside its box.
  for (const mg::csg::Vec3& x : {mg::csg::Vec3(0.75, 0.75, 0.75), mg::csg::Vec3(0.9, 0.9, 0.9),
                                 mg::csg::Vec3(1.05, 0.75, 0.72), mg::csg::Vec3(0.8, 0.8, 0.71)}) {
    before = mg::csg::dag_node_visits();
    EXPECT_EQ(mg::csg::inside(g, m, x), g.inside(root, x)) << x.transpose();
    EXPECT_LE(mg::csg::dag_node_visits() - before, n + m.nodes.size());
  }
  EXPECT_EQ(g.inside(root, mg::csg::Vec3(0.5, 0.5, 0.5)), mg::csg::Tri::Yes);
  EXPECT_EQ(g.inside(root, mg::csg::Vec3(0.95, 0.95, 0.95)), mg::csg::Tri::No);  // outside the sphere
}

// The mesher on the 60-level file gives byte for byte the files of the base
// solid alone: the edge stage (the case that hung) and the volume mesh.
TEST(SharedSubtrees, MesherGivesTheBaseSolidsMesh) {
  const auto geo = [](const std::string& name, int levels) {
    const auto p = tmp(name + ".geo");
    std::ofstream(p) << dag_geo(levels);
    return p.string();
  };
  const std::string dag = geo("dag60", kLevels), base = geo("dag0", 0);
  for (const char* stage : {"edges", "volume"}) {
    const std::string ext = std::string(stage) == "edges" ? ".vtu" : ".vol";
    const std::string a = tmp(std::string("dag60_") + stage + ext).string(),
                      b = tmp(std::string("dag0_") + stage + ext).string();
    const Result r = mesher(dag + " -h 0.4 --stage " + stage + " -q -o " + a);
    ASSERT_EQ(r.status, 0) << stage << ": " << r.err;
    const Result s = mesher(base + " -h 0.4 --stage " + stage + " -q -o " + b);
    ASSERT_EQ(s.status, 0) << stage << ": " << s.err;
    const std::string ta = mesher_test::slurp(a), tb = mesher_test::slurp(b);
    EXPECT_GT(ta.size(), 100u) << stage;
    EXPECT_EQ(ta, tb) << stage;
  }
}

}  // namespace
