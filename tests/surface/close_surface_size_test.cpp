// The close-surface size (size3d::SizeOptions::close_surfaces, issue 19,
// random seed 29): two faces with no edge between them, a gap d across, get
// h = sqrt(2 d / kappa) where a face's chords sag towards the other, so the
// triangles of the two cannot cross; gaps whose chords sag away, and planes,
// are left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "check/mesh_check.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace {

using mg::csg::Vec3;

struct Field {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
  mg::size3d::SizeField3d on, off;
};

std::unique_ptr<Field> fields(const std::string& text, double h) {
  auto p = std::make_unique<Field>();
  p->g = mg::csg::parse_string(text, "close.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(p->g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  p->es = mg::edges::find_edges(p->g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = h;
  p->on = mg::size3d::SizeField3d(p->g, p->es, zo);
  zo.close_surfaces = false;
  p->off = mg::size3d::SizeField3d(p->g, p->es, zo);
  return p;
}

// Random seed 29: a ball of radius R = 4.085572 with a spherical cavity of
// radius 2.046061 whose bottom is d = 0.0159 above the ball's, at h 1.285.
const char* kSeed29 =
    "algebraic3d\nsolid m = sphere (0, 0, 0; 4.085572) and not sphere (0, 0, -2.023609; 2.046061);\ntlo m;\n";
constexpr double kR = 4.085572, kGap = 4.085572 - (2.023609 + 2.046061), kH = 1.28514;

}  // namespace

TEST(CloseSurfaceSize, CavityNearItsSphereGetsTheGapsSize) {
  const auto f = fields(kSeed29, kH);
  // At the bottom, across the gap: about sqrt(2 d R) (0.36), up to the
  // face samples' spacing (a grid cell, 0.36: one sample 0.15 off, graded).
  const Vec3 bottom(0, 0, -kR);
  const double want = std::sqrt(2 * kGap * kR);
  const double on = f->on.h(bottom), off = f->off.h(bottom);
  EXPECT_LT(on, 1.25 * want) << "want about " << want;
  EXPECT_GT(on, 0.9 * want);
  // Without the rule: the chordal rule's h (graded), whose triangles deviate
  // from the sphere by up to h^2 / (6 R) (circumradius h / sqrt 3), more
  // than the gap there (the triangles crossed).
  EXPECT_GT(off * off / (6 * kR), kGap) << off;
  // With it, a triangle of edge `on` stays within half the gap.
  EXPECT_LT(on * on / (6 * kR), kGap / 2) << on;
  // Far from the gap (the top of the ball) nothing changes.
  EXPECT_EQ(f->on.h(Vec3(0, 0, kR)), f->off.h(Vec3(0, 0, kR)));
  EXPECT_EQ(f->on.h(Vec3(kR, 0, 0)), f->off.h(Vec3(kR, 0, 0)));
  // And the surface mesh is valid (it failed the intersection check).
  mg::surface::SurfaceOptions so;
  so.maxh = kH;
  const mg::surface::SurfaceResult r = mg::surface::mesh_surfaces(f->g, f->es, f->on, so);
  ASSERT_TRUE(r.ok) << r.error;
  const mg::check::Report rep = mg::check::check_surface_mesh(r.mesh);
  EXPECT_TRUE(rep.ok) << rep.to_string();
}

// Gaps the rule leaves alone: a cavity near a box face (the cavity's chords
// sag into the cavity, away from the face; the plane does not sag), a ball
// beside a box, and two balls near each other (each one's chords sag into
// itself). The fields are the same with and without the rule.
TEST(CloseSurfaceSize, GapsWhoseChordsSagAwayAreUntouched) {
  for (const char* text :
       {"algebraic3d\nsolid m = orthobrick (-3, -3, -3; 3, 3, 1) and not sphere (0, 0, 0; 0.99);\ntlo m;\n",
        "algebraic3d\nsolid m = orthobrick (-3, -3, -3; 3, 3, -1.01) or sphere (0, 0, 0; 1);\ntlo m;\n",
        "algebraic3d\nsolid m = sphere (0, 0, 0; 1) or sphere (2.01, 0, 0; 1);\ntlo m;\n"}) {
    SCOPED_TRACE(text);
    const auto f = fields(text, 0.8);
    for (double x = -1.5; x <= 1.5; x += 0.25)
      for (double z = -1.5; z <= 1.5; z += 0.25) {
        const Vec3 p(x, 0.01, z);
        EXPECT_EQ(f->on.h(p), f->off.h(p)) << x << " " << z;
      }
  }
}

// Random seed 117: a cavity 0.0132 from its ball's wall at h 1.40. With the
// chordal rule off the gap's size is the close-surface rule's alone (0.34
// at the narrowest place). The ball's face, which has no edges, starts its
// front there (SizeField3d::close_surface_start); from its box's corner
// the front closed its last hole at the gap with triangles of edge 0.7,
// which sagged across the gap into the cavity's (the surface check failed).
TEST(CloseSurfaceSize, ClosedFaceStartsAtTheNarrowestGap) {
  const char* text =
      "algebraic3d\nsolid m = sphere (0, 0, 0; 4.399601) and not sphere (1.281218, 0.462526, -1.993406; "
      "1.972027);\ntlo m;\n";
  const double h = 1.401654, R = 4.399601;
  const Vec3 c(1.281218, 0.462526, -1.993406);
  const Vec3 narrowest = R * c.normalized();
  auto p = std::make_unique<Field>();
  p->g = mg::csg::parse_string(text, "close.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(p->g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  eo.chordal_error = 0;
  p->es = mg::edges::find_edges(p->g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = h;
  zo.chordal_error = 0;
  const mg::size3d::SizeField3d field(p->g, p->es, zo);
  // On the ball (surface 0), within a face sample's spacing of the gap's
  // narrowest place; none on the cavity (its chords sag away from the gap).
  Vec3 x;
  ASSERT_TRUE(field.close_surface_start(0, &x));
  EXPECT_LT((x - narrowest).norm(), 0.25);
  EXPECT_NEAR(x.norm(), R, 1e-9);
  EXPECT_FALSE(field.close_surface_start(1, &x));
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.chordal_error = 0;
  const mg::surface::SurfaceResult r = mg::surface::mesh_surfaces(p->g, p->es, field, so);
  ASSERT_TRUE(r.ok) << r.error;
  const mg::check::Report rep = mg::check::check_surface_mesh(r.mesh);
  EXPECT_TRUE(rep.ok) << rep.to_string();
  // The ball's triangles at the gap keep near the field's h there.
  double longest = 0;
  for (mg::Index t = 0; t < static_cast<mg::Index>(r.mesh.num_triangles()); ++t) {
    const auto& tri = r.mesh.triangle(t);
    Vec3 q[3];
    for (int k = 0; k < 3; ++k) {
      const auto& pt = r.mesh.point(tri.v[static_cast<size_t>(k)]);
      q[k] = Vec3(pt[0], pt[1], pt[2]);
    }
    bool on_ball = true;  // not the cavity's
    for (const Vec3& v : q) on_ball = on_ball && std::abs(v.norm() - R) < 1e-9;
    if (!on_ball || ((q[0] + q[1] + q[2]) / 3 - narrowest).norm() > 0.2) continue;
    for (int k = 0; k < 3; ++k) longest = std::max(longest, (q[k] - q[(k + 1) % 3]).norm());
  }
  EXPECT_GT(longest, 0);
  EXPECT_LT(longest, 1.5 * field.h(narrowest)) << "h " << field.h(narrowest);
}
