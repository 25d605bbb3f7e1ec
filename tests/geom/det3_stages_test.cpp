// The 3x3 determinant's fast exact stages (issue 18): det3_sign's fixed-size
// expansions and 2x2 shortcut, the permanent filter, and orient3d /
// orient3d(PreparedPlane) / orient3d_vectors on lattice points (the lattice
// core's many exactly coplanar calls), all against the independent exact
// reference (exact_ref.h) and the general expansion path.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "exact_ref.h"
#include "geom/exact_arith.h"
#include "geom/predicates.h"

using namespace mg::pred;
using mgtest::ref_orient3d;

namespace {

using M3 = std::array<double, 9>;

// Sign of det of the rows (the reference's orient3d with a = 0).
int ref_det(const M3& m) {
  const double o[3] = {0, 0, 0};
  return ref_orient3d(o, &m[0], &m[3], &m[6]);
}

// The same determinant with the general Expansion type, unscaled (exact for
// these tests' entries: no exponent below -240, so no two-product tail
// underflows): a second opinion beside the reference.
int expansion_det(const M3& m) {
  Expansion r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = Expansion(m[3 * i + j]);
  auto d2 = [](const Expansion& a, const Expansion& b, const Expansion& c, const Expansion& d) {
    return a * d - b * c;
  };
  return (r[0][0] * d2(r[1][1], r[1][2], r[2][1], r[2][2]) -
          r[0][1] * d2(r[1][0], r[1][2], r[2][0], r[2][2]) +
          r[0][2] * d2(r[1][0], r[1][1], r[2][0], r[2][1]))
      .sign();
}

// A double with a random 53-bit significand and binary exponent e.
double full(std::mt19937_64& rng, int e) {
  std::uniform_int_distribution<std::uint64_t> mant(std::uint64_t{1} << 52,
                                                    (std::uint64_t{1} << 53) - 1);
  const double x = std::ldexp(double(mant(rng)), e - 52);
  return rng() & 1 ? x : -x;
}

// Random matrices with entries of mixed exponents inside det3_sign's window,
// some zeroed (to reach every row / column shortcut), made exactly singular
// by a row combination with small integers, then one ulp off.
TEST(Det3Sign, MatchesReferenceOnRandomAndSingular) {
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<int> ex(-180, 200), spread(0, 60), small(-4, 4), pick(0, 8);
  int zeros = 0, shortcut_rows = 0, general = 0, n = 0;
  for (int it = 0; it < 3000; ++it) {
    const int e0 = ex(rng), s = spread(rng);
    M3 m;
    // Rows 0, 1: random; entries on a grid of 2^(e0 - s - 52) so that row 2
    // = a row0 + b row1 stays exact when the spread is small.
    std::uniform_int_distribution<int> de(-s, 0);
    for (int j = 0; j < 6; ++j) m[j] = full(rng, e0 + de(rng));
    const int kind = it % 4;
    if (kind == 0) {  // random third row
      for (int j = 6; j < 9; ++j) m[j] = full(rng, e0 + de(rng));
    } else {  // an integer combination: exactly singular when exact
      for (int j = 0; j < 6; ++j) m[j] = std::ldexp(std::round(std::ldexp(m[j], 20 - e0)), e0 - 20);
      const int a = small(rng), b = small(rng);
      for (int j = 0; j < 3; ++j) m[6 + j] = a * m[j] + b * m[3 + j];
      if (kind == 3) {  // one ulp off
        double& x = m[6 + pick(rng) % 3];
        x = x == 0 ? std::ldexp(1.0, e0 - 40) : std::nextafter(x, (it & 8) ? INFINITY : -INFINITY);
      }
    }
    if (it % 3 == 0) {  // zero some entries: rows or columns with two zeros
      const int z = 1 + pick(rng) % 4;
      for (int k = 0; k < z; ++k) m[pick(rng)] = 0;
    }
    // Which path det3_sign takes (for the counts below).
    bool shortcut = false;
    for (int r = 0; r < 3; ++r) {
      shortcut |= (m[3 * r] == 0) + (m[3 * r + 1] == 0) + (m[3 * r + 2] == 0) >= 2;
      shortcut |= (m[r] == 0) + (m[r + 3] == 0) + (m[r + 6] == 0) >= 2;
    }
    const int want = ref_det(m);
    ASSERT_EQ(det3_sign(m.data()), want) << it;
    ASSERT_EQ(expansion_det(m), want) << it;
    zeros += want == 0;
    shortcut_rows += shortcut;
    general += !shortcut;
    ++n;
  }
  // Not vacuous: exact zeros, both paths.
  EXPECT_GT(zeros, n / 5);
  EXPECT_GT(shortcut_rows, n / 10);
  EXPECT_GT(general, n / 2);
}

// The 2x2 shortcut's branches: products that differ (fl(ps) != fl(qr)),
// products equal as doubles whose exact tails decide, and exact ties; for a
// row and for a column, each sign of the kept entry and cofactor position.
TEST(Det3Sign, TwoByTwoShortcutTies) {
  const double e = 0x1p-52;
  // ps - qr with fl(ps) == fl(qr): (1+e)^2 = 1 + 2e + e^2 against 1 + 2e: +e^2.
  struct Minor {
    double p, s, q, r;
    int sign;
  } minors[] = {
      {1 + e, 1 + e, 1 + 2 * e, 1, 1},   // equal doubles, tail decides: +
      {1 + 2 * e, 1, 1 + e, 1 + e, -1},  // the same swapped: -
      {3, 5, 5, 3, 0},                   // exact tie
      {1 + e, 1 - e, 1, 1, -1},          // 1 - e^2 < 1, fl(1 - e^2) = 1
      {2, 3, 1, 5, 1},                   // plainly different
  };
  for (const Minor& mi : minors) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        for (double x : {0.75, -0.75}) {
          for (int transpose = 0; transpose < 2; ++transpose) {
            // Row r holds only x at column c; the minor fills the rest.
            M3 m{};
            const int r1 = r == 0 ? 1 : 0, r2 = r == 2 ? 1 : 2;
            const int c1 = c == 0 ? 1 : 0, c2 = c == 2 ? 1 : 2;
            auto at = [&](int i, int j) -> double& { return transpose ? m[3 * j + i] : m[3 * i + j]; };
            at(r, c) = x;
            at(r1, c1) = mi.p, at(r2, c2) = mi.s, at(r1, c2) = mi.q, at(r2, c1) = mi.r;
            // The other entries of column c: nonzero, so only line r has two zeros.
            at(r1, c) = 7, at(r2, c) = -9;
            const int want = ref_det(m);
            ASSERT_EQ(want, ((r + c) % 2 ? -1 : 1) * (x > 0 ? 1 : -1) * mi.sign);
            ASSERT_EQ(det3_sign(m.data()), want) << r << c << x << transpose;
          }
        }
      }
    }
  }
  // A zero row (or column) is an exact zero.
  const M3 zr{1, 2, 3, 0, 0, 0, 4, 5, 6}, zc{1, 0, 3, 2, 0, 5, 4, 0, 6};
  EXPECT_EQ(det3_sign(zr.data()), 0);
  EXPECT_EQ(det3_sign(zc.data()), 0);
}

// Outside the window det3_sign declines (2) rather than risk underflow.
TEST(Det3Sign, DeclinesOutsideWindow) {
  M3 m{1, 2, 3, 4, 5, 6, 7, 8, 10};
  ASSERT_EQ(det3_sign(m.data()), ref_det(m));
  for (double bad : {0x1p-241, 0x1p240, -0x1p300, 0x1p-1074, double(INFINITY), double(NAN)}) {
    M3 b = m;
    b[4] = bad;
    EXPECT_EQ(det3_sign(b.data()), 2) << bad;
  }
  M3 edge = m;
  edge[4] = 0x1p-240;  // the window's ends are inside
  edge[0] = 0x1.fffffffffffffp239;
  EXPECT_EQ(det3_sign(edge.data()), ref_det(edge));
}

// The permanent filter: when it decides, it is the exact sign; it decides
// some of the near-degenerate calls that the first filter (50u mx my mz)
// leaves. w = s u + r v exactly, then one coordinate moved by j ulps: the
// determinant is j ulps times a cofactor, a few u mx my mz.
TEST(Det3PermanentFilter, CertainOnlyWhenRight) {
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<int> coord(-1000, 1000), sr(-4, 4), jd(-40, 40), axis(0, 2);
  const double o[3] = {0, 0, 0};
  int decided = 0, n = 0;
  for (int it = 0; it < 20000; ++it) {
    double u[3], v[3], w[3];
    const double s = sr(rng) / 4.0, r = sr(rng) / 4.0;
    for (int k = 0; k < 3; ++k) {
      u[k] = coord(rng), v[k] = coord(rng);
      if (it % 2 && k != 1) u[k] = coord(rng) / 64;  // small entries: a smaller permanent
      w[k] = s * u[k] + r * v[k];
    }
    const int k = axis(rng);
    if (w[k] == 0) w[k] = 1;
    w[k] += jd(rng) * std::ldexp(1.0, std::ilogb(w[k]) - 52);
    const int f = det3_permanent_filter(u, v, w);
    ASSERT_NE(f, 0);
    const int want = ref_orient3d(o, u, v, w);
    if (f != 2) {
      ASSERT_EQ(f, want) << it;
    }
    ASSERT_EQ(orient3d(o, u, v, w), want);
    // The first filter's test, as predicates.cpp evaluates it.
    double m[3];
    for (int q = 0; q < 3; ++q) m[q] = std::max({std::fabs(u[q]), std::fabs(v[q]), std::fabs(w[q])});
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
                       u[2] * (v[0] * w[1] - v[1] * w[0]);
    if (!(std::fabs(det) > 50 * 0x1p-53 * m[0] * m[1] * m[2])) {
      ++n;
      decided += f != 2;
    }
  }
  std::printf("permanent filter: %d of the %d the first filter leaves\n", decided, n);
  EXPECT_GT(n, 1000);
  EXPECT_GT(decided, n / 10);  // it decides some of those
  EXPECT_LT(decided, n);       // and declines some (the exact zeros at least)
}

// Points of a body-centred cubic lattice computed as the lattice core does
// (origin + index * step, each coordinate rounded), at several scales: sets
// on the lattice's planes (axis, face-diagonal, and body-diagonal planes),
// random sets, and one-ulp perturbations. orient3d, the prepared plane and
// orient3d_vectors must all give the reference's sign.
TEST(Det3Stages, LatticePointsMatchReference) {
  std::mt19937_64 rng(20);
  std::uniform_int_distribution<int> idx(-6, 6), pick(0, 7);
  std::uniform_real_distribution<double> u(-1, 1);
  long long zeros = 0, exact_n = 0, declined = 0, vectors_n = 0, n = 0;
  for (int scale : {0, -150, 150, -200, 200, -400, 400}) {
    for (int it = 0; it < 600; ++it) {
      double o[3], f = std::ldexp(1.2 * (1 + 0.3 * u(rng)), scale);
      for (double& x : o) x = std::ldexp(50 * u(rng), scale);
      // Lattice point: corners at integer, centres at half-integer indices.
      auto pt = [&](int i, int j, int k, bool centre, double* p) {
        const double h = centre ? 0.5 : 0;
        p[0] = o[0] + (i + h) * f, p[1] = o[1] + (j + h) * f, p[2] = o[2] + (k + h) * f;
      };
      double P[4][3];
      const int plane = pick(rng);
      for (int q = 0; q < 4; ++q) {
        int i = idx(rng), j = idx(rng), k = idx(rng);
        bool centre = false;
        switch (plane) {
          case 0: k = 2; break;               // z = const (corners)
          case 1: j = i + 1; break;           // x - y = const
          case 2: k = -j; break;              // y + z = const
          case 3: i = j + k; break;           // x - y - z = const
          case 4: centre = q % 2; j = 3 - i - centre; break;  // x + y = const, mixed
          case 5: centre = q == 3; j = i; break;              // x = y, one centre
          default: centre = pick(rng) % 2; break;  // random lattice points
        }
        pt(i, j, k, centre, P[q]);
      }
      if (it % 4 == 3) {  // one ulp off
        double& x = P[it % 3 + 1][pick(rng) % 3];
        x = std::nextafter(x, pick(rng) % 2 ? INFINITY : -INFINITY);
      }
      const int want = ref_orient3d(P[0], P[1], P[2], P[3]);
      ASSERT_EQ(orient3d(P[0], P[1], P[2], P[3]), want) << scale << " " << it;
      PreparedPlane pl;
      prepare_plane(P[0], P[1], P[2], pl);
      ASSERT_EQ(orient3d(pl, P[3]), want) << scale << " " << it;
      // orient3d_vectors(t, p, t, q, t, r) = det[p-t, q-t, r-t] =
      // orient3d(t, p, q, r), with each point as the common tail.
      for (int t = 0; t < 4; ++t) {
        const double* T = P[t];
        const double* R[3];
        for (int q = 0, k = 0; q < 4; ++q)
          if (q != t) R[k++] = P[q];
        ASSERT_EQ(orient3d_vectors(T, R[0], T, R[1], T, R[2]), ref_orient3d(T, R[0], R[1], R[2]));
      }
      // Distinct tails: det[P1-P0, P3-P2, P2-P1]; when those differences are
      // exact it is orient3d(0, P1-P0, P3-P2, P2-P1) of the reference.
      {
        double e[3][3];
        bool ex = true;
        const int from[3] = {0, 2, 1}, to[3] = {1, 3, 2};
        for (int q = 0; q < 3; ++q) {
          for (int k = 0; k < 3; ++k) {
            const double a0 = P[from[q]][k], a1 = P[to[q]][k], x = a1 - a0;
            ex &= x + a0 == a1 && a1 - x == a0;
            e[q][k] = x;
          }
        }
        if (ex) {
          const double zero[3] = {0, 0, 0};
          ASSERT_EQ(orient3d_vectors(P[0], P[1], P[2], P[3], P[1], P[2]),
                    ref_orient3d(zero, e[0], e[1], e[2]))
              << scale << " " << it;
          ++vectors_n;
        }
      }
      // det3_sign itself on the differences when they are exact: it must
      // decide inside its window (|x| in [2^-240, 2^240)) and decline outside.
      M3 m;
      bool exact = true;
      for (int q = 0; q < 3; ++q) {
        for (int k = 0; k < 3; ++k) {
          const double x = P[q + 1][k] - P[0][k];
          exact &= x + P[0][k] == P[q + 1][k] && P[q + 1][k] - x == P[0][k];
          m[3 * q + k] = x;
        }
      }
      const bool window = std::all_of(m.begin(), m.end(), [](double x) {
        return x == 0 || (std::fabs(x) >= 0x1p-240 && std::fabs(x) < 0x1p240);
      });
      if (exact) {
        ++exact_n;
        if (window) {
          ASSERT_EQ(det3_sign(m.data()), want) << scale << " " << it;
        } else {
          ASSERT_EQ(det3_sign(m.data()), 2);
          ++declined;
        }
      }
      zeros += want == 0;
      ++n;
    }
  }
  std::printf("lattice: %lld exact zeros, %lld exact differences of %lld\n", zeros, exact_n, n);
  EXPECT_GT(zeros, n / 8);  // the lattice planes give exact zeros
  EXPECT_GT(exact_n, n / 2);
  EXPECT_GT(declined, 100);  // the scales 2^+-400 are outside the window
  EXPECT_GT(vectors_n, n / 2);
}

}  // namespace
