#include "rulec/region.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace rulec::region {

namespace {

std::string num(double v) {
  if (std::fabs(v) < 1e-12) v = 0;
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

Region make_region(const RuleRecord& r, double scale) {
  Region reg;
  reg.dim = r.dim;
  reg.scale = scale;
  const int d = r.dim, n = r.npoints();
  // Bases of S_p (columns), see region.h.
  std::vector<Eigen::MatrixXd> basis(n);
  for (int p = 0; p < n; ++p) {
    const int k = !r.points[p].has_tol ? 0 : p == 0 ? 0 : p < d ? p : d;
    basis[p] = Eigen::MatrixXd::Identity(d, d).leftCols(k);
    reg.first.push_back(reg.nz);
    reg.count.push_back(k);
    reg.nz += k;
  }
  reg.T.assign(static_cast<size_t>(n * d * reg.nz), 0.0);
  for (int p = 0; p < n; ++p) {
    const int k = reg.count[p];
    if (k == 0) continue;
    Eigen::MatrixXd M(d, d);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) M(i, j) = r.points[p].tol[i * d + j];
    const Eigen::MatrixXd B = basis[p];
    // The ellipsoid restricted to S_p: {B y : yᵀ (Bᵀ M B) y <= s²}; along
    // the eigenvectors v_i (eigenvalues mu_i) its semi-axes are s/sqrt(mu_i).
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(B.transpose() * M * B);
    const Eigen::MatrixXd Tp =
        B * es.eigenvectors() * (scale * es.eigenvalues().cwiseSqrt().cwiseInverse()).asDiagonal();
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < k; ++j) reg.T[(p * d + i) * reg.nz + reg.first[p] + j] = Tp(i, j);
  }
  return reg;
}

Affine point_affine(const RuleRecord& r, const Region& reg, int p) {
  if (p >= r.npoints()) return pos_affine(r.newpoints[p - r.npoints()].pos, reg);
  Affine a;
  a.x0 = geo::make(r.points[p].ref, r.dim);
  a.G.assign(3 * static_cast<size_t>(reg.nz), 0.0);
  for (int i = 0; i < r.dim; ++i)
    for (int j = 0; j < reg.nz; ++j) a.G[i * reg.nz + j] = reg.T[(p * r.dim + i) * reg.nz + j];
  return a;
}

Affine pos_affine(const LinearPos& pos, const Region& reg) {
  const int d = reg.dim, cols = static_cast<int>(pos.disp.size()) / d;
  Affine a;
  a.x0 = geo::make(pos.ref, d);
  a.G.assign(3 * static_cast<size_t>(reg.nz), 0.0);
  // G = D T, D being dim x (npoints·dim).
  for (int i = 0; i < d; ++i)
    for (int c = 0; c < cols; ++c) {
      const double v = pos.disp[i * cols + c];
      if (v == 0) continue;
      for (int j = 0; j < reg.nz; ++j) a.G[i * reg.nz + j] += v * reg.T[c * reg.nz + j];
    }
  return a;
}

geo::P3 eval(const Affine& a, const std::vector<double>& z) {
  double x[3] = {a.x0.x, a.x0.y, a.x0.z};
  const size_t nz = z.size();
  for (int i = 0; i < 3; ++i)
    for (size_t j = 0; j < nz; ++j) x[i] += a.G[i * nz + j] * z[j];
  return {x[0], x[1], x[2]};
}

geo::P3 column(const Affine& a, int i) {
  const size_t nz = a.G.size() / 3;
  return {a.G[i], a.G[nz + i], a.G[2 * nz + i]};
}

bool same_affine(const Affine& a, const Affine& b) {
  const geo::P3 d = geo::sub(a.x0, b.x0);
  if (geo::dot(d, d) > 1e-24) return false;
  for (size_t i = 0; i < a.G.size(); ++i)
    if (std::fabs(a.G[i] - b.G[i]) > 1e-12) return false;
  return true;
}

bool box_meets(const Region& reg, const std::vector<double>& lo, const std::vector<double>& hi) {
  for (size_t p = 0; p < reg.count.size(); ++p) {
    double d2 = 0;
    for (int j = reg.first[p]; j < reg.first[p] + reg.count[p]; ++j) {
      const double v = lo[j] > 0 ? lo[j] : hi[j] < 0 ? -hi[j] : 0;
      d2 += v * v;
    }
    if (d2 > 1) return false;
  }
  return true;
}

std::vector<double> clip(const Region& reg, std::vector<double> z) {
  for (size_t p = 0; p < reg.count.size(); ++p) {
    double n2 = 0;
    for (int j = reg.first[p]; j < reg.first[p] + reg.count[p]; ++j) n2 += z[j] * z[j];
    if (n2 <= 1) continue;
    const double f = 1 / std::sqrt(n2);
    for (int j = reg.first[p]; j < reg.first[p] + reg.count[p]; ++j) z[j] *= f;
  }
  return z;
}

std::vector<std::vector<double>> samples(const Region& reg) {
  // Per point: the choices for z_p.
  std::vector<std::vector<std::vector<double>>> per;
  for (size_t p = 0; p < reg.count.size(); ++p) {
    const int k = reg.count[p];
    std::vector<std::vector<double>> c = {std::vector<double>(k, 0.0)};
    for (int i = 0; i < k; ++i)
      for (double sgn : {1.0, -1.0}) {
        std::vector<double> v(k, 0.0);
        v[i] = sgn;
        c.push_back(v);
      }
    if (k > 1)
      for (int m = 0; m < (1 << k); ++m) {
        std::vector<double> v(k);
        for (int i = 0; i < k; ++i) v[i] = (m >> i & 1 ? -1.0 : 1.0) / std::sqrt(double(k));
        c.push_back(v);
      }
    per.push_back(c);
  }
  std::vector<std::vector<double>> out = {std::vector<double>(reg.nz, 0.0)};
  for (size_t p = 0; p < per.size(); ++p) {
    if (reg.count[p] == 0) continue;
    std::vector<std::vector<double>> next;
    for (const auto& z : out)
      for (const auto& c : per[p]) {
        std::vector<double> w = z;
        for (int j = 0; j < reg.count[p]; ++j) w[reg.first[p] + j] = c[j];
        next.push_back(w);
      }
    out.swap(next);
  }
  return out;
}

std::string describe(const RuleRecord& r, const Region& reg, const std::vector<double>& z) {
  std::string s;
  const int d = r.dim;
  for (int p = 0; p < r.npoints(); ++p) {
    double dev[3] = {0, 0, 0}, n2 = 0;
    for (int i = 0; i < d; ++i) {
      for (int j = 0; j < reg.nz; ++j) dev[i] += reg.T[(p * d + i) * reg.nz + j] * z[j];
      n2 += dev[i] * dev[i];
    }
    if (n2 < 1e-24) continue;
    const std::string& name = r.points[p].name;
    s += std::string(s.empty() ? "" : ", ") + "dev(" +
         (name.empty() ? std::to_string(p + 1) : name) + ") = (";
    for (int i = 0; i < d; ++i) s += (i ? ", " : "") + num(dev[i]);
    s += ")";
  }
  return s.empty() ? "no deviation" : s;
}

}  // namespace rulec::region
