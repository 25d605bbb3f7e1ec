// Robust geometric predicates (contracts in predicates.h).
//
// ---------------------------------------------------------------------------
// Filter error bounds (the semi-static stage).
// Model: IEEE double, round to nearest, u = 2^-53; without underflow every
// operation gives fl(x op y) = (x op y)(1 + d), |d| <= u. Each predicate is a
// sum of monomials; in our evaluation order each monomial (its input
// differences counted as roundings, a squared difference counting twice)
// passes through at most n roundings, so (Higham, "Accuracy and Stability",
// Lemma 3.1 and sec. 3.1)
//     |computed - exact| <= gamma_n * sum |monomials|,  gamma_n = n u/(1-n u).
// Each monomial is a product of k exact coordinate differences, each bounded
// by m/(1-u) where m is the largest computed |difference| (per axis for the
// orientations, overall for the in-circle/sphere tests). Rounding the bound
// itself (k + 1 multiplications) costs another factor (1-u)^-(k+1). Hence
//   orient2d:  n = 4,  2 monomials, k = 2:  2*gamma_4  -> c =    9u * mx*my
//   orient3d:  n = 8,  6 monomials, k = 3:  6*gamma_8  -> c =   50u * mx*my*mz
//   incircle:  n = 11, 12 monomials, k = 4: 12*gamma_11 -> c =  134u * m^4
//   insphere:  n = 16, 72 monomials, k = 5: 72*gamma_16 -> c = 1226u * m^5
// (each c rounds n_mono*n*u*(1 + O(n u)) up by at least 1u of slack).
// Under/overflow: the filter is used only when every per-axis maximum m lies
// in [2^-180, 2^180]. Then nothing overflows (all values < 2^930), and an
// underflowed operation adds an absolute error <= 2^-1075, which later
// factors magnify at most by max(1, m)^(k-1) times small constants; that is
// below 2^-1000 * max(1, m)^k, far less than the 1u slack, u * m^k >= 2^-953.
// If some maximum is exactly 0, a whole coordinate column of differences is
// exactly 0 (fl(a-b) = 0 iff a = b) and the orientation is exactly 0.
//
// Second 3x3 filter (det3_permanent_filter), only for the calls the first
// one leaves undecided: the same evaluation order, the bound from the
// permanent P = sum |monomials| of the computed differences instead of
// 6 mx my mz (lattice points give many zero or small entries, so P is often
// several times smaller). On the computed differences the evaluation makes
// <= 5 roundings per monomial (error <= gamma_5 P); rounding the differences
// changes each exact monomial by a factor within (1 +- gamma_3)(1-u)^-3;
// the computed permanent fl(P) has <= 5 roundings of nonnegative terms, so
// P <= fl(P) (1-u)^-5. Together |computed - exact| <= 8.01u fl(P), and
// 9u fl(P), rounded once, exceeds that. Under the same range condition and
// fl(P) >= 2^-600, underflowed operations (absolute error <= 2^-1075, times
// at most 2^180 later) stay below 2^-890, far inside the slack u fl(P).
//
// ---------------------------------------------------------------------------
// Exact stages.
// Every predicate is homogeneous in the translated coordinates, so scaling all
// input coordinates by one power of two keeps its sign. If the nonzero input
// magnitudes span at most 2^250, we scale them into [2^-125, 2^126): then
// every coordinate is an integer multiple of g = 2^-177, every expansion
// component of a degree-k intermediate is a multiple of g^k >= 2^-885 (so no
// two-product error term underflows) and every value stays below 2^700 (no
// overflow, even in Dekker's split). Expansion arithmetic is then exact.
// Otherwise we evaluate with BigFloat, exact for all finite doubles.
// Before both, 3x3 determinants whose differences are exact doubles (as
// good as always for points on a common lattice, e.g. the lattice core's)
// go to det3_sign (exact_arith.h): fixed-size expansions on the unscaled
// differences, or one 2x2 minor when a row or column has two zeros.
#include "geom/predicates.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geom/exact_arith.h"

namespace mg::pred {
namespace {

constexpr double kU = 0x1p-53;
constexpr double kLo = 0x1p-180;
constexpr double kHi = 0x1p180;

inline bool in_range(double m) { return m >= kLo && m <= kHi; }  // false for NaN
inline int sign_of(double x) { return (x > 0) - (x < 0); }

// x == fl(a - b) is exact (Knuth's two-sum error term is 0; no overflow here).
inline bool exact_diff(double a, double b, double x) {
  double bv = a - x, av = x + bv;
  return (a - av) + (bv - b) == 0;
}
// The tail xy - fl(xy) of p = fl(xy) is a double (fma gives it exactly) when
// no underflow can occur: |p| >= 2^-900, or a factor is 0 (then p = xy = 0).
inline bool tail_exact(double p, double x, double y) {
  return std::fabs(p) >= 0x1p-900 || x == 0 || y == 0;
}

// ---- determinant formulas, generic over the number type -------------------
// T is Expansion or BigFloat; D(x) converts a double.

template <class T>
T det2(const T& a, const T& b, const T& c, const T& d) {  // a*d - b*c
  return a * d - b * c;
}

template <class T>
int orient2d_t(const double* a, const double* b, const double* c) {
  T ax(a[0]), ay(a[1]);
  T bax = T(b[0]) - ax, bay = T(b[1]) - ay;
  T cax = T(c[0]) - ax, cay = T(c[1]) - ay;
  return det2(bax, bay, cax, cay).sign();
}

// det[u, v, w] for vectors given as (x, y, z) triples of T.
template <class T>
T det3(const T* u, const T* v, const T* w) {
  return u[0] * det2(v[1], v[2], w[1], w[2]) + u[1] * det2(v[2], v[0], w[2], w[0]) +
         u[2] * det2(v[0], v[1], w[0], w[1]);
}

template <class T>
int orient3d_t(const double* a, const double* b, const double* c, const double* d) {
  T u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    T ai(a[i]);
    u[i] = T(b[i]) - ai;
    v[i] = T(c[i]) - ai;
    w[i] = T(d[i]) - ai;
  }
  return det3(u, v, w).sign();
}

template <class T>
int vectors3d_t(const double* a0, const double* a1, const double* b0, const double* b1,
                const double* c0, const double* c1) {
  T u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = T(a1[i]) - T(a0[i]);
    v[i] = T(b1[i]) - T(b0[i]);
    w[i] = T(c1[i]) - T(c0[i]);
  }
  return det3(u, v, w).sign();
}

template <class T>
int incircle_t(const double* a, const double* b, const double* c, const double* d) {
  T dx(d[0]), dy(d[1]);
  T adx = T(a[0]) - dx, ady = T(a[1]) - dy;
  T bdx = T(b[0]) - dx, bdy = T(b[1]) - dy;
  T cdx = T(c[0]) - dx, cdy = T(c[1]) - dy;
  T alift = adx * adx + ady * ady;
  T blift = bdx * bdx + bdy * bdy;
  T clift = cdx * cdx + cdy * cdy;
  T det = alift * det2(bdx, bdy, cdx, cdy) + blift * det2(cdx, cdy, adx, ady) +
          clift * det2(adx, ady, bdx, bdy);
  return det.sign();
}

// -det[[a-e, |a-e|^2], ..., [d-e, |d-e|^2]] expanded along the lift column:
// alift*[bcd] - blift*[acd] + clift*[abd] - dlift*[abc], [pqr] = det3 of the
// translated points.
template <class T>
int insphere_t(const double* a, const double* b, const double* c, const double* d,
               const double* e) {
  const double* p[4] = {a, b, c, d};
  T q[4][3];
  T lift[4];
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) q[k][i] = T(p[k][i]) - T(e[i]);
    lift[k] = q[k][0] * q[k][0] + q[k][1] * q[k][1] + q[k][2] * q[k][2];
  }
  T bcd = det3(q[1], q[2], q[3]), acd = det3(q[0], q[2], q[3]);
  T abd = det3(q[0], q[1], q[3]), abc = det3(q[0], q[1], q[2]);
  T det = (lift[0] * bcd - lift[1] * acd) + (lift[2] * abd - lift[3] * abc);
  return det.sign();
}

// ---- exact dispatch --------------------------------------------------------

// Copies the N points of dimension dim into `out` (contiguous), scaled by a
// common power of two into [2^-125, 2^126) if their nonzero magnitudes span
// at most 2^250 (returns true: expansions are exact), else unscaled (false).
// Binary exponent floor(log2|x|) of a finite nonzero double, also for
// subnormals (std::ilogb without the library call).
inline int exponent_of(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int field = static_cast<int>((bits >> 52) & 0x7ff);
  if (field != 0) return field - 1023;
  const std::uint64_t mant = bits & ((std::uint64_t{1} << 52) - 1);
  return -1074 + (63 - std::countl_zero(mant));
}

// 2^k as a double, for -1022 <= k <= 1023.
inline double pow2(int k) {
  return std::bit_cast<double>(static_cast<std::uint64_t>(k + 1023) << 52);
}

bool gather_scaled(const double* const* pts, int n, int dim, double* out) {
  int emin = 1 << 20, emax = -(1 << 20);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < dim; ++i) {
      double x = pts[k][i];
      assert(std::isfinite(x));
      out[k * dim + i] = x;
      if (x != 0) {
        int e = exponent_of(x);
        emin = std::min(emin, e);
        emax = std::max(emax, e);
      }
    }
  }
  if (emax < emin) return true;  // all zero
  if (emax - emin > 250) return false;
  // Multiplying by powers of two is exact here: every result lies in
  // [2^-125, 2^126), and so does the intermediate when two factors are needed.
  const int shift = 125 - emax;  // in [-898, 1199]
  const int s1 = shift / 2, s2 = shift - s1;
  const bool two = shift > 1023;
  const double f1 = two ? pow2(s1) : pow2(shift), f2 = two ? pow2(s2) : 1.0;
  for (int j = 0; j < n * dim; ++j) out[j] = out[j] * f1 * f2;
  return true;
}

// Out of line and cold: inlined, its setup made every orient2d call ~25% dearer.
[[gnu::noinline, gnu::cold]] int orient2d_exact(const double* a, const double* b, const double* c) {
  const double* p[3] = {a, b, c};
  double s[6];
  if (gather_scaled(p, 3, 2, s)) return orient2d_t<Expansion>(s, s + 2, s + 4);
  return orient2d_t<BigFloat>(a, b, c);
}

int orient3d_exact(const double* a, const double* b, const double* c, const double* d) {
  const double* p[4] = {a, b, c, d};
  double s[12];
  if (gather_scaled(p, 4, 3, s)) return orient3d_t<Expansion>(s, s + 3, s + 6, s + 9);
  return orient3d_t<BigFloat>(a, b, c, d);
}

int vectors3d_exact(const double* a0, const double* a1, const double* b0,
                    const double* b1, const double* c0, const double* c1) {
  const double* p[6] = {a0, a1, b0, b1, c0, c1};
  double s[18];
  if (gather_scaled(p, 6, 3, s))
    return vectors3d_t<Expansion>(s, s + 3, s + 6, s + 9, s + 12, s + 15);
  return vectors3d_t<BigFloat>(a0, a1, b0, b1, c0, c1);
}

int incircle_exact(const double* a, const double* b, const double* c, const double* d) {
  const double* p[4] = {a, b, c, d};
  double s[8];
  if (gather_scaled(p, 4, 2, s)) return incircle_t<Expansion>(s, s + 2, s + 4, s + 6);
  return incircle_t<BigFloat>(a, b, c, d);
}

int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) {
  const double* p[5] = {a, b, c, d, e};
  double s[15];
  if (gather_scaled(p, 5, 3, s))
    return insphere_t<Expansion>(s, s + 3, s + 6, s + 9, s + 12);
  return insphere_t<BigFloat>(a, b, c, d, e);
}

inline bool equal_points(const double* p, const double* q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

// The first filter for det[u, v, w] of computed differences: +-1 when
// certain, 0 when a coordinate column is exactly 0, 2 = undecided. The range
// test on min and max of the three axis maxima is the three per-axis tests
// (all three in [2^-180, 2^180]); a maximum of 0 fails it, so the zero
// columns are looked for only then. Inline in the three callers: this is
// the whole cost of almost every call.
inline int det3_filter(double ux, double uy, double uz, double vx, double vy, double vz,
                       double wx, double wy, double wz) {
  const double mx = std::max(std::max(std::fabs(ux), std::fabs(vx)), std::fabs(wx));
  const double my = std::max(std::max(std::fabs(uy), std::fabs(vy)), std::fabs(wy));
  const double mz = std::max(std::max(std::fabs(uz), std::fabs(vz)), std::fabs(wz));
  if (std::min(std::min(mx, my), mz) >= kLo && std::max(std::max(mx, my), mz) <= kHi) {
    const double det = ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) +
                       uz * (vx * wy - vy * wx);
    const double bound = 50 * kU * mx * my * mz;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return 2;
  }
  return mx == 0 || my == 0 || mz == 0 ? 0 : 2;
}

}  // namespace

// The second filter (top of the file); 2 = undecided.
int det3_permanent_filter(const double* u, const double* v, const double* w) {
  const double mx = std::max({std::fabs(u[0]), std::fabs(v[0]), std::fabs(w[0])});
  const double my = std::max({std::fabs(u[1]), std::fabs(v[1]), std::fabs(w[1])});
  const double mz = std::max({std::fabs(u[2]), std::fabs(v[2]), std::fabs(w[2])});
  if (!in_range(mx) || !in_range(my) || !in_range(mz)) return 2;
  const double p0 = v[1] * w[2], p1 = v[2] * w[1], p2 = v[2] * w[0], p3 = v[0] * w[2];
  const double p4 = v[0] * w[1], p5 = v[1] * w[0];
  const double det = u[0] * (p0 - p1) + u[1] * (p2 - p3) + u[2] * (p4 - p5);
  const double perm = std::fabs(u[0]) * (std::fabs(p0) + std::fabs(p1)) +
                      std::fabs(u[1]) * (std::fabs(p2) + std::fabs(p3)) +
                      std::fabs(u[2]) * (std::fabs(p4) + std::fabs(p5));
  if (!(perm >= 0x1p-600)) return 2;
  const double bound = 9 * kU * perm;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return 2;
}

namespace {

// x == fl(q - p) is exact for all three coordinates.
inline bool diffs_exact(const double* p, const double* q, const double* x) {
  return exact_diff(q[0], p[0], x[0]) && exact_diff(q[1], p[1], x[1]) &&
         exact_diff(q[2], p[2], x[2]);
}

// Sign of det[u, v, w] from the second filter or, for exact differences,
// det3_sign; 2 = undecided (the scaled expansion / big-float stage).
int det3_second_stage(const double* u, const double* v, const double* w, bool exact) {
  const int s = det3_permanent_filter(u, v, w);
  if (s != 2 || !exact) return s;
  const double m[9] = {u[0], u[1], u[2], v[0], v[1], v[2], w[0], w[1], w[2]};
  return det3_sign(m);
}

// orient3d after its first filter and the repeated-point test; u, v, w are
// the computed b - a, c - a, d - a.
int orient3d_rest(const double* a, const double* b, const double* c, const double* d,
                  const double* u, const double* v, const double* w) {
  const bool exact = diffs_exact(a, b, u) && diffs_exact(a, c, v) && diffs_exact(a, d, w);
  const int s = det3_second_stage(u, v, w, exact);
  return s != 2 ? s : orient3d_exact(a, b, c, d);
}

}  // namespace

// ---- public predicates -----------------------------------------------------

int orient2d_full(const double* a, const double* b, const double* c) {
  double bax = b[0] - a[0], bay = b[1] - a[1];
  double cax = c[0] - a[0], cay = c[1] - a[1];
  double mx = std::max(std::fabs(bax), std::fabs(cax));
  double my = std::max(std::fabs(bay), std::fabs(cay));
  if (mx == 0 || my == 0) return 0;
  if (in_range(mx) && in_range(my)) {
    double det = bax * cay - bay * cax;
    double bound = 9 * kU * mx * my;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    // Cheap exact zero test (collinear boundary points are common). If the
    // four differences are exact and each product p = fl(xy) has an exact
    // tail e = xy - p (fma, no underflow), the exact det is (p1 + e1) -
    // (p2 + e2). An exact det = 0 means p1 + e1 = p2 + e2, so both round to
    // the same double: p1 == p2 always holds then. And if p1 == p2 the det is
    // exactly e1 - e2, whose sign the one rounded subtraction keeps (it gives
    // 0 only for e1 == e2). Other cases go to the exact stage.
    if (exact_diff(b[0], a[0], bax) && exact_diff(b[1], a[1], bay) &&
        exact_diff(c[0], a[0], cax) && exact_diff(c[1], a[1], cay)) {
      double p1 = bax * cay, p2 = bay * cax;
      if (p1 == p2 && tail_exact(p1, bax, cay) && tail_exact(p2, bay, cax))
        return sign_of(std::fma(bax, cay, -p1) - std::fma(bay, cax, -p2));
    }
  }
  return orient2d_exact(a, b, c);
}

namespace {
// orient3d past its filter, out of line so that the filter's caller stays
// small. Two equal points make the determinant exactly 0 (a triangle against
// its own corner: common in the free-zone tests, and no filter certifies a
// zero).
[[gnu::noinline]] int orient3d_undecided(const double* a, const double* b, const double* c,
                                         const double* d) {
  if (equal_points(a, b) || equal_points(a, c) || equal_points(a, d) || equal_points(b, c) ||
      equal_points(b, d) || equal_points(c, d))
    return 0;
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) u[i] = b[i] - a[i], v[i] = c[i] - a[i], w[i] = d[i] - a[i];
  return orient3d_rest(a, b, c, d, u, v, w);
}
}  // namespace

int orient3d(const double* a, const double* b, const double* c, const double* d) {
  const double ax = a[0], ay = a[1], az = a[2];
  const int s = det3_filter(b[0] - ax, b[1] - ay, b[2] - az, c[0] - ax, c[1] - ay, c[2] - az,
                            d[0] - ax, d[1] - ay, d[2] - az);
  return s != 2 ? s : orient3d_undecided(a, b, c, d);
}

void prepare_plane(const double* a, const double* b, const double* c, PreparedPlane& out) {
  double u[3], v[3];
  for (int i = 0; i < 3; ++i) {
    out.a[i] = a[i], out.b[i] = b[i], out.c[i] = c[i];
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
    out.m[i] = std::max(std::fabs(u[i]), std::fabs(v[i]));
  }
  // det3_filter(w, u, v) = w . n with n formed as its minors are
  // (det[w, u, v] = det[u, v, w]: the same determinant, the same bound).
  out.n[0] = u[1] * v[2] - u[2] * v[1];
  out.n[1] = u[2] * v[0] - u[0] * v[2];
  out.n[2] = u[0] * v[1] - u[1] * v[0];
}

namespace {
// orient3d(plane, d) past its filter (out of line, as orient3d_undecided):
// as orient3d goes on after its filter, repeated points are exact zeros.
[[gnu::noinline]] int plane_undecided(const PreparedPlane& pl, const double* d) {
  if (equal_points(pl.a, pl.b) || equal_points(pl.a, pl.c) || equal_points(pl.b, pl.c) ||
      equal_points(pl.a, d) || equal_points(pl.b, d) || equal_points(pl.c, d))
    return 0;
  double u[3], v[3], w[3];  // the differences as orient3d(a, b, c, d) forms them
  for (int i = 0; i < 3; ++i)
    u[i] = pl.b[i] - pl.a[i], v[i] = pl.c[i] - pl.a[i], w[i] = d[i] - pl.a[i];
  return orient3d_rest(pl.a, pl.b, pl.c, d, u, v, w);
}

[[gnu::noinline]] int vectors_undecided(const double* a0, const double* a1, const double* b0,
                                        const double* b1, const double* c0, const double* c1) {
  // Exactly 0 without arithmetic: a vector between equal points, or two
  // vectors on the same pair of points (a shared edge: the edge-pair axes of
  // the separating-axis test).
  auto same_pair = [](const double* p0, const double* p1, const double* q0, const double* q1) {
    return (equal_points(p0, q0) && equal_points(p1, q1)) ||
           (equal_points(p0, q1) && equal_points(p1, q0));
  };
  if (equal_points(a0, a1) || equal_points(b0, b1) || equal_points(c0, c1) ||
      same_pair(a0, a1, b0, b1) || same_pair(a0, a1, c0, c1) || same_pair(b0, b1, c0, c1))
    return 0;
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) u[i] = a1[i] - a0[i], v[i] = b1[i] - b0[i], w[i] = c1[i] - c0[i];
  const bool exact = diffs_exact(a0, a1, u) && diffs_exact(b0, b1, v) && diffs_exact(c0, c1, w);
  const int s = det3_second_stage(u, v, w, exact);
  return s != 2 ? s : vectors3d_exact(a0, a1, b0, b1, c0, c1);
}
}  // namespace

int orient3d_plane_undecided(const PreparedPlane& pl, const double* d) { return plane_undecided(pl, d); }

int orient3d_vectors(const double* a0, const double* a1, const double* b0,
                     const double* b1, const double* c0, const double* c1) {
  const int s = det3_filter(a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2], b1[0] - b0[0],
                            b1[1] - b0[1], b1[2] - b0[2], c1[0] - c0[0], c1[1] - c0[1],
                            c1[2] - c0[2]);
  return s != 2 ? s : vectors_undecided(a0, a1, b0, b1, c0, c1);
}

int incircle(const double* a, const double* b, const double* c, const double* d) {
  double adx = a[0] - d[0], ady = a[1] - d[1];
  double bdx = b[0] - d[0], bdy = b[1] - d[1];
  double cdx = c[0] - d[0], cdy = c[1] - d[1];
  double m = std::max({std::fabs(adx), std::fabs(ady), std::fabs(bdx), std::fabs(bdy),
                       std::fabs(cdx), std::fabs(cdy)});
  if (m == 0) return 0;
  if (in_range(m)) {
    double alift = adx * adx + ady * ady;
    double blift = bdx * bdx + bdy * bdy;
    double clift = cdx * cdx + cdy * cdy;
    double det = (alift * (bdx * cdy - bdy * cdx) + blift * (cdx * ady - cdy * adx)) +
                 clift * (adx * bdy - ady * bdx);
    double m2 = m * m;
    double bound = 134 * kU * m2 * m2;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return incircle_exact(a, b, c, d);
}

int insphere(const double* a, const double* b, const double* c, const double* d,
             const double* e) {
  const double* p[4] = {a, b, c, d};
  double q[4][3], lift[4];
  double m = 0;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) {
      q[k][i] = p[k][i] - e[i];
      m = std::max(m, std::fabs(q[k][i]));
    }
  }
  if (m == 0) return 0;
  if (in_range(m)) {
    for (int k = 0; k < 4; ++k)
      lift[k] = (q[k][0] * q[k][0] + q[k][1] * q[k][1]) + q[k][2] * q[k][2];
    auto d3 = [](const double* u, const double* v, const double* w) {
      return (u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2])) +
             u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    double det = (lift[0] * d3(q[1], q[2], q[3]) - lift[1] * d3(q[0], q[2], q[3])) +
                 (lift[2] * d3(q[0], q[1], q[3]) - lift[3] * d3(q[0], q[1], q[2]));
    double m2 = m * m;
    double bound = 1226 * kU * m2 * m2 * m;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return insphere_exact(a, b, c, d, e);
}

int orient2d_naive(const double* a, const double* b, const double* c) {
  return sign_of((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

int orient3d_naive(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
    w[i] = d[i] - a[i];
  }
  return sign_of(u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
                 u[2] * (v[0] * w[1] - v[1] * w[0]));
}

// ---- Simulation of Simplicity ----------------------------------------------
// Points are sorted by index (P1 has the smallest); `parity` records the sign
// of the sorting permutation. The perturbed homogeneous determinant
// det[[P_i, 1]] is multilinear in its rows, so the coefficient of a product of
// perturbations e_{i,c} (point i, coordinate c) is that determinant with row
// i replaced by the unit vector of coordinate c. With the exponents of
// predicates.h the coefficients ordered by increasing eps exponent are the
// lists below (exponent in brackets).

namespace {

template <int N>
int sort_by_index(const double* (&p)[N], long (&id)[N]) {
  int parity = 1;
  for (int i = 1; i < N; ++i) {  // insertion sort, counting transpositions
    for (int j = i; j > 0 && id[j - 1] > id[j]; --j) {
      std::swap(id[j - 1], id[j]);
      std::swap(p[j - 1], p[j]);
      parity = -parity;
    }
  }
  return parity;
}

inline int cmp(double x, double y) { return (x > y) - (x < y); }  // sign(x - y)

// orient2d of the projection of three 3D points onto coordinates (i, j).
int orient2d_proj(const double* a, const double* b, const double* c, int i, int j) {
  double pa[2] = {a[i], a[j]}, pb[2] = {b[i], b[j]}, pc[2] = {c[i], c[j]};
  return orient2d(pa, pb, pc);
}

}  // namespace

int orient2d_sos(const double* a, const double* b, const double* c, long ia, long ib,
                 long ic) {
  int s = orient2d(a, b, c);
  if (s != 0) return s;
  const double* p[3] = {a, b, c};
  long id[3] = {ia, ib, ic};
  int parity = sort_by_index(p, id);
  assert(id[0] != id[1] && id[1] != id[2]);
  const double *p1 = p[0], *p2 = p[1], *p3 = p[2];
  // det[[P1,1],[P2,1],[P3,1]] = orient2d(P1,P2,P3); exponents e_{i,x} = 2^(2i-1),
  // e_{i,y} = 2^(2i-2):  [1] e1y: x3-x2   [2] e1x: y2-y3   [4] e2y: x1-x3
  // [6] e1x*e2y: 1.
  if ((s = cmp(p3[0], p2[0])) != 0) return parity * s;
  if ((s = cmp(p2[1], p3[1])) != 0) return parity * s;
  if ((s = cmp(p1[0], p3[0])) != 0) return parity * s;
  return parity;
}

int orient3d_sos(const double* a, const double* b, const double* c, const double* d,
                 long ia, long ib, long ic, long id_) {
  int s = orient3d(a, b, c, d);
  if (s != 0) return s;
  const double* p[4] = {a, b, c, d};
  long id[4] = {ia, ib, ic, id_};
  // orient3d(P1..P4) = -det[[P_i, 1]] (4x4), hence the leading minus.
  int parity = -sort_by_index(p, id);
  assert(id[0] != id[1] && id[1] != id[2] && id[2] != id[3]);
  const double *p1 = p[0], *p2 = p[1], *p3 = p[2], *p4 = p[3];
  enum { X = 0, Y = 1, Z = 2 };
  // Exponents e_{i,x} = 2^(3i-1), e_{i,y} = 2^(3i-2), e_{i,z} = 2^(3i-3).
  // O_xy(i,j,k) = orient2d of the (x,y) projections, etc.
  // [1] e1z: +O_xy(2,3,4)   [2] e1y: -O_xz(2,3,4)   [4] e1x: +O_yz(2,3,4)
  // [8] e2z: -O_xy(1,3,4)   [10] e1y e2z: x3-x4     [12] e1x e2z: y4-y3
  // [16] e2y: +O_xz(1,3,4)  [17] e1z e2y: x4-x3     [20] e1x e2y: z3-z4
  // [32] e2x: -O_yz(1,3,4)  [33] e1z e2x: y3-y4     [34] e1y e2x: z4-z3
  // [64] e3z: +O_xy(1,2,4)  [66] e1y e3z: x4-x2     [68] e1x e3z: y2-y4
  // [80] e2y e3z: x1-x4     [84] e1x e2y e3z: 1
  // ([17], [33], [34] can only be reached when they are 0, kept for clarity.)
  if ((s = orient2d_proj(p2, p3, p4, X, Y)) != 0) return parity * s;
  if ((s = -orient2d_proj(p2, p3, p4, X, Z)) != 0) return parity * s;
  if ((s = orient2d_proj(p2, p3, p4, Y, Z)) != 0) return parity * s;
  if ((s = -orient2d_proj(p1, p3, p4, X, Y)) != 0) return parity * s;
  if ((s = cmp(p3[X], p4[X])) != 0) return parity * s;
  if ((s = cmp(p4[Y], p3[Y])) != 0) return parity * s;
  if ((s = orient2d_proj(p1, p3, p4, X, Z)) != 0) return parity * s;
  if ((s = cmp(p4[X], p3[X])) != 0) return parity * s;
  if ((s = cmp(p3[Z], p4[Z])) != 0) return parity * s;
  if ((s = -orient2d_proj(p1, p3, p4, Y, Z)) != 0) return parity * s;
  if ((s = cmp(p3[Y], p4[Y])) != 0) return parity * s;
  if ((s = cmp(p4[Z], p3[Z])) != 0) return parity * s;
  if ((s = orient2d_proj(p1, p2, p4, X, Y)) != 0) return parity * s;
  if ((s = cmp(p4[X], p2[X])) != 0) return parity * s;
  if ((s = cmp(p2[Y], p4[Y])) != 0) return parity * s;
  if ((s = cmp(p1[X], p4[X])) != 0) return parity * s;
  return parity;
}

}  // namespace mg::pred
