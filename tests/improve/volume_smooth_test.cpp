// The 3D smoothing steps one pass at a time (issue 6, section 7): the
// Gauss-Seidel pass lowers err, the Jacobi pass too, polishing never lowers
// the worst measure, fixed points stay, nothing inverts; the element-wise
// gradient matches differences of err.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "improve/volume_smooth.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

constexpr int kN = 5;
const double kH = 1.0 / kN;

VolumeData lattice_data(unsigned seed = 4) {
  return volume_data(test::with_flat_tets(test::perturbed(test::kuhn_lattice(kN), 0.35 * kH, seed), 15, 0.9, seed));
}

bool all_positive(const VolumeData& d) {
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)] && !positive(d, d.t(t))) return false;
  return true;
}

double worst(const VolumeData& d, TetMeasure m) {
  double lo = 1e300;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)]) lo = std::min(lo, tet_measure(d, d.t(t), m));
  return lo;
}

void expect_fixed_kept(const VolumeData& before, const VolumeData& after) {
  for (Index p = 0; p < before.num_points(); ++p) {
    if (!before.fixed[size_t(p)]) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(after.p(p)[k], before.p(p)[k]);
  }
}

TEST(VolumeSmooth, GradientMatchesDifferences) {
  const VolumeData d = lattice_data();
  const std::vector<double> h(size_t(d.num_points()), kH);
  const VolumeFunctionalOptions fo{2.0, 0.7};
  std::vector<Index> nb;
  int checked = 0;
  for (Index p = 0; p < d.num_points() && checked < 20; ++p) {
    if (d.fixed[size_t(p)]) continue;
    neighbours(d, p, nb);
    const double* q = d.p(p);
    double g[3];
    const double f = star_functional(d, nb, h, fo, p, q, g);
    ASSERT_TRUE(std::isfinite(f));
    for (int k = 0; k < 3; ++k) {
      const double e = 1e-7;
      double qp[3] = {q[0], q[1], q[2]}, qm[3] = {q[0], q[1], q[2]};
      qp[k] += e, qm[k] -= e;
      const double fd = (star_functional(d, nb, h, fo, p, qp, nullptr) - star_functional(d, nb, h, fo, p, qm, nullptr)) / (2 * e);
      EXPECT_NEAR(g[k], fd, 1e-5 * (std::abs(fd) + std::abs(f))) << p << " " << k;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

// The Gauss-Seidel visit's precomputed star gives star_functional's bits
// (value and gradient), at the point's place, near it, and where a tet of
// its star is inverted (+inf); neighbours are distinct and increasing.
TEST(VolumeSmooth, StarTermsGiveStarFunctionalBits) {
  const VolumeData d = lattice_data();
  std::vector<double> h(size_t(d.num_points()));
  for (size_t i = 0; i < h.size(); ++i) h[i] = kH * (1.0 + 0.01 * double(i % 7));
  std::vector<Index> nb;
  StarTerms st;
  int checked = 0, infinite = 0;
  for (const VolumeFunctionalOptions fo : {VolumeFunctionalOptions{1.0, 0.3}, VolumeFunctionalOptions{2.0, 0.0}}) {
    for (Index p = 0; p < d.num_points(); ++p) {
      if (d.fixed[size_t(p)]) continue;
      neighbours(d, p, nb);
      ASSERT_FALSE(nb.empty());
      for (size_t i = 1; i < nb.size(); ++i) ASSERT_LT(nb[i - 1], nb[i]);
      for (Index t : d.star[size_t(p)])
        for (Index v : d.t(t)) ASSERT_TRUE(v == p || std::binary_search(nb.begin(), nb.end(), v));
      st.build(d, nb, h, fo, p);
      for (double s : {0.0, 1e-6, 0.05, 0.9}) {
        const double q[3] = {d.p(p)[0] + s * kH, d.p(p)[1] - 0.5 * s * kH, d.p(p)[2] + 0.3 * s * kH};
        // Four places at once: each as eval gives it, or false if one is not finite.
        double q4[4][3], f4[4], g4[4][3];
        for (int j = 0; j < 4; ++j)
          for (int k = 0; k < 3; ++k) q4[j][k] = q[k] + (j == k + 1 ? 1e-6 * kH : 0.0);
        bool finite = true;
        for (int j = 0; j < 4; ++j) finite = finite && std::isfinite(st.eval(q4[j], nullptr));
        ASSERT_EQ(st.eval4(q4, f4, g4), finite) << p << " " << s;
        for (int j = 0; j < 4 && finite; ++j) {
          double g[3];
          const double f = st.eval(q4[j], g);
          EXPECT_EQ(std::memcmp(&f, &f4[j], sizeof f), 0) << p << " " << s << " " << j;
          EXPECT_EQ(std::memcmp(g, g4[j], sizeof g), 0) << p << " " << s << " " << j;
        }
        double g1[3], g2[3];
        const double f1 = star_functional(d, nb, h, fo, p, q, g1), f2 = st.eval(q, g2);
        EXPECT_EQ(std::memcmp(&f1, &f2, sizeof f1), 0) << p << " " << s;
        EXPECT_EQ(star_functional(d, nb, h, fo, p, q, nullptr), st.eval(q, nullptr)) << p << " " << s;
        if (std::isfinite(f1)) {
          EXPECT_EQ(std::memcmp(g1, g2, sizeof g1), 0) << p << " " << s;
          ++checked;
        } else {
          ++infinite;
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(infinite, 0);
}

TEST(VolumeSmooth, GaussSeidelPassLowersErr) {
  VolumeData d = lattice_data();
  const VolumeData before = d;
  const std::vector<double> h(size_t(d.num_points()), kH);
  VolumeSmoothOptions o;
  const double e0 = total_functional(d, h, o.functional);
  const long long moved = smooth_gauss_seidel(d, h, o);
  EXPECT_GT(moved, 0);
  EXPECT_LT(total_functional(d, h, o.functional), e0);
  EXPECT_TRUE(all_positive(d));
  expect_fixed_kept(before, d);
}

TEST(VolumeSmooth, JacobiPassLowersErrAndBacksOff) {
  for (double damping : {0.5, 5.0, 50.0}) {  // the large ones must back off
    VolumeData d = volume_data(test::perturbed(test::kuhn_lattice(kN), 0.35 * kH));
    const VolumeData before = d;
    const std::vector<double> h(size_t(d.num_points()), kH);
    VolumeSmoothOptions o;
    o.jacobi_damping = damping;
    const double e0 = total_functional(d, h, o.functional);
    const long long moved = smooth_jacobi(d, h, o);
    EXPECT_TRUE(all_positive(d)) << damping;
    expect_fixed_kept(before, d);
    if (damping == 0.5) {
      EXPECT_GT(moved, 0);
      EXPECT_LT(total_functional(d, h, o.functional), e0);
    }
  }
}

TEST(VolumeSmooth, PolishingNeverLowersTheWorstMeasure) {
  VolumeData d = lattice_data(8);
  const VolumeData before = d;
  VolumeSmoothOptions o;
  const double w0 = worst(d, o.measure);
  const long long moved = polish_worst(d, o, 0.5);
  EXPECT_GT(moved, 0);
  EXPECT_GE(worst(d, o.measure), w0);
  EXPECT_TRUE(all_positive(d));
  expect_fixed_kept(before, d);
}

// Strongly perturbed small lattices with nearly flat tets, a huge edge
// weight (steps far beyond the stars) and no quality floor: every accepted
// move still keeps every tet positive.
TEST(VolumeSmooth, NoMoveInvertsAStar) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    VolumeData d = volume_data(test::with_flat_tets(test::perturbed(test::kuhn_lattice(3), 0.45 / 3, seed), 8, 0.99, seed));
    const std::vector<double> h(size_t(d.num_points()), 1.0 / 3);
    VolumeSmoothOptions o;
    o.quality_floor = 0;
    o.functional.edge_weight = 100;  // pulls hard towards length h
    for (int pass = 0; pass < 3; ++pass) {
      smooth_gauss_seidel(d, h, o);
      ASSERT_TRUE(all_positive(d)) << seed;
      smooth_jacobi(d, h, o);
      ASSERT_TRUE(all_positive(d)) << seed;
    }
  }
}

}  // namespace
}  // namespace mg::improve
