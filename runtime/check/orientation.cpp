#include "check/orientation.h"

#include "geom/predicates.h"

namespace mg::check {

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return pred::orient3d(a.data(), b.data(), c.data(), d.data());
}

int orient2d(const Vec3& a, const Vec3& b, const Vec3& c) {
  return pred::orient2d(a.data(), b.data(), c.data());
}

int orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  // (y, z) for axis x, (z, x) for y, (x, y) for z: right-handed, so the sign
  // is that of the normal's `axis` component.
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const double pa[2] = {a[size_t(i)], a[size_t(j)]}, pb[2] = {b[size_t(i)], b[size_t(j)]},
               pc[2] = {c[size_t(i)], c[size_t(j)]};
  return pred::orient2d(pa, pb, pc);
}

}  // namespace mg::check
