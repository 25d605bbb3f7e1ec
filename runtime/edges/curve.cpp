#include "edges/curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mg::edges {

using csg::Surface;

bool project_to_edge(const Surface& s1, const Surface& s2, const Vec3& x0, double scale, Vec3* out) {
  Vec3 x = x0;
  double prev = std::numeric_limits<double>::infinity();
  const double floor = 1e-15 * (scale + x0.norm());  // a few ulps of the coordinates
  for (int it = 0; it < 60; ++it) {
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = s1.gradient(x).transpose();
    J.row(1) = s2.gradient(x).transpose();
    const Eigen::Vector2d F(s1.value(x), s2.value(x));
    const Eigen::Matrix2d JJ = J * J.transpose();
    if (!(std::abs(JJ.determinant()) > 1e-24 * JJ.squaredNorm())) return false;
    const Vec3 step = J.transpose() * JJ.ldlt().solve(F);
    if (!step.allFinite()) return false;
    const double n = step.norm();
    // Quadratic convergence ends in rounding noise: stop once the step is
    // at rounding level or no longer shrinks there.
    if (n <= floor || (n >= prev && n < 1e-9 * scale)) {
      if (n < prev) x -= step;
      *out = x;
      return true;
    }
    x -= step;
    prev = n;
  }
  return false;
}

Vec3 curve_tangent(const Surface& s1, const Surface& s2, const Vec3& x) {
  Vec3 t = s1.gradient(x).cross(s2.gradient(x));
  const double n = t.norm();
  return n > 0 ? Vec3(t / n) : Vec3::Zero();
}

namespace {

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// The largest kink of a curve crossed (radians, 30 degrees).
constexpr double kKinkTurn = M_PI / 6;

}  // namespace

FollowResult follow_curve(const Surface& s1, const Surface& s2, const Vec3& start, const Vec3& dir,
                          const std::vector<FollowTarget>& targets, double max_step, double scale,
                          const EdgeOptions& opt) {
  FollowResult r;
  r.curve.push_back(start);
  Vec3 x = start, t = dir.normalized();
  // The orientation relative to grad f1 x grad f2; at a degenerated start
  // (parallel normals) it is known only after the first step.
  bool sign_known = false;
  const Vec3 t0 = curve_tangent(s1, s2, start);
  if (std::abs(t0.dot(t)) > 0.5) {
    r.sign = t0.dot(t) > 0 ? 1 : -1;
    sign_known = true;
  }
  double L = max_step;
  double kappa = 0;  // curvature measured over the last accepted step
  double travelled = 0;
  const double max_length = 50 * scale;
  const double min_step = 1e-10 * scale;
  const double cos_chord = std::cos(2 * opt.max_turn), cos_end = std::cos(3 * opt.max_turn);
  while (r.steps < 1000000) {
    // End point reached (4.1)? A target ahead within reach of this step,
    // whose outward direction is opposite to ours, on the same branch of
    // the curve (the projected midpoint stays near the chord).
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < targets.size(); ++k) {
      const FollowTarget& tg = targets[k];
      const Vec3 d = tg.p - x;
      const double dn = d.norm();
      if (dn < 1e-12 * scale || dn > 1.5 * L || dn >= best_d) continue;
      if (d.dot(t) < cos_chord * dn || -tg.dir.dot(t) < cos_end) continue;
      Vec3 m;
      if (!project_to_edge(s1, s2, 0.5 * (x + tg.p), scale, &m)) continue;
      if ((m - 0.5 * (x + tg.p)).norm() > 0.05 * dn) continue;
      best = static_cast<int>(k);
      best_d = dn;
    }
    if (best >= 0) {
      if (!sign_known) {
        Vec3 m;
        const Vec3 chord = targets[best].p - x;
        if (project_to_edge(s1, s2, x + 0.5 * chord, scale, &m))
          r.sign = curve_tangent(s1, s2, m).dot(chord) > 0 ? 1 : -1;
      }
      r.curve.push_back(targets[best].p);
      r.target = targets[best].id;
      r.ok = true;
      return r;
    }
    if (travelled > max_length) {
      r.error = "no end point found within 50 times the geometry's size";
      return r;
    }
    // Predictor along the tangent, Newton corrector onto the curve.
    const Vec3 y = x + L * t;
    Vec3 x1;
    bool good = project_to_edge(s1, s2, y, scale, &x1);
    Vec3 t1 = Vec3::Zero();
    double turn = 0, dev = 0;
    bool kink = false;  // rejected by the deviation alone
    if (good) {
      t1 = curve_tangent(s1, s2, x1);
      if (!sign_known && t1.dot(t) < 0) t1 = -t1;
      if (sign_known && r.sign < 0) t1 = -t1;
      turn = angle(t, t1);
      dev = (x1 - y).norm();
      // Step-length control: the deviation predicted from the curvature of
      // the last step is kappa L^2 / 2; a larger actual deviation, a large
      // turn of the tangent or too little progress mean the step was too
      // long to keep the curve.
      const double predicted = 0.5 * kappa * L * L;
      const bool ahead = t1.squaredNorm() > 0 && (x1 - x).dot(t) > 0.5 * L;
      good = ahead && turn <= opt.max_turn && dev <= 2 * predicted + 0.02 * L;
      kink = ahead && turn <= kKinkTurn;
    }
    // A kink of the curve (surfaces only C0 there: an extrusion whose frame
    // twists at different rates on the two sides of a path joint,
    // csg/sweep3d.h) turns and deviates by a fixed fraction of any step:
    // crossed by a tiny step (no other branch of the curve that near).
    if (!good && kink && L < 1e-7 * scale) good = true;
    if (!good) {
      ++r.rejected;
      L *= 0.5;
      if (L < min_step) {
        r.error = "step length control: the curve is lost (step below 1e-10 of the geometry's size)";
        return r;
      }
      continue;
    }
    if (!sign_known) {
      r.sign = curve_tangent(s1, s2, x1).dot(t1) > 0 ? 1 : -1;
      sign_known = true;
    }
    ++r.steps;
    travelled += (x1 - x).norm();
    x = x1;
    t = t1;
    r.curve.push_back(x);
    kappa = turn / L;
    // Next step: aim at half the allowed turn, at most doubling.
    const double aim = kappa > 0 ? 0.5 * opt.max_turn / kappa : 2 * L;
    L = std::min({aim, 2 * L, max_step});
  }
  r.error = "too many steps";
  return r;
}

double curve_length(const Surface& s1, const Surface& s2, const std::vector<Vec3>& poly, double scale,
                    std::vector<double>* piece_lengths) {
  double total = 0;
  if (piece_lengths) piece_lengths->clear();
  for (size_t i = 0; i + 1 < poly.size(); ++i) {
    const Vec3 &a = poly[i], &b = poly[i + 1];
    const double chord = (b - a).norm();
    double len = chord;
    Vec3 m;
    if (project_to_edge(s1, s2, 0.5 * (a + b), scale, &m)) {
      const double half = (m - a).norm() + (b - m).norm();
      // Chords underestimate the arc by c kappa^2 l^3: (4 half - chord) / 3.
      len = (4 * half - chord) / 3;
    }
    total += len;
    if (piece_lengths) piece_lengths->push_back(len);
  }
  return total;
}

}  // namespace mg::edges
