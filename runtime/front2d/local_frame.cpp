#include "front2d/local_frame.h"

#include <cassert>
#include <algorithm>
#include <cmath>

namespace mg::front2d {

void SimilarityMap::set(const double* a, const double* b, double h) {
  assert(h > 0);
  o_[0] = a[0];
  o_[1] = a[1];
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  assert(len > 0);
  u_[0] = dx / len;
  u_[1] = dy / len;
  h_ = h;
}

}  // namespace mg::front2d

namespace mg::front2d {

void CurvilinearMap::set(const double* a, const double* b, double h) {
  ++sets;
  m_[0] = 0.5 * (a[0] + b[0]);
  m_[1] = 0.5 * (a[1] + b[1]);
  // grad h from two samples at distance h/2 on the unmeshed side (the base's
  // left), at +-60 degrees from its normal n: the slope on the scale of the
  // rule, and never sampled outside the domain (a boundary base has the
  // domain only on its left; h outside is meaningless). With e = n/2 +- t
  // sqrt(3)/2: grad.n = (d1 + d2) / d, grad.t = (d1 - d2) / (sqrt(3) d),
  // d_i = h(m + d e_i) - h(m). Two evaluations of h per step.
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  const double t[2] = {dx / len, dy / len}, n[2] = {-t[1], t[0]};
  const double d = 0.5 * h, s3 = 0.5 * std::sqrt(3.0);
  const double e1[2] = {0.5 * n[0] + s3 * t[0], 0.5 * n[1] + s3 * t[1]};
  const double e2[2] = {0.5 * n[0] - s3 * t[0], 0.5 * n[1] - s3 * t[1]};
  const double d1 = h_(m_[0] + d * e1[0], m_[1] + d * e1[1]) - h;
  const double d2 = h_(m_[0] + d * e2[0], m_[1] + d * e2[1]) - h;
  const double gn = (d1 + d2) / d, gt = (d1 - d2) / (std::sqrt(3.0) * d);
  const double gx = gn * n[0] + gt * t[0], gy = gn * n[1] + gt * t[1];
  grad_ = std::hypot(gx, gy);
  curved_ = std::isfinite(grad_) && grad_ >= threshold_;
  if (!curved_) {
    sim_.set(a, b, h);
    return;
  }
  ++curved_sets;
  g_ = std::min(grad_, g_max_);
  u_[0] = gx / grad_;
  u_[1] = gy / grad_;
  const double rm = h / g_;
  c_[0] = m_[0] - rm * u_[0];
  c_[1] = m_[1] - rm * u_[1];
  double wb[2];
  w_of(a, wa_);
  w_of(b, wb);
  const double wx = wb[0] - wa_[0], wy = wb[1] - wa_[1];
  const double wl = std::hypot(wx, wy);
  assert(wl > 0);
  e_[0] = wx / wl;
  e_[1] = wy / wl;
  ref_mid_[0] = 0.5 * wl;
  ref_mid_[1] = 0;
}

void CurvilinearMap::w_of(const double* x, double* w) const {
  // p = conj(u) (x - c): the cut (arg = pi) points from c away from m.
  const double dx = x[0] - c_[0], dy = x[1] - c_[1];
  const double px = u_[0] * dx + u_[1] * dy, py = u_[0] * dy - u_[1] * dx;
  const double rho = std::hypot(px, py);
  w[0] = rho > 0 ? std::log(rho) / g_ : -1e300;
  w[1] = std::atan2(py, px) / g_;
}

void CurvilinearMap::ref_of_w(const double* w, double* r) const {
  const double dx = w[0] - wa_[0], dy = w[1] - wa_[1];
  r[0] = e_[0] * dx + e_[1] * dy;
  r[1] = e_[0] * dy - e_[1] * dx;
}

void CurvilinearMap::to_ref(const double* x, double* r) const {
  if (!curved_) return sim_.to_ref(x, r);
  double w[2];
  w_of(x, w);
  ref_of_w(w, r);
}

void CurvilinearMap::from_ref(const double* r, double* x) const {
  if (!curved_) return sim_.from_ref(r, x);
  const double w0 = wa_[0] + e_[0] * r[0] - e_[1] * r[1];
  const double w1 = wa_[1] + e_[1] * r[0] + e_[0] * r[1];
  const double rho = std::exp(g_ * w0), th = g_ * w1;
  const double px = rho * std::cos(th), py = rho * std::sin(th);
  x[0] = c_[0] + u_[0] * px - u_[1] * py;
  x[1] = c_[1] + u_[1] * px + u_[0] * py;
}

double CurvilinearMap::real_radius(double ref_radius) const {
  if (!curved_) return sim_.real_radius(ref_radius);
  // The image of the disc is not a disc: take the farthest of its boundary
  // samples (the maximum of |x - m| over the disc is on its boundary) with a
  // margin for the arcs between samples.
  constexpr int kSamples = 32;
  double far = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double t = 2 * M_PI * i / kSamples;
    const double r[2] = {ref_mid_[0] + ref_radius * std::cos(t), ref_mid_[1] + ref_radius * std::sin(t)};
    double x[2];
    from_ref(r, x);
    far = std::max(far, std::hypot(x[0] - m_[0], x[1] - m_[1]));
  }
  return 1.1 * far;
}

bool CurvilinearMap::branch_ref(const double* from, const double* x, double* r) const {
  if (!curved_) return false;
  auto local = [&](const double* z, double* p) {
    const double dx = z[0] - c_[0], dy = z[1] - c_[1];
    p[0] = u_[0] * dx + u_[1] * dy;
    p[1] = u_[0] * dy - u_[1] * dx;
  };
  double p0[2], p1[2];
  local(from, p0);
  local(x, p1);
  // Crosses the cut {p_y = 0, p_x < 0} iff the ends are on opposite sides
  // (y = 0 on the cut counts as +pi, atan2's side) and the crossing has x < 0.
  const bool up0 = p0[1] >= 0, up1 = p1[1] >= 0;
  if (up0 == up1) return false;
  const double t = p0[1] / (p0[1] - p1[1]);
  if (!(p0[0] + t * (p1[0] - p0[0]) < 0)) return false;
  double w[2];
  w_of(x, w);
  w[1] += (up0 ? 2 : -2) * M_PI / g_;  // continue from's branch
  ref_of_w(w, r);
  return true;
}

}  // namespace mg::front2d
