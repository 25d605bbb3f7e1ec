#include "check/orientation.h"

// Until geom/predicates.h is in the build: a floating-point filter with a
// static error bound, falling back to quad precision. (Replaced by the exact
// mg::pred predicates as soon as they land.)

#include <cmath>

namespace mg::check {
namespace {

template <class T>
int sign(T x) { return (x > 0) - (x < 0); }

int orient2d_xy(double ax, double ay, double bx, double by, double cx, double cy) {
  double l = (bx - ax) * (cy - ay), r = (by - ay) * (cx - ax);
  double det = l - r;
  double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  if (std::abs(det) > bound) return sign(det);
  __float128 L = (__float128(bx) - ax) * (__float128(cy) - ay);
  __float128 R = (__float128(by) - ay) * (__float128(cx) - ax);
  return sign(L - R);
}

}  // namespace

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
  double det = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
  double perm = std::abs(ux) * (std::abs(vy * wz) + std::abs(vz * wy)) +
                std::abs(uy) * (std::abs(vx * wz) + std::abs(vz * wx)) +
                std::abs(uz) * (std::abs(vx * wy) + std::abs(vy * wx));
  if (std::abs(det) > 7.7715611723761027e-16 * perm) return sign(det);
  using Q = __float128;
  Q Ux = Q(b[0]) - a[0], Uy = Q(b[1]) - a[1], Uz = Q(b[2]) - a[2];
  Q Vx = Q(c[0]) - a[0], Vy = Q(c[1]) - a[1], Vz = Q(c[2]) - a[2];
  Q Wx = Q(d[0]) - a[0], Wy = Q(d[1]) - a[1], Wz = Q(d[2]) - a[2];
  return sign(Ux * (Vy * Wz - Vz * Wy) - Uy * (Vx * Wz - Vz * Wx) + Uz * (Vx * Wy - Vy * Wx));
}

int orient2d(const Vec3& a, const Vec3& b, const Vec3& c) {
  return orient2d_xy(a[0], a[1], b[0], b[1], c[0], c[1]);
}

int orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return orient2d_xy(a[i], a[j], b[i], b[j], c[i], c[j]);
}

}  // namespace mg::check
