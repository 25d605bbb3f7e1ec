// Groups and names through every format we write (issue 20): a mesh is
// written to .vol, .msh 4.1, .msh 2.2, .vtu and .mesh, then read back by our
// own reader (.vol .msh .mesh), meshio (all), Gmsh's Python API (.msh,
// .mesh) and Netgen (.vol); each must find the cells per surface, per
// domain and per bc, and the names, as the mesh has them, as far as the
// format carries them:
//   .vol   surface, bc, domain, face descriptor; bc names and materials
//          (meshio keeps one number per cell: the bc of a triangle)
//   .msh   physical groups (domain, bc) and entities (one per face
//          descriptor: compared as the multiset of their sizes); names
//   .vtu   cell data domain, bc, surface; names as field data
//   .mesh  references (domain, bc); names in comments (our reader only)
// "As the mesh has them": per surface and per domain from the run's own
// summary (printed before any file is written), per bc and the names from
// our .vol read back, whose names must be the ones the input gives.
// A missing tool is a skip with a message.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <regex>
#include <string>
#include <vector>

#include "io/read_mesh.h"
#include "peer_groups.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;
using peer::Groups;

namespace {

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

// Two materials with named boundaries in 2D: the L-shape of
// examples/in2d/lshape_two_materials.in2d with -bcname on its segments
// (bc 1 and 3 named, 2, 4 and 5 not).
const char* kNamedLshape = R"(splinecurves2dv2
2
points
1 0 0
2 1 0
3 2 0
4 2 1
5 1 1
6 1 2
7 0 2
segments
1 0 2 1 2 -bc=1 -bcname=bottom
2 0 2 2 3 -bc=1 -bcname=bottom
2 0 2 3 4 -bc=2
2 0 2 4 5 -bc=3 -bcname=step
1 2 2 2 5 -bc=4
1 0 2 5 6 -bc=3 -bcname=step
1 0 2 6 7 -bc=2
1 0 2 7 1 -bc=5
materials
1 steel -maxh=0.1
2 copper -maxh=0.25
)";

struct Case {
  const char* name;
  std::string input;  // path
  const char* args;
  int dim;
  // The names the input gives: (dim, number) -> name.
  std::map<std::pair<int, int>, std::string> names;
};

std::vector<Case> cases() {
  const fs::path lshape = tmp("named_lshape.in2d");
  { std::ofstream(lshape) << kNamedLshape; }
  return {
      {"named_block", kSrc + "examples/csg/named_block.geo", "-h 2.5", 3,
       {{{2, 1}, "inlet"}, {{2, 2}, "outlet"}, {{2, 3}, "wall"}, {{2, 4}, "ball_surface"},
        {{3, 1}, "water"}, {{3, 2}, "steel"}}},
      // The paper's p1 (issue 20: surfaces 0 and 1 came back as one), its
      // volume mesh (~0.5 s CPU) and its surface mesh.
      {"p1_volume", kSrc + "examples/csg/p1_cylsphere.geo", "-h 25", 3, {}},
      {"p1_surface", kSrc + "examples/csg/p1_cylsphere.geo", "-h 25 --stage surface", 3, {}},
      // Surface tlos: a named sheet inside the box (bc 7 "crack") and a
      // named one alone (bc 8 "cap", a surface mesh).
      {"sheet_through", kSrc + "examples/csg/language/sheet_through.geo", "-h 0.4", 3, {{{2, 7}, "crack"}}},
      {"sheet_alone", kSrc + "examples/csg/language/sheet_alone.geo", "-h 0.3 --stage surface", 3,
       {{{2, 8}, "cap"}}},
      {"named_lshape", lshape.string(), "", 2,
       {{{1, 1}, "bottom"}, {{1, 3}, "step"}, {{2, 1}, "steel"}, {{2, 2}, "copper"}}},
  };
}

const char* const kExts[] = {".vol", ".msh", ".22.msh", ".vtu", ".mesh"};

// "  LABEL: 1: 20, 2: 30" -> {1: 20, 2: 30}.
std::map<long long, long long> summary_map(const std::string& err, const std::string& label) {
  std::map<long long, long long> out;
  std::smatch m;
  if (!std::regex_search(err, m, std::regex(label + "[^:]*: ([0-9:, ]+)\n"))) return out;
  const std::string list = m[1];
  std::regex item("([0-9]+): ([0-9]+)");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), item); it != std::sregex_iterator(); ++it)
    out[std::stoll((*it)[1])] = std::stoll((*it)[2]);
  return out;
}

struct Meshed {
  const Case* c;
  std::string base;
  Groups want;  // the reference
};

const std::vector<Meshed>& all_meshed() {
  static const std::vector<Case> cs = cases();
  static const std::vector<Meshed> all = [] {
    std::vector<Meshed> out;
    for (const Case& c : cs) {
      const std::string base = tmp(std::string("names_") + c.name).string();
      std::string outs;
      for (const char* e : kExts)
        if (std::string(e) != ".22.msh") outs += " -o " + base + e;
      Result a = mesher(c.input + " " + c.args + outs);
      Result b = mesher(c.input + " -q " + c.args + " --msh-version 2.2 -o " + base + ".22.msh");
      EXPECT_EQ(a.status, 0) << c.name << ": " << a.err;
      EXPECT_EQ(b.status, 0) << c.name << ": " << b.err;
      Meshed m{&c, base, peer::groups_of(mg::io::read_mesh(base + ".vol"))};
      // Per surface (0-based in the summary) and per domain from the run.
      const std::string top = c.dim == 3 ? "tetra domain" : "triangle domain";
      if (std::string(c.args).find("--stage surface") == std::string::npos) {  // a surface mesh has no tets
        const auto per_domain = summary_map(a.err, c.dim == 3 ? "tets per domain" : "triangles per domain");
        EXPECT_FALSE(per_domain.empty()) << a.err;
        auto it = m.want.counts.find(top);
        EXPECT_TRUE(it != m.want.counts.end() && it->second == per_domain) << c.name << ": " << a.err;
      } else {
        EXPECT_EQ(m.want.counts.count(top), 0u);
      }
      if (c.dim == 3) {
        std::map<long long, long long> per_surface;
        for (const auto& [s, n] : summary_map(a.err, "triangles per surface")) per_surface[s + 1] = n;
        EXPECT_FALSE(per_surface.empty()) << a.err;
        auto it = m.want.counts.find("triangle surface");
        EXPECT_TRUE(it != m.want.counts.end() && it->second == per_surface) << c.name;
      }
      EXPECT_EQ(m.want.names, c.names) << c.name;
      out.push_back(std::move(m));
    }
    return out;
  }();
  return all;
}

// Compare one count map of `got` (their key) with ours; `multiset`: only
// the sizes of the groups (entities are numbered by the writer).
void expect_counts(const Groups& got, const std::string& theirs, const Groups& want, const std::string& ours,
                   bool multiset) {
  SCOPED_TRACE(theirs + " vs our " + ours);
  auto g = got.counts.find(theirs);
  auto w = want.counts.find(ours);
  ASSERT_NE(w, want.counts.end());
  ASSERT_NE(g, got.counts.end()) << "no " << theirs;
  if (!multiset) {
    EXPECT_EQ(g->second, w->second);
    return;
  }
  std::vector<long long> a, b;
  for (const auto& [k, n] : g->second) a.push_back(n);
  for (const auto& [k, n] : w->second) b.push_back(n);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

// The names of the domains and boundaries a reader found, without the
// placeholders: Netgen's "default" and the .msh writer's names of unnamed
// groups ("bc3", "domain2"; 3D edges are "edgeK" curves).
std::map<std::pair<int, int>, std::string> real_names(const Groups& g, int dim) {
  static const std::regex placeholder("(bc|domain|edge)[0-9]+|default");
  std::map<std::pair<int, int>, std::string> out;
  for (const auto& [k, name] : g.names)
    if (k.first >= dim - 1 && !std::regex_match(name, placeholder)) out[k] = name;
  return out;
}

bool ends_with(const std::string& s, const std::string& e) { return peer::ends_with(s, e); }

// What each reader of each format is compared on: (their key, our key,
// multiset). The cell types: top = tetra (3D) or triangle (2D), boundary =
// triangle (3D) or line (2D).
struct Check {
  std::string theirs, ours;
  bool multiset = false;
};
std::vector<Check> checks(const std::string& tool, const std::string& file, int dim) {
  const std::string top = dim == 3 ? "tetra" : "triangle", bnd = dim == 3 ? "triangle" : "line";
  const std::string dom = top + " domain", bc = bnd + " bc";
  std::vector<Check> c;
  const bool vol = ends_with(file, ".vol"), msh = ends_with(file, ".msh"), vtu = ends_with(file, ".vtu");
  if (tool == "ours" || tool == "netgen") {
    c = {{dom, dom}, {bc, bc}};
    if (dim == 3 && vol) c.insert(c.end(), {{"triangle surface", "triangle surface"}, {"triangle entity", "triangle entity"}});
    if (dim == 3 && msh) c.push_back({"triangle entity", "triangle entity", true});
  } else if (tool == "meshio") {
    const std::string key = vol ? "netgen:index" : msh ? "gmsh:physical" : vtu ? "" : "medit:ref";
    if (vtu) {
      c = {{top + " domain", dom}, {bnd + " bc", bc}};
      if (dim == 3) c.push_back({"triangle surface", "triangle surface"});
    } else {
      c = {{top + " " + key, dom}, {bnd + " " + key, bc}};
    }
    if (msh && dim == 3) c.push_back({"triangle gmsh:geometrical", "triangle entity", true});
  } else if (tool == "gmsh") {
    if (msh) {
      c = {{top + " physical", dom}, {bnd + " physical", bc}};
      if (dim == 3) c.push_back({"triangle entity", "triangle entity", true});
    } else {  // .mesh: the references become elementary entities
      c = {{top + " entity", dom}, {bnd + " entity", bc}};
    }
  }
  return c;
}

// Whether the reader gets the names from this format.
bool carries_names(const std::string& tool, const std::string& file) {
  if (ends_with(file, ".mesh")) return tool == "ours";
  return true;
}

void compare(const std::string& tool, const Meshed& m, const std::string& file, const Groups& got) {
  SCOPED_TRACE(tool + " reading " + file);
  ASSERT_TRUE(got.ok) << got.error;
  const int dim = m.c->dim;
  for (const Check& c : checks(tool, file, dim)) {
    // A surface mesh has no tets: nothing per domain to compare.
    if (dim == 3 && m.want.counts.count("tetra domain") == 0 && c.ours == "tetra domain") {
      EXPECT_EQ(got.counts.count(c.theirs), 0u);
      continue;
    }
    expect_counts(got, c.theirs, m.want, c.ours, c.multiset);
  }
  if (carries_names(tool, file)) {
    EXPECT_EQ(real_names(got, dim), m.want.names);
  }
}

std::vector<std::string> files_of(const Meshed& m, bool (*reads)(const std::string&)) {
  std::vector<std::string> f;
  for (const char* e : kExts)
    if (reads(m.base + e)) f.push_back(m.base + e);
  return f;
}

void compare_tool(peer::Tool tool, bool (*reads)(const std::string&)) {
  std::string why;
  if (!peer::groups_available(tool, why)) GTEST_SKIP() << why;
  std::vector<std::string> files;
  std::vector<std::pair<const Meshed*, std::string>> which;
  for (const Meshed& m : all_meshed())
    for (const std::string& f : files_of(m, reads)) {
      files.push_back(f);
      which.emplace_back(&m, f);
    }
  ASSERT_FALSE(files.empty());
  const fs::path work = tmp(std::string("names_peer_") + peer::name(tool));
  fs::create_directories(work);
  std::string log;
  const std::vector<Groups> got = peer::load_groups(tool, files, work, log);
  ASSERT_EQ(got.size(), files.size()) << log;
  for (size_t i = 0; i < got.size(); ++i) compare(peer::name(tool), *which[i].first, which[i].second, got[i]);
}

}  // namespace

// Each test program run meshes all cases once (ctest runs every test in a
// process of its own): our reader's checks are one test.
TEST(Names, OurReaderKeepsGroupsNamesAndColours) {
  for (const Meshed& m : all_meshed())
    for (const std::string& f : files_of(m, [](const std::string& f) { return !peer::ends_with(f, ".vtu"); }))
      compare("ours", m, f, peer::groups_of(mg::io::read_mesh(f)));

  // The bug of issue 20: p1's surfaces 0 and 1 (352 triangles each at h 25)
  // were written as one surface of 704; the counts per surface are checked
  // against the run's summary in all_meshed().
  for (const Meshed& m : all_meshed()) {
    if (m.c->dim != 3) continue;
    SCOPED_TRACE(m.c->name);
    const mg::Mesh r = mg::io::read_mesh(m.base + ".vol");
    std::set<int> surfaces;
    for (mg::Index f = 0; f < r.num_face_descriptors(); ++f) surfaces.insert(r.face_descriptor(f).surface);
    EXPECT_EQ(surfaces.size(), m.want.counts.at("triangle surface").size());
    // 0-based again after the round trip: the 1-based surfaces of the
    // groups, less one (p1's start at 0; the lone cap is surface 6).
    std::set<int> want;
    for (const auto& [s, n] : m.want.counts.at("triangle surface")) want.insert(static_cast<int>(s) - 1);
    EXPECT_EQ(surfaces, want);
  }

  // -col of the tlos reaches the .vol's face_colours: a face shows the
  // colour of the tlo inside it.
  const Meshed& m = all_meshed().front();
  ASSERT_STREQ(m.c->name, "named_block");
  const mg::Mesh r = mg::io::read_mesh(m.base + ".vol");
  ASSERT_GT(r.num_face_descriptors(), 0);
  for (mg::Index f = 0; f < r.num_face_descriptors(); ++f) {
    const mg::FaceDescriptor& d = r.face_descriptor(f);
    ASSERT_TRUE(d.colour.has_value()) << f;
    const std::array<double, 3> want = d.domain_in == 2 ? std::array<double, 3>{0.6, 0.6, 0.6}
                                                        : std::array<double, 3>{0, 0, 1};
    EXPECT_EQ(*d.colour, want) << "descriptor " << f << " (domain_in " << d.domain_in << ")";
  }
}

TEST(Names, MeshioReadsGroupsAndNames) {
  compare_tool(peer::Tool::Meshio, [](const std::string&) { return true; });
}
TEST(Names, GmshReadsGroupsAndNames) {
  compare_tool(peer::Tool::Gmsh, [](const std::string& f) {
    return peer::ends_with(f, ".msh") || peer::ends_with(f, ".mesh");
  });
}
TEST(Names, NetgenReadsGroupsAndNames) {
  compare_tool(peer::Tool::Netgen, [](const std::string& f) { return peer::ends_with(f, ".vol"); });
}

// A name belongs to a bc number in every format: two names for one bc is an
// input error at the second name (exit 2), in .geo and in .in2d files.
TEST(Names, TwoNamesForOneBcIsAnInputError) {
  const fs::path geo = tmp("clash.geo"), in2d = tmp("clash.in2d");
  {
    std::ofstream(geo) << "algebraic3d\n"
                          "solid a = plane(0,0,0; -1,0,0) -bcname=left;\n"
                          "solid box = orthobrick(0,0,0; 1,1,1) and a -bc=3;\n"
                          "solid b = plane(1,0,0; 1,0,0) -bcname=right;\n"
                          "tlo box;\n";
    std::string text = kNamedLshape;
    text.replace(text.find("-bc=3 -bcname=step\n1 2"), 18, "-bc=3 -bcname=ramp");
    std::ofstream(in2d) << text;
  }
  const fs::path out = tmp("clash.vol");
  Result r = mesher(geo.string() + " -h 0.5 -q -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(geo.string() + ":4:31: error: bc 3 gets a second name, 'right' (it is 'left' from 2:32)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = mesher(in2d.string() + " -q -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: bc 3 gets a second name"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Netgen's boundarycondition / boundaryconditionname statements reach the
// files: the box's faces next to "rest" get bc 9, the ball's interface the
// name "iface" and bc 12 (its own number, 7, replaced by the statement).
TEST(Names, BoundaryConditionStatementsReachTheFiles) {
  const fs::path geo = tmp("bcstat.geo"), vol = tmp("bcstat.vol"), msh = tmp("bcstat.msh");
  std::ofstream(geo) << "algebraic3d\n"
                        "solid box = orthobrick(0,0,0; 4,4,4);\n"
                        "solid ball = sphere(2,2,2; 1);\n"
                        "solid rest = box and not ball;\n"
                        "tlo rest -material=water; tlo ball -material=steel;\n"
                        "boundaryconditionname ball rest iface;\n"
                        "boundarycondition box rest 9;\n"
                        "boundarycondition ball ball 12;\n";
  Result r = mesher(geo.string() + " -h 1.5 --stage surface -q -o " + vol.string() + " -o " + msh.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const fs::path& p : {vol, msh}) {
    SCOPED_TRACE(p.string());
    const mg::Mesh m = mg::io::read_mesh(p.string());
    std::set<std::array<int, 3>> fds;  // (bc, domain_in, domain_out)
    for (const mg::Triangle& t : m.triangles()) {
      const mg::FaceDescriptor& d = m.face_descriptor(t.face);
      fds.insert({d.bc, d.domain_in, d.domain_out});
    }
    EXPECT_EQ(fds, (std::set<std::array<int, 3>>{{9, 1, 0}, {12, 2, 1}}));
    EXPECT_EQ(m.bc_names.at(12), "iface");
    EXPECT_EQ(m.bc_names.count(9), p == msh ? 1u : 0u);  // .msh names unnamed groups "bc9"
    EXPECT_EQ(m.domain_names, (std::map<int, std::string>{{1, "water"}, {2, "steel"}}));
  }
}
