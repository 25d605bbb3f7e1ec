#include "csg/extrusion.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace mg::csg {

namespace {

// f(x) = g(X.y, Y.y), y = x - o: a quadric constant along t = X x Y (an
// elliptic cylinder for the ellipse arcs of curve2d splines). (u, v) is an
// orthogonal projection of x, so distances in the plane bound those in
// space from below.
class SlideSurface final : public Surface {
 public:
  SlideSurface(const Vec3& o, const Vec3& X, const Vec3& Y, const Quadratic2& g, std::string what)
      : o_(o), X_(X), Y_(Y), g_(g), what_(std::move(what)) {
    Eigen::SelfAdjointEigenSolver<Mat2> es(2 * g_.A);
    hnorm_ = es.eigenvalues().cwiseAbs().maxCoeff();
  }
  double value(const Vec3& x) const override { return g_.value(local(x)); }
  Vec3 gradient(const Vec3& x) const override {
    const Vec2 d = g_.gradient(local(x));
    return d[0] * X_ + d[1] * Y_;
  }
  Mat3 hessian(const Vec3&) const override {
    const Mat3 XX = X_ * X_.transpose(), YY = Y_ * Y_.transpose();
    const Mat3 XY = X_ * Y_.transpose() + Y_ * X_.transpose();
    return 2 * (g_.A(0, 0) * XX + g_.A(0, 1) * XY + g_.A(1, 1) * YY);
  }
  double hessian_bound(const Box&) const override { return hnorm_; }
  // |g(p) - g(p0)| <= G rho + H rho^2 / 2 on the disc of radius rho about
  // p0: no zero while that stays below |g(p0)| (as for revolutions).
  double distance_bound(const Vec3& x) const override {
    const Vec2 p = local(x);
    const double g0 = g_.value(p), G = g_.gradient(p).norm();
    const double d = 2 * std::abs(g0) / (G + std::sqrt(G * G + 2 * hnorm_ * std::abs(g0)));
    return std::copysign(d, g0);
  }
  std::array<double, 10> quadric() const override {
    // y^T M y + l.y + c with y = x - o.
    Eigen::Matrix<double, 2, 3> P;
    P.row(0) = X_.transpose();
    P.row(1) = Y_.transpose();
    const Mat3 M = P.transpose() * g_.A * P;
    const Vec3 l = P.transpose() * g_.b;
    const Vec3 lin = l - 2 * (M * o_);
    const double c = o_.dot(M * o_) - l.dot(o_) + g_.c;
    std::array<double, 10> q{M(0, 0), M(1, 1), M(2, 2), 2 * M(0, 1), 2 * M(0, 2), 2 * M(1, 2),
                             lin[0], lin[1], lin[2], c};
    double m = 0;
    for (double v : q) m = std::max(m, std::abs(v));
    for (double& v : q) v /= m;
    return q;
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "extrusion surface of " << what_ << " (from " << o_.transpose() << " along "
      << Y_.cross(X_).transpose() << ")";
    return s.str();
  }

 private:
  Vec2 local(const Vec3& x) const {
    const Vec3 y = x - o_;
    return {X_.dot(y), Y_.dot(y)};
  }

  Vec3 o_, X_, Y_;
  Quadratic2 g_;
  double hnorm_ = 0;
  std::string what_;
};

std::string degrees(double radians) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", radians * 180 / M_PI);
  return b;
}

std::string vec(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", v[0], v[1], v[2]);
  return b;
}

// The joints of a chain: each segment must start at the point where the
// one before ends, and leave it in the direction the one before arrives
// (a kink would fold the swept profile onto itself).
std::string check_chain(const Curve3d& path) {
  const auto& seg = path.segments;
  auto dir = [](const CurveSegment3& s, bool end) {
    return end ? Vec3((s.p[2] - s.p[1]).normalized()) : Vec3((s.p[1] - s.p[0]).normalized());
  };
  const bool closed = seg.back().index[2] == seg.front().index[0];
  for (size_t k = 0; k < seg.size(); ++k) {
    if (k + 1 == seg.size() && !closed) break;
    const size_t j = (k + 1) % seg.size();
    if (k + 1 < seg.size() && seg[k].index[2] != seg[j].index[0])
      return "segment " + std::to_string(j + 1) + " does not start where segment " +
             std::to_string(k + 1) + " ends (point " + std::to_string(seg[k].index[2]) + ")";
    const double c = std::clamp(dir(seg[k], true).dot(dir(seg[j], false)), -1.0, 1.0);
    if (c < 1 - 1e-9)
      return "segments " + std::to_string(k + 1) + " and " + std::to_string(j + 1) +
             " meet at an angle of " + degrees(std::acos(c)) + " degrees at point " +
             std::to_string(seg[k].index[2]) + ": the profile cannot follow a kink";
  }
  return "";
}

// The circle of an arc segment: centre, radius,
// unit normal (the arc counterclockwise about it) and its central angle.
struct Arc {
  Vec3 c, n;
  double R = 0, angle = 0;
};
// Legs of equal length only (the others are conic arcs: classify_path).
void arc_of(const CurveSegment3& s, Arc* out) {
  const double l0 = (s.p[1] - s.p[0]).norm(), l1 = (s.p[2] - s.p[1]).norm();
  assert(std::abs(l0 - l1) <= 1e-9 * std::max(l0, l1));
  // Centre: the right triangle C P0 P1 (right angle at P0) has the
  // altitude P0 m onto C P1, m the chord's midpoint: |P1 P0|^2 = |P1 m| |P1 C|.
  const Vec3 m = 0.5 * (s.p[0] + s.p[2]);
  out->c = s.p[1] + (m - s.p[1]) * (l0 * l0 / (m - s.p[1]).squaredNorm());
  out->R = (s.p[0] - out->c).norm();
  out->n = (s.p[1] - s.p[0]).cross(s.p[2] - s.p[1]).normalized();
  const double cosa = std::clamp((s.p[0] - s.p[1]).dot(s.p[2] - s.p[1]) / (l0 * l1), -1.0, 1.0);
  out->angle = M_PI - std::acos(cosa);
}

bool same_circle(const Arc& a, const Arc& b, double scale) {
  return (a.c - b.c).norm() <= 1e-9 * (scale + a.R) && std::abs(a.R - b.R) <= 1e-9 * a.R &&
         a.n.dot(b.n) >= 1 - 1e-9;
}

// Segments [first, last) of the path, collinear lines of one direction.
std::string straight(const Curve3d& path, size_t first, size_t last, const Vec3& d, ExtrusionPath* out) {
  const auto& seg = path.segments;
  ExtrusionPath p;
  p.kind = ExtrusionPath::Kind::Straight;
  p.a = seg[first].p[0];
  const Vec3 span = seg[last - 1].p[2] - p.a;
  p.length = span.norm();
  p.t = span / p.length;
  const Vec3 dn = d - d.dot(p.t) * p.t;
  if (!(dn.norm() > 1e-9 * d.norm()))
    return "d " + vec(d) + " is parallel to the path: it fixes no direction of the profile";
  p.Y = dn.normalized();
  p.X = p.t.cross(p.Y);
  *out = p;
  return "";
}

// Segments [first, last) of the path, arcs of one circle (arcs[k] their
// circles); closed if they are the whole path and it is closed.
std::string circle(const Curve3d& path, const std::vector<Arc>& arcs, size_t first, size_t last,
                   bool closed, const Vec3& d, ExtrusionPath* out) {
  const auto& seg = path.segments;
  ExtrusionPath p;
  p.kind = ExtrusionPath::Kind::Circle;
  p.c = arcs[first].c;
  p.R = arcs[first].R;
  p.n = arcs[first].n;
  p.a0 = (seg[first].p[0] - p.c) / p.R;
  for (size_t k = first; k < last; ++k) p.angle += arcs[k].angle;
  p.closed = closed;
  if (p.angle > 2 * M_PI * (1 + 1e-9) || (!p.closed && p.angle >= 2 * M_PI * (1 - 1e-9)))
    return "the path turns by " + degrees(p.angle) +
           " degrees about its circle's centre: it would sweep the profile over itself";
  if (d.normalized().cross(p.n).norm() > 1e-9)
    return "d " + vec(d) + " is not normal to the plane of the path's circle: a profile turning "
           "about the path is not supported yet";
  p.axis = d.dot(p.n) > 0 ? p.n : Vec3(-p.n);
  const Vec3 t0 = (seg[first].p[1] - seg[first].p[0]).normalized();
  p.sigma = t0.cross(p.axis).dot(p.a0) > 0 ? 1 : -1;
  *out = p;
  return "";
}

}  // namespace

std::string classify_path(const Curve3d& path, const Vec3& d, std::vector<ExtrusionPath>* runs,
                          SweepPath* sweep, TwistPath* twisted) {
  if (!(d.norm() > 0)) return "d is the zero vector";
  const std::string chain = check_chain(path);
  if (!chain.empty()) return chain;
  if (path_twists(path, d)) return make_twisted_path(path, d, twisted);
  const auto& seg = path.segments;
  double scale = 0;
  for (const Vec3& q : path.points) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  std::vector<Arc> arcs(seg.size());
  // Splines with unequal legs are arcs of ellipses (Netgen's weight is
  // below 1 for any legs), no circles: such a path is a sweep (csg/sweep.h).
  std::vector<bool> conic(seg.size(), false);
  bool any_conic = false;
  for (size_t k = 0; k < seg.size(); ++k) {
    if (seg[k].line) continue;
    const double l0 = (seg[k].p[1] - seg[k].p[0]).norm(), l1 = (seg[k].p[2] - seg[k].p[1]).norm();
    if (std::abs(l0 - l1) > 1e-9 * std::max(l0, l1)) {
      conic[k] = any_conic = true;
      continue;
    }
    arc_of(seg[k], &arcs[k]);
  }
  // Runs: maximal chains of lines (collinear, as there is no kink) or of
  // arcs of one circle.
  runs->clear();
  const bool closed_path = seg.back().index[2] == seg.front().index[0];
  for (size_t first = 0; first < seg.size() && !any_conic;) {
    size_t last = first + 1;
    while (last < seg.size() && seg[last].line == seg[first].line &&
           (seg[first].line || same_circle(arcs[first], arcs[last], scale)))
      ++last;
    ExtrusionPath p;
    const bool whole = first == 0 && last == seg.size();
    const std::string err = seg[first].line ? straight(path, first, last, d, &p)
                                            : circle(path, arcs, first, last, whole && closed_path, d, &p);
    if (!err.empty()) return err;
    runs->push_back(p);
    first = last;
  }
  if (runs->size() == 1 && !any_conic) return "";
  // Several runs: a union of a piece per run would have two surfaces (a
  // plane and a cylinder, a cylinder and a torus) touching along each
  // joint, where the edges along the path find no end (section 3.3's
  // touching surfaces). One surface per profile segment along the whole
  // path instead (csg/sweep.h), for closed plane paths normal to d.
  runs->clear();
  SweepPath sw;
  sw.closed = closed_path;
  sw.Y = d.normalized();
  sw.height = sw.Y.dot(seg.front().p[0]);
  for (const CurveSegment3& s : seg)
    for (const Vec3& q : s.p)
      if (std::abs(sw.Y.dot(q) - sw.height) > 1e-9 * (scale + 1))
        return "the path does not lie in one plane normal to d " + vec(d) +
               ": a profile turning about the path is not supported yet";
  for (size_t k = 0; k < seg.size(); ++k) {
    SweepPiece p;
    p.line = seg[k].line;
    if (conic[k]) {
      p.q = seg[k].p;
      // In the plane exactly (to rounding it is, checked above).
      for (Vec3& q : p.q) q -= (sw.Y.dot(q) - sw.height) * sw.Y;
      p.w = seg[k].w;
      SweepPath::setup_conic(&p, sw.Y);
      const Vec3 t0 = (p.q[1] - p.q[0]).normalized(), t1 = (p.q[2] - p.q[1]).normalized();
      p.angle = std::atan2(sw.Y.dot(t0.cross(t1)), t0.dot(t1));  // signed about Y
    } else if (p.line) {
      p.a = seg[k].p[0];
      const Vec3 span = seg[k].p[2] - p.a;
      p.length = span.norm();
      p.t = span / p.length;
    } else {
      p.c = arcs[k].c;
      p.R = arcs[k].R;
      p.angle = arcs[k].angle;
      p.a0 = (seg[k].p[0] - p.c) / p.R;
      p.sigma = arcs[k].n.dot(sw.Y) > 0 ? 1 : -1;
    }
    sw.pieces.push_back(p);
  }
  double turn = 0;
  for (const SweepPiece& p : sw.pieces) turn += p.conic ? p.angle : p.line ? 0 : p.sigma * p.angle;
  sw.x_outward = turn > 0;
  // An open path's ends: the caps are the normal planes there.
  const auto& first = seg.front();
  const auto& last = seg.back();
  sw.start = first.p[0];
  sw.start_t = (first.p[1] - first.p[0]).normalized();
  sw.end = last.p[2];
  sw.end_t = (last.p[2] - last.p[1]).normalized();
  sw.find_joints();
  *sweep = std::move(sw);
  return "";
}

std::string profile_about_axis(const Curve2d& profile, const ExtrusionPath& p, Curve2d* out) {
  // Every point a segment uses (its control points hold its arc) must stay
  // on the path's side of the axis.
  for (const CurveSegment& s : profile.segments)
    for (int j = 0; j < 3; ++j) {
      if (s.index[j] < 0) continue;
      const double in = -p.sigma * s.p[j][0];  // towards the centre
      if (!(p.R - in > 1e-9 * p.R)) {
        char b[200];
        std::snprintf(b, sizeof b,
                      "point %d lies %g from the path towards the centre of its circle of radius %g: "
                      "the sweep would cross itself",
                      s.index[j], in, p.R);
        return b;
      }
    }
  Curve2d c = profile;
  auto map = [&](const Vec2& q) { return Vec2(q[1], p.R + p.sigma * q[0]); };
  for (Vec2& q : c.points) q = map(q);
  for (CurveSegment& s : c.segments)
    for (Vec2& q : s.p) q = map(q);
  *out = std::move(c);
  return "";
}

std::unique_ptr<Surface> make_slide_surface(const Vec3& o, const Vec3& X, const Vec3& Y,
                                            const CurveSegment& s, bool inside_right,
                                            const std::string& what) {
  Quadratic2 g = s.implicit();
  if (inside_right) g = g.scaled(-1);
  if (s.line) {
    // g = n.p + c with |n| = 1: the plane N.(x - o) + c = 0, N = n_u X + n_v Y.
    const Vec3 N = g.b[0] * X + g.b[1] * Y;
    return make_plane(o - g.c * N, N);
  }
  return std::make_unique<SlideSurface>(o, X, Y, g, what);
}

}  // namespace mg::csg
