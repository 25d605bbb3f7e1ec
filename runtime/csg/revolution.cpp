#include "csg/revolution.h"

#include "csg/revolution_cap.h"
#include "csg/sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mg::csg {

namespace {

// f(x) = g(u, r), g = cuu u^2 + cur u r + crr r^2 + cu u + cr r + c0. With
// n = (x - p1 - u e) / r: grad f = g_u e + g_r n and
// Hess f = g_uu e e^T + g_ur (e n^T + n e^T) + g_rr n n^T + (g_r / r) (I - e e^T - n n^T).
// If g is even in r (cur = cr = 0: planes across the axis, conics
// symmetric about it) f is the quadric cuu u^2 + crr |q|^2 + cu u + c0,
// smooth on the axis too.
class RevolutionSurface final : public Surface {
 public:
  RevolutionSurface(const Vec3& p1, const Vec3& e, const Quadratic2& g, std::string what,
                    std::vector<Apex> tips = {})
      : p1_(p1), e_(e), what_(std::move(what)), tips_(std::move(tips)) {
    cuu_ = g.A(0, 0);
    cur_ = 2 * g.A(0, 1);
    crr_ = g.A(1, 1);
    cu_ = g.b[0];
    cr_ = g.b[1];
    c0_ = g.c;
    even_ = cur_ == 0 && cr_ == 0;
    // Any unit vector across the axis, for n on the axis itself.
    Vec3 t = std::abs(e_[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    perp_ = (t - t.dot(e_) * e_).normalized();
  }

  double value(const Vec3& x) const override {
    double u, r;
    Vec3 n;
    local(x, &u, &r, &n);
    return g(u, r);
  }
  Vec3 gradient(const Vec3& x) const override {
    double u, r;
    Vec3 n;
    local(x, &u, &r, &n);
    return gu(u, r) * e_ + gr(u, r) * n;
  }
  Mat3 hessian(const Vec3& x) const override {
    double u, r;
    Vec3 n;
    local(x, &u, &r, &n);
    const Mat3 P = Mat3::Identity() - e_ * e_.transpose();
    if (even_) return 2 * cuu_ * e_ * e_.transpose() + 2 * crr_ * P;
    const double rr = std::max(r, tiny());
    return 2 * cuu_ * e_ * e_.transpose() + cur_ * (e_ * n.transpose() + n * e_.transpose()) +
           2 * crr_ * n * n.transpose() + (gr(u, r) / rr) * (P - n * n.transpose());
  }
  double hessian_bound(const Box& b) const override {
    if (even_) return std::max(std::abs(2 * cuu_), std::abs(2 * crr_));
    double rmin, grmax;
    ranges(b, &rmin, &grmax);
    const double base = std::abs(2 * cuu_) + std::abs(cur_) + std::abs(2 * crr_);
    if (!(rmin > 0)) return kHuge;
    return base + grmax / rmin;
  }
  // Derivatives of n and of g_r / r: each brings a factor 1 / r.
  double third_bound(const Box& b) const override {
    if (even_) return 0;
    double rmin, grmax;
    ranges(b, &rmin, &grmax);
    if (!(rmin > 0)) return kHuge;
    return 3 * (std::abs(cur_) + std::abs(2 * crr_)) / rmin + 3 * grmax / (rmin * rmin);
  }
  // (u, r) is a 1-Lipschitz image of x, so the distance in the half plane
  // to the zero set of g bounds the distance in space from below. With
  // |g(y) - g(y0)| <= |grad g| rho + |H| rho^2 / 2 on the disc of radius rho
  // (H = 2A constant), g has no zero in the disc while that stays below
  // |g(y0)|: rho = 2|g| / (G + sqrt(G^2 + 2 |H| |g|)).
  double distance_bound(const Vec3& x) const override {
    double u, r;
    Vec3 n;
    local(x, &u, &r, &n);
    const double g0 = g(u, r), G = std::hypot(gu(u, r), gr(u, r));
    const double H = hnorm();
    const double d = 2 * std::abs(g0) / (G + std::sqrt(G * G + 2 * H * std::abs(g0)));
    return std::copysign(d, g0);
  }
  // Where g's zero set is an ellipse and g < 0 inside it (A positive
  // definite), {f <= 0} is that ellipse turned: a curve of arcs of one
  // conic only (no edges) is found as a closed surface from this box.
  Box bounding_box() const override {
    Mat2 A;
    A << cuu_, 0.5 * cur_, 0.5 * cur_, crr_;
    const Vec2 b(cu_, cr_);
    if (!(A(0, 0) > 0 && A.determinant() > 0)) return Surface::bounding_box();
    const Mat2 Ai = A.inverse();
    const Vec2 c = -0.5 * Ai * b;
    const double gc = c.dot(A * c) + b.dot(c) + c0_;
    if (!(gc < 0)) return Surface::bounding_box();
    const double hu = std::sqrt(-gc * Ai(0, 0)), hr = std::sqrt(-gc * Ai(1, 1));
    const double rmax = std::max(0.0, c[1] + hr);
    Box bb;
    for (int k = 0; k < 3; ++k) {
      const double a0 = p1_[k] + (c[0] - hu) * e_[k], a1 = p1_[k] + (c[0] + hu) * e_[k];
      const double ext = rmax * std::sqrt(std::max(0.0, 1 - e_[k] * e_[k]));
      bb.lo[k] = std::min(a0, a1) - ext;
      bb.hi[k] = std::max(a0, a1) + ext;
    }
    return bb;
  }
  bool is_quadric() const override { return even_; }
  std::array<double, 10> quadric() const override {
    // y = x - p1: cuu (e.y)^2 + crr (|y|^2 - (e.y)^2) + cu e.y + c0.
    const Mat3 M = cuu_ * e_ * e_.transpose() + crr_ * (Mat3::Identity() - e_ * e_.transpose());
    const Vec3 lin = -2 * (M * p1_) + cu_ * e_;
    const double c = p1_.dot(M * p1_) - cu_ * e_.dot(p1_) + c0_;
    std::array<double, 10> q{M(0, 0), M(1, 1), M(2, 2), 2 * M(0, 1), 2 * M(0, 2), 2 * M(1, 2),
                             lin[0], lin[1], lin[2], c};
    double m = 0;
    for (double v : q) m = std::max(m, std::abs(v));
    for (double& v : q) v /= m;
    return q;
  }
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const RevolutionSurface*>(&o);
    if (!t) return 0;
    const double tol = 1e-10 * (1 + p1_.norm());
    if ((t->p1_ - p1_).norm() > tol || (t->e_ - e_).norm() > 1e-12) return 0;
    const double a[6] = {cuu_, cur_, crr_, cu_, cr_, c0_};
    const double b[6] = {t->cuu_, t->cur_, t->crr_, t->cu_, t->cr_, t->c0_};
    return same_coefficients(a, b, 6);
  }
  // A spline reaching the axis at an angle: a tip whose tangent cone is the
  // circular cone of its tangent there (a singular point as a cone's apex);
  // one at each end that does (a lens: two).
  std::vector<Apex> apexes() const override { return tips_; }
  std::string describe() const override {
    std::ostringstream s;
    s << "revolution surface of " << what_ << " (axis " << p1_.transpose() << "; "
      << e_.transpose() << ")";
    return s.str();
  }

 private:
  static constexpr double kHuge = 1e150;

  double tiny() const { return 1e-300; }
  void local(const Vec3& x, double* u, double* r, Vec3* n) const {
    const Vec3 y = x - p1_;
    *u = e_.dot(y);
    const Vec3 q = y - *u * e_;
    *r = q.norm();
    *n = *r > 0 ? Vec3(q / *r) : perp_;
  }
  double g(double u, double r) const {
    return cuu_ * u * u + cur_ * u * r + crr_ * r * r + cu_ * u + cr_ * r + c0_;
  }
  double gu(double u, double r) const { return 2 * cuu_ * u + cur_ * r + cu_; }
  double gr(double u, double r) const { return cur_ * u + 2 * crr_ * r + cr_; }
  // Spectral norm of the constant Hessian of g.
  double hnorm() const {
    Mat2 H;
    H << 2 * cuu_, cur_, cur_, 2 * crr_;
    Eigen::SelfAdjointEigenSolver<Mat2> es(H);
    return es.eigenvalues().cwiseAbs().maxCoeff();
  }
  // The smallest distance from the axis over the box (from its ball) and
  // the largest |g_r| there (g_r is affine: at the corners of the (u, r)
  // rectangle).
  void ranges(const Box& b, double* rmin, double* grmax) const {
    double u, r;
    Vec3 n;
    local(b.center(), &u, &r, &n);
    const double R = b.radius();
    const double du = 0.5 * e_.cwiseAbs().dot(b.hi - b.lo);
    *rmin = std::max(0.0, r - R);
    const double rmax = r + R;
    *grmax = 0;
    for (double uu : {u - du, u + du})
      for (double rr : {*rmin, rmax}) *grmax = std::max(*grmax, std::abs(gr(uu, rr)));
  }

  Vec3 p1_, e_, perp_;
  double cuu_, cur_, crr_, cu_, cr_, c0_;
  bool even_;
  std::string what_;
  std::vector<Apex> tips_;
};

// The same zero set with inside and outside swapped, -f: a segment's
// surface must be negative on the solid's side (the node lists surfaces
// without flips), and for a cone's tip that may be the cone's outside.
class Complement final : public Surface {
 public:
  explicit Complement(std::unique_ptr<Surface> s) : s_(std::move(s)) {}
  double value(const Vec3& x) const override { return -s_->value(x); }
  Vec3 gradient(const Vec3& x) const override { return -s_->gradient(x); }
  Mat3 hessian(const Vec3& x) const override { return -s_->hessian(x); }
  double hessian_bound(const Box& b) const override { return s_->hessian_bound(b); }
  double third_bound(const Box& b) const override { return s_->third_bound(b); }
  double distance_bound(const Vec3& x) const override { return -s_->distance_bound(x); }
  Tri box_test(const Box& b) const override { return tri_not(s_->box_test(b)); }
  std::array<double, 10> quadric() const override {
    std::array<double, 10> q = s_->quadric();
    for (double& v : q) v = -v;
    return q;
  }
  bool is_quadric() const override { return s_->is_quadric(); }
  int same_nonquadric(const Surface&) const override { return 0; }
  std::string describe() const override { return "outside of " + s_->describe(); }
  std::vector<Apex> apexes() const override { return s_->apexes(); }

 private:
  std::unique_ptr<Surface> s_;
};

}  // namespace

Vec2 Revolution::to_plane(const Vec3& x) const {
  if (kind == Kind::Path) return path->local(x);
  const Vec3 y = x - p1;
  if (kind == Kind::Slide) return {X.dot(y), Y.dot(y)};
  const double u = e.dot(y);
  return {u, (y - u * e).norm()};
}

Rect2 Revolution::rect(const Box& b) const {
  const Vec2 c = to_plane(b.center());
  const Vec3 half = 0.5 * (b.hi - b.lo);
  if (kind == Kind::Slide) {
    const Vec2 d(X.cwiseAbs().dot(half), Y.cwiseAbs().dot(half));
    return {c - d, c + d};
  }
  if (kind == Kind::Path) {
    // u is 1-Lipschitz (a signed distance in the plane), v the height.
    const Vec2 d(b.radius(), path->Y.cwiseAbs().dot(half));
    return {c - d, c + d};
  }
  const double du = e.cwiseAbs().dot(half), R = b.radius();
  return {Vec2(c[0] - du, std::max(0.0, c[1] - R)), Vec2(c[0] + du, c[1] + R)};
}

namespace {

// The box of the curve's control points.
Rect2 curve_bounds(const Curve2d& c) {
  Rect2 r{Vec2::Constant(INFINITY), Vec2::Constant(-INFINITY)};
  for (const CurveSegment& s : c.segments) {
    const Rect2 b = s.bounds();
    r.lo = r.lo.cwiseMin(b.lo);
    r.hi = r.hi.cwiseMax(b.hi);
  }
  return r;
}

bool rects_meet(const Rect2& a, const Rect2& b) {
  return !(a.lo[0] > b.hi[0] || b.lo[0] > a.hi[0] || a.lo[1] > b.hi[1] || b.lo[1] > a.hi[1]);
}

}  // namespace

bool Revolution::may_meet(size_t k, const Box& b, const Rect2& r) const {
  const size_t ns = curve.segments.size();
  if (kind != Kind::Slide) return curve.segments[k].may_meet(r);
  // The box's range of the length along the path.
  const double sc = e.dot(b.center() - p1), ds = 0.5 * e.cwiseAbs().dot(b.hi - b.lo);
  if (k < ns) return sc + ds >= 0 && sc - ds <= length && curve.segments[k].may_meet(r);
  const double at = k == ns ? 0 : length;
  return sc - ds <= at && sc + ds >= at && rects_meet(r, curve_bounds(curve));
}

Tri Revolution::inside(const Vec3& x) const {
  double s = 0;
  if (kind == Kind::Slide) {
    s = e.dot(x - p1);
    if (s < 0 || s > length) return Tri::No;
  }
  const Vec2 q = to_plane(x);
  int n = 0;
  for (const CurveSegment& seg : curve.segments) {
    const int k = ray_crossings(seg, q);
    if (k < 0) return Tri::Maybe;
    n += k;
  }
  const Tri t = n % 2 ? Tri::Yes : Tri::No;
  if (kind == Kind::Slide && (s == 0 || s == length) && t == Tri::Yes) return Tri::Maybe;
  return t;
}

Box Revolution::bounding_box() const {
  if (kind == Kind::Path) {
    const Rect2 r = curve_bounds(curve);
    return path->bounds(std::max(std::abs(r.lo[0]), std::abs(r.hi[0])), r.lo[1], r.hi[1]);
  }
  if (kind == Kind::Slide) {
    const Rect2 r = curve_bounds(curve);
    Box b;
    b.lo = Vec3::Constant(INFINITY);
    b.hi = Vec3::Constant(-INFINITY);
    for (double u : {r.lo[0], r.hi[0]})
      for (double v : {r.lo[1], r.hi[1]})
        for (double s : {0.0, length}) {
          const Vec3 c = p1 + u * X + v * Y + s * e;
          b.lo = b.lo.cwiseMin(c);
          b.hi = b.hi.cwiseMax(c);
        }
    return b;
  }
  double umin = INFINITY, umax = -INFINITY, rmax = 0;
  for (const CurveSegment& s : curve.segments) {
    const Rect2 r = s.bounds();
    umin = std::min(umin, r.lo[0]);
    umax = std::max(umax, r.hi[0]);
    rmax = std::max(rmax, r.hi[1]);
  }
  Box b;
  for (int k = 0; k < 3; ++k) {
    const double a = p1[k] + umin * e[k], c = p1[k] + umax * e[k];
    const double ext = rmax * std::sqrt(std::max(0.0, 1 - e[k] * e[k]));
    b.lo[k] = std::min(a, c) - ext;
    b.hi[k] = std::max(a, c) + ext;
  }
  return b;
}

std::string check_revolution_curve(const Curve2d& c) {
  const auto& seg = c.segments;
  for (size_t k = 0; k + 1 < seg.size(); ++k)
    if (seg[k].index[2] != seg[k + 1].index[0])
      return "segment " + std::to_string(k + 2) + " does not start where segment " +
             std::to_string(k + 1) + " ends (point " + std::to_string(seg[k].index[2]) + ")";
  double len = 0;
  for (const Vec2& p : c.points) len = std::max(len, p.cwiseAbs().maxCoeff());
  for (const CurveSegment& s : seg)
    for (int j = 0; j < 3; ++j)
      if (s.index[j] > 0 && s.p[j][1] < 0)
        return "point " + std::to_string(s.index[j]) + " lies below the axis (y < 0)";
  const bool closed = seg.back().index[2] == seg.front().index[0];
  if (!closed && !(seg.front().p[0][1] == 0 && seg.back().p[2][1] == 0))
    return "the curve is neither closed nor ends on the axis (y = 0) at both ends";
  if (!closed && seg.size() == 1 && seg[0].line)
    return "the curve is a single line on the axis side: it bounds no region";
  for (size_t k = 0; k < seg.size(); ++k) {
    const CurveSegment& s = seg[k];
    for (int end : {0, 2}) {
      if (s.p[end][1] != 0) continue;
      const bool curve_end = !closed && ((k == 0 && end == 0) || (k + 1 == seg.size() && end == 2));
      if (!curve_end)
        return "point " + std::to_string(s.index[end]) +
               " lies on the axis inside the curve: only the curve's two ends may";
      // Meeting the axis at a right angle and symmetric about it keeps
      // the surface smooth there (a plane or an axis-symmetric conic); a
      // line or a spline at an angle is a tip, a singular point whose
      // tangent cone is circular, meshed as the cone primitive's apex is
      // (make_revolution_surface); a spline at a right angle that is not
      // symmetric would be a ridge.
      if (s.line) continue;
      const Vec2 d = s.p[1] - s.p[end];  // its tangent at the axis
      if (std::abs(d[0]) > 1e-9 * d.norm()) continue;
      const Quadratic2 g = s.implicit();
      const double lin = std::abs(2 * g.A(0, 1)) * len + std::abs(g.b[1]);
      if (!(lin <= 1e-9 * (g.b.norm() + g.A.norm() * len))) {
        // Not symmetric: still smooth there, a cap (csg/revolution_cap.h)
        // when the segment is a graph over the radius.
        const std::string why = revolution_cap_check(s, end);
        if (!why.empty()) return "segment " + std::to_string(k + 1) + " " + why;
      }
    }
    if (s.p[0][1] == 0 && s.p[2][1] == 0 && (s.line || s.p[1][1] == 0))
      return "segment " + std::to_string(k + 1) + " lies on the axis";
  }
  return self_crossing(c);
}

std::unique_ptr<Surface> make_revolution_surface(const Vec3& p1, const Vec3& e,
                                                 const CurveSegment& s, bool inside_right,
                                                 const std::string& what) {
  if (s.line && s.p[0][0] == s.p[2][0])  // across the axis: a plane
    return make_plane(p1 + s.p[0][0] * e, (s.p[2][1] > s.p[0][1] ? 1.0 : -1.0) * e);
  if (s.line && s.p[0][1] == s.p[2][1])  // along the axis: a cylinder
    return make_cylinder(p1, p1 + e, s.p[0][1]);
  Quadratic2 g = s.implicit();
  if (inside_right) g = g.scaled(-1);
  if (s.line && (s.p[0][1] == 0 || s.p[2][1] == 0)) {
    // Reaching the axis at an angle: the circular cone with its apex
    // there, as the primitive (both nappes, a quadric whose gradient
    // vanishes at the apex, so the apex is a singular point: csg::
    // find_apex_points, the faces' fans). The segment's side of it is
    // inside the cone, where the quadric is negative, if g < 0 there.
    const int tip = s.p[0][1] == 0 ? 0 : 2;
    const Vec2 a = s.p[tip], b = s.p[2 - tip];
    auto cone = make_cone(p1 + a[0] * e, 0, p1 + b[0] * e, b[1]);
    // A point next to the segment's middle towards the axis: inside the
    // cone; g's sign there says on which side the solid is.
    const Vec2 m = 0.5 * (a + b), probe(m[0] + 0.25 * (b[0] - a[0]), m[1]);
    if (g.value(probe) > 0) return std::make_unique<Complement>(std::move(cone));
    return cone;
  }
  // Symmetric about the axis to rounding (a circle centred on it): made
  // exactly even, so that f is the quadric it is.
  double len = std::max(s.bounds().hi.cwiseAbs().maxCoeff(), s.bounds().lo.cwiseAbs().maxCoeff());
  if (std::abs(2 * g.A(0, 1)) * len + std::abs(g.b[1]) <= 1e-12 * (g.b.norm() + g.A.norm() * len)) {
    g.A(0, 1) = g.A(1, 0) = 0;
    g.b[1] = 0;
  }
  // A spline reaching the axis at a right angle, not symmetric about it:
  // g(u, |q|) has a kink along the axis (its term c u r), the surface is
  // smooth there: its graph form (csg/revolution_cap.h).
  const bool even = g.A(0, 1) == 0 && g.b[1] == 0;
  for (int end : {0, 2}) {
    if (even || s.line || s.p[end][1] != 0) continue;
    const Vec2 d = s.p[1] - s.p[end];
    if (std::abs(d[0]) > 1e-9 * d.norm()) continue;
    // Not a graph over the radius: the curve check let it pass as
    // symmetric to its looser tolerance, and g(u, |q|) kinks by as little.
    if (!revolution_cap_check(s, end).empty()) break;
    return make_revolution_cap(p1, e, s, end, g, what);
  }
  // A spline reaching the axis at an angle: its tip, the tangent cone's
  // half angle that of the tangent there (towards the control point); at
  // both ends (a lens) two tips of the one surface.
  std::vector<Surface::Apex> tips;
  for (int end : {0, 2}) {
    if (s.line || s.p[end][1] != 0) continue;
    const Vec2 d = s.p[1] - s.p[end];
    if (!(std::abs(d[0]) > 1e-9 * d.norm())) continue;
    Surface::Apex a;
    a.p = p1 + s.p[end][0] * e;
    a.axis = e;
    a.half_angle = std::atan2(std::abs(d[1]), std::abs(d[0]));
    tips.push_back(a);
  }
  return std::make_unique<RevolutionSurface>(p1, e, g, what, tips);
}

}  // namespace mg::csg
