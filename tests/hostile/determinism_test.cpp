// Determinism (issue 9): the same input and options give byte-identical
// output files across runs and across --threads values. Every shipped
// example is meshed three times (--threads 1, again --threads 1, --threads
// 2): .in2d examples by the whole plane pipeline, .geo examples to the
// edge stage, a two-domain .geo through the volume stage (whose domains
// --threads 2 meshes side by side), and one domain split into cells. The mesh files must be equal byte for
// byte; the JSON reports too, except the measured lines (keys containing
// "time" or "timing", and "memory") and the echo of the option "threads".
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../app/run_mesher.h"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = MESHER_SOURCE_DIR;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The report without its measured lines ("timings_s": {...}, "time_total_s",
// "memory": {...}) and the echo of --threads.
std::string without_timings(const std::string& json) {
  static const std::regex timing("^\\s*\"([a-z_ ]*tim(e|ing)[a-z_ ]*|threads|memory)\":.*$");
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (!std::regex_match(line, timing)) out += line + "\n";
  return out;
}

std::vector<fs::path> examples(const std::string& dir, const std::string& ext) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(kSrc + "/examples/" + dir))
    if (e.path().extension() == ext) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

// Meshes input with args three times; the files named by exts must be
// identical each time.
void expect_deterministic(const fs::path& input, const std::string& args, const std::vector<std::string>& exts) {
  const std::string stem = input.stem().string();
  std::vector<std::vector<std::string>> files;
  for (const char* threads : {"1", "1", "2"}) {
    const std::string tag = stem + "_run" + std::to_string(files.size());
    std::string cmd = input.string() + " " + args + " --threads " + threads + " -q";
    for (const std::string& e : exts) cmd += " -o " + mesher_test::tmp(tag + e).string();
    cmd += " --report " + mesher_test::tmp(tag + ".json").string();
    const mesher_test::Result r = mesher_test::mesher(cmd);
    ASSERT_EQ(r.status, 0) << cmd << "\n" << r.err;
    std::vector<std::string> run;
    for (const std::string& e : exts) run.push_back(bytes(mesher_test::tmp(tag + e)));
    run.push_back(without_timings(bytes(mesher_test::tmp(tag + ".json"))));
    for (const std::string& content : run) ASSERT_FALSE(content.empty()) << cmd;
    files.push_back(run);
  }
  for (std::size_t k = 0; k < files[0].size(); ++k) {
    const std::string what = k < exts.size() ? exts[k] : std::string(" report (without timings)");
    EXPECT_TRUE(files[1][k] == files[0][k]) << stem << what << ": two runs with --threads 1 differ";
    EXPECT_TRUE(files[2][k] == files[0][k]) << stem << what << ": --threads 2 differs from --threads 1";
  }
}

TEST(Determinism, TimingLinesAreTheOnlyOnesDropped) {
  const std::string r = "{\n  \"points\": 5,\n  \"timings_s\": {\"read\": 0.1},\n  \"ok\": true,\n"
                        "  \"threads\": 2,\n  \"time_total_s\": 0.2,\n  \"memory\": {\"peak_rss_bytes\": 7}\n}\n";
  EXPECT_EQ(without_timings(r), "{\n  \"points\": 5,\n  \"ok\": true,\n}\n");
}

TEST(Determinism, PlaneExamplesGiveIdenticalFiles) {
  const std::vector<fs::path> in = examples("in2d", ".in2d");
  ASSERT_GE(in.size(), 5u);
  for (const fs::path& p : in) expect_deterministic(p, "", {".vol", ".msh", ".vtu"});
}

TEST(Determinism, CsgEdgeStageGivesIdenticalFiles) {
  const std::vector<fs::path> in = examples("csg", ".geo");
  ASSERT_GE(in.size(), 8u);
  for (const fs::path& p : in) expect_deterministic(p, "--stage edges", {".vtu"});
}

// One domain split into cells (--regions 2, front3d/domain_split.h):
// --threads 2 meshes the cells side by side and must give the mesh of one
// thread; the report shows that both cells of both phases took steps (a
// split that did nothing would compare a run with itself).
TEST(Determinism, OneDomainSplitIsTheSameForAnyThreadCount) {
  expect_deterministic(kSrc + "/examples/csg/cube.geo", "-h 0.6 --regions 2", {".vol"});
  const std::string json = bytes(mesher_test::tmp("cube_run2.json"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(json, m, std::regex("\"cell_steps\": \\[([0-9, ]*)\\]"))) << json;
  std::vector<long long> steps;
  std::istringstream in(std::regex_replace(m[1].str(), std::regex(","), " "));
  for (long long v; in >> v;) steps.push_back(v);
  ASSERT_EQ(steps.size(), 4u) << m[0];
  for (long long v : steps) EXPECT_GT(v, 0) << m[0];
}

// Two domains (the ball and the block around it): --threads 2 meshes them
// side by side and must give the mesh of one thread.
TEST(Determinism, CsgVolumeOfTwoDomainsIsTheSameForAnyThreadCount) {
  expect_deterministic(kSrc + "/examples/csg/ball_in_block.geo", "-h 3", {".vol"});
}

}  // namespace
