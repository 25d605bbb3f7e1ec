// The surface improver (issue 5, "Surface improvement"; paper, section 7 on
// the surfaces of section 5.1): min angle and functional improve, points
// stay on their surfaces, fixed points do not move, nothing flips, the
// surface stays a closed oriented manifold without intersections, the area
// stays close to the exact one and the triangle count is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "check/mesh_check.h"
#include "improve/surface_data.h"
#include "improve/surface_improve.h"
#include "mesh/element_quality.h"
#include "surface_test_meshes.h"

namespace mg::improve {
namespace {

using namespace test;

double min_angle(const Mesh& m) {
  double a = 180;
  for (const Triangle& t : m.triangles()) {
    const auto ang = triangle_angles(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]));
    a = std::min({a, ang[0], ang[1], ang[2]});
  }
  return a;
}

// Every triangle's normal points along the surface normal at its centroid.
void expect_no_flip(const Mesh& m, const FaceProjector& proj) {
  for (Index t = 0; t < m.num_triangles(); ++t) {
    const Triangle& tr = m.triangle(t);
    const Vec3 &a = m.point(tr.v[0]), &b = m.point(tr.v[1]), &c = m.point(tr.v[2]);
    const Vec3 n = surf::cross(surf::sub(b, a), surf::sub(c, a));
    Vec3 g{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    const Vec3 ns = proj(tr.face, g);
    ASSERT_GT(surf::dot(n, ns) / surf::norm(n), 0.0) << "triangle " << t;
  }
}

// Every edge is used by at most two triangles, in opposite directions.
void expect_manifold(const Mesh& m) {
  std::map<std::pair<Index, Index>, int> dir;
  for (const Triangle& t : m.triangles()) {
    ASSERT_TRUE(t.v[0] != t.v[1] && t.v[1] != t.v[2] && t.v[0] != t.v[2]);
    for (int k = 0; k < 3; ++k) {
      const Index a = t.v[size_t(k)], b = t.v[size_t((k + 1) % 3)];
      ASSERT_EQ((dir[{a, b}]++), 0) << "edge " << a << "-" << b << " used twice in one direction";
    }
  }
}

struct Outcome {
  Mesh before, after;
  SurfaceImproveStats st;
};

Outcome run(Mesh m, const std::vector<char>& fixed, const FaceProjector& proj, const SurfaceImproveOptions& o = {}) {
  Outcome r;
  r.before = m;
  const double h = mean_edge(m);
  r.st = improve_surface(m, fixed, proj, [h](const Vec3&) { return h; }, o);
  r.after = std::move(m);
  std::printf("  min angle %.2f -> %.2f, err %.1f -> %.1f, valence defect %lld -> %lld, normal cos %.3f -> %.3f, %lld swaps, %lld moves\n",
              r.st.min_angle_before, r.st.min_angle_after, r.st.functional_before, r.st.functional_after,
              r.st.valence_defect_before, r.st.valence_defect_after, r.st.min_normal_cos_before,
              r.st.min_normal_cos_after, r.st.swaps, r.st.moves);
  return r;
}

// Common assertions; dist(p) = distance of p from its surface.
template <class Dist>
void expect_sound(const Outcome& r, const std::vector<char>& fixed, const FaceProjector& proj, Dist&& dist,
                  bool closed) {
  ASSERT_EQ(r.after.num_triangles(), r.before.num_triangles());
  ASSERT_EQ(r.after.num_points(), r.before.num_points());
  std::map<Index, int> per_face_before, per_face_after;
  for (const Triangle& t : r.before.triangles()) per_face_before[t.face]++;
  for (const Triangle& t : r.after.triangles()) per_face_after[t.face]++;
  EXPECT_EQ(per_face_before, per_face_after);
  for (Index p = 0; p < r.after.num_points(); ++p) {
    if (fixed.size() > size_t(p) && fixed[size_t(p)]) {
      EXPECT_EQ(r.after.point(p), r.before.point(p)) << "fixed point " << p << " moved";
    } else if (r.after.point(p) != r.before.point(p)) {
      EXPECT_LT(dist(r.after.point(p)), 1e-12) << "point " << p << " left its surface";
    }
  }
  expect_no_flip(r.after, proj);
  expect_manifold(r.after);
  if (closed) {
    const check::Report rep = check::check_surface_mesh(r.after);
    EXPECT_TRUE(rep.ok) << rep.to_string();
  }
  // Segments are never swapped away: every segment stays a triangle edge.
  std::set<std::pair<Index, Index>> edges;
  for (const Triangle& t : r.after.triangles())
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t.v[size_t(k)], t.v[size_t((k + 1) % 3)]));
  for (const Segment& s : r.after.segments()) EXPECT_TRUE(edges.count(std::minmax(s.v[0], s.v[1])));
}

double sphere_dist(const Vec3& p) { return std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0); }

TEST(SurfaceImprove, IcosphereInputIsOutwardAndValid) {
  const Mesh m = icosphere(2);
  EXPECT_EQ(m.num_triangles(), 320);
  const check::Report rep = check::check_surface_mesh(m);
  EXPECT_TRUE(rep.ok) << rep.to_string();
}

TEST(SurfaceImprove, PerturbedIcosphere) {
  Mesh m = icosphere(4);  // 5120 triangles
  const FaceProjector proj = sphere_projector(1.0);
  perturb(m, {}, proj, 0.3 * mean_edge(m));
  ASSERT_TRUE(check::check_surface_mesh(m).ok);
  const Outcome r = run(m, {}, proj);
  expect_sound(r, {}, proj, sphere_dist, true);
  EXPECT_LT(r.st.min_angle_before, 20.0);
  EXPECT_GT(r.st.min_angle_after, 42.0);
  EXPECT_NEAR(r.st.min_angle_after, min_angle(r.after), 1e-9);
  EXPECT_LT(r.st.functional_after, r.st.functional_before);
  EXPECT_GT(r.st.moves, 0);
  const double exact = 4 * M_PI;
  EXPECT_NEAR(surface_area(r.after), exact, 0.01 * exact);
  EXPECT_NEAR(surface_area(r.after), surface_area(r.before), 0.002 * exact);
}

TEST(SurfaceImprove, SphereWithEquatorFaceBoundary) {
  std::vector<char> fixed;
  Mesh m = octasphere(4, fixed);  // 2048 triangles, two faces
  const FaceProjector proj = sphere_projector(1.0);
  perturb(m, fixed, proj, 0.3 * mean_edge(m));
  ASSERT_TRUE(check::check_surface_mesh(m).ok);
  const Outcome r = run(m, fixed, proj);
  expect_sound(r, fixed, proj, sphere_dist, true);
  // The equator stays a chain of edges between the two faces.
  for (const Triangle& t : r.after.triangles()) {
    double z = 0;
    for (Index v : t.v) z += r.after.point(v)[2];
    EXPECT_EQ(t.face, z > 0 ? 0 : 1);
  }
  EXPECT_GT(r.st.min_angle_after, r.st.min_angle_before + 5);
  EXPECT_GT(r.st.min_angle_after, 36.0);
  EXPECT_LT(r.st.functional_after, r.st.functional_before);
}

TEST(SurfaceImprove, TorusUnionJackValenceSwaps) {
  const double big = 3, small = 1;
  Mesh m = torus(60, 20, big, small, true);
  const FaceProjector proj = torus_projector(big, small);
  perturb(m, {}, proj, 0.2 * mean_edge(m));
  ASSERT_TRUE(check::check_surface_mesh(m).ok);
  const Outcome r = run(m, {}, proj);
  auto dist = [&](const Vec3& p) { return std::abs(std::hypot(std::hypot(p[0], p[1]) - big, p[2]) - small); };
  expect_sound(r, {}, proj, dist, true);
  EXPECT_GT(r.st.swaps, 0);
  EXPECT_LT(r.st.valence_defect_after, r.st.valence_defect_before / 4);
  EXPECT_GT(r.st.min_angle_after, 35.0);
  EXPECT_LT(r.st.functional_after, r.st.functional_before);
  const double exact = 4 * M_PI * M_PI * big * small;
  EXPECT_NEAR(surface_area(r.after), exact, 0.01 * exact);
}

// A strong perturbation leaves near-degenerate triangles (1.4 degrees here)
// that moves alone do not repair (they stay below 5 degrees): the swaps
// must work on slivers, whose own normals are unreliable.
TEST(SurfaceImprove, TorusWithSlivers) {
  const double big = 3, small = 1;
  Mesh m = torus(60, 20, big, small, false);
  const FaceProjector proj = torus_projector(big, small);
  perturb(m, {}, proj, 0.29 * mean_edge(m), 9);
  ASSERT_TRUE(check::check_surface_mesh(m).ok) << check::check_surface_mesh(m).to_string();
  auto dist = [&](const Vec3& p) { return std::abs(std::hypot(std::hypot(p[0], p[1]) - big, p[2]) - small); };
  SurfaceImproveOptions moves_only;
  moves_only.swap = false;
  const Outcome a = run(m, {}, proj, moves_only);
  const Outcome r = run(m, {}, proj);
  expect_sound(r, {}, proj, dist, true);
  EXPECT_LT(r.st.min_angle_before, 2.0);
  EXPECT_LT(a.st.min_angle_after, 10.0);
  EXPECT_GT(r.st.min_angle_after, 34.0);
}

TEST(SurfaceImprove, CylinderWithFixedRims) {
  std::vector<char> fixed;
  Mesh m = cylinder(40, 12, 1.0, 2.0, true, fixed);
  const FaceProjector proj = cylinder_projector(1.0);
  perturb(m, fixed, proj, 0.2 * mean_edge(m));
  const Outcome r = run(m, fixed, proj);
  auto dist = [](const Vec3& p) { return std::abs(std::hypot(p[0], p[1]) - 1.0); };
  expect_sound(r, fixed, proj, dist, false);
  for (Index p = 0; p < r.after.num_points(); ++p) {
    EXPECT_GE(r.after.point(p)[2], 0.0);
    EXPECT_LE(r.after.point(p)[2], 2.0);
  }
  EXPECT_GT(r.st.swaps, 0);
  EXPECT_GT(r.st.min_angle_after, 38.0);
  EXPECT_LT(r.st.functional_after, r.st.functional_before);
}

TEST(SurfaceImprove, EachStepAloneKeepsTheRules) {
  const double big = 3, small = 1;
  Mesh m = torus(40, 14, big, small, true);  // valences 4 and 8: work for the swaps
  const FaceProjector proj = torus_projector(big, small);
  perturb(m, {}, proj, 0.25 * mean_edge(m), 3);
  ASSERT_TRUE(check::check_surface_mesh(m).ok);
  auto dist = [&](const Vec3& p) { return std::abs(std::hypot(std::hypot(p[0], p[1]) - big, p[2]) - small); };
  for (const char* seq : {"v", "a", "l", "o", "m", "lalala"}) {
    SurfaceImproveOptions o;
    o.sequence = seq;
    o.sweeps = 2;
    const Outcome r = run(m, {}, proj, o);
    SCOPED_TRACE(seq);
    expect_sound(r, {}, proj, dist, true);
    EXPECT_GT(r.st.swaps + r.st.moves, 0);
    if (seq[0] == 'v') { EXPECT_LT(r.st.valence_defect_after, r.st.valence_defect_before); }
    if (seq[0] == 'a') { EXPECT_GT(r.st.min_angle_after, r.st.min_angle_before); }
    if (seq[0] == 'o') { EXPECT_LT(r.st.functional_after, r.st.functional_before); }
    if (seq[0] == 'm') { EXPECT_GT(r.st.min_angle_after, r.st.min_angle_before); }
  }
}

TEST(SurfaceImprove, SwitchedOffDoesNothing) {
  Mesh m = icosphere(2);
  const FaceProjector proj = sphere_projector(1.0);
  perturb(m, {}, proj, 0.3 * mean_edge(m));
  SurfaceImproveOptions o;
  o.smooth = o.swap = false;
  const Outcome r = run(m, {}, proj, o);
  EXPECT_EQ(r.st.moves + r.st.swaps, 0);
  for (Index p = 0; p < m.num_points(); ++p) EXPECT_EQ(r.after.point(p), m.point(p));
}

// Hostile: very coarse spheres (the icosahedron itself, 80 triangles) with
// strong perturbations: nothing flips, folds or intersects.
TEST(SurfaceImprove, CoarseSphereNeverFlips) {
  for (int levels : {0, 1}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      Mesh m = icosphere(levels);
      const FaceProjector proj = sphere_projector(1.0);
      perturb(m, {}, proj, 0.35 * mean_edge(m), seed);
      if (!check::check_surface_mesh(m).ok) continue;  // input already broken
      SurfaceImproveOptions o;
      o.sweeps = 5;
      const Outcome r = run(m, {}, proj, o);
      SCOPED_TRACE("levels " + std::to_string(levels) + " seed " + std::to_string(seed));
      expect_sound(r, {}, proj, sphere_dist, true);
      EXPECT_GE(r.st.min_angle_after, r.st.min_angle_before - 1e-9);
    }
  }
}

}  // namespace
}  // namespace mg::improve

namespace mg::improve {
namespace {

using namespace test;

// No triangles, and points used by no triangle: nothing moves, no crash.
TEST(SurfaceImprove, EmptyMeshAndStrayPoints) {
  Mesh empty(3);
  const SurfaceImproveStats st0 = improve_surface(empty, {}, sphere_projector(1.0), [](const Vec3&) { return 1.0; });
  EXPECT_EQ(st0.moves + st0.swaps, 0);
  Mesh m = icosphere(2);
  const FaceProjector proj = sphere_projector(1.0);
  perturb(m, {}, proj, 0.3 * mean_edge(m));
  const Index stray = m.add_point({5, 5, 5});
  const SurfaceImproveStats st = improve_surface(m, {}, proj, [](const Vec3&) { return 0.3; });
  EXPECT_GT(st.moves, 0);
  EXPECT_EQ(m.point(stray), (Vec3{5, 5, 5}));
  EXPECT_TRUE(check::check_surface_mesh(m).ok);
}

}  // namespace
}  // namespace mg::improve
