#include "csg/revolution_chain.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "csg/sweep.h"

namespace mg::csg {

namespace {

constexpr double kHuge = 1e150;

// The unit tangent of a segment at its start or end.
Vec2 end_dir(const CurveSegment& s, bool at_end) {
  const Vec2 d = s.line ? Vec2(s.p[2] - s.p[0]) : at_end ? Vec2(s.p[2] - s.p[1]) : Vec2(s.p[1] - s.p[0]);
  return d.normalized();
}

// The two implicits equal up to a positive factor: one surface already.
bool same_conic(const CurveSegment& a, const CurveSegment& b) {
  const Quadratic2 ga = a.implicit(), gb = b.implicit();
  double x[6] = {ga.A(0, 0), ga.A(0, 1), ga.A(1, 1), ga.b[0], ga.b[1], ga.c};
  double y[6] = {gb.A(0, 0), gb.A(0, 1), gb.A(1, 1), gb.b[0], gb.b[1], gb.c};
  double mx = 0, my = 0;
  for (int k = 0; k < 6; ++k) mx = std::max(mx, std::abs(x[k])), my = std::max(my, std::abs(y[k]));
  for (int k = 0; k < 6; ++k) x[k] /= mx, y[k] /= my;
  for (int k = 0; k < 6; ++k)
    if (std::abs(x[k] - y[k]) > 1e-9) return false;
  return true;
}

bool equal_legs(const CurveSegment& s) {
  const double l0 = (s.p[1] - s.p[0]).norm(), l1 = (s.p[2] - s.p[1]).norm();
  return std::abs(l0 - l1) <= 1e-9 * std::max(l0, l1);
}

// The circle of a spline of equal legs: centre and radius (csg/
// extrusion.cpp's arc_of in the plane).
void circle_of(const CurveSegment& s, Vec2* c, double* R) {
  const double l0 = (s.p[1] - s.p[0]).norm();
  const Vec2 m = 0.5 * (s.p[0] + s.p[2]);
  *c = s.p[1] + (m - s.p[1]) * (l0 * l0 / (m - s.p[1]).squaredNorm());
  *R = (s.p[0] - *c).norm();
}

double curve_scale(const Curve2d& c) {
  double s = 0;
  for (const Vec2& q : c.points) s = std::max(s, q.cwiseAbs().maxCoeff());
  return s + 1e-300;
}

// Is the segment, reaching the axis r = 0, even in r there (a plane across
// the axis, an arc centred on it)?
bool even_at_axis(const CurveSegment& s, double scale) {
  if (s.line) return std::abs(s.p[0][0] - s.p[2][0]) <= 1e-12 * scale;
  if (!equal_legs(s)) return false;
  Vec2 c;
  double R;
  circle_of(s, &c, &R);
  return std::abs(c[1]) <= 1e-9 * (scale + R);
}

bool on_axis(const CurveSegment& s) { return s.p[0][1] == 0 || s.p[2][1] == 0; }

// The segment's unit tangent at its end `end` (0 or 2) pointing into it.
Vec2 into(const CurveSegment& s, int end) {
  const Vec2 d = s.line ? Vec2(s.p[2 - end] - s.p[end]) : Vec2(s.p[1] - s.p[end]);
  return d.normalized();
}

// Does the segment reach the axis at an angle (not at a right angle) at
// its end `end`: a tip there?
bool tip_at(const CurveSegment& s, int end) {
  return s.p[end][1] == 0 && std::abs(into(s, end)[0]) > 1e-9;
}

Vec3 embed(const Vec2& p) { return {p[0], p[1], 0}; }

// The chain's pieces in the plane z = 0 with Y = z: X = T x Y points right
// of the curve's direction, so U = X.(x - P) > 0 on the right.
struct ChainPiece {
  Vec2 mid = Vec2::Zero();  // a disc (mid, rho) holding the segment
  double rho = 0;
  bool even = false;        // a plane across the axis or a sphere about it
};

class ChainSurface final : public Surface {
 public:
  ChainSurface(bool slide, const Vec3& p1, const Vec3& e, const Vec3& X, const Vec3& Y,
               std::vector<CurveSegment> segs, bool closed, bool whole, double sign, std::string what,
               std::shared_ptr<const SweepPath> outer = nullptr)
      : slide_(slide || outer), p1_(p1), e_(e), X_(X), Y_(Y), sign_(sign), outer_(std::move(outer)),
        what_(std::move(what)) {
    Vec3 t = std::abs(e_[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    perp_ = (t - t.dot(e_) * e_).normalized();
    scale_ = 0;
    for (const CurveSegment& s : segs)
      for (const Vec2& q : s.p) scale_ = std::max(scale_, q.cwiseAbs().maxCoeff());
    scale_ += 1e-300;
    auto path = std::make_shared<SweepPath>();
    path->Y = Vec3::UnitZ();
    path->height = 0;
    path->closed = closed;
    double minR = INFINITY;
    for (const CurveSegment& s : segs) {
      SweepPiece p;
      ChainPiece cp;
      const Rect2 b = s.bounds();
      cp.mid = 0.5 * (b.lo + b.hi);
      cp.rho = 0.5 * (b.hi - b.lo).norm();
      cp.even = !slide && on_axis(s) && even_at_axis(s, scale_);
      if (s.line) {
        p.line = true;
        p.a = embed(s.p[0]);
        const Vec3 span = embed(s.p[2]) - p.a;
        p.length = span.norm();
        p.t = span / p.length;
      } else if (equal_legs(s)) {
        p.line = false;
        Vec2 c;
        circle_of(s, &c, &p.R);
        p.c = embed(c);
        p.a0 = (embed(s.p[0]) - p.c) / p.R;
        const Vec2 d0 = s.p[1] - s.p[0], d1 = s.p[2] - s.p[1];
        p.sigma = d0[0] * d1[1] - d0[1] * d1[0] > 0 ? 1 : -1;
        p.angle = M_PI - std::acos(std::clamp(-d0.dot(d1) / (d0.norm() * d1.norm()), -1.0, 1.0));
        minR = std::min(minR, p.R);
      } else {
        for (int k = 0; k < 3; ++k) p.q[size_t(k)] = embed(s.p[size_t(k)]);
        p.w = s.w;
        SweepPath::setup_conic(&p, path->Y);
        minR = std::min(minR, 1 / p.kmax);
      }
      path->pieces.push_back(p);
      pieces_.push_back(cp);
    }
    path->find_joints();
    // The reach: samples offset by +-W from the chain must find their own
    // foot (no other part of the chain nearer), W halving from half the
    // smallest radius of curvature (or the chain's size) while one fails.
    double hi = std::isfinite(minR) ? minR : 2 * scale_;
    width_ = 0;
    for (int tries = 0; tries < 40 && width_ == 0; ++tries) {
      const double W = 0.5 * hi;
      bool ok = true;
      for (size_t k = 0; k < segs.size() && ok; ++k)
        for (int i = 1; i < 32 && ok; ++i) {
          const Vec3 P = embed(segs[k].eval(i / 32.0));
          const Vec2 t = segs[k].tangent(i / 32.0).normalized();
          const Vec3 N(t[1], -t[0], 0);  // right of the direction: X
          for (double side : {1.0, -1.0}) {
            const Vec2 uv = path->local(P + side * W * N);
            if (std::abs(uv[0] - side * W) > 1e-9 * (W + scale_)) ok = false;
          }
        }
      if (ok) width_ = W;
      hi = W;
    }
    path_ = std::move(path);
    // A piece reaching the axis at an angle: the chain's tip, a singular
    // point whose tangent cone is the circular cone of the piece's tangent
    // there, meshed as a lone spline's tip is (csg/revolution.cpp): the
    // faces' fans about it, U_r / r unbounded next to it (bounds below).
    for (const CurveSegment& s : segs)
      for (int end : {0, 2}) {
        if (slide_ || !tip_at(s, end)) continue;
        const Vec2 d = into(s, end);
        Apex a;
        a.p = p1_ + s.p[end][0] * e_;
        a.axis = e_;
        a.half_angle = std::atan2(std::abs(d[1]), std::abs(d[0]));
        tips_.push_back(a);
      }
    if (whole) {
      // The chain is the whole curve (closed, or from the axis to the
      // axis, at right angles: the pieces there even): U is the signed
      // distance to it (mirrored about the axis), {f <= 0} the solid.
      Rect2 r{Vec2::Constant(INFINITY), Vec2::Constant(-INFINITY)};
      for (const CurveSegment& s : segs) {
        const Rect2 b = s.bounds();
        r.lo = r.lo.cwiseMin(b.lo);
        r.hi = r.hi.cwiseMax(b.hi);
      }
      if (outer_) {
        // Along a plane path: the path's box grown by the chain's reach
        // (an open path's tube runs on beyond its ends: its caps bound it).
        box_ = outer_->bounds(std::max(std::abs(r.lo[0]), std::abs(r.hi[0])), r.lo[1], r.hi[1]);
        bounded_ = outer_->closed;
      }
      for (int k = 0; k < 3; ++k) {
        if (slide_) continue;
        const double a0 = p1_[k] + r.lo[0] * e_[k], a1 = p1_[k] + r.hi[0] * e_[k];
        const double ext = r.hi[1] * std::sqrt(std::max(0.0, 1 - e_[k] * e_[k]));
        box_.lo[k] = std::min(a0, a1) - ext;
        box_.hi[k] = std::max(a0, a1) + ext;
      }
      if (!slide_) bounded_ = true;
    }
  }

  double value(const Vec3& x) const override { return sign_ * path_->local(embed(plane(x)))[0]; }
  // U's derivatives in the curve's plane at x, with the plane's radial
  // direction n and radius r there; along a plane path also the gradient
  // gu and Hessian Hg of the path's coordinate u at x (v's are Y and 0).
  struct Local {
    Vec3 n, du, gu;
    double r;
    Mat3 hu, Hg;
  };
  Local local_at(const Vec3& x) const {
    Local l;
    Vec2 q;
    if (outer_) {
      double u, v;
      outer_->frame(x, &u, &v, &l.gu, &l.Hg);
      q = {u, v};
      l.n = outer_->Y;
      l.r = 0;
    } else {
      q = plane(x, &l.n, &l.r);
    }
    double u, v;
    path_->frame(embed(q), &u, &v, &l.du, &l.hu);
    return l;
  }
  Vec3 gradient(const Vec3& x) const override {
    const Local l = local_at(x);
    if (outer_) return sign_ * (l.du[0] * l.gu + l.du[1] * outer_->Y);
    if (slide_) return sign_ * (l.du[0] * X_ + l.du[1] * Y_);
    return sign_ * (l.du[0] * e_ + l.du[1] * l.n);
  }
  Mat3 hessian(const Vec3& x) const override {
    const Local l = local_at(x);
    const Vec3& n = l.n;
    const Vec3& du = l.du;
    const Mat3& hu = l.hu;
    const double r = l.r;
    const Vec3& a = outer_ ? l.gu : slide_ ? X_ : e_;
    const Vec3& b = outer_ ? outer_->Y : slide_ ? Y_ : n;
    Mat3 H = hu(0, 0) * a * a.transpose() + hu(0, 1) * (a * b.transpose() + b * a.transpose()) +
             hu(1, 1) * b * b.transpose();
    // F = U(u, v) along a path: U_u Hess u, Hess u = kappa' T T^T normal
    // to the plane part (csg/sweep.h).
    if (outer_) H += du[0] * l.Hg;
    if (!slide_) {
      // The azimuthal curvature U_r / r; its limit on the axis (U even in
      // r there) is U_rr.
      const double az = r > 1e-9 * scale_ ? du[1] / r : hu(1, 1);
      const Mat3 P = Mat3::Identity() - e_ * e_.transpose();
      H += az * (P - n * n.transpose());
    }
    return sign_ * H;
  }
  double hessian_bound(const Box& b) const override {
    double k, az;
    if (!bounds(b, &k, &az)) return kHuge;
    return std::max(k, az);
  }
  // The Hessian jumps across a joint's normal line: no bound there.
  // Elsewhere each derivative of the curvatures (kappa / (1 + kappa U),
  // U_r / r) brings one more such factor, and along a conic the
  // curvature's own rate.
  double third_bound(const Box& b) const override {
    double k, az;
    if (!bounds(b, &k, &az) || path_->straddles_joint(plane_box(b))) return kHuge;
    const double k1 = path_->curvature_rate_bound(plane_box(b));
    if (!std::isfinite(k1)) return kHuge;
    const double K = std::max(k, az);
    if (outer_) {
      // D3 (U o phi) = D3U [Dphi]^3 + 3 D2U [Dphi, D2phi] + DU D3phi with
      // |Dphi| <= 1, |D2U| <= k, |D2phi| <= az, |D3phi| <= 3 az^2 + the
      // path's rate (csg/sweep.cpp's bound for g = u), |D3U| <= 6 k^2 + k1.
      if (outer_->straddles_joint(b)) return kHuge;
      const double kp1 = outer_->curvature_rate_bound(b);
      if (!std::isfinite(kp1)) return kHuge;
      return 12 * K * K + k1 + kp1;
    }
    return 6 * K * K + k1;
  }
  // (u, r) (a path's (u, v)) is 1-Lipschitz in x and U the distance to the chain (or to a
  // piece's continuation beyond an open end) where its foot is.
  double distance_bound(const Vec3& x) const override { return value(x); }
  Box bounding_box() const override { return bounded_ ? box_ : Surface::bounding_box(); }
  bool is_quadric() const override { return false; }
  std::vector<Apex> apexes() const override { return tips_; }
  int same_nonquadric(const Surface& o) const override { return &o == this ? 1 : 0; }
  std::string describe() const override {
    std::ostringstream s;
    s << (slide_ ? "extrusion" : "revolution") << " surface of " << what_ << " (one surface of "
      << path_->pieces.size() << " segments joined tangentially";
    if (outer_) s << ", along a path of " << outer_->pieces.size() << " pieces";
    s << ")";
    return s.str();
  }

 private:
  Vec2 plane(const Vec3& x, Vec3* n = nullptr, double* r = nullptr) const {
    if (outer_) {
      if (n) *n = outer_->Y;
      if (r) *r = 0;
      return outer_->local(x);
    }
    const Vec3 y = x - p1_;
    if (slide_) {
      if (n) *n = Y_;
      if (r) *r = 0;
      return {X_.dot(y), Y_.dot(y)};
    }
    const double u = e_.dot(y);
    const Vec3 q = y - u * e_;
    const double rr = q.norm();
    if (n) *n = rr > 0 ? Vec3(q / rr) : perp_;
    if (r) *r = rr;
    return {u, rr};
  }
  // A box of the plane z = 0 whose centre is the image of b's centre and
  // whose radius is b's (the map to the plane is 1-Lipschitz).
  Box plane_box(const Box& b) const {
    const Vec3 c = embed(plane(b.center()));
    const double h = b.radius() / std::sqrt(3.0);
    return Box(c - Vec3::Constant(h), c + Vec3::Constant(h));
  }
  // Within the reach: the in-plane curvature bound k and the azimuthal
  // bound az over the box (false where no bound holds).
  bool bounds(const Box& b, double* k, double* az) const {
    const Vec3 c3 = b.center();
    const double rad = b.radius();
    const Vec2 c = plane(c3);
    const double U = std::abs(path_->local(embed(c))[0]);
    if (!(U + rad < width_)) return false;
    *k = path_->curvature_bound(plane_box(b));
    if (!std::isfinite(*k)) return false;
    *az = 0;
    if (outer_) {
      // Along a plane path: within its tube, the curvature of its
      // coordinate lines (the Hessian of u), in the directions normal to
      // the profile's plane part.
      if (!(std::abs(c[0]) + rad < outer_->width)) return false;
      *az = outer_->curvature_bound(b);
      return std::isfinite(*az);
    }
    if (slide_) return true;
    const double rmin = c[1] - rad;
    // The pieces that may hold the feet of the box's points (within U +
    // 2 rad of the centre's image): an even one's U_r / r is its own
    // curvature (a sphere's 1 / rho, in k), a plane's 0; any other's at
    // most 1 / r, unbounded on the axis.
    for (const ChainPiece& p : pieces_) {
      if ((c - p.mid).norm() - p.rho > U + 2 * rad) continue;
      if (p.even) continue;
      if (!(rmin > 0)) return false;
      *az = std::max(*az, 1 / rmin);
    }
    return true;
  }

  bool slide_;
  Vec3 p1_, e_, X_, Y_, perp_;
  double sign_, scale_ = 1, width_ = 0;
  std::shared_ptr<const SweepPath> outer_;  // a plane path the chain is swept along, or null
  std::shared_ptr<SweepPath> path_;
  std::vector<ChainPiece> pieces_;
  std::vector<Apex> tips_;
  bool bounded_ = false;
  Box box_;
  std::string what_;
};

}  // namespace

std::vector<int> tangent_chains(const Curve2d& c, bool slide, std::string* err) {
  err->clear();
  const auto& seg = c.segments;
  const size_t n = seg.size();
  std::vector<int> out(n, -1);
  if (n < 2) return out;
  const bool closed = seg.back().index[2] == seg.front().index[0];
  // joint[k]: segment k runs tangentially into segment k + 1 (mod n when
  // closed); diff[k]: and their conics differ.
  std::vector<char> joint(n, 0), diff(n, 0);
  for (size_t k = 0; k < n; ++k) {
    if (k + 1 == n && !closed) break;
    const CurveSegment &a = seg[k], &b = seg[(k + 1) % n];
    if (end_dir(a, true).dot(end_dir(b, false)) < 1 - 1e-9) continue;
    joint[k] = 1;
    diff[k] = !same_conic(a, b);
  }
  // Runs of joints: for a closed curve start after a segment that is not
  // joined to the next (a closed curve of joints only is one run of all).
  bool all = closed;
  for (size_t k = 0; k < n; ++k)
    if (!joint[k]) all = false;
  size_t start = 0;
  if (closed && !all)
    while (joint[(start + n - 1) % n]) start = (start + 1) % n;
  int id = 0;
  const double scale = curve_scale(c);
  for (size_t i = 0; i < n;) {
    size_t len = 1;
    bool any = false;
    while (i + len < n && joint[(start + i + len - 1) % n]) {
      any = any || diff[(start + i + len - 1) % n];
      ++len;
    }
    if (all) any = any || diff[(start + n - 1) % n];
    if (any) {
      for (size_t j = 0; j < len; ++j) {
        const size_t k = (start + i + j) % n;
        out[k] = id;
        const CurveSegment& s = seg[k];
        // A tip (the axis reached at an angle) is a singular point, the
        // surface's apex; at a right angle U must be even in r there.
        const int end = s.p[0][1] == 0 ? 0 : 2;
        if (!slide && on_axis(s) && !even_at_axis(s, scale) && !tip_at(s, end) && err->empty())
          *err = "segment " + std::to_string(k + 1) +
                 " is one surface with its neighbour, which it meets tangentially, and reaches the axis at "
                 "a right angle, where only a line across it (a plane) or an arc centred on it (a sphere) "
                 "may end such a surface: not supported yet";
      }
      ++id;
    }
    i += len;
  }
  return out;
}

std::unique_ptr<Surface> make_chain_surface(bool slide, const Vec3& p1, const Vec3& e, const Vec3& X,
                                            const Vec3& Y, const Curve2d& c, const std::vector<int>& chains,
                                            int chain, bool inside_right, const std::string& what,
                                            std::shared_ptr<const SweepPath> outer) {
  const size_t n = c.segments.size();
  // The chain's first segment: one whose predecessor is not in it (none
  // for a closed curve that is all one chain).
  const bool curve_closed = c.segments.back().index[2] == c.segments.front().index[0];
  size_t first = 0, count = 0;
  for (size_t k = 0; k < n; ++k) count += chains[k] == chain;
  const bool closed = count == n && curve_closed;
  if (!closed)
    for (size_t k = 0; k < n; ++k) {
      if (chains[k] != chain) continue;
      const bool prev_in = k > 0 ? chains[k - 1] == chain : curve_closed && chains[n - 1] == chain;
      if (!prev_in) {
        first = k;
        break;
      }
    }
  std::vector<CurveSegment> segs;
  for (size_t j = 0; j < count; ++j) segs.push_back(c.segments[(first + j) % n]);
  return std::make_unique<ChainSurface>(slide, p1, e, X, Y, std::move(segs), closed, count == n,
                                        inside_right ? -1.0 : 1.0, what, std::move(outer));
}

std::unique_ptr<Surface> make_chain_sweep_surface(std::shared_ptr<const SweepPath> path, const Curve2d& c,
                                                  const std::vector<int>& chains, int chain, bool inside_right,
                                                  const std::string& what) {
  return make_chain_surface(true, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), c, chains, chain,
                            inside_right, what, std::move(path));
}

}  // namespace mg::csg
