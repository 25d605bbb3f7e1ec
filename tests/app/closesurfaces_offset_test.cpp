// Issue 20, identify closesurfaces between two coaxial cones of one
// half-angle (closesurfaces_cone.geo, a lampshade) and two tori of one core
// circle (closesurfaces_torus.geo, half a tube's wall): a layer of prisms,
// one over each triangle of S1, its top the point of S2 on S1's normal
// through each corner (csg::Identification::image; the normal lines are
// common to the two surfaces, so the layer has one thickness). Each mesh
// is checked by the program before it is written and again by `mesher
// --check`. Here: the two surface meshes match point for point under the
// map, every prism edge across the gap is on S1's normal line at the
// corner, the prisms are positive, -reflevels=1 doubles them with the
// middle points halfway, the walls' quads lie on the walls, and the volume
// is the exact one within a bound from the longest edge L and the largest
// normal curvature k of S1:
//
//   a point of a triangle with corners on a sphere of radius 1/k is within
//   g = k L^2 / (3 (1 + sqrt(1 - k^2 L^2 / 3))) of it (the round test's
//   bound), and S1 is curved at most as much; S2's triangles are S1's
//   moved out along the normals by the gap d, which scales lengths by at
//   most 1 + d k. So the solids the two meshes bound miss at most A g and
//   (1 + d k)^3 A g of the true ones (A: S1's area), in the same direction
//   to first order, and the layer at most ((1 + d k)^3 - 1) A g.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "mesh/prism_split.h"
#include "prism_layer_checks.h"
#include "run_mesher.h"

using namespace mesher_test;

namespace {

using namespace layer_checks;

const double kPi = 3.14159265358979323846;

// The layer's geometry in the examples, all about the z axis. Cone: S1
// has its apex at z = -1 and half-angle 45 degrees; level u = rho - z (1
// on S1, 1 + a on S2, a = 0.05 sqrt(2)); the normal n = (e - z) / sqrt(2)
// keeps v = rho + z. Torus: core circle of radius 2 in z = 0; level the
// distance from the core circle (0.5 on S1, 0.55 on S2), the normal
// radial about the circle's nearest point. Ellipsoid: semi-axes (1, 0.8,
// 0.6) and (1.05, 0.85, 0.65) on x, y, z; level 1 on both (in the
// surface's own scaling), the image the nearest root on S1's normal.
struct Offset {
  enum class Kind { Cone, Torus, Ellipsoid };
  Kind kind = Kind::Cone;
  double l1 = 1, l2 = 1 + 0.05 * std::sqrt(2.0);  // Cone, Torus: the levels of S1 and S2
  bool swapped = false;                          // Ellipsoid: S1 the outer one
  double rho(const P3& p) const { return std::hypot(p[0], p[1]); }
  static double ellipsoid_level(const P3& p, const P3& ax) {
    return std::sqrt(p[0] * p[0] / (ax[0] * ax[0]) + p[1] * p[1] / (ax[1] * ax[1]) + p[2] * p[2] / (ax[2] * ax[2]));
  }
  P3 axes(bool second) const {
    return second != swapped ? P3{1.05, 0.85, 0.65} : P3{1, 0.8, 0.6};
  }
  double level(const P3& p) const {
    return kind == Kind::Cone ? rho(p) - p[2] : std::hypot(rho(p) - 2, p[2]);
  }
  bool on(const P3& p, bool second) const {
    if (kind == Kind::Ellipsoid) return std::abs(ellipsoid_level(p, axes(second)) - 1) < 1e-12;
    return std::abs(level(p) - (second ? l2 : l1)) < 1e-12;
  }
  // p's partner on S2, on S1's normal through p.
  P3 image(const P3& p) const {
    const double r = rho(p), ex = p[0] / r, ey = p[1] / r;
    if (kind == Kind::Cone) {
      const double s = (l2 - level(p)) / 2;  // u grows by 2 s along s (e - z)
      return {p[0] + s * ex, p[1] + s * ey, p[2] - s};
    }
    if (kind == Kind::Torus) {
      const double f = l2 / level(p), wr = (r - 2) * f, wz = p[2] * f;
      return {(2 + wr) * ex, (2 + wr) * ey, wz};
    }
    // q(p + t n) = 1 with q the outer form: a t^2 + 2 b t + c - 1 = 0.
    const P3 A1 = axes(false), A2 = axes(true);
    P3 n{p[0] / (A1[0] * A1[0]), p[1] / (A1[1] * A1[1]), p[2] / (A1[2] * A1[2])};
    const double nn = std::hypot(n[0], n[1], n[2]);
    for (double& v : n) v /= nn;
    double a = 0, b = 0, c = 0;
    for (int k = 0; k < 3; ++k) {
      const double w = 1 / (A2[size_t(k)] * A2[size_t(k)]);
      a += w * n[size_t(k)] * n[size_t(k)];
      b += w * n[size_t(k)] * p[size_t(k)];
      c += w * p[size_t(k)] * p[size_t(k)];
    }
    const double t1 = (-b + std::sqrt(b * b - a * (c - 1))) / a, t2 = (-b - std::sqrt(b * b - a * (c - 1))) / a;
    const double t = std::abs(t1) < std::abs(t2) ? t1 : t2;
    return {p[0] + t * n[0], p[1] + t * n[1], p[2] + t * n[2]};
  }
};

struct Facts {
  long long inner = 0, outer = 0, rim = 0;  // triangles on S1 and S2; segments on S1's edges
  double longest = 0;                       // longest edge of S1's triangles
  double volume = 0;                        // the prisms' (their split), all positive
  double wedge = 0;                         // the same as linear wedges
  double gap = 0;                           // the longest column, S1 to S2
};

// One prism per S1 triangle and layer, each column on S1's normal line
// from a point to its image, k / n of the way at layer k, S2's triangles
// the images of S1's, positive prisms, one wall quad per rim segment and
// layer.
Facts expect_layer(const mg::Mesh& m, const Offset& O, int layers) {
  Facts f;
  const double tol = 1e-12;
  EXPECT_EQ(m.num_tets(), 0);
  std::vector<char> on1(size_t(m.num_points()), 0), on2(size_t(m.num_points()), 0);
  for (mg::Index i = 0; i < m.num_points(); ++i) {
    on1[size_t(i)] = O.on(pt(m, i), false);
    on2[size_t(i)] = O.on(pt(m, i), true);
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
    for (int k = 0; k < 3 && a; ++k) f.longest = std::max(f.longest, dist(pt(m, t.v[size_t(k)]), pt(m, t.v[size_t((k + 1) % 3)])));
  }
  f.inner = static_cast<long long>(inner.size());
  f.outer = static_cast<long long>(outer.size());
  for (const mg::Segment& s : m.segments()) f.rim += on1[size_t(s.v[0])] && on1[size_t(s.v[1])];
  EXPECT_GT(f.inner, 0);
  EXPECT_EQ(f.outer, f.inner);
  EXPECT_EQ(m.num_prisms(), layers * f.inner);
  std::map<mg::Index, mg::Index> up;  // the point over p one layer out
  for (const mg::Prism& p : m.prisms()) {
    for (int k = 0; k < 3; ++k) {
      const mg::Index a = p.v[size_t(k)], b = p.v[size_t(k + 3)];
      auto [it, fresh] = up.emplace(a, b);
      EXPECT_EQ(it->second, b) << "two points over one";
    }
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
  std::map<mg::Index, mg::Index> image;
  for (const auto& t : inner)
    for (const mg::Index v : t) {
      mg::Index c = v;
      const P3 p = pt(m, v), q = O.image(p);
      f.gap = std::max(f.gap, dist(p, q));
      for (int k = 1; k <= layers; ++k) {
        auto it = up.find(c);
        if (it == up.end()) {
          ADD_FAILURE() << "no prism over a point of S1";
          break;
        }
        c = it->second;
        const double s = double(k) / layers;
        EXPECT_LT(dist(pt(m, c), P3{p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])}),
                  tol)
            << "a point of a column off S1's normal line or not " << k << "/" << layers << " of the way";
      }
      EXPECT_TRUE(on2[size_t(c)]);
      EXPECT_LT(dist(pt(m, c), q), tol);
      image[v] = c;
    }
  std::set<std::array<mg::Index, 3>> mapped;
  for (const auto& t : inner) {
    std::array<mg::Index, 3> s{image[t[0]], image[t[1]], image[t[2]]};
    std::sort(s.begin(), s.end());
    mapped.insert(s);
  }
  EXPECT_EQ(mapped, outer) << "S2's surface mesh is not the image of S1's";
  std::set<mg::Index> images;
  for (const auto& [v, c] : image) images.insert(c);
  long long s2_points = 0;
  for (mg::Index i = 0; i < m.num_points(); ++i) s2_points += on2[size_t(i)];
  EXPECT_EQ(images.size(), image.size()) << "two points of S1 on one image";
  EXPECT_EQ(static_cast<long long>(images.size()), s2_points) << "a point of S2 that is no image";
  EXPECT_EQ(m.num_quads(), layers * f.rim);
  EXPECT_NEAR(f.wedge, f.volume, 1e-12 * f.volume);
  return f;
}

// |exact - volume| <= ((1 + d k)^3 - 1) A g (the header's bound, d the
// longest column); the longest edge is at most 1.5 h.
void expect_volume(const Facts& f, double exact, double area, double k, double h) {
  const double L = f.longest, d = f.gap;
  EXPECT_LE(L, 1.5 * h);
  const double g = k * L * L / (3 * (1 + std::sqrt(1 - k * k * L * L / 3)));
  const double bound = (std::pow(1 + d * k, 3) - 1) * area * g;
  EXPECT_LE(std::abs(exact - f.volume), bound) << "volume " << f.volume << " against " << exact << ", L " << L;
  std::printf("[ volume ] %.8f of %.8f (%.3f %%), bound %.3f %%, longest edge %.4f\n", f.volume, exact,
              100 * (f.volume - exact) / exact, 100 * bound / exact, L);
}

const double kConeA = 0.05 * std::sqrt(2.0);
const double kConeVolume = kPi * kConeA * (3 + kConeA / 2);
const double kConeArea = kPi * (1 + 2) * std::sqrt(2.0);         // S1's lateral area, radii 1 to 2
const double kTorusVolume = 2 * kPi * kPi * (0.55 * 0.55 - 0.25);  // half of 2 pi R pi (r2^2 - r1^2)
const double kTorusArea = 2 * kPi * kPi * 2 * 0.5;                // half of 4 pi^2 R r1

}  // namespace

// The lampshade: prisms only, the two rims (on the cones v = rho + z = 1
// and 3, normal to the shade) quad strips, the volume within the bound.
TEST(CloseSurfacesOffset, ConeIsOneLayerOfPrisms) {
  const Meshed r = run(kLang + "closesurfaces_cone.geo", "0.3", "", "cone");
  ASSERT_EQ(r.status, 0) << r.err;
  const Offset O;
  const Facts f = expect_layer(r.mesh, O, 1);
  EXPECT_GT(f.rim, 0);
  EXPECT_GT(r.mesh.num_quads(), 0);
  for (const mg::Quad& q : r.mesh.quads()) {
    const P3 p0 = pt(r.mesh, q.v[0]);
    const double v = O.rho(p0) + p0[2];
    EXPECT_TRUE(std::abs(v - 1) < 1e-12 || std::abs(v - 3) < 1e-12) << v;
    for (const mg::Index i : q.v) EXPECT_NEAR(O.rho(pt(r.mesh, i)) + pt(r.mesh, i)[2], v, 1e-12);
  }
  expect_volume(f, kConeVolume, kConeArea, std::cos(kPi / 4) / 1, 0.3);
}

// -reflevels=1: twice the prisms and quads, the middle points halfway on
// the normal lines (expect_layer), the same volume.
TEST(CloseSurfacesOffset, ConeReflevelsDoubleThePrisms) {
  const Meshed one = run(kLang + "closesurfaces_cone.geo", "0.3", "", "cone0");
  const Meshed two = run(with_reflevels("closesurfaces_cone", 1).string(), "0.3", "", "cone1");
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const Facts a = expect_layer(one.mesh, Offset{}, 1), b = expect_layer(two.mesh, Offset{}, 2);
  EXPECT_EQ(b.inner, a.inner);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * one.mesh.num_prisms());
  EXPECT_EQ(two.mesh.num_quads(), 2 * one.mesh.num_quads());
  EXPECT_NEAR(b.volume, a.volume, 1e-12);
}

// The outer cone as S1: the prisms stand on it and reach inwards.
TEST(CloseSurfacesOffset, ConeOuterSurfaceFirst) {
  std::ifstream in(kLang + "closesurfaces_cone.geo");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text =
      std::regex_replace(ss.str(), std::regex("closesurfaces inner outer"), "closesurfaces outer inner");
  const Meshed r = run(write_geo("cone_out", text).string(), "0.3", "", "cone_out");
  ASSERT_EQ(r.status, 0) << r.err;
  Offset O;
  std::swap(O.l1, O.l2);  // S1 the outer cone
  const Facts f = expect_layer(r.mesh, O, 1);
  EXPECT_NEAR(f.volume, kConeVolume, 0.05 * kConeVolume);
}

// Half a torus's tube wall: the annuli at z = 0 quad strips, the volume
// within the bound; -reflevels=1 doubles the prisms.
TEST(CloseSurfacesOffset, TorusIsOneLayerOfPrisms) {
  const Meshed r = run(kLang + "closesurfaces_torus.geo", "0.3", "", "torus");
  ASSERT_EQ(r.status, 0) << r.err;
  const Offset O{Offset::Kind::Torus, 0.5, 0.55};
  const Facts f = expect_layer(r.mesh, O, 1);
  EXPECT_GT(f.rim, 0);
  for (const mg::Quad& q : r.mesh.quads())
    for (const mg::Index v : q.v) EXPECT_NEAR(r.mesh.point(v)[2], 0, 1e-12);
  expect_volume(f, kTorusVolume, kTorusArea, 1 / 0.5, 0.3);
  const Meshed two = run(with_reflevels("closesurfaces_torus", 1).string(), "0.3", "", "torus1");
  ASSERT_EQ(two.status, 0) << two.err;
  const Facts b = expect_layer(two.mesh, O, 2);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * r.mesh.num_prisms());
  EXPECT_EQ(two.mesh.num_quads(), 2 * r.mesh.num_quads());
  EXPECT_NEAR(b.volume, f.volume, 1e-12);
}

// Half an ellipsoidal shell (semi-axes 1, 0.8, 0.6 inside, 1.05, 0.85,
// 0.65 outside): S2's points on S1's normals (not S2's), the plane z = 0
// a quad strip, the volume within the bound (k = 1 / 0.6^2, the inner
// ellipse's curvature at x = 1 in y = 0, its largest; A at most 2 pi, half
// the unit sphere's, which contains it); -reflevels=1 doubles the prisms;
// the outer ellipsoid as S1 is a layer too.
TEST(CloseSurfacesOffset, EllipsoidIsOneLayerOfPrisms) {
  const Meshed r = run(kLang + "closesurfaces_ellipsoid.geo", "0.3", "", "ellipsoid");
  ASSERT_EQ(r.status, 0) << r.err;
  const Offset O{Offset::Kind::Ellipsoid};
  const Facts f = expect_layer(r.mesh, O, 1);
  EXPECT_GT(f.rim, 0);
  for (const mg::Quad& q : r.mesh.quads())
    for (const mg::Index v : q.v) EXPECT_NEAR(r.mesh.point(v)[2], 0, 1e-12);
  const double exact = 2 * kPi / 3 * (1.05 * 0.85 * 0.65 - 1 * 0.8 * 0.6);
  expect_volume(f, exact, 2 * kPi, 1 / (0.6 * 0.6), 0.3);
  const Meshed two = run(with_reflevels("closesurfaces_ellipsoid", 1).string(), "0.3", "", "ellipsoid1");
  ASSERT_EQ(two.status, 0) << two.err;
  const Facts b = expect_layer(two.mesh, O, 2);
  EXPECT_EQ(two.mesh.num_prisms(), 2 * r.mesh.num_prisms());
  EXPECT_NEAR(b.volume, f.volume, 1e-12);
  std::ifstream in(kLang + "closesurfaces_ellipsoid.geo");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text =
      std::regex_replace(ss.str(), std::regex("closesurfaces inner outer"), "closesurfaces outer inner");
  const Meshed out = run(write_geo("ellipsoid_out", text).string(), "0.3", "", "ellipsoid_out");
  ASSERT_EQ(out.status, 0) << out.err;
  Offset Oo{Offset::Kind::Ellipsoid};
  Oo.swapped = true;
  const Facts c = expect_layer(out.mesh, Oo, 1);
  EXPECT_NEAR(c.volume, exact, 0.05 * exact);
}

// What is refused, with the statement's place: cones of two half-angles,
// tori of two core circles, an ellipsoid with a cone, and a shade cut by planes (the
// planes z = const do not hold the cones' normal lines: the faces on S1
// and S2 between them are no images of each other), and a layer whose
// normal lines cross inside it (a flat ellipsoid's rim, radius of
// curvature 0.01, under a gap of 0.5: inverted prisms).
TEST(CloseSurfacesOffset, UnsupportedPairsAreErrors) {
  struct Case {
    std::string name, text, message;
    int status;  // 2: an input error (the statement), 1: found in the surface stage
  };
  const std::vector<Case> cases = {
      {"angles",
       "solid inner = cone (0, 0, 0; 1; 0, 0, 1; 2);\nsolid outer = cone (0, 0, 0; 1.1; 0, 0, 1; 2.2);\n"
       "solid shade = outer and not inner and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);\n",
       "different half-angles", 2},
      {"cores",
       "solid inner = torus (0, 0, 0; 0, 0, 1; 2; 0.5);\nsolid outer = torus (0, 0, 0; 0, 0, 1; 2.01; 0.55);\n"
       "solid shade = outer and not inner;\n",
       "do not share their core circle", 2},
      {"mixed",
       "solid inner = ellipsoid (0, 0, 0; 1, 0, 0; 0, 1.2, 0; 0, 0, 1.4);\n"
       "solid outer = cone (0, 0, -3; 0.5; 0, 0, 3; 3);\n"
       "solid shade = outer and not inner and orthobrick (-3, -3, -3; 3, 3, 3);\n",
       "'outer' is a cone and 'inner' an ellipsoid", 2},
      {"planes",
       "solid inner = cone (0, 0, 0; 1; 0, 0, 1; 2);\n"
       "solid outer = cone (0, 0, 0; 1.0707106781186548; 0, 0, 1; 2.0707106781186548);\n"
       "solid shade = outer and not inner and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);\n",
       "identify closesurfaces inner outer: ", 1},
      {"thick",
       "solid inner = ellipsoid (0, 0, 0; 1, 0, 0; 0, 1, 0; 0, 0, 0.1);\n"
       "solid outer = ellipsoid (0, 0, 0; 1.5, 0, 0; 0, 1.5, 0; 0, 0, 0.6);\n"
       "solid shade = outer and not inner and plane (0, 0, 0; 0, 0, -1);\n",
       "is inverted: the lines from its corners to their images on 'outer' cross inside the layer", 1},
  };
  for (const Case& c : cases) {
    const fs::path geo =
        write_geo("bad_" + c.name, "algebraic3d\n" + c.text + "identify closesurfaces inner outer;\ntlo shade;\n");
    const Result r = mesher(geo.string() + " -h 0.3 -q -o " + tmp("bad_" + c.name + ".vol").string());
    EXPECT_EQ(r.status, c.status) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("bad_" + c.name + ".geo:"), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
  }
}
