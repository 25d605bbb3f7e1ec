// Intersection tests on constructed degenerate configurations, and on random
// small-integer inputs against independent rational-arithmetic references.
#include "geom/intersect.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace mg::geom;

namespace {

using P2 = std::array<double, 2>;
using P3 = std::array<double, 3>;

// ---- a small exact rational for the references -----------------------------
struct Q {
  __int128 n = 0, d = 1;
  Q() = default;
  Q(__int128 num, __int128 den = 1) : n(num), d(den) {
    if (d < 0) n = -n, d = -d;
    __int128 a = n < 0 ? -n : n, b = d;
    while (b != 0) {
      __int128 t = a % b;
      a = b;
      b = t;
    }
    if (a > 1) n /= a, d /= a;
  }
  friend Q operator+(Q a, Q b) { return Q(a.n * b.d + b.n * a.d, a.d * b.d); }
  friend Q operator-(Q a, Q b) { return Q(a.n * b.d - b.n * a.d, a.d * b.d); }
  friend Q operator*(Q a, Q b) { return Q(a.n * b.n, a.d * b.d); }
  friend Q operator/(Q a, Q b) { return Q(a.n * b.d, a.d * b.n); }
  friend bool operator<(Q a, Q b) { return a.n * b.d < b.n * a.d; }
  friend bool operator==(Q a, Q b) { return a.n == b.n && a.d == b.d; }
  friend bool operator<=(Q a, Q b) { return !(b < a); }
};

long cross2(long ax, long ay, long bx, long by) { return ax * by - ay * bx; }

// ---- 2D ----------------------------------------------------------------------

TEST(Intersect2d, SegmentSegmentConstructed) {
  auto cls = [](P2 p, P2 q, P2 a, P2 b) {
    return segment_segment_2d(p.data(), q.data(), a.data(), b.data());
  };
  EXPECT_EQ(cls({0, 0}, {2, 2}, {0, 2}, {2, 0}), SegSeg::Cross);
  EXPECT_EQ(cls({0, 0}, {2, 0}, {1, 0}, {1, 1}), SegSeg::Touch);  // T-junction
  EXPECT_EQ(cls({0, 0}, {1, 0}, {1, 0}, {2, 3}), SegSeg::Touch);  // shared endpoint
  EXPECT_EQ(cls({0, 0}, {1, 1}, {1, 1}, {2, 2}), SegSeg::Touch);  // collinear, one point
  EXPECT_EQ(cls({0, 0}, {2, 2}, {1, 1}, {3, 3}), SegSeg::Overlap);
  EXPECT_EQ(cls({0, 0}, {4, 4}, {3, 3}, {1, 1}), SegSeg::Overlap);  // containment
  EXPECT_EQ(cls({0, 0}, {0, 2}, {0, 1}, {0, 3}), SegSeg::Overlap);  // vertical
  EXPECT_EQ(cls({0, 0}, {1, 1}, {2, 2}, {3, 3}), SegSeg::Disjoint);  // collinear apart
  EXPECT_EQ(cls({0, 0}, {1, 0}, {0, 1}, {1, 1}), SegSeg::Disjoint);  // parallel
  EXPECT_EQ(cls({1, 1}, {1, 1}, {0, 0}, {2, 2}), SegSeg::Touch);     // point on segment
  EXPECT_EQ(cls({1, 1}, {1, 1}, {1, 1}, {1, 1}), SegSeg::Touch);
  EXPECT_EQ(cls({1, 1}, {1, 1}, {1, 2}, {1, 2}), SegSeg::Disjoint);
  // One grid step (2^-52) off: exact answers, no tolerance.
  const double h = 0x1p-52;
  EXPECT_EQ(cls({0.5, 0.5 + h}, {0.5, 1}, {0, 0}, {1, 1}), SegSeg::Disjoint);
  EXPECT_EQ(cls({0.5, 0.5 - h}, {0.5, 1}, {0, 0}, {1, 1}), SegSeg::Cross);
  EXPECT_EQ(cls({0.5, 0.5}, {0.5, 1}, {0, 0}, {1, 1}), SegSeg::Touch);
}

// Independent classification by rational line parameters.
SegSeg ref_segseg(const long* p, const long* q, const long* a, const long* b) {
  long rx = q[0] - p[0], ry = q[1] - p[1], sx = b[0] - a[0], sy = b[1] - a[1];
  long wx = a[0] - p[0], wy = a[1] - p[1];
  long den = cross2(rx, ry, sx, sy);
  if (den != 0) {
    Q t(cross2(wx, wy, sx, sy), den), s(cross2(wx, wy, rx, ry), den);
    Q zero(0), one(1);
    if (t < zero || one < t || s < zero || one < s) return SegSeg::Disjoint;
    if (zero < t && t < one && zero < s && s < one) return SegSeg::Cross;
    return SegSeg::Touch;
  }
  bool pq_pt = rx == 0 && ry == 0, ab_pt = sx == 0 && sy == 0;
  if (pq_pt && ab_pt) return (wx == 0 && wy == 0) ? SegSeg::Touch : SegSeg::Disjoint;
  if (pq_pt || ab_pt) {
    // point x against segment [u, v]
    const long *x = pq_pt ? p : a, *u = pq_pt ? a : p, *v = pq_pt ? b : q;
    long ux = v[0] - u[0], uy = v[1] - u[1], xx = x[0] - u[0], xy = x[1] - u[1];
    if (cross2(ux, uy, xx, xy) != 0) return SegSeg::Disjoint;
    long dot = ux * xx + uy * xy, len = ux * ux + uy * uy;
    return (dot >= 0 && dot <= len) ? SegSeg::Touch : SegSeg::Disjoint;
  }
  if (cross2(wx, wy, rx, ry) != 0) return SegSeg::Disjoint;  // parallel lines
  // Collinear: parameters of a and b along p + t r.
  long rr = rx * rx + ry * ry;
  Q ta(rx * wx + ry * wy, rr), tb(rx * (b[0] - p[0]) + ry * (b[1] - p[1]), rr);
  Q lo = std::max(Q(0), std::min(ta, tb, [](Q x, Q y) { return x < y; }),
                  [](Q x, Q y) { return x < y; });
  Q hi = std::min(Q(1), std::max(ta, tb, [](Q x, Q y) { return x < y; }),
                  [](Q x, Q y) { return x < y; });
  if (lo < hi) return SegSeg::Overlap;
  return lo == hi ? SegSeg::Touch : SegSeg::Disjoint;
}

TEST(Intersect2d, SegmentSegmentRandomMatchesRational) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<long> c(0, 4);
  int counts[4] = {0, 0, 0, 0};
  for (int it = 0; it < 20000; ++it) {
    long pts[4][2];
    double dp[4][2];
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 2; ++k) {
        pts[i][k] = c(rng);
        dp[i][k] = std::ldexp(double(pts[i][k]), -30) + 1024;  // exact binary fractions
      }
    SegSeg ref = ref_segseg(pts[0], pts[1], pts[2], pts[3]);
    ++counts[int(ref)];
    ASSERT_EQ(segment_segment_2d(dp[0], dp[1], dp[2], dp[3]), ref) << it;
    ASSERT_EQ(segment_segment_2d(dp[2], dp[3], dp[1], dp[0]), ref) << it;
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(counts[k], 100);  // every class exercised
}

TEST(Intersect2d, PointInTriangleMatchesAreas) {
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<long> c(-2, 2);
  for (int it = 0; it < 20000; ++it) {
    long v[4][2];
    double d[4][2];
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 2; ++k) d[i][k] = double(v[i][k] = c(rng));
    auto area = [&](int i, int j, int k) {
      return cross2(v[j][0] - v[i][0], v[j][1] - v[i][1], v[k][0] - v[i][0],
                    v[k][1] - v[i][1]);
    };
    long abc = std::labs(area(0, 1, 2));
    long s0 = std::labs(area(3, 0, 1)), s1 = std::labs(area(3, 1, 2)),
         s2 = std::labs(area(3, 2, 0));
    Location got = point_in_triangle_2d(d[3], d[0], d[1], d[2]);
    if (abc == 0) {
      // Degenerate: never Inside.
      ASSERT_NE(got, Location::Inside);
      continue;
    }
    Location ref = s0 + s1 + s2 != abc               ? Location::Outside
                   : (s0 > 0 && s1 > 0 && s2 > 0) ? Location::Inside
                                                   : Location::Boundary;
    ASSERT_EQ(got, ref) << it;
  }
  // Degenerate triangle: the segment from (0,0) to (2,2).
  const double a[2] = {0, 0}, b[2] = {1, 1}, cc[2] = {2, 2}, on[2] = {1.5, 1.5},
               off[2] = {3, 3};
  EXPECT_EQ(point_in_triangle_2d(on, a, b, cc), Location::Boundary);
  EXPECT_EQ(point_in_triangle_2d(off, a, b, cc), Location::Outside);
}

TEST(Intersect2d, ConvexPolygon) {
  // Square [0,4]^2, ccw, with a collinear extra vertex (2,0) and a repeat.
  const std::vector<double> sq = {0, 0, 2, 0, 4, 0, 4, 0, 4, 4, 0, 4};
  for (int x = -1; x <= 5; ++x) {
    for (int y = -1; y <= 5; ++y) {
      const double p[2] = {double(x), double(y)};
      Location ref = (x < 0 || x > 4 || y < 0 || y > 4) ? Location::Outside
                     : (x == 0 || x == 4 || y == 0 || y == 4) ? Location::Boundary
                                                               : Location::Inside;
      EXPECT_EQ(point_in_convex_polygon(p, sq), ref) << x << "," << y;
    }
  }
  auto meets = [&](P2 p, P2 q) { return segment_meets_convex_polygon(p.data(), q.data(), sq); };
  EXPECT_FALSE(meets({0, 0}, {4, 0}));    // along an edge
  EXPECT_FALSE(meets({-1, 0}, {5, 0}));   // along an edge, beyond both ends
  EXPECT_FALSE(meets({-1, -1}, {0, 0}));  // ends at a corner from outside
  EXPECT_FALSE(meets({-1, 1}, {1, -1}));  // tangent at the corner (0,0)
  EXPECT_FALSE(meets({5, 5}, {6, 1}));
  EXPECT_FALSE(meets({2, 2}, {2, 2}));  // empty open segment
  EXPECT_TRUE(meets({-1, -1}, {1, 1}));  // through the corner into the interior
  EXPECT_TRUE(meets({1, 1}, {2, 3}));    // inside
  EXPECT_TRUE(meets({0, 2}, {4, 2}));    // boundary to boundary through interior
  EXPECT_TRUE(meets({0, 0}, {4, 4}));    // diagonal, corner to corner
  EXPECT_FALSE(meets({4, 4}, {9, 9}));   // starts at a corner, goes away
  EXPECT_FALSE(meets({-3, 2}, {2, 7}));   // line y = x + 5 passes above
  EXPECT_FALSE(meets({-3, 1}, {2, 6}));   // y = x + 4: tangent at corner (0,4)
  EXPECT_TRUE(meets({-3, 0}, {2, 6}));    // enters through the left edge
}

// Reference for the open segment vs the open square (0,4)^2: the set of
// t in (0,1) with p + t d strictly inside, by exact rational clipping.
bool ref_segment_square(const long* p, const long* q) {
  if (p[0] == q[0] && p[1] == q[1]) return false;  // the open segment is empty
  Q lo(0), hi(1);
  for (int k = 0; k < 2; ++k) {
    long d = q[k] - p[k];
    for (long bound : {0L, 4L}) {
      // want p + t d > 0 (bound 0) or < 4 (bound 4)
      long sgn = bound == 0 ? 1 : -1;  // sgn*(p + t d - bound) > 0
      long c0 = sgn * (p[k] - bound), c1 = sgn * d;
      if (c1 == 0) {
        if (c0 <= 0) return false;
      } else if (c1 > 0) {
        lo = std::max(lo, Q(-c0, c1), [](Q x, Q y) { return x < y; });
      } else {
        hi = std::min(hi, Q(-c0, c1), [](Q x, Q y) { return x < y; });
      }
    }
  }
  return lo < hi;
}

TEST(Intersect2d, SegmentConvexPolygonRandomMatchesClipping) {
  const std::vector<double> sq = {0, 0, 4, 0, 4, 4, 0, 4};
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<long> c(-2, 6);
  int yes = 0;
  for (int it = 0; it < 20000; ++it) {
    long p[2] = {c(rng), c(rng)}, q[2] = {c(rng), c(rng)};
    double dp[2] = {double(p[0]), double(p[1])}, dq[2] = {double(q[0]), double(q[1])};
    bool ref = ref_segment_square(p, q);
    yes += ref;
    ASSERT_EQ(segment_meets_convex_polygon(dp, dq, sq), ref)
        << p[0] << "," << p[1] << " " << q[0] << "," << q[1];
  }
  EXPECT_GT(yes, 1000);
  EXPECT_LT(yes, 19000);
}

// ---- 3D ----------------------------------------------------------------------

TEST(Intersect3d, PointInTetrahedron) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  const double in[3] = {0.25, 0.25, 0.25}, face[3] = {0.25, 0.25, 0},
               edge[3] = {0.5, 0.5, 0}, out[3] = {0.5, 0.5, 0x1p-52},
               out2[3] = {-0x1p-60, 0.25, 0.25};
  for (int flip = 0; flip < 2; ++flip) {
    const double* bb = flip ? c : b;
    const double* cc = flip ? b : c;
    EXPECT_EQ(point_in_tetrahedron(in, a, bb, cc, d), Location::Inside);
    EXPECT_EQ(point_in_tetrahedron(face, a, bb, cc, d), Location::Boundary);
    EXPECT_EQ(point_in_tetrahedron(edge, a, bb, cc, d), Location::Boundary);
    EXPECT_EQ(point_in_tetrahedron(a, a, bb, cc, d), Location::Boundary);
    EXPECT_EQ(point_in_tetrahedron(out, a, bb, cc, d), Location::Outside);
    EXPECT_EQ(point_in_tetrahedron(out2, a, bb, cc, d), Location::Outside);
  }
}

TEST(Intersect3d, SegmentTriangleConstructed) {
  const double a[3] = {0, 0, 0}, b[3] = {4, 0, 0}, c[3] = {0, 4, 0};
  auto cls = [&](P3 p, P3 q) { return segment_triangle(p.data(), q.data(), a, b, c); };
  EXPECT_EQ(cls({1, 1, -1}, {1, 1, 1}), SegTri::Cross);
  EXPECT_EQ(cls({1, 1, 0}, {1, 1, 1}), SegTri::Touch);    // endpoint on triangle
  EXPECT_EQ(cls({2, 2, -1}, {2, 2, 1}), SegTri::Touch);   // through the hypotenuse
  EXPECT_EQ(cls({0, 0, -1}, {0, 0, 1}), SegTri::Touch);   // through a vertex
  EXPECT_EQ(cls({5, 5, -1}, {5, 5, 1}), SegTri::None);
  EXPECT_EQ(cls({1, 1, 1}, {2, 1, 3}), SegTri::None);     // above
  EXPECT_EQ(cls({-1, 1, 0}, {5, 1, 0}), SegTri::Touch);   // coplanar crossing
  EXPECT_EQ(cls({-1, 5, 0}, {5, 5, 0}), SegTri::None);    // coplanar, outside
  EXPECT_EQ(cls({1, 1, 0}, {1, 1, 0}), SegTri::Touch);    // coplanar point inside
  EXPECT_EQ(cls({2, 2.5, 0}, {2.5, 2, 0}), SegTri::None);  // coplanar just outside
  EXPECT_EQ(cls({1, 1, 0x1p-60}, {1, 1, 1}), SegTri::None);
  EXPECT_EQ(cls({1, 1, -0x1p-60}, {1, 1, 1}), SegTri::Cross);
}

// Independent reference by Cramer's rule on p + t(q-p) = a + u(b-a) + v(c-a),
// for the non-coplanar case (returns false if the system is singular).
bool ref_segtri(const long* p, const long* q, const long* a, const long* b, const long* c,
                SegTri& out) {
  long m[3][3], r[3];
  for (int k = 0; k < 3; ++k) {
    m[k][0] = q[k] - p[k];
    m[k][1] = a[k] - b[k];
    m[k][2] = a[k] - c[k];
    r[k] = a[k] - p[k];
  }
  auto det = [](long x[3][3]) {
    return x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
           x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
           x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0]);
  };
  long dm = det(m);
  if (dm == 0) return false;
  Q sol[3];
  for (int j = 0; j < 3; ++j) {
    long mj[3][3];
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) mj[k][l] = l == j ? r[k] : m[k][l];
    sol[j] = Q(det(mj), dm);
  }
  Q t = sol[0], u = sol[1], v = sol[2], w = Q(1) - u - v, zero(0), one(1);
  if (t < zero || one < t || u < zero || v < zero || w < zero) {
    out = SegTri::None;
  } else if (zero < t && t < one && zero < u && zero < v && zero < w) {
    out = SegTri::Cross;
  } else {
    out = SegTri::Touch;
  }
  return true;
}

TEST(Intersect3d, SegmentTriangleRandomMatchesCramer) {
  std::mt19937_64 rng(14);
  std::uniform_int_distribution<long> c(-2, 2);
  int counts[3] = {0, 0, 0};
  for (int it = 0; it < 30000; ++it) {
    long v[5][3];
    double d[5][3];
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 3; ++k) d[i][k] = std::ldexp(double(v[i][k] = c(rng)), 40);
    // skip degenerate triangles
    long e1[3], e2[3];
    for (int k = 0; k < 3; ++k) e1[k] = v[3][k] - v[2][k], e2[k] = v[4][k] - v[2][k];
    if (e1[1] * e2[2] - e1[2] * e2[1] == 0 && e1[2] * e2[0] - e1[0] * e2[2] == 0 &&
        e1[0] * e2[1] - e1[1] * e2[0] == 0)
      continue;
    SegTri ref;
    if (!ref_segtri(v[0], v[1], v[2], v[3], v[4], ref)) continue;
    ++counts[int(ref)];
    ASSERT_EQ(segment_triangle(d[0], d[1], d[2], d[3], d[4]), ref) << it;
    ASSERT_EQ(segment_triangle(d[1], d[0], d[3], d[4], d[2]), ref) << it;
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(counts[k], 100);
}

// Triangles with nothing shared meet iff an edge of one meets the other
// (segment_triangle, checked against Cramer above): triangles_intersect
// settles most pairs by its plane-side tests first, and must agree with
// that definition, on a small grid where coplanar and touching pairs are
// common.
TEST(Intersect3d, TrianglesRandomMatchEdgeDefinition) {
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<long> c(-2, 2);
  auto flat = [](const double (*p)[3]) {
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) e1[k] = p[1][k] - p[0][k], e2[k] = p[2][k] - p[0][k];
    return e1[1] * e2[2] - e1[2] * e2[1] == 0 && e1[2] * e2[0] - e1[0] * e2[2] == 0 &&
           e1[0] * e2[1] - e1[1] * e2[0] == 0;
  };
  int hits = 0, misses = 0, coplanar_hits = 0;
  for (int it = 0; it < 40000; ++it) {
    double t[3][3], s[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) t[i][k] = double(c(rng)), s[i][k] = double(c(rng)) + (k == 2 && it % 3 == 0 ? 0.5 : 0);
    if (it % 4 == 0)  // coplanar pairs: z = 0 for both
      for (int i = 0; i < 3; ++i) t[i][2] = s[i][2] = 0;
    if (flat(t) || flat(s)) continue;
    const double* tp[3] = {t[0], t[1], t[2]};
    const double* sp[3] = {s[0], s[1], s[2]};
    bool want = false;
    for (int k = 0; k < 3 && !want; ++k)
      want = segment_triangle(tp[k], tp[(k + 1) % 3], sp[0], sp[1], sp[2]) != SegTri::None ||
             segment_triangle(sp[k], sp[(k + 1) % 3], tp[0], tp[1], tp[2]) != SegTri::None;
    ASSERT_EQ(triangles_intersect(tp, sp), want) << it;
    ASSERT_EQ(triangles_intersect(sp, tp), want) << it;
    (want ? hits : misses) += 1;
    if (want && it % 4 == 0) ++coplanar_hits;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
  EXPECT_GT(coplanar_hits, 300);
}

TEST(Intersect3d, TrianglesSharedVerticesAndDegenerateContacts) {
  auto tt = [](std::array<P3, 3> t, std::array<P3, 3> s, std::array<long, 3> it,
               std::array<long, 3> is) {
    const double* tp[3] = {t[0].data(), t[1].data(), t[2].data()};
    const double* sp[3] = {s[0].data(), s[1].data(), s[2].data()};
    bool r = triangles_intersect(tp, sp, it.data(), is.data());
    // Symmetric in the two triangles and in the vertex order.
    EXPECT_EQ(triangles_intersect(sp, tp, is.data(), it.data()), r);
    const double* tr[3] = {tp[1], tp[2], tp[0]};
    const long itr[3] = {it[1], it[2], it[0]};
    EXPECT_EQ(triangles_intersect(tr, sp, itr, is.data()), r);
    // Declaring shared vertices can only remove contacts.
    if (r) {
      EXPECT_TRUE(triangles_intersect(tp, sp));
    }
    return r;
  };
  const P3 o{0, 0, 0}, x{4, 0, 0}, y{0, 4, 0};
  const std::array<P3, 3> t{o, x, y};
  // Shared edge o-x, hinge (not coplanar): only the edge in common.
  EXPECT_FALSE(tt(t, {o, x, P3{1, 1, 3}}, {1, 2, 3}, {1, 2, 4}));
  EXPECT_TRUE(tt(t, {o, x, P3{1, 1, 3}}, {1, 2, 3}, {5, 6, 7}));  // undeclared: touch
  // Shared edge, coplanar on the opposite side: a flat continuation.
  EXPECT_FALSE(tt(t, {o, x, P3{1, -2, 0}}, {1, 2, 3}, {1, 2, 4}));
  // Shared edge, coplanar on the same side: folded over.
  EXPECT_TRUE(tt(t, {o, x, P3{3, 1, 0}}, {1, 2, 3}, {1, 2, 4}));
  // Shared vertex only, apart elsewhere.
  EXPECT_FALSE(tt(t, {o, P3{-1, -1, 1}, P3{-1, -2, 5}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex, the other triangle pierces t along a segment from o.
  EXPECT_TRUE(tt(t, {o, P3{1, 1, -1}, P3{1, 1, 1}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex, coplanar overlap inside the angle at o / opposite angle.
  EXPECT_TRUE(tt(t, {o, P3{2, 1, 0}, P3{1, 2, 0}}, {1, 2, 3}, {1, 8, 9}));
  EXPECT_FALSE(tt(t, {o, P3{-1, -2, 0}, P3{-2, -1, 0}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex, coplanar, s's edge from o runs along t's edge o-x.
  EXPECT_TRUE(tt(t, {o, P3{1, 0, 0}, P3{1, -1, 0}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex, one edge of s leaves o inside t's plane and angle.
  EXPECT_TRUE(tt(t, {o, P3{1, 1, 0}, P3{1, 1, 5}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex, s touches t's plane only at o, edge leaving along the
  // outside of t's angle.
  EXPECT_FALSE(tt(t, {o, P3{-1, 1, 0}, P3{-1, 1, 5}}, {1, 2, 3}, {1, 8, 9}));
  // Shared vertex and an undeclared coincident vertex: real contact.
  EXPECT_TRUE(tt(t, {o, P3{4, 0, 0}, P3{5, 0, 5}}, {1, 2, 3}, {1, 8, 9}));
  // No sharing: crossing, separated, vertex touching the interior, coplanar.
  EXPECT_TRUE(tt(t, {P3{1, 1, -1}, P3{1, 1, 1}, P3{3, 3, 1}}, {1, 2, 3}, {4, 5, 6}));
  EXPECT_FALSE(tt(t, {P3{1, 1, 0x1p-40}, P3{1, 2, 1}, P3{3, 3, 1}}, {1, 2, 3}, {4, 5, 6}));
  EXPECT_TRUE(tt(t, {P3{1, 1, 0}, P3{1, 2, 1}, P3{3, 3, 1}}, {1, 2, 3}, {4, 5, 6}));
  EXPECT_TRUE(tt(t, {P3{1, 1, 0}, P3{5, 1, 0}, P3{1, 5, 0}}, {1, 2, 3}, {4, 5, 6}));
  EXPECT_FALSE(tt(t, {P3{3, 3, 0}, P3{5, 3, 0}, P3{3, 5, 0}}, {1, 2, 3}, {4, 5, 6}));
  // Duplicate triangle.
  EXPECT_TRUE(tt(t, {x, y, o}, {1, 2, 3}, {2, 3, 1}));
}

// Cube [0,4]^3 with 12 outward triangles.
struct Cube {
  std::vector<double> xyz;
  std::vector<int> facets;
  Cube() {
    for (int i = 0; i < 8; ++i) {
      xyz.push_back(i & 1 ? 4 : 0);
      xyz.push_back(i & 2 ? 4 : 0);
      xyz.push_back(i & 4 ? 4 : 0);
    }
    // quads (ccw seen from outside), split into two triangles each
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& f : q) {
      facets.insert(facets.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    }
  }
};

TEST(Intersect3d, PointInConvexHull) {
  Cube cube;
  const ConvexHull prepared(cube.xyz, cube.facets);
  for (int x = -1; x <= 5; ++x)
    for (int y = -1; y <= 5; ++y)
      for (int z = -1; z <= 5; ++z) {
        const double p[3] = {double(x), double(y), double(z)};
        bool out = x < 0 || x > 4 || y < 0 || y > 4 || z < 0 || z > 4;
        bool bnd = x == 0 || x == 4 || y == 0 || y == 4 || z == 0 || z == 4;
        Location ref = out ? Location::Outside : bnd ? Location::Boundary : Location::Inside;
        ASSERT_EQ(point_in_convex_hull(p, cube.xyz, cube.facets), ref);
        ASSERT_EQ(point_in_convex_hull(p, prepared), ref);
      }
}

TEST(Intersect3d, TriangleConvexHullConstructed) {
  Cube cube;
  auto meets = [&](P3 a, P3 b, P3 c) {
    return triangle_meets_convex_hull(a.data(), b.data(), c.data(), cube.xyz, cube.facets);
  };
  EXPECT_FALSE(meets({0, 0, 4}, {4, 0, 4}, {0, 4, 4}));  // flat on the top face
  EXPECT_TRUE(meets({0, 0, 4 - 0x1p-40}, {4, 0, 4}, {0, 4, 4}));
  EXPECT_FALSE(meets({4, 0, 4}, {4, 4, 4}, {6, 2, 2}));  // along an edge, outside
  EXPECT_TRUE(meets({-10, -10, 1}, {10, -10, 1}, {0, 10, 1}));  // slices it, vertices out
  EXPECT_FALSE(meets({12, 0, 0}, {0, 12, 0}, {0, 0, 12}));  // x+y+z=12 touches a corner
  EXPECT_TRUE(meets({11, 0, 0}, {0, 11, 0}, {0, 0, 11}));
  EXPECT_TRUE(meets({-1, 2, 2}, {5, 2, 2}, {5, 2, 2}));   // segment through
  EXPECT_FALSE(meets({0, 0, 0}, {4, 0, 0}, {4, 0, 0}));   // segment along an edge
  EXPECT_FALSE(meets({-1, 0, 2}, {2, 0, 5}, {2, 0, 5}));  // segment in a face plane
  EXPECT_TRUE(meets({1, 1, 1}, {1, 1, 1}, {1, 1, 1}));    // point inside
  EXPECT_FALSE(meets({1, 1, 4}, {1, 1, 4}, {1, 1, 4}));   // point on a face
  EXPECT_FALSE(meets({5, 5, 5}, {6, 5, 5}, {5, 6, 5}));
}

// Reference: clip the triangle to the closed cube (exact rationals); it meets
// the open cube iff the average of the clipped polygon's vertices (a point of
// its relative interior) is strictly inside.
using QP = std::array<Q, 3>;
std::vector<QP> clip(const std::vector<QP>& poly, int k, Q bound, bool keep_above) {
  std::vector<QP> out;
  auto in = [&](const QP& p) { return keep_above ? bound <= p[k] : p[k] <= bound; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const QP &p = poly[i], &q = poly[(i + 1) % poly.size()];
    if (in(p)) out.push_back(p);
    if (in(p) != in(q)) {
      Q t = (bound - p[k]) / (q[k] - p[k]);
      QP x;
      for (int j = 0; j < 3; ++j) x[j] = p[j] + t * (q[j] - p[j]);
      out.push_back(x);
    }
  }
  return out;
}

bool ref_tri_cube(const long v[3][3]) {
  std::vector<QP> poly;
  for (int i = 0; i < 3; ++i) poly.push_back({Q(v[i][0]), Q(v[i][1]), Q(v[i][2])});
  for (int k = 0; k < 3; ++k) {
    poly = clip(poly, k, Q(0), true);
    poly = clip(poly, k, Q(4), false);
  }
  if (poly.empty()) return false;
  for (int k = 0; k < 3; ++k) {
    Q s(0);
    for (auto& p : poly) s = s + p[k];
    s = s / Q(static_cast<long>(poly.size()));
    if (!(Q(0) < s && s < Q(4))) return false;
  }
  return true;
}

TEST(Intersect3d, TriangleConvexHullRandomMatchesClipping) {
  Cube cube;
  const ConvexHull prepared(cube.xyz, cube.facets);
  std::mt19937_64 rng(15);
  std::uniform_int_distribution<long> c(-2, 6);
  int yes = 0;
  for (int it = 0; it < 4000; ++it) {
    long v[3][3];
    double d[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) d[i][k] = double(v[i][k] = c(rng));
    if (it % 3 == 0) {  // also segments
      for (int k = 0; k < 3; ++k) d[2][k] = double(v[2][k] = v[1][k]);
    }
    bool ref = ref_tri_cube(v);
    yes += ref;
    ASSERT_EQ(triangle_meets_convex_hull(d[0], d[1], d[2], cube.xyz, cube.facets), ref) << it;
    ASSERT_EQ(triangle_meets_convex_hull(d[1], d[2], d[0], prepared), ref) << it;
  }
  EXPECT_GT(yes, 400);
  EXPECT_LT(yes, 3600);
}

// Octahedron |x-2| + |y-2| + |z-2| <= 2: slanted facets and edges, so the
// edge x edge axes of the separating-axis test are exercised in general
// position. Reference: exact clipping by its 8 half-spaces, as above.
std::vector<QP> clip_plane(const std::vector<QP>& poly, const long* n, long h) {
  std::vector<QP> out;  // keep n.x <= h
  auto val = [&](const QP& p) { return Q(n[0]) * p[0] + Q(n[1]) * p[1] + Q(n[2]) * p[2]; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const QP &p = poly[i], &q = poly[(i + 1) % poly.size()];
    Q vp = val(p), vq = val(q);
    bool ip = vp <= Q(h), iq = vq <= Q(h);
    if (ip) out.push_back(p);
    if (ip != iq) {
      Q t = (Q(h) - vp) / (vq - vp);
      QP x;
      for (int j = 0; j < 3; ++j) x[j] = p[j] + t * (q[j] - p[j]);
      out.push_back(x);
    }
  }
  return out;
}

TEST(Intersect3d, TriangleOctahedronRandomMatchesClipping) {
  std::vector<double> xyz = {0, 2, 2, 4, 2, 2, 2, 0, 2, 2, 4, 2, 2, 2, 0, 2, 2, 4};
  std::vector<int> facets;
  std::vector<std::array<long, 4>> planes;  // n.x <= h
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) {
        int a = sx > 0 ? 1 : 0, b = sy > 0 ? 3 : 2, c = sz > 0 ? 5 : 4;
        if (sx * sy * sz > 0) facets.insert(facets.end(), {a, b, c});
        else facets.insert(facets.end(), {a, c, b});
        planes.push_back({sx, sy, sz, 2 + 2 * (sx + sy + sz)});
      }
  const ConvexHull hull(xyz, facets);
  // Facets really are outward: the centre is strictly inside.
  const double centre[3] = {2, 2, 2};
  ASSERT_EQ(point_in_convex_hull(centre, hull), Location::Inside);
  std::mt19937_64 rng(16);
  std::uniform_int_distribution<long> c(-1, 5);
  int yes = 0;
  for (int it = 0; it < 3000; ++it) {
    long v[3][3];
    double d[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) d[i][k] = double(v[i][k] = c(rng));
    std::vector<QP> poly;
    for (int i = 0; i < 3; ++i) poly.push_back({Q(v[i][0]), Q(v[i][1]), Q(v[i][2])});
    for (auto& pl : planes) poly = clip_plane(poly, pl.data(), pl[3]);
    bool ref = false;
    if (!poly.empty()) {
      QP m{Q(0), Q(0), Q(0)};
      for (auto& p : poly)
        for (int k = 0; k < 3; ++k) m[k] = m[k] + p[k] / Q(long(poly.size()));
      ref = true;
      for (auto& pl : planes)
        ref &= Q(pl[0]) * m[0] + Q(pl[1]) * m[1] + Q(pl[2]) * m[2] < Q(pl[3]);
    }
    yes += ref;
    ASSERT_EQ(triangle_meets_convex_hull(d[0], d[1], d[2], hull), ref) << it;
  }
  EXPECT_GT(yes, 300);
  EXPECT_LT(yes, 2700);
}

}  // namespace
