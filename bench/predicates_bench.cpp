// Predicates: random inputs (decided by the floating-point filter) and exactly
// degenerate inputs (decided by the exact fallback), beside naive double
// evaluation. Run: bench_... --benchmark_filter=Orient
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "geom/predicates.h"

namespace {

constexpr int kSets = 1024;  // point sets cycled through per benchmark

// kSets groups of 5 points in 3D (2D predicates use the first 2 coordinates).
std::vector<double> random_points() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(kSets * 15);
  for (double& x : v) x = u(rng);
  return v;
}

// Exactly collinear (2D, first 3 points) and coplanar (3D, first 4 points)
// sets on non-axis-parallel lines/planes through random grid points, so the
// filter cannot decide and the exact stage returns 0.
std::vector<double> degenerate_points(bool three_d) {
  std::mt19937_64 rng(43);
  std::uniform_int_distribution<int> g(-(1 << 20), 1 << 20), m(1, 9);
  auto grid = [&]() { return std::ldexp(g(rng), -20); };
  std::vector<double> v(kSets * 15);
  for (int s = 0; s < kSets; ++s) {
    double* p = &v[s * 15];
    double a[3] = {grid(), grid(), grid()};
    double du[3] = {m(rng) * 0x1p-10, m(rng) * 0x1p-10, m(rng) * 0x1p-10};
    double dv[3] = {-m(rng) * 0x1p-10, m(rng) * 0x1p-10, -m(rng) * 0x1p-10};
    int i = m(rng), j = m(rng), k = m(rng), l = m(rng);
    for (int c = 0; c < 3; ++c) {
      p[c] = a[c];
      if (three_d) {
        p[3 + c] = a[c] + i * du[c];
        p[6 + c] = a[c] + j * dv[c];
        p[9 + c] = a[c] + k * du[c] + l * dv[c];
      } else {
        p[3 + c] = a[c] + i * du[c];
        p[6 + c] = a[c] - j * du[c];
        p[9 + c] = a[c] + k * du[c];
      }
      p[12 + c] = a[c];
    }
    if (!three_d) {  // 2D points are (x, y) pairs: repack
      double q[10];
      for (int t = 0; t < 5; ++t) q[2 * t] = p[3 * t], q[2 * t + 1] = p[3 * t + 1];
      for (int t = 0; t < 10; ++t) p[t] = q[t];
    }
  }
  return v;
}

// Sets of 4 points of a body-centred cubic lattice computed as the lattice
// core computes them (origin + index * step, rounded; corners and cube
// centres) on the lattice's planes: z = const, x - y = const, x + y = const
// with centres and corners, x = y with a centre, or an edge along an axis
// against two other points (a row of the determinant with two zeros). The
// first filter leaves almost all of them; the differences are exact, so
// det3_sign decides (the exact zeros of the volume front next to a core).
std::vector<double> lattice_points() {
  std::mt19937_64 rng(44);
  std::uniform_int_distribution<int> idx(-6, 6), kind(0, 4);
  const double o[3] = {-37.3, 12.9, 55.1}, f = 1.2 * 1.643;
  auto pt = [&](int i, int j, int k, bool centre, double* p) {
    const double h = centre ? 0.5 : 0;
    p[0] = o[0] + (i + h) * f, p[1] = o[1] + (j + h) * f, p[2] = o[2] + (k + h) * f;
  };
  std::vector<double> v(kSets * 15);
  for (int s = 0; s < kSets; ++s) {
    double* p = &v[s * 15];
    const int t = kind(rng);
    for (int q = 0; q < 5; ++q) {
      int i = idx(rng), j = idx(rng), k = idx(rng);
      bool centre = false;
      switch (t) {
        case 0: k = 2; break;
        case 1: j = i + 1; break;
        case 2: centre = q % 2; j = 3 - i - centre; break;
        case 3: centre = q == 3; j = i; break;
        default: centre = q % 2; break;  // random; b moved below
      }
      pt(i, j, k, centre, p + 3 * q);
    }
    if (t == 4) p[4] = p[1], p[5] = p[2];  // b = a + (s, 0, 0)
  }
  return v;
}

template <int (*F)(const double*, const double*, const double*)>
void bench2(benchmark::State& st, const std::vector<double>& pts, int stride) {
  int i = 0;
  for (auto _ : st) {
    const double* p = &pts[(i++ & (kSets - 1)) * 15];
    benchmark::DoNotOptimize(F(p, p + stride, p + 2 * stride));
  }
  st.SetItemsProcessed(st.iterations());
}

template <int (*F)(const double*, const double*, const double*, const double*)>
void bench3(benchmark::State& st, const std::vector<double>& pts, int stride) {
  int i = 0;
  for (auto _ : st) {
    const double* p = &pts[(i++ & (kSets - 1)) * 15];
    benchmark::DoNotOptimize(F(p, p + stride, p + 2 * stride, p + 3 * stride));
  }
  st.SetItemsProcessed(st.iterations());
}

const std::vector<double>& rnd() {
  static const auto v = random_points();
  return v;
}
const std::vector<double>& deg2() {
  static const auto v = degenerate_points(false);
  return v;
}
const std::vector<double>& deg3() {
  static const auto v = degenerate_points(true);
  return v;
}
const std::vector<double>& lat3() {
  static const auto v = lattice_points();
  return v;
}

int sos2(const double* a, const double* b, const double* c) {
  return mg::pred::orient2d_sos(a, b, c, 1, 2, 3);
}
int sos3(const double* a, const double* b, const double* c, const double* d) {
  return mg::pred::orient3d_sos(a, b, c, d, 1, 2, 3, 4);
}

void Orient2dRandom(benchmark::State& st) { bench2<mg::pred::orient2d>(st, rnd(), 3); }
void Orient2dNaiveRandom(benchmark::State& st) {
  bench2<mg::pred::orient2d_naive>(st, rnd(), 3);
}
void Orient2dDegenerate(benchmark::State& st) { bench2<mg::pred::orient2d>(st, deg2(), 2); }
void Orient2dNaiveDegenerate(benchmark::State& st) {
  bench2<mg::pred::orient2d_naive>(st, deg2(), 2);
}
void Orient2dSosDegenerate(benchmark::State& st) { bench2<sos2>(st, deg2(), 2); }

void Orient3dRandom(benchmark::State& st) { bench3<mg::pred::orient3d>(st, rnd(), 3); }
void Orient3dNaiveRandom(benchmark::State& st) {
  bench3<mg::pred::orient3d_naive>(st, rnd(), 3);
}
void Orient3dDegenerate(benchmark::State& st) { bench3<mg::pred::orient3d>(st, deg3(), 3); }
void Orient3dNaiveDegenerate(benchmark::State& st) {
  bench3<mg::pred::orient3d_naive>(st, deg3(), 3);
}
void Orient3dSosDegenerate(benchmark::State& st) { bench3<sos3>(st, deg3(), 3); }
void Orient3dLattice(benchmark::State& st) { bench3<mg::pred::orient3d>(st, lat3(), 3); }

void InCircleRandom(benchmark::State& st) { bench3<mg::pred::incircle>(st, rnd(), 3); }

void InSphereRandom(benchmark::State& st) {
  const auto& pts = rnd();
  int i = 0;
  for (auto _ : st) {
    const double* p = &pts[(i++ & (kSets - 1)) * 15];
    benchmark::DoNotOptimize(mg::pred::insphere(p, p + 3, p + 6, p + 9, p + 12));
  }
  st.SetItemsProcessed(st.iterations());
}

// Coplanar points (d = 2b) with coordinates spanning 2^-600 .. 2: the
// big-float stage.
void Orient3dWideExponents(benchmark::State& st) {
  const double a[3] = {0, 0, 0}, b[3] = {0x1p-600, 1, 1}, c[3] = {1, 0, 1},
               d[3] = {0x1p-599, 2, 2};
  for (auto _ : st) benchmark::DoNotOptimize(mg::pred::orient3d(a, b, c, d));
}

}  // namespace

BENCHMARK(Orient2dRandom);
BENCHMARK(Orient2dNaiveRandom);
BENCHMARK(Orient2dDegenerate);
BENCHMARK(Orient2dNaiveDegenerate);
BENCHMARK(Orient2dSosDegenerate);
BENCHMARK(Orient3dRandom);
BENCHMARK(Orient3dNaiveRandom);
BENCHMARK(Orient3dDegenerate);
BENCHMARK(Orient3dNaiveDegenerate);
BENCHMARK(Orient3dSosDegenerate);
BENCHMARK(Orient3dLattice);
BENCHMARK(InCircleRandom);
BENCHMARK(InSphereRandom);
BENCHMARK(Orient3dWideExponents);

BENCHMARK_MAIN();
