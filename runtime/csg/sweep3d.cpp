#include "csg/sweep3d.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mg::csg {

namespace {

constexpr double kHuge = 1e150;

std::string vec3(const Vec3& v) {
  // Rounding's residues (a cosine of 90 degrees) printed as 0.
  const double m = 1e-12 * (v.cwiseAbs().maxCoeff() + 1);
  auto c = [&](double a) { return std::abs(a) < m ? 0.0 : a; };
  std::ostringstream s;
  s << "(" << c(v.x()) << ", " << c(v.y()) << ", " << c(v.z()) << ")";
  return s.str();
}

// The unit radial direction of an arc at angle phi from a0 about n.
Vec3 radial(const TwistPiece& p, double phi) { return std::cos(phi) * p.a0 + std::sin(phi) * p.n.cross(p.a0); }

}  // namespace

double TwistPath::piece_length(int k) const {
  const TwistPiece& p = pieces[size_t(k)];
  return p.line ? p.length : p.R * p.angle;
}

TwistFrame TwistPath::frame_at(int k, double s) const {
  const TwistPiece& p = pieces[size_t(k)];
  if (!p.line) return frame_at_radial(k, radial(p, s / p.R));
  TwistFrame f;
  f.P = p.a + s * p.t;
  f.t = p.t;
  const double c = d.dot(f.t);
  f.Y = (d - c * f.t) / std::sqrt(std::max(1 - c * c, 1e-300));
  f.X = f.t.cross(f.Y);
  return f;
}

TwistFrame TwistPath::frame_at_radial(int k, const Vec3& r) const {
  const TwistPiece& p = pieces[size_t(k)];
  TwistFrame f;
  Vec3 t1 = Vec3::Zero();
  double kap = 0;
  {
    f.P = p.c + p.R * r;
    f.t = p.n.cross(r);
    kap = 1 / p.R;
    t1 = -r * kap;  // t' = kappa N, N = -r; t'' = -kappa^2 t
  }
  const double c = d.dot(f.t), q = d.dot(t1);
  const double e = std::sqrt(std::max(1 - c * c, 1e-300));
  f.Y = (d - c * f.t) / e;
  f.X = f.t.cross(f.Y);
  f.kX = t1.dot(f.X);
  f.kY = t1.dot(f.Y);  // = q / e
  // tau = X'.Y = -X.Y', Y' = (e' - Y (Y.e')) / |e|, e' = -q t - c t'.
  f.tau = c * f.kX / e;
  f.kX1 = f.tau * f.kY;  // t''.X + t'.X' = 0 + tau kY
  f.kY1 = -kap * kap * c / e + q * q * c / (e * e * e);
  f.tau1 = (q * f.kX + c * f.tau * f.kY) / e + c * c * q * f.kX / (e * e * e);
  return f;
}

TwistPath::Foot TwistPath::nearest(const Vec3& x) const {
  Foot best;
  for (size_t k = 0; k < pieces.size(); ++k) {
    const TwistPiece& p = pieces[k];
    Foot f;
    f.piece = static_cast<int>(k);
    if (p.line) {
      const double a = p.t.dot(x - p.a);
      f.s = std::clamp(a, 0.0, p.length);
      f.clamped = f.s != a;
      f.dist = (x - p.a - f.s * p.t).norm();
    } else {
      const Vec3 y = x - p.c;
      const double h = p.n.dot(y);
      const Vec3 q = y - h * p.n;
      const double qn = q.norm();
      if (q.dot(p.mid) >= p.cos_half * qn) {
        // Within the arc (its parameter only for the nearest piece, below).
        f.s = -1;
        f.radial = qn > 0 ? Vec3(q / qn) : p.mid;
        f.dist = std::hypot(qn - p.R, h);
      } else {
        // Beyond the arc: the nearer of its ends.
        const double d0 = (x - p.c - p.R * p.a0).norm(), d1 = (x - p.c - p.R * radial(p, p.angle)).norm();
        f.s = d0 <= d1 ? 0.0 : p.R * p.angle;
        f.radial = d0 <= d1 ? p.a0 : radial(p, p.angle);
        f.dist = std::min(d0, d1);
        f.clamped = true;
      }
    }
    if (f.dist < best.dist) best = f;
  }
  if (best.s < 0) {
    const TwistPiece& p = pieces[size_t(best.piece)];
    const Vec3& r = best.radial;
    double phi = std::atan2(p.n.cross(p.a0).dot(r), p.a0.dot(r));
    if (phi < 0) phi += 2 * M_PI;
    // Just outside [0, angle] by rounding: the nearer end.
    if (phi > p.angle) phi = phi - p.angle < 2 * M_PI - phi ? p.angle : 0.0;
    best.s = p.R * phi;
  }
  // Beyond a joint the next piece's foot is the same point: only an open
  // path's two ends clamp for real.
  if (best.clamped && closed) best.clamped = false;
  if (best.clamped) {
    const bool at_start = best.piece == 0 && best.s == 0;
    const bool at_end = best.piece + 1 == static_cast<int>(pieces.size()) && best.s > 0;
    best.clamped = at_start || at_end;
  }
  return best;
}

TwistPath::Coords TwistPath::coords(const Vec3& x, bool derivatives, bool hessians) const {
  struct Last {
    uint64_t id = 0;
    Vec3 x = Vec3::Constant(NAN);
    int level = -1;
    Coords c;
  };
  thread_local Last last;
  const int level = hessians ? 2 : derivatives ? 1 : 0;
  if (last.id == id && id != 0 && last.level >= level && last.x == x) return last.c;
  Coords c = compute(x, derivatives, hessians);
  last = {id, x, level, c};
  return c;
}

TwistPath::Coords TwistPath::compute(const Vec3& x, bool derivatives, bool hessians) const {
  const Foot ft = nearest(x);
  const TwistFrame F = pieces[size_t(ft.piece)].line ? frame_at(ft.piece, ft.s) : frame_at_radial(ft.piece, ft.radial);
  const Vec3 r = x - F.P;
  Coords c;
  c.u = F.X.dot(r);
  c.v = F.Y.dot(r);
  c.rho = r.norm();
  c.m = 1 - c.u * F.kX - c.v * F.kY;
  if (!derivatives) return c;
  const Vec3 rh = c.rho > 0 ? Vec3(r / c.rho) : F.X;
  c.drho = rh;
  if (ft.clamped && std::abs(F.t.dot(r)) > 1e-12 * (c.rho + 1)) {
    // Beyond an open path's end (outside its cap): the end's frame, fixed.
    c.du = F.X;
    c.dv = F.Y;
    if (hessians && c.rho > 0) c.hrho = (Mat3::Identity() - rh * rh.transpose()) / c.rho;
    return c;
  }
  const double u = c.u, v = c.v, tau = F.tau;
  const double m = 1 - u * F.kX - v * F.kY;
  const Vec3& t = F.t;
  c.du = F.X + (v * tau / m) * t;
  c.dv = F.Y - (u * tau / m) * t;
  if (!hessians) return c;
  // grad u = G(s, u, v): Hess u = G_s grad s^T + G_u grad u^T + G_v grad v^T
  // with grad s = t / m, m_s = -u kX' - v kY' (sweep3d.h).
  const Vec3 gs = t / m;
  const double ms = -u * F.kX1 - v * F.kY1;
  const Vec3 t1 = F.kX * F.X + F.kY * F.Y;
  const Vec3 X1 = -F.kX * t + tau * F.Y, Y1 = -F.kY * t - tau * F.X;
  const Vec3 Au = X1 + (v * F.tau1 / m - v * tau * ms / (m * m)) * t + (v * tau / m) * t1;
  Mat3 hu = Au * gs.transpose() + (v * tau * F.kX / (m * m)) * t * c.du.transpose() +
            (tau / m + v * tau * F.kY / (m * m)) * t * c.dv.transpose();
  const Vec3 Av = Y1 - (u * F.tau1 / m - u * tau * ms / (m * m)) * t - (u * tau / m) * t1;
  Mat3 hv = Av * gs.transpose() - (tau / m + u * tau * F.kX / (m * m)) * t * c.du.transpose() -
            (u * tau * F.kY / (m * m)) * t * c.dv.transpose();
  c.hu = 0.5 * (hu + hu.transpose());
  c.hv = 0.5 * (hv + hv.transpose());
  // rho = |x - P|: Hess rho = (I - rh rh^T)(I - t grad s^T) / rho.
  if (c.rho > 0) c.hrho = (Mat3::Identity() - rh * rh.transpose() - t * t.transpose() / m) / c.rho;
  return c;
}

double TwistPath::piece_distance(int k, const Vec3& x) const {
  const TwistPiece& p = pieces[size_t(k)];
  if (p.line) return (x - p.a - std::clamp(p.t.dot(x - p.a), 0.0, p.length) * p.t).norm();
  const Vec3 y = x - p.c;
  const double h = p.n.dot(y);
  const Vec3 q = y - h * p.n;
  const double qn = q.norm();
  if (q.dot(p.mid) >= p.cos_half * qn) return std::hypot(qn - p.R, h);
  return std::min((x - p.c - p.R * p.a0).norm(), (x - p.c - p.R * radial(p, p.angle)).norm());
}

TwistRates TwistPath::rates_near(const Vec3& c, double rho_c, double rad) const {
  TwistRates k;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const TwistPiece& p = pieces[i];
    if (p.line || piece_distance(static_cast<int>(i), c) > rho_c + 2 * rad) continue;
    k.kmax = std::max(k.kmax, p.kmax);
    k.taumax = std::max(k.taumax, p.taumax);
    k.k1max = std::max(k.k1max, p.k1max);
    k.tau1max = std::max(k.tau1max, p.tau1max);
  }
  return k;
}

double TwistPath::lipschitz(double r, const TwistRates& k) const {
  const double m = k.m_at(r);
  if (!(m > 0)) return kHuge;
  const double a = k.taumax * r / m;
  return std::sqrt(1 + a * a);
}

double TwistPath::coord_hessian_bound(double r, const TwistRates& kr) const {
  const double kmax = kr.kmax, taumax = kr.taumax, tau1max = kr.tau1max;
  const double m = kr.m_at(r);
  if (!(m > 0)) return kHuge;
  const double L = lipschitz(r, kr), k1 = std::sqrt(2.0) * kr.k1max;
  // The terms of Hess u in coords(), each bounded by its factors' bounds
  // (|u|, |v| <= r, |kX|, |kY| <= kmax, |m_s| <= r k1).
  const double A = kmax + taumax + r * tau1max / m + r * taumax * r * k1 / (m * m) + r * taumax * kmax / m;
  return A / m + (r * taumax * kmax / (m * m)) * L + (taumax / m + r * taumax * kmax / (m * m)) * L;
}

bool TwistPath::straddles_joint(const Box& b) const {
  const Vec3 c = b.center();
  const double rad = b.radius();
  for (const auto& [at, t] : joints)
    if (std::abs(t.dot(c - at)) <= rad && (c - at).norm() <= width + rad) return true;
  return false;
}

Box TwistPath::bounds(double grow) const {
  Box b;
  b.lo = Vec3::Constant(INFINITY);
  b.hi = Vec3::Constant(-INFINITY);
  for (const TwistPiece& p : pieces) {
    if (p.line) {
      for (const Vec3& q : {p.a, Vec3(p.a + p.length * p.t)}) {
        b.lo = b.lo.cwiseMin(q);
        b.hi = b.hi.cwiseMax(q);
      }
    } else {
      // The whole circle's box: its extent along axis k is R sqrt(1 - n_k^2).
      for (int k = 0; k < 3; ++k) {
        const double e = p.R * std::sqrt(std::max(0.0, 1 - p.n[k] * p.n[k]));
        b.lo[k] = std::min(b.lo[k], p.c[k] - e);
        b.hi[k] = std::max(b.hi[k], p.c[k] + e);
      }
    }
  }
  b.lo -= Vec3::Constant(grow);
  b.hi += Vec3::Constant(grow);
  return b;
}

bool path_twists(const Curve3d& path, const Vec3& d) {
  bool lines = true;
  for (const CurveSegment3& s : path.segments) lines = lines && s.line;
  if (lines || !(d.norm() > 0) || path.segments.empty()) return false;
  const Vec3 n = d.normalized();
  double scale = 0;
  for (const Vec3& q : path.points) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double h = n.dot(path.segments.front().p[0]);
  for (const CurveSegment3& s : path.segments)
    for (const Vec3& q : s.p)
      if (std::abs(n.dot(q) - h) > 1e-9 * (scale + 1)) return true;
  return false;
}

std::string make_twisted_path(const Curve3d& path, const Vec3& d, TwistPath* out) {
  TwistPath tp;
  tp.d = d.normalized();
  const auto& seg = path.segments;
  for (size_t k = 0; k < seg.size(); ++k) {
    const CurveSegment3& s = seg[k];
    TwistPiece p;
    p.line = s.line;
    if (s.line) {
      p.a = s.p[0];
      p.length = (s.p[2] - s.p[0]).norm();
      p.t = (s.p[2] - s.p[0]) / p.length;
    } else {
      const Vec3 l0 = s.p[1] - s.p[0], l1 = s.p[2] - s.p[1];
      if (std::abs(l0.norm() - l1.norm()) > 1e-9 * std::max(l0.norm(), l1.norm()))
        return "segment " + std::to_string(k + 1) +
               " is a spline of unequal legs (an arc of an ellipse): along a path leaving the plane normal to "
               "d, only lines and circular arcs (splines of equal legs) are supported yet";
      // The legs are tangent at the ends: the centre lies on the normals
      // there, in the legs' plane, at R = |leg| / tan(half the turn).
      const Vec3 e0 = l0.normalized(), e1 = l1.normalized();
      p.n = e0.cross(e1).normalized();
      p.angle = std::acos(std::clamp(e0.dot(e1), -1.0, 1.0));
      p.R = l0.norm() / std::tan(0.5 * p.angle);
      p.c = s.p[0] + p.R * p.n.cross(e0);
      p.a0 = (s.p[0] - p.c) / p.R;
      p.mid = radial(p, 0.5 * p.angle);
      p.cos_half = std::cos(0.5 * p.angle);
    }
    tp.pieces.push_back(p);
  }
  tp.closed = seg.back().index[2] == seg.front().index[0];
  tp.start = seg.front().p[0];
  tp.start_t = (seg.front().p[1] - seg.front().p[0]).normalized();
  tp.end = seg.back().p[2];
  tp.end_t = (seg.back().p[2] - seg.back().p[1]).normalized();
  // Netgen's frame needs t not along d: |d.t| is largest on an arc where
  // its radial direction is along d x n (and at its ends); with the rates
  // sampled for the bounds.
  for (size_t k = 0; k < tp.pieces.size(); ++k) {
    const TwistPiece& p = tp.pieces[k];
    double worst = 0;
    Vec3 at = p.line ? p.a : p.c + p.R * p.a0;
    auto check = [&](double s) {
      const TwistFrame f = tp.frame_at(static_cast<int>(k), s);
      const double a = std::abs(tp.d.dot(f.t));
      if (a > worst) worst = a, at = f.P;
    };
    check(0);
    check(tp.piece_length(static_cast<int>(k)));
    if (!p.line) {
      const Vec3 w = tp.d.cross(p.n);
      double phi = std::atan2(p.n.cross(p.a0).dot(w), p.a0.dot(w));
      for (int i = 0; i < 2; ++i, phi += M_PI) {
        double f = std::fmod(phi + 4 * M_PI, 2 * M_PI);
        if (f <= p.angle) check(f * p.R);
      }
      constexpr int n = 256;
      double taum = 0, tau1 = 0, k1 = 0;
      for (int i = 0; i <= n; ++i) {
        const TwistFrame f = tp.frame_at(static_cast<int>(k), p.R * p.angle * i / n);
        if (!(std::abs(tp.d.dot(f.t)) < 1 - 1e-9)) break;  // reported below
        taum = std::max(taum, std::abs(f.tau));
        tau1 = std::max(tau1, std::abs(f.tau1));
        k1 = std::max({k1, std::abs(f.kX1), std::abs(f.kY1)});
      }
      TwistPiece& pk = tp.pieces[k];
      pk.kmax = 1 / p.R;
      pk.taumax = 1.1 * taum + 1e-12;
      pk.tau1max = 1.1 * tau1 + 1e-12;
      pk.k1max = 1.1 * k1 + 1e-12;
      tp.kmax = std::max(tp.kmax, pk.kmax);
      tp.taumax = std::max(tp.taumax, pk.taumax);
      tp.tau1max = std::max(tp.tau1max, pk.tau1max);
      tp.k1max = std::max(tp.k1max, pk.k1max);
    }
    if (!(worst < 1 - 1e-9))
      return "d " + vec3(d) + " is parallel to the path at " + vec3(at) + " (segment " + std::to_string(k + 1) +
             "): it fixes no direction of the profile there";
  }
  for (size_t k = tp.closed ? 0 : 1; k < tp.pieces.size(); ++k) {
    const TwistPiece& p = tp.pieces[k];
    const TwistPiece& q = tp.pieces[(k + tp.pieces.size() - 1) % tp.pieces.size()];
    const bool same = p.line == q.line && (p.line || ((p.c - q.c).norm() <= 1e-9 * (p.R + p.c.norm()) &&
                                                      std::abs(p.R - q.R) <= 1e-9 * p.R && p.n.dot(q.n) > 1 - 1e-9));
    if (same) continue;
    const TwistFrame f = tp.frame_at(static_cast<int>(k), 0);
    tp.joints.emplace_back(f.P, f.t);
  }
  static std::atomic<uint64_t> ids{0};
  tp.id = ++ids;
  *out = std::move(tp);
  return "";
}

std::string fit_twisted_profile(TwistPath* path, const Curve2d& profile) {
  double ext = 0, minR = INFINITY;
  for (const CurveSegment& s : profile.segments)
    for (int j = 0; j < 3; ++j)
      if (s.index[j] >= 0) ext = std::max(ext, s.p[j].norm());
  double scale = 0;
  for (size_t k = 0; k < path->pieces.size(); ++k) {
    const TwistPiece& p = path->pieces[k];
    scale = std::max({scale, path->piece_length(static_cast<int>(k)), p.R});
    if (p.line) continue;
    minR = std::min(minR, p.R);
    if (!(ext < p.R * (1 - 1e-9))) {
      char b[200];
      std::snprintf(b, sizeof b,
                    "the profile reaches %g from the path, as far as the radius %g of its segment %zu: the "
                    "sweep would cross itself",
                    ext, p.R, k + 1);
      return b;
    }
  }
  // Samples offset from the path by W in 8 directions of the normal plane
  // must come back to their own coordinates (no other part of the path
  // nearer); W halves its gap to the profile's radius while one fails.
  double hi = std::isfinite(minR) ? minR : 4 * ext + 1;
  for (int tries = 0; tries < 30; ++tries) {
    const double W = ext + 0.5 * (hi - ext);
    bool ok = true;
    for (size_t k = 0; k < path->pieces.size() && ok; ++k) {
      const double len = path->piece_length(static_cast<int>(k));
      for (int i = 0; i <= 32 && ok; ++i) {
        const TwistFrame f = path->frame_at(static_cast<int>(k), len * i / 32);
        for (int a = 0; a < 8 && ok; ++a) {
          const double th = a * M_PI / 4, cu = W * std::cos(th), cv = W * std::sin(th);
          const TwistPath::Coords c = path->coords(f.P + cu * f.X + cv * f.Y, false, false);
          if (std::abs(c.u - cu) + std::abs(c.v - cv) > 1e-9 * (W + scale)) ok = false;
        }
      }
    }
    const double cut = ext + 0.5 * (W - ext), ball = cut + 0.5 * (W - cut);
    if (ok && !path->closed) {
      // The caps act within the balls about the ends only (a climbing path
      // passes behind its end planes elsewhere): no part of the tube (its
      // axis and its radius ext, sampled) may lie there behind them.
      for (size_t k = 0; k < path->pieces.size(); ++k) {
        const double len = path->piece_length(static_cast<int>(k));
        for (int i = 0; i <= 32; ++i) {
          const TwistFrame f = path->frame_at(static_cast<int>(k), len * i / 32);
          for (int a = 0; a <= 8; ++a) {
            const double th = a * M_PI / 4, r = a < 8 ? ext : 0;
            const Vec3 q = f.P + r * (std::cos(th) * f.X + std::sin(th) * f.Y);
            const double tol = 1e-9 * (W + scale + q.norm());
            if ((path->start_t.dot(q - path->start) < -tol && (q - path->start).norm() < ball) ||
                (path->end_t.dot(path->end - q) < -tol && (q - path->end).norm() < ball))
              return "the path turns back across the plane at one of its ends: an open path's tube must lie "
                     "between its end planes near its ends";
          }
        }
      }
    }
    if (ok) {
      path->ext = ext;
      path->width = W;
      path->cut = cut;
      path->cap_ball = ball;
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

// f = g(u, v): grad f = g_u grad u + g_v grad v, Hess f = g_uu du du^T +
// g_uv (du dv^T + dv du^T) + g_vv dv dv^T + g_u Hess u + g_v Hess v.
// What matters is its part inside the cutting tube rho < cut (the solid's
// part of space); beyond the reach the surface is torn (sweep3d.h).
class TwistSurface final : public Surface {
 public:
  TwistSurface(std::shared_ptr<const TwistPath> path, const Quadratic2& g, std::string what)
      : path_(std::move(path)), g_(g), what_(std::move(what)) {
    Eigen::SelfAdjointEigenSolver<Mat2> es(2 * g_.A);
    hnorm_ = es.eigenvalues().cwiseAbs().maxCoeff();
  }
  double value(const Vec3& x) const override {
    const TwistPath::Coords c = path_->coords(x, false, false);
    return g_.value({c.u, c.v});
  }
  Vec3 gradient(const Vec3& x) const override {
    const TwistPath::Coords c = path_->coords(x, true, false);
    const Vec2 d = g_.gradient({c.u, c.v});
    return d[0] * c.du + d[1] * c.dv;
  }
  Mat3 hessian(const Vec3& x) const override {
    const TwistPath::Coords c = path_->coords(x, true, true);
    const Vec2 d = g_.gradient({c.u, c.v});
    return 2 * (g_.A(0, 0) * c.du * c.du.transpose() + g_.A(0, 1) * (c.du * c.dv.transpose() + c.dv * c.du.transpose()) +
                g_.A(1, 1) * c.dv * c.dv.transpose()) +
           d[0] * c.hu + d[1] * c.hv;
  }
  // Within the reach: |2A| L^2 + sqrt 2 max |grad g| times the bound of the
  // coordinates' Hessians (|grad g| affine: at most its value at the
  // centre plus |2A| L rad).
  double hessian_bound(const Box& b) const override {
    double G, r, L;
    TwistRates k;
    if (!in_tube(b, &G, &r, &L, &k)) return kHuge;
    return hnorm_ * L * L + std::sqrt(2.0) * G * path_->coord_hessian_bound(r, k);
  }
  // No closed bound: the coordinates' third derivatives bring one more
  // factor of the curvatures (a torus's is 2 / r^2 where its Hessian is
  // 1 / r), taken with a margin; none across a joint.
  double third_bound(const Box& b) const override {
    double G, r, L;
    TwistRates k;
    if (!in_tube(b, &G, &r, &L, &k) || path_->straddles_joint(b)) return kHuge;
    const double H = path_->coord_hessian_bound(r, k);
    return 3 * hnorm_ * L * H + std::sqrt(2.0) * G * 6 * H * H;
  }
  // (u, v) is L-Lipschitz within the reach: the distance in the (u, v)
  // plane to g's zero set over L bounds the distance within it; a path out
  // of the reach and back into the cutting tube is longer than
  // 2 width - rho - cut; beyond the reach rho - cut.
  double distance_bound(const Vec3& x) const override {
    const TwistPath::Coords c = path_->coords(x, false, false);
    const Vec2 p(c.u, c.v);
    const double g0 = g_.value(p), G = g_.gradient(p).norm();
    const double W = path_->width, cut = path_->cut;
    double d;
    if (c.rho < W) {
      const double duv = 2 * std::abs(g0) / (G + std::sqrt(G * G + 2 * hnorm_ * std::abs(g0)));
      d = std::min(duv / path_->lipschitz(W), 2 * W - c.rho - cut);
      // A path shorter than duv stays within rho + duv (rho is
      // 1-Lipschitz), where (u, v) is L(rho + duv)-Lipschitz: L(W) alone
      // grows without bound as the reach nears a radius of curvature (m ->
      // 0) on a twisting path, and the box tests would keep every surface
      // everywhere (the stadium with d = (0, 1, 1): the special points'
      // bisection gave up).
      const double r1 = c.rho + duv;
      if (r1 < W) d = std::max(d, duv / path_->lipschitz(r1));
    } else {
      d = c.rho - cut;
    }
    return std::copysign(std::max(d, 0.0), g0);
  }
  // The box of {g(u, v) <= 0} for an ellipse's inside along a closed path:
  // there every point's nearest path point is a foot of its normal (the
  // path is G1, so a clamped piece's end is the next piece's foot), so
  // rho = |(u, v)| is at most the ellipse's farthest point from the path,
  // |centre| plus its largest semi-axis. Such a surface may be a face
  // without edges (a circle profile), seeded from this box
  // (surface/faces.cpp). Else (a line, an open path, whose end caps are
  // seen obliquely: rho above |(u, v)|) unbounded.
  Box bounding_box() const override {
    const Box all = Surface::bounding_box();
    const Mat2& A = g_.A;
    if (!path_->closed || !(A(0, 0) > 0 && A.determinant() > 0)) return all;
    const Mat2 Ai = A.inverse();
    const Vec2 c = -0.5 * Ai * g_.b;
    const double gc = g_.value(c);
    if (!(gc < 0)) return all;
    Eigen::SelfAdjointEigenSolver<Mat2> es(Ai);
    const double r = c.norm() + std::sqrt(-gc * es.eigenvalues().maxCoeff());
    return path_->bounds(r * (1 + 1e-9) + 1e-12);
  }
  bool is_quadric() const override { return false; }
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const TwistSurface*>(&o);
    if (!t || t->path_ != path_) return 0;
    const double a[6] = {g_.A(0, 0), g_.A(0, 1), g_.A(1, 1), g_.b[0], g_.b[1], g_.c};
    const double b[6] = {t->g_.A(0, 0), t->g_.A(0, 1), t->g_.A(1, 1), t->g_.b[0], t->g_.b[1], t->g_.c};
    return same_coefficients(a, b, 6);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "extrusion surface of " << what_ << " (along a twisting path of " << path_->pieces.size() << " pieces)";
    return s.str();
  }

 private:
  // Is the box within the reach; then the largest |grad g| over it, its
  // largest rho, the frame's rates of the pieces near it and the Lipschitz
  // constant there.
  bool in_tube(const Box& b, double* G, double* r, double* L, TwistRates* k) const {
    const TwistPath::Coords c = path_->coords(b.center(), false, false);
    const double rad = b.radius();
    *r = c.rho + rad;
    if (!(*r < path_->width)) return false;
    *k = path_->rates_near(b.center(), c.rho, rad);
    // m over the box from its value at the centre: |grad m| <= sqrt 2
    // (kmax L + r k1max / m) (m = 1 - u kX - v kY, |grad s| = 1 / m); m
    // jumps across a joint (the curvature does), so not there. Far above
    // the worst case 1 - kmax r where the profile's side towards the
    // curvature centre is not the box's (the top of a profile tilted by a
    // twisting frame), whose powers divide the Hessian bounds.
    const double m0 = 1 - k->kmax * *r;
    if (m0 > 0 && !path_->straddles_joint(b)) {
      const double L0 = path_->lipschitz(*r, *k);
      k->mlo = c.m - rad * std::sqrt(2.0) * (k->kmax * L0 + *r * k->k1max / m0);
    }
    *L = path_->lipschitz(*r, *k);
    *G = g_.gradient({c.u, c.v}).norm() + hnorm_ * *L * rad;
    return true;
  }

  std::shared_ptr<const TwistPath> path_;
  Quadratic2 g_;
  double hnorm_ = 0;
  std::string what_;
};

// rho - cut: the distance to the path (1-Lipschitz everywhere) less the
// cutting tube's radius.
class TwistTube final : public Surface {
 public:
  explicit TwistTube(std::shared_ptr<const TwistPath> path) : path_(std::move(path)) {}
  double value(const Vec3& x) const override { return path_->coords(x, false, false).rho - path_->cut; }
  Vec3 gradient(const Vec3& x) const override { return path_->coords(x, true, false).drho; }
  Mat3 hessian(const Vec3& x) const override { return path_->coords(x, true, true).hrho; }
  // |Hess rho| <= 1 / rho + kappa / m between rho_min and rho_max (below the reach).
  double hessian_bound(const Box& b) const override {
    const double rc = path_->coords(b.center(), false, false).rho, rad = b.radius();
    const double lo = rc - rad, hi = rc + rad, m = 1 - path_->kmax * hi;
    if (!(lo > 0) || !(hi < path_->width) || !(m > 0)) return kHuge;
    return 1 / lo + path_->kmax / m;
  }
  double third_bound(const Box& b) const override {
    const double rc = path_->coords(b.center(), false, false).rho, rad = b.radius();
    const double lo = rc - rad, hi = rc + rad, m = 1 - path_->kmax * hi;
    if (!(lo > 0) || !(hi < path_->width) || !(m > 0) || path_->straddles_joint(b)) return kHuge;
    const double H = 1 / lo + path_->kmax / m + path_->taumax / m;
    return 6 * H * H;
  }
  double distance_bound(const Vec3& x) const override { return value(x); }
  Box bounding_box() const override { return path_->bounds(path_->cut); }
  bool is_quadric() const override { return false; }
  int same_nonquadric(const Surface& o) const override {
    auto* t = dynamic_cast<const TwistTube*>(&o);
    return t && t->path_ == path_ ? 1 : 0;
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "extrusion's cutting tube of radius " << path_->cut << " (along a twisting path of "
      << path_->pieces.size() << " pieces)";
    return s.str();
  }

 private:
  std::shared_ptr<const TwistPath> path_;
};

}  // namespace

std::unique_ptr<Surface> make_twist_surface(std::shared_ptr<const TwistPath> path, const Quadratic2& g,
                                            const std::string& what) {
  return std::make_unique<TwistSurface>(std::move(path), g, what);
}

std::unique_ptr<Surface> make_twist_tube(std::shared_ptr<const TwistPath> path) {
  return std::make_unique<TwistTube>(std::move(path));
}

}  // namespace mg::csg
