// mesher on CSG geometry files (issue 4): --stage points and --stage edges
// write the special points and edges as .vtu and a JSON report; --stage
// surface (issue 5) the checked surface mesh in any mesh format; bad files
// exit 2 with file:line:col; the volume stage writes a checked mesh, or exits 1
// writing nothing.
#include <gtest/gtest.h>

#include "run_mesher.h"


#include <filesystem>
#include <fstream>
#include <regex>
#include <cstdlib>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";


// The number after "key": in a JSON text (first occurrence), or -1.
double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1;
  return std::stod(m[1]);
}

}  // namespace

TEST(MesherCsg, EdgesOfTheSection34ExampleWithReport) {
  const fs::path vtu = tmp("p3.vtu"), rep = tmp("p3.json");
  Result r = mesher(kGeo + "p3_cubespheres.geo -h 8 --stage edges -o " + vtu.string() + " --report " +
                    rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  for (const char* key : {"\"special_points\"", "\"crosspoints\"", "\"extremal_points\"",
                          "\"degenerate_points\"", "\"edges\"", "\"edge_length_total\"",
                          "\"boxes_per_level\"", "\"timings_s\"", "\"special_points\": ", "\"edges\": "})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_EQ(json_value(j, "crosspoints"), 24);
  EXPECT_EQ(json_value(j, "extremal_points"), 24);
  EXPECT_EQ(json_value(j, "degenerate_points"), 0);
  EXPECT_EQ(json_value(j, "edges"), 42);
  EXPECT_GT(json_value(j, "edge_length_total"), 2713);
  EXPECT_LT(json_value(j, "edge_length_total"), 2714.5);
  EXPECT_NE(j.find("\"ok\": true"), std::string::npos);
  // VTK: 48 special points as vertex cells plus one line cell per segment.
  const std::string v = slurp(vtu);
  ASSERT_NE(v.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(v.find("Name=\"edge\""), std::string::npos);
  const long segs = static_cast<long>(json_value(j, "edge_segments"));
  EXPECT_GT(segs, 42);
  EXPECT_NE(v.find("NumberOfCells=\"" + std::to_string(48 + segs) + "\""), std::string::npos);
  EXPECT_NE(r.out.find("42 edges"), std::string::npos) << r.out;
}

TEST(MesherCsg, PointsStageWritesOnlyThePoints) {
  const fs::path vtu = tmp("cube.vtu"), rep = tmp("cube.json");
  Result r = mesher(kGeo + "cube.geo --stage points -o " + vtu.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  EXPECT_EQ(json_value(j, "crosspoints"), 8);
  EXPECT_EQ(j.find("\"edges\""), std::string::npos);
  const std::string v = slurp(vtu);
  EXPECT_NE(v.find("NumberOfPoints=\"8\" NumberOfCells=\"8\""), std::string::npos);
}

TEST(MesherCsg, BadGeometryExitsTwoWithItsLocation) {
  const fs::path f = tmp("bad.geo");
  std::ofstream(f) << "algebraic3d\nsolid a = sphere (0, 0, 0; 1);\ntlo b;\n";
  Result r = mesher(f.string() + " --stage edges -o " + tmp("bad.vtu").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(f.string() + ":3:5: error:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp("bad.vtu")));
}

// A box of edge 10 without a maxh of its own: at -h 5 the volume stage
// takes about 0.1 s (47 tets).
fs::path box_geo() {
  const fs::path f = tmp("box10.geo");
  std::ofstream(f) << "algebraic3d\nsolid b = orthobrick (0, 0, 0; 10, 10, 10);\ntlo b;\n";
  return f;
}

// The volume stage (the default) on an example it meshes: exit 0, a file
// that passes the independent `mesher --check`, the volume of the box.
TEST(MesherCsg, VolumeStageWritesACheckedMesh) {
  const fs::path out = tmp("box_volume.vol"), rep = tmp("box_volume.json");
  Result r = mesher(box_geo().string() + " -h 5 --quiet -o " + out.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  ASSERT_TRUE(fs::exists(out));
  Result c = mesher("--check " + out.string());
  EXPECT_EQ(c.status, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("valid"), std::string::npos) << c.out;
  const std::string j = slurp(rep);
  EXPECT_NE(j.find("\"ok\": true"), std::string::npos) << j;
  EXPECT_NE(j.find("\"stage\": \"volume\""), std::string::npos) << j;
  // Plane faces only: the tets fill the box exactly (up to rounding).
  const double v = json_value(j.substr(j.find("\"volume\": {")), "volume");
  EXPECT_NEAR(v, 1000.0, 1e-9);
  EXPECT_GT(json_value(j, "tets"), 5);
}

// A front given up after ten steps (--max-front-steps): exit 1, the
// message names the stage (volume), the domain and a point of the front,
// the progress line of the stage ends in "failed", no mesh is written (nor
// a temporary file beside it), and the report says what failed.
TEST(MesherCsg, VolumeStageFailureWritesNothing) {
  const fs::path out = tmp("box_failed.vol"), rep = tmp("box_failed.json");
  fs::remove(out);
  Result r = mesher(box_geo().string() + " -h 3 --max-front-steps 10 -o " + out.string() + " --report " +
                    rep.string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("mesher: error: volume: domain 1: step limit reached with [0-9]+ "
                                                   "front faces left, one at \\(-?[0-9.e+-]+, -?[0-9.e+-]+, "
                                                   "-?[0-9.e+-]+\\)")))
      << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("\nvolume front +[0-9]+ tets .* failed\n"))) << r.err;
  EXPECT_LT(r.err.find(" failed\n"), r.err.find("mesher: error: volume")) << "the stage's line first:\n" << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_NE(e.path().filename().string().rfind("." + out.filename().string(), 0), 0u) << e.path();
  const std::string j = slurp(rep);
  EXPECT_NE(j.find("\"ok\": false"), std::string::npos) << j;
  EXPECT_NE(j.find("\"error\": \"volume: domain 1: step limit reached"), std::string::npos) << j;
  EXPECT_EQ(json_value(j, "steps"), 10) << j;  // volume_front: the front's counters
}

TEST(MesherCsg, EdgeStageWritesOnlyVtu) {
  Result r = mesher(kGeo + "cube.geo --stage edges -o " + tmp("c.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("only .vtu"), std::string::npos) << r.err;
  r = mesher(kGeo + "cube.geo --stage edges");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no output"), std::string::npos) << r.err;
}

// Every example of the repository gets through the edge stage.
TEST(MesherCsg, EveryExampleGivesItsEdges) {
  for (const auto& entry : fs::directory_iterator(kGeo)) {
    if (entry.path().extension() != ".geo") continue;
    const fs::path rep = tmp("ex.json");
    Result r = mesher(entry.path().string() + " --stage edges --report " + rep.string());
    EXPECT_EQ(r.status, 0) << entry.path() << r.err;
    EXPECT_GE(json_value(slurp(rep), "edges"), 0) << entry.path();
  }
}

// --stage surface: the CLI contract of issue 5 (report keys surface.faces,
// .triangles, .min_angle, .closed; the mesh written by extension).
TEST(MesherCsg, SurfaceStageWritesTheMeshAndReport) {
  const fs::path vtu = tmp("bib.vtu"), vol = tmp("bib.vol"), rep = tmp("bib.json");
  Result r = mesher(kGeo + "ball_in_block.geo -h 4 --stage surface -o " + vtu.string() + " -o " + vol.string() +
                    " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  EXPECT_NE(j.find("\"stage\": \"surface\""), std::string::npos) << j;
  EXPECT_EQ(json_value(j, "faces"), 7);  // 6 block faces + the ball interface (once)
  EXPECT_GT(json_value(j, "triangles"), 100);
  EXPECT_GT(json_value(j, "min_angle"), 10);
  EXPECT_NE(j.find("\"closed\": true"), std::string::npos) << j;
  EXPECT_NE(j.find("\"ok\": true"), std::string::npos);
  const std::string v = slurp(vtu);
  EXPECT_NE(v.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(slurp(vol).find("surfaceelements"), std::string::npos);
  // The written mesh passes the independent --check.
  r = mesher("--check " + vol.string());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
}

TEST(MesherCsg, SurfaceStageOfThePaperExamples) {
  for (const auto& [file, h] : {std::pair{"p1_cylsphere.geo", "25"}, {"p2_tool.geo", "20"}, {"p3_cubespheres.geo", "8"}}) {
    const fs::path rep = tmp("paper.json");
    Result r = mesher(kGeo + file + " -h " + h + " --stage surface -o " + tmp("paper.stl").string() + " --report " +
                      rep.string());
    ASSERT_EQ(r.status, 0) << file << r.err;
    const std::string j = slurp(rep);
    EXPECT_NE(j.find("\"closed\": true"), std::string::npos) << file;
    EXPECT_GT(json_value(j, "triangles"), 100) << file;
  }
}

// --stage surface prints the same summary as the other stages (points,
// triangles per surface, time per stage, the ten-bin histogram of the
// triangles' minimum angles) and puts its figures in the report.
TEST(MesherCsg, SurfaceStageSummaryAndReport) {
  const fs::path vol = tmp("cone_s.vol"), rep = tmp("cone_s.json");
  Result r = mesher(kGeo + "cone.geo -h 4 --stage surface -o " + vol.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = slurp(rep);
  const long long triangles = static_cast<long long>(json_value(j, "triangles"));
  const long long points = static_cast<long long>(json_value(j, "points"));
  ASSERT_GT(triangles, 50);
  EXPECT_NE(r.err.find("cone.geo: surface mesh, " + std::to_string(points) + " points, " +
                       std::to_string(triangles) + " surface triangles"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("  triangles per surface: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  time: read "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", surface "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("minimum angle per triangle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wrote " + vol.string()), std::string::npos) << r.err;
  EXPECT_NE(j.find("\"mesh_kind\": \"surface\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"quality_measure\": \"min_angle\""), std::string::npos) << j;
  // Ten bins holding every triangle.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(j, m, std::regex("min_angle_histogram\": \\{[^}]*\"count\": \\[([0-9, ]*)\\]"))) << j;
  std::istringstream in(std::regex_replace(std::string(m[1]), std::regex(","), " "));
  long long sum = 0, bins = 0;
  for (long long c; in >> c; ++bins) sum += c;
  EXPECT_EQ(bins, 10);
  EXPECT_EQ(sum, triangles);
  EXPECT_GE(json_value(j, "time_total_s"), 0);
  EXPECT_GE(json_value(j.substr(j.find("\"timings_s\"")), "surface"), 0) << j;
  // --check reads the same counts back.
  Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find(std::to_string(points) + " points, " + std::to_string(triangles) + " surface triangles"),
            std::string::npos)
      << c.out;
}

// On a terminal the progress line is open while a stage runs: the error
// must start on a line of its own, after the stage's line ends "failed".
TEST(MesherCsg, VolumeFailureOnATerminalStartsOnItsOwnLine) {
  setenv("MESHER_PROGRESS", "tty", 1);
  Result r = mesher(box_geo().string() + " -h 3 --max-front-steps 10 -o " + tmp("box_tty.vol").string());
  unsetenv("MESHER_PROGRESS");
  EXPECT_EQ(r.status, 1) << r.err;
  const size_t at = r.err.find("mesher: error: volume: domain 1: step limit reached");
  ASSERT_NE(at, std::string::npos) << r.err;
  ASSERT_GT(at, 0u);
  EXPECT_EQ(r.err[at - 1], '\n') << r.err;
  EXPECT_NE(r.err.rfind("failed", at), std::string::npos) << r.err;
}
