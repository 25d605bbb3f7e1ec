// Prisms and quads (identify closesurfaces) in the checker: the split rule
// of mesh/prism_split.h gives three positive tets for every numbering of a
// positive prism, and the checker finds an inverted prism and a bent quad.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include "check/mesh_check.h"
#include "mesh/prism_split.h"

namespace {

double det(const mg::Mesh& m, const std::array<mg::Index, 4>& t) {
  const mg::Vec3 &a = m.point(t[0]), &b = m.point(t[1]), &c = m.point(t[2]), &d = m.point(t[3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

const mg::Vec3 kCorner[6] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};

// One right prism with its closed boundary: 2 triangles, 3 quads.
mg::Mesh one_prism() {
  mg::Mesh m(3);
  for (const mg::Vec3& p : kCorner) m.add_point(p);
  m.add_face_descriptor({0, 1, 1, 0});
  m.add_prism({{0, 1, 2, 3, 4, 5}, 1});
  m.add_triangle({{0, 2, 1}, 0, 0});
  m.add_triangle({{3, 4, 5}, 0, 0});
  m.add_quad({{0, 1, 4, 3}, 0});
  m.add_quad({{1, 2, 5, 4}, 0});
  m.add_quad({{2, 0, 3, 5}, 0});
  return m;
}

}  // namespace

TEST(PrismSplit, EveryNumberingGivesThreePositiveTets) {
  std::array<int, 6> perm{0, 1, 2, 3, 4, 5};
  int n = 0;
  do {
    // Corner k of the prism is point perm[k] of the mesh.
    mg::Mesh m(3);
    std::array<mg::Vec3, 6> at{};
    for (int k = 0; k < 6; ++k) at[size_t(perm[size_t(k)])] = kCorner[k];
    for (const mg::Vec3& p : at) m.add_point(p);
    const std::array<mg::Index, 6> v{perm[0], perm[1], perm[2], perm[3], perm[4], perm[5]};
    double vol = 0;
    const auto tets = mg::split_prism(v);
    for (const auto& t : tets) {
      EXPECT_GT(det(m, t), 0);
      vol += det(m, t) / 6;
    }
    EXPECT_NEAR(vol, 0.5, 1e-15);
    // The sides are cut as split_quad cuts them (so a neighbour sharing a
    // side, prism or two triangles, conforms): each side's two triangles
    // are faces of the tets.
    static const int kSides[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
    for (const auto& side : kSides) {
      const std::array<mg::Index, 4> q{v[size_t(side[0])], v[size_t(side[1])], v[size_t(side[2])], v[size_t(side[3])]};
      for (auto tri : mg::split_quad(q)) {
        std::sort(tri.begin(), tri.end());
        bool found = false;
        for (const auto& t : tets)
          for (int skip = 0; skip < 4 && !found; ++skip) {
            std::array<mg::Index, 3> f{};
            for (int k = 0, j = 0; k < 4; ++k)
              if (k != skip) f[size_t(j++)] = t[size_t(k)];
            std::sort(f.begin(), f.end());
            found = f == tri;
          }
        EXPECT_TRUE(found);
      }
    }
    ++n;
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_EQ(n, 720);
}

TEST(PrismSplit, QuadCutFromItsSmallestVertex) {
  const auto t = mg::split_quad({7, 3, 9, 5});
  EXPECT_EQ(t[0], (std::array<mg::Index, 3>{3, 9, 5}));
  EXPECT_EQ(t[1], (std::array<mg::Index, 3>{3, 5, 7}));
}

TEST(PrismCheck, ValidPrismPasses) {
  const mg::Mesh m = one_prism();
  const mg::check::Report r = mg::check::check_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
}

TEST(PrismCheck, InvertedPrismIsFound) {
  mg::Mesh m = one_prism();
  mg::Mesh bad(3);
  for (const mg::Vec3& p : m.points()) bad.add_point(p);
  bad.add_face_descriptor(m.face_descriptor(0));
  for (const mg::Triangle& t : m.triangles()) bad.add_triangle(t);
  for (const mg::Quad& q : m.quads()) bad.add_quad(q);
  bad.add_prism({{0, 2, 1, 3, 5, 4}, 1});  // the same prism turned inside out
  const mg::check::Report r = mg::check::check_volume_mesh(bad);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.to_string().find("inverted tet"), std::string::npos) << r.to_string();
  EXPECT_NE(r.to_string().find("checked as their split"), std::string::npos) << r.to_string();
}

TEST(PrismCheck, BentQuadIsFound) {
  mg::Mesh m = one_prism();
  m.point(4)[1] = 0.2;  // e off the plane y = 0 of quad (a, b, e, d)
  const mg::check::Report r = mg::check::check_surface_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.to_string().find("quad not planar"), std::string::npos) << r.to_string();
}
