// check_surface_mesh on several threads (issue 18): the degenerate-triangle
// test in blocks of triangles and the intersection test in blocks of grid
// cells, each block's findings reported in block order, so the report is
// that of one thread, problem for problem, on meshes of several blocks.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>

#include "check/mesh_check.h"

namespace mg {
namespace {

// The surface of the unit cube, n x n squares per side, two triangles
// each, oriented outward (domain 1 inside): 12 n^2 triangles.
Mesh cube_surface(int n) {
  Mesh m(3);
  FaceDescriptor fd;
  fd.domain_in = 1;
  fd.domain_out = 0;
  m.add_face_descriptor(fd);
  std::map<std::array<int, 3>, Index> id;
  auto point = [&](std::array<int, 3> g) {
    auto it = id.find(g);
    if (it != id.end()) return it->second;
    const Index p = m.add_point({double(g[0]) / n, double(g[1]) / n, double(g[2]) / n});
    id.emplace(g, p);
    return p;
  };
  // Per side: the fixed axis and its value, and axes u, v with u x v outward.
  const int sides[6][4] = {{2, 0, 1, 0}, {2, 1, 0, 1}, {1, 0, 0, 2}, {1, 1, 2, 0}, {0, 0, 2, 1}, {0, 1, 1, 2}};
  for (const auto& sd : sides)
    for (int s = 0; s < n; ++s)
      for (int t = 0; t < n; ++t) {
        auto at = [&](int a, int b) {
          std::array<int, 3> g{};
          g[size_t(sd[0])] = sd[1] * n;
          g[size_t(sd[2])] = a;
          g[size_t(sd[3])] = b;
          return point(g);
        };
        const Index p00 = at(s, t), p10 = at(s + 1, t), p11 = at(s + 1, t + 1), p01 = at(s, t + 1);
        m.add_triangle({{p00, p10, p11}, 0});
        m.add_triangle({{p00, p11, p01}, 0});
      }
  return m;
}

check::Report run(const Mesh& m, int threads) {
  check::Options opt;
  opt.threads = threads;
  opt.max_problems = 100000;  // every problem listed: the whole order is compared
  return check::check_surface_mesh(m, opt);
}

TEST(SurfaceCheckThreads, ValidSurfaceIsValidForAnyThreadCount) {
  const Mesh m = cube_surface(60);
  ASSERT_EQ(m.num_triangles(), 43200);  // 3 blocks of 16,384 triangles, cells in several blocks of 4,096
  for (int threads : {1, 2, 3}) {
    const check::Report r = run(m, threads);
    EXPECT_TRUE(r.ok) << threads << ": " << r.to_string();
  }
}

TEST(SurfaceCheckThreads, SameCrossingsInTheSameOrderForAnyThreadCount) {
  Mesh m = cube_surface(60);
  // Small tets of domain 2 through the cube's sides at three places far apart.
  FaceDescriptor fd;
  fd.domain_in = 2;
  fd.domain_out = 0;
  const Index face = m.add_face_descriptor(fd);
  for (const Vec3& c : {Vec3{0.31, 0.52, 1.0}, Vec3{0.0, 0.47, 0.63}, Vec3{0.78, 0.0, 0.22}}) {
    const Index a = m.add_point({c[0] - 0.05, c[1] - 0.05, c[2] - 0.05});
    const Index b = m.add_point({c[0] + 0.05, c[1] - 0.05, c[2] - 0.05});
    const Index d = m.add_point({c[0], c[1] + 0.05, c[2] - 0.05});
    const Index e = m.add_point({c[0], c[1], c[2] + 0.05});
    for (const std::array<Index, 3>& t : {std::array<Index, 3>{a, d, b}, {a, b, e}, {b, d, e}, {d, a, e}})
      m.add_triangle({t, face});
  }
  const check::Report one = run(m, 1);
  ASSERT_FALSE(one.ok);
  int crossings = 0;
  for (const check::Problem& p : one.problems) crossings += p.what.rfind("surface triangles intersect", 0) == 0;
  EXPECT_GE(crossings, 6);  // each tet crosses several cube triangles
  for (int threads : {2, 3}) {
    const check::Report r = run(m, threads);
    EXPECT_EQ(r.num_problems, one.num_problems) << threads;
    EXPECT_EQ(r.to_string(), one.to_string()) << threads;
  }
}

TEST(SurfaceCheckThreads, SameDegenerateTrianglesForAnyThreadCount) {
  Mesh m = cube_surface(60);
  for (Index t : {Index(5), Index(20000), Index(43199)}) m.triangle(t).v[1] = m.triangle(t).v[0];
  const check::Report one = run(m, 1);
  ASSERT_FALSE(one.ok);
  int degenerate = 0;
  for (const check::Problem& p : one.problems) degenerate += p.what == "degenerate surface triangle";
  EXPECT_EQ(degenerate, 3);
  for (int threads : {2, 3}) {
    const check::Report r = run(m, threads);
    EXPECT_EQ(r.to_string(), one.to_string()) << threads;
  }
}

}  // namespace
}  // namespace mg
