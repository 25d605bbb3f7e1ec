// Degenerated points (section 3.3): f1 = f2 = 0 with grad f1 || grad f2 (6),
// and their tangents from the quadratic form (7).
#include <cmath>

#include "csg/newton.h"
#include "csg/special_points.h"

namespace mg::csg {

namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

// G(x, mu) = (grad f2 - mu grad f1, f1): critical points of f2 on f1 = 0.
// The degenerated points are its roots with f2 = 0; the Jacobian is regular
// exactly when the form C of (7) is nonsingular.
void eval_g(const Surface& a, const Surface& b, const Vec4& y, Vec4* G, Mat4* J) {
  Vec3 x = y.head<3>();
  double mu = y[3];
  Vec3 g1 = a.gradient(x), g2 = b.gradient(x);
  G->head<3>() = g2 - mu * g1;
  (*G)[3] = a.value(x);
  J->topLeftCorner<3, 3>() = b.hessian(x) - mu * a.hessian(x);
  J->topRightCorner<3, 1>() = -g1;
  J->bottomLeftCorner<1, 3>() = g1.transpose();
  (*J)(3, 3) = 0;
}

class DegenerateSearch {
 public:
  DegenerateSearch(const Geometry& g, int tlo, const SpecialPointOptions& opt, BisectionStats* st)
      : g_(g), tlo_(tlo), opt_(opt), st_(st), scale_(g.point_object(tlo).bbox.diameter() + 1e-300) {}

  void run() {
    Box root = search_box(g_, tlo_);
    LocalModel m = localize(g_, g_.nodes, g_.point_object(tlo_).node, root);
    std::vector<std::array<int, 2>> pairs;
    std::vector<int> s = m.surfaces();
    for (size_t i = 0; i < s.size(); ++i)
      for (size_t j = i + 1; j < s.size(); ++j) pairs.push_back({s[i], s[j]});
    if (!pairs.empty()) descend(root, m, pairs, 1);
  }

  struct Found {
    std::array<int, 2> s;
    Vec3 p;
  };
  std::vector<Found> found;

 private:
  void descend(const Box& box, const LocalModel& m, const std::vector<std::array<int, 2>>& open,
               int level) {
    if (st_->truncated) return;
    if (static_cast<int>(st_->boxes_per_level.size()) < level) st_->boxes_per_level.resize(level, 0);
    // Too many boxes on a level: surfaces touching along a curve (C of (7)
    // singular everywhere on it); give up the search, reported as truncated.
    if (st_->boxes_per_level[level - 1] >= opt_.max_boxes_per_level) {
      st_->truncated = true;
      st_->unresolved += static_cast<long>(open.size());
      return;
    }
    ++st_->boxes_per_level[level - 1];
    std::vector<std::array<int, 2>> still;
    for (const auto& pr : open)
      if (!examine(pr, box, m)) still.push_back(pr);
    if (still.empty()) return;
    if (level >= opt_.max_level) {
      st_->unresolved += static_cast<long>(still.size());
      return;
    }
    for (int c = 0; c < 8; ++c) {
      Box child = box.child(c);
      LocalModel cm = localize(g_, m, child);
      if (cm.state != Tri::Maybe) continue;
      std::vector<int> s = cm.surfaces();
      std::vector<std::array<int, 2>> sub;
      for (const auto& pr : still)
        if (std::binary_search(s.begin(), s.end(), pr[0]) &&
            std::binary_search(s.begin(), s.end(), pr[1]))
          sub.push_back(pr);
      if (!sub.empty()) descend(child, cm, sub, level + 1);
    }
  }

  bool examine(const std::array<int, 2>& pr, const Box& box, const LocalModel& m) {
    const Surface& a = g_.surface(pr[0]);
    const Surface& b = g_.surface(pr[1]);
    Vec3 c = box.center();
    double R = box.radius();
    Vec3 g1 = a.gradient(c), g2 = b.gradient(c);
    double n1 = g1.norm(), n2 = g2.norm();
    double H1 = a.hessian_bound(box), H2 = b.hessian_bound(box);
    if (n1 > R * H1 && n2 > R * H2) {
      // The unit normals move by at most 2 H R / |g| in the box: if their
      // cross product stays away from 0 they are never colinear here.
      double sin_lb = g1.cross(g2).norm() / (n1 * n2) - 2 * R * H1 / n1 - 2 * R * H2 / n2;
      if (sin_lb > 0) return true;
    }
    if (!(n1 > 0)) return false;
    // Kantorovich on D = B((c, mu0), 2R) in (x, mu).
    double mu0 = g1.dot(g2) / (n1 * n1);
    Box D = Box::around(c, 2 * R);
    double h1 = a.hessian_bound(D);
    double t1 = a.third_bound(D), t2 = b.third_bound(D);
    double mumax = std::abs(mu0) + 2 * R;
    // |dJ| <= sqrt(|dA|^2 + |db|^2 + |dc|^2) blockwise, A = H2 - mu H1, b = -g1, c = g1^T.
    double lA = t2 + mumax * t1 + h1;
    double gamma = std::sqrt(lA * lA + 2 * h1 * h1);
    Vec4 y0;
    y0 << c, mu0;
    Vec4 G0;
    Mat4 J0;
    eval_g(a, b, y0, &G0, &J0);
    Kantorovich k = kantorovich<4>(G0, J0, gamma);
    if (!k.ok || !(k.t_star < 2 * R) || !(k.t_star2 > 2 * R)) return false;
    ++st_->newton_runs;
    SystemN<4> F = [&](const Vec4& y, Vec4* G, Mat4* J) { eval_g(a, b, y, G, J); };
    Vec4 root = Vec4::Zero();
    if (!newton<4>(F, y0, 1e-13 * scale_, 60, &root)) return true;
    Vec3 p = root.head<3>();
    if (!box.contains(p, 1e-10 * scale_)) return true;
    // A critical point of f2 on f1 = 0 is degenerated only if f2 = 0 too.
    if (!(std::abs(b.value(p)) <= 1e-9 * scale_)) return true;
    LocalModel lm = localize(g_, m, Box::around(p, 1e-8 * scale_));
    std::vector<int> s = lm.surfaces();
    if (!std::binary_search(s.begin(), s.end(), pr[0]) ||
        !std::binary_search(s.begin(), s.end(), pr[1]))
      return true;
    for (const Found& f : found) {
      if (f.s == pr && (f.p - p).norm() < 1e-9 * scale_) {
        ++st_->duplicates;
        return true;
      }
    }
    found.push_back({pr, p});
    return true;
  }

  const Geometry& g_;
  int tlo_;
  const SpecialPointOptions& opt_;
  BisectionStats* st_;
  double scale_;
};

}  // namespace

std::vector<Vec3> degenerate_tangent_lines(const Surface& s1, const Surface& s2, const Vec3& p) {
  Vec3 n = s1.gradient(p);
  double g1 = n.norm();
  n /= g1;
  Vec3 g2v = s2.gradient(p);
  double g2 = g2v.norm() * (g2v.dot(n) >= 0 ? 1 : -1);  // signed along n
  // Local frame (xi, eta, zeta = n).
  Vec3 xi = n.unitOrthogonal(), eta = n.cross(xi);
  Eigen::Matrix<double, 3, 2> P;
  P << xi, eta;
  // f_i(p + u) = g_i zeta + u^T H_i u / 2 = 0 gives zeta = -(xi eta) H_i (xi eta)^T / (2 g_i).
  Eigen::Matrix2d A = -(P.transpose() * s1.hessian(p) * P) / (2 * g1);
  Eigen::Matrix2d B = -(P.transpose() * s2.hessian(p) * P) / (2 * g2);
  Eigen::Matrix2d C = A - B;
  double scale = C.norm();
  std::vector<Vec3> out;
  if (scale == 0) return {xi, eta};  // the surfaces agree to second order
  double c11 = C(0, 0) / scale, c12 = C(0, 1) / scale, c22 = C(1, 1) / scale;
  double det = c11 * c22 - c12 * c12;
  const double eps = 1e-9;
  auto to3 = [&](double a, double b) { return Vec3((a * xi + b * eta).normalized()); };
  if (det > eps) return out;  // definite: an isolated touching point
  if (det >= -eps) {
    // Semidefinite: the null vector of C.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    Eigen::Vector2d v = es.eigenvectors().col(std::abs(es.eigenvalues()[0]) <= std::abs(es.eigenvalues()[1]) ? 0 : 1);
    out.push_back(to3(v[0], v[1]));
    return out;
  }
  // Indefinite: two real roots of c11 t^2 + 2 c12 t + c22 = 0 with t = xi / eta.
  if (std::abs(c11) > eps) {
    double disc = std::sqrt(c12 * c12 - c11 * c22);
    for (double sgn : {1.0, -1.0}) out.push_back(to3((-c12 + sgn * disc) / c11, 1));
  } else if (std::abs(c22) > eps) {
    // Exchange the roles of xi and eta: t = eta / xi.
    double disc = std::sqrt(c12 * c12 - c11 * c22);
    for (double sgn : {1.0, -1.0}) out.push_back(to3(1, (-c12 + sgn * disc) / c22));
  } else {
    out.push_back(xi);
    out.push_back(eta);
  }
  return out;
}

std::vector<SpecialPoint> find_degenerate_points(const Geometry& g, int tlo,
                                                 const SpecialPointOptions& opt,
                                                 BisectionStats* stats) {
  BisectionStats local;
  if (!stats) stats = &local;
  DegenerateSearch s(g, tlo, opt, stats);
  s.run();
  std::vector<SpecialPoint> out;
  for (const auto& f : s.found) {
    SpecialPoint sp;
    sp.kind = SpecialPoint::Kind::Degenerate;
    sp.p = f.p;
    sp.surfaces = {f.s[0], f.s[1], -1};
    sp.tlo = tlo;
    for (const Vec3& t : degenerate_tangent_lines(g.surface(f.s[0]), g.surface(f.s[1]), f.p)) {
      sp.tangents.push_back(t);
      sp.tangents.push_back(-t);
    }
    out.push_back(sp);
  }
  return out;
}

}  // namespace mg::csg
