// rulec as a program: the broken-rule corpus with its expected
// diagnostics, the shipped rule sets, --emit-cpp determinism and
// write-if-changed, and nothing left behind on error.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kRulec = std::string(MESHER_BINARY_DIR) + "/bin/rulec";
const std::string kSrc = MESHER_SOURCE_DIR;

struct RunResult {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult rulec(const std::string& args) {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("rulec_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / ("out" + std::to_string(counter)), err = dir / ("err" + std::to_string(counter));
  ++counter;
  const std::string cmd = kRulec + " " + args + " >" + out.string() + " 2>" + err.string();
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RulecCli, BrokenRulesGiveTheirExactDiagnostic) {
  int files = 0, errors = 0, regions = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/tests/rules/broken")) {
    if (e.path().extension() != ".rules") continue;
    ++files;
    const std::string text = slurp(e.path());
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("# CHECK: ([^\n]+)")))
        << e.path() << " has no '# CHECK:' line";
    const std::string expected = e.path().string() + ":" + m[1].str();
    const bool warning = m[1].str().find(": warning: ") != std::string::npos;
    RunResult r = rulec("--check " + e.path().string());
    // The first diagnostic is the expected one, location included.
    const std::string first = r.err.substr(0, r.err.find('\n'));
    EXPECT_EQ(first, expected) << "full output:\n" << r.err;
    EXPECT_EQ(r.status, warning ? 0 : 1) << e.path();
    if (warning) {
      EXPECT_EQ(rulec("-Werror --check " + e.path().string()).status, 1) << e.path();
      continue;
    }
    ++errors;
    // --emit-cpp on a broken file writes nothing. A rule that fails only
    // over its tolerance region is a warning for a plain --emit-cpp (the
    // build: the runtime validates placements exactly) and an error with
    // --check.
    const bool region = m[1].str().find(", within the class-") != std::string::npos;
    regions += region;
    const fs::path out = fresh_dir("rulec_broken_emit");
    const std::string emit_args = "--emit-cpp " + out.string() + " --name x " + e.path().string();
    if (region) {
      RunResult emit = rulec(emit_args);
      EXPECT_EQ(emit.status, 0) << e.path();
      std::string as_warning = expected;
      as_warning.replace(as_warning.find(": error: "), 9, ": warning: ");
      EXPECT_EQ(emit.err.substr(0, emit.err.find('\n')), as_warning);
      fs::remove_all(out);
      fs::create_directories(out);
    }
    RunResult emit = rulec((region ? "--check " : "") + emit_args);
    EXPECT_NE(emit.status, 0);
    EXPECT_TRUE(fs::is_empty(out)) << "output left behind for " << e.path();
  }
  EXPECT_GE(regions, 5);
  EXPECT_GE(files, 15);
  EXPECT_GE(errors, 15);
}

TEST(RulecCli, StrayTokenOnLineSevenIsLocated) {
  RunResult r = rulec("--check " + kSrc + "/tests/rules/broken/01_stray_token.rules");
  EXPECT_NE(r.err.find("01_stray_token.rules:7:"), std::string::npos) << r.err;
  EXPECT_EQ(r.status, 1);
}

// Both shipped rule sets pass every proof, over the class-1 tolerance
// region too (close_tet.wide, wedge_bc.wide and wedge_ca.wide were narrowed
// for it), with no warning: not even an unfinished proof.
TEST(RulecCli, ShippedRulesPassWithoutWarnings) {
  const std::string tri = kSrc + "/rules/triangles.rules", tet = kSrc + "/rules/tetrahedra.rules";
  RunResult r = rulec("-Werror --check " + tri + " " + tet);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("triangles.rules: 19 rules ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tetrahedra.rules: 36 rules ok"), std::string::npos) << r.out;
  // The build's mode: no warnings either, the tables written.
  const fs::path out = fresh_dir("rulec_shipped_emit");
  RunResult emit = rulec("--quiet --emit-cpp " + out.string() + " " + tri + " " + tet);
  ASSERT_EQ(emit.status, 0) << emit.err;
  EXPECT_TRUE(emit.err.empty()) << emit.err;
  EXPECT_TRUE(fs::exists(out / "tetrahedra_rules.cpp"));
}

TEST(RulecCli, EmitIsDeterministicAndWritesOnlyOnChange) {
  const fs::path a = fresh_dir("rulec_det_a"), b = fresh_dir("rulec_det_b");
  for (const char* set : {"triangles", "tetrahedra"}) {
    const std::string src = kSrc + "/rules/" + set + ".rules";
    ASSERT_EQ(rulec("--quiet --emit-cpp " + a.string() + " " + src).status, 0);
    ASSERT_EQ(rulec("--quiet --emit-cpp " + b.string() + " " + src).status, 0);
    for (const char* ext : {"_rules.h", "_rules.cpp"}) {
      const std::string name = std::string(set) + ext;
      const std::string ta = slurp(a / name);
      ASSERT_FALSE(ta.empty()) << name;
      EXPECT_EQ(ta, slurp(b / name)) << name << " differs between two runs";
      // The build's copy (same source) is byte-identical too.
      EXPECT_EQ(ta, slurp(fs::path(MESHER_BINARY_DIR) / "generated/rules" / name)) << name;
      EXPECT_EQ(ta.rfind("// ", 0), 0u);
      EXPECT_NE(ta.find("Generated by rulec from rules/" + std::string(set) + ".rules. Do not edit"),
                std::string::npos);
    }
    // Unchanged output is not rewritten (the build relies on it).
    const auto before = fs::last_write_time(a / (std::string(set) + "_rules.cpp"));
    ASSERT_EQ(rulec("--quiet --emit-cpp " + a.string() + " " + src).status, 0);
    EXPECT_EQ(before, fs::last_write_time(a / (std::string(set) + "_rules.cpp")));
  }
}

TEST(RulecCli, UsageErrorsExitTwo) {
  EXPECT_EQ(rulec("").status, 2);
  EXPECT_EQ(rulec("--check").status, 2);
  EXPECT_EQ(rulec("--frobnicate x.rules").status, 2);
  RunResult missing = rulec("--check /nonexistent/x.rules");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("cannot read '/nonexistent/x.rules'"), std::string::npos);
  RunResult help = rulec("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--emit-cpp"), std::string::npos);
}

}  // namespace
