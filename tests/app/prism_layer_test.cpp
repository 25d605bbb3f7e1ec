// Issue 20, identify closesurfaces: the gap between two parallel planes as
// a layer of prisms (surface/prism_layer.h). Each mesh is checked by the
// program before it is written and again by `mesher --check`; here: the
// prisms stand on the bottom's triangles (one per triangle and layer, each
// the translate of its base), the sides are quads, the volume is exact
// (plane faces), the split into tets keeps the volume, and meshio, Gmsh
// and Netgen read every format with the same counts and volume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "io/read_mesh.h"
#include "mesh/prism_split.h"
#include "peer_tools.h"
#include "run_mesher.h"

using namespace mesher_test;

namespace {

const std::string kLang = std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/";

double tet_vol(const mg::Mesh& m, const std::array<mg::Index, 4>& t) {
  const mg::Vec3 &a = m.point(t[0]), &b = m.point(t[1]), &c = m.point(t[2]), &d = m.point(t[3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6;
}

// Volume per domain of tets and prisms (signed: positive when oriented).
std::map<int, double> volumes(const mg::Mesh& m) {
  std::map<int, double> v;
  for (const mg::Tet& t : m.tets()) v[t.domain] += tet_vol(m, t.v);
  for (const mg::Prism& p : m.prisms())
    for (const auto& t : mg::split_prism(p.v)) v[p.domain] += tet_vol(m, t);
  return v;
}

struct Layered {
  int status = -1;
  std::string err, json;
  mg::Mesh mesh;
};

Layered run(const std::string& geo, const std::string& h, const std::string& extra, const std::string& name) {
  const fs::path vol = tmp(name + ".vol"), rep = tmp(name + ".json");
  const Result r = mesher(geo + " -h " + h + " -q -o " + vol.string() + " --report " + rep.string() + " " + extra);
  Layered out;
  out.status = r.status;
  out.err = r.err;
  if (r.status != 0) return out;
  out.json = slurp(rep);
  out.mesh = mg::io::read_mesh(vol.string());
  const Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << "mesher --check " << vol << ":\n" << c.out << c.err;
  return out;
}

long long json_int(const std::string& json, const std::string& key) {
  std::smatch s;
  if (!std::regex_search(json, s, std::regex("\"" + key + "\": ([0-9]+)"))) return -1;
  return std::stoll(s[1].str());
}

fs::path write_geo(const std::string& name, const std::string& text) {
  const fs::path p = tmp(name + ".geo");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

// The slab 0.05 thick: prisms only, one over each bottom triangle, each the
// translate of its base by (0, 0, 0.05); the four sides 0.05 tall are quads
// (one per segment of the bottom's boundary); volume 0.05 exactly.
TEST(PrismLayer, SlabIsOneLayerOfPrisms) {
  const Layered r = run(kLang + "closesurfaces.geo", "0.5", "", "slab");
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh& m = r.mesh;
  EXPECT_EQ(m.num_tets(), 0);
  ASSERT_GT(m.num_prisms(), 0);
  long long bottom = 0, boundary_segments = 0;
  for (const mg::Triangle& t : m.triangles()) {
    bool at0 = true;
    for (mg::Index v : t.v) at0 = at0 && std::abs(m.point(v)[2]) < 1e-12;
    bottom += at0;
  }
  for (const mg::Segment& s : m.segments())
    boundary_segments += std::abs(m.point(s.v[0])[2]) < 1e-12 && std::abs(m.point(s.v[1])[2]) < 1e-12;
  EXPECT_EQ(m.num_prisms(), bottom);
  EXPECT_EQ(m.num_quads(), boundary_segments);
  for (const mg::Prism& p : m.prisms())
    for (int k = 0; k < 3; ++k) {
      const mg::Vec3 &a = m.point(p.v[k]), &b = m.point(p.v[k + 3]);
      EXPECT_NEAR(b[0] - a[0], 0, 1e-14);
      EXPECT_NEAR(b[1] - a[1], 0, 1e-14);
      EXPECT_NEAR(b[2] - a[2], 0.05, 1e-14);
    }
  EXPECT_NEAR(volumes(m)[1], 0.05, 1e-12);
  EXPECT_EQ(json_int(r.json, "prisms"), m.num_prisms());
  EXPECT_NE(r.json.find("\"prism_quality\": {\"min_dihedral\": "), std::string::npos) << r.json;
}

// -reflevels=N: 2^N layers (Netgen's z-refinement bisects N times): four
// times the prisms and quads of one layer, each 0.0125 tall, same volume.
TEST(PrismLayer, ReflevelsMakeLayers) {
  const Layered one = run(kLang + "closesurfaces.geo", "0.5", "", "slab1");
  ASSERT_EQ(one.status, 0) << one.err;
  std::ifstream in(kLang + "closesurfaces.geo");
  std::stringstream text;
  text << in.rdbuf();
  const std::string geo = std::regex_replace(text.str(), std::regex("bottom top;"), "bottom top -reflevels=2;");
  const Layered four = run(write_geo("slab4", geo).string(), "0.5", "", "slab4");
  ASSERT_EQ(four.status, 0) << four.err;
  EXPECT_EQ(four.mesh.num_prisms(), 4 * one.mesh.num_prisms());
  EXPECT_EQ(four.mesh.num_quads(), 4 * one.mesh.num_quads());
  for (const mg::Prism& p : four.mesh.prisms())
    EXPECT_NEAR(four.mesh.point(p.v[3])[2] - four.mesh.point(p.v[0])[2], 0.0125, 1e-14);
  EXPECT_NEAR(volumes(four.mesh)[1], 0.05, 1e-12);
}

// --prisms split: three tets per prism, no quads, the same volume; --order
// 2 splits too (no second-order prisms).
TEST(PrismLayer, SplitGivesTets) {
  const Layered keep = run(kLang + "closesurfaces.geo", "0.5", "", "keep");
  const Layered split = run(kLang + "closesurfaces.geo", "0.5", "--prisms split", "split");
  ASSERT_EQ(keep.status, 0) << keep.err;
  ASSERT_EQ(split.status, 0) << split.err;
  EXPECT_EQ(split.mesh.num_prisms(), 0);
  EXPECT_EQ(split.mesh.num_quads(), 0);
  EXPECT_EQ(split.mesh.num_tets(), 3 * keep.mesh.num_prisms());
  EXPECT_NEAR(volumes(split.mesh)[1], 0.05, 1e-12);
  EXPECT_NE(split.json.find("\"prisms_split\": \"--prisms split\""), std::string::npos) << split.json;
  const Layered p2 = run(kLang + "closesurfaces.geo", "0.5", "--order 2", "order2");
  ASSERT_EQ(p2.status, 0) << p2.err;
  EXPECT_EQ(p2.mesh.num_prisms(), 0);
  EXPECT_EQ(p2.mesh.num_tets(), 3 * keep.mesh.num_prisms());
}

// A plate inside a box meets the box's tets through its sides: the layer
// is split, and the box's tets meet the split prisms face to face (the
// program's check and --check: conforming, boundary = surface). Volumes
// per domain exact.
TEST(PrismLayer, LayerMeetingTetsIsSplit) {
  const Layered r = run(kLang + "closesurfaces_interface.geo", "0.25", "", "plate");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.mesh.num_prisms(), 0);
  EXPECT_EQ(r.mesh.num_quads(), 0);
  const auto v = volumes(r.mesh);
  EXPECT_NEAR(v.at(1), 0.5 * 0.5 * 0.05, 1e-12);
  EXPECT_NEAR(v.at(2), 1 - 0.5 * 0.5 * 0.05, 1e-9);
  EXPECT_NE(r.json.find("\"prisms_split\": \"a side face of the prism layer in domain 1 is an interface"),
            std::string::npos)
      << r.json;
  // Every tet of the plate lies between the planes.
  for (const mg::Tet& t : r.mesh.tets())
    if (t.domain == 1)
      for (mg::Index p : t.v) EXPECT_TRUE(std::abs(r.mesh.point(p)[2] - 0.4) < 1e-12 || std::abs(r.mesh.point(p)[2] - 0.45) < 1e-12);
}

// A disc of 4 layers (-reflevels=2, -tlo=disc) across a rod of tets: the
// side is a cylinder along the gap (quads on the circle's segments), the
// top and bottom are interfaces with tets: prisms kept. (Netgen 6.2 stops
// on this file: "surface mesh not consistent".)
TEST(PrismLayer, DiscInRodKeepsPrisms) {
  const Layered r = run(kLang + "closesurfaces_layers.geo", "0.25", "", "disc");
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh& m = r.mesh;
  ASSERT_GT(m.num_prisms(), 0);
  EXPECT_GT(m.num_tets(), 0);
  EXPECT_EQ(m.num_prisms() % 4, 0);
  for (const mg::Prism& p : m.prisms()) EXPECT_EQ(p.domain, 1);
  for (const mg::Tet& t : m.tets()) EXPECT_EQ(t.domain, 2);
  // The disc's volume: its polygon's area (the bottom triangles') x 0.1.
  double area = 0;
  for (const mg::Prism& p : m.prisms()) {
    if (std::abs(m.point(p.v[0])[2] - 0.45) > 1e-12) continue;
    const mg::Vec3 &a = m.point(p.v[0]), &b = m.point(p.v[1]), &c = m.point(p.v[2]);
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  const auto v = volumes(m);
  EXPECT_NEAR(v.at(1), 0.1 * area, 1e-12);
  EXPECT_GT(v.at(1), 0.97 * M_PI * 0.25 * 0.1);
  EXPECT_LT(v.at(1), M_PI * 0.25 * 0.1);
}

// The flags' errors name the place.
TEST(PrismLayer, FlagErrors) {
  const std::string head =
      "algebraic3d\nsolid bottom = plane (0, 0, 0; 0, 0, -1);\nsolid top = plane (0, 0, 0.05; 0, 0, 1);\n"
      "solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;\ntlo slab;\n";
  const Result dir = mesher(write_geo("dir", head + "identify closesurfaces bottom top -direction=[1,0,1];\n").string() +
                            " -h 0.5 -q -o " + tmp("dir.vol").string());
  EXPECT_EQ(dir.status, 2);  // an input error
  EXPECT_NE(dir.err.find("dir.geo:6:"), std::string::npos) << dir.err;
  EXPECT_NE(dir.err.find("-direction must be along the planes' normal"), std::string::npos) << dir.err;
  const Result tlo = mesher(write_geo("tlo", head + "identify closesurfaces bottom top -tlo=nothing;\n").string() +
                            " -h 0.5 -q -o " + tmp("tlo.vol").string());
  EXPECT_EQ(tlo.status, 2);
  EXPECT_NE(tlo.err.find("-tlo='nothing' is not a tlo"), std::string::npos) << tlo.err;
  // -direction along the normal is Netgen's default: accepted.
  const Result ok = mesher(write_geo("dirok", head + "identify closesurfaces bottom top -direction=[0,0,1];\n").string() +
                           " -h 0.5 -q -o " + tmp("dirok.vol").string());
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// A tlo between the planes whose side is a sphere's band (its two circles
// translates of each other, the band bulging out): no prism layer, an
// error naming the face.
TEST(PrismLayer, SideNotAlongTheGapIsAnError) {
  const fs::path geo = write_geo("band",
                                 "algebraic3d\nsolid bottom = plane (0, 0, -0.05; 0, 0, -1);\n"
                                 "solid top = plane (0, 0, 0.05; 0, 0, 1);\n"
                                 "solid band = sphere (0, 0, 0; 1) and bottom and top;\n"
                                 "tlo band;\nidentify closesurfaces bottom top;\n");
  const Result r = mesher(geo.string() + " -h 0.3 -q -o " + tmp("band.vol").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("identify closesurfaces bottom top: tlo 'band' lies between the planes, but its face on "
                       "surface"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("does not span the gap"), std::string::npos) << r.err;
}

// -tlo= naming the other tlo: no prisms (as Netgen: tets in the slab).
TEST(PrismLayer, TloFlagSelectsTheLayer) {
  const std::string geo =
      "algebraic3d\nsolid bottom = plane (0, 0, 0.4; 0, 0, -1);\nsolid top = plane (0, 0, 0.45; 0, 0, 1);\n"
      "solid slab = orthobrick (0, 0, -1; 1, 1, 1) and bottom and top;\n"
      "solid box = orthobrick (0, 0, 0; 1, 1, 1) and not slab;\ntlo slab;\ntlo box;\n";
  const Layered slab = run(write_geo("tlo_slab", geo + "identify closesurfaces bottom top -tlo=slab;\n").string(), "0.5",
                       "", "tlo_slab");
  ASSERT_EQ(slab.status, 0) << slab.err;
  EXPECT_GT(slab.mesh.num_prisms(), 0);
  EXPECT_GT(slab.mesh.num_quads(), 0);  // the slab's sides are on the box's outside
  const auto v = volumes(slab.mesh);
  EXPECT_NEAR(v.at(1), 0.05, 1e-12);
  EXPECT_NEAR(v.at(2), 0.95, 1e-9);
  const Layered box = run(write_geo("tlo_box", geo + "identify closesurfaces bottom top -tlo=box;\n").string(), "0.5", "",
                      "tlo_box");
  ASSERT_EQ(box.status, 0) << box.err;
  EXPECT_EQ(box.mesh.num_prisms(), 0);
  EXPECT_NEAR(volumes(box.mesh).at(1), 0.05, 1e-12);
}

// Every format with prisms and quads, read by meshio, Gmsh and Netgen: the
// counts of prisms (wedges) and quads and the prisms' volume as ours; Gmsh's
// Jacobians of the prisms all positive (our order is Gmsh's).
TEST(PrismLayer, FormatsReadByPeers) {
  const std::string geo = kLang + "closesurfaces_layers.geo";
  const Layered r = run(geo, "0.25", "", "fmt");
  ASSERT_EQ(r.status, 0) << r.err;
  const long long np = r.mesh.num_prisms(), nq = r.mesh.num_quads(), nt = r.mesh.num_tets();
  const double vp = volumes(r.mesh).at(1);
  std::vector<std::string> files;
  for (const std::string f : {"fmt41.msh", "fmt22.msh", "fmt.vtu", "fmt.mesh", "fmt.vol"}) {
    const std::string ver = f == "fmt22.msh" ? " --msh-version 2.2" : "";
    files.push_back(tmp(f).string());
    ASSERT_EQ(mesher(geo + " -h 0.25 -q -o " + files.back() + ver).status, 0) << f;
  }
  // Our own reader: .vol (run), both .msh versions and .mesh, prisms and
  // quads with their domains (the check passes: boundary = surface).
  for (const std::string f : {"fmt41.msh", "fmt22.msh", "fmt.mesh"}) {
    const mg::Mesh back = mg::io::read_mesh(tmp(f).string());
    EXPECT_EQ(back.num_prisms(), np) << f;
    EXPECT_EQ(back.num_quads(), nq) << f;
    EXPECT_EQ(back.num_tets(), nt) << f;
    EXPECT_NEAR(volumes(back).at(1), vp, 1e-12) << f;
    const Result c = mesher("--check " + tmp(f).string());
    EXPECT_EQ(c.status, 0) << f << ": " << c.out << c.err;
  }
  std::string why;
  if (peer::available(peer::Tool::Meshio, why)) {
    std::string cmd =
        "/usr/bin/python3 -c 'import sys, meshio, numpy as np\n"
        "for f in sys.argv[1:]:\n"
        "  m = meshio.read(f); P = np.asarray(m.points, float); n = {}; v = 0.0\n"
        "  for c in m.cells:\n"
        "    n[c.type] = n.get(c.type, 0) + len(c.data)\n"
        "    if c.type == \"wedge\":\n"
        "      for t in ((0, 1, 2, 5), (0, 1, 5, 4), (0, 4, 5, 3)):\n"
        "        a, b, cc, d = (P[c.data[:, i]] for i in t)\n"
        "        v += np.abs(np.einsum(\"ij,ij->i\", np.cross(b - a, cc - a), d - a)).sum() / 6\n"
        "  print(\"MESHIO\", n.get(\"wedge\", 0), n.get(\"quad\", 0), n.get(\"tetra\", 0), repr(v))' ";
    for (const std::string& f : files) cmd += f + " ";
    const std::string out = peer::run_command(cmd + "2>&1");
    std::istringstream lines(out);
    std::string line;
    int seen = 0;
    while (std::getline(lines, line)) {
      std::smatch s;
      if (!std::regex_match(line, s, std::regex("MESHIO ([0-9]+) ([0-9]+) ([0-9]+) (.*)"))) continue;
      ++seen;
      EXPECT_EQ(std::stoll(s[1].str()), np) << line;
      EXPECT_EQ(std::stoll(s[2].str()), nq) << line;
      EXPECT_EQ(std::stoll(s[3].str()), nt) << line;
      EXPECT_NEAR(std::stod(s[4].str()), vp, 1e-12) << line;
    }
    EXPECT_EQ(seen, 5) << out;
  }
  if (std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") == 0) {
    for (const std::string f : {"fmt41.msh", "fmt22.msh"}) {
      const std::string out = peer::run_command(
          "/usr/bin/python3 -c 'import gmsh\n"
          "gmsh.initialize(); gmsh.option.setNumber(\"General.Terminal\", 0); gmsh.open(\"" + tmp(f).string() + "\")\n"
          "n = {}\n"
          "for t in (3, 4, 6):\n"
          "  e, _ = gmsh.model.mesh.getElementsByType(t); n[t] = len(e)\n"
          "j, d, _ = gmsh.model.mesh.getJacobians(6, [1/3, 1/3, 0])\n"
          "print(\"GMSH\", n[6], n[3], n[4], sum(1 for x in d if x > 0))\n"
          "gmsh.finalize()' 2>&1");
      std::smatch s;
      ASSERT_TRUE(std::regex_search(out, s, std::regex("GMSH ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)"))) << f << out;
      EXPECT_EQ(std::stoll(s[1].str()), np) << f;
      EXPECT_EQ(std::stoll(s[2].str()), nq) << f;
      EXPECT_EQ(std::stoll(s[3].str()), nt) << f;
      EXPECT_EQ(std::stoll(s[4].str()), np) << f << ": prisms with a positive Jacobian";
    }
  }
  if (peer::available(peer::Tool::Netgen, why)) {
    // Netgen's prisms are oriented the other way (as its tets): volume from
    // (p1 p3 p2 | p4 p6 p5) in our order.
    const std::string out = peer::run_command(
        "/usr/bin/python3 -c 'from netgen.meshing import Mesh\n"
        "m = Mesh(); m.Load(\"" + tmp("fmt.vol").string() + "\")\n"
        "P = [p.p for p in m.Points()]\n"
        "def det(a, b, c, d):\n"
        "  u = [b[i] - a[i] for i in range(3)]; v = [c[i] - a[i] for i in range(3)]; w = [d[i] - a[i] for i in range(3)]\n"
        "  return (u[0]*(v[1]*w[2]-v[2]*w[1]) - u[1]*(v[0]*w[2]-v[2]*w[0]) + u[2]*(v[0]*w[1]-v[1]*w[0])) / 6\n"
        "np_ = nt = nq = 0; vol = 0.0\n"
        "for e in m.Elements3D():\n"
        "  q = [P[v.nr - 1] for v in e.vertices]\n"
        "  if len(q) == 6:\n"
        "    np_ += 1; r = [q[0], q[2], q[1], q[3], q[5], q[4]]\n"
        "    vol += det(r[0], r[1], r[2], r[5]) + det(r[0], r[1], r[5], r[4]) + det(r[0], r[4], r[5], r[3])\n"
        "  elif len(q) == 4: nt += 1\n"
        "for e in m.Elements2D(): nq += len(e.vertices) == 4\n"
        "print(\"NETGEN\", np_, nq, nt, repr(vol))' 2>&1");
    std::smatch s;
    ASSERT_TRUE(std::regex_search(out, s, std::regex("NETGEN ([0-9]+) ([0-9]+) ([0-9]+) ([-0-9.e+]+)"))) << out;
    EXPECT_EQ(std::stoll(s[1].str()), np);
    EXPECT_EQ(std::stoll(s[2].str()), nq);
    EXPECT_EQ(std::stoll(s[3].str()), nt);
    EXPECT_NEAR(std::stod(s[4].str()), vp, 1e-12);
  }
}

// Two slabs side by side between the same planes: the wall between them is
// one strip of quads, shared by the prisms of both (kept, not split).
TEST(PrismLayer, TwoLayersShareAWall) {
  const fs::path geo = write_geo("two_slabs",
                                 "algebraic3d\nsolid bottom = plane (0, 0, 0; 0, 0, -1);\n"
                                 "solid top = plane (0, 0, 0.05; 0, 0, 1);\n"
                                 "solid a = orthobrick (0, 0, -1; 0.5, 1, 1) and bottom and top;\n"
                                 "solid b = orthobrick (0.5, 0, -1; 1, 1, 1) and bottom and top;\n"
                                 "tlo a;\ntlo b;\nidentify closesurfaces bottom top;\n");
  const Layered r = run(geo.string(), "0.3", "", "two_slabs");
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh& m = r.mesh;
  EXPECT_EQ(m.num_tets(), 0);
  long long inner = 0;
  for (const mg::Quad& q : m.quads()) {
    bool mid = true;
    for (mg::Index v : q.v) mid = mid && std::abs(m.point(v)[0] - 0.5) < 1e-12;
    inner += mid;
  }
  EXPECT_GT(inner, 0);
  // Once each: as many as the segments of the edge x = 0.5 on the bottom.
  long long segs = 0;
  for (const mg::Segment& s : m.segments())
    segs += std::abs(m.point(s.v[0])[0] - 0.5) < 1e-12 && std::abs(m.point(s.v[1])[0] - 0.5) < 1e-12 &&
            std::abs(m.point(s.v[0])[2]) < 1e-12 && std::abs(m.point(s.v[1])[2]) < 1e-12;
  EXPECT_EQ(inner, segs);
  const auto v = volumes(m);
  EXPECT_NEAR(v.at(1), 0.025, 1e-12);
  EXPECT_NEAR(v.at(2), 0.025, 1e-12);
}

// A slab periodic in x with its gap a prism layer: the walls x = 0 and
// x = 1 are quads, and every point of x = 0 is identified with its
// translate by (1, 0, 0) (identification 1, periodic).
TEST(PrismLayer, PeriodicWallsArePaired) {
  const fs::path geo = write_geo("periodic_layer",
                                 "algebraic3d\nsolid bottom = plane (0, 0, 0; 0, 0, -1);\n"
                                 "solid top = plane (0, 0, 0.05; 0, 0, 1);\n"
                                 "solid left = plane (0, 0, 0; -1, 0, 0);\nsolid right = plane (1, 0, 0; 1, 0, 0);\n"
                                 "solid slab = orthobrick (-1, 0, -1; 2, 1, 1) and bottom and top and left and right;\n"
                                 "tlo slab;\nidentify periodic left right;\nidentify closesurfaces bottom top;\n");
  const Layered r = run(geo.string(), "0.3", "", "periodic_layer");
  ASSERT_EQ(r.status, 0) << r.err;
  const mg::Mesh& m = r.mesh;
  ASSERT_GT(m.num_prisms(), 0);
  std::set<mg::Index> at0;
  for (mg::Index i = 0; i < m.num_points(); ++i)
    if (std::abs(m.point(i)[0]) < 1e-12) at0.insert(i);
  std::set<mg::Index> paired;
  for (const mg::Mesh::Identification& id : m.identifications) {
    if (id.number != 1) continue;
    paired.insert(id.a);
    EXPECT_NEAR(m.point(id.b)[0] - m.point(id.a)[0], 1, 1e-12);
    EXPECT_NEAR(m.point(id.b)[1] - m.point(id.a)[1], 0, 1e-12);
    EXPECT_NEAR(m.point(id.b)[2] - m.point(id.a)[2], 0, 1e-12);
  }
  EXPECT_EQ(paired, at0);
  EXPECT_EQ(m.identification_types, (std::vector<int>{2, 3}));
}
