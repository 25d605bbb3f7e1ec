// Degenerate geometry through the volume stage (issue 9, "Hostile and
// degenerate input"; issue 6, geometry Netgen 6.2 fails on): the cases in
// degenerate/ with the outcome listed in degenerate/EXPECTED. Each ends in
// a volume mesh that the test re-checks (check::check_volume_mesh on the
// written file) or in the listed exit status and message, within a bound
// given by construction: the mesher runs under `timeout 120` (a hang is
// status 124, a failure here, never a stuck test). Coarse h keeps the whole
// folder at a few seconds of meshing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../app/run_mesher.h"
#include "check/mesh_check.h"
#include "csg/parse.h"
#include "io/read_mesh.h"
#include "mesh/element_quality.h"

namespace fs = std::filesystem;
using mesher_test::Result;
using mesher_test::tmp;

namespace {

const std::string kDir = std::string(MESHER_SOURCE_DIR) + "/tests/hostile/degenerate";

struct Case {
  std::string file, args, status, outcome;  // status "0", "1", "2", "known" or "long"
};

// A shell command with its exit status and stderr (-1: killed by a signal).
Result run(const std::string& cmd) {
  const fs::path out = tmp("stdout"), err = tmp("stderr");
  const int rc = std::system((cmd + " >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, mesher_test::slurp(out), mesher_test::slurp(err)};
}

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

std::vector<Case> read_cases() {
  std::vector<Case> v;
  std::istringstream in(mesher_test::slurp(kDir + "/EXPECTED"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    size_t a = 0;
    for (int k = 0; k < 3; ++k) {
      const size_t b = line.find('|', a);
      if (b == std::string::npos) break;
      f.push_back(trim(line.substr(a, b - a)));
      a = b + 1;
    }
    if (f.size() != 3) {
      ADD_FAILURE() << "bad EXPECTED line: " << line;
      continue;
    }
    v.push_back({f[0], f[1], f[2], trim(line.substr(a))});
  }
  return v;
}

TEST(DegenerateVolume, EveryCaseIsListed) {
  const std::vector<Case> cases = read_cases();
  std::set<std::string> listed;
  for (const Case& c : cases) listed.insert(c.file);
  for (const auto& e : fs::directory_iterator(kDir))
    if (e.path().extension() == ".geo") { EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path(); }
  for (const std::string& f : listed) EXPECT_TRUE(fs::exists(kDir + "/" + f)) << f;
  EXPECT_GE(cases.size(), 30u);
}

TEST(DegenerateVolume, EachCaseHasItsExpectedOutcome) {
  int n = 0;
  for (const Case& c : read_cases()) {
    const std::string in = kDir + "/" + c.file;
    if (c.status == "known" || c.status == "long") {
      std::printf("%s, not run: %s %s: %s\n", c.status == "known" ? "known problem" : "valid but long",
                  c.file.c_str(), c.args.c_str(), c.outcome.c_str());
      continue;
    }
    SCOPED_TRACE(c.file + " " + c.args);
    const std::string out = tmp("case" + std::to_string(n++) + ".vol").string();
    const Result r = run("timeout 120 " + mesher_test::kMesher + " " + in + " " + c.args + " -q -o " + out);
    EXPECT_NE(r.status, 124) << "timed out (a hang)";
    EXPECT_EQ(std::to_string(r.status), c.status) << r.err;
    if (std::to_string(r.status) != c.status) continue;
    if (c.status == "0") {
      ASSERT_EQ(c.outcome, "valid");
      const mg::Mesh m = mg::io::read_mesh(out);
      const mg::check::Report rep = mg::check::check_volume_mesh(m);
      EXPECT_TRUE(rep.ok) << rep.to_string();
      const mg::csg::Geometry g = mg::csg::parse_file(in);
      std::vector<long> per_domain(g.tlos.size() + 1, 0);
      for (mg::Index t = 0; t < m.num_tets(); ++t) {
        const int d = m.tet(t).domain;
        ASSERT_GE(d, 1);
        ASSERT_LE(d, static_cast<int>(g.tlos.size()));
        ++per_domain[d];
      }
      for (size_t d = 1; d <= g.tlos.size(); ++d) EXPECT_GT(per_domain[d], 0) << "domain " << d;
    } else {
      std::string want = c.outcome;
      if (want.rfind("FILE", 0) == 0) want = in + want.substr(4);
      const std::string first = r.err.substr(0, r.err.find('\n'));
      EXPECT_EQ(first.rfind(want, 0), 0u) << "got: " << first;
      EXPECT_FALSE(fs::exists(out)) << "a failed run wrote its output";
    }
  }
}

// Issue 19: a wall 1/37 of h thick is spanned by flat tets that the
// volume front's flat step makes (counted in the report), and the mesh
// fills the hollowed cube exactly (planar faces: the volume is exact up
// to rounding), so no piece of the wall is missing or doubled.
TEST(DegenerateVolume, ThinWallIsClosedByFlatTets) {
  const std::string in = kDir + "/thin_box_wall.geo";
  const std::string out = tmp("thin_wall.vol").string(), rep = tmp("thin_wall.json").string();
  const Result r =
      run("timeout 120 " + mesher_test::kMesher + " " + in + " -h 1.5 -q -o " + out + " --report " + rep);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = mesher_test::slurp(rep);
  std::smatch mt;
  ASSERT_TRUE(std::regex_search(json, mt, std::regex("\"flat_tets\": ([0-9]+)"))) << json;
  EXPECT_GT(std::stol(mt[1]), 0) << "the wall closed without a flat tet: this test no longer tests the flat step";
  const mg::Mesh m = mg::io::read_mesh(out);
  EXPECT_TRUE(mg::check::check_volume_mesh(m).ok);
  double vol = 0;
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    const auto& v = m.tet(t).v;
    vol += std::abs(mg::tet_volume(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])));
  }
  const double exact = 8.0 * 8 * 8 - 5.0 * 5 * 4.96;
  EXPECT_NEAR(vol, exact, 1e-9 * exact);
}

// Issue 20, Netgen's boxcyl.geo (its singular edge, the cylinders' feet on
// the box) at h 0.109 took 43x Netgen 6.2's CPU: with a lattice core the
// shell got stuck near the edge, where the singular size falls to h / 8
// with slope 0.5 (784 failed fills, 411 repairs; without a core 17 and 4).
// post_singular_edge.geo is that edge on one post: by default no core is
// made where singular entities grade the size (the main binary made one of
// 3064 tets here, 5x the CPU of the front alone).
TEST(DegenerateVolume, SingularEdgeGetsNoLatticeCoreByDefault) {
  const std::string in = kDir + "/post_singular_edge.geo";
  const std::string out = tmp("post_singular.vol").string(), rep = tmp("post_singular.json").string();
  const Result r =
      run("timeout 120 " + mesher_test::kMesher + " " + in + " -h 0.109 -q -o " + out + " --report " + rep);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = mesher_test::slurp(rep);
  std::smatch mt;
  ASSERT_TRUE(std::regex_search(json, mt, std::regex("\"core_tets\": ([0-9]+)"))) << json;
  EXPECT_EQ(std::stol(mt[1]), 0);
  EXPECT_TRUE(mg::check::check_volume_mesh(mg::io::read_mesh(out)).ok);
}

// Issue 19, random seed 57 (half_shell_thin_wall.geo): with the close-edge
// aspect at curved walls the rim strip of the cut plane, 0.03 wide, takes
// triangles of three rim points (slivers), and the volume front ended in a
// pocket of zero volume on one of them that no tier of the grown star
// closes (every tet on the sliver is below 1e-3): the last resort before a
// face is parked, a grown star at floor 1e-6, closes it. The tets: within 3x
// of Netgen 6.2's 7112 at this h (24676 with h = d across the rim).
TEST(DegenerateVolume, HalfShellRimClosesByTheLastGrownStar) {
  const std::string in = kDir + "/half_shell_thin_wall.geo";
  const std::string out = tmp("half_shell.vol").string();
  const Result r = run("MG_FRONT3D_TRACE=1 timeout 120 " + mesher_test::kMesher + " " + in +
                       " -h 0.267799 -q -o " + out);
  ASSERT_EQ(r.status, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  EXPECT_NE(r.err.find("last fill step"), std::string::npos)
      << "the front closed without the last grown star: this test no longer tests it";
  const mg::Mesh m = mg::io::read_mesh(out);
  EXPECT_TRUE(mg::check::check_volume_mesh(m).ok);
  EXPECT_LT(m.num_tets(), 3 * 7112);
  double vol = 0;
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    const auto& v = m.tet(t).v;
    vol += std::abs(mg::tet_volume(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])));
  }
  const double R = 3.399838, r0 = 3.369543, exact = 2.0 / 3.0 * M_PI * (R * R * R - r0 * r0 * r0);
  EXPECT_NEAR(vol, exact, 0.01 * exact);  // the chords of the spheres' triangles
}

// Issue 19: a cone's apex on the boundary is a special point (section 3,
// grad f = 0 there) and a vertex of the mesh: the cone's face closes onto
// it with a fan of triangles that share it, and the curvature size stays
// bounded there (size3d::SizeOptions::apex_radius), so the tet count does
// too. The bound: Netgen 6.2 fails on these files (the surface refines
// towards the apex without end: 1.5M triangles on the 5 degree tip);
// at -h 0.5 it meshes the same cones truncated 2% below the tip (a disc of
// radius 0.0017 and 0.0115 at z = 0.98) with kNetgenTets tets, the
// surface refined down to that disc. Within 3 times of that (the 30 degree
// tip on or in a ball: the 30 degree cone's figure; Netgen gives an empty
// mesh there).
constexpr long kSharpNetgenTets = 7925, kWideNetgenTets = 906;

TEST(DegenerateVolume, ConeApexIsAVertexAndTetsStayBounded) {
  struct Apex {
    const char* file;
    long netgen_truncated_tets;  // Netgen 6.2 at -h 0.5 on the truncated cone (see above)
  };
  for (const Apex& c : {Apex{"sharp_cone_tip.geo", kSharpNetgenTets}, Apex{"wide_cone_tip.geo", kWideNetgenTets},
                        Apex{"cone_in_sphere_sector.geo", kWideNetgenTets}, Apex{"cone_tip_on_sphere.geo", kWideNetgenTets}}) {
    SCOPED_TRACE(c.file);
    const std::string in = kDir + "/" + c.file, out = tmp(std::string(c.file) + ".vol").string();
    const Result r = run("timeout 120 " + mesher_test::kMesher + " " + in + " -h 0.5 -q -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const mg::Mesh m = mg::io::read_mesh(out);
    ASSERT_TRUE(mg::check::check_volume_mesh(m).ok);
    mg::Index at = -1;
    for (mg::Index p = 0; p < m.num_points(); ++p) {
      const auto& x = m.point(p);
      if (std::hypot(x[0], x[1], x[2] - 1) < 1e-12) at = p;
    }
    ASSERT_GE(at, 0) << "the apex is not a mesh point";
    long tets_at = 0, tris_at = 0;
    for (mg::Index t = 0; t < m.num_tets(); ++t)
      for (mg::Index v : m.tet(t).v) tets_at += v == at;
    for (mg::Index t = 0; t < m.num_triangles(); ++t)
      for (mg::Index v : m.triangle(t).v) tris_at += v == at;
    EXPECT_GE(tris_at, 3) << "the surface does not close onto the apex";
    EXPECT_GE(tets_at, 1);
    EXPECT_LE(m.num_tets(), 3 * c.netgen_truncated_tets);
    EXPECT_GE(3 * m.num_tets(), c.netgen_truncated_tets / 10) << "far coarser than Netgen: check the apex size";
  }
}

// Two cones touching at their tips in one domain (both nappes of the cone
// bound it at the apex): the apex is a mesh vertex with two closed fans of
// triangles, one on each nappe (z < 1 and z > 1), and tets on both sides;
// no triangle and no tet has points on both sides but the apex (the two
// parts meet only there). Netgen 6.2 meshes it (45920 tets at -h 0.5, with
// no point at the apex); within 3 times of that.
TEST(DegenerateVolume, ConesTouchingAtTipsInOneDomainShareTheApex) {
  const std::string in = kDir + "/cones_touching_at_tips.geo", out = tmp("cones_tips.vol").string();
  const Result r = run("timeout 120 " + mesher_test::kMesher + " " + in + " -h 0.5 -q -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh m = mg::io::read_mesh(out);
  ASSERT_TRUE(mg::check::check_volume_mesh(m).ok);
  mg::Index at = -1;
  for (mg::Index p = 0; p < m.num_points(); ++p)
    if (std::hypot(m.point(p)[0], m.point(p)[1], m.point(p)[2] - 1) < 1e-12) at = p;
  ASSERT_GE(at, 0) << "the apex is not a mesh point";
  // Side of a point: -1 below the apex, +1 above, 0 the apex.
  auto side = [&](mg::Index p) { return p == at ? 0 : m.point(p)[2] < 1 ? -1 : 1; };
  long below = 0, above = 0;
  for (mg::Index t = 0; t < m.num_triangles(); ++t) {
    int lo = 0, hi = 0;
    bool apex = false;
    for (mg::Index v : m.triangle(t).v) {
      lo += side(v) < 0, hi += side(v) > 0;
      apex = apex || v == at;
    }
    EXPECT_FALSE(lo > 0 && hi > 0) << "triangle " << t << " spans the apex";
    if (apex) (lo > 0 ? below : above) += 1;
  }
  EXPECT_GE(below, 3) << "no fan of the lower nappe closes onto the apex";
  EXPECT_GE(above, 3) << "no fan of the upper nappe closes onto the apex";
  long tets_at = 0;
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    int lo = 0, hi = 0;
    for (mg::Index v : m.tet(t).v) lo += side(v) < 0, hi += side(v) > 0, tets_at += v == at;
    EXPECT_FALSE(lo > 0 && hi > 0) << "tet " << t << " spans the apex";
  }
  EXPECT_GE(tets_at, 2);
  EXPECT_LE(m.num_tets(), 3 * 45920);
}

}  // namespace
