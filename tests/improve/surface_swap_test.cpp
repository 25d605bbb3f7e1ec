// Edge swaps on surfaces (surface_swap.h): what they must never do.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "check/mesh_check.h"
#include "improve/surface_data.h"
#include "improve/surface_improve.h"
#include "improve/surface_swap.h"
#include "surface_test_meshes.h"

namespace mg::improve {
namespace {

using namespace test;

SurfaceImproveStats run_seq(Mesh& m, const std::vector<char>& fixed, const FaceProjector& proj, const char* seq,
                            int sweeps = 3) {
  SurfaceImproveOptions o;
  o.sequence = seq;
  o.sweeps = sweeps;
  return improve_surface(m, fixed, proj, [](const Vec3&) { return 1.0; }, o);
}

// The tetrahedron: every swap would create an edge that exists already (two
// triangles on the same three points), so none may happen.
TEST(SurfaceSwap, TetrahedronHasNoLegalSwap) {
  Mesh m(3);
  m.add_face_descriptor({1, 1, 1, 0});
  const double s = 1 / std::sqrt(3.0);
  m.add_point({s, s, s}), m.add_point({s, -s, -s}), m.add_point({-s, s, -s}), m.add_point({-s, -s, s});
  for (const auto& t : {std::array<Index, 3>{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}) m.add_triangle({t, 0, 0});
  ASSERT_TRUE(check::check_surface_mesh(m).ok) << check::check_surface_mesh(m).to_string();
  SurfaceImproveOptions o;
  o.max_swap_gap = 1e9;  // allow any crease: only the topology forbids
  o.sequence = "va";
  o.angle_swap_valence_guard = 60;
  const Mesh before = m;
  const SurfaceImproveStats st = improve_surface(m, {}, sphere_projector(1.0), [](const Vec3&) { return 1.0; }, o);
  EXPECT_EQ(st.swaps, 0);
  for (Index t = 0; t < m.num_triangles(); ++t) EXPECT_EQ(m.triangle(t).v, before.triangle(t).v);
}

// A cube made of 6 x 2 x 2 squares with alternating diagonals, all one
// face, all points fixed: swaps may flip diagonals inside a side, never
// across a cube edge (a 90 degree crease: the quadrilateral is far from planar).
TEST(SurfaceSwap, NeverAcrossACrease) {
  Mesh m(3);
  m.add_face_descriptor({1, 1, 1, 0});
  std::map<std::array<long, 3>, Index> id;
  auto point = [&](const Vec3& p) {
    const std::array<long, 3> key{std::lround(p[0] * 4), std::lround(p[1] * 4), std::lround(p[2] * 4)};
    auto it = id.find(key);
    if (it != id.end()) return it->second;
    return id[key] = m.add_point(p);
  };
  const int n = 4;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            Vec3 p{0, 0, 0};
            p[size_t(axis)] = side;
            p[size_t(u)] = -1 + 2.0 * a / n;
            p[size_t(v)] = -1 + 2.0 * b / n;
            return point(p);
          };
          Index q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          if (side < 0) std::swap(q[1], q[3]);  // outward
          if ((i + j) % 2 == 0) {
            m.add_triangle({{q[0], q[1], q[2]}, 0, 0});
            m.add_triangle({{q[0], q[2], q[3]}, 0, 0});
          } else {
            m.add_triangle({{q[0], q[1], q[3]}, 0, 0});
            m.add_triangle({{q[1], q[2], q[3]}, 0, 0});
          }
        }
    }
  ASSERT_TRUE(check::check_surface_mesh(m).ok) << check::check_surface_mesh(m).to_string();
  // The normal of the side a point lies on (edge points: one of them).
  const FaceProjector proj = [](int, Vec3& p) {
    int a = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(p[size_t(i)]) > std::abs(p[size_t(a)])) a = i;
    Vec3 nrm{0, 0, 0};
    nrm[size_t(a)] = p[size_t(a)] > 0 ? 1 : -1;
    return nrm;
  };
  const std::vector<char> fixed(size_t(m.num_points()), 1);
  const SurfaceImproveStats st = run_seq(m, fixed, proj, "va");
  EXPECT_GT(st.swaps, 0);  // inside the sides there is work
  EXPECT_LT(st.valence_defect_after, st.valence_defect_before);
  for (const Triangle& t : m.triangles()) {
    bool on_one_side = false;
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0})
        on_one_side |= m.point(t.v[0])[size_t(axis)] == side && m.point(t.v[1])[size_t(axis)] == side &&
                       m.point(t.v[2])[size_t(axis)] == side;
    EXPECT_TRUE(on_one_side);
  }
  EXPECT_TRUE(check::check_surface_mesh(m).ok);
}

// Faces assigned in patches: the edges between two faces stay exactly the
// same, and each face keeps its triangle count.
TEST(SurfaceSwap, FaceBoundariesStay) {
  Mesh m = torus(48, 16, 3, 1, true);
  for (Index t = 0; t < m.num_triangles(); ++t) {
    const Vec3& p = m.point(m.triangle(t).v[0]);
    m.triangle(t).face = (std::atan2(p[1], p[0]) > 0) ? 0 : 1;
  }
  m.add_face_descriptor({2, 2, 1, 0});
  const FaceProjector proj = torus_projector(3, 1);
  perturb(m, {}, proj, 0.2 * mean_edge(m));
  auto face_edges = [](const Mesh& x) {
    std::map<std::pair<Index, Index>, std::set<Index>> faces;
    for (const Triangle& t : x.triangles())
      for (int k = 0; k < 3; ++k) faces[std::minmax(t.v[size_t(k)], t.v[size_t((k + 1) % 3)])].insert(t.face);
    std::set<std::pair<Index, Index>> between;
    for (const auto& [e, f] : faces)
      if (f.size() > 1) between.insert(e);
    return between;
  };
  const auto before = face_edges(m);
  ASSERT_FALSE(before.empty());
  const SurfaceImproveStats st = run_seq(m, {}, proj, "vaom");
  EXPECT_GT(st.swaps, 0);
  EXPECT_EQ(face_edges(m), before);
  EXPECT_TRUE(check::check_surface_mesh(m).ok);
}

// The valence counts the passes keep equal those of the swapped mesh.
TEST(SurfaceSwap, ValenceCountsStayCurrent) {
  Mesh m = torus(40, 14, 3, 1, true);
  const FaceProjector proj = torus_projector(3, 1);
  perturb(m, {}, proj, 0.2 * mean_edge(m));
  SurfaceData d = surface_data(m, {}, proj);
  SurfaceTopology topo = build_surface_topology(d);
  SurfaceValence val = surface_valence(d);
  const SurfaceSwapRules r{0.1, 0.8, std::sin(25 * M_PI / 180), std::sin(20 * M_PI / 180)};
  long long n = surface_swap_valence_pass(d, topo, val, r);
  n += surface_swap_angle_pass(d, topo, val, r);
  n += surface_swap_valence_pass(d, topo, val, r);
  EXPECT_GT(n, 0);
  SurfaceValence fresh = surface_valence(d);
  for (Index p = 0; p < d.num_points(); ++p) EXPECT_EQ(val.count_of(p, 0), fresh.count_of(p, 0)) << p;
  // The neighbours kept by the swaps equal freshly built ones.
  EXPECT_EQ(topo.nbr, build_surface_topology(d).nbr);
}

}  // namespace
}  // namespace mg::improve

namespace mg::improve {
namespace {

using namespace test;

// Two spheres of one face touching at one shared point (a non-manifold
// vertex, two fans): that point never moves, no swap touches it, and every
// edge stays shared by exactly two triangles.
TEST(SurfaceSwap, NonManifoldVertexLeftAlone) {
  Mesh a = icosphere(3);
  const Index touch = 0;  // becomes the shared point
  const Vec3 c0{0, 0, 0};
  const Vec3 tp = a.point(touch);
  const Vec3 c1{2 * tp[0], 2 * tp[1], 2 * tp[2]};  // second sphere's centre: touches at tp
  Mesh b = icosphere(3);
  const Index na = a.num_points();
  std::vector<Index> map(size_t(b.num_points()));
  for (Index p = 0; p < b.num_points(); ++p) {
    // b moved by c1: its point -tp lands on tp.
    const Vec3& q = b.point(p);
    const Vec3 r{c1[0] + q[0], c1[1] + q[1], c1[2] + q[2]};
    const bool at_touch = std::abs(r[0] - tp[0]) + std::abs(r[1] - tp[1]) + std::abs(r[2] - tp[2]) < 1e-12;
    map[size_t(p)] = at_touch ? touch : a.add_point(r);
  }
  ASSERT_EQ(a.num_points(), na + b.num_points() - 1);
  for (const Triangle& t : b.triangles()) a.add_triangle({{map[size_t(t.v[0])], map[size_t(t.v[1])], map[size_t(t.v[2])]}, 0, 0});
  const FaceProjector proj = [c0, c1](int, Vec3& p) {
    const double d0 = std::hypot(p[0] - c0[0], p[1] - c0[1], p[2] - c0[2]);
    const double d1 = std::hypot(p[0] - c1[0], p[1] - c1[1], p[2] - c1[2]);
    const Vec3& c = std::abs(d0 - 1) <= std::abs(d1 - 1) ? c0 : c1;
    const double l = std::min(d0, d1) == d0 ? d0 : d1;
    const Vec3 n{(p[0] - c[0]) / l, (p[1] - c[1]) / l, (p[2] - c[2]) / l};
    p = {c[0] + n[0], c[1] + n[1], c[2] + n[2]};
    return n;
  };
  std::vector<char> fixed;  // nothing fixed: the rule must come from the topology
  Mesh m = a;
  // Perturb all but the touching point, so there is work everywhere.
  std::vector<char> keep(size_t(m.num_points()), 0);
  keep[size_t(touch)] = 1;
  perturb(m, keep, proj, 0.3 * mean_edge(m), 5);
  const SurfaceData d = surface_data(m, fixed, proj);
  EXPECT_FALSE(d.one_fan[size_t(touch)]);
  EXPECT_FALSE(d.movable[size_t(touch)]);
  std::vector<std::array<Index, 3>> star_before;
  for (const Triangle& t : m.triangles())
    if (t.v[0] == touch || t.v[1] == touch || t.v[2] == touch) star_before.push_back(t.v);
  const Vec3 p_before = m.point(touch);
  const SurfaceImproveStats st = improve_surface(m, fixed, proj, [](const Vec3&) { return 0.3; });
  EXPECT_GT(st.swaps, 0);
  EXPECT_GT(st.min_angle_after, st.min_angle_before);
  EXPECT_EQ(m.point(touch), p_before);
  std::vector<std::array<Index, 3>> star_after;
  for (const Triangle& t : m.triangles())
    if (t.v[0] == touch || t.v[1] == touch || t.v[2] == touch) star_after.push_back(t.v);
  EXPECT_EQ(star_after, star_before);
  std::map<std::pair<Index, Index>, int> uses;
  for (const Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) uses[std::minmax(t.v[size_t(k)], t.v[size_t((k + 1) % 3)])]++;
  for (const auto& [e, n] : uses) EXPECT_EQ(n, 2) << e.first << "-" << e.second;
}

}  // namespace
}  // namespace mg::improve
