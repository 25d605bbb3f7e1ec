// The catalogue of .geo diagnostics: every file in tests/csg/diagnostics
// has a "# CHECK: LINE:COL: error: ..." line, the exact message parse_file
// must give (after "FILE:"). And every word of Netgen's language that we do
// not read says so by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "csg/keywords.h"
#include "csg/parse.h"
#include "parse_errors.h"

namespace fs = std::filesystem;
using namespace mg::csg;
using mg::csg::test::error_of;

namespace {

std::string error_of_file(const std::string& path) {
  try {
    parse_file(path);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CsgDiagnostics, EveryFixtureGivesItsExactMessage) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MESHER_SOURCE_DIR) / "tests/csg/diagnostics")) {
    if (e.path().extension() != ".geo") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("# CHECK: ([^\n]+)")))
        << e.path() << " has no '# CHECK:' line";
    EXPECT_EQ(error_of_file(e.path().string()), e.path().string() + ":" + m[1].str());
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(CsgDiagnostics, EveryUnsupportedWordIsNamed) {
  int n = 0;
  for (auto role : {Word::Role::Statement, Word::Role::Solid}) {
    for (const std::string& w : words_of(role)) {
      const Word* k = find_word(w);
      if (k->supported) continue;
      SCOPED_TRACE(w);
      // Words Netgen 6.2 reserves without a meaning (tube, gencyl) say so.
      const std::string why = k->no_meaning ? std::string(": ") + k->no_meaning : std::string(" yet");
      // As a statement and inside a solid's expression.
      EXPECT_EQ(error_of("algebraic3d\n" + w + " x;\n"), "t.geo:2:1: error: `" + w + "` is not supported" + why);
      EXPECT_EQ(error_of("algebraic3d\nsolid a = sphere(0,0,0;1) and " + w + " (0, 0, 0);\n"),
                "t.geo:2:31: error: `" + w + "` is not supported" + why);
      ++n;
    }
  }
  EXPECT_GE(n, 1);
}

TEST(CsgDiagnostics, EditDistance) {
  EXPECT_EQ(edit_distance("orthobrik", "orthobrick"), 1);
  EXPECT_EQ(edit_distance("shpere", "sphere"), 1);  // a swap is one edit
  EXPECT_EQ(edit_distance("cone", "cube"), 2);
  EXPECT_EQ(edit_distance("", "tlo"), 3);
  EXPECT_EQ(closest_word("cylnder", words_of(Word::Role::Solid)), "cylinder");
  EXPECT_EQ(closest_word("sphere", words_of(Word::Role::Solid)), "");  // itself
  EXPECT_EQ(closest_word("x", {"or"}), "");    // a one-letter name is no typo
  EXPECT_EQ(closest_word("blob", words_of(Word::Role::Solid)), "");
  EXPECT_EQ(closest_word(std::string(100000, 'a'), {"and"}), "");  // no huge table
}
