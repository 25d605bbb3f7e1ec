#include "csg/surface.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace mg::csg {

Tri Surface::box_test(const Box& b) const {
  // |d| is a lower bound of the distance to the surface: if it exceeds the
  // box radius the surface misses the box and f keeps the sign of the centre.
  double d = distance_bound(b.center());
  double r = b.radius();
  if (d > r) return Tri::No;
  if (d < -r) return Tri::Yes;
  return Tri::Maybe;
}

Box Surface::bounding_box() const {
  double inf = std::numeric_limits<double>::infinity();
  return {Vec3::Constant(-inf), Vec3::Constant(inf)};
}

bool apex_at(const Surface& s, const Vec3& p, double tol, Surface::Apex* out) {
  for (const Surface::Apex& a : s.apexes())
    if ((a.p - p).norm() <= tol) {
      *out = a;
      return true;
    }
  return false;
}

Vec3 apex_generator_point(const Surface::Apex& a, int side, double r, double phi) {
  const Vec3 ax = std::abs(a.axis.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = a.axis.cross(ax).normalized(), v = a.axis.cross(u);
  return a.p + r * (side * std::cos(a.half_angle) * a.axis +
                    std::sin(a.half_angle) * (std::cos(phi) * u + std::sin(phi) * v));
}

int same_surface(const Surface& a, const Surface& b, double tol) {
  if (a.is_quadric() != b.is_quadric()) return 0;
  if (!a.is_quadric()) return a.same_nonquadric(b);
  auto qa = a.quadric(), qb = b.quadric();
  double dp = 0, dm = 0;
  for (int i = 0; i < 10; ++i) {
    dp = std::max(dp, std::abs(qa[i] - qb[i]));
    dm = std::max(dm, std::abs(qa[i] + qb[i]));
  }
  if (dp <= tol) return 1;
  if (dm <= tol) return -1;
  return 0;
}

int same_coefficients(const double* a, const double* b, int n) {
  double dp = 0, dm = 0, m = 0;
  for (int k = 0; k < n; ++k) {
    dp = std::max(dp, std::abs(a[k] - b[k]));
    dm = std::max(dm, std::abs(a[k] + b[k]));
    m = std::max(m, std::abs(a[k]));
  }
  if (dp <= 1e-10 * m) return 1;
  if (dm <= 1e-10 * m) return -1;
  return 0;
}

namespace {

class Plane final : public Surface {
 public:
  Plane(const Vec3& p, const Vec3& n) : n_(n.normalized()), d_(n_.dot(p)), p_(p) {}
  double value(const Vec3& x) const override { return n_.dot(x) - d_; }
  Vec3 gradient(const Vec3&) const override { return n_; }
  Mat3 hessian(const Vec3&) const override { return Mat3::Zero(); }
  double hessian_bound(const Box&) const override { return 0; }
  double distance_bound(const Vec3& x) const override { return value(x); }
  // Exact: the range of a linear function over a box.
  Tri box_test(const Box& b) const override {
    double fc = value(b.center());
    double spread = 0.5 * n_.cwiseAbs().dot(b.hi - b.lo);
    if (fc - spread > 0) return Tri::No;
    if (fc + spread < 0) return Tri::Yes;
    return Tri::Maybe;
  }
  // An axis-parallel half-space bounds one side of one axis.
  Box bounding_box() const override {
    Box bb = Surface::bounding_box();
    for (int k = 0; k < 3; ++k) {
      if (std::abs(n_[k]) == 1.0) {
        if (n_[k] > 0) bb.hi[k] = d_;
        else bb.lo[k] = -d_;
      }
    }
    return bb;
  }
  std::array<double, 10> quadric() const override {
    std::array<double, 10> q{0, 0, 0, 0, 0, 0, n_[0], n_[1], n_[2], -d_};
    double m = 0;
    for (double v : q) m = std::max(m, std::abs(v));
    for (double& v : q) v /= m;
    return q;
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "plane(" << p_.transpose() << "; " << n_.transpose() << ")";
    return s.str();
  }

 private:
  Vec3 n_;
  double d_;
  Vec3 p_;
};

}  // namespace

std::unique_ptr<Surface> make_plane(const Vec3& p, const Vec3& n) {
  return std::make_unique<Plane>(p, n);
}

}  // namespace mg::csg
