// Surfaces, box tests, localization and point classification (sections 2.3,
// 3.1.1): derivatives against finite differences, soundness of the box tests
// on random boxes, and localized trees agreeing with the full tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "csg/localize.h"
#include "csg/parse.h"

using namespace mg::csg;

namespace {

const char* kAllPrimitives =
    "algebraic3d\n"
    "solid a = sphere (1, 2, 3; 4);\n"
    "solid b = cylinder (0, 0, 0; 1, 1, 0; 2);\n"
    "solid c = cone (0, 0, -1; 3; 1, 0, 4; 1);\n"
    "solid d = ellipsoid (0, 1, 0; 3, 1, 0; -1, 2, 0; 0, 0, 1.5);\n"
    "solid e = ellipticcylinder (1, 0, 0; 0, 2, 0; 0, 0, 1);\n"
    "solid f = torus (0, 0, 1; 1, 1, 1; 4; 1.5);\n"
    "solid g = plane (1, 1, 1; 1, -2, 0.5);\n"
    "solid h = ellipticcone (0.5, -1, 0; 2, 1, 0; -0.5, 1, 0.5; 3; 0.4);\n"
    "solid all = (a or b or c or d) and (e or f or not g or h) and sphere (0, 0, 0; 8);\n"
    "tlo all;\n";

std::vector<std::string> example_files() {
  std::vector<std::string> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(MESHER_SOURCE_DIR) + "/examples/csg"))
    if (e.path().extension() == ".geo") out.push_back(e.path().string());
  return out;
}

Vec3 random_point(std::mt19937& rng, const Box& b) {
  std::uniform_real_distribution<double> u(0, 1);
  Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = b.lo[k] + u(rng) * (b.hi[k] - b.lo[k]);
  return p;
}

// Random box inside the enlarged bbox, of size 1e-3 .. 1 of the bbox.
Box random_box(std::mt19937& rng, const Box& bb) {
  std::uniform_real_distribution<double> u(0, 1);
  double d = bb.diameter() + 1;
  double size = d * std::pow(10.0, -3 * u(rng));
  Box big(bb.lo - Vec3::Constant(0.2 * d), bb.hi + Vec3::Constant(0.2 * d));
  Vec3 c = random_point(rng, big), h;
  for (int k = 0; k < 3; ++k) h[k] = 0.5 * size * (0.2 + u(rng));
  return {c - h, c + h};
}

}  // namespace

TEST(CsgSurfaces, DerivativesMatchFiniteDifferences) {
  Geometry g = parse_string(kAllPrimitives, "all.geo");
  std::mt19937 rng(1);
  Box region(Vec3::Constant(-6), Vec3::Constant(6));
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& S = g.surface(s);
    SCOPED_TRACE(S.describe());
    for (int it = 0; it < 20; ++it) {
      Vec3 x = random_point(rng, region);
      const double h = 1e-5;
      Vec3 gr = S.gradient(x);
      Mat3 H = S.hessian(x);
      for (int k = 0; k < 3; ++k) {
        Vec3 e = h * Vec3::Unit(k);
        double fd = (S.value(x + e) - S.value(x - e)) / (2 * h);
        EXPECT_NEAR(gr[k], fd, 1e-6 * (1 + std::abs(fd)));
        Vec3 gd = (S.gradient(x + e) - S.gradient(x - e)) / (2 * h);
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(H(j, k), gd[j], 1e-6 * (1 + std::abs(gd[j])));
      }
      // The Hessian bound holds at the point.
      Box tiny = Box::around(x, 1e-9);
      Eigen::SelfAdjointEigenSolver<Mat3> eig(H);
      EXPECT_LE(eig.eigenvalues().cwiseAbs().maxCoeff(), S.hessian_bound(tiny) * (1 + 1e-12));
    }
  }
}

// quadric() is f's own polynomial, scaled: their ratio is one constant.
TEST(CsgSurfaces, QuadricKeyIsTheSurfacePolynomial) {
  Geometry g = parse_string(kAllPrimitives, "all.geo");
  std::mt19937 rng(4);
  Box region(Vec3::Constant(-6), Vec3::Constant(6));
  int quadrics = 0;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& S = g.surface(s);
    if (!S.is_quadric()) continue;
    SCOPED_TRACE(S.describe());
    ++quadrics;
    const auto q = S.quadric();
    auto poly = [&](const Vec3& x) {
      return q[0] * x[0] * x[0] + q[1] * x[1] * x[1] + q[2] * x[2] * x[2] + q[3] * x[0] * x[1] +
             q[4] * x[0] * x[2] + q[5] * x[1] * x[2] + q[6] * x[0] + q[7] * x[1] + q[8] * x[2] + q[9];
    };
    double ratio = 0;
    for (int it = 0; it < 20; ++it) {
      const Vec3 x = random_point(rng, region);
      const double f = S.value(x);
      if (std::abs(f) < 1e-3) continue;
      const double r = poly(x) / f;
      EXPECT_GT(r, 0);  // the same sign: the same inside
      if (ratio == 0) ratio = r;
      EXPECT_NEAR(r, ratio, 1e-9 * ratio);
    }
  }
  EXPECT_GE(quadrics, 7);
}

TEST(CsgSurfaces, BoxTestsAreSound) {
  Geometry g = parse_string(kAllPrimitives, "all.geo");
  std::mt19937 rng(2);
  Box bb(Vec3::Constant(-8), Vec3::Constant(8));
  int decided = 0;
  for (int it = 0; it < 3000; ++it) {
    Box b = random_box(rng, bb);
    for (int s = 0; s < g.num_surfaces(); ++s) {
      const Surface& S = g.surface(s);
      Tri t = S.box_test(b);
      if (t == Tri::Maybe) {
        // 'maybe' only near the surface: within the order of the box diameter.
        EXPECT_LE(std::abs(S.distance_bound(b.center())), b.radius() * (1 + 1e-12));
        continue;
      }
      ++decided;
      for (int k = 0; k < 20; ++k) {
        Vec3 p = random_point(rng, b);
        double f = S.value(p);
        if (t == Tri::Yes) { EXPECT_LT(f, 0) << S.describe(); }
        else EXPECT_GT(f, 0) << S.describe();
      }
    }
  }
  EXPECT_GT(decided, 10000);
}

TEST(CsgSurfaces, SphereMaybeOnlyWhenBoxMeetsSurface) {
  auto s = make_sphere(Vec3(0, 0, 0), 1);
  std::mt19937 rng(3);
  for (int it = 0; it < 2000; ++it) {
    Box b = random_box(rng, Box(Vec3::Constant(-1), Vec3::Constant(1)));
    if (s->box_test(b) == Tri::Maybe) {
      EXPECT_TRUE(b.min_dist(Vec3::Zero()) <= 1 && b.max_dist(Vec3::Zero()) >= 1);
    }
  }
}

TEST(CsgLocalization, AgreesWithFullTree) {
  std::vector<std::string> files = example_files();
  std::mt19937 rng(4);
  Geometry all = parse_string(kAllPrimitives, "all.geo");
  std::vector<Geometry> geos;
  geos.push_back(std::move(all));
  for (const auto& f : files) geos.push_back(parse_file(f));
  int partial = 0;
  for (const Geometry& g : geos) {
    for (const TopLevelObject& t : g.tlos) {
      for (int it = 0; it < 300; ++it) {
        Box b = random_box(rng, t.bbox);
        LocalModel m = localize(g, g.nodes, t.node, b);
        // Localizing again to a sub-box agrees too (the bisection's use).
        Box sub = b.child(it % 8);
        LocalModel ms = localize(g, m, sub);
        if (m.state == Tri::Maybe) ++partial;
        for (int k = 0; k < 10; ++k) {
          Vec3 p = random_point(rng, b);
          Tri full = g.inside(t.node, p);
          if (full == Tri::Maybe) continue;
          if (m.state == Tri::Maybe) {
            EXPECT_EQ(inside(g, m, p), full);
            // The local tree only keeps surfaces the box test could not decide.
            for (int s : m.surfaces()) EXPECT_EQ(g.surface(s).box_test(b), Tri::Maybe);
          } else {
            EXPECT_EQ(m.state, full) << g.file;
          }
          Vec3 q = random_point(rng, sub);
          Tri fq = g.inside(t.node, q);
          if (fq == Tri::Maybe) continue;
          if (ms.state == Tri::Maybe) { EXPECT_EQ(inside(g, ms, q), fq); }
          else EXPECT_EQ(ms.state, fq);
        }
      }
    }
  }
  EXPECT_GT(partial, 100);
}

TEST(CsgLocalization, SimplifiesToFewSurfaces) {
  Geometry g = parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/p3_cubespheres.geo");
  int root = g.tlos[0].node;
  // Near the corner (0, 0, 25): planes x = 0, y = 0 and the sphere of radius 75.
  LocalModel m = localize(g, g.nodes, root, Box::around(Vec3(0, 0, 25), 1));
  EXPECT_EQ(m.state, Tri::Maybe);
  EXPECT_EQ(m.surfaces().size(), 3u);
  // Between the two spheres, away from the faces: full.
  const Vec3 c(50, 50, 50), diag = Vec3(1, 1, 1).normalized();
  EXPECT_EQ(localize(g, g.nodes, root, Box::around(c + 67 * diag, 1)).state, Tri::Yes);
  // Inside the inner sphere: empty.
  EXPECT_EQ(localize(g, g.nodes, root, Box::around(Vec3(50, 50, 50), 10)).state, Tri::No);
  // A box across the inner sphere only.
  LocalModel s = localize(g, g.nodes, root, Box::around(c + 60 * diag, 1));
  ASSERT_EQ(s.surfaces().size(), 1u);
}

TEST(CsgLocalization, PointClassificationWithTolerance) {
  Geometry g = parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/p3_cubespheres.geo");
  int root = g.tlos[0].node;
  const Vec3 c(50, 50, 50), diag = Vec3(1, 1, 1).normalized();
  EXPECT_EQ(classify(g, root, c + 65 * diag, 1e-6), Tri::Yes);
  EXPECT_EQ(classify(g, root, c, 1e-6), Tri::No);
  EXPECT_EQ(classify(g, root, c + (60 + 1e-8) * diag, 1e-6), Tri::Maybe);
  EXPECT_EQ(classify(g, root, c + (60 + 1e-4) * diag, 1e-6), Tri::Yes);
  EXPECT_EQ(classify(g, root, c + (60 - 1e-4) * diag, 1e-6), Tri::No);
  EXPECT_EQ(classify(g, root, Vec3(100, 40, 50), 1e-6), Tri::No);  // face inside sphere 60
  EXPECT_EQ(classify(g, root, Vec3(100 - 1e-9, 10, 50), 1e-6), Tri::Maybe);
  EXPECT_EQ(classify(g, root, Vec3(120, 50, 50), 1e-6), Tri::No);
}
