// The sizing options of issues 19 and 20 as a user meets them: Netgen's
// --fineness presets (explicit options win), --segments-per-edge, the
// mesh-size file (--meshsize-file, Netgen's -meshsizefile) with its errors,
// and the tutorial cone's count at h 0.15 against a stored Netgen figure.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/read_mesh.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path f = tmp(name);
  std::ofstream(f) << text;
  return f;
}

// A 10 x 10 x 10 box: 12 edges of length 10.
fs::path box_geo() { return write("box10.geo", "algebraic3d\nsolid b = orthobrick (0, 0, 0; 10, 10, 10);\ntlo b;\n"); }

// Netgen's tutorial cone (tutorials/cone.geo): radius 1 at x = 0 to 0.1 at x = 3.
fs::path tutorial_cone() {
  return write("tutorial_cone.geo",
               "algebraic3d\nsolid cutcone = cone (0, 0, 0; 1; 3, 0, 0; 0.1)\n"
               "  and plane (0, 0, 0; -1, 0, 0)\n  and plane (3, 0, 0; 1, 0, 0);\ntlo cutcone;\n");
}

// The number after "key": in a JSON text (first occurrence), or -1.
double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1;
  return std::stod(m[1]);
}

std::string json_string(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": \"([^\"]*)\""))) return "";
  return m[1];
}

// Tets whose centroid is within r of c.
long tets_near(const mg::Mesh& m, const std::array<double, 3>& c, double r) {
  long n = 0;
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      double s = 0;
      for (mg::Index v : m.tet(t).v) s += m.point(v)[k];
      d2 += (s / 4 - c[k]) * (s / 4 - c[k]);
    }
    if (d2 < r * r) ++n;
  }
  return n;
}

}  // namespace

TEST(SizingOptions, FinenessSetsNetgensValuesAndExplicitOptionsWin) {
  struct Row {
    const char* name;
    double safety, segments, grading;
  } rows[] = {{"very-coarse", 1, 0.3, 0.7}, {"coarse", 1.5, 0.5, 0.5}, {"moderate", 2, 1, 0.3},
              {"fine", 3, 2, 0.2}, {"very-fine", 5, 3, 0.1}};
  const fs::path rep = tmp("fineness.json");
  for (const Row& r : rows) {
    ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage edges -q --fineness " + r.name + " --report " +
                     rep.string()).status, 0) << r.name;
    const std::string j = slurp(rep);
    EXPECT_EQ(json_value(j, "curvature_safety"), r.safety) << r.name;
    EXPECT_EQ(json_value(j, "segments_per_edge"), r.segments) << r.name;
    EXPECT_EQ(json_value(j, "grading"), r.grading) << r.name;
    EXPECT_EQ(json_string(j, "fineness"), r.name);
  }
  // An explicit option wins, before or after the preset.
  for (const std::string args : {"--grading 0.45 --fineness fine", "--fineness fine --grading 0.45"}) {
    ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage edges -q " + args + " --report " + rep.string()).status, 0);
    const std::string j = slurp(rep);
    EXPECT_EQ(json_value(j, "grading"), 0.45) << args;
    EXPECT_EQ(json_value(j, "curvature_safety"), 3) << args;
    EXPECT_EQ(json_value(j, "segments_per_edge"), 2) << args;
  }
  // No preset: the defaults, segments per edge off.
  ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage edges -q --report " + rep.string()).status, 0);
  EXPECT_EQ(json_value(slurp(rep), "segments_per_edge"), 0);
  EXPECT_EQ(json_string(slurp(rep), "fineness"), "none");
  Result bad = mesher(box_geo().string() + " -h 20 -q --fineness medium -o " + tmp("x.vol").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("option '--fineness' needs very-coarse, coarse, moderate, fine or very-fine, not 'medium'"),
            std::string::npos) << bad.err;
  bad = mesher(box_geo().string() + " -h 20 -q --segments-per-edge -1 -o " + tmp("x.vol").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("option '--segments-per-edge' needs a value >= 0"), std::string::npos) << bad.err;
}

TEST(SizingOptions, SegmentsPerEdgeSplitsShortEdges) {
  // At h 20 each edge of length 10 is one segment; with N = 4 it is 4
  // (h <= 10 / 4).
  const fs::path rep = tmp("spe.json");
  ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage surface -q --report " + rep.string()).status, 0);
  const std::string j0 = slurp(rep);
  EXPECT_EQ(json_value(j0, "edge_segments"), 12);
  ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage surface -q --segments-per-edge 4 --report " + rep.string())
                .status, 0);
  const std::string j4 = slurp(rep);
  EXPECT_EQ(json_value(j4, "edge_segments"), 48);
  // --fineness very-fine: 3 per edge.
  ASSERT_EQ(mesher(box_geo().string() + " -h 20 --stage surface -q --fineness very-fine --report " + rep.string())
                .status, 0);
  EXPECT_EQ(json_value(slurp(rep), "edge_segments"), 36);
}

TEST(SizingOptions, MeshSizeFileRefinesAtItsPointsAndSegments) {
  const fs::path none = tmp("ms_none.vol"), pts = tmp("ms_points.vol"), seg = tmp("ms_segment.vol");
  const std::string in = box_geo().string() + " -h 2 -q ";
  ASSERT_EQ(mesher(in + "-o " + none.string()).status, 0);
  // A point on the top face's centre with h 0.4 (the count of points may
  // end the file), and a segment along the face y = 0 from (1, 0, 5) to
  // (9, 0, 5) with h 0.5.
  const fs::path f1 = write("top.msz", "1\n5 5 10 0.4\n");
  const fs::path f2 = write("segment.msz", "# a line on the face y = 0\n0\n1\n1 0 5  9 0 5  0.5\n");
  const fs::path rep = tmp("ms.json");
  ASSERT_EQ(mesher(in + "--meshsize-file " + f1.string() + " -o " + pts.string() + " --report " + rep.string()).status,
            0);
  EXPECT_EQ(json_value(slurp(rep), "meshsize_points"), 1);
  ASSERT_EQ(mesher(in + "--meshsize-file=" + f2.string() + " -o " + seg.string() + " --report " + rep.string()).status,
            0);
  EXPECT_EQ(json_value(slurp(rep), "meshsize_segments"), 1);
  const mg::Mesh m0 = mg::io::read_mesh(none.string()), m1 = mg::io::read_mesh(pts.string()),
                 m2 = mg::io::read_mesh(seg.string());
  // Within 1 of (5, 5, 9.5): 1 tet at h 2, 57 with the point (h 0.4 to
  // 0.7 there, ~0.03 a tet).
  const long c0 = tets_near(m0, {5, 5, 9.5}, 1), c1 = tets_near(m1, {5, 5, 9.5}, 1);
  EXPECT_GT(c1, 20 * std::max(1L, c0)) << c0 << " " << c1;
  const long s0 = tets_near(m0, {5, 0.5, 5}, 1), s2 = tets_near(m2, {5, 0.5, 5}, 1);
  EXPECT_GT(s2, 10 * std::max(1L, s0)) << s0 << " " << s2;
  // Far from both (a corner of the box): about the same.
  const long k0 = tets_near(m0, {0.5, 0.5, 0.5}, 1.5), k1 = tets_near(m1, {0.5, 0.5, 0.5}, 1.5);
  EXPECT_LE(k1, 2 * k0 + 5) << k0 << " " << k1;
}

TEST(SizingOptions, MeshSizeFileErrorsNameFileLineAndColumn) {
  struct Case {
    const char* text;
    const char* message;  // after FILE
  } cases[] = {
      {"2\n1 2 3 0.5\n4 5 x 0.5\n", ":3:5: error: expected z (a number), found 'x'"},
      {"1\n1 2 3 0\n", ":2:7: error: the mesh size h must be > 0"},
      {"1\n1 2 3\n", ":3:1: error: expected a mesh size h, found the end of the file"},
      {"-1\n", ":1:1: error: expected the number of points (an integer from 0 to 100000000), found '-1'"},
      {"0\n1\n0 0 0 1 1 1 0.5 7\n", ":3:17: error: unexpected '7' after the 1 segments"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const fs::path f = write("bad" + std::to_string(k++) + ".msz", c.text);
    Result r = mesher(box_geo().string() + " -h 2 -q --meshsize-file " + f.string() + " -o " + tmp("x.vol").string());
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_NE(r.err.find(f.string() + c.message), std::string::npos) << c.text << "\n" << r.err;
  }
  Result r = mesher(box_geo().string() + " -h 2 -q --meshsize-file /nonexistent/x.msz -o " + tmp("x.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/x.msz:1:1: error: cannot read the mesh-size file"), std::string::npos) << r.err;
}

// Issue 20: the tutorial cone at h 0.15. Netgen 6.2 makes 4402 tets at a
// volume error of -0.504 % (CSGeometry(FILE).GenerateMesh(maxh=0.15),
// measured 2026-12-24; stored, not run). With the per-surface curvature on
// the cone we made 47.2k; pointwise on cones 9.3k at -0.51 %; with the
// front's interior size 1.2 h (front3d::VolumeOptions::interior_size) 7982
// (8422 at 467f549).
TEST(SizingOptions, TutorialConeCountNearNetgens) {
  const fs::path rep = tmp("cone.json");
  ASSERT_EQ(mesher(tutorial_cone().string() + " -h 0.15 -q -o " + tmp("cone.vol").string() + " --report " +
                   rep.string()).status, 0);
  const std::string j = slurp(rep);
  const double tets = json_value(j, "tets");
  const double exact = M_PI * 3 / 3 * (1 + 0.1 + 0.01);
  const double err = std::abs(json_value(j, "volume") / exact - 1);
  constexpr double kNetgenTets = 4402, kNetgenError = 0.00504;
  EXPECT_LT(tets, 2 * kNetgenTets) << tets;  // issue 20 asks for 2x
  // Issue 20: no worse than Netgen's volume either. Measured: 8732 tets
  // (1.98x: the volume front's count varies by a few % with any change of
  // the surface), 2052 triangles, -0.494 % (with
  // SizeOptions::curvature_reach; without it 8422 tets, -0.513 %); Netgen
  // 6.2 at maxh 0.15: 4402 tets, 1858 triangles, -0.504 % (2026-12-24).
  EXPECT_LE(err, kNetgenError) << err;
}

// Issues 19, 20: the front's tets inside a domain match h as Netgen's do. A
// 10-cube at h 1 made 7360 tets of mean edge 1.10 h (1.09 h between interior
// points) when each step asked h; Netgen 6.2 makes 5520 tets, mean edge 1.18 h
// (1.26 h inside). With front3d::VolumeOptions::interior_size 1.2: 5987 tets,
// 1.16 h, 1.22 h inside, mean radius ratio 0.854 (was 0.853).
TEST(SizingOptions, CubeInteriorTetsMatchH) {
  const fs::path vol = tmp("cube_h1.vol"), rep = tmp("cube_h1.json");
  ASSERT_EQ(mesher(box_geo().string() + " -h 1 -q -o " + vol.string() + " --report " + rep.string()).status, 0);
  const mg::Mesh m = mg::io::read_mesh(vol.string());
  std::vector<char> on_surface(static_cast<size_t>(m.num_points()), 0);
  for (const mg::Triangle& t : m.triangles())
    for (mg::Index v : t.v) on_surface[static_cast<size_t>(v)] = 1;
  std::set<std::pair<mg::Index, mg::Index>> edges;
  for (const mg::Tet& t : m.tets())
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.insert(std::minmax(t.v[i], t.v[j]));
  double sum = 0, inner_sum = 0;
  int inner = 0;
  for (const auto& [a, b] : edges) {
    const mg::Vec3 &p = m.point(a), &q = m.point(b);
    const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    sum += l;
    if (!on_surface[static_cast<size_t>(a)] && !on_surface[static_cast<size_t>(b)]) inner_sum += l, ++inner;
  }
  ASSERT_GT(inner, 0);
  const double mean = sum / static_cast<double>(edges.size()), inner_mean = inner_sum / inner;
  std::printf("  %zu tets, mean edge %.3f h, between interior points %.3f h\n", m.tets().size(), mean, inner_mean);
  EXPECT_LT(m.tets().size(), 6500u);  // was 7360
  EXPECT_GT(mean, 1.13);              // was 1.10
  EXPECT_GT(inner_mean, 1.17);        // was 1.09; Netgen 1.26
  EXPECT_GE(json_value(slurp(rep), "radius_ratio_mean"), 0.845);
}

TEST(SizingOptions, TorusFactorRefinesOnlyTheTorus) {
  // Seed 91's torus (tests/front3d_csg/torus_size_test.cpp) at h 1.63 with
  // a sphere of the tube's radius beside it: F 2 halves the torus's h
  // (r / 2 -> r / 4), so its triangles grow about 4x; the report says F.
  const fs::path geo = write("torus_sphere.geo",
                             "algebraic3d\nsolid t = torus (0, 0, 0; 0, 0, 1; 1.642892; 0.562617);\n"
                             "solid s = sphere (5, 0, 0; 0.562617);\ntlo t;\ntlo s;\n");
  const fs::path rep = tmp("torus_factor.json");
  long tris[2] = {0, 0}, sphere[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string f = k == 0 ? "1" : "2";
    ASSERT_EQ(mesher(geo.string() + " -h 1.632711 --stage surface -q --torus-factor " + f + " --report " +
                     rep.string() + " -o " + tmp("torus_factor.vol").string()).status, 0) << f;
    const std::string j = slurp(rep);
    EXPECT_EQ(json_value(j, "torus_factor"), k + 1.0);
    const mg::Mesh m = mg::io::read_mesh(tmp("torus_factor.vol").string());
    for (const mg::Triangle& t : m.triangles()) ++(m.point(t.v[0])[0] > 3 ? sphere[k] : tris[k]);
  }
  // The sphere's h is r / 2 at either factor: the same mesh of it.
  EXPECT_EQ(sphere[1], sphere[0]);
  EXPECT_GT(sphere[0], 0);
  EXPECT_GT(tris[1], 3 * tris[0]) << tris[0] << " " << tris[1];
  EXPECT_LT(tris[1], 6 * tris[0]) << tris[0] << " " << tris[1];
  const Result bad = mesher(geo.string() + " -h 1 -q --torus-factor 0.5 -o " + tmp("x.vol").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("option '--torus-factor' needs a value >= 1"), std::string::npos) << bad.err;
}
