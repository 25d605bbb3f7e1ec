// Issue 19 ("no run of the surface or volume stage can exceed its up-front
// estimate by more than 10x without stopping with a clear error"): the run
// limits of app/size_estimate.h, 10 x the stage's estimate from the size
// field + 1000, reached by a real run. No shipped or degenerate case
// outgrows its estimate any more (that is what the limit is for: a size
// field the estimate misjudges), so the test makes the estimate wrong on
// purpose with --estimate-scale STAGE=F (the estimate times F): a sphere
// whose stage then makes far more than 10 x its (scaled) estimate, as a
// size explosion would. Each run must stop with exit 1, name the stage,
// the face or domain and a place on the front, give the limit (which is
// 10 x the scaled estimate + 1000), write no mesh, and end in bounded time.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "../app/run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::Result;
using mesher_test::tmp;

namespace {

// A sphere of radius 5 at h 0.5: ~3.4k surface triangles and ~30k tets, so
// both stages run well past a limit of ~1000.
constexpr double kH = 0.5;
constexpr double kScale = 1e-3;
// Wall-clock bound of a stopped run (the stages stop at the limit, after
// ~1000 elements; the machine may be loaded).
constexpr double kBoundS = 60;

fs::path sphere_geo() {
  const fs::path f = tmp("runaway_sphere.geo");
  std::ofstream(f) << "algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n";
  return f;
}

Result run(const std::string& args, double* seconds = nullptr) {
  const fs::path out = tmp("stdout"), err = tmp("stderr");
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(("timeout 300 " + mesher_test::kMesher + " " + args + " >" + out.string() +
                              " 2>" + err.string())
                                 .c_str());
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, mesher_test::slurp(out), mesher_test::slurp(err)};
}

double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1;
  return std::stod(m[1]);
}

// The unscaled run: its estimates and counts (the size field and so the
// estimates do not depend on --estimate-scale; only the limits do).
struct Full {
  double est_triangles, est_tets, triangles, tets;
};
const Full& full_run() {
  static const Full f = [] {
    const std::string vol = tmp("runaway_full.vol").string(), rep = tmp("runaway_full.json").string();
    const Result r = run(sphere_geo().string() + " -h " + std::to_string(kH) + " -q -o " + vol + " --report " + rep);
    EXPECT_EQ(r.status, 0) << r.err;
    const std::string j = mesher_test::slurp(rep);
    return Full{json_value(j, "estimated_triangles"), json_value(j, "estimated_tets"), json_value(j, "triangles"),
                json_value(j, "tets")};
  }();
  return f;
}

}  // namespace

TEST(RunLimit, SurfaceRunPastTenTimesItsEstimateStopsNamingTheFace) {
  const Full& f = full_run();
  ASSERT_GT(f.est_triangles, 0);
  const long long limit = static_cast<long long>(10 * kScale * f.est_triangles + 1000);
  // The scaled estimate is one the run exceeds by far more than 10x.
  ASSERT_GT(f.triangles, 2 * limit) << "the sphere is too small for this test";
  const std::string vol = tmp("runaway_surface.vol").string();
  double s = 0;
  const Result r = run(sphere_geo().string() + " -h " + std::to_string(kH) + " --estimate-scale surface=" +
                           std::to_string(kScale) + " -q -o " + vol,
                       &s);
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string first = r.err.substr(0, r.err.find('\n'));
  // "mesher: error: surface: face 0 (surface 0, domains 1|0): more than N
  // surface triangles, 10 times the estimate of about E ...; the front is
  // at segment ... (x, y, z)"
  EXPECT_EQ(first.rfind("mesher: error: surface: face 0 ", 0), 0u) << first;
  EXPECT_NE(first.find("more than " + std::to_string(limit) + " surface triangles, 10 times the estimate"),
            std::string::npos)
      << first << "\nexpected limit " << limit;
  EXPECT_TRUE(std::regex_search(first, std::regex("the front is .*\\(-?[0-9.e+-]+, -?[0-9.e+-]+, -?[0-9.e+-]+\\)")))
      << first;
  EXPECT_FALSE(fs::exists(vol)) << "a stopped run wrote its output";
  EXPECT_LT(s, kBoundS);
  std::printf("  surface: stopped past %lld triangles (the full run makes %.0f) in %.2f s\n", limit, f.triangles, s);
}

TEST(RunLimit, VolumeRunPastTenTimesItsEstimateStopsNamingTheDomain) {
  const Full& f = full_run();
  ASSERT_GT(f.est_tets, 0);
  const long long limit = static_cast<long long>(10 * kScale * f.est_tets + 1000);
  ASSERT_GT(f.tets, 2 * limit) << "the sphere is too small for this test";
  const std::string vol = tmp("runaway_volume.vol").string(), rep = tmp("runaway_volume.json").string();
  double s = 0;
  const Result r = run(sphere_geo().string() + " -h " + std::to_string(kH) + " --estimate-scale volume=" +
                           std::to_string(kScale) + " -q -o " + vol + " --report " + rep,
                       &s);
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string first = r.err.substr(0, r.err.find('\n'));
  // "mesher: error: volume: domain 1: more than N tets, 10 times the
  // estimate of about E ...; the front is at (x, y, z)"
  EXPECT_NE(first.find("domain 1: more than " + std::to_string(limit) + " tets, 10 times the estimate"),
            std::string::npos)
      << first << "\nexpected limit " << limit;
  EXPECT_TRUE(std::regex_search(first, std::regex("the front is at \\(-?[0-9.e+-]+, -?[0-9.e+-]+, -?[0-9.e+-]+\\)")))
      << first;
  EXPECT_FALSE(fs::exists(vol)) << "a stopped run wrote its output";
  // The report has the limit the front stopped at, and the surface's
  // (unscaled) limit untouched.
  const std::string j = mesher_test::slurp(rep);
  EXPECT_EQ(json_value(j, "tet_limit"), static_cast<double>(limit)) << j;
  EXPECT_EQ(json_value(j, "triangle_limit"), std::floor(10 * f.est_triangles + 1000)) << j;
  EXPECT_LT(s, kBoundS);
  std::printf("  volume: stopped past %lld tets (the full run makes %.0f) in %.2f s\n", limit, f.tets, s);
}

TEST(RunLimit, EstimateScaleIsCheckedLikeEveryOption) {
  for (const char* bad : {"surface", "edges=0.5", "volume=0", "volume=-1", "surface=x"}) {
    const Result r = run(sphere_geo().string() + " --estimate-scale " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--estimate-scale"), std::string::npos) << r.err;
  }
}
