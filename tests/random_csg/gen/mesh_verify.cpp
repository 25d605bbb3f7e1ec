#include "mesh_verify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace mg::random_csg {

using csg::Box;
using csg::Tri;
using csg::Vec3;

namespace {

Vec3 v3(const mg::Vec3& p) { return Vec3(p[0], p[1], p[2]); }

// Largest principal curvature of surface s at x: the tangential part of the
// Hessian over |grad f|.
double curvature(const csg::Surface& s, const Vec3& x) {
  const Vec3 gr = s.gradient(x);
  const double gn = gr.norm();
  if (!(gn > 0)) return 0;
  const Vec3 n = gr / gn;
  const csg::Mat3 P = csg::Mat3::Identity() - n * n.transpose();
  const csg::Mat3 M = P * s.hessian(x) * P / gn;
  Eigen::SelfAdjointEigenSolver<csg::Mat3> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

double circumradius(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area2 = (b - a).cross(c - a).norm();  // twice the area
  return area2 > 0 ? la * lb * lc / (2 * area2) : std::max({la, lb, lc});
}

Vec3 circumcentre(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, n = u.cross(v);
  const double n2 = n.squaredNorm();
  if (!(n2 > 0)) return (a + b + c) / 3;
  return a + (u.squaredNorm() * v.cross(n) + v.squaredNorm() * n.cross(u)) / (2 * n2);
}

// Uniform grid over the tets' boxes: the candidates for a point.
class TetGrid {
 public:
  explicit TetGrid(const Mesh& m) : m_(m) {
    auto bb = m.bounding_box();
    lo_ = v3(bb[0]);
    const Vec3 e = (v3(bb[1]) - lo_).cwiseMax(Vec3::Constant(1e-12));
    const double cells = std::max(1.0, std::cbrt(m.num_tets() / 2.0));
    cell_ = e.maxCoeff() / cells;
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(e[k] / cell_)));
    bins_.resize(static_cast<size_t>(n_[0]) * n_[1] * n_[2]);
    for (Index t = 0; t < m.num_tets(); ++t) {
      Vec3 l = v3(m.point(m.tet(t).v[0])), h = l;
      for (int i = 1; i < 4; ++i) {
        l = l.cwiseMin(v3(m.point(m.tet(t).v[i])));
        h = h.cwiseMax(v3(m.point(m.tet(t).v[i])));
      }
      std::array<int, 3> a = index(l), b = index(h);
      for (int i = a[0]; i <= b[0]; ++i)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int k = a[2]; k <= b[2]; ++k) bins_[flat(i, j, k)].push_back(t);
    }
  }
  // Domain of a tet containing x, 0 if none.
  int domain_at(const Vec3& x) const {
    std::array<int, 3> c = index(x);
    for (int k = 0; k < 3; ++k)
      if (x[k] < lo_[k] - cell_ || x[k] > lo_[k] + (n_[k] + 1) * cell_) return 0;
    for (Index t : bins_[flat(c[0], c[1], c[2])])
      if (contains(t, x)) return m_.tet(t).domain;
    return 0;
  }

 private:
  std::array<int, 3> index(const Vec3& x) const {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((x[k] - lo_[k]) / cell_)), 0, n_[k] - 1);
    return c;
  }
  size_t flat(int i, int j, int k) const {
    return (static_cast<size_t>(i) * n_[1] + j) * n_[2] + k;
  }
  bool contains(Index t, const Vec3& x) const {
    const auto& v = m_.tet(t).v;
    const Vec3 p[4] = {v3(m_.point(v[0])), v3(m_.point(v[1])), v3(m_.point(v[2])),
                       v3(m_.point(v[3]))};
    const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]));
    const double tol = 1e-12 * std::abs(vol);
    for (int f = 0; f < 4; ++f) {
      Vec3 q[4] = {p[0], p[1], p[2], p[3]};
      q[f] = x;
      const double s = (q[1] - q[0]).dot((q[2] - q[0]).cross(q[3] - q[0]));
      if (vol > 0 ? s < -tol : s > tol) return false;
    }
    return true;
  }

  const Mesh& m_;
  Vec3 lo_;
  double cell_ = 1;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::vector<Index>> bins_;
};

double tet_volume(const Mesh& m, const Tet& t) {
  const Vec3 a = v3(m.point(t.v[0]));
  return std::abs((v3(m.point(t.v[1])) - a).dot((v3(m.point(t.v[2])) - a).cross(v3(m.point(t.v[3])) - a))) / 6;
}

}  // namespace

std::vector<VolumeEstimate> reference_volumes(const csg::Geometry& g, unsigned seed) {
  std::vector<VolumeEstimate> out;
  for (size_t k = 0; k < g.tlos.size(); ++k)
    out.push_back(csg_volume(g, g.tlos[k].node, g.tlos[k].bbox, 7,
                             seed * 7919u + static_cast<unsigned>(k), 4, true));
  return out;
}

Verification verify_mesh(const csg::Geometry& g, const Mesh& m,
                         const std::vector<VolumeEstimate>& ref, unsigned seed) {
  Verification r;
  const int nd = static_cast<int>(g.tlos.size());
  r.domains.resize(static_cast<size_t>(nd));
  double L = 0;
  for (const auto& t : g.tlos) L = std::max(L, (t.bbox.hi - t.bbox.lo).maxCoeff());
  for (int k = 0; k < nd; ++k) {
    r.domains[k].reference = ref[k].value;
    r.domains[k].sigma = ref[k].sigma;
  }
  for (const Tet& t : m.tets()) {
    if (t.domain < 1 || t.domain > nd) {
      r.message = "a tet of domain " + std::to_string(t.domain) + " (the model has " +
                  std::to_string(nd) + ")";
      return r;
    }
    r.domains[t.domain - 1].mesh += tet_volume(m, t);
  }
  // Cap heights of the surface triangles, summed per domain they bound.
  std::vector<double> slab(static_cast<size_t>(nd), 0.0);
  const double on = 1e-6 * L;
  for (const Triangle& tr : m.triangles()) {
    const Vec3 a = v3(m.point(tr.v[0])), b = v3(m.point(tr.v[1])), c = v3(m.point(tr.v[2]));
    const Vec3 mid = (a + b + c) / 3;
    double kappa = 0;
    bool found = false;
    for (int s = 0; s < g.num_surfaces(); ++s) {
      const csg::Surface& S = g.surface(s);
      bool all = true;
      for (const Vec3* p : {&a, &b, &c}) {
        const Vec3 gr = S.gradient(*p);
        if (!(std::abs(S.value(*p)) <= on * std::max(gr.norm(), 1e-300))) all = false;
      }
      if (!all) continue;
      found = true;
      for (const Vec3* p : {&a, &b, &c, &mid}) kappa = std::max(kappa, curvature(S, *p));
    }
    const double rho = circumradius(a, b, c);
    // sag: the cap height (point margin); mean: the mean height over T
    // (volume bound), both for a sphere of radius R = 1 / (1.25 kappa).
    double sag = rho, mean = rho;  // on no surface: the crudest bounds
    if (found) {
      const double R = kappa > 0 ? 1 / (1.25 * kappa) : 0;
      if (kappa <= 0) {
        sag = mean = 0;
      } else if (rho < R) {
        sag = R - std::sqrt(R * R - rho * rho);
        // Height above T at distance d from the circumcentre o:
        // sqrt(R^2 - d^2) - sqrt(R^2 - rho^2) = (rho^2 - d^2) / (sqrt(R^2 - d^2)
        // + sqrt(R^2 - rho^2)) <= (rho^2 - d^2) / (2 sqrt(R^2 - rho^2)); the mean
        // of d^2 over T is |g - o|^2 + (la^2 + lb^2 + lc^2) / 36, g the centroid.
        const Vec3 o = circumcentre(a, b, c);
        const double d2 = (mid - o).squaredNorm() +
                          ((b - c).squaredNorm() + (c - a).squaredNorm() + (a - b).squaredNorm()) / 36;
        mean = std::max(0.0, rho * rho - d2) / (2 * std::sqrt(R * R - rho * rho));
      } else {
        sag = mean = R;
      }
    }
    r.max_sag = std::max(r.max_sag, sag);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (tr.face < 0 || tr.face >= m.num_face_descriptors()) continue;
    const FaceDescriptor& fd = m.face_descriptor(tr.face);
    for (int d : {fd.domain_in, fd.domain_out})
      if (d >= 1 && d <= nd) slab[d - 1] += area * mean;
  }
  std::string msg;
  for (int k = 0; k < nd; ++k) {
    DomainVolume& d = r.domains[k];
    d.bound = slab[k] + 4 * d.sigma + 1e-9 * d.reference;
    if (!d.ok()) {
      char b[256];
      std::snprintf(b, sizeof b,
                    "domain %d volume %.6g against the reference %.6g (error %+.3f %%, bound %.3f %%)",
                    k + 1, d.mesh, d.reference, 100 * d.rel_error(), 100 * d.bound / d.reference);
      msg += (msg.empty() ? "" : "; ") + std::string(b);
    }
  }
  // Point test.
  r.margin = 2 * r.max_sag + 1e-7 * L;
  const TetGrid grid(m);
  std::mt19937_64 rng(seed * 104729ull + 17);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Box all = g.tlos[0].bbox;
  std::vector<const Vec3*> cells;
  double leaf = 0;
  for (int k = 0; k < nd; ++k) {
    all.lo = all.lo.cwiseMin(g.tlos[k].bbox.lo);
    all.hi = all.hi.cwiseMax(g.tlos[k].bbox.hi);
    for (const Vec3& c : ref[k].boundary_cells) cells.push_back(&c);
    leaf = std::max(leaf, ref[k].leaf_size);
  }
  const int uniform = 2000, near = cells.empty() ? 0 : 20000;
  for (int i = 0; i < uniform + near; ++i) {
    Vec3 x;
    if (i < uniform) {
      for (int k = 0; k < 3; ++k) x[k] = all.lo[k] + u() * (all.hi[k] - all.lo[k]);
    } else {
      const Vec3& c = *cells[std::min(cells.size() - 1, static_cast<size_t>(u() * cells.size()))];
      for (int k = 0; k < 3; ++k) x[k] = c[k] + (u() - 0.5) * 4 * leaf;
    }
    const Box around = Box::around(x, r.margin);
    int expect = 0;
    bool decided = true;
    for (int k = 0; k < nd && decided; ++k) {
      const Tri t = box_inside(g, g.tlos[k].node, around);
      if (t == Tri::Maybe) decided = false;
      if (t == Tri::Yes) expect = k + 1;
    }
    if (!decided) continue;
    ++r.points_tested;
    const int got = grid.domain_at(x);
    if (got != expect) {
      if (r.points_wrong++ == 0) {
        char b[256];
        std::snprintf(b, sizeof b, "point (%.6g, %.6g, %.6g) is %s but %s", x[0], x[1], x[2],
                      expect ? ("inside tlo " + std::to_string(expect)).c_str() : "outside every tlo",
                      got ? ("in a tet of domain " + std::to_string(got)).c_str() : "in no tet");
        r.first_wrong = b;
      }
    }
  }
  if (r.points_wrong > 0)
    msg += (msg.empty() ? "" : "; ") + std::to_string(r.points_wrong) + " of " +
           std::to_string(r.points_tested) + " sample points misplaced, e.g. " + r.first_wrong;
  r.message = msg;
  return r;
}

}  // namespace mg::random_csg
