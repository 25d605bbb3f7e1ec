#include "csg/revolution_cap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace mg::csg {

namespace {

// The conic in coordinates (w, r) = (u - u0, r) at the axis point, divided
// by b0 = dg/du there: G = a w^2 + c w r + d r^2 + w. Its terms in r alone
// and the constant vanish (the point is on the conic, the tangent is at a
// right angle to the axis: dg/dr = 0 there), so they are set to exactly 0.
// The root of G(w, r) = 0 through the axis point is psi(r) on the branch
// where dG/dw = 2 a w + 1 + c r = sqrt(D) > 0, D = (1 + c r)^2 - 4 a d r^2.
struct Graph {
  double a = 0, c = 0, d = 0;
  double sigma = 1;  // the sign of b0: g = b0 G, G ~ (w - psi) dG/dw

  Graph(const CurveSegment& s, int end, const Quadratic2& g) {
    const double u0 = s.p[end][0];
    const double b0 = 2 * g.A(0, 0) * u0 + g.b[0];
    a = g.A(0, 0) / b0;
    c = 2 * g.A(0, 1) / b0;
    d = g.A(1, 1) / b0;
    sigma = b0 > 0 ? 1 : -1;
  }
  double disc(double r) const { return (1 + c * r) * (1 + c * r) - 4 * a * d * r * r; }
  // D = 1 + 2 c r + q r^2 > 0 on [0, R]? (D(0) = 1.)
  bool positive_on(double R) const {
    const double q = c * c - 4 * a * d;
    if (!(disc(R) > 0)) return false;
    if (q > 0) {
      const double rs = -c / q;  // the minimum of D
      if (rs > 0 && rs < R && !(1 - c * c / q > 0)) return false;
    }
    return true;
  }
};

// psi and its derivatives at r: d1r = psi'/r and br = (psi'' - psi'/r)/r,
// the terms of the Hessian and third derivative of psi(|q|) that carry
// 1/r (both bounded at r = 0: psi'(0) = 0 and psi'' - psi'/r = 3 psi3 r +
// O(r^2)).
struct Jet {
  double psi = 0, d1 = 0, d1r = 0, d2 = 0, d3 = 0, br = 0;
};

// By implicit differentiation of G(psi(r), r) = 0 (G's second derivatives
// constant): psi' = -G_r / G_w, psi'' = -(G_ww psi'^2 + 2 G_wr psi' +
// G_rr) / G_w, psi''' = -3 psi'' (G_ww psi' + G_wr) / G_w, G_w = sqrt(D).
// psi by the form without cancellation: -2 d r^2 / (B + sqrt D) for B =
// 1 + c r > 0 (always near the axis), else (sqrt D - B) / (2a).
Jet exact_jet(const Graph& g, double r) {
  Jet j;
  const double B = 1 + g.c * r, s = std::sqrt(std::max(g.disc(r), 1e-300));
  double pr;  // psi / r
  if (B > 0) {
    pr = -2 * g.d * r / (B + s);
    j.psi = pr * r;
  } else {
    j.psi = (s - B) / (2 * g.a);
    pr = j.psi / r;
  }
  j.d1 = -(g.c * j.psi + 2 * g.d * r) / s;
  j.d1r = -(g.c * pr + 2 * g.d) / s;
  j.d2 = -(2 * g.a * j.d1 * j.d1 + 2 * g.c * j.d1 + 2 * g.d) / s;
  j.d3 = -3 * j.d2 * (2 * g.a * j.d1 + g.c) / s;
  j.br = r > 0 ? (j.d2 - j.d1r) / r : 0.5 * j.d3;
  return j;
}

class RevolutionCap final : public Surface {
 public:
  RevolutionCap(const Vec3& p1, const Vec3& e, double u0, const Graph& g, double R, std::string what)
      : p1_(p1), e_(e), u0_(u0), g_(g), R_(R), what_(std::move(what)) {
    const Vec3 t = std::abs(e_[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    perp_ = (t - t.dot(e_) * e_).normalized();
    end_ = exact_jet(g_, R_);
    // Bounds of |psi'|, the Hessian's max(|psi''|, |psi'/r|) and the third
    // derivative's |psi'''| + 4 |br| per bin of [0, R]: the maxima of 9
    // samples a bin, taken over the bin and its neighbours and enlarged by
    // a quarter. psi is algebraic and smooth on [0, R] (D > 0 there), its
    // derivatives vary on the scale of the conic, far above R / 64.
    std::array<std::array<double, 3>, kBins> raw{};
    for (int i = 0; i < kBins; ++i)
      for (int k = 0; k <= 8; ++k) {
        const Jet j = exact_jet(g_, R_ * (i + k / 8.0) / kBins);
        raw[i][0] = std::max(raw[i][0], std::abs(j.d1));
        raw[i][1] = std::max({raw[i][1], std::abs(j.d2), std::abs(j.d1r)});
        raw[i][2] = std::max(raw[i][2], std::abs(j.d3) + 4 * std::abs(j.br));
      }
    for (int i = 0; i < kBins; ++i)
      for (int m = 0; m < 3; ++m) {
        double v = raw[i][m];
        if (i > 0) v = std::max(v, raw[i - 1][m]);
        if (i + 1 < kBins) v = std::max(v, raw[i + 1][m]);
        bound_[i][m] = 1.25 * v + 1e-12;
      }
  }

  double value(const Vec3& x) const override {
    double w, r;
    Vec3 n;
    local(x, &w, &r, &n);
    return g_.sigma * (w - jet(r).psi);
  }
  Vec3 gradient(const Vec3& x) const override {
    double w, r;
    Vec3 n;
    local(x, &w, &r, &n);
    return g_.sigma * (e_ - jet(r).d1 * n);
  }
  // Hess psi(|q|) = psi'' n n^T + (psi'/r) (P - n n^T), P the projection
  // across the axis: on the axis both are psi''(0) = -2d, so it is
  // continuous there (n arbitrary).
  Mat3 hessian(const Vec3& x) const override {
    double w, r;
    Vec3 n;
    local(x, &w, &r, &n);
    const Jet j = jet(r);
    const Mat3 nn = n * n.transpose(), P = Mat3::Identity() - e_ * e_.transpose();
    return -g_.sigma * (j.d2 * nn + j.d1r * (P - nn));
  }
  double hessian_bound(const Box& b) const override { return bound(b, 1); }
  // D^3 psi(|q|): with A = psi'/r, Bt = psi'' - psi'/r (Hess = A P + Bt n n^T)
  // and |Dn| <= 1/r: |A'| + |Bt'| + 2 |Bt| / r = |psi'''| + 4 |Bt / r|.
  // Bounded at the axis (psi'' - psi'/r = O(r)) but not continuous there.
  double third_bound(const Box& b) const override { return bound(b, 2); }
  // (w, r) is a 1-Lipschitz image of x, and f changes by at most
  // rho (1 + sup |psi'|) within rho of x: no zero there while that is
  // below |f(x)| (sup over [r - |f|, r + |f|], since rho <= |f|).
  double distance_bound(const Vec3& x) const override {
    double w, r;
    Vec3 n;
    local(x, &w, &r, &n);
    const double f = g_.sigma * (w - jet(r).psi), af = std::abs(f);
    const double m1 = range_bound(std::max(0.0, r - af), r + af, 0);
    return f / (1 + m1);
  }
  bool is_quadric() const override { return false; }
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const RevolutionCap*>(&o);
    if (!t) return 0;
    const double tol = 1e-10 * (1 + p1_.norm() + std::abs(u0_));
    if ((t->p1_ - p1_).norm() > tol || (t->e_ - e_).norm() > 1e-12 || std::abs(t->u0_ - u0_) > tol)
      return 0;
    const double m = std::max({std::abs(g_.a), std::abs(g_.c), std::abs(g_.d), 1.0});
    if (std::abs(t->g_.a - g_.a) + std::abs(t->g_.c - g_.c) + std::abs(t->g_.d - g_.d) > 1e-10 * m)
      return 0;
    if (std::abs(t->R_ - R_) > 1e-10 * R_) return 0;
    return t->g_.sigma == g_.sigma ? 1 : -1;
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "revolution cap of " << what_ << " (axis " << p1_.transpose() << "; " << e_.transpose()
      << "; apex at " << u0_ << ")";
    return s.str();
  }

 private:
  static constexpr int kBins = 64;

  void local(const Vec3& x, double* w, double* r, Vec3* n) const {
    const Vec3 y = x - p1_;
    const double u = e_.dot(y);
    *w = u - u0_;
    const Vec3 q = y - u * e_;
    *r = q.norm();
    *n = *r > 0 ? Vec3(q / *r) : perp_;
  }
  // Beyond R, psi's Taylor polynomial of degree 2 at R (C2 at R).
  Jet jet(double r) const {
    if (r <= R_) return exact_jet(g_, r);
    const double t = r - R_;
    Jet j;
    j.psi = end_.psi + end_.d1 * t + 0.5 * end_.d2 * t * t;
    j.d1 = end_.d1 + end_.d2 * t;
    j.d1r = j.d1 / r;
    j.d2 = end_.d2;
    j.d3 = 0;
    j.br = (j.d2 - j.d1r) / r;
    return j;
  }
  // Bound m (0: |psi'|, 1: Hessian, 2: third) over radii [lo, hi]: the
  // bins met inside [0, R]; beyond R exactly for the polynomial (psi' is
  // affine; psi'/r = psi''(R) + (psi'(R) - psi''(R) R) / r lies between
  // its values at R and at infinity; Bt / r = -(psi'(R) - psi''(R) R) / r^2).
  double range_bound(double lo, double hi, int m) const {
    double v = 0;
    if (lo <= R_) {
      const int i0 = std::clamp(static_cast<int>(lo / R_ * kBins), 0, kBins - 1);
      const int i1 = std::clamp(static_cast<int>(std::min(hi, R_) / R_ * kBins), 0, kBins - 1);
      for (int i = i0; i <= i1; ++i) v = std::max(v, bound_[i][m]);
    }
    if (hi > R_) {
      const double k = std::abs(end_.d1 - end_.d2 * R_);
      if (m == 0) v = std::max(v, std::abs(end_.d1) + std::abs(end_.d2) * (hi - R_));
      if (m == 1) v = std::max({v, std::abs(end_.d2), std::abs(end_.d1) / R_});
      if (m == 2) v = std::max(v, 4 * k / (R_ * R_));
    }
    return v;
  }
  double bound(const Box& b, int m) const {
    double w, r;
    Vec3 n;
    local(b.center(), &w, &r, &n);
    const double R = b.radius();
    return range_bound(std::max(0.0, r - R), r + R, m);
  }

  Vec3 p1_, e_, perp_;
  double u0_;
  Graph g_;
  double R_;
  Jet end_;
  std::array<std::array<double, 3>, kBins> bound_{};
  std::string what_;
};

}  // namespace

std::string revolution_cap_check(const CurveSegment& s, int end) {
  // The radius of a rational quadratic with control radii 0, r1, r2 (r1 >
  // 0: the tangent leaves the axis) has the derivative's numerator
  // w r1 (1-t)^2 + r2 t (1-t) + w (r2 - r1) t^2 (from the axis end): it
  // grows along the whole segment iff r2 > r1, and then the segment meets
  // no tangent parallel to the axis (where dG/dw = 0, D = 0), so it lies
  // on the branch psi over [0, r2].
  const double r1 = s.p[1][1], r2 = s.p[2 - end][1];
  if (!(r2 > r1))
    return "is a spline meeting the axis at a right angle, not symmetric about it, whose distance from the "
           "axis does not grow along it (a graph over the radius is needed): not supported yet";
  return "";
}

std::unique_ptr<Surface> make_revolution_cap(const Vec3& p1, const Vec3& e, const CurveSegment& s,
                                             int end, const Quadratic2& g, const std::string& what) {
  const Graph gr(s, end, g);
  // The exact graph up to R past the far end's radius r2, inside the
  // first zero of D (where the conic turns parallel to the axis).
  const double r2 = s.p[2 - end][1];
  double R = 1.25 * r2;
  for (int k = 0; k < 60 && !gr.positive_on(R); ++k) R = 0.5 * (r2 + R);
  return std::make_unique<RevolutionCap>(p1, e, s.p[end][0], gr, R, what);
}

}  // namespace mg::csg
