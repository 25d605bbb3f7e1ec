// The chordal rule of the size field (paper section 6, "curvature"; issue 6's
// volume bar): next to h <= R / curvature_safety, h <= sqrt(8 R delta) with
// delta = chordal_error * global h, so the sag l^2 / (8 R) of a mesh edge of
// length l on radius R stays about delta (edges/subdivide.h,
// size3d/size_field3d.h). Checked on the mesh, edge by edge, with the exact
// sag of the chord (R minus the distance of its midpoint from the centre or
// axis), on a sphere and a cylinder at an h where the rule decides the size;
// and the same meshes without the rule (chordal_error 0) exceed that bound,
// so the test sees the rule, not the radius rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace {

// Largest chord sag over the edges of the triangles whose three corners lie
// on the curved surface (|sag_of(p)| small at each corner); sag_of(m) is
// R - distance of m from the centre (sphere) or the axis (cylinder).
struct Sags {
  double max = 0, mean = 0;
  long edges = 0, above_delta = 0;  // edges with sag > delta
  long triangles = 0;
};

template <class Sag>
Sags edge_sags(double h, double chordal_error, const std::string& geo, Sag sag_of) {
  const mg::csg::Geometry g = mg::csg::parse_string(geo, "chordal.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  eo.chordal_error = chordal_error;
  const mg::edges::EdgeSet es = mg::edges::find_edges(g, sp, eo);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.chordal_error = chordal_error;
  const mg::surface::SurfaceResult r = mg::surface::mesh_surfaces(g, es, so);
  EXPECT_TRUE(r.ok) << r.error;
  const mg::Mesh& m = r.mesh;
  Sags out;
  out.triangles = m.num_triangles();
  const double delta = chordal_error > 0 ? chordal_error * h : mg::edges::kDefaultChordalError * h;
  std::set<std::pair<long, long>> seen;
  for (const mg::Triangle& t : m.triangles()) {
    bool curved = true;
    for (int k = 0; k < 3; ++k) curved = curved && std::abs(sag_of(m.point(t.v[k]))) < 1e-6;
    if (!curved) continue;
    for (int k = 0; k < 3; ++k) {
      const long a = std::min<long>(t.v[k], t.v[(k + 1) % 3]), b = std::max<long>(t.v[k], t.v[(k + 1) % 3]);
      if (!seen.insert({a, b}).second) continue;
      const mg::Vec3 &pa = m.point(a), &pb = m.point(b);
      const double sg = sag_of(mg::Vec3{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])});
      out.max = std::max(out.max, sg);
      out.mean += sg;
      ++out.edges;
      if (sg > delta) ++out.above_delta;
    }
  }
  if (out.edges > 0) out.mean /= static_cast<double>(out.edges);
  return out;
}

// The front realises edges of about the field's h, not at most h (mean about
// h, the longest about 1.4 h), so with the rule the mean edge sag is about
// delta (at most 1.1 delta) and every edge's at most kMaxOverDelta * delta
// (1.4^2 = 2, plus 10 %). Without it (chordal_error 0, the radius rule alone)
// some edge exceeds that bound: the test sees the chordal rule.
constexpr double kMaxOverDelta = 2.2;

template <class Sag>
void check_rule(const std::string& name, double h, const std::string& geo, Sag sag) {
  const double ce = mg::edges::kDefaultChordalError, delta = ce * h;
  const Sags on = edge_sags(h, ce, geo, sag), off = edge_sags(h, 0, geo, sag);
  std::printf("  %s h %g: delta %.4f; edge sag mean %.4f max %.4f, %ld of %ld edges above delta (%ld triangles); "
              "without the rule: mean %.4f max %.4f, %ld of %ld above (%ld triangles)\n",
              name.c_str(), h, delta, on.mean, on.max, on.above_delta, on.edges, on.triangles, off.mean, off.max,
              off.above_delta, off.edges, off.triangles);
  EXPECT_LE(on.mean, 1.1 * delta) << name;
  EXPECT_LE(on.max, kMaxOverDelta * delta) << name;
  EXPECT_GT(off.max, kMaxOverDelta * delta) << name;
}

}  // namespace

TEST(ChordalRule, SphereEdgeSags) {
  // R = 5, h = 2.5: the radius rule allows 2.5 (sag 0.156); the chordal rule
  // with the default 0.02 gives delta = 0.05 and h <= sqrt(40 delta) = 1.41.
  check_rule("sphere R 5", 2.5, "algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n",
             [](const mg::Vec3& x) { return 5 - std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); });
}

TEST(ChordalRule, CylinderEdgeSags) {
  // R = 5 between z = 0 and 20 (examples/csg/cylinder_planes.geo), h = 3:
  // delta = 0.06, h <= sqrt(40 delta) = 1.55 instead of 2.5 from the radius.
  check_rule("cylinder R 5", 3,
             "algebraic3d\nsolid cyl = cylinder (0, 0, -1; 0, 0, 1; 5) and plane (0, 0, 0; 0, 0, -1)\n"
             "  and plane (0, 0, 20; 0, 0, 1);\ntlo cyl;\n",
             [](const mg::Vec3& x) { return 5 - std::hypot(x[0], x[1]); });
}

TEST(ChordalRule, SizeRulesCurvatureH) {
  // The rule itself: min(R / safety, sqrt(8 R delta)), +inf where flat.
  mg::edges::SizeRules r;
  r.global = 2;
  r.curvature_safety = 2;
  r.chord_tol = 0.05;
  EXPECT_TRUE(std::isinf(r.curvature_h(0)));
  EXPECT_DOUBLE_EQ(r.curvature_h(1.0 / 0.5), 0.25);                 // radius rule: 0.5 / 2
  EXPECT_DOUBLE_EQ(r.curvature_h(1.0 / 10), std::sqrt(8 * 10 * 0.05));  // chordal: 2 < 5
  r.chord_tol = 0;
  EXPECT_DOUBLE_EQ(r.curvature_h(1.0 / 10), 5);
}
