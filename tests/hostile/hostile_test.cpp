// Hostile input for every parser (issue 9, "Hostile and degenerate input"):
// the committed cases in cases/ with the outcome listed in cases/EXPECTED,
// and inputs generated here (deep nesting, thousands of items, large files
// with a linear-scaling check). Each must end in its expected error or in
// success within a time bound: never a crash, a hang or a stack overflow.
//
// Rule files go through the rulec program, mesh files through
// `mesher --check`, both with their exit status. CSG and .in2d files go
// through the library readers (the parse alone, no meshing; degenerate
// geometry through the mesher is in degenerate_volume_test.cpp); their
// outcome is written as the status mesher gives an input error (2) with the
// exception's message, or 0 "ok".
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "csg/geometry.h"
#include "csg/parse.h"
#include "csg/surface.h"
#include "geom2d/in2d_reader.h"
#include "geom2d/input_error.h"
#include "io/io_error.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/mesh_samples.h"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = MESHER_SOURCE_DIR;
const std::string kBin = std::string(MESHER_BINARY_DIR) + "/bin/";

struct Outcome {
  int status = -1;
  std::string message;  // first line of the diagnostic, or "ok"
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << p;
}

// Removed at the end of the run (generated inputs are not kept).
struct TmpCleanup : ::testing::Environment {
  void TearDown() override;
};

const fs::path& tmp_dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("mesher_hostile_" + std::to_string(getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

void TmpCleanup::TearDown() {
  std::error_code ec;
  fs::remove_all(tmp_dir(), ec);
}
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new TmpCleanup);

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// Runs a program; status -1 means it did not exit normally (a signal: crash).
Outcome run_program(const std::string& cmd) {
  static int counter = 0;
  const fs::path err = tmp_dir() / ("err" + std::to_string(counter++));
  const int rc = std::system((cmd + " >/dev/null 2>" + err.string()).c_str());
  Outcome o;
  o.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  o.message = first_line(slurp(err));
  if (o.status == 0 && o.message.empty()) o.message = "ok";
  return o;
}

// Library parsers: the documented exception is the error outcome.
template <class F>
Outcome run_library(F parse) {
  try {
    parse();
    return {0, "ok"};
  } catch (const mg::csg::ParseError& e) {
    return {2, first_line(e.what())};
  } catch (const mg::geom2d::InputError& e) {
    return {2, first_line(e.what())};
  }
}

Outcome run_case(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".rules") return run_program(kBin + "rulec --quiet --check " + p.string());
  if (ext == ".vol" || ext == ".msh" || ext == ".mesh")
    return run_program(kBin + "mesher --check " + p.string());
  if (ext == ".geo") return run_library([&] { mg::csg::parse_file(p.string()); });
  if (ext == ".in2d") return run_library([&] { mg::geom2d::read_in2d(p.string()); });
  ADD_FAILURE() << "no parser for " << p;
  return {};
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Vec2d {
  double x, y;
};

std::string repeat(const std::string& s, int n) {
  std::string r;
  r.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) r += s;
  return r;
}

// --- committed cases --------------------------------------------------------

struct Expected {
  std::string file;
  int status;
  std::string message;  // "FILE" stands for the case's path
};

// cases/EXPECTED: "file | status | first diagnostic line" per case.
std::vector<Expected> read_expected() {
  std::vector<Expected> v;
  std::istringstream in(slurp(kSrc + "/tests/hostile/cases/EXPECTED"));
  std::string line;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t a = line.find('|'), b = line.find('|', a + 1);
    if (a == std::string::npos || b == std::string::npos) {
      ADD_FAILURE() << "bad EXPECTED line: " << line;
      continue;
    }
    v.push_back({trim(line.substr(0, a)), std::stoi(line.substr(a + 1, b - a - 1)),
                 trim(line.substr(b + 1))});
  }
  return v;
}

TEST(HostileCases, EachCommittedCaseHasItsExpectedOutcome) {
  const std::vector<Expected> expected = read_expected();
  ASSERT_GE(expected.size(), 20u);
  // Every file in cases/ is listed (so none is silently skipped).
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kSrc + "/tests/hostile/cases"))
    if (e.is_regular_file() && e.path().filename() != "EXPECTED") ++files;
  EXPECT_EQ(files, expected.size());
  for (const Expected& x : expected) {
    const fs::path p = fs::path(kSrc) / "tests/hostile/cases" / x.file;
    ASSERT_TRUE(fs::exists(p)) << p;
    std::string want = x.message;
    if (want.rfind("FILE", 0) == 0) want = p.string() + want.substr(4);
    const Outcome o = run_case(p);
    EXPECT_EQ(o.status, x.status) << x.file << ": " << o.message;
    EXPECT_EQ(o.message, want) << x.file;
  }
}

// --- rule language ------------------------------------------------------------

const int kDeep = 100000;

TEST(HostileRules, DeepParenthesesAroundANumberAreAccepted) {
  // Parentheses add no tree level; Bison's stack is on the heap.
  const fs::path p = tmp_dir() / "deep_parens.rules";
  spit(p, slurp(kSrc + "/rules/triangles.rules") + "\nconst deep = " +
              std::string(kDeep, '(') + "1" + std::string(kDeep, ')') + ";\n");
  const Outcome o = run_case(p);
  EXPECT_EQ(o.status, 0) << o.message;
}

TEST(HostileRules, DeepMinusChainIsAnErrorNotAStackOverflow) {
  const fs::path p = tmp_dir() / "deep_minus.rules";
  const std::string head = "const deep = ";
  spit(p, "dimension 2;\n" + head + std::string(kDeep, '-') + "1;\n");
  const Outcome o = run_case(p);
  EXPECT_EQ(o.status, 1);
  // The innermost minus signs reduce first: "-1" has height 2, so the
  // 1000th minus from the inside makes the first tree too tall.
  const int col = static_cast<int>(head.size()) + (kDeep - 1000) + 1;
  EXPECT_EQ(o.message, p.string() + ":2:" + std::to_string(col) +
                           ": error: expression nested too deeply (more than 1000 levels)");
}

TEST(HostileRules, LongSumIsAnErrorNotAStackOverflow) {
  // 1+1+...+1 is a left-leaning tree as tall as the sum is long.
  const fs::path p = tmp_dir() / "long_sum.rules";
  const std::string head = "const s = 1";
  spit(p, "dimension 2;\n" + head + repeat("+1", kDeep) + ";\n");
  const Outcome o = run_case(p);
  EXPECT_EQ(o.status, 1);
  const int col = static_cast<int>(head.size()) + 2 * 999 + 1;  // the 1000th '+'
  EXPECT_EQ(o.message, p.string() + ":2:" + std::to_string(col) +
                           ": error: expression nested too deeply (more than 1000 levels)");
}

TEST(HostileRules, ThousandsOfConstantsAndAnUnknownNameAtTheEnd) {
  const fs::path p = tmp_dir() / "many_consts.rules";
  std::string text = "dimension 2;\n";
  const int n = 5000;
  for (int i = 0; i < n; ++i) text += "const c" + std::to_string(i) + " = " + std::to_string(i) + " * 0.5;\n";
  text += "const last = nope + 1;\n";
  spit(p, text);
  const Outcome o = run_case(p);
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.message.rfind(p.string() + ":" + std::to_string(n + 2) + ":14: error: ", 0), 0u) << o.message;
}

// --- CSG language -------------------------------------------------------------

Outcome csg(const std::string& text) {
  return run_library([&] { mg::csg::parse_string(text, "hostile.geo"); });
}

TEST(HostileCsg, DeepParenthesesAroundAPrimitiveAndANumber) {
  const std::string text = "algebraic3d\nsolid s = " + std::string(kDeep, '(') + "sphere(0, 0, 0; " +
                           std::string(kDeep, '(') + "1" + std::string(kDeep, ')') + ")" +
                           std::string(kDeep, ')') + ";\ntlo s;\n";
  const Outcome o = csg(text);
  EXPECT_EQ(o.status, 0) << o.message;
}

TEST(HostileCsg, DeepNotChainIsAnErrorNotAStackOverflow) {
  const std::string head = "algebraic3d\nsolid s = ";
  const std::string text = head + repeat("not ", kDeep) + "sphere(0, 0, 0; 1);\ntlo s;\n";
  const Outcome o = csg(text);
  EXPECT_EQ(o.status, 2);
  // The sphere has height 1; the 1000th "not" from the inside is too deep
  // (the first "not" is at column 11, each takes 4 columns).
  const int col = 11 + 4 * (kDeep - 1000);
  EXPECT_EQ(o.message, "hostile.geo:2:" + std::to_string(col) +
                           ": error: solid expression nested too deeply (more than 1000 levels)");
}

TEST(HostileCsg, DeepChainOfSolidReferencesIsAnError) {
  // The height counts through references: s_k = not s_{k-1}.
  std::string text = "algebraic3d\nsolid s0 = sphere(0, 0, 0; 1);\n";
  for (int i = 1; i <= 5000; ++i)
    text += "solid s" + std::to_string(i) + " = not s" + std::to_string(i - 1) + ";\n";
  text += "tlo s5000;\n";
  const Outcome o = csg(text);
  EXPECT_EQ(o.status, 2);
  // Line k + 2 defines s_k; s_1000 has height 1001 ("not" at column 15).
  EXPECT_EQ(o.message, "hostile.geo:1002:15: error: solid expression nested too deeply (more than 1000 levels)");
}

TEST(HostileCsg, ModeratelyDeepExpressionsAreAccepted) {
  // 998 "not"s over a sphere (height 999) and a union of 500 spheres.
  std::string u = "sphere(0, 0, 0; 1)";
  for (int i = 1; i < 500; ++i) u += " or sphere(" + std::to_string(i) + ", 0, 0; 1)";
  const Outcome o = csg("algebraic3d\nsolid a = " + repeat("not ", 998) + "sphere(0, 0, 0; 1);\nsolid b = " + u +
                        ";\ntlo b;\n");
  EXPECT_EQ(o.status, 0) << o.message;
}

TEST(HostileCsg, ThousandsOfPrimitives) {
  std::string text = "algebraic3d\n";
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    text += "solid s" + std::to_string(i) + " = sphere(" + std::to_string(3 * i) + ", 0, 0; 1);\n";
  for (int i = 0; i < n; ++i) text += "tlo s" + std::to_string(i) + ";\n";
  Outcome o;
  const double t = seconds_of([&] { o = csg(text); });
  EXPECT_EQ(o.status, 0) << o.message;
  EXPECT_LT(t, 30.0);
}

// Regression: Geometry::interval_bbox and surfaces_of recursed through
// shared subtrees without memoization, so these inputs took 2^60 steps.
TEST(HostileCsg, SolidsSharingSubtreesAreNotExpanded) {
  // s_k = s_{k-1} and s_{k-1}: a DAG of depth 60 whose tree would have
  // 2^60 leaves; every walk over it must share the common subtrees.
  std::string text = "algebraic3d\nsolid s0 = sphere(0, 0, 0; 1);\n";
  const int n = 60;
  for (int i = 1; i <= n; ++i)
    text += "solid s" + std::to_string(i) + " = s" + std::to_string(i - 1) + " and s" +
            std::to_string(i - 1) + " -bc=" + std::to_string(i) + ";\n";
  text += "tlo s" + std::to_string(n) + ";\n";
  const Outcome o = csg(text);
  EXPECT_EQ(o.status, 0) << o.message;
}

TEST(HostileCsg, AlternatingAndOrOverSharedSubtrees) {
  // s1 = a and b; s2 = s1 or s1; s3 = s2 and s2; ... 60 levels; the box of
  // the result is the box of a and b (two overlapping spheres).
  std::string text =
      "algebraic3d\nsolid a = sphere(0, 0, 0; 1);\nsolid b = sphere(0.5, 0, 0; 1);\nsolid s1 = a and b;\n";
  const int n = 60;
  for (int i = 2; i <= n; ++i)
    text += "solid s" + std::to_string(i) + " = s" + std::to_string(i - 1) + (i % 2 ? " and s" : " or s") +
            std::to_string(i - 1) + " -bc=2;\n";
  text += "tlo s" + std::to_string(n) + ";\n";
  const mg::csg::Geometry g = mg::csg::parse_string(text, "hostile.geo");
  ASSERT_EQ(g.tlos.size(), 1u);
  const mg::csg::Box& bb = g.tlos[0].bbox;
  EXPECT_DOUBLE_EQ(bb.lo.x(), -0.5);
  EXPECT_DOUBLE_EQ(bb.hi.x(), 1.0);
  EXPECT_DOUBLE_EQ(bb.lo.y(), -1.0);
  EXPECT_DOUBLE_EQ(bb.hi.z(), 1.0);
  EXPECT_EQ(g.num_surfaces(), 2);
  EXPECT_EQ(g.surfaces_of(g.tlos[0].node), (std::vector<int>{0, 1}));
}

// Regression: Geometry::add_surface compared each new surface with every
// earlier one (1000/2000/4000 solids of two spheres parsed in 0.19/0.67/
// 2.8 s); now a hash of the rounded coefficients. 20000 spheres, each used
// twice (inside and outside): one surface each.
TEST(HostileCsg, TwentyThousandSpheres) {
  std::string text = "algebraic3d\n";
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const std::string c = std::to_string(0.3 * i) + ", " + std::to_string(i % 7) + ", 0";
    text += "solid s" + std::to_string(i) + " = sphere(" + c + "; 0.5) and not sphere(" + c + "; 0.5);\n";
  }
  text += "solid all = sphere(0, 0, 0; 1e4);\ntlo all;\n";
  const mg::csg::Geometry g = mg::csg::parse_string(text, "many.geo");
  EXPECT_EQ(g.num_surfaces(), n + 1);
  for (int i = 0; i < n; i += 997) {
    const mg::csg::Node& and_node = g.node(g.solids[i].node);
    const mg::csg::Node& a = g.node(and_node.a);
    const mg::csg::Node& b = g.node(g.node(and_node.b).a);  // under the not
    EXPECT_EQ(a.surface, i);
    EXPECT_EQ(b.surface, i);
    EXPECT_EQ(a.flip, b.flip);
  }
}

// add_surface finds exactly what a scan with same_surface would: the same
// surface within the tolerance 1e-10 of the scaled coefficients (also when
// the two straddle a cell of the hash), the opposite one as flipped, the
// first stored of several; a surface 1e-9 away is new.
TEST(HostileCsg, SurfaceLookupKeepsTheToleranceOfSameSurface) {
  using mg::csg::Vec3;
  mg::csg::Geometry g;
  bool flipped = false;
  // x <= x0 with x0 on a cell boundary of the hash (cells of 2^-20)
  const double x0 = (12345 + 0.5) / double(1 << 20);
  const Vec3 e(1, 0, 0);
  const int a = g.add_surface(mg::csg::make_plane(Vec3(x0 - 4e-11, 0, 0), e), &flipped);
  EXPECT_FALSE(flipped);
  EXPECT_EQ(g.add_surface(mg::csg::make_plane(Vec3(x0 + 4e-11, 0, 0), e), &flipped), a);
  EXPECT_FALSE(flipped);
  EXPECT_EQ(g.add_surface(mg::csg::make_plane(Vec3(x0 + 4e-11, 0, 0), -e), &flipped), a);
  EXPECT_TRUE(flipped);
  const int b = g.add_surface(mg::csg::make_plane(Vec3(x0 + 1e-9, 0, 0), e), &flipped);
  EXPECT_NE(b, a);
  EXPECT_FALSE(flipped);
  // between a and b, within the tolerance of both: the first stored wins
  const int s1 = g.add_surface(mg::csg::make_sphere(Vec3(0, 0, 0), 1), &flipped);
  EXPECT_EQ(g.add_surface(mg::csg::make_sphere(Vec3(0, 0, 0), 1 + 1e-11), &flipped), s1);
  EXPECT_EQ(g.add_surface(mg::csg::make_sphere(Vec3(0, 0, 0), 1.001), &flipped), s1 + 1);
  EXPECT_EQ(g.num_surfaces(), 4);
}

// --- .in2d reader ---------------------------------------------------------------

Outcome in2d(const std::string& text) {
  return run_library([&] { mg::geom2d::parse_in2d(text, "hostile.in2d"); });
}

// A regular n-gon of straight segments, domain 1 inside.
std::string polygon_in2d(int n) {
  std::ostringstream s;
  s.precision(17);
  s << "splinecurves2dv2\n2\npoints\n";
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    s << i + 1 << " " << std::cos(a) << " " << std::sin(a) << "\n";
  }
  s << "segments\n";
  for (int i = 0; i < n; ++i) s << "1 0 2 " << i + 1 << " " << (i + 1) % n + 1 << " -bc=1\n";
  s << "materials\n1 disc -maxh=0.1\n";
  return s.str();
}

TEST(HostileIn2d, ThousandsOfSegments) {
  Outcome o;
  const double t = seconds_of([&] { o = in2d(polygon_in2d(20000)); });
  EXPECT_EQ(o.status, 0) << o.message;
  EXPECT_LT(t, 30.0);
}

// A serpentine of n long, nearly horizontal segments stacked in y: every
// segment spans the whole x range, so an x sweep compares all n^2/2 pairs;
// the crossing check's grid (rows thinner than the spacing) compares only
// neighbours. Valid: no two segments meet but at shared ends.
TEST(HostileIn2d, StackedLongSegmentsAreCheckedWithoutComparingAllPairs) {
  const int n = 40000;
  std::vector<Vec2d> pts;
  for (int i = 0; i < n; ++i) {
    const Vec2d a{0.0, double(i) / n}, b{1.0, (i + 0.5) / n};
    if (i % 2 == 0) pts.push_back(a), pts.push_back(b);
    else pts.push_back(b), pts.push_back(a);
  }
  pts.push_back({-0.5, pts.back().y});
  pts.push_back({-0.5, 0.0});
  std::ostringstream s;
  s.precision(17);
  s << "splinecurves2dv2\n2\npoints\n";
  // sheared a little so that no two points share an x coordinate
  for (size_t k = 0; k < pts.size(); ++k) s << k + 1 << " " << pts[k].x + 1e-3 * pts[k].y << " " << pts[k].y << "\n";
  s << "segments\n";
  for (size_t k = 0; k < pts.size(); ++k) s << "1 0 2 " << k + 1 << " " << (k + 1) % pts.size() + 1 << "\n";
  s << "materials\n1 a -maxh=0.1\n";
  const Outcome o = in2d(s.str());
  EXPECT_EQ(o.status, 0) << o.message;
  // the same with a thin triangle standing across all rows: a crossing
  std::string text = s.str();
  const int m = static_cast<int>(pts.size());
  const std::string a = std::to_string(m + 1), b = std::to_string(m + 2), c3 = std::to_string(m + 3);
  text.insert(text.find("materials"), "1 0 2 " + a + " " + b + "\n1 0 2 " + b + " " + c3 + "\n1 0 2 " + c3 + " " + a + "\n");
  text.insert(text.find("segments"), a + " 0.5 -0.25\n" + b + " 0.501 -0.25\n" + c3 + " 0.5005 1.25\n");
  const Outcome c = in2d(text);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.message.find("error: this segment crosses the segment of line"), std::string::npos) << c.message;
}

// Disabled in ctest: it compares wall-clock times, which a loaded machine
// makes flaky (tests must not time things; see DEVELOPERS). Run it by hand with
// --gtest_also_run_disabled_tests; a counter-based check is still to be written.
TEST(HostileIn2d, DISABLED_LargeFileReadsInLinearTimeSlow) {
  // 8x apart: a quadratic reader takes 8x as long per byte at the larger.
  const std::string small = polygon_in2d(10000), large = polygon_in2d(80000);
  Outcome o;
  const double t_small = seconds_of([&] { o = in2d(small); });
  ASSERT_EQ(o.status, 0) << o.message;
  const double t_large = seconds_of([&] { o = in2d(large); });
  ASSERT_EQ(o.status, 0) << o.message;
  // Sorting adds a log factor, caches and machine load more: allow 4x.
  const double ratio = (t_large / double(large.size())) / (t_small / double(small.size()));
  EXPECT_LT(ratio, 4.0) << t_small << " s for " << small.size() << " bytes, " << t_large << " s for "
                        << large.size();
  EXPECT_LT(t_large, 60.0);
}

// --- mesh readers ---------------------------------------------------------------

// n x n x n cells of 6 tets; the .vol file is about n^3 * 0.5 KB.
fs::path write_grid(int n, const std::string& ext) {
  const fs::path p = tmp_dir() / ("grid" + std::to_string(n) + ext);
  mg::io::write_mesh(mg::samples::grid_cube(n, 0.05), p.string());
  return p;
}

TEST(HostileMesh, TruncatedAtEveryTenthOfTheFile) {
  // A valid file cut anywhere is an error with a location, never a crash.
  for (const char* ext : {".vol", ".msh", ".mesh"}) {
    const std::string text = slurp(write_grid(2, ext));
    for (int k = 1; k < 10; ++k) {
      const fs::path p = tmp_dir() / ("cut" + std::to_string(k) + ext);
      spit(p, text.substr(0, text.size() * k / 10));
      const Outcome o = run_case(p);
      EXPECT_EQ(o.status, 2) << p << ": " << o.message;
      EXPECT_EQ(o.message.rfind(p.string() + ":", 0), 0u) << o.message;
      EXPECT_NE(o.message.find(": error: "), std::string::npos) << o.message;
    }
  }
}

// Reads a large mesh file at two sizes, 17x apart: a quadratic reader
// would take 17x as long per byte at the larger one. The bound (6x) is
// generous because caches and a loaded shared machine make the per-byte
// time of a linear reader grow too (measured: up to 4x at 30 MB).
// Disabled in ctest: it compares wall-clock times, which a loaded machine
// makes flaky (tests must not time things; see DEVELOPERS). Run it by hand with
// --gtest_also_run_disabled_tests; a counter-based check is still to be written.
TEST(HostileMesh, DISABLED_LargeFilesReadInLinearTimeSlow) {
  for (const char* ext : {".vol", ".msh", ".mesh"}) {
    // 20 and 50 cells per side: about 1.5 and 25 MB as .vol.
    const int ns = 20, nl = 50;
    const fs::path small = write_grid(ns, ext), large = write_grid(nl, ext);
    const double bytes_small = fs::file_size(small), bytes_large = fs::file_size(large);
    ASSERT_GT(bytes_large, 10 * bytes_small);
    std::printf("%s: %.1f MB and %.1f MB\n", ext, bytes_small / 1e6, bytes_large / 1e6);
    mg::Mesh m;
    const double t_small = seconds_of([&] { m = mg::io::read_mesh(small.string()); });
    ASSERT_EQ(m.num_tets(), 6 * ns * ns * ns);
    const double t_large = seconds_of([&] { m = mg::io::read_mesh(large.string()); });
    ASSERT_EQ(m.num_tets(), 6 * nl * nl * nl);
    const double per_byte_ratio = (t_large / bytes_large) / (t_small / bytes_small);
    EXPECT_LT(per_byte_ratio, 6.0) << ext << ": " << t_small << " s for " << bytes_small
                                   << " bytes, " << t_large << " s for " << bytes_large;
    EXPECT_LT(t_large, 60.0) << ext;
    fs::remove(small);
    fs::remove(large);
  }
}

}  // namespace
