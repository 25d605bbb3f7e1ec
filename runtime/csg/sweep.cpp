#include "csg/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <array>
#include <atomic>
#include <sstream>

namespace mg::csg {

namespace {

constexpr double kHuge = 1e150;

// A conic piece's point, first and second derivatives at parameter t
// (B = N / D: B' = (N' - B D') / D, B'' = (N'' - 2 B' D' - B D'') / D).
struct ConicPoint {
  Vec3 B, d1, d2;
};
ConicPoint conic_at(const SweepPiece& p, double t) {
  const double s = 1 - t, w = p.w;
  const Vec3 N = s * s * p.q[0] + 2 * w * t * s * p.q[1] + t * t * p.q[2];
  const Vec3 N1 = -2 * s * p.q[0] + 2 * w * (1 - 2 * t) * p.q[1] + 2 * t * p.q[2];
  const Vec3 N2 = 2 * p.q[0] - 4 * w * p.q[1] + 2 * p.q[2];
  const double D = s * s + 2 * w * t * s + t * t, D1 = -2 * s + 2 * w * (1 - 2 * t) + 2 * t, D2 = 4 - 4 * w;
  ConicPoint c;
  c.B = N / D;
  c.d1 = (N1 - c.B * D1) / D;
  c.d2 = (N2 - 2 * c.d1 * D1 - c.B * D2) / D;
  return c;
}

// The signed curvature kappa = -X.dT/ds, X = T x Y (positive where the arc
// turns away from X, as a circle counterclockwise about Y does).
double conic_kappa(const ConicPoint& c, const Vec3& Y) {
  const double sp2 = c.d1.squaredNorm();
  const Vec3 X = c.d1.cross(Y) / std::sqrt(sp2);
  return -c.d2.dot(X) / sp2;
}

// The nearest point of a conic piece to xp (in the path's plane): the
// samples' nearest, then Newton's method on phi'(t) = (B - xp).B' in the
// bracket of its two neighbouring samples (bisection where a step leaves
// it). Newton's root is kept unless a sample is nearer: the squared
// distance is flat at the foot, so picking the nearest iterate would cost
// the parameter half the digits (and the normal, grad u, with it).
constexpr int kConicSamples = 16;
double conic_foot(const SweepPiece& p, const Vec3& xp, double* tfoot) {
  int best = 0;
  double bd = INFINITY;
  for (int i = 0; i <= kConicSamples; ++i) {
    const double d = (conic_at(p, double(i) / kConicSamples).B - xp).squaredNorm();
    if (d < bd) bd = d, best = i;
  }
  double t = double(best) / kConicSamples;
  double lo = std::max(0.0, t - 1.0 / kConicSamples), hi = std::min(1.0, t + 1.0 / kConicSamples);
  for (int it = 0; it < 60; ++it) {
    const ConicPoint c = conic_at(p, t);
    const Vec3 r = c.B - xp;
    const double g = r.dot(c.d1), h = c.d1.squaredNorm() + r.dot(c.d2);
    if (g > 0) hi = t;
    else lo = t;
    double tn = h > 0 ? t - g / h : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    const bool done = std::abs(tn - t) <= 1e-15 || hi - lo <= 1e-15;
    t = tn;
    if (done) break;
  }
  const double d = (conic_at(p, t).B - xp).squaredNorm();
  if (d <= bd * (1 + 1e-12) + 1e-300) {
    *tfoot = t;
    return std::sqrt(d);
  }
  *tfoot = double(best) / kConicSamples;
  return std::sqrt(bd);
}

// The foot of x on piece p: in-plane distance (the height along Y is the
// same for every piece) and, for an arc, x's radial direction and distance
// from the centre line; for a conic its parameter there.
struct Foot {
  double dist = INFINITY;
  Vec3 radial = Vec3::UnitX();
  double r = 0;
  double t = 0;
};

Foot foot(const SweepPiece& p, const Vec3& Y, const Vec3& x, double below = INFINITY) {
  Foot f;
  if (p.conic) {
    const Vec3 xp = x - Y.dot(x - p.q[0]) * Y;
    // The sphere about the control points holds the arc: no nearer foot
    // than below there.
    if ((xp - p.mid).norm() - p.rho > below) return f;
    f.dist = conic_foot(p, xp, &f.t);
    return f;
  }
  if (p.line) {
    const Vec3 w = x - p.a;
    const double s = std::clamp(p.t.dot(w), 0.0, p.length);
    const Vec3 q = w - s * p.t;
    f.dist = (q - Y.dot(q) * Y).norm();
    return f;
  }
  const Vec3 y = x - p.c;
  const Vec3 q = y - Y.dot(y) * Y;
  f.r = q.norm();
  f.radial = f.r > 0 ? Vec3(q / f.r) : p.a0;
  // The angle of q from a0, counterclockwise about n = sigma Y, in [0, 2 pi).
  const Vec3 n = p.sigma * Y;
  double phi = std::atan2(n.cross(p.a0).dot(f.radial), p.a0.dot(f.radial));
  if (phi < 0) phi += 2 * M_PI;
  if (phi <= p.angle) {
    f.dist = std::abs(f.r - p.R);
    return f;
  }
  // Beyond the arc: the nearer of its two ends.
  const Vec3 e0 = p.c + p.R * p.a0, e1 = p.c + p.R * (Eigen::AngleAxisd(p.angle, n) * p.a0);
  auto plane_dist = [&](const Vec3& e) {
    const Vec3 d = x - e;
    return (d - Y.dot(d) * Y).norm();
  };
  f.dist = std::min(plane_dist(e0), plane_dist(e1));
  return f;
}

// The point at fraction s of piece p and the in-plane normal X there (the
// profile's x axis), Y the path plane's normal: fit_profile's samples.
void sample(const SweepPiece& p, const Vec3& Y, double s, Vec3& P, Vec3& X) {
  if (p.conic) {
    const ConicPoint c = conic_at(p, s);
    P = c.B;
    X = c.d1.normalized().cross(Y);
  } else if (p.line) {
    P = p.a + s * p.length * p.t;
    X = p.t.cross(Y);
  } else {
    const Vec3 r = Eigen::AngleAxisd(s * p.angle, p.sigma * Y) * p.a0;
    P = p.c + p.R * r;
    X = p.sigma * r;
  }
}

}  // namespace

uint64_t SweepPath::next_id() {
  static std::atomic<uint64_t> n{0};
  return ++n;
}

int SweepPath::nearest(const Vec3& x, double* t) const {
  // The surfaces of one path (a profile's segments, a Path node's point
  // test) ask for the same points in turn (value, gradient, Hessian of
  // each): the last answer per thread is kept, along conics (Newton's
  // method for the feet) and along lines and circles alike (an arc's foot
  // takes an atan2 and its end points a rotation: extrusion_notch.geo at
  // h 0.25, 0.93x the CPU, the same mesh).
  struct Last {
    uint64_t id = 0;
    Vec3 x = Vec3::Constant(NAN);
    int k = 0;
    double t = 0;
  };
  thread_local Last last;
  if (last.id == id && last.x == x) {
    *t = last.t;
    return last.k;
  }
  int k = -1;
  double best = INFINITY;
  Foot bf;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Foot f = foot(pieces[i], Y, x, best);
    if (f.dist < best) best = f.dist, k = static_cast<int>(i), bf = f;
  }
  if (k < 0) k = 0;  // x not finite
  *t = bf.t;
  last = {id, x, k, bf.t};
  return k;
}

Vec2 SweepPath::local(const Vec3& x, int* piece) const {
  double u = 0, v = 0, tf = 0;
  const int k = nearest(x, &tf);
  const SweepPiece& p = pieces[size_t(k)];
  v = Y.dot(x) - height;
  if (p.conic) {
    // X.(x - P) at the foot P: the signed distance where P is inside the
    // arc; beyond an open path's end the end's normal plane's offset.
    const ConicPoint c = conic_at(p, tf);
    u = c.d1.normalized().cross(Y).dot(x - c.B);
  } else if (p.line) {
    u = p.t.cross(Y).dot(x - p.a);
  } else {
    const Foot f = foot(p, Y, x);
    u = p.sigma * (f.r - p.R);
  }
  if (piece) *piece = k;
  return {u, v};
}

void SweepPath::frame(const Vec3& x, double* u, double* v, Vec3* du, Mat3* hu) const {
  int k = -1;
  const Vec2 uv = local(x, &k);
  *u = uv[0];
  *v = uv[1];
  const SweepPiece& p = pieces[size_t(k)];
  if (p.line) {
    *du = p.t.cross(Y);
    hu->setZero();
    return;
  }
  if (p.conic) {
    double t = 0;
    nearest(x, &t);
    // u the signed distance in the plane: grad u = X at the foot, and
    // Hess u = kappa / (1 + kappa u) T T^T (the coordinate line u = const
    // has curvature kappa / (1 + kappa u); a circle: 1 / (R + sigma u)).
    // Beyond an open path's end (x - P not along X) u is the end plane's
    // offset, of zero Hessian.
    const ConicPoint c = conic_at(p, t);
    const Vec3 T = c.d1.normalized(), X = T.cross(Y);
    *du = X;
    const Vec3 r = x - c.B;
    const double along = T.dot(r);
    if (std::abs(along) > 1e-9 * (r.norm() + p.length)) {
      hu->setZero();
      return;
    }
    const double kappa = conic_kappa(c, Y), den = 1 + kappa * *u;
    *hu = (den > 0 ? kappa / den : 0.0) * T * T.transpose();
    return;
  }
  const Foot f = foot(p, Y, x);
  *du = p.sigma * f.radial;
  // u = sigma (|q| - R), q the in-plane part of x - c: its Hessian is
  // sigma (P - rr^T) / |q|, P the projection onto the plane.
  const Mat3 P = Mat3::Identity() - Y * Y.transpose();
  const double r = std::max(f.r, 1e-300);
  *hu = p.sigma * (P - f.radial * f.radial.transpose()) / r;
}

// For a conic piece and the ball (c, rad) of a box: 1 - kmax (|u(c)| + rad),
// the denominator of the bounds below (<= 0: the ball may reach a centre of
// curvature, -1 then), or exactly 0 when the piece is out of reach and
// holds no foot of the box's points (u 1-Lipschitz: the feet lie within
// |u(c)| + 2 rad of c). uc caches |u(c)| (< 0: not yet).
double SweepPath::conic_den(const SweepPiece& p, const Vec3& c, double rad, double& uc) const {
  if (uc < 0) uc = std::abs(local(c)[0]);
  const Vec3 xp = c - Y.dot(c - p.q[0]) * Y;
  if ((xp - p.mid).norm() - p.rho > uc + 2 * rad) return 0;
  const double den = 1 - p.kmax * (uc + rad);
  return den > 0 ? den : -1;
}

double SweepPath::curvature_bound(const Box& b) const {
  double k = 0;
  const Vec3 c = b.center();
  const double rad = b.radius();
  double uc = -1;
  for (const SweepPiece& p : pieces) {
    if (p.line) continue;
    if (p.conic) {
      const double den = conic_den(p, c, rad, uc);
      if (den == 0) continue;
      if (!(den > 0)) return INFINITY;
      k = std::max(k, p.kmax / den);
      continue;
    }
    const Vec3 y = c - p.c;
    const double r = (y - Y.dot(y) * Y).norm() - rad;
    if (!(r > 0)) return INFINITY;
    k = std::max(k, 1 / r);
  }
  return k;
}

double SweepPath::curvature_rate_bound(const Box& b) const {
  double k = 0;
  const Vec3 c = b.center();
  const double rad = b.radius();
  double uc = -1;
  for (const SweepPiece& p : pieces) {
    if (!p.conic) continue;
    const double den = conic_den(p, c, rad, uc);
    if (den == 0) continue;
    if (!(den > 0)) return INFINITY;
    k = std::max(k, p.k1max / (den * den * den));
  }
  return k;
}

void SweepPath::setup_conic(SweepPiece* p, const Vec3& Y) {
  p->line = false;
  p->conic = true;
  p->length = (p->q[2] - p->q[0]).norm();
  p->mid = (p->q[0] + p->q[1] + p->q[2]) / 3;
  p->rho = 0;
  for (const Vec3& q : p->q) p->rho = std::max(p->rho, (q - p->mid).norm());
  // The curvature and its rate along the arc at 256 samples, with margins
  // for what falls between them (the curvature of a conic arc varies
  // smoothly and monotonically between its vertices).
  constexpr int n = 256;
  double kmin = INFINITY, kmx = -INFINITY, k1 = 0, kprev = 0, sprev = 0;
  for (int i = 0; i <= n; ++i) {
    const ConicPoint c = conic_at(*p, double(i) / n);
    const double k = conic_kappa(c, Y), sp = c.d1.norm();
    kmin = std::min(kmin, k);
    kmx = std::max(kmx, k);
    if (i > 0) k1 = std::max(k1, std::abs(k - kprev) / (0.5 * (sp + sprev) / n));
    kprev = k;
    sprev = sp;
  }
  p->kpos = kmx;
  p->kneg = kmin;
  p->kmax = 1.02 * std::max(std::abs(kmin), std::abs(kmx));
  p->k1max = 1.1 * k1 + 1e-12;
}

namespace {

// Do two conic pieces lie on one conic (the quarters of one ellipse)?
// Then the coordinates' derivatives of every order are continuous across
// their joint: no joint for the third-derivative bounds (an ellipse's
// extremal points lie on such joints). Tested by the conic of a through
// three points of b, in the path's plane.
bool same_conic(const SweepPiece& a, const SweepPiece& b, const Vec3& Y) {
  const Vec3 E1 = (a.q[2] - a.q[0]).normalized(), E2 = Y.cross(E1);
  auto plane = [&](const Vec3& x) { return Vec2(E1.dot(x - a.q[0]), E2.dot(x - a.q[0])); };
  CurveSegment cs;
  cs.line = false;
  cs.w = a.w;
  for (int i = 0; i < 3; ++i) cs.p[size_t(i)] = plane(a.q[size_t(i)]);
  const Quadratic2 g = cs.implicit();
  for (double t : {0.25, 0.5, 0.75})
    if (!(std::abs(g.value(plane(conic_at(b, t).B))) <= 1e-9 * (a.length + b.length))) return false;
  return true;
}

}  // namespace

void SweepPath::find_joints() {
  joints.clear();
  for (size_t k = closed ? 0 : 1; k < pieces.size(); ++k) {
    const SweepPiece& p = pieces[k];
    const SweepPiece& q = pieces[(k + pieces.size() - 1) % pieces.size()];  // the one before
    if (p.conic && q.conic && same_conic(q, p, Y)) continue;
    const bool same = !p.conic && !q.conic && p.line == q.line &&
                      (p.line || ((p.c - q.c).norm() <= 1e-9 * (p.R + p.c.norm()) &&
                                  std::abs(p.R - q.R) <= 1e-9 * p.R && p.sigma == q.sigma));
    if (same) continue;
    const Vec3 at = p.conic ? p.q[0] : p.line ? p.a : Vec3(p.c + p.R * p.a0);
    const Vec3 t = p.conic ? Vec3((p.q[1] - p.q[0]).normalized())
                   : p.line ? p.t
                            : Vec3((p.sigma * Y).cross(p.a0));
    joints.emplace_back(at, t);
  }
}

bool SweepPath::straddles_joint(const Box& b) const {
  const Vec3 c = b.center();
  const double rad = b.radius();
  for (const auto& [at, t] : joints)
    if (std::abs(t.dot(c - at)) <= rad && (c - at).norm() <= width + rad) return true;
  return false;
}

Box SweepPath::bounds(double umax, double vlo, double vhi) const {
  Box b;
  b.lo = Vec3::Constant(INFINITY);
  b.hi = Vec3::Constant(-INFINITY);
  auto add = [&](const Vec3& q, double ext) {
    b.lo = b.lo.cwiseMin(q - Vec3::Constant(ext));
    b.hi = b.hi.cwiseMax(q + Vec3::Constant(ext));
  };
  for (const SweepPiece& p : pieces) {
    if (p.conic) {
      for (const Vec3& q : p.q) add(q, umax);  // the control triangle holds the arc
    } else if (p.line) {
      add(p.a, umax);
      add(p.a + p.length * p.t, umax);
    } else {
      add(p.c, p.R + umax);  // the whole circle's box
    }
  }
  // Along Y from the plane: v in [vlo, vhi].
  Box out = b;
  for (int k = 0; k < 3; ++k) {
    out.lo[k] += std::min(vlo * Y[k], vhi * Y[k]);
    out.hi[k] += std::max(vlo * Y[k], vhi * Y[k]);
  }
  return out;
}

std::string fit_profile(SweepPath* path, const Curve2d& profile) {
  double ext = 0, minR = INFINITY;
  for (const CurveSegment& s : profile.segments)
    for (int j = 0; j < 3; ++j)
      if (s.index[j] >= 0) ext = std::max(ext, std::abs(s.p[j][0]));
  for (size_t k = 0; k < path->pieces.size(); ++k) {
    const SweepPiece& p = path->pieces[k];
    if (p.conic) {
      // 1 + kappa u > 0 at every profile point and arc point: the
      // coordinate lines u = const do not reach a centre of curvature.
      minR = std::min(minR, 1 / p.kmax);
      for (const CurveSegment& s : profile.segments)
        for (int j = 0; j < 3; ++j) {
          if (s.index[j] < 0) continue;
          const double u = s.p[j][0], kk = u < 0 ? p.kpos : p.kneg;
          if (!(1 + kk * u > 1e-9)) {
            char b[240];
            std::snprintf(b, sizeof b,
                          "point %d lies %g from the path towards a centre of curvature of its segment %zu "
                          "(radius of curvature down to %g there): the sweep would cross itself",
                          s.index[j], std::abs(u), k + 1, 1 / std::abs(kk));
            return b;
          }
        }
      continue;
    }
    if (p.line) continue;
    minR = std::min(minR, p.R);
    for (const CurveSegment& s : profile.segments)
      for (int j = 0; j < 3; ++j) {
        if (s.index[j] < 0) continue;
        const double in = -p.sigma * s.p[j][0];  // towards the arc's centre
        if (!(p.R - in > 1e-9 * p.R)) {
          char b[200];
          std::snprintf(b, sizeof b,
                        "point %d lies %g from the path towards the centre of an arc of radius %g: "
                        "the sweep would cross itself",
                        s.index[j], in, p.R);
          return b;
        }
      }
  }
  // Samples offset from the path by +-W must find their own path point
  // nearest (|u| = W): then no other part of the path comes within W of
  // it there. W starts halfway to the smallest arc radius and halves its
  // gap to the profile's reach while a sample fails.
  double hi = std::isfinite(minR) ? minR : 4 * ext + 1;
  for (int tries = 0; tries < 30; ++tries) {
    const double W = ext + 0.5 * (hi - ext);
    bool ok = true;
    for (const SweepPiece& p : path->pieces) {
      for (int i = 0; i <= 32 && ok; ++i) {
        Vec3 P, X;
        sample(p, path->Y, i / 32.0, P, X);
        for (double side : {1.0, -1.0}) {
          const Vec2 uv = path->local(P + side * W * X);
          if (std::abs(uv[0] - side * W) > 1e-9 * (W + p.R + p.length)) ok = false;
        }
      }
    }
    if (ok && !path->closed) {
      // The tube behind both caps: then the solid is the sweeps cut by the
      // two half spaces.
      for (const SweepPiece& p : path->pieces)
        for (int i = 0; i <= 32; ++i) {
          Vec3 P, X;
          sample(p, path->Y, i / 32.0, P, X);
          for (double side : {1.0, -1.0}) {
            const Vec3 q = P + side * ext * X;
            const double tol = 1e-9 * (W + p.R + p.length + q.norm());
            if (path->start_t.dot(q - path->start) < -tol || path->end_t.dot(path->end - q) < -tol)
              return "the path turns back across the plane at one of its ends: an open path's tube must lie "
                     "between its end planes";
          }
        }
    }
    if (ok) {
      path->width = W;
      return "";
    }
    hi = W;
  }
  char b[160];
  std::snprintf(b, sizeof b,
                "the profile reaches %g from the path, where other parts of the path come nearer: the "
                "sweep would cross itself",
                ext);
  return b;
}

namespace {

// f = g(u, v): grad f = g_u grad u + g_v Y, Hess f = g_uu du du^T +
// g_uv (du Y^T + Y du^T) + g_vv Y Y^T + g_u Hess u (du, Y orthonormal).
class SweepSurface final : public Surface {
 public:
  SweepSurface(std::shared_ptr<const SweepPath> path, const Quadratic2& g, std::string what)
      : path_(std::move(path)), g_(g), what_(std::move(what)) {
    Eigen::SelfAdjointEigenSolver<Mat2> es(2 * g_.A);
    hnorm_ = es.eigenvalues().cwiseAbs().maxCoeff();
  }
  double value(const Vec3& x) const override { return g_.value(path_->local(x)); }
  Vec3 gradient(const Vec3& x) const override {
    double u, v;
    Vec3 du;
    Mat3 hu;
    path_->frame(x, &u, &v, &du, &hu);
    const Vec2 d = g_.gradient({u, v});
    return d[0] * du + d[1] * path_->Y;
  }
  Mat3 hessian(const Vec3& x) const override {
    double u, v;
    Vec3 du;
    Mat3 hu;
    path_->frame(x, &u, &v, &du, &hu);
    const Vec2 d = g_.gradient({u, v});
    const Vec3& Y = path_->Y;
    return 2 * (g_.A(0, 0) * du * du.transpose() + g_.A(0, 1) * (du * Y.transpose() + Y * du.transpose()) +
                g_.A(1, 1) * Y * Y.transpose()) +
           d[0] * hu;
  }
  // Where the box stays in the tube: |2A| + max |g_u| times the largest
  // curvature of the coordinate lines (g_u is affine in (u, v): its
  // largest modulus over the box's rectangle is at a corner).
  double hessian_bound(const Box& b) const override {
    double gu;
    if (!in_tube(b, &gu)) return kHuge;
    const double k = path_->curvature_bound(b);
    if (!std::isfinite(k)) return kHuge;
    return hnorm_ + gu * k;
  }
  // The derivatives of Hess u bring one more factor of the curvature (and
  // along a conic the curvature's own rate); at a joint the Hessian jumps,
  // so no bound holds across it.
  double third_bound(const Box& b) const override {
    double gu;
    if (!in_tube(b, &gu) || path_->straddles_joint(b)) return kHuge;
    const double k = path_->curvature_bound(b);
    const double k1 = path_->curvature_rate_bound(b);
    if (!std::isfinite(k) || !std::isfinite(k1)) return kHuge;
    return 3 * hnorm_ * k + 3 * gu * k * k + gu * k1;
  }
  // (u, v) is 1-Lipschitz (u a signed distance in the plane, v the height
  // above it): the distance in the (u, v) plane to g's zero set bounds the
  // distance in space from below; |g(p) - g(p0)| <= G rho + H rho^2 / 2.
  double distance_bound(const Vec3& x) const override {
    const Vec2 p = path_->local(x);
    const double g0 = g_.value(p), G = g_.gradient(p).norm();
    const double d = 2 * std::abs(g0) / (G + std::sqrt(G * G + 2 * hnorm_ * std::abs(g0)));
    return std::copysign(d, g0);
  }
  // The box of {g(u, v) <= 0}: for an ellipse's inside the sweep of its
  // (u, v) box; for a line along v (a side u < u0, the path's inside
  // offset) the path's box grown by max(u0, 0) in the plane, unbounded
  // along Y (bounded there only when Y is an axis: by the box of v's range).
  Box bounding_box() const override {
    const Box all = Surface::bounding_box();
    const Vec3& Y = path_->Y;
    auto along_y = [&](double vlo, double vhi, Box b) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(Y[k]) == 1.0) {
          const double lo = path_->height + vlo, hi = path_->height + vhi;
          b.lo[k] = std::max(b.lo[k], Y[k] > 0 ? lo : -hi);
          b.hi[k] = std::min(b.hi[k], Y[k] > 0 ? hi : -lo);
        }
      return b;
    };
    const Mat2& A = g_.A;
    if (A(0, 0) > 0 && A.determinant() > 0) {
      const Mat2 Ai = A.inverse();
      const Vec2 c = -0.5 * Ai * g_.b;
      const double gc = g_.value(c);
      if (!(gc < 0)) return all;
      const double hu = std::sqrt(-gc * Ai(0, 0)), hv = std::sqrt(-gc * Ai(1, 1));
      const double umax = std::max(std::abs(c[0] - hu), std::abs(c[0] + hu));
      return path_->bounds(umax, c[1] - hv, c[1] + hv);
    }
    if (A.norm() > 0) return all;
    const double a = g_.b[0], b = g_.b[1];
    if (b == 0 && path_->closed && (a > 0) == path_->x_outward) {
      // u < u0 (or u > u0 when X points inwards): within |u0| of the path
      // or inside it.
      const Box p = path_->bounds(std::abs(g_.c / a), 0, 0);
      Box out = all;
      for (int k = 0; k < 3; ++k)
        if (std::abs(Y[k]) < 1e-300) out.lo[k] = p.lo[k], out.hi[k] = p.hi[k];
      return out;
    }
    if (a == 0 && b != 0) {
      const double v0 = -g_.c / b;
      return b > 0 ? along_y(-INFINITY, v0, all) : along_y(v0, INFINITY, all);
    }
    return all;
  }
  bool is_quadric() const override { return false; }
  // The same path and the same g (to rounding): one surface (the four
  // quarter arcs of a circular profile are one).
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const SweepSurface*>(&o);
    if (!t || t->path_ != path_) return 0;
    const double a[6] = {g_.A(0, 0), g_.A(0, 1), g_.A(1, 1), g_.b[0], g_.b[1], g_.c};
    const double b[6] = {t->g_.A(0, 0), t->g_.A(0, 1), t->g_.A(1, 1), t->g_.b[0], t->g_.b[1], t->g_.c};
    return same_coefficients(a, b, 6);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "extrusion surface of " << what_ << " (along a path of " << path_->pieces.size() << " pieces)";
    return s.str();
  }

 private:
  // Is the box within |u| < width, and the largest |g_u| over its (u, v)
  // rectangle.
  bool in_tube(const Box& b, double* gu) const {
    const Vec2 c = path_->local(b.center());
    const double rad = b.radius();
    if (!(std::abs(c[0]) + rad < path_->width)) return false;
    const double dv = 0.5 * path_->Y.cwiseAbs().dot(b.hi - b.lo);
    *gu = 0;
    for (double u : {c[0] - rad, c[0] + rad})
      for (double v : {c[1] - dv, c[1] + dv})
        *gu = std::max(*gu, std::abs(2 * (g_.A(0, 0) * u + g_.A(0, 1) * v) + g_.b[0]));
    return true;
  }

  std::shared_ptr<const SweepPath> path_;
  Quadratic2 g_;
  double hnorm_ = 0;
  std::string what_;
};

}  // namespace

std::string convex_profile(const Curve2d& profile) {
  const auto& seg = profile.segments;
  const bool inside_right = signed_area(profile) < 0;
  double scale = 0;
  for (const Vec2& q : profile.points) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < seg.size(); ++k) {
    Quadratic2 g = seg[k].implicit();
    if (inside_right) g = g.scaled(-1);
    if (!seg[k].line && !(g.A(0, 0) > 0 && g.A.determinant() > 0))
      return "segment " + std::to_string(k + 1) +
             " bulges inward: along a twisting path only convex profiles and polygons are supported yet";
    for (size_t j = 0; j < seg.size(); ++j)
      for (int i = 0; i <= 16; ++i)
        if (g.value(seg[j].eval(i / 16.0)) > 1e-9 * (scale + 1))
          return "segment " + std::to_string(j + 1) + " lies outside segment " + std::to_string(k + 1) +
                 "'s line or conic: along a twisting path only convex profiles and polygons are supported yet";
  }
  return "";
}

PolygonFormula polygon_formula(const Curve2d& profile) {
  PolygonFormula out;
  // The corners counterclockwise.
  std::vector<Vec2> c;
  for (const CurveSegment& s : profile.segments) c.push_back(s.p[0]);
  if (signed_area(profile) < 0) std::reverse(c.begin(), c.end());
  const int n = static_cast<int>(c.size());
  // The caps by ear clipping (the curve is simple: check_closed_chain).
  auto cross = [](const Vec2& a, const Vec2& b, const Vec2& q) {
    return (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
  };
  std::vector<int> left(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) left[size_t(i)] = i;
  std::vector<std::array<int, 3>> ears;
  while (left.size() > 3) {
    bool cut = false;
    const size_t m = left.size();
    for (size_t i = 0; i < m && !cut; ++i) {
      const int a = left[(i + m - 1) % m], b = left[i], d = left[(i + 1) % m];
      if (!(cross(c[size_t(a)], c[size_t(b)], c[size_t(d)]) > 0)) continue;  // reflex or flat
      bool empty = true;
      for (int q : left) {
        if (q == a || q == b || q == d) continue;
        const Vec2& x = c[size_t(q)];
        if (cross(c[size_t(a)], c[size_t(b)], x) >= 0 && cross(c[size_t(b)], c[size_t(d)], x) >= 0 &&
            cross(c[size_t(d)], c[size_t(a)], x) >= 0)
          empty = false;
      }
      if (!empty) continue;
      ears.push_back({a, b, d});
      left.erase(left.begin() + static_cast<long>(i));
      cut = true;
    }
    if (!cut) {
      out.error = "the profile could not be cut into triangles";
      return out;
    }
  }
  ears.push_back({left[0], left[1], left[2]});
  // The prism: corners i at w = 0 (index i) and w = 1 (index n + i).
  std::vector<Vec3> pts;
  for (int w = 0; w < 2; ++w)
    for (const Vec2& q : c) pts.emplace_back(q[0], q[1], w);
  std::vector<std::array<int, 3>> tris;
  for (const auto& t : ears) {
    tris.push_back({t[0], t[2], t[1]});              // bottom, facing -w
    tris.push_back({n + t[0], n + t[1], n + t[2]});  // top, facing +w
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    tris.push_back({i, j, n + j});
    tris.push_back({i, n + j, n + i});
  }
  const PolyhedronSolid ps = make_polyhedron(pts, tris);
  if (!ps.error.empty()) {
    out.error = ps.error;
    return out;
  }
  for (const PolyPlane& pl : ps.planes) {
    if (std::abs(pl.n[2]) > 0.5) {
      // A cap: on the slab 0 < w < 1 its "behind" literal is true.
      out.line_of.push_back(-1);
      continue;
    }
    Quadratic2 g;
    g.b = Vec2(pl.n[0], pl.n[1]).normalized();
    // Along the profile's x or y axis to rounding: exactly (a plane v = v0
    // is then made a plane).
    for (int k = 0; k < 2; ++k)
      if (std::abs(g.b[k]) < 1e-12) g.b[k] = 0, g.b[1 - k] = g.b[1 - k] > 0 ? 1 : -1;
    g.c = -g.b.dot(Vec2(pl.p[0], pl.p[1]));
    out.line_of.push_back(static_cast<int>(out.lines.size()));
    out.lines.push_back(g);
  }
  out.formula = ps.formula;
  return out;
}

std::unique_ptr<Surface> make_sweep_surface(std::shared_ptr<const SweepPath> path,
                                            const CurveSegment& s, bool inside_right,
                                            const std::string& what) {
  Quadratic2 g = s.implicit();
  if (inside_right) g = g.scaled(-1);
  return make_sweep_surface(std::move(path), g, what);
}

std::unique_ptr<Surface> make_sweep_surface(std::shared_ptr<const SweepPath> path, const Quadratic2& g,
                                            const std::string& what) {
  // A line along u (v = v0): the plane Y.x = height + v0.
  if (g.A.norm() == 0 && g.b[0] == 0 && g.b[1] != 0) {
    const double v0 = -g.c / g.b[1];
    return make_plane(path->Y * (path->height + v0), (g.b[1] > 0 ? 1.0 : -1.0) * path->Y);
  }
  return std::make_unique<SweepSurface>(std::move(path), g, what);
}

}  // namespace mg::csg
