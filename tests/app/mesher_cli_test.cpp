// The mesher program as a user meets it (issue 7): --help, --version,
// usage errors with exit status 2, --check on valid and broken meshes.
#include <gtest/gtest.h>

#include "run_mesher.h"


#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/write_mesh.h"
#include "mesh/mesh_samples.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {


TEST(MesherCli, HelpListsEveryOptionWithDefaults) {
  Result r = mesher("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--maxh", "--grading", "--curvature-safety", "--optimize-steps", "--stage",
                          "--report", "--quiet", "--verbose", "--threads", "--regions", "--check",
                          "--interpret", "--msh-version", "--version", "--max-front-steps",
                          "--chordal-error", "--curvature-scope", "--segments-per-edge", "--fineness",
                          "--meshsize-file"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  EXPECT_NE(r.out.find("[0.3]"), std::string::npos);  // a default shown
}

TEST(MesherCli, VersionPrints) {
  Result r = mesher("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("mesher ", 0), 0u);
}

TEST(MesherCli, UsageErrorsExitTwoAndNameTheOption) {
  struct Case {
    const char* args;
    const char* message;
  } cases[] = {
      {"", "no input file"},
      {"x.geo --frobnicate", "unknown option '--frobnicate'"},
      {"x.geo -h", "option '-h' needs a value"},
      {"x.geo -h abc", "option '-h' needs a number, not 'abc'"},
      {"x.geo -h -1", "option '-h' needs a mesh size > 0"},
      {"x.geo --grading 2", "option '--grading' needs a value from 0 to 1"},
      {"x.geo --stage tets", "option '--stage' takes points, edges, surface or volume"},
      {"x.geo --msh-version 3", "option '--msh-version' takes 4.1 or 2.2"},
      // nothing is randomised: there is no seed to set
      {"x.geo --seed 1", "unknown option '--seed'"},
      {"a.geo b.geo", "more than one input file"},
  };
  for (const Case& c : cases) {
    Result r = mesher(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(MesherCli, UnreadableInputExitsTwo) {
  Result r = mesher("/nonexistent/x.geo");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot read '/nonexistent/x.geo'"), std::string::npos) << r.err;
}

TEST(MesherCli, CheckAcceptsAValidMeshAndPrintsQuality) {
  const fs::path f = tmp("cube.vol");
  mg::io::write_mesh(mg::samples::cube6(), f.string());
  Result r = mesher("--check " + f.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 tets"), std::string::npos) << r.out;
}

TEST(MesherCli, CheckRejectsAnInvertedTet) {
  mg::Mesh m = mg::samples::cube6();
  std::swap(m.tet(2).v[0], m.tet(2).v[1]);
  const fs::path f = tmp("bad.mesh");
  mg::io::write_mesh(m, f.string());
  Result r = mesher("--check " + f.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("invalid mesh"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inverted"), std::string::npos) << r.err;
}

TEST(MesherCli, CheckOfAMalformedFileNamesTheLine) {
  const fs::path f = tmp("broken.mesh");
  std::ofstream(f) << "MeshVersionFormatted 2\nDimension 3\nVertices\nbanana\n";
  Result r = mesher("--check " + f.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(f.string() + ":4:"), std::string::npos) << r.err;
}

}  // namespace

namespace {

const std::string kExamples = std::string(MESHER_SOURCE_DIR) + "/examples/in2d/";

TEST(MesherPlane, MeshesAnExampleWritesValidFilesAndAReport) {
  const fs::path vol = tmp("lens.vol"), vtu = tmp("lens.vtu"), rep = tmp("lens.json");
  fs::remove(vol);
  Result r = mesher(kExamples + "lens.in2d -o " + vol.string() + " -o " + vtu.string() + " --report " +
                    rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("80 triangles"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(vol));
  ASSERT_TRUE(fs::exists(vtu));
  // What we wrote passes our own independent reading and checking.
  Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << c.err;
  const std::string json = slurp(rep);
  for (const char* key : {"\"ok\": true", "\"triangles\"", "\"min_angle\"", "\"timings_s\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
}

TEST(MesherPlane, TwoMaterialsConform) {
  const fs::path vol = tmp("lshape.vol");
  Result r = mesher(kExamples + "lshape_two_materials.in2d -o " + vol.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("(2 domains)"), std::string::npos) << r.err;
  EXPECT_EQ(mesher("--check " + vol.string()).status, 0);
}

TEST(MesherPlane, BadGeometryExitsTwoWithItsLocation) {
  const fs::path f = tmp("bad.in2d");
  std::ofstream(f) << "splinecurves2dv2\n5\n\npoints\n1 0 0\n2 1 0\n3 0 1\n\nsegments\n1 0 2 1 2\n1 0 2 2 9\n";
  const fs::path out = tmp("bad.vol");
  fs::remove(out);
  Result r = mesher(f.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(f.string() + ":11:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written on failure";
}

TEST(MesherPlane, UnknownOutputFormatIsAUsageError) {
  Result r = mesher(kExamples + "lens.in2d -o " + tmp("x.foo").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown format"), std::string::npos) << r.err;
}

TEST(MesherPlane, UnwritableOutputNamesThePath) {
  Result r = mesher(kExamples + "lens.in2d -o /nonexistent/dir/x.vol");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/x.vol"), std::string::npos) << r.err;
}

TEST(MesherPlane, InterpreterGivesTheSameMesh) {
  const fs::path a = tmp("gen.mesh"), b = tmp("interp.mesh");
  ASSERT_EQ(mesher(kExamples + "lens.in2d -q -o " + a.string()).status, 0);
  ASSERT_EQ(mesher(kExamples + "lens.in2d -q --interpret -o " + b.string()).status, 0);
  EXPECT_EQ(slurp(a), slurp(b));
}

}  // namespace
