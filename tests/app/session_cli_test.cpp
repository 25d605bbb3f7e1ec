// What a person sees running mesher (issue 7): the progress display (one
// line per stage in a log, redrawn in place on a terminal, nothing with
// --quiet), the summary and its --report twin, results independent of
// --threads, and one test per error class with its exit status
// and message, nothing written under the requested names on failure.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/write_mesh.h"
#include "mesh/mesh_samples.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

// Sets MESHER_PROGRESS for the child processes while in scope.
struct ProgressMode {
  explicit ProgressMode(const char* mode) { setenv("MESHER_PROGRESS", mode, 1); }
  ~ProgressMode() { unsetenv("MESHER_PROGRESS"); }
};

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The number after "key": (first occurrence), or -1.
double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1;
  return std::stod(m[1]);
}

// The ten counts of the report's histogram.
std::vector<long long> histogram(const std::string& json) {
  std::smatch m;
  std::vector<long long> out;
  if (!std::regex_search(json, m, std::regex("_histogram\": \\{[^}]*\"count\": \\[([0-9, ]*)\\]"))) return out;
  std::istringstream in(std::regex_replace(std::string(m[1]), std::regex(","), " "));
  for (long long c; in >> c;) out.push_back(c);
  return out;
}

}  // namespace

TEST(MesherSession, OneProgressLinePerStageWhenNotATerminal) {
  // stderr is a file here: the log mode, unless overridden.
  unsetenv("MESHER_PROGRESS");
  const fs::path rep = tmp("progress.json");
  Result r = mesher(kSrc + "examples/in2d/lshape_two_materials.in2d -o " + tmp("p.vol").string() + " --report " +
                    rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no redrawing into a log";
  const std::string json = slurp(rep);
  const long long triangles = static_cast<long long>(json_value(json, "triangles"));
  ASSERT_GT(triangles, 0);
  // "stage  count unit  [rate/s]  elapsed s", each stage exactly once.
  for (const auto& [stage, unit] : {std::pair{"boundary", "segments"},
                                    {"size field", "domains"},
                                    {"front", "triangles"},
                                    {"improve", "triangles"}}) {
    int seen = 0;
    for (const std::string& l : lines_of(r.err)) {
      std::smatch m;
      if (!std::regex_match(l, m, std::regex(std::string(stage) + " +([0-9]+) " + unit + " +([0-9]+/s +)?[0-9.]+ s")))
        continue;
      ++seen;
      if (std::string(unit) == "triangles") { EXPECT_EQ(std::stoll(m[1]), triangles) << l; }
      if (std::string(stage) == "size field") { EXPECT_EQ(m[1], "2") << l; }
    }
    EXPECT_EQ(seen, 1) << stage << " in\n" << r.err;
  }
  // Their times are the report's.
  for (const char* stage : {"boundary", "size field", "front", "improve", "read", "check", "write"})
    EXPECT_GE(json_value(json, stage), 0) << stage;
}

TEST(MesherSession, ProgressRedrawsInPlaceOnATerminal) {
  ProgressMode tty("tty");
  Result r = mesher(kSrc + "examples/in2d/lens.in2d -o " + tmp("t.vol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  // Each stage's line starts with \r and is cleared to its end (ESC [K).
  EXPECT_NE(r.err.find("\rfront "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\x1b[K"), std::string::npos);
}

TEST(MesherSession, QuietPrintsNothing) {
  unsetenv("MESHER_PROGRESS");
  Result r = mesher(kSrc + "examples/in2d/lens.in2d -q -o " + tmp("q.vol").string());
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
  ProgressMode tty("tty");  // --quiet wins over the override
  r = mesher(kSrc + "examples/in2d/lens.in2d --quiet -o " + tmp("q.vol").string());
  EXPECT_EQ(r.err, "");
}

TEST(MesherSession, SummaryShowsWhatTheReportHolds) {
  unsetenv("MESHER_PROGRESS");
  const fs::path rep = tmp("summary.json"), vol = tmp("summary.vol");
  Result r = mesher(kSrc + "examples/in2d/lshape_two_materials.in2d -o " + vol.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  const long long points = static_cast<long long>(json_value(j, "points"));
  const long long triangles = static_cast<long long>(json_value(j, "triangles"));
  const long long segments = static_cast<long long>(json_value(j, "segments"));
  EXPECT_NE(r.err.find(std::to_string(points) + " points, " + std::to_string(triangles) + " triangles, " +
                       std::to_string(segments) + " boundary segments"),
            std::string::npos)
      << r.err;
  // Per domain: the two materials, summing to all triangles, in both.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(j, m, std::regex("\"elements_per_domain\": \\{\"1\": ([0-9]+), \"2\": ([0-9]+)\\}")))
      << j;
  const long long d1 = std::stoll(m[1]), d2 = std::stoll(m[2]);
  EXPECT_EQ(d1 + d2, triangles);
  EXPECT_NE(r.err.find("triangles per domain (2 domains): 1: " + std::to_string(d1) + ", 2: " + std::to_string(d2)),
            std::string::npos)
      << r.err;
  // The histogram: ten bins holding every triangle, each shown as text.
  const std::vector<long long> h = histogram(j);
  ASSERT_EQ(h.size(), 10u) << j;
  long long sum = 0;
  for (long long c : h) sum += c;
  EXPECT_EQ(sum, triangles);
  EXPECT_NE(r.err.find("[ 54.0,  60.0] deg " + std::string(10 - std::to_string(h[9]).size(), ' ') +
                       std::to_string(h[9])),
            std::string::npos)
      << r.err;
  EXPECT_EQ(j.find("\"quality_measure\": \"min_angle\"") != std::string::npos, true);
  EXPECT_GT(json_value(j, "time_total_s"), 0);
  EXPECT_NE(r.err.find("; total "), std::string::npos);
  // The same figures from an independent reading of the written file.
  Result c = mesher("--check " + vol.string());
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find(std::to_string(points) + " points, " + std::to_string(triangles) + " triangles"),
            std::string::npos)
      << c.out;
}

TEST(MesherSession, VolumeSummaryHasTetsPerDomainAndDihedralHistogram) {
  // --check gives the summary of any mesh: here a two-domain tet mesh.
  const fs::path f = tmp("block2.vol"), rep = tmp("block2.json");
  mg::io::write_mesh(mg::samples::two_domain_block(), f.string());
  Result r = mesher("--check " + f.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("volume mesh, 12 points, 12 tets"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tets per domain (2 domains): 1: 6, 2: 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("minimum dihedral angle per tet"), std::string::npos) << r.out;
  const std::string j = slurp(rep);
  EXPECT_NE(j.find("\"quality_measure\": \"min_dihedral\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"elements_per_domain\": {\"1\": 6, \"2\": 6}"), std::string::npos) << j;
  const std::vector<long long> h = histogram(j);
  ASSERT_EQ(h.size(), 10u);
  long long sum = 0;
  for (long long c : h) sum += c;
  EXPECT_EQ(sum, 12);
}

TEST(MesherSession, SurfaceSummaryCountsTrianglesPerSurface) {
  mg::Mesh m = mg::samples::cube5();
  while (m.num_tets() > 0) m.remove_tet(m.num_tets() - 1);
  const fs::path f = tmp("surface.vol");
  mg::io::write_mesh(m, f.string());
  Result r = mesher("--check " + f.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("surface mesh, 8 points, 12 surface triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("triangles per surface: 1: 2, 2: 2, 3: 2, 4: 2, 5: 2, 6: 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary triangles per domain (1 domain): 1: 12"), std::string::npos) << r.out;
}

TEST(MesherSession, ThreadsDoNotChangeTheMesh) {
  const fs::path a = tmp("base.vol"), b = tmp("threads.vol");
  const std::string in = kSrc + "examples/in2d/lshape_two_materials.in2d -q ";
  ASSERT_EQ(mesher(in + "-o " + a.string()).status, 0);
  ASSERT_EQ(mesher(in + "--threads 2 -o " + b.string()).status, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  Result r = mesher(in + "--threads 0 -o " + b.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("option '--threads' needs an integer from 1 to 256, not '0'"), std::string::npos) << r.err;
}

// ------------------------------------------------------------ error classes

namespace {

struct ErrorCase {
  const char* what;
  std::string file_text;  // written to tmp(name); empty: `args` name the input
  const char* name;
  std::string args;       // after the input
  int status;
  std::string message;    // expected in stderr; FILE stands for the input's path
};

std::string replace_file(std::string s, const std::string& file) {
  for (size_t at; (at = s.find("FILE")) != std::string::npos;) s.replace(at, 4, file);
  return s;
}

void expect_error(const ErrorCase& c) {
  SCOPED_TRACE(c.what);
  const fs::path in = c.file_text.empty() ? fs::path() : tmp(c.name);
  if (!c.file_text.empty()) std::ofstream(in) << c.file_text;
  const fs::path out = tmp(std::string("failed_") + c.name + ".vol"), rep = tmp(std::string("failed_") + c.name + ".json");
  fs::remove(out);
  fs::remove(rep);
  const std::string args = replace_file(c.args, in.string());
  Result r = mesher((c.file_text.empty() ? "" : in.string() + " ") + args + " -o " + out.string() + " --report " +
                    rep.string());
  EXPECT_EQ(r.status, c.status) << r.err;
  EXPECT_NE(r.err.find(replace_file(c.message, in.string())), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "no mesh is written on failure";
  // Nor a temporary file of io::AtomicFile (".NAME.tmpPID") left beside it.
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_NE(e.path().filename().string().rfind("." + out.filename().string(), 0), 0u) << e.path();
  // The report, when it could be written, says what failed.
  if (fs::exists(rep)) {
    const std::string j = slurp(rep);
    EXPECT_NE(j.find("\"ok\": false"), std::string::npos) << j;
    EXPECT_NE(j.find("\"error\": "), std::string::npos) << j;
  }
}

const char* kSquare = "splinecurves2dv2\n0.3\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\nsegments\n";

}  // namespace

TEST(MesherErrors, Syntax) {
  expect_error({"2D: a word where a number belongs",
                std::string("splinecurves2dv2\n0.3\npoints\n1 0 0\n2 one 0\n"), "syntax.in2d", "", 2,
                "FILE:5:3: error: bad number 'one'"});
  expect_error({"CSG: an unclosed primitive", "algebraic3d\nsolid s = sphere(0, 0, 0; 1;\ntlo s;\n", "syntax.geo",
                "--stage surface", 2, "FILE:3:1: error: syntax error, unexpected tlo"});
}

TEST(MesherErrors, SemanticGeometry) {
  expect_error({"2D: a loop on the wrong side",
                std::string(kSquare) + "0 1 2 1 2\n0 1 2 2 3\n0 1 2 3 4\n0 1 2 4 1\n", "orientation.in2d", "", 2,
                "FILE:9:1: error: domain 1 lies on the right of its boundary"});
  expect_error({"CSG: an undefined solid", "algebraic3d\nsolid s = sphere(0, 0, 0; 1) and foo;\ntlo s;\n",
                "undefined.geo", "--stage surface", 2, "FILE:2:34: error: undefined solid 'foo'"});
  expect_error({"CSG: an unbounded top-level object", "algebraic3d\nsolid s = plane(0, 0, 0; 0, 0, 1);\ntlo s;\n",
                "unbounded.geo", "--stage surface", 2, "FILE:3:5: error: tlo 's' is unbounded"});
}

TEST(MesherErrors, CrossingBoundariesNameBothLines) {
  // Points 5-7 make a triangle that crosses the square's right side.
  const fs::path in = tmp("crossing2.in2d");
  std::ofstream(in) << "splinecurves2dv2\n0.3\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.5\n6 1.5 0.5\n7 1.5 0.8\n"
                       "segments\n1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n0 1 2 5 6\n0 1 2 6 7\n0 1 2 7 5\n";
  Result r = mesher(in.string() + " -o " + tmp("crossing2.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(in.string() + ":16:1: error: this segment crosses the segment of line 13 near (1, 0.5)"),
            std::string::npos)
      << r.err;
}

TEST(MesherErrors, UnwritableOutputIsFoundBeforeMeshing) {
  const fs::path good = tmp("written_anyway.vol");
  fs::remove(good);
  for (const std::string& bad : {std::string("/nonexistent/dir/x.vol"), tmp("a_file.vol").string() + "/x.msh"}) {
    std::ofstream(tmp("a_file.vol")) << "not a folder";
    Result r = mesher(kSrc + "examples/in2d/lens.in2d -o " + good.string() + " -o " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("mesher: error: cannot write '" + bad + "'"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("front"), std::string::npos) << "no meshing started:\n" << r.err;
    EXPECT_FALSE(fs::exists(good)) << "the other output is not written either";
  }
  // The report too.
  Result r = mesher(kSrc + "examples/in2d/lens.in2d -o " + good.string() + " --report /nonexistent/r.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write '/nonexistent/r.json'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(good));
  // And for a CSG input.
  r = mesher(kSrc + "examples/csg/cube.geo --stage edges -o /nonexistent/dir/e.vtu");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot write '/nonexistent/dir/e.vtu'"), std::string::npos) << r.err;
}

TEST(MesherErrors, UnknownOption) {
  Result r = mesher(kSrc + "examples/in2d/lens.in2d --maxhh 0.1 -o " + tmp("u.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mesher: error: unknown option '--maxhh' (see mesher --help)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp("u.vol")));
}

TEST(MesherErrors, MeshingFailureNamesTheStageAndThePlace) {
  // A front given up after ten steps: the real failure path of the plane
  // front (status 1, the stuck segment's coordinates, the report says so).
  ErrorCase c{"plane front stopped", "", "front_fail", kSrc + "examples/in2d/lens.in2d --max-front-steps 10", 1,
              "mesher: error: plane front failed in domain 1: step limit reached at front segment ("};
  expect_error(c);
  const std::string j = slurp(tmp("failed_front_fail.json"));
  EXPECT_NE(j.find("\"error\": \"plane front failed in domain 1: step limit reached"), std::string::npos) << j;
  // The progress display names the stage that failed.
  Result r = mesher(kSrc + "examples/in2d/lens.in2d --max-front-steps 10 -o " + tmp("ff.vol").string());
  EXPECT_TRUE(std::regex_search(r.err, std::regex("\nfront +[0-9]+ triangles .* failed\n"))) << r.err;
}

TEST(MesherErrors, NoOutputAndUnknownInputAreUsageErrors) {
  Result r = mesher(kSrc + "examples/in2d/lens.in2d");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mesher: error: no output: give -o FILE (or --report FILE.json)"), std::string::npos) << r.err;
  const fs::path f = tmp("notes.txt");
  std::ofstream(f) << "hello\n";
  r = mesher(f.string() + " -o " + tmp("n.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(f.string() + ":1:1: error: not a CSG (.geo) or 2D (.in2d) geometry"), std::string::npos)
      << r.err;
}
