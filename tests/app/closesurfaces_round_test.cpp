// Issue 20, identify closesurfaces between two coaxial cylinders (a tube's
// wall) and two concentric spheres (a spherical shell): a layer of prisms,
// one over each triangle of S1, its top the radial image of its base on S2
// (csg::Identification::image). Each mesh is checked by the program before
// it is written and again by `mesher --check`. Here: the two surface
// meshes match point for point under the radial map, the prisms are
// positive, -reflevels=1 doubles them with the middle points on the radial
// lines at the middle radius, and the volume is the exact annulus or shell
// volume within a bound from the triangles' edge lengths and the radius:
//
//   a point q of a triangle with corners on a circle or sphere of radius R
//   (q = sum w_i v_i) has R^2 - |q|^2 = sum_{i<j} w_i w_j |v_i - v_j|^2 <=
//   L^2 / 3 (L the longest edge; for a cylinder the distances across the
//   axis), so the radial gap R - |q| <= g = L^2 / (3 (R + sqrt(R^2 -
//   L^2 / 3))). The solid the triangles bound misses at most R g per unit
//   of angle and length (a cylinder, 2 pi R H g in all) or R^2 g per unit
//   of solid angle (a sphere, 4 pi R^2 g), and never exceeds the exact one.
//   S2's triangles are S1's scaled by l = r2 / r1 (across the axis for a
//   cylinder), so the layer misses (l^2 - 1) or (l^3 - 1) times that.
//
// And every format (.vol, .msh 4.1 and 2.2, .vtu, .mesh) is read back by
// our readers, meshio, Gmsh and Netgen with the same prisms and volume,
// for these and for the cones', tori's and ellipsoids' layers
// (closesurfaces_offset_test.cpp).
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
#include "prism_layer_checks.h"
#include "run_mesher.h"

using namespace mesher_test;

namespace {

using namespace layer_checks;

// The layer's geometry: z axis through the origin (cylinder) or the origin
// (sphere), radii r1 < r2.
struct Round {
  bool cylinder = true;
  double r1 = 1, r2 = 1.05;
  double radius(const P3& p) const { return cylinder ? std::hypot(p[0], p[1]) : std::hypot(p[0], p[1], p[2]); }
  // The radial image of p at radius r.
  P3 at(const P3& p, double r) const {
    const double s = r / radius(p);
    return cylinder ? P3{p[0] * s, p[1] * s, p[2]} : P3{p[0] * s, p[1] * s, p[2] * s};
  }
};

struct Facts {
  long long inner = 0, outer = 0, rim = 0;  // triangles on S1 and S2; segments on S1's edges
  double longest = 0;                       // longest edge of S1's triangles (across the axis for a cylinder)
  double volume = 0;                        // the prisms' (their split), all positive
  double wedge = 0;                         // the same as linear wedges
};

// Everything the layer must be: one prism per S1 triangle and layer, each
// column on a radial line at radii r1 + k (r2 - r1) / n, S2's triangles the
// images of S1's, positive prisms, the walls' quads one per rim segment and
// layer.
Facts expect_layer(const mg::Mesh& m, const Round& R, int layers) {
  Facts f;
  const double tol = 1e-12;
  EXPECT_EQ(m.num_tets(), 0);
  std::vector<char> on1(size_t(m.num_points()), 0), on2(size_t(m.num_points()), 0);
  for (mg::Index i = 0; i < m.num_points(); ++i) {
    on1[size_t(i)] = std::abs(R.radius(pt(m, i)) - R.r1) < tol;
    on2[size_t(i)] = std::abs(R.radius(pt(m, i)) - R.r2) < tol;
  }
  std::vector<std::array<mg::Index, 3>> inner;
  std::set<std::array<mg::Index, 3>> outer;
  for (const mg::Triangle& t : m.triangles()) {
    const bool a = on1[size_t(t.v[0])] && on1[size_t(t.v[1])] && on1[size_t(t.v[2])];
    const bool b = on2[size_t(t.v[0])] && on2[size_t(t.v[1])] && on2[size_t(t.v[2])];
    EXPECT_TRUE(a || b) << "a triangle neither on S1 nor on S2";
    if (a) inner.push_back(t.v);
    std::array<mg::Index, 3> s = t.v;
    std::sort(s.begin(), s.end());
    if (b) {
      EXPECT_TRUE(outer.insert(s).second) << "a triangle on S2 twice";
    }
    for (int k = 0; k < 3 && a; ++k) {
      P3 u = pt(m, t.v[size_t(k)]), w = pt(m, t.v[size_t((k + 1) % 3)]);
      if (R.cylinder) u[2] = w[2] = 0;
      f.longest = std::max(f.longest, dist(u, w));
    }
  }
  f.inner = static_cast<long long>(inner.size());
  f.outer = static_cast<long long>(outer.size());
  for (const mg::Segment& s : m.segments()) f.rim += on1[size_t(s.v[0])] && on1[size_t(s.v[1])];
  EXPECT_GT(f.inner, 0);
  EXPECT_EQ(f.outer, f.inner);
  EXPECT_EQ(m.num_prisms(), layers * f.inner);
  // up[p]: the point over p one layer out, on p's radial line.
  std::map<mg::Index, mg::Index> up;
  for (const mg::Prism& p : m.prisms()) {
    for (int k = 0; k < 3; ++k) {
      const mg::Index a = p.v[size_t(k)], b = p.v[size_t(k + 3)];
      const P3 pa = pt(m, a), pb = pt(m, b);
      const P3 ray = R.at(pa, R.radius(pb));
      EXPECT_LT(dist(ray, pb), tol) << "a prism's edge off the radial line";
      auto [it, fresh] = up.emplace(a, b);
      EXPECT_EQ(it->second, b) << "two points over one";
    }
    // Positive: det[b-a, c-a, d-a] > 0, and its three tets (the split the
    // checker and --prisms split use), and as a linear wedge.
    const P3 a = pt(m, p.v[0]);
    EXPECT_GT(det3(sub(pt(m, p.v[1]), a), sub(pt(m, p.v[2]), a), sub(pt(m, p.v[3]), a)), 0);
    for (const auto& t : mg::split_prism(p.v)) {
      const double v = tet_volume(m, t);
      EXPECT_GT(v, 0);
      f.volume += v;
    }
    const double w = wedge_volume(m, p);
    EXPECT_GT(w, 0);
    f.wedge += w;
  }
  // The columns: n steps from each S1 point to its image on S2, at the
  // radii in between; S2's triangles are exactly the images of S1's.
  std::map<mg::Index, mg::Index> image;
  for (const auto& t : inner)
    for (const mg::Index v : t) {
      mg::Index c = v;
      for (int k = 1; k <= layers; ++k) {
        auto it = up.find(c);
        if (it == up.end()) {
          ADD_FAILURE() << "no prism over a point of S1";
          break;
        }
        c = it->second;
        EXPECT_NEAR(R.radius(pt(m, c)), R.r1 + k * (R.r2 - R.r1) / layers, tol);
      }
      EXPECT_TRUE(on2[size_t(c)]);
      EXPECT_LT(dist(pt(m, c), R.at(pt(m, v), R.r2)), tol);
      image[v] = c;
    }
  std::set<std::array<mg::Index, 3>> mapped;
  for (const auto& t : inner) {
    std::array<mg::Index, 3> s{image[t[0]], image[t[1]], image[t[2]]};
    std::sort(s.begin(), s.end());
    mapped.insert(s);
  }
  EXPECT_EQ(mapped, outer) << "S2's surface mesh is not the radial image of S1's";
  std::set<mg::Index> s1_points, images;
  for (const auto& [v, c] : image) {
    s1_points.insert(v);
    images.insert(c);
  }
  long long s2_points = 0;
  for (mg::Index i = 0; i < m.num_points(); ++i) s2_points += on2[size_t(i)];
  EXPECT_EQ(images.size(), s1_points.size()) << "two points of S1 on one image";
  EXPECT_EQ(static_cast<long long>(images.size()), s2_points) << "a point of S2 that is no image";
  // The walls: one quad per rim segment and layer, its corners on the
  // radial lines of the segment's two points.
  EXPECT_EQ(m.num_quads(), layers * f.rim);
  // The same region, whichever way the prisms' warped sides are split.
  EXPECT_NEAR(f.wedge, f.volume, 1e-12 * f.volume);
  return f;
}

// 0 <= exact - volume <= (l^k - 1) * measure * g (the header's bound); the
// longest edge L is at most 1.5 h, so the bound is at most the one of 1.5 h.
void expect_volume(const Facts& f, const Round& R, double exact, double measure, double h) {
  const double L = f.longest, r = R.r1;
  EXPECT_LE(L, 1.5 * h);
  const double g = L * L / (3 * (r + std::sqrt(r * r - L * L / 3)));
  const double l = R.r2 / R.r1;
  const double bound = (R.cylinder ? l * l - 1 : l * l * l - 1) * measure * g;
  EXPECT_GT(exact - f.volume, 0) << "the layer exceeds the exact volume";
  EXPECT_LE(exact - f.volume, bound) << "volume " << f.volume << " against " << exact << ", L " << L;
  std::printf("[ volume ] %.8f of %.8f (%.3f %%), bound %.3f %%, longest edge %.4f\n", f.volume, exact,
              100 * (f.volume - exact) / exact, 100 * bound / exact, L);
}

const double kPi = 3.14159265358979323846;

}  // namespace

// The tube: radii 1 and 1.05, length 1; prisms only, the two end annuli
// quad strips, volume pi (1.05^2 - 1) within the bound.
TEST(CloseSurfacesRound, TubeIsOneLayerOfPrisms) {
  const Meshed r = run(kLang + "closesurfaces_tube.geo", "0.3", "", "tube");
  ASSERT_EQ(r.status, 0) << r.err;
  const Round R{true, 1, 1.05};
  const Facts f = expect_layer(r.mesh, R, 1);
  EXPECT_GT(f.rim, 0);
  // Every quad on an end plane.
  for (const mg::Quad& q : r.mesh.quads()) {
    const double z = r.mesh.point(q.v[0])[2];
    EXPECT_TRUE(std::abs(z) < 1e-12 || std::abs(z - 1) < 1e-12);
    for (const mg::Index v : q.v) EXPECT_NEAR(r.mesh.point(v)[2], z, 1e-12);
  }
  expect_volume(f, R, kPi * (1.05 * 1.05 - 1), 2 * kPi * 1 * 1, 0.3);
}

// -reflevels=1: twice the prisms and quads, the middle points at radius
// 1.025 (checked by expect_layer), the same surface meshes, the same volume.
TEST(CloseSurfacesRound, TubeReflevelsDoubleThePrisms) {
  const Meshed one = run(kLang + "closesurfaces_tube.geo", "0.3", "", "tube0");
  const Meshed two = run(with_reflevels("closesurfaces_tube", 1).string(), "0.3", "", "tube1");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const Round R{true, 1, 1.05};
  const Facts a = expect_layer(one.mesh, R, 1), b = expect_layer(two.mesh, R, 2);
  EXPECT_EQ(b.inner, a.inner);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * one.mesh.num_prisms());
  EXPECT_EQ(two.mesh.num_quads(), 2 * one.mesh.num_quads());
  EXPECT_NEAR(b.volume, a.volume, 1e-12);
}

// The whole shell: no edges, no walls; volume 4/3 pi (1.05^3 - 1) within
// the bound. (Netgen 6.2 stops with a segmentation fault on this file.)
TEST(CloseSurfacesRound, ShellIsOneLayerOfPrisms) {
  const Meshed r = run(kLang + "closesurfaces_shell.geo", "0.3", "", "shell");
  ASSERT_EQ(r.status, 0) << r.err;
  const Round R{false, 1, 1.05};
  const Facts f = expect_layer(r.mesh, R, 1);
  EXPECT_EQ(f.rim, 0);
  EXPECT_EQ(r.mesh.num_quads(), 0);
  expect_volume(f, R, 4 * kPi / 3 * (1.05 * 1.05 * 1.05 - 1), 4 * kPi, 0.3);
  const Meshed two = run(with_reflevels("closesurfaces_shell", 1).string(), "0.3", "", "shell1");
  ASSERT_EQ(two.status, 0) << two.err;
  const Facts b = expect_layer(two.mesh, R, 2);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * r.mesh.num_prisms());
  EXPECT_NEAR(b.volume, f.volume, 1e-12);
}

// Half a shell cut through the centre, the example's -reflevels=1 against
// none: the flat annulus at z = 0 is a quad strip (one quad per segment of
// the inner circle and layer, all at z = 0).
TEST(CloseSurfacesRound, DomeReflevelsDoubleThePrisms) {
  const Meshed two = run(kLang + "closesurfaces_dome.geo", "0.3", "", "dome1");
  const Meshed one = run(with_reflevels("closesurfaces_dome", 0).string(), "0.3", "", "dome0");
  ASSERT_EQ(two.status, 0) << two.err;
  ASSERT_EQ(one.status, 0) << one.err;
  const Round R{false, 1, 1.05};
  const Facts a = expect_layer(one.mesh, R, 1), b = expect_layer(two.mesh, R, 2);
  EXPECT_GT(a.rim, 0);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * one.mesh.num_prisms());
  EXPECT_EQ(two.mesh.num_quads(), 2 * one.mesh.num_quads());
  for (const mg::Quad& q : two.mesh.quads())
    for (const mg::Index v : q.v) EXPECT_NEAR(two.mesh.point(v)[2], 0, 1e-12);
  EXPECT_NEAR(b.volume, a.volume, 1e-12);
  expect_volume(a, R, 2 * kPi / 3 * (1.05 * 1.05 * 1.05 - 1), 2 * kPi, 0.3);
}

// S1 the outer surface: the prisms stand on the outer cylinder's triangles
// and reach inwards, positive all the same.
TEST(CloseSurfacesRound, OuterSurfaceFirst) {
  std::ifstream in(kLang + "closesurfaces_tube.geo");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text =
      std::regex_replace(ss.str(), std::regex("closesurfaces inner outer"), "closesurfaces outer inner");
  const Meshed r = run(write_geo("tube_out", text).string(), "0.3", "", "tube_out");
  ASSERT_EQ(r.status, 0) << r.err;
  const Facts f = expect_layer(r.mesh, Round{true, 1.05, 1}, 1);
  EXPECT_GT(f.volume, 0.99 * kPi * (1.05 * 1.05 - 1));
}

// Walls that do not hold the radial lines (a tube cut by a slanted plane)
// are refused, naming the statement's place.
TEST(CloseSurfacesRound, SlantedWallIsAnError) {
  const fs::path geo = write_geo("slanted",
                                 "algebraic3d\nsolid inner = cylinder (0, 0, 0; 0, 0, 1; 1);\n"
                                 "solid outer = cylinder (0, 0, 0; 0, 0, 1; 1.05);\n"
                                 "solid wall = outer and not inner and plane (0, 0, 0; 0, 0, -1) and "
                                 "plane (0, 0, 1; 0.2, 0, 1);\n"
                                 "identify closesurfaces inner outer;\ntlo wall;\n");
  const Result r = mesher(geo.string() + " -h 0.3 -q -o " + tmp("slanted.vol").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("slanted.geo:5:10: identify closesurfaces inner outer: "), std::string::npos) << r.err;
}

// Every format with the prisms: our readers give back the same prisms,
// quads and volume (and --check passes); meshio, Gmsh and Netgen read the
// same counts and the same volume as linear wedges, Gmsh's Jacobians all
// positive.
TEST(CloseSurfacesRound, FormatsReadBack) {
  for (const std::string example : {"closesurfaces_tube", "closesurfaces_dome", "closesurfaces_shell",
                                    "closesurfaces_cone", "closesurfaces_torus", "closesurfaces_ellipsoid"}) {
    const std::string geo = kLang + example + ".geo";
    const Meshed r = run(geo, "0.3", "", example);
    ASSERT_EQ(r.status, 0) << r.err;
    const long long np = r.mesh.num_prisms(), nq = r.mesh.num_quads();
    double vw = 0;
    for (const mg::Prism& p : r.mesh.prisms()) vw += wedge_volume(r.mesh, p);
    std::vector<std::string> files;
    for (const std::string ext : {"41.msh", "22.msh", ".vtu", ".mesh", ".vol"}) {
      const std::string ver = ext == "22.msh" ? " --msh-version 2.2" : "";
      files.push_back(tmp(example + ext).string());
      ASSERT_EQ(mesher(geo + " -h 0.3 -q -o " + files.back() + ver).status, 0) << ext;
    }
    for (const std::string ext : {"41.msh", "22.msh", ".mesh", ".vol"}) {
      const std::string f = tmp(example + ext).string();
      const mg::Mesh back = mg::io::read_mesh(f);
      EXPECT_EQ(back.num_prisms(), np) << f;
      EXPECT_EQ(back.num_quads(), nq) << f;
      EXPECT_EQ(back.num_tets(), 0) << f;
      double v = 0;
      for (const mg::Prism& p : back.prisms()) v += wedge_volume(back, p);
      EXPECT_NEAR(v, vw, 1e-12) << f;
      const Result c = mesher("--check " + f);
      EXPECT_EQ(c.status, 0) << f << ": " << c.out << c.err;
    }
    // The linear wedge's volume in Python, any vertex order up to
    // orientation (abs).
    const std::string wedge_py =
        "def wedge(p):\n"
        "  v = 0.0\n"
        "  for z in (0.5 - 0.5 / 3 ** 0.5, 0.5 + 0.5 / 3 ** 0.5):\n"
        "    a = [(1 - z) * (p[1][k] - p[0][k]) + z * (p[4][k] - p[3][k]) for k in range(3)]\n"
        "    b = [(1 - z) * (p[2][k] - p[0][k]) + z * (p[5][k] - p[3][k]) for k in range(3)]\n"
        "    c = [sum(p[i + 3][k] - p[i][k] for i in range(3)) / 3 for k in range(3)]\n"
        "    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + "
        "a[2] * (b[0] * c[1] - b[1] * c[0])) / 4\n"
        "  return abs(v)\n";
    std::string why;
    if (peer::available(peer::Tool::Meshio, why)) {
      std::string cmd = "/usr/bin/python3 -c 'import sys, meshio\n" + wedge_py +
                        "for f in sys.argv[1:]:\n"
                        "  m = meshio.read(f); P = m.points.tolist(); n = {}; v = 0.0\n"
                        "  for c in m.cells:\n"
                        "    n[c.type] = n.get(c.type, 0) + len(c.data)\n"
                        "    if c.type == \"wedge\":\n"
                        "      for w in c.data.tolist(): v += wedge([P[i] for i in w])\n"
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
        EXPECT_EQ(std::stoll(s[3].str()), 0) << line;
        EXPECT_NEAR(std::stod(s[4].str()), vw, 1e-12) << line;
      }
      EXPECT_EQ(seen, 5) << out;
    }
    if (std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") == 0) {
      for (const std::string ext : {"41.msh", "22.msh"}) {
        const std::string out = peer::run_command(
            "/usr/bin/python3 -c 'import gmsh\n"
            "gmsh.initialize(); gmsh.option.setNumber(\"General.Terminal\", 0); gmsh.open(\"" +
            tmp(example + ext).string() +
            "\")\n"
            "e, _ = gmsh.model.mesh.getElementsByType(6); q, _ = gmsh.model.mesh.getElementsByType(3)\n"
            "j, d, _ = gmsh.model.mesh.getJacobians(6, [1/3, 1/3, 0, 1/3, 1/3, 1, 0, 0, 0.5, 1, 0, 0.5, 0, 1, 0.5])\n"
            "print(\"GMSH\", len(e), len(q), sum(1 for x in d if x > 0), len(d))\n"
            "gmsh.finalize()' 2>&1");
        std::smatch s;
        ASSERT_TRUE(std::regex_search(out, s, std::regex("GMSH ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)"))) << ext << out;
        EXPECT_EQ(std::stoll(s[1].str()), np) << ext;
        EXPECT_EQ(std::stoll(s[2].str()), nq) << ext;
        EXPECT_EQ(std::stoll(s[3].str()), 5 * np) << ext << ": Jacobians positive at five points of each prism";
        EXPECT_EQ(std::stoll(s[4].str()), 5 * np) << ext;
      }
    }
    if (peer::available(peer::Tool::Netgen, why)) {
      const std::string out = peer::run_command(
          "/usr/bin/python3 -c 'from netgen.meshing import Mesh\n" + wedge_py + "m = Mesh(); m.Load(\"" +
          tmp(example + ".vol").string() +
          "\")\n"
          "P = [p.p for p in m.Points()]\n"
          "n6 = n4 = nq = 0; vol = 0.0\n"
          "for e in m.Elements3D():\n"
          "  q = [P[v.nr - 1] for v in e.vertices]\n"
          "  if len(q) == 6: n6 += 1; vol += wedge(q)\n"
          "  else: n4 += 1\n"
          "for e in m.Elements2D(): nq += len(e.vertices) == 4\n"
          "print(\"NETGEN\", n6, nq, n4, repr(vol))' 2>&1");
      std::smatch s;
      ASSERT_TRUE(std::regex_search(out, s, std::regex("NETGEN ([0-9]+) ([0-9]+) ([0-9]+) ([-0-9.e+]+)"))) << out;
      EXPECT_EQ(std::stoll(s[1].str()), np);
      EXPECT_EQ(std::stoll(s[2].str()), nq);
      EXPECT_EQ(std::stoll(s[3].str()), 0);
      EXPECT_NEAR(std::stod(s[4].str()), vw, 1e-12);
    }
  }
}
