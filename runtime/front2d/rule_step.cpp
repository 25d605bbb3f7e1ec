#include "front2d/rule_step.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "geom/intersect.h"
#include "geom/predicates.h"
#include "rules/interpreter.h"

namespace mg::front2d {
namespace {

using rules::Environment;
using rules::Match;
using rules::Rule;

// Convex hull of n points (xy pairs), counterclockwise, by Andrew's monotone
// chain with exact orientations; collinear points dropped. Returns the
// number of hull vertices written to out (2*n doubles of room).
int convex_hull(const double* xy, int n, double* out) {
  int idx[rules::kMaxZoneCorners];
  for (int i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx, idx + n, [xy](int i, int j) {
    return xy[2 * i] < xy[2 * j] || (xy[2 * i] == xy[2 * j] && xy[2 * i + 1] < xy[2 * j + 1]);
  });
  int h[2 * rules::kMaxZoneCorners + 1];
  int k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const int start = k;
    for (int t = 0; t < n; ++t) {
      const int i = pass == 0 ? idx[t] : idx[n - 1 - t];
      while (k >= start + 2 && pred::orient2d(&xy[2 * h[k - 2]], &xy[2 * h[k - 1]], &xy[2 * i]) <= 0)
        --k;
      h[k++] = i;
    }
    --k;  // the last point starts the other chain
  }
  for (int i = 0; i < k; ++i) {
    out[2 * i] = xy[2 * h[i]];
    out[2 * i + 1] = xy[2 * h[i] + 1];
  }
  return k;
}

struct Box {
  double lo[2], hi[2];
  bool outside(const double* p) const {
    return p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1];
  }
  bool misses(const double* p, const double* q) const {
    return std::max(p[0], q[0]) < lo[0] || std::min(p[0], q[0]) > hi[0] ||
           std::max(p[1], q[1]) < lo[1] || std::min(p[1], q[1]) > hi[1];
  }
};

class BestSink final : public rules::MatchSink {
 public:
  BestSink(const rules::RuleSet& set, const Environment& env, const StepOptions& opt,
           Validator& v, Candidate& best, StepStats& stats)
      : set_(set), env_(env), opt_(opt), v_(v), best_(best), stats_(stats) {
    mid_[0] = 0.5 * env.x(1)[0];
    mid_[1] = 0.5 * env.x(1)[1];
  }
  bool found = false;

  bool on_match(const Match& m) override {
    ++stats_.matches;
    const Rule& rule = set_.rules[m.rule];
    Candidate c;
    c.rule = m.rule;
    c.match = m;
    double zone[rules::kMaxZoneCorners * 2];
    if (opt_.interpret)
      rules::interpret_place(rule, m.dev, c.new_points, zone);
    else
      set_.placers[m.rule](m.dev, c.new_points, zone);
    // Within reach of the gathered environment?
    const double r2 = opt_.reach * opt_.reach;
    auto far = [&](const double* p) {
      const double dx = p[0] - mid_[0], dy = p[1] - mid_[1];
      return !(dx * dx + dy * dy < r2);
    };
    for (int i = 0; i < rule.nnew; ++i)
      if (far(&c.new_points[2 * i])) return false;
    for (int i = 0; i < rule.ncorners(); ++i)
      if (far(&zone[2 * i])) return false;
    // Score from the shapes of the triangles it makes (section 5.1: "the one
    // with the best produced elements will be chosen").
    double bad = 0;
    for (int e = 0; e < rule.nelems; ++e) {
      const double* p[3];
      for (int k = 0; k < 3; ++k) {
        const int v = rule.elems[3 * e + k];
        p[k] = v < rule.npoints ? env_.x(m.env_point[v]) : &c.new_points[2 * (v - rule.npoints)];
      }
      const double q = triangle_shape(p[0], p[1], p[2]);
      if (!(q > 0)) return false;  // the validator decides exactly; this is a shortcut
      if (q < opt_.min_shape) return false;
      bad += 1.0 / q - 1.0;
    }
    c.score = rule.penalty + opt_.quality_weight * bad;
    if (opt_.lazy_tests) {
      if (!std::isnan(c.score)) {  // never NaN (q > 0 above); a NaN would break the sort
        Pending& pd = pending_.emplace_back();
        pd.c = c;
        std::copy(zone, zone + 2 * rule.ncorners(), pd.zone);
      }
      return false;
    }
    if (found && !(c.score < best_.score)) return false;  // cannot win: skip the tests
    if (!passes(rule, c, zone)) return false;
    best_ = c;
    found = true;
    return false;  // keep enumerating: the best, not the first
  }

  // lazy_tests: the collected matches by increasing score (stable: ties in
  // plan order), the first that passes both exact tests.
  void finish_lazy() {
    order_.resize(pending_.size());
    for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int a, int b) { return pending_[size_t(a)].c.score < pending_[size_t(b)].c.score; });
    for (int i : order_) {
      const Pending& pd = pending_[size_t(i)];
      if (!passes(set_.rules[pd.c.rule], pd.c, pd.zone)) continue;
      best_ = pd.c;
      found = true;
      break;
    }
  }

 private:
  const rules::RuleSet& set_;
  const Environment& env_;
  const StepOptions& opt_;
  Validator& v_;
  Candidate& best_;
  StepStats& stats_;
  double mid_[2];

  bool passes(const Rule& rule, const Candidate& c, const double* zone) {
    if (!free_zone_clear(rule, c.match, zone, env_)) {
      ++stats_.zone_rejects;
      return false;
    }
    if (!v_.accept(rule, c)) {
      ++stats_.real_rejects;
      return false;
    }
    return true;
  }

  struct Pending {
    Candidate c;
    double zone[rules::kMaxZoneCorners * 2];
  };
  // Reused from step to step (one front per thread).
  static thread_local std::vector<Pending> pending_;
  static thread_local std::vector<int> order_;

 public:
  void clear_pending() { pending_.clear(); }
};

thread_local std::vector<BestSink::Pending> BestSink::pending_;
thread_local std::vector<int> BestSink::order_;

}  // namespace

double triangle_shape(const double* a, const double* b, const double* c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1];
  const double vx = c[0] - a[0], vy = c[1] - a[1];
  const double wx = c[0] - b[0], wy = c[1] - b[1];
  const double area2 = ux * vy - uy * vx;
  const double l2 = ux * ux + uy * uy + vx * vx + vy * vy + wx * wx + wy * wy;
  return 2.0 * std::sqrt(3.0) * area2 / l2;
}

bool free_zone_clear(const Rule& rule, const Match& m, const double* zone, const Environment& env) {
  const int np = env.npoints();
  // The match's own points and front lines are exempt.
  auto own_point = [&](int q) {
    for (int p = 0; p < rule.npoints; ++p)
      if (m.env_point[p] == q) return true;
    return false;
  };
  auto own_face = [&](const int* f) {
    for (int i = 0; i < rule.nfront; ++i)
      if (m.env_point[rule.front[2 * i]] == f[0] && m.env_point[rule.front[2 * i + 1]] == f[1])
        return true;
    return false;
  };
  for (int part = 0; part < rule.nzones; ++part) {
    const int first = rule.zone_first[part], n = rule.zone_first[part + 1] - first;
    double hull[2 * rules::kMaxZoneCorners];
    // The corrected corners need not stay convex; their hull contains them,
    // so testing the hull is conservative.
    const int nh = convex_hull(zone + 2 * first, n, hull);
    if (nh < 3) return false;  // no interior left: the deviations are too wild
    Box box{{hull[0], hull[1]}, {hull[0], hull[1]}};
    for (int i = 1; i < nh; ++i)
      for (int k = 0; k < 2; ++k) {
        box.lo[k] = std::min(box.lo[k], hull[2 * i + k]);
        box.hi[k] = std::max(box.hi[k], hull[2 * i + k]);
      }
    const std::span<const double> poly(hull, 2 * nh);
    for (int q = 0; q < np; ++q) {
      const double* x = env.x(q);
      if (box.outside(x) || own_point(q)) continue;  // outside the box: outside, exactly
      if (geom::point_in_convex_polygon(x, poly) != geom::Location::Outside) return false;
    }
    for (int f = 0; f < env.nfaces(); ++f) {
      const int* fp = env.face(f);
      const double *p = env.x(fp[0]), *q = env.x(fp[1]);
      if (box.misses(p, q) || own_face(fp)) continue;
      if (geom::segment_meets_convex_polygon(p, q, poly)) return false;
    }
  }
  return true;
}

bool best_rule(const rules::RuleSet& set, const Environment& env, int cls, const StepOptions& opt,
               Validator& validator, Candidate& best, StepStats& stats) {
  BestSink sink(set, env, opt, validator, best, stats);
  if (opt.lazy_tests) sink.clear_pending();
  for (int r = 0; r < set.nrules; ++r) {
    if (cls < set.rules[r].min_class) continue;
    if (opt.interpret)
      rules::interpret_match(set, r, env, cls, sink);
    else
      set.matchers[r](env, cls, sink);
  }
  if (opt.lazy_tests) sink.finish_lazy();
  return sink.found;
}

}  // namespace mg::front2d
