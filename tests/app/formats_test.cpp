// Every output format read by the real programs (issue 7, "Formats"): a
// mesh is written to .vol, .msh 4.1, .msh 2.2, .vtu, .mesh and .stl, then
// loaded by meshio (all of them), Netgen (.vol) and Gmsh (.msh, .mesh,
// .stl); the counts and the volume (or area) each tool reads must equal
// ours. "Ours" is what `mesher --check FILE.vol --report` states of the
// .vol we wrote (for meshes the program made, it must agree with the run's
// own report). Tests skip with a message where a tool is missing. The
// counts per surface, domain and bc and the names through the same formats
// and tools are names_test.cpp's.
//
// To add a case, add a line to kRuns (a geometry the program meshes; a
// run of more than about a second goes to kSlowRuns, tested by one *Slow*
// test for all three tools) or to samples() (a Mesh built in the test).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "io/write_mesh.h"
#include "mesh/mesh_samples.h"
#include "peer_tools.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

// Geometries meshed by the program into every format: name, input, options.
struct Run {
  const char* name;
  const char* input;
  const char* args;
};
const Run kRuns[] = {
    {"lens", "examples/in2d/lens.in2d", ""},
    {"lshape2", "examples/in2d/lshape_two_materials.in2d", ""},
    {"square_hole", "examples/in2d/square_hole.in2d", "-h 0.1"},
    // The paper's three examples (section 3.4) as surface meshes at the
    // paper's h (25, 20, 8), and p3's volume mesh at h 16: the front does
    // not finish p3 at h 8 (nor at 12) yet; h 16 gives ~430 tets in ~0.3 s
    // CPU (h 10 also works, 1700 tets in ~1.3 s).
    {"p1_surface", "examples/csg/p1_cylsphere.geo", "-h 25 --stage surface"},
    {"p2_surface", "examples/csg/p2_tool.geo", "-h 20 --stage surface"},
    {"p3_surface", "examples/csg/p3_cubespheres.geo", "-h 8 --stage surface"},
    {"p3_volume", "examples/csg/p3_cubespheres.geo", "-h 16"},
    // Surface tlos: a sheet inside the volume (its triangles boundary
    // elements with the same domain on both sides) and one alone.
    {"sheet_through", "examples/csg/language/sheet_through.geo", "-h 0.4"},
    {"sheet_alone", "examples/csg/language/sheet_alone.geo", "-h 0.3 --stage surface"},
};
// Volume meshes of the paper's p1 and p2 at the paper's h (25 and 20):
// ~1000 and ~1800 tets, 0.7 s and 1.9 s CPU each (measured on the shared
// machine, where the wall time is 2-3 times that); each is meshed twice
// (the second run for --msh-version 2.2).
const Run kSlowRuns[] = {
    {"p1_volume", "examples/csg/p1_cylsphere.geo", "-h 25"},
    {"p2_volume", "examples/csg/p2_tool.geo", "-h 20"},
};

// The surface of a tet mesh: its triangles and the points they use.
mg::Mesh surface_of(const mg::Mesh& m) {
  mg::Mesh s(3);
  for (mg::Index f = 0; f < m.num_face_descriptors(); ++f) s.add_face_descriptor(m.face_descriptor(f));
  std::vector<mg::Index> id(static_cast<size_t>(m.num_points()), -1);
  for (mg::Triangle t : m.triangles()) {
    for (mg::Index& v : t.v) {
      if (id[static_cast<size_t>(v)] < 0) id[static_cast<size_t>(v)] = s.add_point(m.point(v));
      v = id[static_cast<size_t>(v)];
    }
    s.add_triangle(t);
  }
  return s;
}

struct Sample {
  const char* name;
  mg::Mesh mesh;
};
std::vector<Sample> samples() {
  return {{"grid_cube", mg::samples::grid_cube(3, 0.1, 7)},  // 162 tets, jittered
          {"block2", mg::samples::two_domain_block()},       // two domains, edge segments
          {"cube_surface", surface_of(mg::samples::grid_cube(3, 0.1, 7))}};
}

// What we say a mesh has (from a --report file).
struct Ours {
  std::string name;
  int dim = 0;
  long long points = -1, tets = -1, triangles = -1, segments = -1;
  double volume = 0, area = 0;
  std::vector<std::string> files;
  std::string run_report;  // the meshing run's own --report (empty for samples)
};

// The integer or number after "key": on a line of its own at the top level.
double top_level(const std::string& json, const std::string& key) {
  const std::string tag = "\n  \"" + key + "\": ";
  const size_t at = json.find(tag);
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + tag.size()));
}

// A number inside the report's "quality" object.
double quality_field(const std::string& json, const std::string& key) {
  const size_t q = json.find("\n  \"quality\": ");
  if (q == std::string::npos) return NAN;
  const std::string line = json.substr(q + 1, json.find('\n', q + 1) - q - 1);
  std::smatch m;
  if (!std::regex_search(line, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return NAN;
  return std::stod(m[1]);
}

Ours from_report(const std::string& name, const fs::path& report) {
  const std::string j = slurp(report);
  Ours o;
  o.name = name;
  o.dim = static_cast<int>(top_level(j, "dimension"));
  o.points = static_cast<long long>(top_level(j, "points"));
  o.tets = static_cast<long long>(top_level(j, "tets"));
  o.triangles = static_cast<long long>(top_level(j, "triangles"));
  o.segments = static_cast<long long>(top_level(j, "segments"));
  o.volume = o.tets > 0 ? quality_field(j, "volume") : 0.0;
  o.area = top_level(j, "triangle_area");
  return o;
}

const char* const kExts[] = {".vol", ".msh", ".22.msh", ".vtu", ".mesh", ".stl"};

// Our figures of the mesh in base.vol, by `mesher --check --report`.
Ours checked(const std::string& name, const fs::path& base) {
  const fs::path rep = tmp(name + ".check.json");
  Result c = mesher("--check " + base.string() + ".vol --report " + rep.string());
  EXPECT_EQ(c.status, 0) << name << ": " << c.err;
  Ours o = from_report(name, rep);
  for (const char* e : kExts) o.files.push_back(base.string() + e);
  return o;
}

// Meshes each run into every format (.msh 2.2 by a second run).
template <size_t N>
std::vector<Ours> mesh_runs(const Run (&runs)[N]) {
  std::vector<Ours> out;
  for (const Run& r : runs) {
    const fs::path base = tmp(std::string("fmt_") + r.name), rep = tmp(std::string(r.name) + ".json");
    std::string outs;
    for (const char* e : kExts)
      if (std::string(e) != ".22.msh") outs += " -o " + base.string() + e;
    const std::string common = kSrc + r.input + " -q " + r.args;
    Result a = mesher(common + outs + " --report " + rep.string());
    Result b = mesher(common + " --msh-version 2.2 -o " + base.string() + ".22.msh");
    EXPECT_EQ(a.status, 0) << r.name << ": " << a.err;
    EXPECT_EQ(b.status, 0) << r.name << ": " << b.err;
    Ours o = checked(r.name, base);
    o.run_report = slurp(rep);
    out.push_back(o);
  }
  return out;
}

// Meshes every kRuns entry and writes every sample; once per test program.
const std::vector<Ours>& all_meshes() {
  static const std::vector<Ours> all = [] {
    std::vector<Ours> out = mesh_runs(kRuns);
    for (const Sample& s : samples()) {
      const fs::path base = tmp(std::string("fmt_") + s.name);
      mg::io::WriteOptions v22;
      v22.msh_version = mg::io::MshVersion::V22;
      for (const char* e : kExts)
        mg::io::write_mesh(s.mesh, base.string() + e, std::string(e) == ".22.msh" ? v22 : mg::io::WriteOptions{});
      out.push_back(checked(s.name, base));
    }
    return out;
  }();
  return all;
}

// What a reader of `file` must find, given our figures: an .stl holds the
// triangles only, and its points are merged by coordinate by the readers
// (their count says nothing of ours, so it is not compared); a 3D .vtu
// leaves the edge segments out.
peer::Counts expected(const Ours& o, const std::string& file) {
  peer::Counts c;
  c.points = o.points;
  c.tets = o.tets;
  c.triangles = o.triangles;
  c.lines = o.segments;
  c.volume = o.volume;
  c.area = o.area;
  if (peer::ends_with(file, ".stl")) {
    c.points = -1;
    c.tets = 0;
    c.lines = 0;
    c.volume = 0;
  } else if (peer::ends_with(file, ".vtu") && o.dim == 3) {
    c.lines = 0;
  }
  return c;
}

// Loads every file of `meshes` the tool reads and compares with ours.
void compare(peer::Tool tool, const std::vector<Ours>& meshes) {
  std::vector<std::string> files;
  std::vector<std::pair<const Ours*, std::string>> which;
  for (const Ours& o : meshes)
    for (const std::string& f : o.files)
      if (peer::reads(tool, f)) {
        files.push_back(f);
        which.emplace_back(&o, f);
      }
  ASSERT_FALSE(files.empty());
  const fs::path work = tmp(std::string("peer_") + peer::name(tool));
  fs::create_directories(work);
  std::string log;
  const std::vector<peer::Loaded> got = peer::load(tool, files, work, log);
  ASSERT_EQ(got.size(), files.size()) << log;
  for (size_t i = 0; i < got.size(); ++i) {
    const Ours& o = *which[i].first;
    const std::string& f = which[i].second;
    SCOPED_TRACE(std::string(peer::name(tool)) + " reading " + f);
    ASSERT_TRUE(got[i].ok) << got[i].error;
    const peer::Counts want = expected(o, f), have = got[i].counts;
    if (want.points >= 0) { EXPECT_EQ(have.points, want.points); }
    EXPECT_EQ(have.tets, want.tets);
    EXPECT_EQ(have.triangles, want.triangles);
    EXPECT_EQ(have.lines, want.lines);
    // Shortest round-trip numbers in every writer: equal up to summation order.
    EXPECT_NEAR(have.volume, want.volume, 1e-12 * std::max(1.0, std::abs(want.volume)));
    EXPECT_NEAR(have.area, want.area, 1e-12 * std::max(1.0, std::abs(want.area)));
  }
}

void compare_with(peer::Tool tool) {
  std::string why;
  if (!peer::available(tool, why)) GTEST_SKIP() << why;
  compare(tool, all_meshes());
}

// The comparisons mean something only if our side is real.
void expect_sensible(const std::vector<Ours>& meshes) {
  for (const Ours& o : meshes) {
    SCOPED_TRACE(o.name);
    EXPECT_TRUE(o.dim == 2 || o.dim == 3);
    EXPECT_GT(o.points, 3);
    EXPECT_GT(o.triangles, 0);
    EXPECT_EQ(o.files.size(), std::size(kExts));
    for (const std::string& f : o.files) EXPECT_TRUE(fs::exists(f)) << f;
    if (o.tets > 0) { EXPECT_GT(o.volume, 0); }
    else EXPECT_GT(o.area, 0);
    // The run said what --check reads back from its .vol.
    if (!o.run_report.empty()) {
      EXPECT_NE(o.run_report.find("\"ok\": true"), std::string::npos);
      const std::string check_report = slurp(tmp(o.name + ".check.json"));
      for (const char* key : {"points", "tets", "triangles", "segments"}) {
        const double said = top_level(o.run_report, key);
        if (!std::isnan(said)) { EXPECT_EQ(said, top_level(check_report, key)) << key; }
      }
      if (o.tets > 0) {
        const double said = quality_field(o.run_report, "volume");
        EXPECT_NEAR(said, o.volume, 1e-12 * o.volume);
      }
    }
  }
}

}  // namespace

TEST(Formats, OurFiguresAreSensible) { expect_sensible(all_meshes()); }

TEST(Formats, MeshioReadsEveryFormat) { compare_with(peer::Tool::Meshio); }
TEST(Formats, NetgenLoadsVol) { compare_with(peer::Tool::Netgen); }
TEST(Formats, GmshReadsMshMeditAndStl) { compare_with(peer::Tool::Gmsh); }

// The slow runs, every tool in one test (the meshing is the cost); a
// missing tool is named and left out, all missing is a skip.
TEST(FormatsSlow, VolumeMeshesOfThePaperExamples) {
  const std::vector<Ours> meshes = mesh_runs(kSlowRuns);
  expect_sensible(meshes);
  int used = 0;
  std::string missing;
  for (peer::Tool tool : {peer::Tool::Meshio, peer::Tool::Netgen, peer::Tool::Gmsh}) {
    std::string why;
    if (!peer::available(tool, why)) {
      missing += why + "; ";
      continue;
    }
    ++used;
    compare(tool, meshes);
  }
  if (!missing.empty()) std::cout << "[ not run  ] " << missing << "\n";
  if (used == 0) GTEST_SKIP() << missing;
}
