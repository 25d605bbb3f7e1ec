#include "rules/interpreter.h"

#include <cassert>

namespace mg::rules {
namespace {

class Walker {
 public:
  Walker(const Rule& rule, int index, const Environment& env, int quality_class, MatchSink& sink)
      : rule_(rule), env_(env), sink_(sink), dim_(rule.dim) {
    const double s = tolerance_scale(rule, quality_class);
    s2_ = s * s;
    m_.rule = index;
    m_.npoints = rule.npoints;
    for (int p = 0; p < kMaxPoints; ++p) bound_[p] = false;
  }

  bool run() {
    if (env_.dim() != dim_ || env_.npoints() < dim_ || env_.nfaces() < 1) return false;
    for (int p = 0; p < dim_; ++p)
      if (!bind(p, p)) return false;
    return step(0);
  }

 private:
  bool used(int q) const {
    for (int p = 0; p < rule_.npoints; ++p)
      if (bound_[p] && m_.env_point[p] == q) return true;
    return false;
  }

  // Binds rule point p to environment point q if q lies in p's tolerance
  // ellipse; leaves the state unchanged otherwise.
  bool bind(int p, int q) {
    const double* x = env_.x(q);
    const double* ref = rule_.ref + p * dim_;
    double* d = m_.dev + p * dim_;
    for (int i = 0; i < dim_; ++i) d[i] = x[i] - ref[i];
    if (rule_.has_tol[p]) {
      const double* t = rule_.tol + p * dim_ * dim_;
      double quad = 0.0;
      for (int i = 0; i < dim_; ++i)
        for (int j = 0; j < dim_; ++j) quad += (t[i * dim_ + j] * d[i]) * d[j];
      if (!(quad <= s2_)) return false;
    }
    m_.env_point[p] = q;
    bound_[p] = true;
    return true;
  }

  bool face_exists(const std::uint8_t* rf) const {
    const int a = m_.env_point[rf[0]];
    for (const int* it = env_.incident_begin(a); it != env_.incident_end(a); ++it) {
      const int* ef = env_.face(*it);
      // Lines (2D) are directed: no rotation. Triangles (3D) match up to a
      // cyclic rotation, which keeps their orientation.
      for (int j = 0; j < (dim_ == 2 ? 1 : dim_); ++j) {
        if (ef[j] != a) continue;
        bool same = true;
        for (int k = 1; k < dim_; ++k) same &= ef[(j + k) % dim_] == m_.env_point[rf[k]];
        if (same) return true;
      }
    }
    return false;
  }

  bool step(int s) {
    if (s == rule_.nsteps) return sink_.on_match(m_);
    const PlanStep& st = rule_.plan[s];
    switch (st.kind) {
      case StepKind::Check:
        return face_exists(rule_.front + st.face * dim_) && step(s + 1);
      case StepKind::Point:
        for (int q = 0; q < env_.npoints(); ++q) {
          if (used(q) || !bind(st.point, q)) continue;
          if (step(s + 1)) return true;
          bound_[st.point] = false;
        }
        return false;
      case StepKind::Face: {
        const std::uint8_t* rf = rule_.front + st.face * dim_;
        const int a = m_.env_point[rf[st.anchor]];
        for (const int* it = env_.incident_begin(a); it != env_.incident_end(a); ++it) {
          const int* ef = env_.face(*it);
          int j = 0;
          while (ef[j] != a) ++j;
          if (dim_ == 2 && j != st.anchor) continue;  // directed lines
          int fresh[kMaxDim];
          int nfresh = 0;
          bool ok = true;
          for (int k = 1; k < dim_ && ok; ++k) {
            const int rp = rf[(st.anchor + k) % dim_];
            const int q = ef[(j + k) % dim_];
            if (bound_[rp]) {
              ok = m_.env_point[rp] == q;
            } else if (!used(q) && bind(rp, q)) {
              fresh[nfresh++] = rp;
            } else {
              ok = false;
            }
          }
          if (ok && step(s + 1)) return true;
          for (int k = 0; k < nfresh; ++k) bound_[fresh[k]] = false;
        }
        return false;
      }
    }
    return false;
  }

  const Rule& rule_;
  const Environment& env_;
  MatchSink& sink_;
  int dim_;
  double s2_;
  Match m_;
  bool bound_[kMaxPoints];
};

void apply_linear(int rows, int cols, const double* ref, const double* disp, const double* dev,
                  double* out) {
  for (int r = 0; r < rows; ++r) {
    double v = ref[r];
    for (int c = 0; c < cols; ++c) v += disp[r * cols + c] * dev[c];
    out[r] = v;
  }
}

}  // namespace

bool interpret_match(const RuleSet& set, int r, const Environment& env, int quality_class,
                     MatchSink& sink) {
  assert(r >= 0 && r < set.nrules && quality_class >= 1);
  const Rule& rule = set.rules[r];
  if (quality_class < rule.min_class) return false;
  Walker w(rule, r, env, quality_class, sink);
  return w.run();
}

void interpret_place(const Rule& rule, const double* dev, double* new_points, double* zone) {
  const int cols = rule.npoints * rule.dim;
  apply_linear(rule.nnew * rule.dim, cols, rule.new_ref, rule.new_disp, dev, new_points);
  apply_linear(rule.ncorners() * rule.dim, cols, rule.zone_ref, rule.zone_disp, dev, zone);
}

}  // namespace mg::rules
