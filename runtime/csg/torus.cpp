// Torus: the quartic f = s (q^2 - 4 R^2 rho^2), q = |y|^2 + R^2 - r^2,
// y = x - c, rho the distance from the axis. For r < R,
// q^2 - 4R^2 rho^2 = ((rho - R)^2 + h^2 - r^2) ((rho + R)^2 + h^2 - r^2) and the
// second factor is positive, so f < 0 exactly inside the tube.
// s = 1 / (8 R^2 r) makes |grad f| about 1 on the surface.
#include <cmath>
#include <sstream>

#include "csg/surface.h"

namespace mg::csg {

namespace {

class Torus final : public Surface {
 public:
  Torus(const Vec3& c, const Vec3& n, double R, double r)
      : c_(c), n_(n.normalized()), R_(R), r_(r), s_(1.0 / (8 * R * R * r)) {
    // Canonical axis direction, so that n and -n give the same key.
    for (int k = 0; k < 3; ++k) {
      if (n_[k] != 0) {
        if (n_[k] < 0) n_ = -n_;
        break;
      }
    }
  }
  double value(const Vec3& x) const override {
    Vec3 y = x - c_;
    double y2 = y.squaredNorm(), h = n_.dot(y);
    double q = y2 + R_ * R_ - r_ * r_;
    return s_ * (q * q - 4 * R_ * R_ * (y2 - h * h));
  }
  Vec3 gradient(const Vec3& x) const override {
    Vec3 y = x - c_;
    double h = n_.dot(y);
    double q = y.squaredNorm() + R_ * R_ - r_ * r_;
    return s_ * (4 * q * y - 8 * R_ * R_ * (y - h * n_));
  }
  Mat3 hessian(const Vec3& x) const override {
    Vec3 y = x - c_;
    double q = y.squaredNorm() + R_ * R_ - r_ * r_;
    return s_ * (4 * q * Mat3::Identity() + 8 * y * y.transpose() -
                 8 * R_ * R_ * (Mat3::Identity() - n_ * n_.transpose()));
  }
  // Triangle inequality on the three terms of the Hessian with |y| <= Y.
  double hessian_bound(const Box& b) const override {
    double Y = (b.center() - c_).norm() + b.radius();
    double qmax = std::max(std::abs(Y * Y + R_ * R_ - r_ * r_), std::abs(R_ * R_ - r_ * r_));
    return s_ * (4 * qmax + 8 * Y * Y + 8 * R_ * R_);
  }
  // d/dy_k of the Hessian is s (8 y_k I + 8 (e_k y^T + y e_k^T)).
  double third_bound(const Box& b) const override {
    double Y = (b.center() - c_).norm() + b.radius();
    return s_ * 24 * Y;
  }
  // Exact signed distance to the tube surface (1-Lipschitz).
  double distance_bound(const Vec3& x) const override {
    Vec3 y = x - c_;
    double h = n_.dot(y);
    double rho = std::sqrt(std::max(0.0, y.squaredNorm() - h * h));
    return std::hypot(rho - R_, h) - r_;
  }
  Box bounding_box() const override {
    Box bb;
    for (int k = 0; k < 3; ++k) {
      double ext = R_ * std::sqrt(std::max(0.0, 1 - n_[k] * n_[k])) + r_;
      bb.lo[k] = c_[k] - ext;
      bb.hi[k] = c_[k] + ext;
    }
    return bb;
  }
  bool is_quadric() const override { return false; }
  double tube_radius() const override { return r_; }
  bool torus(TorusShape* out) const override {
    *out = {c_, n_, R_, r_};
    return true;
  }
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const Torus*>(&o);
    if (!t) return 0;
    double scale = R_ + c_.norm();
    double tol = 1e-10 * scale;
    bool same = (t->c_ - c_).norm() <= tol && (t->n_ - n_).norm() <= 1e-10 &&
                std::abs(t->R_ - R_) <= tol && std::abs(t->r_ - r_) <= tol;
    return same ? 1 : 0;
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "torus(c=" << c_.transpose() << ", n=" << n_.transpose() << ", R=" << R_
      << ", r=" << r_ << ")";
    return s.str();
  }

 private:
  Vec3 c_, n_;
  double R_, r_, s_;
};

}  // namespace

std::unique_ptr<Surface> make_torus(const Vec3& c, const Vec3& n, double R, double r) {
  return std::make_unique<Torus>(c, n, R, r);
}

}  // namespace mg::csg
