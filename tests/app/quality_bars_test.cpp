// Issue 18's quality and volume bars, asserted on what the program writes:
// every shipped example of examples/csg at its listed h (the table in
// README.md, "CSG geometry: surface and volume meshes") is meshed by
// build/bin/mesher exactly as that table was made
// (`mesher FILE -h H -o F.vol`: the defaults, 3D improvement included), the
// written .vol is read back, and on that mesh
//   - the smallest dihedral angle is at least the README's minus 1 degree,
//   - the mean radius ratio 3 r_in / R is at least the README's minus 0.01,
//   - no tet has a minimum dihedral angle below 20 degrees,
//   - every domain's relative volume error |V_mesh - V_ref| / V_ref is no
//     larger than Netgen 6.2's at the same h,
// so that speed work cannot lose quality silently. The measures are
// check::tet_mesh_quality's, the ones the summary, the report and the
// README table use. One test per example; the two over 2 s CPU (ellipsoid,
// torus) are *Slow* (ctest label "slow", which scripts/test.sh and CI run).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "io/read_mesh.h"
#include "mesh/element_quality.h"
#include "run_mesher.h"

namespace {

using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";
constexpr double kPi = 3.14159265358979323846;

// The allowed slack against the README table (issue 18, "Goals": "no worse
// than today's README table by more than 1 degree and 0.01").
constexpr double kDihedralSlack = 1.0;      // degrees
constexpr double kRadiusRatioSlack = 0.01;  // of the mean radius ratio

// A domain's reference volume and the bar on its relative error.
struct DomainBar {
  int domain;        // tlo number (1, 2, ... in the order of the .geo)
  double volume;     // exact (closed form) or reference volume
  double max_error;  // |relative error| allowed: Netgen 6.2's at the same h
};

// Reference volumes.
// p1: (cylinder of radius 50 along x or ball of radius 70.71) between
//   x = -100 and 100: the cylinder plus the part of the ball outside it,
//   pi 50^2 200 + 4/3 pi (R^2 - 50^2)^(3/2), R = 70.71. OpenCASCADE's mass of
//   the rebuilt solid (bench/peers3d/occ.py, occ_build) is
//   2094364.97362, 6e-10 below.
const double kP1 = kPi * 2500 * 200 + 4.0 / 3 * kPi * std::pow(70.71 * 70.71 - 2500, 1.5);
// p2: no closed form; OpenCASCADE's mass of the solid rebuilt by
//   bench/peers3d/occ.py (occ_build, Gmsh 4.8's OCC kernel), the reference
//   of the README's p2 figures.
constexpr double kP2 = 1641308.5314979774;
// p3: the cube [0, 100]^3 and the ball of radius 75 minus the ball of
//   radius 60 (same centre): OpenCASCADE's mass as for p2 (the exact_volume
//   column of bench/results/*/compare_peers_3d.csv); integrating the exact
//   area of disc and square over z gives 189625.66066, 1.3e-8 below.
constexpr double kP3 = 189625.66303629216;
// The cut ellipsoid (semi-axes 20, 10, 5, below z = 2):
//   pi a b [z - z^3 / (3 c^2)] from -5 to 2.
const double kEllipsoid = kPi * 20 * 10 * ((2 - 8.0 / 75) - (-5 + 125.0 / 75));
const double kBall = 4.0 / 3 * kPi * 125;  // ball_in_block's ball, radius 5
const double kNamedBall = 4.0 / 3 * kPi * 27;  // named_block's ball, radius 3

// One example: its listed h, the README table's min dihedral and mean
// radius ratio (the thresholds are these minus the slack above), and the
// volume bar per domain. Netgen 6.2's errors at the same h are the figures
// of README.md (the paragraph after the table) and of
// tests/front3d_csg/domain_volume_test.cpp (with more digits where it has
// them: cone 0.866 %, ellipsoid 0.1866 %, elliptic cylinder 0.386 %).
struct Example {
  const char* name;  // examples/csg/NAME.geo
  double h;
  double readme_min_dihedral;
  double readme_radius_ratio_mean;
  std::vector<DomainBar> domains;
};

const std::vector<Example>& examples() {
  static const std::vector<Example> all = {
      //  name                h   README min dihedral, mean radius ratio; {domain, volume, Netgen's |error|}
      {"cube", 2, 28.1, 0.832, {{1, 1000.0, 1e-12}}},  // Netgen exact too: rounding only
      {"cylinder_planes", 1, 27.9, 0.850, {{1, kPi * 25 * 20, 0.00513}}},
      {"cone", 2, 29.6, 0.843, {{1, kPi * 12 * (100 + 40 + 16) / 3, 0.00866}}},
      {"torus", 1, 28.1, 0.838, {{1, 2 * kPi * kPi * 10 * 9, 0.0175}}},
      {"torus_cut", 1, 27.9, 0.841, {{1, kPi * kPi * 10 * 9, 0.0160}}},
      {"ellipsoid", 2, 28.1, 0.828, {{1, kEllipsoid, 0.001866}}},
      // Steinmetz solid 16 r^3 / 3. Netgen gives no mesh in 900 s, so there
      // is no Netgen figure: the bar is the README's own -0.62 % (to the
      // rounding of its last digit).
      {"two_cylinders", 2, 28.1, 0.849, {{1, 16000.0 / 3, 0.00625}}},
      {"p1_cylsphere", 25, 28.1, 0.830, {{1, kP1, 0.0403}}},
      {"p2_tool", 20, 21.3, 0.817, {{1, kP2, 0.0197}}},
      {"elliptic_cylinder", 1, 28.4, 0.837, {{1, kPi * 6 * 3 * 8, 0.00386}}},
      // domain 1 the block [-10, 10]^3 minus the ball, domain 2 the ball
      {"ball_in_block", 2, 28.1, 0.843, {{1, 8000 - kBall, 0.00120}, {2, kBall, 0.0171}}},
      {"p3_cubespheres", 8, 20.4, 0.783, {{1, kP3, 0.0178}}},
      // domain 1 the block 20 x 10 x 10 minus the ball, domain 2 the ball;
      // not in the README table (added with issue 20: 24.06 deg, 0.797;
      // volume errors +0.30 % and -5.0 %, Netgen 6.2 at h 2.5 +0.494 % and
      // -8.25 %, measured 2026-12-24)
      {"named_block", 2.5, 24.0, 0.797, {{1, 2000 - kNamedBall, 0.00494}, {2, kNamedBall, 0.0825}}},
  };
  return all;
}

const Example& example(const std::string& name) {
  for (const Example& e : examples())
    if (name == e.name) return e;
  throw std::logic_error("no example " + name);
}

void expect_bars(const std::string& name) {
  const Example& e = example(name);
  const std::string vol = tmp(name + ".vol").string();
  char h[32];
  std::snprintf(h, sizeof h, "%g", e.h);
  const Result r = mesher(kSrc + "examples/csg/" + name + ".geo -h " + h + " -q -o " + vol);
  ASSERT_EQ(r.status, 0) << name << ": " << r.err;

  const mg::Mesh m = mg::io::read_mesh(vol);
  const mg::check::Report chk = mg::check::check_volume_mesh(m);
  EXPECT_TRUE(chk.ok) << name << ": " << chk.to_string();
  const mg::check::TetQuality q = mg::check::tet_mesh_quality(m);
  ASSERT_GT(q.tets, 0) << name;

  const double min_dihedral = e.readme_min_dihedral - kDihedralSlack;
  const double radius_ratio = e.readme_radius_ratio_mean - kRadiusRatioSlack;
  std::printf("  %s h %g: %lld tets, min dihedral %.2f (bar %.1f), mean radius ratio %.4f (bar %.3f), "
              "%.2f%% below 20 deg\n",
              name.c_str(), e.h, q.tets, q.min_dihedral, min_dihedral, q.radius_ratio_mean, radius_ratio,
              q.pct_min_dihedral_below_20);
  EXPECT_GE(q.min_dihedral, min_dihedral)
      << name << " h " << e.h << ": min dihedral " << q.min_dihedral << " deg, README " << e.readme_min_dihedral
      << " - " << kDihedralSlack;
  EXPECT_GE(q.radius_ratio_mean, radius_ratio)
      << name << " h " << e.h << ": mean radius ratio " << q.radius_ratio_mean << ", README "
      << e.readme_radius_ratio_mean << " - " << kRadiusRatioSlack;
  EXPECT_EQ(q.pct_min_dihedral_below_20, 0.0)
      << name << " h " << e.h << ": " << q.pct_min_dihedral_below_20 << " % of tets below 20 deg";

  std::map<int, double> volume;
  for (const mg::Tet& t : m.tets())
    volume[t.domain] += mg::tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  EXPECT_EQ(volume.size(), e.domains.size()) << name << ": number of domains";
  for (const DomainBar& d : e.domains) {
    ASSERT_TRUE(volume.count(d.domain)) << name << ": domain " << d.domain << " has no tets";
    const double err = (volume.at(d.domain) - d.volume) / d.volume;
    std::printf("  %s domain %d: volume %.6f, reference %.6f, error %+.4f%% (bar %.4f%%)\n", name.c_str(),
                d.domain, volume.at(d.domain), d.volume, 100 * err, 100 * d.max_error);
    EXPECT_LE(std::abs(err), d.max_error)
        << name << " h " << e.h << " domain " << d.domain << ": volume error " << 100 * err
        << " %, Netgen 6.2's " << 100 * d.max_error << " %";
  }
}

}  // namespace

TEST(QualityBars, Cube) { expect_bars("cube"); }
TEST(QualityBars, CylinderPlanes) { expect_bars("cylinder_planes"); }
TEST(QualityBars, Cone) { expect_bars("cone"); }
TEST(QualityBars, TorusCut) { expect_bars("torus_cut"); }
TEST(QualityBars, TwoCylinders) { expect_bars("two_cylinders"); }
TEST(QualityBars, P1CylSphere) { expect_bars("p1_cylsphere"); }
TEST(QualityBars, P2Tool) { expect_bars("p2_tool"); }
TEST(QualityBars, EllipticCylinder) { expect_bars("elliptic_cylinder"); }
TEST(QualityBars, BallInBlock) { expect_bars("ball_in_block"); }
TEST(QualityBars, P3CubeSpheres) { expect_bars("p3_cubespheres"); }
TEST(QualityBars, NamedBlock) { expect_bars("named_block"); }
// 2-4 s CPU each (ellipsoid ~30k tets, torus ~24k).
TEST(QualityBarsSlow, Torus) { expect_bars("torus"); }
TEST(QualityBarsSlow, Ellipsoid) { expect_bars("ellipsoid"); }

// Every shipped example has its test above (a new .geo in examples/csg
// needs a row in the table and a test).
TEST(QualityBars, EveryShippedExampleHasBars) {
  namespace fs = std::filesystem;
  for (const auto& f : fs::directory_iterator(kSrc + "examples/csg")) {
    if (f.path().extension() != ".geo") continue;
    const std::string n = f.path().stem().string();
    bool found = false;
    for (const Example& e : examples()) found = found || n == e.name;
    EXPECT_TRUE(found) << "examples/csg/" << n << ".geo has no row in the quality bars";
  }
}
