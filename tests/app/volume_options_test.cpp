// The options of issue 7 on CSG input and the volume stage: each does what
// --help says. --threads leaves the mesh unchanged, the
// --curvature-safety S sets the edge length on a curved surface to about
// radius / S, --optimize-steps 0 turns the volume improvement off,
// --interpret (the rule interpreter) gives the same volume mesh as the
// generated matchers, --check on a written tet mesh prints its tet quality,
// a smaller --grading keeps the mesh fine further from a fine part.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "io/read_mesh.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

// A sphere of radius 5: at -h 2.5 the volume stage makes ~240 tets in
// ~0.2 s CPU.
fs::path sphere_geo() {
  const fs::path f = tmp("sphere5.geo");
  std::ofstream(f) << "algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n";
  return f;
}

// The number after "key": in a JSON text (first occurrence), or -1.
double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1;
  return std::stod(m[1]);
}

// The JSON object after "key": (up to the matching brace; no strings with
// braces in our reports).
std::string json_object(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": {");
  if (at == std::string::npos) return "";
  const size_t open = json.find('{', at);
  int depth = 0;
  for (size_t i = open; i < json.size(); ++i) {
    if (json[i] == '{') ++depth;
    if (json[i] == '}' && --depth == 0) return json.substr(open, i - open + 1);
  }
  return "";
}

}  // namespace

TEST(MesherOptions, HelpShowsEveryDefault) {
  Result r = mesher("--help");
  ASSERT_EQ(r.status, 0);
  // The option's line and its default, as parse_options() has them.
  for (const auto& [opt, def] : {std::pair{"--maxh H", "[from the geometry]"},
                                 {"--grading G", "[0.3]"},
                                 {"--curvature-safety S", "[2]"},
                                 {"--segments-per-edge N", "[0]"},
                                 {"--fineness F", "[none]"},
                                 {"--optimize-steps N", "[3]"},
                                 {"--stage S", "[volume]"},
                                 {"--msh-version V", "[4.1]"},
                                 {"--threads N", "[1]"},
                                 {"--regions K", "[0: 2 from ~150k tets]"},
                                 {"--max-elements N", "[50000000]"}}) {
    std::smatch m;
    // (the default may close the option's continuation line)
    EXPECT_TRUE(std::regex_search(r.out, m, std::regex(std::string(opt) + " +[^\n]*(\n {20,}[^\n]*)?\\" +
                                                       std::string(def).substr(0, std::string(def).size() - 1) +
                                                       "\\]")))
        << opt << " " << def << "\n" << r.out;
  }
  // The report keys a user can rely on are described.
  EXPECT_NE(r.out.find("volume_front"), std::string::npos) << r.out;
}

TEST(MesherOptions, ThreadsDoNotChangeTheVolumeMesh) {
  const std::string in = sphere_geo().string() + " -h 2.5 -q ";
  const fs::path a = tmp("s_base.vol"), b = tmp("s_threads.vol"), rep = tmp("s_ts.json");
  ASSERT_EQ(mesher(in + "-o " + a.string()).status, 0);
  ASSERT_EQ(mesher(in + "--threads 2 -o " + b.string() + " --report " + rep.string()).status, 0);
  EXPECT_GT(slurp(a).size(), 1000u);
  EXPECT_EQ(slurp(a), slurp(b));
  // The report records what was asked.
  EXPECT_EQ(json_value(slurp(rep), "threads"), 2);
}

TEST(MesherOptions, CurvatureSafetySetsTheEdgeLengthOnACurvedSurface) {
  // -h 10 is twice the radius: the curvature alone limits h to R / S.
  const double radius = 5;
  double mean_edge[2] = {0, 0};
  long long triangles[2] = {0, 0};
  const double safety[2] = {2, 4};
  for (int k = 0; k < 2; ++k) {
    const fs::path vol = tmp("cs" + std::to_string(k) + ".vol");
    char s[16];
    std::snprintf(s, sizeof s, "%g", safety[k]);
    Result r = mesher(sphere_geo().string() + " -h 10 --stage surface -q --curvature-safety " + s + " -o " +
                      vol.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const mg::Mesh m = mg::io::read_mesh(vol.string());
    double sum = 0;
    long long n = 0;
    for (const mg::Triangle& t : m.triangles())
      for (int i = 0; i < 3; ++i) {
        const mg::Vec3 &p = m.point(t.v[i]), &q = m.point(t.v[(i + 1) % 3]);
        sum += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
        ++n;
      }
    mean_edge[k] = sum / double(n);
    triangles[k] = m.num_triangles();
    SCOPED_TRACE("curvature safety " + std::string(s));
    EXPECT_GT(mean_edge[k], 0.7 * radius / safety[k]);
    EXPECT_LT(mean_edge[k], 1.3 * radius / safety[k]);
  }
  // Half the length, about four times the triangles.
  EXPECT_GT(triangles[1], 3 * triangles[0]);
  EXPECT_LT(triangles[1], 5 * triangles[0]);
}

TEST(MesherOptions, OptimizeStepsZeroTurnsTheVolumeImprovementOff) {
  unsetenv("MESHER_PROGRESS");
  const std::string in = sphere_geo().string() + " -h 2.5 ";
  const fs::path on = tmp("opt_on.json"), off = tmp("opt_off.json");
  Result a = mesher(in + "-o " + tmp("opt_on.vol").string() + " --report " + on.string());
  Result b = mesher(in + "--optimize-steps 0 -o " + tmp("opt_off.vol").string() + " --report " + off.string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string ja = slurp(on), jb = slurp(off);
  // Default: the improvement ran (its progress line, timing and figures),
  // and the final mesh is what it left.
  EXPECT_TRUE(std::regex_search(a.err, std::regex("\nvolume improve +[0-9]+ sweeps"))) << a.err;
  EXPECT_GE(json_value(json_object(ja, "timings_s"), "volume improve"), 0) << ja;
  const std::string imp = json_object(ja, "volume_improve");
  ASSERT_FALSE(imp.empty()) << ja;
  EXPECT_GE(json_value(imp, "min_dihedral_after"), json_value(imp, "min_dihedral_before"));
  EXPECT_DOUBLE_EQ(json_value(json_object(ja, "volume"), "min_dihedral"), json_value(imp, "min_dihedral_after"));
  // --optimize-steps 0: none of it.
  EXPECT_EQ(b.err.find("volume improve"), std::string::npos) << b.err;
  EXPECT_EQ(jb.find("volume_improve"), std::string::npos) << jb;
  EXPECT_EQ(json_object(jb, "timings_s").find("improve"), std::string::npos) << jb;
  EXPECT_NE(jb.find("\"ok\": true"), std::string::npos);
}

TEST(MesherOptions, InterpretGivesTheSameVolumeMesh) {
  const std::string in = sphere_geo().string() + " -h 2.5 -q ";
  const fs::path a = tmp("gen.vol"), b = tmp("interp.vol");
  ASSERT_EQ(mesher(in + "-o " + a.string()).status, 0);
  Result r = mesher(in + "--interpret -o " + b.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(slurp(a).size(), 1000u);
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST(MesherOptions, CheckOfAWrittenVolumeMeshPrintsTetQuality) {
  const fs::path vol = tmp("chk.vol"), rep = tmp("chk_run.json"), crep = tmp("chk_check.json");
  ASSERT_EQ(mesher(sphere_geo().string() + " -h 2.5 -q -o " + vol.string() + " --report " + rep.string()).status, 0);
  Result c = mesher("--check " + vol.string() + " --report " + crep.string());
  ASSERT_EQ(c.status, 0) << c.err;
  const std::string run = slurp(rep), chk = slurp(crep);
  const long long tets = static_cast<long long>(json_value(run, "tets"));
  ASSERT_GT(tets, 100);
  EXPECT_NE(c.out.find(vol.string() + ": volume mesh, "), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(" " + std::to_string(tets) + " tets"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("tets per domain (1 domain): 1: " + std::to_string(tets)), std::string::npos) << c.out;
  EXPECT_TRUE(std::regex_search(c.out, std::regex("\n  dihedral angles: min [0-9.]+, max [0-9.]+ degrees"))) << c.out;
  EXPECT_NE(c.out.find("radius ratio 3 r_in / R: min "), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("minimum dihedral angle per tet:"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(vol.string() + ": valid"), std::string::npos) << c.out;
  // The figures of the written file are the run's (up to the .vol's
  // shortest round-trip coordinates: equal).
  EXPECT_EQ(json_value(chk, "tets"), tets);
  EXPECT_DOUBLE_EQ(json_value(json_object(chk, "quality"), "min_dihedral"),
                   json_value(json_object(run, "quality"), "min_dihedral"));
  EXPECT_DOUBLE_EQ(json_value(json_object(chk, "quality"), "volume"), json_value(json_object(run, "quality"), "volume"));
}

TEST(MesherOptions, GradingControlsHowFastTheSizeGrows) {
  // ball_in_block: the ball's -maxh=1 inside a block at -h 5; a smaller
  // grading keeps the block's faces finer further away from the ball.
  long long triangles[3] = {0, 0, 0};
  const char* grading[3] = {"0.1", "0.3", "0.9"};
  for (int k = 0; k < 3; ++k) {
    const fs::path rep = tmp(std::string("grading") + grading[k] + ".json");
    Result r = mesher(std::string(MESHER_SOURCE_DIR) + "/examples/csg/ball_in_block.geo -h 5 --stage surface -q " +
                      "--grading " + grading[k] + " --report " + rep.string());
    ASSERT_EQ(r.status, 0) << r.err;
    triangles[k] = static_cast<long long>(json_value(slurp(rep), "triangles"));
  }
  EXPECT_GT(triangles[0], triangles[1]);
  EXPECT_GT(triangles[1], triangles[2]);
}

TEST(MesherOptions, VerbosePrintsTheVolumeFrontCounters) {
  unsetenv("MESHER_PROGRESS");
  const fs::path rep = tmp("verbose.json");
  Result v = mesher(sphere_geo().string() + " -h 2.5 --verbose -o " + tmp("v.vol").string() + " --report " +
                    rep.string());
  ASSERT_EQ(v.status, 0) << v.err;
  const std::string front = json_object(slurp(rep), "volume_front");
  ASSERT_FALSE(front.empty());
  const long long steps = static_cast<long long>(json_value(front, "steps"));
  const long long applied = static_cast<long long>(json_value(front, "applied"));
  EXPECT_GT(steps, 0);
  EXPECT_GE(steps, applied);
  // The report's figures, as text.
  EXPECT_NE(v.err.find("volume front: " + std::to_string(steps) + " steps, " + std::to_string(applied) +
                       " rules applied, "),
            std::string::npos)
      << v.err;
  // Not without --verbose, and not with --quiet.
  Result n = mesher(sphere_geo().string() + " -h 2.5 -o " + tmp("n.vol").string());
  ASSERT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(n.err.find("volume front: "), std::string::npos) << n.err;
  Result q = mesher(sphere_geo().string() + " -h 2.5 -v -q -o " + tmp("q.vol").string());
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(q.err, "");
  // A failing front prints them too (after its error's stage line).
  Result f = mesher(sphere_geo().string() + " -h 2.5 -v --max-front-steps 5 -o " + tmp("f.vol").string());
  EXPECT_EQ(f.status, 1) << f.err;
  EXPECT_NE(f.err.find("volume front: 5 steps, "), std::string::npos) << f.err;
}

TEST(MesherOptions, ReportHoldsThePeakResidentSetPerStage) {
  // Issue 8's memory figure: the process's peak RSS, per tet, and the
  // high-water mark after each stage (never falling, ending at the peak).
  const fs::path rep = tmp("memory.json");
  Result r = mesher(sphere_geo().string() + " -h 2.5 -q -o " + tmp("mem.vol").string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  const std::string mem = json_object(j, "memory");
  ASSERT_FALSE(mem.empty()) << j;
  const double peak = json_value(mem, "peak_rss_bytes");
  const double tets = json_value(json_object(j, "volume"), "tets");
  ASSERT_GT(tets, 100);
  EXPECT_GT(peak, 1 << 20);  // the program and its libraries alone are more than 1 MiB
  EXPECT_NEAR(json_value(mem, "peak_rss_bytes_per_tet"), peak / tets, 1e-6 * peak / tets);
  const std::string after = json_object(mem, "peak_rss_bytes_after");
  double last = 0;
  for (const char* stage : {"surface", "volume front", "volume improve", "volume check", "write", "summary"}) {
    const double v = json_value(after, stage);
    EXPECT_GE(v, last) << stage << ": " << after;
    last = v;
  }
  EXPECT_LE(last, peak);
  EXPECT_GT(last, 0);
}

namespace {

// The run limits (issue 20) rest on the size field's estimates: on a cube
// (flat, h from -h) and a sphere of radius 5 at h 2.5 (curvature sizes) they
// are within 3x of the counts, so a normal run is far from 10x; the report
// gives them with the limits.
TEST(MesherOptions, SizeFieldEstimatesAreNearTheCounts) {
  const fs::path cube = tmp("est_cube.geo");
  std::ofstream(cube) << "algebraic3d\nsolid c = orthobrick (0, 0, 0; 10, 10, 10);\ntlo c;\n";
  for (const auto& in : {cube.string() + " -h 2", sphere_geo().string() + " -h 2.5"}) {
    SCOPED_TRACE(in);
    const fs::path vol = tmp("est.vol"), rep = tmp("est.json");
    ASSERT_EQ(mesher(in + " -q -o " + vol.string() + " --report " + rep.string()).status, 0);
    const std::string j = slurp(rep);
    const double tris = json_value(j, "triangles"), tets = json_value(j, "tets");
    const double etris = json_value(j, "estimated_triangles"), etets = json_value(j, "estimated_tets");
    ASSERT_GT(tris, 0);
    ASSERT_GT(tets, 0);
    EXPECT_GT(etris, tris / 3) << j;
    EXPECT_LT(etris, tris * 3) << j;
    EXPECT_GT(etets, tets / 3) << j;
    EXPECT_LT(etets, tets * 3) << j;
    EXPECT_EQ(json_value(j, "triangle_limit"), std::floor(10 * etris + 1000)) << j;
    EXPECT_EQ(json_value(j, "tet_limit"), std::floor(10 * etets + 1000)) << j;
  }
}

}  // namespace
