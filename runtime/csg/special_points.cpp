#include "csg/special_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "csg/newton.h"

namespace mg::csg {

namespace {

// One nonlinear system searched for in the bisection: crosspoint system (1)
// of surfaces s[0..2] (dir = -1), or extremal-point system (3) of surfaces
// s[0], s[1] in direction dir.
struct System3 {
  std::array<int, 3> s{-1, -1, -1};
  int dir = -1;
  bool cross() const { return dir < 0; }
};

struct Eval {
  Vec3 F;
  Mat3 J;  // rows: gradients of the three equations
};

Eval evaluate(const Geometry& g, const System3& sys, const Vec3& x) {
  Eval e;
  if (sys.cross()) {
    for (int i = 0; i < 3; ++i) {
      const Surface& s = g.surface(sys.s[i]);
      e.F[i] = s.value(x);
      e.J.row(i) = s.gradient(x).transpose();
    }
    return e;
  }
  const Surface& a = g.surface(sys.s[0]);
  const Surface& b = g.surface(sys.s[1]);
  Vec3 g1 = a.gradient(x), g2 = b.gradient(x), ed = extremal_direction(sys.dir);
  e.F = Vec3(a.value(x), b.value(x), ed.dot(g1.cross(g2)));
  // grad f3 = H1 (g2 x e) + H2 (e x g1), from f3 = e . (g1 x g2).
  Vec3 g3 = a.hessian(x) * g2.cross(ed) + b.hessian(x) * ed.cross(g1);
  e.J.row(0) = g1.transpose();
  e.J.row(1) = g2.transpose();
  e.J.row(2) = g3.transpose();
  return e;
}

// Lipschitz constants of the three rows of J on the box D.
Vec3 row_lipschitz(const Geometry& g, const System3& sys, const Box& D) {
  if (sys.cross()) {
    return Vec3(g.surface(sys.s[0]).hessian_bound(D), g.surface(sys.s[1]).hessian_bound(D),
                g.surface(sys.s[2]).hessian_bound(D));
  }
  const Surface& a = g.surface(sys.s[0]);
  const Surface& b = g.surface(sys.s[1]);
  double H1 = a.hessian_bound(D), H2 = b.hessian_bound(D);
  double T1 = a.third_bound(D), T2 = b.third_bound(D);
  Vec3 c = D.center();
  double r = D.radius();
  double G1 = a.gradient(c).norm() + r * H1, G2 = b.gradient(c).norm() + r * H2;
  return Vec3(H1, H2, T1 * G2 + T2 * G1 + 2 * H1 * H2);
}

// Upper bound over the box of |det| of J with normalized rows; small values
// mean an ill-conditioned (singular) root, which section 3.1.2 leaves out.
double det_upper_bound(const Mat3& J, const Vec3& L, double R) {
  Mat3 N;
  double grow = 1;
  for (int i = 0; i < 3; ++i) {
    double n = J.row(i).norm();
    if (n == 0 && L[i] == 0) return 0;  // the row vanishes on the whole box
    if (n <= L[i] * R) return std::numeric_limits<double>::infinity();
    N.row(i) = J.row(i) / n;
    // |u/|u| - v/|v|| <= 2 |u - v| / |v|; multilinearity and Hadamard.
    grow *= 1 + 2 * L[i] * R / n;
  }
  return std::abs(N.determinant()) + grow - 1;
}

struct Found {
  System3 sys;
  Vec3 p;
};

class Bisection {
 public:
  Bisection(const Geometry& g, int tlo, const SpecialPointOptions& opt, BisectionStats* st,
            bool cross)
      : g_(g), tlo_(tlo), opt_(opt), st_(st), cross_(cross) {
    scale_ = g.point_object(tlo).bbox.diameter() + 1e-300;
  }

  void run() {
    Box root = search_box(g_, tlo_);
    root_ = root;
    LocalModel m = localize(g_, g_.nodes, g_.point_object(tlo_).node, root);
    std::vector<System3> open = systems(m.surfaces());
    descend(root, m, open, 1);
    if (cross_) return;
    // Pairs whose edge may have a closed piece extremal along stretches in
    // every axis, once more in the direction no such stretch is normal to
    // (find_extremal_points).
    std::vector<System3> generic;
    for (const auto& [pr, axes] : stretch_)
      if (axes == 7) generic.push_back({{pr[0], pr[1], -1}, 3});
    if (!generic.empty()) descend(root, m, generic, 1);
  }

  std::vector<Found> found;

 private:
  // All systems whose surfaces are in the (sorted) list.
  std::vector<System3> systems(const std::vector<int>& s) const {
    std::vector<System3> out;
    int n = static_cast<int>(s.size());
    if (cross_) {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          for (int k = j + 1; k < n; ++k) out.push_back({{s[i], s[j], s[k]}, -1});
    } else {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          for (int d = 0; d < 3; ++d) out.push_back({{s[i], s[j], -1}, d});
    }
    return out;
  }

  static bool has(const std::vector<int>& s, int x) {
    return std::binary_search(s.begin(), s.end(), x);
  }

  // Counts the box; false once the level is over its limit.
  bool count(int level) {
    if (st_->truncated) return false;  // the search was given up (see below)
    if (static_cast<int>(st_->boxes_per_level.size()) < level) st_->boxes_per_level.resize(level, 0);
    if (st_->boxes_per_level[level - 1] >= opt_.max_boxes_per_level) {
      // Exponential growth: a singular (not isolated) solution set.
      // Give up the whole search rather than bisecting it to max_level.
      st_->truncated = true;
      return false;
    }
    ++st_->boxes_per_level[level - 1];
    return true;
  }

  void descend(const Box& box, const LocalModel& m, const std::vector<System3>& open, int level) {
    if (!count(level)) {
      st_->unresolved += static_cast<long>(open.size());
      return;
    }
    std::vector<System3> still;
    for (const System3& sys : open)
      if (!examine(sys, box, m)) still.push_back(sys);
    if (still.empty()) return;
    if (level >= opt_.max_level) {
      st_->unresolved += static_cast<long>(still.size());
      return;
    }
    size_t need = cross_ ? 3 : 2;
    for (int c = 0; c < 8; ++c) {
      Box child = box.child(c);
      LocalModel cm = localize(g_, m, child);
      if (cm.state != Tri::Maybe) continue;
      std::vector<int> s = cm.surfaces();
      if (s.size() < need) continue;
      std::vector<System3> sub;
      for (const System3& sys : still) {
        if (!has(s, sys.s[0]) || !has(s, sys.s[1])) continue;
        if (cross_ && !has(s, sys.s[2])) continue;
        sub.push_back(sys);
      }
      if (!sub.empty()) descend(child, cm, sub, level + 1);
    }
  }

  // Returns true if the system is settled in this box: it has no root here,
  // or is rejected, or its only root near the box has been computed.
  bool examine(const System3& sys, const Box& box, const LocalModel& m) {
    Vec3 c = box.center();
    double R = box.radius();
    Eval e = evaluate(g_, sys, c);
    if (!cross_) {
      const Surface& a = g_.surface(sys.s[0]);
      const Surface& b = g_.surface(sys.s[1]);
      double H1 = a.hessian_bound(box), H2 = b.hessian_bound(box);
      double G1 = e.J.row(0).norm() + R * H1, G2 = e.J.row(1).norm() + R * H2;
      // Criterion (5): by the mean value theorem f3 cannot vanish in the box.
      if (std::abs(e.F[2]) > R * (H1 * G2 + H2 * G1)) return true;
      // The same to second order: grad f3 at the centre (exact, J's third
      // row) and the Lipschitz bound of grad f3 over the box. Tighter where
      // the Hessian bounds are loose against the Hessians (a twisting
      // sweep's surfaces) and f3 small along a stretch of the edge: next to
      // a sweep's joint a straight edge, extremal in every direction
      // normal to it, begins to curve, and f3 grows from 0 slowly along
      // the curving part (the stadium with d = (0, 0.3, 1)).
      {
        const double T1 = a.third_bound(box), T2 = b.third_bound(box);
        const double L3 = T1 * G2 + T2 * G1 + 2 * H1 * H2;
        if (std::abs(e.F[2]) > R * e.J.row(2).norm() + 0.5 * L3 * R * R) return true;
      }
      // Curvature check of 3.2.1 where the box is small against the
      // curvature radii and the surfaces are transversal, so that the
      // curve through the centre represents the edge in the box.
      double n1 = e.J.row(0).norm(), n2 = e.J.row(1).norm();
      Vec3 cr = Vec3(e.J.row(0)).cross(Vec3(e.J.row(1)));
      // Nearly tangent surfaces on the whole box: near a degenerated point
      // (section 3.3) both surfaces stay in the local model on a patch of
      // width ~sqrt(d), so the boxes would double per level. System (3) is
      // ill-posed there; the degenerated points are found by (6) instead.
      if (n1 > R * H1 && n2 > R * H2) {
        double sin_ub = cr.norm() / (n1 * n2) + 2 * R * H1 / n1 + 2 * R * H2 / n2;
        if (sin_ub < opt_.tangent_eps) {
          ++st_->rejected_ill_conditioned;
          return true;
        }
      }
      if (n1 > 0 && n2 > 0 && R * (H1 / n1 + H2 / n2) < 0.25 && cr.norm() > 1e-3 * n1 * n2) {
        Vec3 k = curve_curvature(a, b, c);
        if (std::abs(k.dot(extremal_direction(sys.dir))) < opt_.curvature_k) {
          // The curve through the centre straight and normal to the axis
          // (f3 / (n1 n2) is the sine of its tangent with the plane normal
          // to it), or in a plane normal to it: extremal along a stretch,
          // never at an isolated root. A closed piece of the edge has no
          // isolated extremal point only if that holds for all three axes.
          if (sys.dir < 3 &&
              ((k.norm() < opt_.curvature_k && std::abs(e.F[2]) < opt_.stretch_eps * n1 * n2) ||
               plane_normal_to(sys.s[0], sys.dir, c) || plane_normal_to(sys.s[1], sys.dir, c)))
            stretch_[{sys.s[0], sys.s[1]}] |= 1 << sys.dir;
          return true;
        }
      }
    }
    Vec3 L = row_lipschitz(g_, sys, box);
    if (det_upper_bound(e.J, L, R) < opt_.cond_eps) {
      ++st_->rejected_ill_conditioned;
      if (cross_) touching_root(sys, box, m);
      return true;
    }
    // Theorem 1 on D = B(c, 2R); the box lies in B(c, R).
    Box D = Box::around(c, 2 * R);
    Vec3 LD = row_lipschitz(g_, sys, D);
    Kantorovich k = kantorovich(e.F, e.J, LD.norm());
    if (!k.ok || !(k.t_star < 2 * R) || !(k.t_star2 > R)) return false;
    ++st_->newton_runs;
    Vec3 root = Vec3::Zero();
    System F = [&](const Vec3& x, Vec3* f, Mat3* J) {
      Eval ev = evaluate(g_, sys, x);
      *f = ev.F;
      *J = ev.J;
    };
    if (!newton(F, c, 1e-13 * scale_, 60, &root)) return true;  // cannot happen by Theorem 1
    if (!box.contains(root, 1e-10 * scale_)) return true;       // the unique root is elsewhere
    if (!on_boundary(sys, root, m)) return true;
    for (const Found& f : found) {
      if (f.sys.s == sys.s && f.sys.dir == sys.dir && (f.p - root).norm() < 1e-9 * scale_) {
        ++st_->duplicates;
        return true;
      }
    }
    found.push_back({sys, root});
    return true;
  }

  // A crosspoint where the three normals are dependent, so system (1) is
  // singular and left out above: the curve of two surfaces touches the
  // third (two circles on a shared plane tangent at a point, the curve of
  // the other two surfaces tangent to the plane there). It is a critical
  // point of f_k on the curve f_i = f_j = 0 with f_k = 0: Newton on the
  // Lagrange system grad f_k = l grad f_i + m grad f_j, f_i = f_j = 0 in
  // (x, l, m), regular where the contact is of second order, from the
  // centre of each box rejected near it, for each choice of k. Such a point
  // must split the edges through it (their faces meet there), so it is kept
  // as a crosspoint (unconditional); the root is accepted only in the box,
  // on f_k = 0 to rounding and with the surfaces on the solid's boundary.
  void touching_root(const System3& sys, const Box& box, const LocalModel& m) {
    using V5 = Eigen::Matrix<double, 5, 1>;
    using M5 = Eigen::Matrix<double, 5, 5>;
    const Vec3 c = box.center();
    for (const Found& f : found)
      if (f.sys.s == sys.s && box.contains(f.p, 1e-10 * scale_)) return;
    for (int k = 0; k < 3; ++k) {
      const Surface& a = g_.surface(sys.s[(k + 1) % 3]);
      const Surface& b = g_.surface(sys.s[(k + 2) % 3]);
      const Surface& t = g_.surface(sys.s[k]);
      SystemN<5> F = [&](const V5& y, V5* f, M5* J) {
        const Vec3 x = y.head<3>();
        const Vec3 ga = a.gradient(x), gb = b.gradient(x), gt = t.gradient(x);
        f->head<3>() = gt - y[3] * ga - y[4] * gb;
        (*f)[3] = a.value(x);
        (*f)[4] = b.value(x);
        J->setZero();
        J->topLeftCorner<3, 3>() = t.hessian(x) - y[3] * a.hessian(x) - y[4] * b.hessian(x);
        J->block<3, 1>(0, 3) = -ga;
        J->block<3, 1>(0, 4) = -gb;
        J->block<1, 3>(3, 0) = ga.transpose();
        J->block<1, 3>(4, 0) = gb.transpose();
      };
      Eigen::Matrix<double, 3, 2> G;
      G.col(0) = a.gradient(c);
      G.col(1) = b.gradient(c);
      const Eigen::Vector2d lm = G.colPivHouseholderQr().solve(t.gradient(c));
      V5 y0, y;
      y0 << c, lm;
      if (!y0.allFinite() || !newton(F, y0, 1e-13 * scale_, 40, &y)) continue;
      const Vec3 p = y.head<3>();
      const Vec3 ga = a.gradient(p), gb = b.gradient(p), gt = t.gradient(p);
      if (!box.contains(p, 1e-10 * scale_)) continue;
      if (!(std::abs(t.value(p)) <= 1e-10 * scale_ * gt.norm())) continue;
      // Two colinear normals are a degenerated point (section 3.3), not this.
      if (!(ga.cross(gb).norm() > 1e-6 * ga.norm() * gb.norm()) ||
          !(ga.cross(gt).norm() > 1e-6 * ga.norm() * gt.norm()) ||
          !(gb.cross(gt).norm() > 1e-6 * gb.norm() * gt.norm()))
        continue;
      if (!on_boundary(sys, p, m)) continue;
      bool dup = false;
      for (const Found& f : found) dup = dup || (f.sys.s == sys.s && (f.p - p).norm() < 1e-9 * scale_);
      if (!dup) found.push_back({sys, p}), ++st_->touching;
      return;
    }
  }

  // Is surface s a plane (flat on the whole search box) normal to axis d?
  // Each curve in it is extremal in d along all its length.
  bool plane_normal_to(int s, int d, const Vec3& x) {
    if (flat_.empty()) flat_.assign(static_cast<size_t>(g_.num_surfaces()), -1);
    signed char& f = flat_[static_cast<size_t>(s)];
    const Surface& S = g_.surface(s);
    if (f < 0) f = S.hessian_bound(root_) == 0;
    if (!f) return false;
    const Vec3 n = S.gradient(x);
    return n.cross(Vec3::Unit(d)).norm() <= 1e-9 * n.norm();
  }

  // The root is a special point of the solid only if its surfaces all
  // survive the localization to a tiny box around it, i.e. they bound the
  // solid there; extremal points must also satisfy (4).
  bool on_boundary(const System3& sys, const Vec3& p, const LocalModel& m) const {
    LocalModel lm = localize(g_, m, Box::around(p, 1e-8 * scale_));
    if (lm.state != Tri::Maybe) return false;
    std::vector<int> s = lm.surfaces();
    int n = cross_ ? 3 : 2;
    for (int i = 0; i < n; ++i)
      if (!has(s, sys.s[i])) return false;
    if (!cross_) {
      Vec3 k = curve_curvature(g_.surface(sys.s[0]), g_.surface(sys.s[1]), p);
      if (!(std::abs(k.dot(extremal_direction(sys.dir))) > opt_.curvature_k)) return false;
    }
    return true;
  }

  const Geometry& g_;
  int tlo_;
  const SpecialPointOptions& opt_;
  BisectionStats* st_;
  bool cross_;
  double scale_;
  // Per pair, the axes (bits) in which some piece of its edge is extremal
  // along a stretch: straight and normal to the axis, or in a plane
  // normal to it.
  std::map<std::array<int, 2>, int> stretch_;
  Box root_;
  std::vector<signed char> flat_;  // per surface: -1 not known yet, else flat on root_
};

std::vector<SpecialPoint> run(const Geometry& g, int tlo, const SpecialPointOptions& opt,
                              BisectionStats* stats, bool cross) {
  BisectionStats local;
  if (!stats) stats = &local;
  Bisection b(g, tlo, opt, stats, cross);
  b.run();
  std::vector<SpecialPoint> out;
  for (const Found& f : b.found) {
    SpecialPoint sp;
    sp.kind = cross ? SpecialPoint::Kind::Cross : SpecialPoint::Kind::Extremal;
    sp.p = f.p;
    sp.surfaces = f.sys.s;
    sp.direction = f.sys.dir;
    sp.tlo = tlo;
    out.push_back(sp);
  }
  return out;
}

}  // namespace

Vec3 extremal_direction(int d) {
  if (d < 3) return Vec3::Unit(d);
  return Vec3(1, std::sqrt(2.0), std::sqrt(3.0)) / std::sqrt(6.0);
}

Box search_box(const Geometry& g, int tlo) {
  const Box& b = g.point_object(tlo).bbox;
  // Enlarged so that no surface lies on the faces of the root box.
  double e = 1e-3 * b.diameter() + 1e-9;
  return {b.lo - Vec3::Constant(e), b.hi + Vec3::Constant(e)};
}

Vec3 curve_curvature(const Surface& s1, const Surface& s2, const Vec3& x) {
  Vec3 g1 = s1.gradient(x), g2 = s2.gradient(x);
  Vec3 t = g1.cross(g2);
  double n = t.norm();
  if (n == 0) return Vec3::Zero();
  t /= n;
  // Differentiating f_i(x(s)) = const twice: g_i . x'' + t^T H_i t = 0, and x'' _|_ t.
  Mat3 A;
  A.row(0) = g1.transpose();
  A.row(1) = g2.transpose();
  A.row(2) = t.transpose();
  Vec3 rhs(-t.dot(s1.hessian(x) * t), -t.dot(s2.hessian(x) * t), 0);
  return A.partialPivLu().solve(rhs);
}

std::vector<SpecialPoint> find_crosspoints(const Geometry& g, int tlo,
                                           const SpecialPointOptions& opt, BisectionStats* stats) {
  return run(g, tlo, opt, stats, true);
}

std::vector<SpecialPoint> find_extremal_points(const Geometry& g, int tlo,
                                               const SpecialPointOptions& opt,
                                               BisectionStats* stats) {
  return run(g, tlo, opt, stats, false);
}

std::vector<SpecialPoint> find_apex_points(const Geometry& g, int tlo) {
  const TopLevelObject& t = g.point_object(tlo);
  const double scale = t.bbox.diameter() + 1e-300;
  std::vector<SpecialPoint> out;
  for (int s = 0; s < g.num_surfaces(); ++s)
    for (const Surface::Apex& a : g.surface(s).apexes()) {
      if (!search_box(g, tlo).contains(a.p, 0)) continue;
      LocalModel lm = localize(g, g.nodes, t.node, Box::around(a.p, 1e-8 * scale));
      if (lm.state != Tri::Maybe) continue;
      const std::vector<int> on = lm.surfaces();
      if (!std::binary_search(on.begin(), on.end(), s)) continue;
      SpecialPoint sp;
      sp.kind = SpecialPoint::Kind::Apex;
      sp.p = a.p;
      sp.surfaces = {s, -1, -1};
      sp.tlo = tlo;
      out.push_back(sp);
    }
  return out;
}

void add_touching_crosspoints(const Geometry& g, int tlo, std::vector<SpecialPoint>& points) {
  const TopLevelObject& t = g.point_object(tlo);
  const double scale = t.bbox.diameter() + 1e-300;
  const size_t n = points.size();
  std::vector<SpecialPoint> extra;
  for (size_t k = 0; k < n; ++k) {
    const Vec3 p = points[k].p;
    LocalModel lm = localize(g, g.nodes, t.node, Box::around(p, 1e-8 * scale));
    const std::vector<int> s = lm.surfaces();
    if (s.size() < 3) continue;
    std::vector<int> on;  // surfaces through p
    for (int i : s)
      if (std::abs(g.surface(i).value(p)) <= 1e-9 * scale) on.push_back(i);
    for (size_t i = 0; i < on.size(); ++i)
      for (size_t j = i + 1; j < on.size(); ++j) {
        const Vec3 ga = g.surface(on[i]).gradient(p), gb = g.surface(on[j]).gradient(p);
        if (!(ga.cross(gb).norm() > 1e-6 * ga.norm() * gb.norm())) continue;  // colinear: no curve
        bool known = false;
        for (const auto* list : {&points, &extra})
          for (const SpecialPoint& q : *list) {
            const bool pair = (q.surfaces[0] == on[i] || q.surfaces[1] == on[i] || q.surfaces[2] == on[i]) &&
                              (q.surfaces[0] == on[j] || q.surfaces[1] == on[j] || q.surfaces[2] == on[j]);
            known = known || (pair && (q.p - p).norm() < 1e-9 * scale);
          }
        if (known) continue;
        std::vector<Vec3> dirs = edge_directions(g, tlo, on[i], on[j], p);
        if (dirs.empty()) continue;
        SpecialPoint sp;
        sp.kind = SpecialPoint::Kind::Degenerate;  // unconditional, two surfaces
        sp.p = p;
        sp.surfaces = {on[i], on[j], -1};
        sp.tlo = tlo;
        sp.tangents = std::move(dirs);
        extra.push_back(sp);
      }
  }
  for (SpecialPoint& sp : extra) points.push_back(std::move(sp));
}

}  // namespace mg::csg
