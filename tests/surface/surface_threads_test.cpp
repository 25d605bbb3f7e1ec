// The surface stage's faces on several threads (issue 18, surface/face_jobs.h):
// each face on its own point list, merged in face order, so the surface
// mesh, its point numbers and the stage's counters are those of one
// thread, and the triangle limit stops the stage with the same error at
// the same face and front segment for any thread count. The meshes are
// the improved ones, whose point moves run by face on the threads too
// (improve/surface_smooth.h).
#include <gtest/gtest.h>

#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "surface/mesh_surfaces.h"

namespace {

using mg::surface::SurfaceResult;

const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";

struct Input {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
};

Input input(const std::string& file, double h) {
  Input in;
  in.g = mg::csg::parse_file(kGeo + file);
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(in.g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  in.es = mg::edges::find_edges(in.g, sp, eo);
  return in;
}

SurfaceResult run(const Input& in, double h, int threads, long long max_triangles = 0) {
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.threads = threads;
  so.max_triangles = max_triangles;
  so.limit_why = " (test)";
  return mg::surface::mesh_surfaces(in.g, in.es, so);
}

// Everything of the two results, bit for bit.
void expect_same(const SurfaceResult& a, const SurfaceResult& b, const std::string& what) {
  EXPECT_EQ(a.ok, b.ok) << what;
  EXPECT_EQ(a.error, b.error) << what;
  const mg::Mesh &m = a.mesh, &n = b.mesh;
  ASSERT_EQ(m.num_points(), n.num_points()) << what;
  for (mg::Index p = 0; p < m.num_points(); ++p)
    ASSERT_TRUE(m.point(p) == n.point(p)) << what << ": point " << p;
  EXPECT_EQ(a.point_kind, b.point_kind) << what;
  ASSERT_EQ(m.num_triangles(), n.num_triangles()) << what;
  for (mg::Index t = 0; t < m.num_triangles(); ++t) {
    ASSERT_EQ(m.triangle(t).v, n.triangle(t).v) << what << ": triangle " << t;
    ASSERT_EQ(m.triangle(t).face, n.triangle(t).face) << what << ": triangle " << t;
  }
  ASSERT_EQ(m.num_segments(), n.num_segments()) << what;
  for (mg::Index s = 0; s < m.num_segments(); ++s) EXPECT_EQ(m.segment(s).v, n.segment(s).v) << what;
  EXPECT_EQ(m.num_face_descriptors(), n.num_face_descriptors()) << what;
  EXPECT_EQ(m.identifications.size(), n.identifications.size()) << what;
  const mg::surface::SurfaceStats &s = a.stats, &t = b.stats;
  EXPECT_EQ(s.steps, t.steps) << what;
  EXPECT_EQ(s.applied, t.applied) << what;
  EXPECT_EQ(s.class_raises, t.class_raises) << what;
  EXPECT_EQ(s.repairs, t.repairs) << what;
  EXPECT_EQ(s.last_resort, t.last_resort) << what;
  EXPECT_EQ(s.tree_visits, t.tree_visits) << what;
  EXPECT_EQ(s.gathered, t.gathered) << what;
  EXPECT_EQ(s.highest_class, t.highest_class) << what;
  EXPECT_EQ(s.coverage_samples, t.coverage_samples) << what;
  // (With threads the missed-piece check and the angles before run on a
  // copy of the mesh beside the improvement.)
  EXPECT_EQ(s.min_angle_before, t.min_angle_before) << what;
  EXPECT_EQ(s.improved, t.improved) << what;
  EXPECT_EQ(s.min_angle, t.min_angle) << what;
}

// Faces of every kind: p3's 40 faces (planes and spheres cut by each
// other), seeded closed surfaces (ball_in_block's ball), cone apexes
// (revolution_cone), the images of identify periodic, a sheet.
TEST(SurfaceThreads, SameMeshAndCountersForAnyThreadCount) {
  const struct {
    const char* file;
    double h;
  } cases[] = {{"p3_cubespheres.geo", 8},        {"ball_in_block.geo", 2},       {"language/revolution_cone.geo", 0.3},
               {"language/periodic.geo", 0.3}, {"language/sheet_inside.geo", 0.4}, {"two_cylinders.geo", 2}};
  for (const auto& c : cases) {
    const Input in = input(c.file, c.h);
    const SurfaceResult one = run(in, c.h, 1);
    ASSERT_TRUE(one.ok) << c.file << ": " << one.error;
    ASSERT_GT(one.mesh.num_face_descriptors(), 1) << c.file;
    EXPECT_TRUE(one.stats.improved) << c.file;
    EXPECT_GT(one.stats.coverage_samples, 0) << c.file;
    for (int threads : {2, 3}) expect_same(one, run(in, c.h, threads), std::string(c.file) + ", threads " + std::to_string(threads));
  }
  const SurfaceResult p3 = run(input("p3_cubespheres.geo", 8), 8, 1);
  EXPECT_EQ(p3.mesh.num_face_descriptors(), 8);  // six planes, two spheres: enough for 3 threads to interleave
}

// The limit counts the triangles of the faces before (in face order): a
// limit at half the mesh stops it in a middle face, whose own triangles
// alone stay below the limit; a limit below every face's count stops it at
// the first face, although the faces run side by side all fail too.
TEST(SurfaceThreads, TriangleLimitGivesTheSameErrorForAnyThreadCount) {
  const Input in = input("p3_cubespheres.geo", 8);
  const SurfaceResult whole = run(in, 8, 1);
  ASSERT_TRUE(whole.ok) << whole.error;
  const long long n = whole.mesh.num_triangles();
  for (long long limit : {n / 2, 10LL}) {
    const SurfaceResult one = run(in, 8, 1, limit);
    ASSERT_FALSE(one.ok) << limit;
    EXPECT_NE(one.error.find("more than " + std::to_string(limit) + " surface triangles (test)"), std::string::npos)
        << one.error;
    if (limit == 10) {
      EXPECT_EQ(one.error.rfind("face 0 ", 0), 0u) << one.error;
    } else {
      EXPECT_EQ(one.error.find("face 0 "), std::string::npos) << one.error;
    }
    for (int threads : {2, 3}) {
      const SurfaceResult r = run(in, 8, threads, limit);
      expect_same(one, r, "limit " + std::to_string(limit) + ", threads " + std::to_string(threads));
    }
  }
}

}  // namespace
