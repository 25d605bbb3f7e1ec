// Predicates against an independent exact reference (exact_ref.h).
#include "geom/predicates.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "exact_ref.h"

using namespace mg::pred;
using mgtest::ref_incircle;
using mgtest::ref_insphere;
using mgtest::ref_orient2d;
using mgtest::ref_orient3d;

namespace {

using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

// Grid coordinate: integer in [-2^20, 2^20] times 2^-20 (an exact binary
// fraction), scaled by 2^scale.
double grid(std::mt19937_64& rng, int scale = 0, int range = 1 << 20) {
  std::uniform_int_distribution<int> d(-range, range);
  return std::ldexp(d(rng), scale - 20);
}

TEST(Predicates, SignConventions) {
  const double a[2] = {0, 0}, b[2] = {1, 0}, c[2] = {0, 1};
  EXPECT_EQ(orient2d(a, b, c), 1);
  EXPECT_EQ(orient2d(a, c, b), -1);
  EXPECT_EQ(orient2d(a, b, b), 0);
  const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  const double mz[3] = {0, 0, -1};
  EXPECT_EQ(orient3d(o, x, y, z), 1);
  EXPECT_EQ(orient3d(o, x, y, mz), -1);
  EXPECT_EQ(orient3d(o, y, x, z), -1);
  // incircle: ccw unit-circle triangle, centre inside, far point outside.
  const double p[2] = {1, 0}, q[2] = {0, 1}, r[2] = {-1, 0}, in[2] = {0, 0.5},
               out[2] = {3, 3}, on[2] = {0, -1};
  EXPECT_EQ(incircle(p, q, r, in), 1);
  EXPECT_EQ(incircle(p, q, r, out), -1);
  EXPECT_EQ(incircle(p, q, r, on), 0);
  EXPECT_EQ(incircle(q, p, r, in), -1);  // clockwise flips
  // insphere: positively oriented unit tetrahedron, circumcentre (.5,.5,.5).
  const double ctr[3] = {0.5, 0.5, 0.5}, far[3] = {5, 5, 5}, vtx[3] = {1, 1, 1};
  ASSERT_EQ(orient3d(o, x, y, z), 1);
  EXPECT_EQ(insphere(o, x, y, z, ctr), 1);
  EXPECT_EQ(insphere(o, x, y, z, far), -1);
  EXPECT_EQ(insphere(o, x, y, z, vtx), 0);  // (1,1,1) is on that sphere
  EXPECT_EQ(insphere(o, y, x, z, ctr), -1);
  // orient3d_vectors is det[a1-a0, b1-b0, c1-c0].
  EXPECT_EQ(orient3d_vectors(o, x, o, y, o, z), 1);
  EXPECT_EQ(orient3d_vectors(x, o, o, y, o, z), -1);
}

// Exactly collinear / coplanar points on binary-fraction grids at several
// exponent scales, and one grid step off the line or plane.
TEST(Predicates, GridDegenerateMatchesExact) {
  std::mt19937_64 rng(1);
  int zeros = 0;
  for (int scale : {0, -500, 500, -1000, 1000, -1060}) {
    for (int it = 0; it < 300; ++it) {
      // 2D: c = a + j*d, b = a + i*d (exact for these small multipliers).
      std::uniform_int_distribution<int> m(-8, 8);
      int sc = scale == -1060 ? -1040 : scale;  // keep the 2^20 grid representable
      P2 a{grid(rng, sc), grid(rng, sc)};
      P2 d{std::ldexp(m(rng), sc - 20), std::ldexp(m(rng), sc - 20)};
      int i = m(rng), j = m(rng);
      P2 b{a[0] + i * d[0], a[1] + i * d[1]};
      P2 c{a[0] + j * d[0], a[1] + j * d[1]};
      EXPECT_EQ(orient2d(a.data(), b.data(), c.data()), 0);
      zeros += ref_orient2d(a.data(), b.data(), c.data()) == 0;
      for (int k = 0; k < 2; ++k) {
        P2 c2 = c;
        c2[k] += std::ldexp(it % 2 ? 1.0 : -1.0, sc - 20);
        EXPECT_EQ(orient2d(a.data(), b.data(), c2.data()),
                  ref_orient2d(a.data(), b.data(), c2.data()));
      }
      // 3D: d = a + i*u + j*v on the plane through a, a+u, a+v.
      P3 a3{grid(rng, sc), grid(rng, sc), grid(rng, sc)}, u, v, b3, c3, d3;
      for (int k = 0; k < 3; ++k) {
        u[k] = std::ldexp(m(rng), sc - 20);
        v[k] = std::ldexp(m(rng), sc - 20);
        b3[k] = a3[k] + u[k];
        c3[k] = a3[k] + v[k];
        d3[k] = a3[k] + i * u[k] + j * v[k];
      }
      EXPECT_EQ(orient3d(a3.data(), b3.data(), c3.data(), d3.data()), 0);
      EXPECT_EQ(ref_orient3d(a3.data(), b3.data(), c3.data(), d3.data()), 0);
      P3 e3 = d3;
      e3[it % 3] += std::ldexp(it % 2 ? 1.0 : -1.0, sc - 20);
      EXPECT_EQ(orient3d(a3.data(), b3.data(), c3.data(), e3.data()),
                ref_orient3d(a3.data(), b3.data(), c3.data(), e3.data()));
    }
  }
  EXPECT_EQ(zeros, 6 * 300);  // the reference agrees these are exactly collinear
}

// Exactly collinear points whose differences are exact but whose products
// are not (b - a = q (p, r), c - a = s (p, r) with 25-bit integers, products
// ~2^100): the filter's exact-zero shortcut must say 0, and points one ulp
// off the line, or with inexact differences (fractional base), must match the
// exact reference. Scales down to products that underflow.
TEST(Predicates, CollinearInexactProductsMatchExact) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long> big(-(1L << 25), 1L << 25);
  std::uniform_real_distribution<double> frac(-1.0, 1.0);
  int zeros = 0, n = 0;
  for (int scale : {0, -300, 300, -1000, -1040}) {
    for (int it = 0; it < 400; ++it) {
      double p = double(big(rng)), r = double(big(rng)), q = double(big(rng)),
             t = double(big(rng));
      P2 a{double(big(rng) >> 5), double(big(rng) >> 5)};
      P2 b{a[0] + q * p, a[1] + q * r}, c{a[0] + t * p, a[1] + t * r};
      for (P2* v : {&a, &b, &c})
        for (double& x : *v) x = std::ldexp(x, scale);
      ++n;
      EXPECT_EQ(orient2d(a.data(), b.data(), c.data()), 0);
      EXPECT_EQ(orient2d(b.data(), c.data(), a.data()), 0);
      zeros += ref_orient2d(a.data(), b.data(), c.data()) == 0;
      for (int k = 0; k < 2; ++k) {
        P2 c2 = c;
        c2[k] = std::nextafter(c2[k], it % 2 ? INFINITY : -INFINITY);
        EXPECT_EQ(orient2d(a.data(), b.data(), c2.data()),
                  ref_orient2d(a.data(), b.data(), c2.data()));
        EXPECT_EQ(orient2d(c2.data(), a.data(), b.data()),
                  ref_orient2d(c2.data(), a.data(), b.data()));
      }
      // Fractional base: the differences round; near-collinear either way.
      P2 af{a[0] + std::ldexp(frac(rng), scale), a[1] + std::ldexp(frac(rng), scale)};
      EXPECT_EQ(orient2d(af.data(), b.data(), c.data()),
                ref_orient2d(af.data(), b.data(), c.data()));
    }
  }
  EXPECT_EQ(zeros, n);  // the reference agrees these are exactly collinear
}

// Coordinates spanning more than 2^250 (forces the big-float stage),
// subnormals, and magnitudes whose differences overflow double.
TEST(Predicates, ExtremeExponentsMatchExact) {
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> pick(0, 5);
  auto coord = [&]() {
    switch (pick(rng)) {
      case 0: return grid(rng, 0, 4);
      case 1: return grid(rng, -1000, 4);
      case 2: return grid(rng, 1000, 4);
      case 3: return std::ldexp(double(grid(rng, 20, 3)), -1074);  // subnormal
      case 4: return 0.0;
      default: return grid(rng, 1023, 1 << 20);  // up to 2^1023
    }
  };
  for (int it = 0; it < 400; ++it) {
    P2 a{coord(), coord()}, b{coord(), coord()}, c{coord(), coord()}, d{coord(), coord()};
    ASSERT_EQ(orient2d(a.data(), b.data(), c.data()), ref_orient2d(a.data(), b.data(), c.data()));
    ASSERT_EQ(incircle(a.data(), b.data(), c.data(), d.data()),
              ref_incircle(a.data(), b.data(), c.data(), d.data()));
    P3 p[5];
    for (auto& q : p) q = {coord(), coord(), coord()};
    ASSERT_EQ(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()),
              ref_orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()));
    if (it % 8 == 0) {
      ASSERT_EQ(insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data()),
                ref_insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                             p[4].data()));
    }
  }
  // A hand-made case with a subnormal difference: exactly collinear.
  const double a[2] = {0, 0}, b[2] = {0x1p-1074, 0x1p-1074}, c[2] = {0x1p1000, 0x1p1000};
  EXPECT_EQ(orient2d(a, b, c), 0);
  const double c2[2] = {0x1p1000, 0x1.0000000000001p1000};
  EXPECT_EQ(orient2d(a, b, c2), 1);
  const double big[2] = {-0x1.fffffffffffffp1023, 0x1.fffffffffffffp1023};
  EXPECT_EQ(orient2d(big, a, b), ref_orient2d(big, a, b));
}

// Cocircular and cospherical integer points (scaled to binary fractions and
// translated on the grid), and grid-step perturbations of them.
TEST(Predicates, InCircleInSphereGrid) {
  std::mt19937_64 rng(3);
  const int circ[][2] = {{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0},
                         {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const int sph[][3] = {{3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {2, 2, 1}, {1, 2, 2},
                        {2, 1, 2}, {-2, 2, 1}, {2, -1, -2}, {-1, -2, 2}, {0, -3, 0}};
  std::uniform_int_distribution<int> ci(0, 11), si(0, 9);
  for (int it = 0; it < 400; ++it) {
    int sc = (it % 3 - 1) * 600;  // scales 2^-600, 1, 2^600
    double h = std::ldexp(1.0, sc - 10);
    P2 t{grid(rng, sc), grid(rng, sc)};
    P2 q[4];
    for (auto& p : q) {
      int k = ci(rng);
      p = {t[0] + circ[k][0] * h, t[1] + circ[k][1] * h};
    }
    EXPECT_EQ(incircle(q[0].data(), q[1].data(), q[2].data(), q[3].data()), 0);
    q[3][it % 2] += std::ldexp(1.0, sc - 20);
    EXPECT_EQ(incircle(q[0].data(), q[1].data(), q[2].data(), q[3].data()),
              ref_incircle(q[0].data(), q[1].data(), q[2].data(), q[3].data()));
    P3 t3{grid(rng, sc), grid(rng, sc), grid(rng, sc)};
    P3 s[5];
    for (auto& p : s) {
      int k = si(rng);
      p = {t3[0] + sph[k][0] * h, t3[1] + sph[k][1] * h, t3[2] + sph[k][2] * h};
    }
    EXPECT_EQ(insphere(s[0].data(), s[1].data(), s[2].data(), s[3].data(), s[4].data()), 0);
    s[4][it % 3] += std::ldexp(it % 2 ? 1.0 : -1.0, sc - 20);
    EXPECT_EQ(insphere(s[0].data(), s[1].data(), s[2].data(), s[3].data(), s[4].data()),
              ref_insphere(s[0].data(), s[1].data(), s[2].data(), s[3].data(), s[4].data()));
  }
}

// Generic random inputs (the filter path) agree with the reference too.
TEST(Predicates, RandomMatchesExact) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int it = 0; it < 2000; ++it) {
    P3 p[5];
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    ASSERT_EQ(orient2d(p[0].data(), p[1].data(), p[2].data()),
              ref_orient2d(p[0].data(), p[1].data(), p[2].data()));
    ASSERT_EQ(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()),
              ref_orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()));
    ASSERT_EQ(incircle(p[0].data(), p[1].data(), p[2].data(), p[3].data()),
              ref_incircle(p[0].data(), p[1].data(), p[2].data(), p[3].data()));
    if (it % 4 == 0) {
      ASSERT_EQ(insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data()),
                ref_insphere(p[0].data(), p[1].data(), p[2].data(), p[3].data(),
                             p[4].data()));
    }
  }
}

// Near-degenerate inputs where naive double evaluation gets signs wrong.
TEST(Predicates, NearDegenerateBeatsNaive) {
  // Kettner et al.'s classic: p = (0.5 + x ulp, 0.5 + y ulp) against the line
  // through (12,12) and (24,24).
  const double q[2] = {12, 12}, r[2] = {24, 24};
  int naive_wrong = 0, ours_wrong = 0, cases = 0;
  for (int x = 0; x < 64; ++x) {
    for (int y = 0; y < 64; ++y) {
      const double p[2] = {0.5 + x * 0x1p-53, 0.5 + y * 0x1p-53};
      int ref = ref_orient2d(p, q, r);
      naive_wrong += orient2d_naive(p, q, r) != ref;
      ours_wrong += orient2d(p, q, r) != ref;
      ++cases;
    }
  }
  EXPECT_GT(naive_wrong, 0) << "of " << cases;
  EXPECT_EQ(ours_wrong, 0);

  // 3D analogue: p near the plane x = y spanned by the line x = y = 12t and
  // the point (0,0,7).
  const double b3[3] = {12, 12, 0}, c3[3] = {24, 24, 0}, d3[3] = {0, 0, 7};
  naive_wrong = ours_wrong = 0;
  for (int x = 0; x < 64; ++x) {
    for (int y = 0; y < 64; ++y) {
      const double p[3] = {0.5 + x * 0x1p-53, 0.5 + y * 0x1p-53, 0.5 + (x + y) * 0x1p-53};
      int ref = ref_orient3d(p, b3, c3, d3);
      naive_wrong += orient3d_naive(p, b3, c3, d3) != ref;
      ours_wrong += orient3d(p, b3, c3, d3) != ref;
    }
  }
  EXPECT_GT(naive_wrong, 0);
  EXPECT_EQ(ours_wrong, 0);
}

// Random near-degenerate inputs: the last point is a rounded affine
// combination of the others, so it lies within rounding error of the line or
// plane, and the naive sign is often wrong.
TEST(Predicates, RandomNearDegenerateBeatsNaive) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1000), t(0, 1);
  int naive2 = 0, ours2 = 0, naive3 = 0, ours3 = 0;
  for (int it = 0; it < 2000; ++it) {
    P3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)}, d;
    double s = t(rng), r = t(rng);
    P2 c2{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
    int ref2 = ref_orient2d(a.data(), b.data(), c2.data());
    naive2 += orient2d_naive(a.data(), b.data(), c2.data()) != ref2;
    ours2 += orient2d(a.data(), b.data(), c2.data()) != ref2;
    for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + r * (c[k] - a[k]);
    int ref3 = ref_orient3d(a.data(), b.data(), c.data(), d.data());
    naive3 += orient3d_naive(a.data(), b.data(), c.data(), d.data()) != ref3;
    ours3 += orient3d(a.data(), b.data(), c.data(), d.data()) != ref3;
  }
  EXPECT_GT(naive2, 0);
  EXPECT_GT(naive3, 0);
  EXPECT_EQ(ours2, 0);
  EXPECT_EQ(ours3, 0);
  std::printf("naive wrong: orient2d %d/2000, orient3d %d/2000\n", naive2, naive3);
}

// Near-cocircular / near-cospherical queries (points around (0.5, 0.5[, 0.5])
// on a circle / sphere of radius 6 centred at (6.5, 0.5[, 0.5])).
TEST(Predicates, NearCocircularBeatsNaive) {
  auto naive_incircle = [](const double* a, const double* b, const double* c,
                           const double* d) {
    double ax = a[0] - d[0], ay = a[1] - d[1], bx = b[0] - d[0], by = b[1] - d[1];
    double cx = c[0] - d[0], cy = c[1] - d[1];
    double v = (ax * ax + ay * ay) * (bx * cy - by * cx) +
               (bx * bx + by * by) * (cx * ay - cy * ax) +
               (cx * cx + cy * cy) * (ax * by - ay * bx);
    return (v > 0) - (v < 0);
  };
  const double a[2] = {12.5, 0.5}, b[2] = {6.5, 6.5}, c[2] = {6.5, -5.5};
  const double a3[3] = {12.5, 0.5, 0.5}, b3[3] = {6.5, 6.5, 0.5}, c3[3] = {6.5, 0.5, 6.5},
               d3[3] = {6.5, -5.5, 0.5};
  int naive_wrong = 0, ours_wrong = 0, sphere_wrong = 0, zeros = 0;
  for (int x = -16; x < 16; ++x) {
    for (int y = -16; y < 16; ++y) {
      const double d[2] = {0.5 + x * 0x1p-53, 0.5 + y * 0x1p-53};
      int ref = ref_incircle(a, b, c, d);
      zeros += ref == 0;
      naive_wrong += naive_incircle(a, b, c, d) != ref;
      ours_wrong += incircle(a, b, c, d) != ref;
      const double e[3] = {0.5 + x * 0x1p-53, 0.5 + y * 0x1p-53, 0.5 + (x - y) * 0x1p-54};
      sphere_wrong += insphere(a3, b3, c3, d3, e) != ref_insphere(a3, b3, c3, d3, e);
    }
  }
  EXPECT_GT(naive_wrong, 0);
  EXPECT_GT(zeros, 0);  // (0.5, 0.5) itself is on the circle
  EXPECT_EQ(ours_wrong, 0);
  EXPECT_EQ(sphere_wrong, 0);
}

// ---- Simulation of Simplicity ----------------------------------------------

// Independent symbolic evaluation: the homogeneous determinant det[[P_i, 1]]
// with entries x_{i,j} + eps^(2^(r_i*D - j)) (r_i = rank of the index, 1-based),
// expanded by Leibniz as a polynomial in eps; the sign of its lowest nonzero
// coefficient. Small integer coordinates, so __int128 coefficients suffice.
using Poly = std::map<long, __int128>;

Poly mul(const Poly& a, const Poly& b) {
  Poly r;
  for (auto& [ea, ca] : a)
    for (auto& [eb, cb] : b) r[ea + eb] += ca * cb;
  return r;
}

int symbolic_sign(const std::vector<std::vector<double>>& pts, const std::vector<long>& idx) {
  const int n = static_cast<int>(pts.size()), dim = n - 1;
  std::vector<int> rank(n, 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) rank[i] += idx[j] < idx[i];
  std::vector<std::vector<Poly>> m(n, std::vector<Poly>(n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < dim; ++j) {
      m[i][j][0] += static_cast<__int128>(pts[i][j]);
      m[i][j][1L << (rank[i] * dim - (j + 1))] += 1;
    }
    m[i][dim][0] = 1;
  }
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[i] = i;
  Poly sum;
  do {
    int inv = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) inv += perm[i] > perm[j];
    Poly t{{0, inv % 2 ? -1 : 1}};
    for (int i = 0; i < n; ++i) t = mul(t, m[i][perm[i]]);
    for (auto& [e, c] : t) sum[e] += c;
  } while (std::next_permutation(perm.begin(), perm.end()));
  for (auto& [e, c] : sum)
    if (c != 0) return c > 0 ? 1 : -1;
  return 0;
}

TEST(PredicatesSoS, MatchesSymbolicExpansionNeverZeroAntisymmetric) {
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> coord(0, 2);  // tiny grid: many ties
  std::uniform_int_distribution<long> index(0, 1000);
  int zero_cases = 0;
  for (int it = 0; it < 3000; ++it) {
    double p[4][3];
    long id[4];
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 3; ++k) p[i][k] = coord(rng);
      bool dup;
      do {
        id[i] = index(rng);
        dup = false;
        for (int j = 0; j < i; ++j) dup |= id[j] == id[i];
      } while (dup);
    }
    // 2D on the first three points' (x, y).
    int s2 = orient2d_sos(p[0], p[1], p[2], id[0], id[1], id[2]);
    ASSERT_NE(s2, 0);
    ASSERT_EQ(s2, symbolic_sign({{p[0][0], p[0][1]}, {p[1][0], p[1][1]}, {p[2][0], p[2][1]}},
                                {id[0], id[1], id[2]}));
    ASSERT_EQ(orient2d_sos(p[1], p[0], p[2], id[1], id[0], id[2]), -s2);
    ASSERT_EQ(orient2d_sos(p[0], p[2], p[1], id[0], id[2], id[1]), -s2);
    if (orient2d(p[0], p[1], p[2]) != 0) {
      ASSERT_EQ(s2, orient2d(p[0], p[1], p[2]));
    }
    // 3D.
    int s3 = orient3d_sos(p[0], p[1], p[2], p[3], id[0], id[1], id[2], id[3]);
    zero_cases += orient3d(p[0], p[1], p[2], p[3]) == 0;
    ASSERT_NE(s3, 0);
    ASSERT_EQ(s3, -symbolic_sign({{p[0][0], p[0][1], p[0][2]},
                                  {p[1][0], p[1][1], p[1][2]},
                                  {p[2][0], p[2][1], p[2][2]},
                                  {p[3][0], p[3][1], p[3][2]}},
                                 {id[0], id[1], id[2], id[3]}));
    ASSERT_EQ(orient3d_sos(p[1], p[0], p[2], p[3], id[1], id[0], id[2], id[3]), -s3);
    ASSERT_EQ(orient3d_sos(p[0], p[1], p[3], p[2], id[0], id[1], id[3], id[2]), -s3);
    ASSERT_EQ(orient3d_sos(p[3], p[1], p[2], p[0], id[3], id[1], id[2], id[0]), -s3);
    if (orient3d(p[0], p[1], p[2], p[3]) != 0) {
      ASSERT_EQ(s3, orient3d(p[0], p[1], p[2], p[3]));
    }
  }
  EXPECT_GT(zero_cases, 500);  // the tie-breaking was really exercised
}

// Even fully coincident points get a nonzero, permutation-consistent sign.
TEST(PredicatesSoS, AllCoincidentPoints) {
  const double p[3] = {0.25, 0.25, 0.25};
  long ids[4] = {7, 3, 11, 5};
  int s = orient3d_sos(p, p, p, p, ids[0], ids[1], ids[2], ids[3]);
  EXPECT_NE(s, 0);
  // (7,3,11,5) has 3 inversions: an odd permutation of the sorted order.
  int sorted = orient3d_sos(p, p, p, p, 3, 5, 7, 11);
  EXPECT_EQ(s, -sorted);
  EXPECT_EQ(orient2d_sos(p, p, p, 1, 2, 3), -orient2d_sos(p, p, p, 2, 1, 3));
}

}  // namespace

// Repeated points (the shortcut past the filter): orient3d with any two equal
// points, and orient3d_vectors with a zero vector or two vectors on one pair
// of points, are exactly 0; nearby distinct points still match the reference.
TEST(Predicates, RepeatedPointsAreExactZeros) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int it = 0; it < 2000; ++it) {
    P3 p[4];
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    const int i = it % 4, j = (i + 1 + (it / 4) % 3) % 4;
    p[j] = p[i];
    ASSERT_EQ(orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data()), 0);
    P3 q = p[j];
    q[it % 3] = std::nextafter(q[it % 3], 2.0);  // one ulp away: not repeated
    const double* r[4] = {p[0].data(), p[1].data(), p[2].data(), p[3].data()};
    r[j] = q.data();
    ASSERT_EQ(orient3d(r[0], r[1], r[2], r[3]), ref_orient3d(r[0], r[1], r[2], r[3]));
    // det[a1-a0, b1-b0, c1-c0] = orient3d(0, a1-a0, ...) when the differences
    // are exact; here: a shared edge, in either direction, and a zero vector.
    const double *a = p[0].data(), *b = p[1].data(), *c = p[2].data(), *d = p[3].data();
    ASSERT_EQ(orient3d_vectors(a, c, a, c, b, d), 0);
    ASSERT_EQ(orient3d_vectors(a, c, b, d, c, a), 0);
    ASSERT_EQ(orient3d_vectors(a, b, d, d, c, a), 0);
    const double o[3] = {0, 0, 0};
    ASSERT_EQ(orient3d_vectors(o, a, o, b, o, c), ref_orient3d(o, a, b, c));
  }
}

namespace {
// orient3d against a prepared plane (a, b, c) gives orient3d(a, b, c, d) and
// the exact reference's sign, for every kind of d: random, exactly coplanar
// (grid points in the plane), one grid step off it, a corner of the plane's
// triangle, and coordinates of extreme exponents.
TEST(Predicates, PreparedPlaneMatchesOrient3d) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, 4), small(-3, 3);
  long long zeros = 0, checked = 0;
  for (int it = 0; it < 3000; ++it) {
    P3 a, b, c;
    const int scale = it % 5 == 4 ? 900 * (it % 2 ? 1 : -1) : 0;
    for (int k = 0; k < 3; ++k) {
      a[k] = grid(rng, scale, 64);
      b[k] = grid(rng, scale, 64);
      c[k] = grid(rng, scale, 64);
    }
    PreparedPlane pl;
    prepare_plane(a.data(), b.data(), c.data(), pl);
    for (int j = 0; j < 20; ++j) {
      P3 d;
      switch (pick(rng)) {
        case 0:  // random
          for (int k = 0; k < 3; ++k) d[k] = std::ldexp(u(rng), scale);
          break;
        case 1:  // a + s (b - a) + t (c - a), s, t small integers: coplanar
        case 2: {
          const int s = small(rng), t = small(rng);
          for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
          break;
        }
        case 3: {  // coplanar, then one ulp off in one coordinate
          const int s = small(rng), t = small(rng);
          for (int k = 0; k < 3; ++k) d[k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
          d[j % 3] = std::nextafter(d[j % 3], 1e308);
          break;
        }
        default:  // a corner
          d = j % 3 == 0 ? a : j % 3 == 1 ? b : c;
      }
      const int want = orient3d(a.data(), b.data(), c.data(), d.data());
      ASSERT_EQ(orient3d(pl, d.data()), want) << it << " " << j;
      ASSERT_EQ(want, ref_orient3d(a.data(), b.data(), c.data(), d.data()));
      zeros += want == 0;
      ++checked;
    }
  }
  // The exactly coplanar cases must have happened (the test is not vacuous).
  EXPECT_GT(zeros, checked / 5);
}
}  // namespace
