// Second-order CSG meshes in process (curve/csg_curving.h): mid nodes of
// face edges on their face's surface, of edge segments on both surfaces of
// the edge, interior ones at the straight midpoint; and the fold repair on
// real meshes when the bar is raised so that it has work to do.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "curve/csg_curving.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "front3d/volume_mesher.h"
#include "mesh/element_quality.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace {

const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";

struct Meshed {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
  mg::Mesh m{3};
};

// Points, edges, surface and volume front as the mesher runs them (without
// the 3D improvement, which the curving does not depend on).
Meshed mesh_csg(mg::csg::Geometry g, double h) {
  Meshed r{std::move(g), {}, mg::Mesh(3)};
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(r.g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  r.es = mg::edges::find_edges(r.g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = h;
  const mg::size3d::SizeField3d field(r.g, r.es, zo);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  mg::surface::SurfaceResult sr = mg::surface::mesh_surfaces(r.g, r.es, field, so);
  EXPECT_TRUE(sr.ok) << sr.error;
  r.m = std::move(sr.mesh);
  const auto vr = mg::front3d::mesh_volumes(
      r.m, [&](const mg::Vec3& x) { return field.h(mg::csg::Vec3(x[0], x[1], x[2])); });
  EXPECT_TRUE(vr.ok) << vr.error;
  return r;
}

double distance(const mg::csg::Surface& s, const mg::Vec3& p) {
  const mg::csg::Vec3 x(p[0], p[1], p[2]);
  return std::abs(s.value(x)) / s.gradient(x).norm();
}

double diagonal(const mg::Mesh& m) {
  const auto bb = m.bounding_box();
  return std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
}

// Every mid node that the repair left where the projection put it lies on
// its surface (face edges) or on both surfaces (edge segments) to 1e-12 of
// the box; returns how many of them are off their surface by more than
// 1e-4 of the box when straight, i.e. really curved.
long long expect_on_geometry(const Meshed& r, const mg::SecondOrder& so, const std::vector<char>& pulled) {
  const double tol = 1e-12 * diagonal(r.m), bent = 1e-4 * diagonal(r.m);
  const mg::Index np = r.m.num_points();
  long long curved = 0;
  for (mg::Index t = 0; t < r.m.num_triangles(); ++t) {
    const mg::csg::Surface& s = r.g.surface(r.m.face_descriptor(r.m.triangle(t).face).surface);
    for (mg::Index id : so.triangle[size_t(t)]) {
      if (pulled[size_t(id - np)]) continue;
      const mg::Vec3& x = so.nodes[size_t(id - np)];
      EXPECT_LE(distance(s, x), tol) << "triangle " << t << " mid node " << id;
      curved += distance(s, mg::straight_midpoint(r.m, so, id - np)) > bent;
    }
  }
  for (mg::Index i = 0; i < r.m.num_segments(); ++i) {
    const mg::Index id = so.segment[size_t(i)];
    if (pulled[size_t(id - np)]) continue;
    const auto& surf = r.es.edges[size_t(r.m.segment(i).index)].surfaces;
    for (int s : surf) EXPECT_LE(distance(r.g.surface(s), so.nodes[size_t(id - np)]), tol) << "segment " << i;
  }
  return curved;
}

// Mid nodes of no triangle and no segment: at their straight midpoints.
void expect_interior_straight(const Meshed& r, const mg::SecondOrder& so) {
  std::vector<char> boundary(so.nodes.size(), 0);
  const mg::Index np = r.m.num_points();
  for (const auto& t : so.triangle)
    for (mg::Index id : t) boundary[size_t(id - np)] = 1;
  for (mg::Index id : so.segment) boundary[size_t(id - np)] = 1;
  long long interior = 0;
  for (size_t k = 0; k < so.nodes.size(); ++k)
    if (!boundary[k]) {
      ++interior;
      EXPECT_EQ(so.nodes[k], mg::straight_midpoint(r.m, so, mg::Index(k))) << k;
    }
  EXPECT_GT(interior, 0);
}

TEST(CsgCurving, MidNodesLieOnTheirSurfacesAndEdges) {
  // Cylinder between two planes: face nodes on the cylinder and the planes,
  // edge nodes on the circles (cylinder and plane at once).
  Meshed r = mesh_csg(mg::csg::parse_file(kGeo + "cylinder_planes.geo"), 2);
  mg::curve::CurveStats st;
  const mg::SecondOrder so = mg::curve::curve_csg_mesh(r.g, r.es, r.m, st);
  ASSERT_EQ(so.tet.size(), size_t(r.m.num_tets()));
  EXPECT_EQ(st.projection_failures, 0);
  EXPECT_EQ(st.pulled_back_nodes, 0);
  EXPECT_GT(st.on_edge, 0);
  EXPECT_EQ(st.on_edge, r.m.num_segments());  // each segment has its own node
  EXPECT_GT(st.min_jacobian_ratio, mg::curve::kMinJacobianRatio);
  const long long curved = expect_on_geometry(r, so, std::vector<char>(so.nodes.size(), 0));
  EXPECT_GT(curved, st.on_surface / 4) << "most face nodes of a cylinder are off their chord";
  expect_interior_straight(r, so);
}

TEST(CsgCurving, BallVolumeConvergesFarFasterAtOrderTwo) {
  const double R = 5, exact = 4.0 / 3 * M_PI * R * R * R;
  Meshed r = mesh_csg(mg::csg::parse_string("algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n", "ball.geo"), 2);
  double linear = 0;
  for (const mg::Tet& t : r.m.tets())
    linear += mg::tet_volume(r.m.point(t.v[0]), r.m.point(t.v[1]), r.m.point(t.v[2]), r.m.point(t.v[3]));
  mg::curve::CurveStats st;
  const mg::SecondOrder so = mg::curve::curve_csg_mesh(r.g, r.es, r.m, st);
  const double e1 = std::abs(linear - exact) / exact, e2 = std::abs(st.volume - exact) / exact;
  std::printf("  ball R 5 h 2: %d tets, volume error order 1 %.3e, order 2 %.3e (%.0fx)\n", r.m.num_tets(), e1, e2,
              e1 / e2);
  EXPECT_GT(e1, 1e-3);
  EXPECT_LT(e2, e1 / 100);  // measured 316x (2.52e-2 against 7.98e-5)
  expect_on_geometry(r, so, std::vector<char>(so.nodes.size(), 0));
}

TEST(CsgCurving, ARaisedBarMakesTheRepairPullNodesBack) {
  // p2 at its listed h has curved tets down to a Jacobian ratio of about
  // 0.3; asking for 0.6 makes the repair move nodes, and what it leaves
  // must pass that bar while the other nodes stay on the geometry.
  Meshed r = mesh_csg(mg::csg::parse_file(kGeo + "p2_tool.geo"), 20);
  const double bar = 0.6;
  mg::curve::CurveStats free_st, st;
  const mg::SecondOrder free = mg::curve::curve_csg_mesh(r.g, r.es, r.m, free_st, -1e300);
  ASSERT_LT(free_st.min_jacobian_ratio, bar);
  const mg::SecondOrder so = mg::curve::curve_csg_mesh(r.g, r.es, r.m, st, bar);
  std::printf("  p2 h 20, bar %.1f: %lld tets and %lld triangles corrected, %lld straightened, %lld nodes pulled back, "
              "%d rounds; min ratio %.3f -> %.3f\n",
              bar, st.corrected_tets, st.corrected_triangles, st.straightened(), st.pulled_back_nodes, st.rounds,
              free_st.min_jacobian_ratio, st.min_jacobian_ratio);
  EXPECT_GT(st.corrected_tets, 0);
  EXPECT_GT(st.pulled_back_nodes, 0);
  EXPECT_GT(st.min_jacobian_ratio, bar);
  EXPECT_GT(mg::curve::min_jacobian_ratio(r.m, so), bar);
  EXPECT_LE(st.rounds, 8);
  std::vector<char> pulled(so.nodes.size(), 0);
  long long n = 0;
  for (size_t k = 0; k < so.nodes.size(); ++k) {
    pulled[k] = so.nodes[k] != free.nodes[k];
    n += pulled[k];
    if (!pulled[k]) continue;
    // On the segment from the straight midpoint to the projected node.
    const mg::Vec3 s = mg::straight_midpoint(r.m, so, mg::Index(k));
    double along = 0, len2 = 0;
    for (int c = 0; c < 3; ++c) {
      along += (so.nodes[k][c] - s[c]) * (free.nodes[k][c] - s[c]);
      len2 += (free.nodes[k][c] - s[c]) * (free.nodes[k][c] - s[c]);
    }
    EXPECT_GE(along, 0.0);
    EXPECT_LT(along, len2);
  }
  EXPECT_EQ(n, st.pulled_back_nodes);
  expect_on_geometry(r, so, pulled);
}

}  // namespace
