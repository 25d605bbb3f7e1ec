// check_tet_mesh on several threads (issue 18): blocks of tets, then of
// points, each with its own problems, taken in block order, so the report
// is that of one thread, problem for problem, on meshes of several blocks.
#include <gtest/gtest.h>

#include <utility>

#include "check/mesh_check.h"
#include "mesh/mesh_samples.h"

namespace mg {
namespace {

check::Report run(const Mesh& m, int threads) {
  check::Options opt;
  opt.threads = threads;
  opt.max_problems = 100000;  // every problem listed: the whole order is compared
  return check::check_tet_mesh(m, opt);
}

TEST(CheckThreads, ValidMeshIsValidForAnyThreadCount) {
  const Mesh m = samples::grid_cube(30, 0.1);
  ASSERT_EQ(m.num_tets(), 162000);  // 5 blocks of 32,768 tets; 29,791 points: 4 of 8,192
  for (int threads : {1, 2, 3, 8}) {
    const check::Report r = run(m, threads);
    EXPECT_TRUE(r.ok) << threads << ": " << r.to_string();
  }
}

TEST(CheckThreads, SameProblemsInTheSameOrderForAnyThreadCount) {
  Mesh m = samples::grid_cube(30, 0.1);
  // Inverted tets in several blocks (each also overlaps its neighbours and
  // leaves faces unmatched), and surface triangles gone.
  for (Index t : {Index(5), Index(40000), Index(81234), Index(161999)}) std::swap(m.tet(t).v[0], m.tet(t).v[1]);
  Mesh broken(3);
  for (const Vec3& p : m.points()) broken.add_point(p);
  for (Index i = 0; i < m.num_face_descriptors(); ++i) broken.add_face_descriptor(m.face_descriptor(i));
  for (const Tet& t : m.tets()) broken.add_tet(t);
  for (Index i = 0; i < m.num_triangles(); ++i)
    if (i % 997 != 3) broken.add_triangle(m.triangle(i));
  const check::Report one = run(broken, 1);
  ASSERT_FALSE(one.ok);
  ASSERT_GT(one.num_problems, 20);
  int inverted = 0;
  for (const check::Problem& p : one.problems) inverted += p.what == "inverted tet";
  EXPECT_EQ(inverted, 4);
  for (int threads : {2, 3, 8}) {
    const check::Report r = run(broken, threads);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.num_problems, one.num_problems) << threads;
    EXPECT_EQ(r.to_string(), one.to_string()) << threads;
  }
  // With the list cut short, the first problems are the same ones.
  check::Options opt;
  opt.max_problems = 3;
  const std::string first = check::check_tet_mesh(broken, opt).to_string();
  opt.threads = 3;
  EXPECT_EQ(check::check_tet_mesh(broken, opt).to_string(), first);
}

}  // namespace
}  // namespace mg
