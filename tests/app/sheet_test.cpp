// Surface tlos (issue 20; the paper's section 8, two-dimensional manifolds
// coupled to volume domains): `tlo SOLID SURFACE;` meshes the part of
// SURFACE inside SOLID. The three examples of examples/csg/language/sheet_*
// are meshed by `mesher` (which checks its own mesh, exit 0 only for a
// valid one), checked again by `mesher --check`, and their files read back:
// the sheet's triangles are boundary elements with the same domain on both
// sides, each a face of exactly one tet on each side, its open edges where
// the geometry says.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "io/read_mesh.h"
#include "run_mesher.h"

using namespace mesher_test;

namespace {

const std::string kLang = std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/";

using Key = std::array<mg::Index, 3>;

Key sorted_key(std::array<mg::Index, 3> v, int* parity) {
  int p = 0;
  if (v[0] > v[1]) std::swap(v[0], v[1]), p ^= 1;
  if (v[1] > v[2]) std::swap(v[1], v[2]), p ^= 1;
  if (v[0] > v[1]) std::swap(v[0], v[1]), p ^= 1;
  *parity = p;
  return v;
}

double area(const mg::Mesh& m, const mg::Triangle& t) {
  const mg::Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return 0.5 * std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
}

// The sheet of a mesh: the triangles of bc `bc`.
struct Sheet {
  std::vector<mg::Index> tris;
  double area = 0;
  std::set<std::array<mg::Index, 2>> open_edges;  // edges of one sheet triangle
};

Sheet sheet_of(const mg::Mesh& m, int bc) {
  Sheet s;
  std::map<std::array<mg::Index, 2>, int> uses;
  for (mg::Index i = 0; i < m.num_triangles(); ++i) {
    const mg::Triangle& t = m.triangle(i);
    if (m.face_descriptor(t.face).bc != bc) continue;
    s.tris.push_back(i);
    s.area += area(m, t);
    for (int k = 0; k < 3; ++k) {
      const mg::Index a = t.v[k], b = t.v[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [e, n] : uses)
    if (n == 1) s.open_edges.insert(e);
  return s;
}

// Per sheet triangle, the tets having it as a face on its positive side
// (its normal points into the tet) and on its negative side.
std::vector<std::array<int, 2>> tets_beside(const mg::Mesh& m, const Sheet& s) {
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};  // outward
  std::map<Key, std::pair<int, size_t>> at;  // key -> (parity, index in s.tris)
  for (size_t i = 0; i < s.tris.size(); ++i) {
    int p;
    const Key k = sorted_key(m.triangle(s.tris[i]).v, &p);
    at[k] = {p, i};
  }
  std::vector<std::array<int, 2>> n(s.tris.size(), {0, 0});
  for (const mg::Tet& t : m.tets())
    for (const auto& f : kFace) {
      int p;
      auto it = at.find(sorted_key({t.v[f[0]], t.v[f[1]], t.v[f[2]]}, &p));
      if (it == at.end()) continue;
      // The tet's outward face has the triangle's orientation: the tet is
      // on the triangle's negative side.
      ++n[it->second.second][p == it->second.first ? 1 : 0];
    }
  return n;
}

struct Meshed {
  Result r;
  double volume = -1;
  mg::Mesh mesh{3};
};

Meshed run(const std::string& name, const std::string& args) {
  const fs::path vol = tmp(name + ".vol"), rep = tmp(name + ".json");
  Meshed out;
  out.r = mesher(kLang + name + ".geo " + args + " -q -o " + vol.string() + " --report " + rep.string());
  if (out.r.status != 0) return out;
  std::smatch s;
  const std::string json = slurp(rep);
  if (std::regex_search(json, s, std::regex("\"volume\": \\{[^}]*\"volume\": ([-0-9.eE+]+)")))
    out.volume = std::stod(s[1].str());
  const Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << "mesher --check " << vol << ":\n" << c.out << c.err;
  out.mesh = mg::io::read_mesh(vol.string());
  return out;
}

}  // namespace

// -maxh=H on a surface tlo limits h on its surface, as -maxh on the
// surface's solid does: the two files give the same mesh, the sheet's
// triangles about 9 times as many as without it (h 0.3 -> 0.1) and no
// sheet edge much longer than H.
TEST(Sheet, MaxhOnTheSurfaceTlo) {
  const std::string head = "algebraic3d\nsolid box = orthobrick (0, 0, 0; 1, 1, 2);\n";
  const fs::path on_tlo = tmp("sheet_maxh_tlo.geo"), on_solid = tmp("sheet_maxh_solid.geo");
  std::ofstream(on_tlo) << head << "solid cut = plane (0.3, 0, 0; 1, 0, 0);\ntlo box;\n"
                                   "tlo box cut -bc=7 -maxh=0.1;\n";
  std::ofstream(on_solid) << head << "solid cut = plane (0.3, 0, 0; 1, 0, 0) -maxh=0.1;\ntlo box;\n"
                                     "tlo box cut -bc=7;\n";
  std::vector<mg::Mesh> meshes;
  for (const fs::path& geo : {on_tlo, on_solid}) {
    const fs::path vol = tmp(geo.stem().string() + ".vol");
    const Result r = mesher(geo.string() + " -h 0.3 -q -o " + vol.string());
    ASSERT_EQ(r.status, 0) << r.err;
    meshes.push_back(mg::io::read_mesh(vol.string()));
    EXPECT_EQ(slurp(vol), slurp(tmp("sheet_maxh_tlo.vol")));
  }
  const Sheet s = sheet_of(meshes[0], 7);
  const Meshed plain = run("sheet_through", "-h 0.3");
  ASSERT_EQ(plain.r.status, 0) << plain.r.err;
  EXPECT_GT(s.tris.size(), 5 * sheet_of(plain.mesh, 7).tris.size());
  double longest = 0;
  for (mg::Index t : s.tris)
    for (int k = 0; k < 3; ++k) {
      const mg::Vec3 &a = meshes[0].point(meshes[0].triangle(t).v[k]),
                     &b = meshes[0].point(meshes[0].triangle(t).v[(k + 1) % 3]);
      longest = std::max(longest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  EXPECT_LT(longest, 0.1 * 1.6);
}

// (1) The plane x = 0.3 through the whole box: an internal face of domain 1
// (1 x 2), its open edges on the box's faces, which are edges of the box's
// surface mesh too; the tets conform to it on both sides; volume 2.
TEST(Sheet, PlaneThroughTheBox) {
  const Meshed r = run("sheet_through", "-h 0.3");
  ASSERT_EQ(r.r.status, 0) << r.r.err;
  EXPECT_NEAR(r.volume, 2.0, 1e-9);
  const mg::Mesh& m = r.mesh;
  const Sheet s = sheet_of(m, 7);
  ASSERT_GT(s.tris.size(), 20u);
  EXPECT_NEAR(s.area, 2.0, 1e-9);
  for (mg::Index t : s.tris) {
    const mg::FaceDescriptor& fd = m.face_descriptor(m.triangle(t).face);
    EXPECT_EQ(fd.domain_in, 1);
    EXPECT_EQ(fd.domain_out, 1);
    for (mg::Index v : m.triangle(t).v) EXPECT_NEAR(m.point(v)[0], 0.3, 1e-12);
  }
  for (const auto& n : tets_beside(m, s)) EXPECT_EQ(n, (std::array<int, 2>{1, 1}));
  // The sheet's open edges: its boundary on the box (perimeter 2 (1 + 2)),
  // each also an edge of two triangles of the box's faces.
  std::map<std::array<mg::Index, 2>, int> box_uses;
  for (mg::Index i = 0; i < m.num_triangles(); ++i) {
    const mg::Triangle& t = m.triangle(i);
    if (m.face_descriptor(t.face).bc == 7) continue;
    for (int k = 0; k < 3; ++k)
      ++box_uses[{std::min(t.v[k], t.v[(k + 1) % 3]), std::max(t.v[k], t.v[(k + 1) % 3])}];
  }
  double perimeter = 0;
  for (const auto& e : s.open_edges) {
    EXPECT_EQ(box_uses[e], 2);
    const mg::Vec3 &a = m.point(e[0]), &b = m.point(e[1]);
    perimeter += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  }
  EXPECT_NEAR(perimeter, 6.0, 1e-9);
  // The name reaches the file.
  ASSERT_TRUE(m.bc_names.count(7));
  EXPECT_EQ(m.bc_names.at(7), "crack");
}

// (2) A disc of radius 0.3 ending inside the box: its free boundary (the
// circle) is an edge inside the domain, found as a curve of the plane and
// the boundary of the surface tlo's solid, which is no volume tlo.
TEST(Sheet, DiscEndingInsideTheVolume) {
  const Meshed r = run("sheet_inside", "-h 0.2");
  ASSERT_EQ(r.r.status, 0) << r.r.err;
  EXPECT_NEAR(r.volume, 1.0, 1e-9);
  const mg::Mesh& m = r.mesh;
  const Sheet s = sheet_of(m, 10);
  ASSERT_GT(s.tris.size(), 10u);
  // An inscribed polygon of the circle: a little less than pi r^2.
  EXPECT_LT(s.area, M_PI * 0.09);
  EXPECT_GT(s.area, 0.97 * M_PI * 0.09);
  for (mg::Index t : s.tris) {
    const mg::FaceDescriptor& fd = m.face_descriptor(m.triangle(t).face);
    EXPECT_EQ(fd.domain_in, 1);
    EXPECT_EQ(fd.domain_out, 1);
  }
  for (const auto& n : tets_beside(m, s)) EXPECT_EQ(n, (std::array<int, 2>{1, 1}));
  // Its open edges are on the circle, none on the box.
  ASSERT_GE(s.open_edges.size(), 8u);
  for (const auto& e : s.open_edges)
    for (mg::Index v : e) {
      const mg::Vec3& p = m.point(v);
      EXPECT_NEAR(std::hypot(p[0] - 0.5, p[1] - 0.5), 0.3, 1e-9);
      EXPECT_NEAR(p[2], 0.5, 1e-12);
    }
  // The free boundary is inside the domain: each open edge is a tet edge.
  std::set<std::array<mg::Index, 2>> tet_edges;
  for (const mg::Tet& t : m.tets())
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) tet_edges.insert({std::min(t.v[i], t.v[j]), std::max(t.v[i], t.v[j])});
  for (const auto& e : s.open_edges) EXPECT_TRUE(tet_edges.count(e));
}

// (3) A surface tlo alone: a spherical cap, a surface mesh only, from the
// surface stage and from the volume stage (nothing to fill).
TEST(Sheet, SurfaceTloAlone) {
  for (const std::string stage : {"surface", "volume"}) {
    SCOPED_TRACE(stage);
    const Meshed r = run("sheet_alone", "-h 0.25 --stage " + stage);
    ASSERT_EQ(r.r.status, 0) << r.r.err;
    const mg::Mesh& m = r.mesh;
    EXPECT_EQ(m.num_tets(), 0);
    const Sheet s = sheet_of(m, 8);
    ASSERT_EQ(static_cast<mg::Index>(s.tris.size()), m.num_triangles());
    ASSERT_GT(s.tris.size(), 40u);
    const double cap = 2 * M_PI * 0.8;
    EXPECT_LT(s.area, cap);
    EXPECT_GT(s.area, 0.97 * cap);
    for (mg::Index t : s.tris) {
      const mg::FaceDescriptor& fd = m.face_descriptor(m.triangle(t).face);
      EXPECT_EQ(fd.domain_in, 0);
      EXPECT_EQ(fd.domain_out, 0);
      for (mg::Index v : m.triangle(t).v) {
        const mg::Vec3& p = m.point(v);
        EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 1.0, 1e-9);
        EXPECT_GE(p[2], 0.2 - 1e-12);
      }
    }
    ASSERT_FALSE(s.open_edges.empty());
    for (const auto& e : s.open_edges)
      for (mg::Index v : e) EXPECT_NEAR(m.point(v)[2], 0.2, 1e-12);
    EXPECT_EQ(m.bc_names.count(8) ? m.bc_names.at(8) : "", "cap");
  }
}

// The surface of a surface tlo is a solid of one surface.
TEST(Sheet, SurfaceOfSeveralSurfacesIsAnError) {
  const fs::path geo = tmp("sheet_two_surfaces.geo");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid box = orthobrick (0, 0, 0; 1, 1, 1);\n"
                        "solid slab = plane (0, 0, 0.5; 0, 0, 1) and plane (0, 0, 0.2; 0, 0, -1);\n"
                        "tlo box;\n"
                        "tlo box slab;\n";
  const Result r = mesher(geo.string() + " -h 0.5 -q -o " + tmp("sheet_two_surfaces.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("5:9: error: 'slab' has 2 surfaces: the surface of a surface tlo"), std::string::npos)
      << r.err;
}

// A sheet through the interface of two tlos and out of both: its parts in
// domain 1, in domain 2 and outside (0) are three faces; the points where
// its boundary meets the tlos' faces are found from its solid and each tlo.
TEST(Sheet, AcrossTwoDomainsAndOutside) {
  const fs::path geo = tmp("sheet_two.geo"), vol = tmp("sheet_two.vol");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid a = orthobrick (0, 0, 0; 1, 1, 1);\n"
                        "solid b = orthobrick (1, 0, 0; 2, 1, 1);\n"
                        "solid reg = orthobrick (0.5, -1, -1; 1.5, 2, 2);\n"
                        "solid mid = plane (0, 0, 0.5; 0, 0, 1);\n"
                        "tlo a;\n"
                        "tlo b;\n"
                        "tlo reg mid -bc=9;\n";
  const Result r = mesher(geo.string() + " -h 0.25 -q -o " + vol.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh m = mg::io::read_mesh(vol.string());
  std::map<int, double> area_in;  // domain -> sheet area there
  const Sheet s = sheet_of(m, 9);
  for (mg::Index t : s.tris) {
    const mg::FaceDescriptor& fd = m.face_descriptor(m.triangle(t).face);
    EXPECT_EQ(fd.domain_in, fd.domain_out);
    area_in[fd.domain_in] += area(m, m.triangle(t));
  }
  ASSERT_EQ(area_in.size(), 3u);
  EXPECT_NEAR(area_in[0], 2.0, 1e-9);
  EXPECT_NEAR(area_in[1], 0.5, 1e-9);
  EXPECT_NEAR(area_in[2], 0.5, 1e-9);
  for (const auto& n : tets_beside(m, s)) EXPECT_TRUE(n == (std::array<int, 2>{1, 1}) || n == (std::array<int, 2>{0, 0}));
  EXPECT_EQ(mesher("--check " + vol.string()).status, 0);
}

// A closed sheet without edges (a sphere inside the box) gets a seed, as a
// closed face between two domains does: no open edge, tets on both sides.
TEST(Sheet, ClosedSphereInsideTheBox) {
  const fs::path geo = tmp("sheet_ball.geo"), vol = tmp("sheet_ball.vol");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid box = orthobrick (0, 0, 0; 2, 2, 2);\n"
                        "solid ball = sphere (1, 1, 1; 0.5);\n"
                        "tlo box;\n"
                        "tlo box ball -bc=9;\n";
  const Result r = mesher(geo.string() + " -h 0.3 -q -o " + vol.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh m = mg::io::read_mesh(vol.string());
  const Sheet s = sheet_of(m, 9);
  ASSERT_GT(s.tris.size(), 50u);
  EXPECT_TRUE(s.open_edges.empty());
  EXPECT_LT(s.area, M_PI);
  EXPECT_GT(s.area, 0.97 * M_PI);
  for (const auto& n : tets_beside(m, s)) EXPECT_EQ(n, (std::array<int, 2>{1, 1}));
}

// A surface tlo on a face of the volume mesh (Netgen's tutorial
// circle_on_cube marks a disc on a cube's top this way): the part of the
// face inside the tlo's solid is a face of its own with the tlo's bc, name
// and colour, the solid's curves on the face split it, and the two parts
// together are the whole face. examples/csg/language/sheet_on_face.geo: a
// disc of radius 0.3 on the interface z = 1 of two stacked blocks, the
// strip x > 1.5 of the top z = 2 (-bc=20).
TEST(Sheet, OnAFaceOfTheVolumeMesh) {
  const Meshed r = run("sheet_on_face", "-h 0.2");
  ASSERT_EQ(r.r.status, 0) << r.r.err;
  EXPECT_NEAR(r.volume, 4.0, 1e-9);
  const mg::Mesh& m = r.mesh;
  int disc_bc = -1;
  for (const auto& [bc, name] : m.bc_names)
    if (name == "disc") disc_bc = bc;
  ASSERT_GT(disc_bc, 0) << "no bc named disc";
  ASSERT_TRUE(m.bc_names.count(20));
  EXPECT_EQ(m.bc_names.at(20), "strip");
  // Area on the plane z = c between the domains {a, b}, apart from bc `bc`.
  auto area_on = [&](double z, int a, int b, int bc, bool of_bc) {
    double s = 0;
    for (mg::Index i = 0; i < m.num_triangles(); ++i) {
      const mg::Triangle& t = m.triangle(i);
      const mg::FaceDescriptor& fd = m.face_descriptor(t.face);
      if ((fd.bc == bc) != of_bc) continue;
      if (std::minmax(fd.domain_in, fd.domain_out) != std::minmax(a, b)) continue;
      bool on = true;
      for (mg::Index v : t.v) on = on && std::abs(m.point(v)[2] - z) < 1e-12;
      if (on) s += area(m, t);
    }
    return s;
  };
  const Sheet disc = sheet_of(m, disc_bc);
  ASSERT_GT(disc.tris.size(), 20u);
  // An inscribed polygon of the circle, on the interface, between 1 and 2.
  EXPECT_LT(disc.area, M_PI * 0.09);
  EXPECT_GT(disc.area, 0.97 * M_PI * 0.09);
  EXPECT_NEAR(area_on(1, 1, 2, disc_bc, true), disc.area, 1e-12);
  EXPECT_NEAR(area_on(1, 1, 2, disc_bc, false) + disc.area, 2.0, 1e-9);
  for (const auto& e : disc.open_edges)
    for (mg::Index v : e) EXPECT_NEAR(std::hypot(m.point(v)[0] - 1, m.point(v)[1] - 0.5), 0.3, 1e-9);
  // One tet of each block on each side of every disc triangle.
  for (const auto& n : tets_beside(m, disc)) EXPECT_EQ(n, (std::array<int, 2>{1, 1}));
  std::set<int> beside;
  for (const mg::Tet& t : m.tets())
    for (mg::Index v : t.v)
      if (std::abs(m.point(v)[2] - 1) < 1e-12 && std::hypot(m.point(v)[0] - 1, m.point(v)[1] - 0.5) < 0.2)
        beside.insert(t.domain);
  EXPECT_EQ(beside, (std::set<int>{1, 2}));
  // The strip: 0.5 x 1 of the top, the rest of it 1.5 x 1.
  EXPECT_NEAR(area_on(2, 2, 0, 20, true), 0.5, 1e-9);
  EXPECT_NEAR(area_on(2, 2, 0, 20, false), 1.5, 1e-9);
  // The disc's colour reaches the .vol (face_colours) and comes back.
  bool red = false;
  for (mg::Index f = 0; f < m.num_face_descriptors(); ++f) {
    const mg::FaceDescriptor& fd = m.face_descriptor(f);
    if (fd.bc == disc_bc) red = fd.colour && *fd.colour == (std::array<double, 3>{1, 0, 0});
  }
  EXPECT_TRUE(red);
}
