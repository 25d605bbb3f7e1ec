// The lattice core (front3d/lattice_core.h, `--core`) through the whole
// program: on a sphere and on a ball in a block (two domains), `--core on` against `--core off`
// after the improvement: a valid mesh (the program checks it; re-checked
// here), the same volume, quality within the slack (1 degree of min
// dihedral, 0.01 of mean radius ratio) and no tet below 20 degrees where
// the front alone has none, fewer front steps, and the same mesh on 1 and
// 2 threads. `auto` leaves a small domain to the front alone.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "io/read_mesh.h"
#include "mesh/element_quality.h"
#include "run_mesher.h"

namespace {

using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

// The integer after "key": in a JSON report.
long long report_int(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const size_t at = s.find("\"" + key + "\": ");
  if (at == std::string::npos) return -1;
  return std::stoll(s.substr(at + key.size() + 4));
}

struct CoreRun {
  mg::Mesh m{3};
  mg::check::TetQuality q;
  double volume = 0;
  long long steps = 0, core = 0;
};

CoreRun run(const std::string& geo, const std::string& args, const std::string& tag) {
  CoreRun out;
  const std::string vol = tmp(tag + ".vol").string(), rep = tmp(tag + ".json").string();
  const Result r = mesher(geo + " " + args + " -q -o " + vol + " --report " + rep);
  EXPECT_EQ(r.status, 0) << tag << ": " << r.err;
  if (r.status != 0) return out;
  out.m = mg::io::read_mesh(vol);
  const mg::check::Report chk = mg::check::check_volume_mesh(out.m);
  EXPECT_TRUE(chk.ok) << tag << ": " << chk.to_string();
  out.q = mg::check::tet_mesh_quality(out.m);
  for (const mg::Tet& t : out.m.tets())
    out.volume += mg::tet_volume(out.m.point(t.v[0]), out.m.point(t.v[1]), out.m.point(t.v[2]), out.m.point(t.v[3]));
  out.steps = report_int(rep, "steps");
  out.core = report_int(rep, "core_tets");
  return out;
}

void expect_core_as_good(const std::string& geo, const std::string& h, const std::string& tag, double min_share) {
  const CoreRun off = run(geo, "-h " + h + " --core off", tag + ".off");
  const CoreRun on = run(geo, "-h " + h + " --core on", tag + ".on");
  const CoreRun on2 = run(geo, "-h " + h + " --core on --threads 2", tag + ".on2");
  std::printf("  %s h %s: off %d tets, min dihedral %.2f, rr %.4f, %lld steps; on %d tets (%lld core), %.2f, %.4f, %lld steps\n",
              tag.c_str(), h.c_str(), off.m.num_tets(), off.q.min_dihedral, off.q.radius_ratio_mean, off.steps,
              on.m.num_tets(), on.core, on.q.min_dihedral, on.q.radius_ratio_mean, on.steps);
  EXPECT_EQ(off.core, 0);
  EXPECT_GT(on.core, min_share * on.m.num_tets()) << tag;
  EXPECT_LT(on.steps, off.steps) << tag;
  EXPECT_NEAR(on.volume, off.volume, 1e-9 * off.volume) << tag;
  EXPECT_GE(on.q.min_dihedral, off.q.min_dihedral - 1.0) << tag;
  EXPECT_GE(on.q.radius_ratio_mean, off.q.radius_ratio_mean - 0.01) << tag;
  if (off.q.pct_min_dihedral_below_20 == 0) { EXPECT_EQ(on.q.pct_min_dihedral_below_20, 0) << tag; }
  EXPECT_EQ(on2.m.points(), on.m.points()) << tag << ": the thread count changed the mesh";
  ASSERT_EQ(on2.m.num_tets(), on.m.num_tets()) << tag;
  for (mg::Index i = 0; i < on.m.num_tets(); ++i) ASSERT_EQ(on2.m.tet(i).v, on.m.tet(i).v) << tag;
}

TEST(Core, SphereAsGoodAsTheFrontAlone) {
  const std::string geo = tmp("core_sphere.geo").string();
  std::ofstream(geo) << "algebraic3d\nsolid s = sphere (0, 0, 0; 10);\ntlo s;\n";
  expect_core_as_good(geo, "1.2", "core_sphere", 0.3);
}

// Two domains (a ball with its own maxh inside a block): a core in each.
TEST(Core, BallInBlockAsGoodAsTheFrontAlone) {
  expect_core_as_good(kSrc + "examples/csg/ball_in_block.geo", "1.3", "core_ball_in_block", 0.15);
}

// One domain with a core, split into cells and improved in parts (issue 18:
// the core's flood fill, small parts and points, the rest phase's tets,
// the improvement's arrays, merges and quality before it beside the seam,
// the self-check and the .vol writer run on the threads): the same file
// and the same report figures on 1, 2 and 3 threads, on a mesh of several
// blocks of each (over 32,768 tets, 16,384 points).
TEST(Core, SplitDomainWithACoreIsTheSameOnOneTwoAndThreeThreads) {
  const std::string geo = tmp("core_split.geo").string();
  std::ofstream(geo) << "algebraic3d\nsolid s = sphere (0, 0, 0; 10);\ntlo s;\n";
  std::string vol[3], improve[3], volume[3];
  for (int t = 0; t < 3; ++t) {
    const std::string tag = "core_split" + std::to_string(t + 1);
    const std::string v = tmp(tag + ".vol").string(), rep = tmp(tag + ".json").string();
    const Result r = mesher(geo + " -h 0.7 --core on --regions 2 --threads " + std::to_string(t + 1) + " -q -o " + v +
                            " --report " + rep);
    ASSERT_EQ(r.status, 0) << r.err;
    vol[t] = mesher_test::slurp(v);
    const std::string json = mesher_test::slurp(rep);
    auto object = [&](const std::string& key) {
      const size_t at = json.find("\"" + key + "\": {");
      return at == std::string::npos ? std::string() : json.substr(at, json.find('}', at) - at);
    };
    improve[t] = object("volume_improve");
    volume[t] = object("volume");
    EXPECT_FALSE(improve[t].empty()) << json;
    EXPECT_NE(improve[t].find("min_dihedral_before"), std::string::npos) << improve[t];
    if (t == 0) {
      EXPECT_GT(report_int(rep, "core_tets"), 30000);
      EXPECT_GT(report_int(rep, "tets"), 32768);
      EXPECT_GT(report_int(rep, "set_aside"), 0);
    }
  }
  ASSERT_GT(vol[0].size(), 1000000u);
  for (int t = 1; t < 3; ++t) {
    EXPECT_TRUE(vol[t] == vol[0]) << t + 1 << " threads changed the .vol";
    EXPECT_EQ(improve[t], improve[0]) << t + 1 << " threads";
    EXPECT_EQ(volume[t], volume[0]) << t + 1 << " threads";
  }
}

// The torus at h 1 meshed with `opts` (a forced core) gives its core up
// (report: cores_dropped 1, no core tets) and writes the `--core off`
// file; `name` the temporary files'. Returns the run's report.
std::string expect_core_dropped(const std::string& opts, const std::string& name) {
  const std::string geo = kSrc + "examples/csg/torus.geo";
  const std::string on = tmp(name + "_on.vol").string(), off = tmp(name + "_off.vol").string();
  const std::string rep = tmp(name + "_on.json").string();
  Result r = mesher(geo + " -h 1 " + opts + " -q -o " + on + " --report " + rep);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(report_int(rep, "cores_dropped"), 1);
  EXPECT_EQ(report_int(rep, "core_tets"), 0);
  r = mesher(geo + " -h 1 --core off -q -o " + off);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string a = mesher_test::slurp(on), b = mesher_test::slurp(off);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "the run after the dropped core differs from --core off";
  return rep;
}

// A shell in trouble gives its core up (LatticeOptions::max_shell_repairs):
// the torus at h 1 with a forced core needs 56 local repairs and 211
// failed fills in its shell (13 s of CPU against 1.8 s for the front
// alone, min dihedral 23.1 against 28.8). At the default budget the domain
// is meshed again by the front alone: the same file as `--core off`.
TEST(Core, ShellThatNeedsRepairsGivesTheCoreUp) {
  expect_core_dropped("--core on", "core_drop");
  const Result r = mesher(kSrc + "examples/csg/torus.geo --core-repairs -1 -q -o " + tmp("core_drop_bad.vol").string());
  EXPECT_EQ(r.status, 2) << r.err;
}

// ... and so does a shell that needs LatticeOptions::max_shell_poor_fills
// poor cavity fills (stars closed only at radius ratio 0.01 or below):
// with no repair budget the torus at h 1 with a forced core closed its
// shell by 211 failed fills, 56 repairs and 466 flat tets (12 s of CPU,
// min dihedral 23.1, mean radius ratio 0.771 against 28.8 and 0.832 for
// the front alone). Its fourth poor fill gives the core up: the same file
// as `--core off`.
TEST(Core, ShellThatNeedsPoorFillsGivesTheCoreUp) {
  const std::string rep = expect_core_dropped("--core on --core-repairs 0", "core_poor");
  EXPECT_EQ(report_int(rep, "repairs"), 0);
}

TEST(Core, AutoLeavesSmallDomainsToTheFront) {
  const std::string geo = kSrc + "examples/csg/p1_cylsphere.geo";
  const CoreRun a = run(geo, "-h 25", "core_auto");
  const CoreRun off = run(geo, "-h 25 --core off", "core_auto_off");
  EXPECT_EQ(a.core, 0);
  EXPECT_EQ(a.m.points(), off.m.points());
  ASSERT_EQ(a.m.num_tets(), off.m.num_tets());
}

TEST(Core, BadModeIsAUsageError) {
  const Result r = mesher(kSrc + "examples/csg/cube.geo --core maybe -q -o " + tmp("core_bad.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("option '--core' needs auto, on or off, not 'maybe'"), std::string::npos) << r.err;
}

}  // namespace
