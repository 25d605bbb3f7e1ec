// Why these reductions are complete:
// - No shared vertex: if two closed triangles meet, some edge of one meets
//   the other (non-coplanar: the intersection is a segment on the planes'
//   common line whose endpoints lie on edges; coplanar: edges cross, or one
//   triangle contains the other and so its edges).
// - One shared vertex v, t = (v,a,b), s = (v,c,d): a common point x != v lies
//   on a ray from v inside both angles at v; along that ray t ends on ab and
//   s on cd, and the nearer end lies in the other triangle. So the closed
//   segments ab or cd meet the other triangle. Conversely such a point is
//   never v.
// - Shared edge vw: non-coplanar triangles meet only on the line vw; coplanar
//   ones overlap iff their third vertices lie on the same side of vw.
#include "check/triangle_intersection.h"

#include <cmath>

#include "check/orientation.h"

namespace mg::check {
namespace {

// The coordinate axis along which the plane of abc is steepest: dropping it
// projects the plane without degenerating it.
int drop_axis(const Vec3& a, const Vec3& b, const Vec3& c) {
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double n[3] = {std::abs(u[1] * v[2] - u[2] * v[1]), std::abs(u[2] * v[0] - u[0] * v[2]),
                 std::abs(u[0] * v[1] - u[1] * v[0])};
  return n[0] >= n[1] && n[0] >= n[2] ? 0 : (n[1] >= n[2] ? 1 : 2);
}

// Closed segments pq and ab, coplanar, projected along `axis`.
bool segments_meet_2d(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, int axis) {
  int o1 = orient2d_projected(p, q, a, axis), o2 = orient2d_projected(p, q, b, axis);
  int o3 = orient2d_projected(a, b, p, axis), o4 = orient2d_projected(a, b, q, axis);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  // x on the closed segment yz, given that the three are collinear.
  auto within = [i, j](const Vec3& x, const Vec3& y, const Vec3& z) {
    return std::min(y[i], z[i]) <= x[i] && x[i] <= std::max(y[i], z[i]) &&
           std::min(y[j], z[j]) <= x[j] && x[j] <= std::max(y[j], z[j]);
  };
  return (o1 == 0 && within(a, p, q)) || (o2 == 0 && within(b, p, q)) ||
         (o3 == 0 && within(p, a, b)) || (o4 == 0 && within(q, a, b));
}

bool point_in_triangle_2d(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  int s1 = orient2d_projected(a, b, p, axis), s2 = orient2d_projected(b, c, p, axis),
      s3 = orient2d_projected(c, a, p, axis);
  bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
  return !(neg && pos);
}

}  // namespace

bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp * sq > 0) return false;
  if (sp == 0 && sq == 0) {
    int axis = drop_axis(a, b, c);
    return point_in_triangle_2d(p, a, b, c, axis) || point_in_triangle_2d(q, a, b, c, axis) ||
           segments_meet_2d(p, q, a, b, axis) || segments_meet_2d(p, q, b, c, axis) ||
           segments_meet_2d(p, q, c, a, axis);
  }
  // The line pq meets the plane within [p,q]; it meets the closed triangle
  // iff it passes no edge on the wrong side.
  int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  bool neg = s1 < 0 || s2 < 0 || s3 < 0, pos = s1 > 0 || s2 > 0 || s3 > 0;
  return !(neg && pos);
}

bool triangles_intersect(const Mesh& m, const std::array<Index, 3>& t, const std::array<Index, 3>& s) {
  int shared = 0, ti[3] = {-1, -1, -1}, si[3] = {-1, -1, -1};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[size_t(i)] == s[size_t(j)]) {
        ti[shared] = i;
        si[shared] = j;
        ++shared;
      }
  auto P = [&m](Index v) -> const Vec3& { return m.point(v); };
  if (shared >= 3) return true;
  if (shared == 2) {
    const Vec3& v = P(t[size_t(ti[0])]);
    const Vec3& w = P(t[size_t(ti[1])]);
    const Vec3& a = P(t[size_t(3 - ti[0] - ti[1])]);
    const Vec3& b = P(s[size_t(3 - si[0] - si[1])]);
    if (orient3d(v, w, a, b) != 0) return false;
    int axis = drop_axis(v, w, a);
    return orient2d_projected(v, w, a, axis) == orient2d_projected(v, w, b, axis);
  }
  if (shared == 1) {
    const Vec3& a = P(t[size_t((ti[0] + 1) % 3)]);
    const Vec3& b = P(t[size_t((ti[0] + 2) % 3)]);
    const Vec3& c = P(s[size_t((si[0] + 1) % 3)]);
    const Vec3& d = P(s[size_t((si[0] + 2) % 3)]);
    return segment_meets_triangle(a, b, P(s[0]), P(s[1]), P(s[2])) ||
           segment_meets_triangle(c, d, P(t[0]), P(t[1]), P(t[2]));
  }
  for (int k = 0; k < 3; ++k) {
    if (segment_meets_triangle(P(t[size_t(k)]), P(t[size_t((k + 1) % 3)]), P(s[0]), P(s[1]), P(s[2])))
      return true;
    if (segment_meets_triangle(P(s[size_t(k)]), P(s[size_t((k + 1) % 3)]), P(t[0]), P(t[1]), P(t[2])))
      return true;
  }
  return false;
}

}  // namespace mg::check
