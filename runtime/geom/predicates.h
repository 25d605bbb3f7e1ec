// Robust geometric predicates: the one place where every geometric sign of
// the mesher is decided (issue 9, "Predicates").
//
// Every predicate returns the exact sign (+1, 0, -1) of a polynomial in the
// input coordinates, as if evaluated with real numbers. Evaluation is layered:
//   1. a floating-point evaluation with a semi-static error bound (the filter;
//      almost all calls end here),
//   (the 3x3 determinants, orient3d and orient3d_vectors, then try a second
//      filter with a bound from the permanent, and, when the coordinate
//      differences are exact doubles, exact fixed-size expansions of the
//      unscaled differences: det3_sign in exact_arith.h),
//   2. exact expansion arithmetic (error-free two-sum / two-product transforms)
//      after scaling the input by a power of two into a safe exponent window,
//   3. exact big-float arithmetic when the coordinates span more binary orders
//      of magnitude than expansions can hold without under/overflow.
// predicates.cpp is compiled with -ffp-contract=off and without fast-math
// (see CMakeLists.txt); the error bounds assume IEEE round-to-nearest double.
//
// Common precondition: all coordinates are finite doubles (no NaN, no inf);
// any finite doubles are allowed, including subnormals and +-DBL_MAX. The
// floating-point environment must be the default (round to nearest, SSE2
// doubles as on x86-64); the functions are thread-safe (no shared state).
// Cost: the filter decides random inputs in ~5-10 ns; exactly degenerate
// inputs take ~60 ns (2D) in the expansion stage, ~70-100 ns (3D, exact
// differences, det3_sign) or ~150-200 ns (3D, scaled expansions)
// (bench/predicates_bench.cpp, CPU time on the loaded machine).
// Points are passed as pointers to 2 (2D) or 3 (3D) consecutive doubles.
#pragma once

#include <algorithm>
#include <cmath>

namespace mg::pred {

// The whole of orient2d below, out of line (the filter again, the exact
// zero test, the exact stage).
int orient2d_full(const double* a, const double* b, const double* c);

// Sign of det[b-a, c-a] (2x2, columns are the difference vectors).
// +1 iff a, b, c are in counterclockwise order, -1 iff clockwise, 0 iff
// exactly collinear (including coincident points).
// Inline: the filter's certain cases (almost every call), with the
// error bound of predicates.cpp (9u mx my, mx and my in [2^-180, 2^180]);
// the call alone was ~40% of a filtered orient2d in the plane mesher.
inline int orient2d(const double* a, const double* b, const double* c) {
  const double bax = b[0] - a[0], bay = b[1] - a[1];
  const double cax = c[0] - a[0], cay = c[1] - a[1];
  const double fbx = bax < 0 ? -bax : bax, fcx = cax < 0 ? -cax : cax;
  const double fby = bay < 0 ? -bay : bay, fcy = cay < 0 ? -cay : cay;
  const double mx = fbx > fcx ? fbx : fcx, my = fby > fcy ? fby : fcy;
  if (mx >= 0x1p-180 && mx <= 0x1p180 && my >= 0x1p-180 && my <= 0x1p180) {
    const double det = bax * cay - bay * cax;
    const double bound = 9 * 0x1p-53 * mx * my;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    // c = a or b = a (fl(x - y) = 0 iff x = y): exactly collinear. The
    // plane tests ask this often (a segment against its neighbour's end).
    if ((cax == 0 && cay == 0) || (bax == 0 && bay == 0)) return 0;
  }
  return orient2d_full(a, b, c);
}

// Sign of det[b-a, c-a, d-a] (3x3). +1 iff the tetrahedron (a,b,c,d) is
// positively oriented, i.e. d lies on the side of plane abc into which
// (b-a)x(c-a) points; -1 on the other side; 0 iff the four are coplanar.
// Example: orient3d(0, e_x, e_y, e_z) = +1.
// (Note: this is the opposite sign of Shewchuk's orient3d.)
int orient3d(const double* a, const double* b, const double* c, const double* d);

// orient3d(a, b, c, d) for many d against one plane (a, b, c): the free-zone
// tests ask it for every environment point against every hull facet.
// prepare_plane keeps a, b, c and the filter's d-independent part (the
// minors of b-a, c-a and their per-axis magnitudes); orient3d(plane, d) is
// the same filter as orient3d's (same evaluation, same bound; the filter
// certifies, it never guesses) and falls back to orient3d(a, b, c, d), so
// the two return the same sign for every input.
struct PreparedPlane {
  double a[3], b[3], c[3];
  double n[3];  // (b-a) x (c-a), evaluated as orient3d's filter does
  double m[3];  // per axis max(|b-a|, |c-a|)
};
void prepare_plane(const double* a, const double* b, const double* c, PreparedPlane& out);
// orient3d(plane, d) past its filter, out of line (repeated points, the
// second filter, the exact stages).
int orient3d_plane_undecided(const PreparedPlane& plane, const double* d);
// Inline, as orient2d: the filter (det3_filter's evaluation and bound on the
// plane's minors and maxima, 50u mx my mz with every maximum in [2^-180,
// 2^180]) decides almost every call of the free-zone tests, ~10M calls on
// p3 at h 2.95, and inline they cost 0.7 % fewer instructions in all.
inline int orient3d(const PreparedPlane& pl, const double* d) {
  const double wx = d[0] - pl.a[0], wy = d[1] - pl.a[1], wz = d[2] - pl.a[2];
  const double mx = std::max(pl.m[0], std::fabs(wx));
  const double my = std::max(pl.m[1], std::fabs(wy));
  const double mz = std::max(pl.m[2], std::fabs(wz));
  if (std::min(std::min(mx, my), mz) >= 0x1p-180 && std::max(std::max(mx, my), mz) <= 0x1p180) {
    const double det = wx * pl.n[0] + wy * pl.n[1] + wz * pl.n[2];
    const double bound = 50 * 0x1p-53 * mx * my * mz;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  } else if (mx == 0 || my == 0 || mz == 0) {
    return 0;
  }
  return orient3d_plane_undecided(pl, d);
}

// orient2d / orient3d with Simulation of Simplicity (Edelsbrunner & Muecke
// 1990): point with stable index i is perturbed to
//     p_i(eps) = p_i + (eps^(2^(i*D-1)), ..., eps^(2^(i*D-D)))   (D = 2 or 3,
// coordinate j = 1..D gets exponent 2^(i*D-j)), where the exponents use the
// rank of i among the arguments' indices, so only the relative order of the
// indices matters, and eps -> 0+. The sign of the perturbed determinant is
// the first nonzero coefficient of its expansion in eps, in increasing order
// of the eps exponent (list in predicates.cpp); the last coefficient is a
// nonzero constant, so the result is never 0.
// Precondition: the indices are pairwise distinct (otherwise the result may
// be 0). Points with equal indices must have equal coordinates for the
// results of different calls to be mutually consistent.
// If the unperturbed sign is nonzero it is returned unchanged.
// Swapping two (point, index) pairs flips the sign.
int orient2d_sos(const double* a, const double* b, const double* c,
                 long ia, long ib, long ic);
int orient3d_sos(const double* a, const double* b, const double* c, const double* d,
                 long ia, long ib, long ic, long id);

// +1 iff d lies strictly inside the circle through a, b, c when a, b, c are
// counterclockwise, -1 iff strictly outside, 0 iff the four are cocircular.
// If a, b, c are clockwise the sign flips. It is the sign of the lifted
// determinant det[[a-d, |a-d|^2], [b-d, |b-d|^2], [c-d, |c-d|^2]] (3x3, rows).
int incircle(const double* a, const double* b, const double* c, const double* d);

// +1 iff e lies strictly inside the sphere through a, b, c, d when the
// tetrahedron (a,b,c,d) is positively oriented in the sense of orient3d
// (flips if negatively oriented), 0 iff cospherical. It is the sign of
// -det[[a-e, |a-e|^2], [b-e, |b-e|^2], [c-e, |c-e|^2], [d-e, |d-e|^2]].
int insphere(const double* a, const double* b, const double* c, const double* d,
             const double* e);

// Sign of det[a1-a0, b1-b0, c1-c0] for three difference vectors of 3D
// points: the sign of the scalar triple product ((a1-a0) x (b1-b0)) . (c1-c0).
// Used for separating-axis tests along edge cross products (intersect.cpp).
int orient3d_vectors(const double* a0, const double* a1, const double* b0,
                     const double* b1, const double* c0, const double* c1);

// Naive double evaluations of orient2d / orient3d (no filter, no exact
// fallback), for tests and benchmarks only: they can return wrong signs.
int orient2d_naive(const double* a, const double* b, const double* c);
int orient3d_naive(const double* a, const double* b, const double* c, const double* d);

// Internal stage of orient3d / orient3d_vectors, declared for the tests: the
// second filter on the computed differences u, v, w (the three vectors of
// det[u, v, w]). +-1 only when that is the exact sign of the determinant of
// the exact differences they were rounded from (each within one rounding,
// |error| <= u |x|, of its exact value); 2 = undecided; never 0.
int det3_permanent_filter(const double* u, const double* v, const double* w);

}  // namespace mg::pred
