// Issue 20, "The whole algebraic3d language": each construct's example in
// examples/csg/language is meshed by `mesher` to the volume (which checks
// its own mesh before writing it: exit 0 only for a valid mesh), the
// written .vol is checked again by `mesher --check`, and the mesh volume
// is compared with the closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "io/read_mesh.h"
#include "peer_tools.h"
#include "run_mesher.h"

using namespace mesher_test;

namespace {

const std::string kLang = std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/";

struct Meshed {
  int status = -1;
  double volume = -1;  // the report's "volume": {"volume": V}
  long long tets = -1;
  std::string err;
};

// Meshes the file GEO at h (plus extra options), writing NAME.vol.
Meshed mesh_file(const std::string& geo, const std::string& name, const std::string& h,
                 const std::string& extra = "") {
  const fs::path vol = tmp(name + ".vol"), rep = tmp(name + ".json");
  const Result r = mesher(geo + " -h " + h + " -q -o " + vol.string() + " --report " + rep.string() + " " + extra);
  Meshed m;
  m.status = r.status;
  m.err = r.err;
  if (r.status != 0) return m;
  const std::string json = slurp(rep);
  std::smatch s;
  if (std::regex_search(json, s, std::regex("\"volume\": \\{[^}]*\"tets\": ([0-9]+), \"volume\": ([-0-9.eE+]+)"))) {
    m.tets = std::stoll(s[1].str());
    m.volume = std::stod(s[2].str());
  }
  const Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << "mesher --check " << vol << ":\n" << c.out << c.err;
  return m;
}

// Meshes examples/csg/language/NAME.geo at h (plus extra options).
Meshed mesh(const std::string& name, const std::string& h, const std::string& extra = "") {
  return mesh_file(kLang + name + ".geo", name, h, extra);
}

// A convex solid's mesh: valid, over `min_tets` tets, its volume inside
// the exact one (the chords cut) by at most 1.5 %.
void expect_chords_inside(const Meshed& m, double exact, long long min_tets = 1000) {
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, min_tets);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.985);
}

// Meshes the file text `geo` (written to NAME.geo in the tests' folder) at h.
Meshed mesh_text(const std::string& name, const std::string& geo, const std::string& h) {
  const fs::path file = tmp(name + ".geo");
  std::ofstream(file) << geo;
  return mesh_file(file.string(), name, h);
}

}  // namespace

// A plate with a hole, its sizes as constants: 16 - pi. The hole's polygon
// lies inside the round hole, so the mesh has a little more volume.
TEST(Language, ConstantsPlateWithHole) {
  const Meshed m = mesh("constants", "0.5");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 16 - M_PI;
  EXPECT_GT(m.tets, 100);
  EXPECT_GE(m.volume, exact);
  EXPECT_LE(m.volume, exact * 1.005);
}

// A prism of planes turned by 45 degrees, examined in its boundingbox:
// plane faces only, so the mesh volume is exact (to rounding).
TEST(Language, BoundingBoxTurnedPrism) {
  const Meshed m = mesh("boundingbox", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 50);
  EXPECT_NEAR(m.volume, 2.0, 1e-9);
}

// A frustum of an elliptic cone: 3.5 pi. The polyhedron's corners lie on
// the convex solid's boundary, so it lies inside: a little less volume.
TEST(Language, EllipticConeFrustum) {
  const Meshed m = mesh("ellipticcone", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 3.5 * M_PI;
  EXPECT_GT(m.tets, 500);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.99);
}

// rotate, translate, multitranslate: three disjoint turned unit cubes, one
// tlo of three components; plane faces: the volume is exact. Netgen 6.2
// puts the same mesh points at the same box corners (2.7929, -0.2071, 0),
// (4.2071, 5.2071, 1); we check the volume and the component count.
TEST(Language, TransformsThreeTurnedCubes) {
  const Meshed m = mesh("transforms", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 100);
  EXPECT_NEAR(m.volume, 3.0, 1e-9);
}

// multirotate: a six-armed star of three bars united; exact by
// inclusion-exclusion, as Netgen 6.2's mesh of it (2.6752404736).
TEST(Language, MultirotateStar) {
  const Meshed m = mesh("multirotate", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 100);
  const double exact = (6 - 3 * 0.25 / std::sin(M_PI / 3) + 2 * std::sqrt(3.0) * 0.0625) * 0.5;
  EXPECT_NEAR(m.volume, exact, 1e-9);
}

// point (x, y, z) inside a tlo: a vertex of the written mesh, used by tets
// (not moved by the improvement); the cube's volume stays exact.
TEST(Language, PointsAreMeshVertices) {
  const Meshed m = mesh("point", "0.4");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 8.0, 1e-9);
  const mg::Mesh vol = mg::io::read_mesh(tmp("point.vol").string());
  for (const mg::Vec3 p : {mg::Vec3{0.123, 0.456, -0.321}, mg::Vec3{-0.5, 0.25, 0.75}}) {
    mg::Index at = -1;
    for (mg::Index i = 0; i < vol.num_points(); ++i)
      if (vol.point(i) == p) at = i;
    ASSERT_GE(at, 0) << p[0] << " " << p[1] << " " << p[2];
    int tets = 0;
    for (const mg::Tet& t : vol.tets())
      for (mg::Index v : t.v) tets += v == at;
    EXPECT_GE(tets, 4);
  }
}

// point (x, y, z) on a face, an edge and an interface: vertices of the
// surface mesh (the edge point of the edge mesh too), in the tet mesh.
TEST(Language, PointsOnTheBoundaryAreSurfaceVertices) {
  const Meshed m = mesh("point_surface", "0.4");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 12.0, 1e-9);
  const mg::Mesh vol = mg::io::read_mesh(tmp("point_surface.vol").string());
  const mg::Vec3 face{0.123, 0.456, 1}, edge{0.3, -1, -1}, interface{1, 0.2, -0.35};
  for (const mg::Vec3 p : {face, edge, interface}) {
    mg::Index at = -1;
    for (mg::Index i = 0; i < vol.num_points(); ++i)
      if (vol.point(i) == p) at = i;
    ASSERT_GE(at, 0) << p[0] << " " << p[1] << " " << p[2];
    int triangles = 0, tets = 0, segments = 0;
    for (const mg::Triangle& t : vol.triangles())
      for (mg::Index v : t.v) triangles += v == at;
    for (const mg::Tet& t : vol.tets())
      for (mg::Index v : t.v) tets += v == at;
    for (const mg::Segment& s : vol.segments())
      for (mg::Index v : s.v) segments += v == at;
    EXPECT_GE(triangles, p == edge ? 2 : 3) << p[0];
    EXPECT_GE(tets, 1) << p[0];
    EXPECT_EQ(segments, p == edge ? 2 : 0) << p[0];  // inside the edge: two segments meet there
  }
}

TEST(Language, PointOutsideIsRefused) {
  const fs::path geo = tmp("point_outside.geo");
  std::ofstream(geo) << "algebraic3d\nsolid c = orthobrick (0, 0, 0; 1, 1, 1);\npoint (0.5, 0.5, 1.5);\ntlo c;\n";
  const Result r = mesher(geo.string() + " -h 0.5 -q -o " + tmp("x.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, geo.string() + ":3:1: error: point (0.5, 0.5, 1.5) lies outside every tlo\n");
}

// Mean edge length of the tets whose centroid is within [d0, d1) of the
// line x = y = 1.
double mean_edge_near_line(const mg::Mesh& m, double d0, double d1) {
  double sum = 0;
  long n = 0;
  for (const mg::Tet& t : m.tets()) {
    double cx = 0, cy = 0;
    for (mg::Index v : t.v) {
      cx += 0.25 * m.point(v)[0];
      cy += 0.25 * m.point(v)[1];
    }
    const double d = std::hypot(cx - 1, cy - 1);
    if (d < d0 || d >= d1) continue;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const mg::Vec3 &p = m.point(t.v[a]), &q = m.point(t.v[b]);
        sum += std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      }
    n += 6;
  }
  return n ? sum / n : -1;
}

// singular edge: the L-shape's re-entrant edge. Tets at the edge are about
// the floor h / 8 (with the grading over the first layers), those far away
// about h; the same prism without the statement is as coarse at the edge
// as elsewhere. Volume exact (planes only).
TEST(Language, SingularEdgeRefinesTowardsIt) {
  const Meshed m = mesh("singular", "0.4");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 3.0, 1e-9);
  const mg::Mesh sing = mg::io::read_mesh(tmp("singular.vol").string());
  const double near = mean_edge_near_line(sing, 0, 0.05), far = mean_edge_near_line(sing, 0.8, 9);
  EXPECT_GT(near, 0);
  EXPECT_LT(near, 0.3 * far) << near << " " << far;
  // Mesh points on the edge (length 1): about 1 / (h / 8), at least 1 / (1.5 h / 8).
  int on_edge = 0;
  for (const mg::Vec3& p : sing.points()) on_edge += p[0] == 1 && p[1] == 1;
  EXPECT_GE(on_edge, 14);

  const fs::path plain = tmp("singular_plain.geo");
  std::string text = slurp(kLang + "singular.geo");
  text.replace(text.find("singular edge 0.5"), 13, "# singular edge");
  std::ofstream(plain) << text;
  const Result r = mesher(plain.string() + " -h 0.4 -q -o " + tmp("singular_plain.vol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh pm = mg::io::read_mesh(tmp("singular_plain.vol").string());
  // (Its tets are too large to have a centroid within 0.05: within 0.2.)
  const double pnear = mean_edge_near_line(pm, 0, 0.2);
  EXPECT_GT(pnear, 0.6 * mean_edge_near_line(pm, 0.8, 9));
  EXPECT_GT(pnear, 2.5 * mean_edge_near_line(sing, 0, 0.2));
  EXPECT_GT(sing.num_tets(), 2 * pm.num_tets());
}

// singular edge -tlo=2: the edge y = 0, z = 1 runs along both cubes; only
// its half on the second (x in (1, 2)) gets the fine points (about 1 /
// (h / 8) of them), the first half fewer than half as many (it is graded
// from x = 1 only, where the fine half ends). With -tlo=1 the halves
// swap; without -tlo both are fine.
TEST(Language, SingularEdgeOfOneTlo) {
  auto count = [](const std::string& text, const std::string& name, int* first, int* second) {
    const fs::path geo = tmp(name + ".geo"), vol = tmp(name + ".vol");
    std::ofstream(geo) << text;
    const Result r = mesher(geo.string() + " -h 0.4 -q -o " + vol.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const mg::Mesh m = mg::io::read_mesh(vol.string());
    *first = *second = 0;
    for (const mg::Vec3& p : m.points())
      if (p[1] == 0 && p[2] == 1 && p[0] > 0 && p[0] < 2 && p[0] != 1) ++(p[0] < 1 ? *first : *second);
  };
  const std::string text = slurp(kLang + "singular_tlo.geo");
  const Meshed m = mesh("singular_tlo", "0.4");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 2.0, 1e-9);
  int a = 0, b = 0;
  count(text, "singular_tlo2", &a, &b);
  EXPECT_GE(b, 12);
  EXPECT_LT(2 * a, b) << a << " " << b;
  // (The statement's flag, not the comment's.)
  const size_t flag = text.find("-tlo=2", text.find("\nsingular edge"));
  ASSERT_NE(flag, std::string::npos);
  std::string one = text;
  one.replace(flag, 6, "-tlo=1");
  int a1 = 0, b1 = 0;
  count(one, "singular_tlo1", &a1, &b1);
  EXPECT_GE(a1, 12);
  EXPECT_LT(2 * b1, a1) << a1 << " " << b1;
  std::string both = text;
  both.replace(flag, 6, "");
  int a2 = 0, b2 = 0;
  count(both, "singular_tlo0", &a2, &b2);
  EXPECT_GE(a2, 12);
  EXPECT_GE(b2, 12);
}

// identify closeedges top left slant: the wedge's top strip lies between
// the edge x = 0 and the slanted edge x = 0.1 + 0.1 y (z = 1). Every point
// of the first edge is paired (.vol identifications, Netgen's type 4) with
// a point of the second, its nearest one there (the difference is normal to
// the slanted edge), no point lies inside the strip, and each strip
// triangle has corners on both edges: one layer across. Without the
// statement the slanted edge is subdivided on its own: its points are not
// those images. Plane faces: the volume is exact.
TEST(Language, CloseEdgesStripOfOneLayer) {
  const Meshed m = mesh("closeedges", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 1.4, 1e-9);
  const double dn = std::hypot(0.1, 1.0);
  const double d[3] = {0.1 / dn, 1 / dn, 0};
  auto on_left = [](const mg::Vec3& p) { return std::abs(p[0]) < 1e-9 && std::abs(p[2] - 1) < 1e-9; };
  auto on_slant = [](const mg::Vec3& p) {
    return std::abs(p[2] - 1) < 1e-9 && std::abs(p[0] - 0.1 - 0.1 * p[1]) < 1e-9;
  };
  // Whether b is the nearest point of the slanted edge to a.
  auto image = [&](const mg::Vec3& a, const mg::Vec3& b) {
    return on_slant(b) && std::abs((b[0] - a[0]) * d[0] + (b[1] - a[1]) * d[1]) < 1e-9;
  };
  const mg::Mesh w = mg::io::read_mesh(tmp("closeedges.vol").string());
  ASSERT_EQ(w.identification_types, std::vector<int>{4});
  long left = 0, inside = 0;
  for (const mg::Vec3& p : w.points()) {
    left += on_left(p);
    inside += std::abs(p[2] - 1) < 1e-9 && !on_left(p) && !on_slant(p);
  }
  EXPECT_GE(left, 8);
  EXPECT_EQ(static_cast<long>(w.identifications.size()), left);
  EXPECT_EQ(inside, 0);
  for (const mg::Mesh::Identification& id : w.identifications) {
    const mg::Vec3 &a = w.point(id.a), &b = w.point(id.b);
    EXPECT_TRUE(on_left(a));
    EXPECT_TRUE(on_slant(b));
    if (a[1] > 1e-9 && a[1] < 2 - 1e-9) {
      EXPECT_TRUE(image(a, b)) << a[1] << " " << b[1];
    }
  }
  long strip = 0;
  for (const mg::Triangle& t : w.triangles()) {
    int l = 0, r = 0;
    for (mg::Index v : t.v) {
      l += on_left(w.point(v));
      r += on_slant(w.point(v));
    }
    if (l + r < 3) continue;
    ++strip;
    EXPECT_TRUE(l >= 1 && r >= 1) << "a strip triangle on one edge only";
  }
  EXPECT_GE(strip, 2 * (left - 1));

  const fs::path plain = tmp("closeedges_plain.geo");
  std::string text = slurp(kLang + "closeedges.geo");
  const size_t at = text.find("\nidentify closeedges");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 1, "\n# ");
  std::ofstream(plain) << text;
  const Result r = mesher(plain.string() + " -h 0.3 -q -o " + tmp("closeedges_plain.vol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh pm = mg::io::read_mesh(tmp("closeedges_plain.vol").string());
  EXPECT_TRUE(pm.identifications.empty());
  long slant = 0, matched = 0;
  for (const mg::Vec3& b : pm.points()) {
    if (!on_slant(b) || b[1] < 1e-9 || b[1] > 2 - 1e-9) continue;
    ++slant;
    for (const mg::Vec3& a : pm.points())
      if (on_left(a) && image(a, b)) {
        ++matched;
        break;
      }
  }
  EXPECT_GT(slant, 0);
  EXPECT_LT(matched, slant);
}

// identify closeedges on closed edges: the annulus on top of a cup between
// the circles of radius 1 and 1.1 at z = 1. Each point of the inner circle
// is paired with its radial image on the outer circle (one pair is the
// outer circle's own vertex, the image nearest to it), no point inside the
// annulus, and its triangles (two per pair of segments) each join the two
// circles. Without the statement the outer circle's points are not such
// images.
TEST(Language, CloseEdgesOnCircles) {
  const Meshed m = mesh("closeedges_ring", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 0.71 * M_PI;
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.98);
  auto radius = [](const mg::Vec3& p) { return std::hypot(p[0], p[1]); };
  auto on = [&](const mg::Vec3& p, double r) { return std::abs(p[2] - 1) < 1e-9 && std::abs(radius(p) - r) < 1e-9; };
  // b is a's radial image (up to the projection's rounding), or close to it
  // (the vertex of the outer circle, within half a segment).
  auto radial = [&](const mg::Vec3& a, const mg::Vec3& b) {
    return std::abs(a[0] * b[1] - a[1] * b[0]) < 1e-9 && a[0] * b[0] + a[1] * b[1] > 0;
  };
  const mg::Mesh w = mg::io::read_mesh(tmp("closeedges_ring.vol").string());
  ASSERT_EQ(w.identification_types, std::vector<int>{4});
  long inner = 0, between = 0;
  for (const mg::Vec3& p : w.points()) {
    inner += on(p, 1);
    between += std::abs(p[2] - 1) < 1e-9 && radius(p) > 1 + 1e-9 && radius(p) < 1.1 - 1e-9;
  }
  EXPECT_GE(inner, 16);
  EXPECT_EQ(static_cast<long>(w.identifications.size()), inner);
  EXPECT_EQ(between, 0);
  long exact_images = 0;
  std::set<mg::Index> images;
  for (const mg::Mesh::Identification& id : w.identifications) {
    const mg::Vec3 &a = w.point(id.a), &b = w.point(id.b);
    EXPECT_TRUE(on(a, 1));
    EXPECT_TRUE(on(b, 1.1));
    exact_images += radial(a, b);
    // The vertex's pair: within half a segment (2 pi / inner / 2 radians).
    const double angle = std::acos(std::clamp((a[0] * b[0] + a[1] * b[1]) / (radius(a) * radius(b)), -1.0, 1.0));
    EXPECT_LT(angle, M_PI / static_cast<double>(inner));
    images.insert(id.b);
  }
  EXPECT_GE(exact_images, inner - 1);
  EXPECT_EQ(static_cast<long>(images.size()), inner);  // none twice
  long strip = 0;
  for (const mg::Triangle& t : w.triangles()) {
    int i = 0, o = 0;
    for (mg::Index v : t.v) {
      i += on(w.point(v), 1);
      o += on(w.point(v), 1.1);
    }
    if (i + o < 3) continue;
    ++strip;
    EXPECT_TRUE(i >= 1 && o >= 1) << "an annulus triangle on one circle only";
  }
  EXPECT_EQ(strip, 2 * inner);

  const fs::path plain = tmp("closeedges_ring_plain.geo");
  std::string text = slurp(kLang + "closeedges_ring.geo");
  const size_t at = text.find("\nidentify closeedges");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 1, "\n# ");
  std::ofstream(plain) << text;
  const Result r = mesher(plain.string() + " -h 0.3 -q -o " + tmp("closeedges_ring_plain.vol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh pm = mg::io::read_mesh(tmp("closeedges_ring_plain.vol").string());
  EXPECT_TRUE(pm.identifications.empty());
  long outer = 0, matched = 0;
  for (const mg::Vec3& b : pm.points()) {
    if (!on(b, 1.1)) continue;
    ++outer;
    for (const mg::Vec3& a : pm.points())
      if (on(a, 1) && radial(a, b)) {
        ++matched;
        break;
      }
  }
  EXPECT_GT(outer, 0);
  EXPECT_LT(matched, outer / 2);
}

// identify closeedges whose facet has no edge with the second surface: the
// surface stage stops and names the statement and the surface.
TEST(Language, CloseEdgesWithoutEdgeIsAnError) {
  const fs::path geo = tmp("closeedges_far.geo");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid top = plane (0, 0, 1; 0, 0, 1);\n"
                        "solid left = plane (0, 0, 0; -1, 0, 0);\n"
                        "solid far = plane (5, 0, 0; 1, 0, 0);\n"
                        "solid box = top and left and orthobrick (-1, 0, 0; 1, 1, 2);\n"
                        "tlo box;\n"
                        "identify closeedges top left far;\n";
  const Result r = mesher(geo.string() + " -h 0.5 -q -o " + tmp("closeedges_far.vol").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("identify closeedges (at 7:10): the facet and 'far' have no edge in common"), std::string::npos)
      << r.err;
}

// polyhedron: the L-shaped prism (not convex) and the manual's
// tetrahedron; plane faces only, so the volume is exact.
TEST(Language, PolyhedronLPrismAndTetrahedron) {
  const Meshed m = mesh("polyhedron", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 100);
  EXPECT_NEAR(m.volume, 3.0 + 1.0 / 6, 1e-9);
}

// brick: a sheared parallelepiped, a cube given in a left-handed corner
// order and a turned brick; plane faces only, so the volume is exact. Each
// tlo's volume on its own (a left-handed order that flipped the planes
// would leave its brick empty, an error).
TEST(Language, BrickParallelepipeds) {
  const Meshed m = mesh("brick", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_NEAR(m.volume, 3.75, 1e-9);
  const mg::Mesh b = mg::io::read_mesh(tmp("brick.vol").string());
  std::map<int, double> per_domain;
  for (mg::Index t = 0; t < b.num_tets(); ++t) {
    const auto& v = b.tet(t).v;
    const mg::Vec3 &a = b.point(v[0]), &p = b.point(v[1]), &q = b.point(v[2]), &r = b.point(v[3]);
    const mg::Vec3 u{p[0] - a[0], p[1] - a[1], p[2] - a[2]}, w{q[0] - a[0], q[1] - a[1], q[2] - a[2]},
        z{r[0] - a[0], r[1] - a[1], r[2] - a[2]};
    per_domain[b.tet(t).domain] += (u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0]) +
                                    u[2] * (w[0] * z[1] - w[1] * z[0])) / 6;
  }
  ASSERT_EQ(per_domain.size(), 3u);
  EXPECT_NEAR(per_domain[1], 2.0, 1e-9);
  EXPECT_NEAR(per_domain[2], 1.0, 1e-9);
  EXPECT_NEAR(per_domain[3], 0.75, 1e-9);
}

// The volume of a revolution: 2 pi times the moment of the curve's region
// about the axis, pi |closed integral of y^2 dx| along the exact curve
// (x along the axis, y the radius; the closing part on the axis adds 0).
// Lines exactly, splines by Simpson's rule (converged to 1e-12). pts: the
// curve2d's points, segs: its segments as {2, i, j} or {3, i, j, k}, 1-based.
double revolution_volume(const std::vector<std::array<double, 2>>& pts,
                         const std::vector<std::vector<int>>& segs) {
  double sum = 0;
  for (const std::vector<int>& s : segs) {
    const auto& a = pts[size_t(s[1] - 1)];
    if (s[0] == 2) {
      const auto& b = pts[size_t(s[2] - 1)];
      sum += (b[0] - a[0]) * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 3;
      continue;
    }
    const auto& c = pts[size_t(s[2] - 1)];
    const auto& b = pts[size_t(s[3] - 1)];
    const double l0 = std::hypot(c[0] - a[0], c[1] - a[1]), l1 = std::hypot(b[0] - c[0], b[1] - c[1]);
    const double w = std::hypot(b[0] - a[0], b[1] - a[1]) / std::sqrt(2 * (l0 * l0 + l1 * l1));
    const int n = 4000;
    double part = 0;
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const double b0 = (1 - t) * (1 - t), b1 = 2 * w * t * (1 - t), b2 = t * t, D = b0 + b1 + b2;
      const double d0 = -2 * (1 - t), d1 = 2 * w * (1 - 2 * t), d2 = 2 * t, dD = d0 + d1 + d2;
      const double X = b0 * a[0] + b1 * c[0] + b2 * b[0], dX = d0 * a[0] + d1 * c[0] + d2 * b[0];
      const double y = (b0 * a[1] + b1 * c[1] + b2 * b[1]) / D, dx = (dX * D - X * dD) / (D * D);
      part += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * y * y * dx;
    }
    sum += part / (3.0 * n);
  }
  return M_PI * std::abs(sum);
}

// revolution of a closed curve2d (a cone, a spline with unequal legs, a
// plane and a cylinder about the z axis). The spline bulges outward and
// the cone is concave seen from outside: the mesh's chords cut the first
// and add to the second. Netgen 6.2 at h 0.3: 21.8798 (-0.59 %).
TEST(Language, RevolutionRing) {
  const Meshed m = mesh("revolution", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = revolution_volume({{0, 1}, {2, 1}, {2, 1.6}, {1.8, 2.6}, {0.6, 2.4}},
                                         {{2, 1, 5}, {3, 5, 4, 3}, {2, 3, 2}, {2, 2, 1}});
  EXPECT_NEAR(exact, 22.009083, 1e-5);  // the same by an independent sum (README)
  EXPECT_GT(m.tets, 1000);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.99);
}

// revolution of a curve ending on the axis at both ends, about a turned
// axis: two plane discs, a spline bulge and a cone.
TEST(Language, RevolutionVase) {
  const Meshed m = mesh("revolution_vase", "0.25");
  const double exact = revolution_volume({{0, 0}, {0, 1}, {1, 1.8}, {2, 0.8}, {3, 1.2}, {3, 0}},
                                         {{2, 1, 2}, {3, 2, 3, 4}, {2, 4, 5}, {2, 5, 6}});
  expect_chords_inside(m, exact);
}

// revolution with cone tips on the axis (a line reaching it at 45
// degrees at each end): a pencil's point (inside its cone) and a conical
// dimple (outside its cone), the apexes singular points of the surface.
// 3 pi by Pappus; at h 0.3 -0.61 % (the cylinder's and the point's chords
// cut more than the dimple's add); Netgen 6.2 at h 0.3: 9.3231 (-1.08 %).
TEST(Language, RevolutionConeTips) {
  const Meshed m = mesh("revolution_cone", "0.3");
  const double exact = revolution_volume({{0, 0}, {1, 1}, {4, 1}, {3, 0}}, {{2, 1, 2}, {2, 2, 3}, {2, 3, 4}});
  EXPECT_NEAR(exact, 3 * M_PI, 1e-12);
  expect_chords_inside(m, exact);
}

// revolution with a spline's tip on the axis (an ogive: the spline leaves
// the axis at 63.4 degrees, a tip of no cone, meshed as a cone's apex),
// then a cylinder and a plane disc. The chords of the convex nose and the
// cylinder cut: -0.66 % at h 0.3.
TEST(Language, RevolutionSplineTip) {
  const Meshed m = mesh("revolution_ogive", "0.3");
  const double exact = revolution_volume({{0, 0}, {0.5, 1}, {2, 1.25}, {4, 1.25}, {4, 0}},
                                         {{3, 1, 2, 3}, {2, 3, 4}, {2, 4, 5}});
  EXPECT_NEAR(exact, 14.9927, 1e-4);
  expect_chords_inside(m, exact);
}

// revolution of one spline with a tip on the axis at both ends (a lens:
// the circular arc from (0, 0) over (1, 1) to (2, 0), turned about (1, 2,
// 2)): one surface with two singular points, no edges. pi (10/3 - pi) in
// closed form; the chords of the convex lens cut: -0.73 % at h 0.1. Netgen
// 6.2's surface mesher gives up at h 0.1 (0 tets).
TEST(Language, RevolutionLens) {
  const double exact = revolution_volume({{0, 0}, {1, 1}, {2, 0}}, {{3, 1, 2, 3}});
  EXPECT_NEAR(exact, M_PI * (10.0 / 3 - M_PI), 1e-9);
  expect_chords_inside(mesh("revolution_lens", "0.1"), exact);
}

// The same lens with its curve reversed, about x, at h 0.1: the first
// fan's front sweeps the face while the other tip's ring waits (its first
// layer needs a higher class), and failed to close onto it ("more than
// 22378 surface triangles, 10 times the estimate"); the sweep from the
// other tip then meshes it (surface/face_mesher.cpp, mesh_face).
TEST(Language, RevolutionLensReversedCurve) {
  const Meshed m = mesh_text("revolution_lens_reversed",
                             "algebraic3d\ncurve2d c = (3; 2, 0; 1, 1; 0, 0; 1; 3, 1, 2, 3);\n"
                             "solid r = revolution (0, 0, 0; 1, 0, 0; c);\ntlo r;\n",
                             "0.1");
  expect_chords_inside(m, M_PI * (10.0 / 3 - M_PI));
}

// A sharp cone tip (a line from the axis at atan(1/3) = 18.4 degrees, then a
// cylinder and a disc, about (1, 1, 1)): a grid sample of the coverage
// check projected onto the cone landed on its apex, where its side points
// straddle the tip and read the face reversed ("separates domains 0|1 at
// (-3.8e-11, ...), but no triangle of that face is near", at h 0.3 to
// 0.1); a sample at an apex is covered by its fan (surface/coverage.cpp).
// Pappus: a cone and a cylinder of radius 1 and lengths 3 and 1, 2 pi.
TEST(Language, RevolutionSharpConeTip) {
  const Meshed m = mesh_text("revolution_sharp_tip",
                             "algebraic3d\ncurve2d c = (4; 0, 0; 3, 1; 4, 1; 4, 0; 3; 2, 1, 2; 2, 2, 3; 2, 3, 4);\n"
                             "solid a = revolution (0, 0, 0; 1, 1, 1; c);\ntlo a;\n",
                             "0.3");
  expect_chords_inside(m, 2 * M_PI);
}

// revolution of a bullet (revolution_bullet.geo: a disc, a cylinder of
// radius 1 to x = 2 running tangentially into an ogive spline to the tip
// (4, 0)): the cylinder and the spline one chain surface (csg/
// revolution_chain.h) whose end is a tip on the axis, its apex, refused
// before ("segment 3 is one surface with its neighbour ... not supported
// yet"). The chords of the convex nose and cylinder cut: -0.65 % at h 0.3.
// Then a cone tip joined tangentially to a fillet (a line from the axis at
// 30 degrees into an arc of radius 1 about (2, 0), then a cylinder and a
// disc, about (1, 2, 2)), and a spindle of two such tips joined by the arc
// (one surface of two apexes, the whole curve, no edge).
TEST(Language, RevolutionChainTips) {
  const double bullet = revolution_volume({{0, 0}, {0, 1}, {2, 1}, {3.5, 1}, {4, 0}}, {{2, 1, 2}, {2, 2, 3}, {3, 3, 4, 5}});
  EXPECT_NEAR(bullet, 10.11030, 1e-5);
  expect_chords_inside(mesh("revolution_bullet", "0.3"), bullet);
  const double s = std::sqrt(3.0);
  const double fillet = revolution_volume({{0, 0}, {1.5, s / 2}, {s, 1}, {2, 1}, {4, 1}, {4, 0}},
                                          {{2, 1, 2}, {3, 2, 3, 4}, {2, 4, 5}, {2, 5, 6}});
  // Pappus: the cone to x = 1.5, the sphere's zone from 1.5 to 2, the
  // cylinder to 4.
  EXPECT_NEAR(fillet, M_PI * (0.75 * 1.5 / 3 + (0.5 - 0.125 / 3) + 2), 1e-9);
  expect_chords_inside(mesh_text("revolution_cone_fillet",
                                 "algebraic3d\ncurve2d c = (6; 0, 0; 1.5, 0.8660254037844386; "
                                 "1.7320508075688772, 1; 2, 1; 4, 1; 4, 0;\n"
                                 "  4; 2, 1, 2; 3, 2, 3, 4; 2, 4, 5; 2, 5, 6);\n"
                                 "solid s = revolution (0, 0, 0; 1, 2, 2; c);\ntlo s;\n",
                                 "0.3"),
                       fillet);
  // Two cones of height 1.5 and the sphere's zone from 1.5 to 2.5.
  const double spindle = revolution_volume({{0, 0}, {1.5, s / 2}, {2, 2 / s}, {2.5, s / 2}, {4, 0}},
                                           {{2, 1, 2}, {3, 2, 3, 4}, {2, 4, 5}});
  EXPECT_NEAR(spindle, M_PI * (2 * 0.75 * 1.5 / 3 + (1 - 0.25 / 3)), 1e-9);
  expect_chords_inside(mesh_text("revolution_spindle",
                                 "algebraic3d\ncurve2d c = (5; 0, 0; 1.5, 0.8660254037844386; "
                                 "2, 1.1547005383792515; 2.5, 0.8660254037844386; 4, 0;\n"
                                 "  3; 2, 1, 2; 3, 2, 3, 4; 2, 4, 5);\n"
                                 "solid s = revolution (0, 0, 0; 0, 0, 1; c);\ntlo s;\n",
                                 "0.3"),
                       spindle);
}

// revolution with caps that are not symmetric about the axis (splines
// leaving it at a right angle, tilted conics: csg/revolution_cap.h) at
// both ends, a cylinder between, kinks (circle edges) at the joints.
// Pappus 38.97827; at h 0.3 -0.58 % (the convex caps' and cylinder's
// chords cut); Netgen 6.2 at h 0.3: 38.74713 (-0.59 %).
TEST(Language, RevolutionTiltedCaps) {
  const Meshed m = mesh("revolution_ridge", "0.3");
  const double exact = revolution_volume({{0, 0}, {0, 1.2}, {1, 2}, {3, 2}, {4, 1.4}, {4, 0}},
                                         {{3, 1, 2, 3}, {2, 3, 4}, {3, 4, 5, 6}});
  EXPECT_NEAR(exact, 38.97827, 1e-4);  // the same by Gauss-Legendre quadrature (README)
  expect_chords_inside(m, exact);
}

// revolution with a tilted cap bulging into the solid (the spline leans
// back over its apex: a concave cap, whose chords add), then a cylinder
// and a plane disc. At h 0.3 -0.20 %; Netgen 6.2 34.50211 (-0.20 %).
TEST(Language, RevolutionTiltedDimple) {
  const Meshed m = mesh("revolution_dimple", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact =
      revolution_volume({{0.5, 0}, {0.5, 1}, {0, 2}, {3, 2}, {3, 0}}, {{3, 1, 2, 3}, {2, 3, 4}, {2, 4, 5}});
  EXPECT_NEAR(exact, 34.56954, 1e-4);
  EXPECT_GT(m.tets, 1000);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.99);
}

// revolution of a smooth closed curve (four exact quarter-circle splines of
// one conic: one surface, no edges, found as a closed surface): a torus,
// R = 2, r = 0.5, volume pi^2 in closed form. At h 0.25 the mesh lacks
// about 1 %, as the mesh of the `torus` primitive of the same size does
// (9.7663 against our 9.7653).
TEST(Language, RevolutionSmoothTorus) {
  const Meshed m = mesh("revolution_torus", "0.25");
  const double exact = M_PI * M_PI;
  expect_chords_inside(m, exact);
}

// revolution of curves joining segments of different conics tangentially
// (csg/revolution_chain.h: each such chain one surface, the signed
// distance to it turned; as two surfaces they would touch along the
// joints' circles, where the edge tracing has no direction): a capsule (a
// cylinder between two hemispheres: one closed surface, no edges), a ring
// of a rounded rectangle (planes, cylinders and tori: one closed surface)
// and a can with a rounded rim (cylinder, torus and top plane: one
// surface meeting the bottom disc along an edge). Pappus' volumes; the
// chords of the convex curves cut, the ring's inner cylinder's add.
TEST(Language, RevolutionTangentJoints) {
  struct Case {
    std::string name, h;
    double exact, lo, hi;
    long long min_tets;
  };
  const double capsule = revolution_volume({{0, 0}, {0, 1}, {1, 1}, {3, 1}, {4, 1}, {4, 0}},
                                           {{3, 1, 2, 3}, {2, 3, 4}, {3, 4, 5, 6}});
  EXPECT_NEAR(capsule, 10 * M_PI / 3, 1e-9);
  const double rounded = revolution_volume(
      {{0, 1.5}, {0, 2.5}, {0, 3}, {0.5, 3}, {3.5, 3}, {4, 3}, {4, 2.5}, {4, 1.5}, {4, 1}, {3.5, 1}, {0.5, 1}, {0, 1}},
      {{2, 1, 2}, {3, 2, 3, 4}, {2, 4, 5}, {3, 5, 6, 7}, {2, 7, 8}, {3, 8, 9, 10}, {2, 10, 11}, {3, 11, 12, 1}});
  // The rectangle's moment 16 less each corner's (the square 0.5 x 0.5
  // less the quarter disc: area 1/4 - pi/16, its centroid 0.5 / (12 - 3
  // pi) from the corner's sides... taken at the corners' radii 1 and 3).
  const double a = 0.25 - M_PI / 16, d = 0.5 * (10 - 3 * M_PI) / (12 - 3 * M_PI);
  EXPECT_NEAR(rounded, 2 * M_PI * (16 - 2 * a * (1 + d) - 2 * a * (3 - d)), 1e-9);
  const double rim = revolution_volume({{0, 0}, {0, 2}, {2.5, 2}, {3, 2}, {3, 1.5}, {3, 0}},
                                       {{2, 1, 2}, {2, 2, 3}, {3, 3, 4, 5}, {2, 5, 6}});
  EXPECT_NEAR(rim, 2 * M_PI * (6 - a * (2 - d)), 1e-9);
  // extrusion_rounded.geo: the same along a straight path (one surface
  // of a rounded rectangle's eight segments, cut by the end planes).
  const double bar = 3 * (2 - (4 - M_PI) / 16);
  for (const Case& c : {Case{"revolution_capsule", "0.3", capsule, 0.985, 1.0, 2000},
                        Case{"revolution_rounded", "0.5", rounded, 0.99, 1.002, 5000},
                        Case{"revolution_rim", "0.3", rim, 0.99, 1.0, 3000},
                        Case{"extrusion_rounded", "0.3", bar, 0.99, 1.0, 2000}}) {
    SCOPED_TRACE(c.name);
    const Meshed m = mesh(c.name, c.h);
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_GT(m.tets, c.min_tets);
    EXPECT_LE(m.volume, c.exact * c.hi);
    EXPECT_GE(m.volume, c.exact * c.lo);
  }
}

// Tangent-joined chains whose straight pieces lie along the coordinate
// axes: extrusion_rounded.geo with d = (1, 0, 0) (the end planes' edges
// are rounded rectangles with sides along x and y), and the ring of
// revolution_rounded.geo cut in half by the plane x = 0 (its edges, the
// rounded rectangle twice, with sides along y and z). Each side of such
// an edge is extremal along its whole length and no crosspoint lies on
// it: no axis gives a start point (csg/special_points.h), and a face piece
// was missed. The bar's volume is area times length, the half ring's
// half of Pappus' (as in RevolutionTangentJoints).
TEST(Language, TangentChainsWithSidesAlongTheAxes) {
  const double bar = 3 * (2 - (4 - M_PI) / 16);
  {
    const Meshed m = mesh("extrusion_rounded_axes", "0.3");
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_GT(m.tets, 2000);
    EXPECT_LE(m.volume, bar);
    EXPECT_GE(m.volume, bar * 0.99);
  }
  std::ifstream in(kLang + "revolution_rounded.geo");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("tlo ring;");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "solid half = ring and plane (0, 0, 0; -1, 0, 0);\ntlo half;");
  const fs::path geo = tmp("revolution_rounded_half.geo");
  std::ofstream(geo) << text;
  const double a = 0.25 - M_PI / 16;  // a corner's area outside its arc
  const double half = M_PI * (16 - 8 * a);  // the corners' moments: 2 a (1 + d) + 2 a (3 - d)
  const Meshed m = mesh_file(geo.string(), "revolution_rounded_half", "0.5");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 4000);
  EXPECT_LE(m.volume, half * 1.002);
  EXPECT_GE(m.volume, half * 0.99);
}

// extrusion along a straight path of length 3 (README, "CSG language"): a
// prism of the profile (the unit square and a circular segment of 90
// degrees), closed by the planes normal to the path at its ends. Area
// times length; the chords of the arc cut a little.
TEST(Language, ExtrusionStraight) {
  const Meshed m = mesh("extrusion", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 3 * (0.75 + M_PI / 8);
  EXPECT_GT(m.tets, 500);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.995);
}

// extrusion along a closed circle of radius 3 about z and along three
// quarters of it (cut by the half planes at the path's ends): the profile
// turned about the axis, the volume by Pappus, 2 pi (3 A + Mx) over the
// profile's area A and moment Mx about its y axis. The profile's points in
// (axial, radial) = (y, 3 + x) give the same by revolution_volume.
TEST(Language, ExtrusionRingAndArc) {
  // The segment's moment about its chord's midpoint line: (2/3) r^3
  // sin^3(45 degrees) = 1/12 for r = sqrt(1/2).
  const double A = 0.75 + M_PI / 8, Mx = 1.0 / 12;
  const double ring = 2 * M_PI * (3 * A + Mx);
  EXPECT_NEAR(ring, revolution_volume({{0, 2.5}, {1, 2.5}, {1, 3.5}, {0.5, 4}, {0, 3.5}},
                                      {{2, 1, 2}, {2, 2, 3}, {3, 3, 4, 5}, {2, 5, 1}}),
              1e-6);
  for (const auto& [name, exact] : {std::pair<std::string, double>{"extrusion_ring", ring},
                                    std::pair<std::string, double>{"extrusion_arc", 0.75 * ring}}) {
    SCOPED_TRACE(name);
    const Meshed m = mesh(name, "0.25");
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_GT(m.tets, 2000);
    EXPECT_LE(m.volume, exact * 1.001);
    EXPECT_GE(m.volume, exact * 0.99);
  }
}

// extrusion along a closed stadium (two lines of length 3, two half
// circles of radius 2): one surface per profile segment along the whole
// path. The profile (a trapezoid of area 3/4, centroid 1/4 outwards) does
// not twist, so Pappus gives A L + 2 pi A xbar = 4.5 + 3.375 pi; Netgen 6.2
// at h 0.25: 15.1037 (+0.006 %).
TEST(Language, ExtrusionStadium) {
  const Meshed m = mesh("extrusion_stadium", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 0.75 * (6 + 4 * M_PI) + 2 * M_PI * 0.75 * 0.25;
  EXPECT_NEAR(exact, 15.102875, 1e-6);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// The same profile along an oval of four arcs of four circles (radii 1
// and 3.5, tangent where they meet): L = 14 atan(4/3) + 4 atan(3/4).
TEST(Language, ExtrusionOvalOfFourCircles) {
  const Meshed m = mesh("extrusion_oval", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double L = 14 * std::atan(4.0 / 3) + 4 * std::atan(0.75);
  const double exact = 0.75 * L + 2 * M_PI * 0.75 * 0.25;
  EXPECT_NEAR(exact, 12.845200, 1e-6);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// An open path of lines and arcs (a hairpin: a line, a half circle, a line
// back), cut by the normal planes at its ends: Pappus along an open path,
// A L + Mx theta with theta = pi the path's turning.
TEST(Language, ExtrusionHairpinOpenPath) {
  const Meshed m = mesh("extrusion_hairpin", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 0.75 * (6 + 2 * M_PI) + 0.75 * 0.25 * M_PI;
  EXPECT_NEAR(exact, 9.801438, 1e-6);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// Along a closed ellipse (semi-axes 3 and 2, four quarter splines of
// unequal legs, csg/sweep.h's conic pieces): Pappus, A L + 2 pi Mx, with
// the perimeter L by quadrature (the midpoint rule, converged far below
// the tolerance); Netgen 6.2 at h 0.25: 5.93817 (+0.007 %).
TEST(Language, ExtrusionEllipse) {
  const Meshed m = mesh("extrusion_ellipse", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  double L = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double a = (i + 0.5) * 2 * M_PI / n;
    L += std::hypot(3 * std::sin(a), 2 * std::cos(a)) * 2 * M_PI / n;
  }
  const double exact = 0.36 * L + 2 * M_PI * 0.036;
  EXPECT_NEAR(exact, 5.937753, 1e-6);
  EXPECT_GT(m.tets, 1000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// Along an open path of a line, a quarter ellipse, a general conic arc
// (not about its axes) and a line, clockwise about d, a profile with a
// circular arc: Pappus along an open path, A L + Mx theta, the arcs'
// lengths by quadrature of Netgen's rational splines.
TEST(Language, ExtrusionArchOfConicArcs) {
  const Meshed m = mesh("extrusion_arch", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  auto arc_length = [](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
    const double w = (p2 - p0).norm() / std::sqrt(2 * ((p1 - p0).squaredNorm() + (p2 - p1).squaredNorm()));
    auto at = [&](double t) {
      const double s = 1 - t;
      return Eigen::Vector2d((s * s * p0 + 2 * w * s * t * p1 + t * t * p2) / (s * s + 2 * w * s * t + t * t));
    };
    double L = 0;
    constexpr int n = 100000;
    for (int i = 0; i < n; ++i) L += (at(double(i + 1) / n) - at(double(i) / n)).norm();
    return L;
  };
  using V2 = Eigen::Vector2d;
  const double L = 5 + arc_length(V2(-3, 0), V2(-3, 2), V2(1, 2)) + arc_length(V2(1, 2), V2(3, 2), V2(4, -1)) +
                   std::sqrt(10.0);
  const double A = 0.24 + 0.09 * (M_PI / 2 - 1), Mx = 0.012 + 0.05 * 0.09 * (M_PI / 2 - 1);
  const double exact = A * L - Mx * (M_PI / 2 + std::atan(3.0));
  EXPECT_NEAR(exact, 5.060014, 1e-5);
  EXPECT_GT(m.tets, 1000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.99);
}

// A rounded rectangle along a closed stadium (csg/revolution.h, a Path
// node): the profile is one surface along the whole path, no edges;
// Pappus, A (L + 2 pi xbar). The chords of the corners (radius 0.2) cut
// ~1 % at h 0.3. Netgen 6.2 meshes nothing there (0 tets).
TEST(Language, ExtrusionRoundedAlongStadium) {
  const Meshed m = mesh("extrusion_rounded_stadium", "0.3");
  const double A = 0.48 - (4 - M_PI) * 0.04;
  const double exact = A * (4 + 2 * M_PI + 0.2 * M_PI);
  EXPECT_NEAR(exact, 4.862861, 1e-6);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 5000);
  EXPECT_LE(m.volume, exact);
  EXPECT_GE(m.volume, exact * 0.98);
}

// A profile with a notch bulging inward along the open hairpin: a Path
// node cut by the caps; A L for the symmetric profile. The chords of the
// concave notch add volume (+0.56 % at h 0.25, +0.26 % at h 0.12).
TEST(Language, ExtrusionNotchAlongHairpin) {
  const Meshed m = mesh("extrusion_notch", "0.25");
  const double A = 0.48 - 0.16 * (M_PI / 2 - 1);
  const double exact = A * (6 + 2 * M_PI);
  EXPECT_NEAR(exact, 4.774137, 1e-6);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.01);
  EXPECT_GE(m.volume, exact * 0.998);
}

// A U channel (not convex) along the stadium: its sides' half planes'
// formula, each side swept along the path. Plane faces across, offsets of
// the path along it: 2.16 + 1.584 pi by Pappus.
TEST(Language, ExtrusionChannelNotConvex) {
  const Meshed m = mesh("extrusion_channel", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 0.36 * (6 + 4 * M_PI) + 2 * M_PI * 0.36 * 0.2;
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// A rising path of four circular arcs in tilted planes between two lines,
// the profile twisting with Netgen's frame (csg/sweep3d.h), cut across the
// lines by two bricks: a hexagon centred on the path, so the volume is its
// area times the path length between the cuts (the tube map's Jacobian
// 1 - u kX - v kY has mean 1 over it). The arcs turn by 90 degrees
// (radii 4 and 6) and twice by acos 0.36 (legs 6 and 4, radius leg /
// tan(turn / 2)). Netgen 6.2 at h 0.4: 60.8872 (+0.013 %).
TEST(Language, ExtrusionHelixTwistingProfile) {
  const Meshed m = mesh("extrusion_helix", "0.4");
  ASSERT_EQ(m.status, 0) << m.err;
  const double turn = std::acos(0.36);
  const double L = 3 + 5 * M_PI + (6 + 4) / std::tan(0.5 * turn) * turn;
  const double exact = 1.68 * L;
  EXPECT_NEAR(exact, 60.87930, 1e-4);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.002);
  EXPECT_GE(m.volume, exact * 0.995);
}

// A closed saddle of four circular arcs in tilted planes, an L profile (not
// convex) off the path: the volume is the integral of the tube map's
// Jacobian, A L - Mu int kX - Mv int kY, the curvature vector's components
// in the twisting frame integrated over samples of Netgen's splines (the
// frame from their differences). Netgen 6.2 at h 0.15: 3.614190 (+0.006 %).
TEST(Language, ExtrusionSaddleTwistingLProfile) {
  const Meshed m = mesh("extrusion_saddle", "0.15");
  ASSERT_EQ(m.status, 0) << m.err;
  using V3 = Eigen::Vector3d;
  const std::vector<std::array<V3, 3>> arcs = {{V3(1.5, 1.5, 0), V3(0, 3, -1), V3(-1.5, 1.5, 0)},
                                               {V3(-1.5, 1.5, 0), V3(-3, 0, 1), V3(-1.5, -1.5, 0)},
                                               {V3(-1.5, -1.5, 0), V3(0, -3, -1), V3(1.5, -1.5, 0)},
                                               {V3(1.5, -1.5, 0), V3(3, 0, 1), V3(1.5, 1.5, 0)}};
  auto at = [](const std::array<V3, 3>& q, double t) {
    const double w = (q[2] - q[0]).norm() / std::sqrt(2 * ((q[1] - q[0]).squaredNorm() + (q[2] - q[1]).squaredNorm()));
    const double s = 1 - t;
    return V3((s * s * q[0] + 2 * w * s * t * q[1] + t * t * q[2]) / (s * s + 2 * w * s * t + t * t));
  };
  struct Frame {
    V3 P, t, X, Y;
  };
  std::vector<Frame> f;
  constexpr int n = 50000;
  for (const auto& q : arcs)
    for (int i = 0; i < n; ++i) {
      const double a = (i + 0.5) / n;
      Frame s;
      s.P = at(q, a);
      s.t = (at(q, a + 1e-7) - at(q, a - 1e-7)).normalized();
      s.Y = (V3::UnitZ() - s.t.z() * s.t).normalized();
      s.X = s.t.cross(s.Y);
      f.push_back(s);
    }
  double L = 0, IX = 0, IY = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    const Frame& a = f[i];
    const Frame& b = f[(i + 1) % f.size()];
    L += (b.P - a.P).norm();
    IX += (b.t - a.t).dot((a.X + b.X).normalized());
    IY += (b.t - a.t).dot((a.Y + b.Y).normalized());
  }
  const double exact = 0.27 * L + 0.0135 * (IX + IY);
  EXPECT_NEAR(exact, 3.613956, 2e-6);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.995);
}

// The stadium with d = (0, 0.3, 1), not normal to its plane: the frame
// twists along the half circles (csg/sweep3d.h), the trapezoid's volume
// A L - Mu int kX (int kY = 0 by symmetry), kX = -kappa d_z / sqrt(1 -
// (d.t)^2) there, so int kX = -d_z times the integral over the turning
// angle of 1 / sqrt(1 - d_y^2 sin^2). Netgen 6.2 at h 0.25: 15.078769.
TEST(Language, ExtrusionStadiumTiltedTwist) {
  const Meshed m = mesh("extrusion_stadium_tilted", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double dy = 0.3 / std::hypot(0.3, 1.0), dz = 1 / std::hypot(0.3, 1.0);
  double I = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double a = (i + 0.5) * 2 * M_PI / n;
    I += 2 * M_PI / n / std::sqrt(1 - dy * dy * std::sin(a) * std::sin(a));
  }
  const double exact = 0.75 * (6 + 4 * M_PI) + 0.1875 * dz * I;
  EXPECT_NEAR(exact, 15.077631, 1e-5);
  EXPECT_GT(m.tets, 2000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.999);
}

// The stadium with d = (0, 1, 1): the profile leans by 45 degrees along
// the lines. A rectangle centred on the path: A L. Netgen 6.2 at h 0.25:
// 4.464048 (+0.18 %).
TEST(Language, ExtrusionStadiumLeaningRectangle) {
  const Meshed m = mesh("extrusion_stadium_leaning", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 0.24 * (6 + 4 * M_PI);
  EXPECT_GT(m.tets, 1000);
  EXPECT_LE(m.volume, exact * 1.001);
  EXPECT_GE(m.volume, exact * 0.999);
}

// A circle profile along the saddle loop: one closed surface without
// edges, seeded from its box. Centred on the path: A L = 0.09 pi 4 R theta
// (each arc's legs sqrt 5.5 at the turn acos(-1 / 5.5), R = leg /
// tan(turn / 2)); the chords of the tube of radius 0.3 cut about 1 %.
// Netgen 6.2 meshes nothing here.
TEST(Language, ExtrusionSaddleTubeWithoutEdges) {
  const Meshed m = mesh("extrusion_saddle_tube", "0.15");
  const double turn = std::acos(-1 / 5.5), R = std::sqrt(5.5) / std::tan(0.5 * turn);
  const double exact = 0.09 * M_PI * 4 * R * turn;
  EXPECT_NEAR(exact, 3.870095, 1e-5);
  expect_chords_inside(m, exact, 5000);
}

// --- identify periodic (Netgen's manual: the surface meshes of the two
// faces match node for node).

namespace {

// The triangles on the plane coordinate[axis] == at, as sorted corner lists.
std::set<std::array<mg::Index, 3>> face_triangles(const mg::Mesh& m, int axis, double at) {
  std::set<std::array<mg::Index, 3>> out;
  for (const mg::Triangle& t : m.triangles()) {
    bool on = true;
    for (mg::Index v : t.v) on = on && m.point(v)[axis] == at;
    if (!on) continue;
    std::array<mg::Index, 3> k = t.v;
    std::sort(k.begin(), k.end());
    out.insert(k);
  }
  return out;
}

// Every surface point on axis == lo plus shift is a surface point on
// axis == hi, by the identification `number` of m, and it maps the
// triangles of the one face onto those of the other, one to one.
void expect_periodic(const mg::Mesh& m, int number, int axis, double lo, double hi, const mg::Vec3& shift) {
  std::map<mg::Index, mg::Index> image;
  for (const mg::Mesh::Identification& id : m.identifications)
    if (id.number == number) { EXPECT_TRUE(image.emplace(id.a, id.b).second) << "point " << id.a << " twice"; }
  const auto f1 = face_triangles(m, axis, lo), f2 = face_triangles(m, axis, hi);
  ASSERT_GT(f1.size(), 10u);
  EXPECT_EQ(f1.size(), f2.size());
  std::set<mg::Index> p1, p2;
  for (const auto& t : f1) p1.insert(t.begin(), t.end());
  for (const auto& t : f2) p2.insert(t.begin(), t.end());
  std::set<mg::Index> sources, images;
  for (const auto& [a, b] : image) sources.insert(a), images.insert(b);
  EXPECT_EQ(sources, p1);  // every point of face 1 is identified
  EXPECT_EQ(images, p2);   // with a point of face 2, and all of them
  for (const auto& [a, b] : image)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.point(b)[k], m.point(a)[k] + shift[k], 1e-12) << a << " -> " << b;
  for (const auto& t : f1) {
    std::array<mg::Index, 3> k{};
    for (int j = 0; j < 3; ++j) {
      auto it = image.find(t[j]);
      ASSERT_NE(it, image.end());
      k[j] = it->second;
    }
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(f2.count(k)) << "the image of a triangle of face 1 is no triangle of face 2";
  }
}

}  // namespace

// The example: a box with an off-centre hole along x, x = 0 and x = 2
// identified. The volume: 2 - 0.18 pi less what the hole's polygons add.
TEST(Language, PeriodicBoxWithHole) {
  const Meshed m = mesh("periodic", "0.25");
  ASSERT_EQ(m.status, 0) << m.err;
  const double exact = 2 - 0.18 * M_PI;
  EXPECT_GE(m.volume, exact);
  EXPECT_LE(m.volume, exact * 1.01);
  const mg::Mesh vol = mg::io::read_mesh(tmp("periodic.vol").string());
  ASSERT_EQ(vol.identification_types, std::vector<int>{2});  // Netgen's type: periodic
  expect_periodic(vol, 1, 0, 0.0, 2.0, {2, 0, 0});
  // The same pairs in .msh 4.1's $Periodic section: "2 slave master", the
  // translation as a 4x4 matrix, the node pairs.
  const fs::path msh = tmp("periodic.msh");
  ASSERT_EQ(mesher(kLang + "periodic.geo -h 0.25 -q -o " + msh.string()).status, 0);
  const std::string text = slurp(msh);
  const size_t at = text.find("$Periodic\n1\n2 ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(text.find("\n16 1 0 0 2 0 1 0 0 0 0 1 0 0 0 0 1\n", at), std::string::npos);
  EXPECT_NE(text.find("$EndPeriodic\n", at), std::string::npos);
}

// Two identifications (x and y) on a box with a spherical hole; x0 and x1
// have the same normal direction (the images are not turned), y0 and y1
// opposite ones. An edge at x = 1, y = 1.5 is an image under both.
TEST(Language, PeriodicInTwoDirections) {
  const fs::path geo = tmp("periodic_xy.geo"), vol = tmp("periodic_xy.vol");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid x0 = plane (0, 0, 0; -1, 0, 0);\n"
                        "solid x1 = plane (1, 0, 0; -1, 0, 0);\n"
                        "solid y0 = plane (0, 0, 0; 0, -1, 0);\n"
                        "solid y1 = plane (0, 1.5, 0; 0, 1, 0);\n"
                        "solid cell = x0 and not x1 and y0 and y1 and plane (0, 0, 0; 0, 0, -1)\n"
                        "  and plane (0, 0, 1; 0, 0, 1) and not sphere (0.5, 0.7, 0.5; 0.3);\n"
                        "identify periodic x0 x1;\n"
                        "identify periodic y0 y1;\n"
                        "tlo cell;\n";
  const Result r = mesher(geo.string() + " -h 0.2 -q -o " + vol.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(mesher("--check " + vol.string()).status, 0);
  const mg::Mesh m = mg::io::read_mesh(vol.string());
  ASSERT_EQ(m.identification_types, (std::vector<int>{2, 2}));
  expect_periodic(m, 1, 0, 0.0, 1.0, {1, 0, 0});
  expect_periodic(m, 2, 1, 0.0, 1.5, {0, 1.5, 0});
}

// Faces that are not translates of each other: the edge without partner
// is named.
TEST(Language, PeriodicFacesThatDoNotMatch) {
  const fs::path geo = tmp("periodic_bad.geo");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid left = plane (0, 0, 0; -1, 0, 0);\n"
                        "solid right = plane (1, 0, 0; 1, 0, 0);\n"
                        "solid cell = left and right and plane (0, 0, 0; 0, -1, 0) and plane (0, 1, 0; 0, 1, 0)\n"
                        "  and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1) and not sphere (0, 0.5, 0.5; 0.3);\n"
                        "identify periodic left right;\n"
                        "tlo cell;\n";
  const Result r = mesher(geo.string() + " -h 0.2 -q -o " + tmp("periodic_bad.vol").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("identify periodic left right: edge "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("on 'left' has no translate on 'right'"), std::string::npos) << r.err;
}

// Netgen 6.2 reads our identifications: it loads the .vol and saves it
// again with the same pairs and type (its Python module has no call that
// lists them).
TEST(Language, PeriodicReadByNetgen) {
  std::string why;
  if (!peer::available(peer::Tool::Netgen, why)) GTEST_SKIP() << why;
  const Meshed m = mesh("periodic", "0.3");
  ASSERT_EQ(m.status, 0) << m.err;
  const fs::path ours = tmp("periodic.vol"), back = tmp("periodic_netgen.vol");
  fs::remove(back);
  peer::run_command("/usr/bin/python3 -c 'import netgen.meshing as nm; m = nm.Mesh(); m.Load(\"" + ours.string() +
                    "\"); m.Save(\"" + back.string() + "\")' 2>&1");
  ASSERT_TRUE(fs::exists(back));
  const mg::Mesh a = mg::io::read_mesh(ours.string()), b = mg::io::read_mesh(back.string());
  auto pairs = [](const mg::Mesh& x) {
    std::set<std::array<int, 3>> s;
    for (const mg::Mesh::Identification& id : x.identifications) s.insert({id.a, id.b, id.number});
    return s;
  };
  EXPECT_FALSE(a.identifications.empty());
  EXPECT_EQ(pairs(a), pairs(b));
  EXPECT_EQ(b.identification_types, std::vector<int>{2});
}

// Gmsh 4.8 reads the $Periodic section of .msh 4.1: the image face's
// master, the node pairs and the translation (2.2 has none: see
// io/msh_format.cpp).
TEST(Language, PeriodicReadByGmsh) {
  if (std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3-gmsh missing";
  const Meshed v = mesh("periodic", "0.3");
  ASSERT_EQ(v.status, 0);
  const size_t pairs = mg::io::read_mesh(tmp("periodic.vol").string()).identifications.size();
  for (const std::string version : {"4.1"}) {
    const fs::path msh = tmp("periodic_gmsh" + version + ".msh");
    ASSERT_EQ(mesher(kLang + "periodic.geo -h 0.3 -q --msh-version " + version + " -o " + msh.string()).status, 0);
    const std::string out = peer::run_command(
        "/usr/bin/python3 -c 'import gmsh\n"
        "gmsh.initialize(); gmsh.option.setNumber(\"General.Terminal\", 0); gmsh.open(\"" + msh.string() + "\")\n"
        "for d, t in gmsh.model.getEntities(2):\n"
        "    tm, n, nm, a = gmsh.model.mesh.getPeriodicNodes(d, t)\n"
        "    if tm != t and len(n): print(\"link\", t, tm, len(n), *a[:4])\n"
        "gmsh.finalize()' 2>&1");
    std::smatch s;
    ASSERT_TRUE(std::regex_search(out, s, std::regex("link ([0-9]+) ([0-9]+) ([0-9]+) 1.0 0.0 0.0 2.0"))) << version << ": " << out;
    EXPECT_NE(s[1].str(), s[2].str());
    // As many node pairs as the .vol has identifications at this h.
    EXPECT_EQ(std::stoul(s[3].str()), pairs) << version;
  }
}

// identify closesurfaces on a slab 0.05 thick: a layer of prisms, no tet
// (tests/app/prism_layer_test.cpp has the rest), volume 0.05 exactly.
TEST(Language, CloseSurfacesPrismLayer) {
  const Meshed m = mesh("closesurfaces", "0.5");
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(m.tets, 0);
  const std::string json = slurp(tmp("closesurfaces.json"));
  std::smatch s;
  ASSERT_TRUE(std::regex_search(json, s, std::regex("\"prisms\": ([0-9]+), \"prism_volume\": ([-0-9.eE+]+)"))) << json;
  EXPECT_GT(std::stoll(s[1].str()), 0);
  EXPECT_NEAR(std::stod(s[2].str()), 0.05, 1e-12);
}

// A periodic plane that bounds no face of the tlo is an error, not ignored.
TEST(Language, PeriodicPlaneOffTheTlo) {
  const fs::path geo = tmp("periodic_off.geo");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid left = plane (-3, 0, 0; -1, 0, 0);\n"
                        "solid far = plane (5, 0, 0; 1, 0, 0);\n"
                        "solid cell = orthobrick (0, 0, 0; 1, 1, 1);\n"
                        "identify periodic left far;\n"
                        "tlo cell;\n";
  const Result r = mesher(geo.string() + " -h 0.5 -q -o " + tmp("periodic_off.vol").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("identify periodic left far: 'left' bounds no face of a tlo"), std::string::npos) << r.err;
}
