// Second-order primitives: sphere, cylinder, ellipsoid, elliptic cylinder
// (all affine images of a ball, |P (x - c)| <= 1), the cone and the
// elliptic cone.
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>

#include "csg/surface.h"

namespace mg::csg {

namespace {

// Coefficients of x^T A x + b.x + c scaled to max |coef| = 1 (keeping sign).
std::array<double, 10> quadric_key(const Mat3& A, const Vec3& b, double c) {
  std::array<double, 10> q{A(0, 0), A(1, 1), A(2, 2), 2 * A(0, 1), 2 * A(0, 2), 2 * A(1, 2),
                           b[0], b[1], b[2], c};
  double m = 0;
  for (double v : q) m = std::max(m, std::abs(v));
  for (double& v : q) v /= m;
  return q;
}

double spectral_norm(const Mat3& m) {
  Eigen::JacobiSVD<Mat3> svd(m);
  return svd.singularValues()[0];
}

// f = s (|P (x - c)|^2 - 1) with s = 1 / (2 |P|), so that for a sphere or a
// circular cylinder f is (dist^2 - r^2) / (2 r) and |grad f| = 1 on it.
class AffineBall final : public Surface {
 public:
  AffineBall(std::string name, const Vec3& c, const Mat3& P, bool round)
      : name_(std::move(name)), c_(c), P_(P), M_(P.transpose() * P), round_(round) {
    pnorm_ = spectral_norm(P_);
    s_ = 1.0 / (2.0 * pnorm_);
  }
  double value(const Vec3& x) const override { return s_ * ((P_ * (x - c_)).squaredNorm() - 1); }
  Vec3 gradient(const Vec3& x) const override { return 2 * s_ * (M_ * (x - c_)); }
  Mat3 hessian(const Vec3&) const override { return 2 * s_ * M_; }
  double hessian_bound(const Box&) const override { return 2 * s_ * pnorm_ * pnorm_; }
  // |P y| - 1 is |P|-Lipschitz and vanishes on the surface.
  double distance_bound(const Vec3& x) const override {
    return ((P_ * (x - c_)).norm() - 1) / pnorm_;
  }
  Tri box_test(const Box& b) const override {
    if (!round_) return Surface::box_test(b);
    // Sphere: exact nearest and farthest box points from the centre.
    double r = 1.0 / pnorm_;
    if (b.min_dist(c_) > r) return Tri::No;
    if (b.max_dist(c_) < r) return Tri::Yes;
    return Tri::Maybe;
  }
  // x - c = P^+ u + t d with |u| <= 1 and d in the null space of P.
  Box bounding_box() const override {
    Box bb = Surface::bounding_box();
    Eigen::CompleteOrthogonalDecomposition<Mat3> cod(P_);
    Mat3 pinv = cod.pseudoInverse();
    Mat3 proj = pinv * P_;  // projector onto the bounded directions
    for (int k = 0; k < 3; ++k) {
      Vec3 ek = Vec3::Unit(k);
      if ((proj * ek - ek).norm() > 1e-12) continue;  // unbounded along axis k
      double ext = pinv.row(k).norm();
      bb.lo[k] = c_[k] - ext;
      bb.hi[k] = c_[k] + ext;
    }
    return bb;
  }
  std::array<double, 10> quadric() const override {
    return quadric_key(s_ * M_, -2 * s_ * (M_ * c_), s_ * (c_.dot(M_ * c_) - 1));
  }
  std::string describe() const override {
    std::ostringstream s;
    s << name_ << "(c=" << c_.transpose() << ")";
    return s.str();
  }

 private:
  std::string name_;
  Vec3 c_;
  Mat3 P_, M_;
  bool round_;
  double pnorm_, s_;
};

// Cone: rho^2 = w^2 with w = ra + k t, t the axial coordinate from a and rho
// the distance from the axis. f = s (rho^2 - w^2) is negative inside both
// nappes; s = 1 / (2 max(ra, rb) sqrt(1 + k^2)).
class Cone final : public Surface {
 public:
  Cone(const Vec3& a, double ra, const Vec3& b, double rb) : a_(a), ra_(ra) {
    double len = (b - a).norm();
    e_ = (b - a) / len;
    k_ = (rb - ra) / len;
    q_ = std::sqrt(1 + k_ * k_);
    s_ = 1.0 / (2.0 * std::max(ra, rb) * q_);
  }
  double value(const Vec3& x) const override {
    Vec3 y = x - a_;
    double t = e_.dot(y), w = ra_ + k_ * t;
    return s_ * (y.squaredNorm() - t * t - w * w);
  }
  Vec3 gradient(const Vec3& x) const override {
    Vec3 y = x - a_;
    double t = e_.dot(y), w = ra_ + k_ * t;
    return s_ * (2 * y - 2 * t * e_ - 2 * k_ * w * e_);
  }
  Mat3 hessian(const Vec3&) const override {
    return s_ * (2 * Mat3::Identity() - 2 * (1 + k_ * k_) * e_ * e_.transpose());
  }
  double hessian_bound(const Box&) const override { return 2 * s_ * std::max(1.0, k_ * k_); }
  // rho - |w| is sqrt(1 + k^2)-Lipschitz (orthogonal gradient parts).
  double distance_bound(const Vec3& x) const override {
    Vec3 y = x - a_;
    double t = e_.dot(y);
    double rho = std::sqrt(std::max(0.0, y.squaredNorm() - t * t));
    return (rho - std::abs(ra_ + k_ * t)) / q_;
  }
  std::array<double, 10> quadric() const override {
    Mat3 Q = Mat3::Identity() - (1 + k_ * k_) * e_ * e_.transpose();
    Vec3 lin = -2 * (Q * a_) - 2 * ra_ * k_ * e_;
    double c = a_.dot(Q * a_) + 2 * ra_ * k_ * e_.dot(a_) - ra_ * ra_;
    return quadric_key(s_ * Q, s_ * lin, s_ * c);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "cone(a=" << a_.transpose() << ", ra=" << ra_ << ", k=" << k_ << ")";
    return s.str();
  }
  // w = ra + k t vanishes at t = -ra / k (a cylinder, k = 0, has none).
  std::vector<Apex> apexes() const override {
    if (!(std::abs(k_) > 0)) return {};
    Apex a;
    a.p = a_ - (ra_ / k_) * e_;
    a.axis = e_;
    a.half_angle = std::atan(std::abs(k_));
    if (!std::isfinite(a.p.squaredNorm())) return {};
    return {a};
  }

 private:
  Vec3 a_, e_;
  double ra_, k_, q_, s_;
};

// Elliptic cone (Netgen's ellipticcone): the ellipse {a + s1 vl + s2 vs :
// s1^2 + s2^2 = 1} grows linearly along the unit normal n of its plane, to
// r times its size at height h. With Q the first two rows of
// [vl vs n]^-1 (Q y = (s1, s2) for y = x - a; Q n = 0), t = n.y and
// w = 1 + k t, k = (r - 1) / h: f = s (|Q y|^2 - w^2), negative inside
// both nappes (a quadric, like Cone). s = 1 / (2 max(1, r) L) with
// L = sqrt(|Q|^2 + k^2) keeps |grad f| near 1 between the two ellipses.
class EllipticCone final : public Surface {
 public:
  EllipticCone(const Vec3& a, const Vec3& vl, const Vec3& vs, double h, double r)
      : a_(a), vl_(vl), vs_(vs), h_(h), r_(r) {
    n_ = vl.cross(vs).normalized();
    Mat3 V;
    V << vl, vs, n_;
    Mat3 P = V.inverse();
    P.row(2).setZero();
    M_ = P.transpose() * P;
    k_ = (r - 1) / h;
    lip_ = std::sqrt(std::pow(spectral_norm(P), 2) + k_ * k_);
    s_ = 1.0 / (2.0 * std::max(1.0, r) * lip_);
    A_ = M_ - k_ * k_ * n_ * n_.transpose();
    hessian_bound_ = 2 * s_ * spectral_norm(A_);
  }
  double value(const Vec3& x) const override {
    const Vec3 y = x - a_;
    const double w = 1 + k_ * n_.dot(y);
    return s_ * (y.dot(M_ * y) - w * w);
  }
  Vec3 gradient(const Vec3& x) const override {
    const Vec3 y = x - a_;
    const double w = 1 + k_ * n_.dot(y);
    return 2 * s_ * (M_ * y - k_ * w * n_);
  }
  Mat3 hessian(const Vec3&) const override { return 2 * s_ * A_; }
  double hessian_bound(const Box&) const override { return hessian_bound_; }
  // |Q y| - |w| vanishes on the surface, has the sign of f and is
  // L-Lipschitz (its two parts have orthogonal gradients: Q n = 0).
  double distance_bound(const Vec3& x) const override {
    const Vec3 y = x - a_;
    return (std::sqrt(std::max(0.0, y.dot(M_ * y))) - std::abs(1 + k_ * n_.dot(y))) / lip_;
  }
  // x^T A x - 2 (A a + k n).x + a.A a + 2 k n.a - 1, times s.
  std::array<double, 10> quadric() const override {
    return quadric_key(s_ * A_, -2 * s_ * (A_ * a_ + k_ * n_),
                       s_ * (a_.dot(A_ * a_) + 2 * k_ * n_.dot(a_) - 1));
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "ellipticcone(a=" << a_.transpose() << ", vl=" << vl_.transpose() << ", vs=" << vs_.transpose()
      << ", h=" << h_ << ", r=" << r_ << ")";
    return s.str();
  }

 private:
  Vec3 a_, vl_, vs_, n_;
  double h_, r_;
  Mat3 M_, A_;
  double k_, lip_, s_, hessian_bound_;
};

}  // namespace

std::unique_ptr<Surface> make_elliptic_cone(const Vec3& a, const Vec3& vl, const Vec3& vs, double h,
                                            double r) {
  return std::make_unique<EllipticCone>(a, vl, vs, h, r);
}

std::unique_ptr<Surface> make_sphere(const Vec3& c, double r) {
  return std::make_unique<AffineBall>("sphere", c, Mat3::Identity() / r, true);
}

std::unique_ptr<Surface> make_cylinder(const Vec3& a, const Vec3& b, double r) {
  Vec3 e = (b - a).normalized();
  Mat3 P = (Mat3::Identity() - e * e.transpose()) / r;
  return std::make_unique<AffineBall>("cylinder", a, P, false);
}

std::unique_ptr<Surface> make_cone(const Vec3& a, double ra, const Vec3& b, double rb) {
  return std::make_unique<Cone>(a, ra, b, rb);
}

std::unique_ptr<Surface> make_ellipsoid(const Vec3& c, const Vec3& v1, const Vec3& v2,
                                        const Vec3& v3) {
  Mat3 V;
  V << v1, v2, v3;
  return std::make_unique<AffineBall>("ellipsoid", c, V.inverse(), false);
}

std::unique_ptr<Surface> make_elliptic_cylinder(const Vec3& a, const Vec3& v1, const Vec3& v2) {
  Mat3 V;
  V << v1, v2, v1.cross(v2);
  Mat3 P = V.inverse();
  P.row(2).setZero();  // no constraint along v1 x v2
  return std::make_unique<AffineBall>("ellipticcylinder", a, P, false);
}

}  // namespace mg::csg
