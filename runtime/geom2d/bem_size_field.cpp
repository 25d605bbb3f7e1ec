#include "geom2d/bem_size_field.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace mg::geom2d {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Signed angle under which the segment a -> b is seen from x (counterclockwise
// positive): the double-layer potential of unit density on a straight
// segment, times 2 pi.
inline double angle(const Vec2& a, const Vec2& b, const Vec2& x) {
  const double ax = a.x() - x.x(), ay = a.y() - x.y();
  const double bx = b.x() - x.x(), by = b.y() - x.y();
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

double polygon_area(const std::vector<Vec2>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

// A point strictly inside a simple polygon: the middle of the widest interior
// interval of a horizontal line through the vertex-average height (shifted
// off the vertex heights so no crossing is degenerate).
Vec2 interior_point(const std::vector<Vec2>& p) {
  double ymin = p[0].y(), ymax = p[0].y(), yc = 0;
  for (const Vec2& q : p) {
    ymin = std::min(ymin, q.y());
    ymax = std::max(ymax, q.y());
    yc += q.y();
  }
  yc /= static_cast<double>(p.size());
  std::vector<double> ys;
  for (const Vec2& q : p) ys.push_back(q.y());
  std::sort(ys.begin(), ys.end());
  // the midpoint between the two vertex heights around yc
  auto it = std::upper_bound(ys.begin(), ys.end(), yc);
  if (it == ys.begin()) ++it;
  if (it == ys.end()) --it;
  double y = 0.5 * (*(it - 1) + *it);
  if (!(y > ymin && y < ymax)) y = 0.5 * (ymin + ymax);
  std::vector<double> xs;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
  }
  std::sort(xs.begin(), xs.end());
  double best = -1;
  Vec2 z(0.5 * (xs.empty() ? p[0].x() : xs[0]), y);
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
    if (xs[i + 1] - xs[i] > best) {
      best = xs[i + 1] - xs[i];
      z = Vec2(0.5 * (xs[i] + xs[i + 1]), y);
    }
  return z;
}

}  // namespace

BemSizeField::BemSizeField(const std::vector<std::vector<Vec2>>& loops,
                           const std::vector<std::vector<double>>& values, const BemOptions& opt)
    : opt_(opt) {
  if (loops.size() != values.size()) throw std::invalid_argument("BemSizeField: loops and values differ in number");
  std::vector<int> hole_of;  // per segment: hole index or -1
  std::vector<double> rhs;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& p = loops[l];
    if (p.size() < 2 || values[l].size() != p.size())
      throw std::invalid_argument("BemSizeField: a loop needs >= 2 points and one value per segment");
    int hole = -1;
    if (polygon_area(p) < 0) {  // clockwise: a hole (domain on the left)
      hole = static_cast<int>(z_.size());
      z_.push_back(interior_point(p));
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      a_.push_back(p[i]);
      b_.push_back(p[(i + 1) % p.size()]);
      len_.push_back((b_.back() - a_.back()).norm());
      hole_of.push_back(hole);
      rhs.push_back(values[l][i]);
    }
  }
  const int n = static_cast<int>(a_.size());
  const int m = static_cast<int>(z_.size());
  if (n == 0) throw std::invalid_argument("BemSizeField: empty boundary");
  vmin_ = *std::min_element(rhs.begin(), rhs.end());
  vmax_ = *std::max_element(rhs.begin(), rhs.end());

  // Collocation at the midpoints: interior limit of the double layer is
  // phi_i / 2 + sum_{j != i} phi_j theta_j(m_i) / (2 pi).
  Eigen::MatrixXd A(n + m, n + m);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n + m);
  for (int i = 0; i < n; ++i) {
    const Vec2 mid = 0.5 * (a_[i] + b_[i]);
    for (int j = 0; j < n; ++j) A(i, j) = j == i ? 0.5 : angle(a_[j], b_[j], mid) / kTwoPi;
    for (int k = 0; k < m; ++k) A(i, n + k) = std::log((mid - z_[k]).norm());
    f(i) = rhs[i];
  }
  // Per hole: zero total density (removes the hole indicator null space).
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < n; ++j) A(n + k, j) = hole_of[j] == k ? len_[j] : 0.0;
    for (int q = 0; q < m; ++q) A(n + k, n + q) = 0;
  }
  // The double-layer system is of the second kind (1/2 I + K, well
  // conditioned): BiCGSTAB needs a few dense products (O(n^2) each) instead
  // of the O(n^3) LU, which was ~8% of a plane mesh. LU if it stalls.
  Eigen::VectorXd x;
  {
    Eigen::BiCGSTAB<Eigen::MatrixXd, Eigen::IdentityPreconditioner> it;
    it.setTolerance(1e-13);
    it.setMaxIterations(200);
    it.compute(A);
    x = it.solve(f);
    if (it.info() != Eigen::Success || !((A * x - f).norm() <= 1e-10 * f.norm())) x = A.partialPivLu().solve(f);
  }
  phi_.assign(x.data(), x.data() + n);
  logc_.assign(x.data() + n, x.data() + n + m);
  build_tree();
  if (opt_.cache) build_cache();
}

void BemSizeField::build_tree() {
  const int n = static_cast<int>(a_.size());
  perm_.resize(n);
  for (int j = 0; j < n; ++j) perm_[j] = j;
  clusters_.clear();
  clusters_.reserve(2 * (n / 4 + 1));
  clusters_.push_back({});
  clusters_[0].hi = n;
  constexpr int kLeaf = 8;
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const int lo = clusters_[c].lo, hi = clusters_[c].hi;
    // centre: the middle of the end points' box; radius over the end points
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int k = lo; k < hi; ++k)
      for (const Vec2* p : {&a_[perm_[k]], &b_[perm_[k]]}) {
        x0 = std::min(x0, p->x()), x1 = std::max(x1, p->x());
        y0 = std::min(y0, p->y()), y1 = std::max(y1, p->y());
      }
    Cluster& cl = clusters_[c];
    cl.cx = 0.5 * (x0 + x1);
    cl.cy = 0.5 * (y0 + y1);
    cl.r2 = 0;
    // C_k = -sum_j phi_j (beta_j^k - alpha_j^k) / k, alpha = a - z0, beta = b - z0:
    // log(z0 + d - x) = log(z0 - x) - sum_k (d / (x - z0))^k / k.
    for (int k = 0; k < kMultipoleTerms; ++k) cl.cre[k] = cl.cim[k] = 0;
    for (int k = lo; k < hi; ++k) {
      const int j = perm_[k];
      const double ar = a_[j].x() - cl.cx, ai = a_[j].y() - cl.cy;
      const double br = b_[j].x() - cl.cx, bi = b_[j].y() - cl.cy;
      cl.r2 = std::max({cl.r2, ar * ar + ai * ai, br * br + bi * bi});
      double pa_r = ar, pa_i = ai, pb_r = br, pb_i = bi;  // alpha^k, beta^k
      for (int t = 0; t < kMultipoleTerms; ++t) {
        const double w = -phi_[j] / (t + 1);
        cl.cre[t] += w * (pb_r - pa_r);
        cl.cim[t] += w * (pb_i - pa_i);
        const double nar = pa_r * ar - pa_i * ai, nai = pa_r * ai + pa_i * ar;
        const double nbr = pb_r * br - pb_i * bi, nbi = pb_r * bi + pb_i * br;
        pa_r = nar, pa_i = nai, pb_r = nbr, pb_i = nbi;
      }
    }
    if (hi - lo <= kLeaf) continue;
    // split at the median of the midpoints along the box's longer side
    const bool alongx = x1 - x0 >= y1 - y0;
    const int mid = (lo + hi) / 2;
    std::nth_element(perm_.begin() + lo, perm_.begin() + mid, perm_.begin() + hi, [&](int p, int q) {
      return alongx ? a_[p].x() + b_[p].x() < a_[q].x() + b_[q].x() : a_[p].y() + b_[p].y() < a_[q].y() + b_[q].y();
    });
    const int first = static_cast<int>(clusters_.size());
    clusters_[c].child = first;
    Cluster l, r;
    l.lo = lo, l.hi = mid, r.lo = mid, r.hi = hi;
    clusters_.push_back(l);
    clusters_.push_back(r);
  }
}

double BemSizeField::u_tree(const Vec2& x) const {
  double s = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Cluster& cl = clusters_[stack[--top]];
    const double dx = x.x() - cl.cx, dy = x.y() - cl.cy;
    const double d2 = dx * dx + dy * dy;
    if (d2 > 4 * cl.r2) {
      // far: Im sum_k C_k w^k, w = 1 / (x - z0), by Horner
      const double wr = dx / d2, wi = -dy / d2;
      double pr = 0, pi = 0;
      for (int t = kMultipoleTerms - 1; t >= 0; --t) {
        const double qr = pr + cl.cre[t], qi = pi + cl.cim[t];
        pr = qr * wr - qi * wi;
        pi = qr * wi + qi * wr;
      }
      s += pi;
    } else if (cl.child < 0 || top + 2 > 128) {
      for (int k = cl.lo; k < cl.hi; ++k) {
        const int j = perm_[k];
        s += phi_[j] * angle(a_[j], b_[j], x);
      }
    } else {
      stack[top++] = cl.child;
      stack[top++] = cl.child + 1;
    }
  }
  s /= kTwoPi;
  for (std::size_t k = 0; k < z_.size(); ++k) s += logc_[k] * std::log((x - z_[k]).norm());
  return s;
}

// The parity of a horizontal ray's crossings: for the domain's simple,
// disjoint loops the same as the winding number (the sum of the angles
// under which the segments are seen, over 2 pi) > 1/2,
// without an atan2 per segment. Asked only at cell centres that no segment
// is near (build_cache), where neither test is close to a tie.
bool BemSizeField::inside(const Vec2& x) const {
  bool odd = false;
  for (std::size_t j = 0; j < a_.size(); ++j) {
    const Vec2 &a = a_[j], &b = b_[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      odd = !odd;
  }
  return odd;
}

double BemSizeField::u(const Vec2& x) const {
  double s = 0;
  for (std::size_t j = 0; j < a_.size(); ++j) s += phi_[j] * angle(a_[j], b_[j], x);
  s /= kTwoPi;
  for (std::size_t k = 0; k < z_.size(); ++k) s += logc_[k] * std::log((x - z_[k]).norm());
  return s;
}

double BemSizeField::finish(double v) const {
  if (opt_.clamp) v = std::clamp(v, vmin_, vmax_);
  return std::min(v, opt_.cap);
}

double BemSizeField::h_direct(const Vec2& x) const {
  const double v = finish(u_tree(x));
  return opt_.limit ? std::min(v, opt_.limit->h(x)) : v;
}

double BemSizeField::h(const Vec2& x) const {
  if (nodes_.empty()) return h_direct(x);
  int n = 0;
  const Node* nd = &nodes_[0];
  if (x.x() < nd->lo.x() || x.y() < nd->lo.y() || x.x() > nd->lo.x() + nd->size || x.y() > nd->lo.y() + nd->size)
    return h_direct(x);
  while (nodes_[n].kind == 0) {
    nd = &nodes_[n];
    const double half = 0.5 * nd->size;
    const int c = (x.x() >= nd->lo.x() + half ? 1 : 0) + (x.y() >= nd->lo.y() + half ? 2 : 0);
    n = nd->child + c;
  }
  nd = &nodes_[n];
  if (nd->kind == 2) return h_direct(x);
  const double s = std::clamp((x.x() - nd->lo.x()) / nd->size, 0.0, 1.0);
  const double t = std::clamp((x.y() - nd->lo.y()) / nd->size, 0.0, 1.0);
  const double v = finish((1 - t) * ((1 - s) * nd->v[0] + s * nd->v[1]) + t * ((1 - s) * nd->v[2] + s * nd->v[3]));
  return opt_.limit ? std::min(v, opt_.limit->h(x)) : v;
}

void BemSizeField::build_cache() {
  Vec2 lo = a_[0], hi = a_[0];
  for (const Vec2& p : a_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = 1.001 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  lo -= Vec2::Constant(0.0005 * size);
  const int D = std::clamp(opt_.max_depth, 1, 20);
  const long long R = 1LL << D;  // integer corner coordinates at the finest level
  const double unit = size / static_cast<double>(R);

  // Corner values shared between neighbouring cells.
  std::unordered_map<long long, double> values;
  auto value = [&](long long i, long long j) {
    const long long key = i * (R + 1) + j;
    auto it = values.find(key);
    if (it != values.end()) return it->second;
    const double v = u_tree(lo + unit * Vec2(static_cast<double>(i), static_cast<double>(j)));
    values.emplace(key, v);
    return v;
  };

  nodes_.clear();
  nodes_.push_back({});
  nodes_[0].lo = lo;
  nodes_[0].size = size;
  std::vector<int> all(a_.size());
  for (std::size_t j = 0; j < a_.size(); ++j) all[j] = static_cast<int>(j);

  // inside: -1 unknown, 0 outside, 1 inside (known once no segment is near)
  struct Frame {
    int node, depth;
    long long i, j;
    std::vector<int> cand;
    int inside;
  };
  std::vector<Frame> stack;
  stack.push_back({0, 0, 0, 0, std::move(all), -1});
  leaves_ = direct_leaves_ = 0;
  while (!stack.empty()) {
    Frame fr = std::move(stack.back());
    stack.pop_back();
    const long long span = R >> fr.depth;
    const Vec2 clo = lo + unit * Vec2(static_cast<double>(fr.i), static_cast<double>(fr.j));
    const double cs = unit * static_cast<double>(span);
    // segments within near_factor lengths of the cell (bounding boxes)
    std::vector<int> near;
    double minlen = std::numeric_limits<double>::infinity();
    for (int s : fr.cand) {
      const double r = opt_.near_factor * len_[s];
      const Vec2 slo = a_[s].cwiseMin(b_[s]) - Vec2::Constant(r);
      const Vec2 shi = a_[s].cwiseMax(b_[s]) + Vec2::Constant(r);
      if (slo.x() <= clo.x() + cs && shi.x() >= clo.x() && slo.y() <= clo.y() + cs && shi.y() >= clo.y()) {
        near.push_back(s);
        minlen = std::min(minlen, len_[s]);
      }
    }
    bool split = false;
    int kind = 1;
    int ins = fr.inside;
    if (!near.empty()) {
      kind = 2;
      split = fr.depth < D && cs > opt_.near_factor * minlen;
    } else {
      if (ins < 0) ins = inside(clo + Vec2::Constant(0.5 * cs)) ? 1 : 0;
      if (ins == 0) {
        kind = 2;  // outside the domain: not cached (rarely queried)
      } else if (fr.depth < D) {
        const long long i = fr.i, j = fr.j, h2 = span / 2;
        const double v00 = value(i, j), v10 = value(i + span, j), v01 = value(i, j + span), v11 = value(i + span, j + span);
        const double checks[5][2] = {{0.25 * (v00 + v10 + v01 + v11), value(i + h2, j + h2)},
                                     {0.5 * (v00 + v10), value(i + h2, j)},
                                     {0.5 * (v01 + v11), value(i + h2, j + span)},
                                     {0.5 * (v00 + v01), value(i, j + h2)},
                                     {0.5 * (v10 + v11), value(i + span, j + h2)}};
        for (const auto& c : checks)
          if (std::abs(c[0] - c[1]) > opt_.cache_tol * std::max(std::abs(c[1]), vmin_)) split = true;
      }
    }
    if (split) {
      const int first = static_cast<int>(nodes_.size());
      nodes_[fr.node].child = first;
      nodes_[fr.node].kind = 0;
      const long long h2 = span / 2;
      for (int c = 0; c < 4; ++c) {
        Node ch;
        ch.lo = lo + unit * Vec2(static_cast<double>(fr.i + (c & 1) * h2), static_cast<double>(fr.j + (c >> 1) * h2));
        ch.size = 0.5 * cs;
        nodes_.push_back(ch);
      }
      for (int c = 0; c < 4; ++c)
        stack.push_back({first + c, fr.depth + 1, fr.i + (c & 1) * h2, fr.j + (c >> 1) * h2, near, ins});
      continue;
    }
    Node& nd = nodes_[fr.node];
    nd.kind = kind;
    ++leaves_;
    if (kind == 2) {
      ++direct_leaves_;
    } else {
      nd.v[0] = value(fr.i, fr.j);
      nd.v[1] = value(fr.i + span, fr.j);
      nd.v[2] = value(fr.i, fr.j + span);
      nd.v[3] = value(fr.i + span, fr.j + span);
    }
  }
}

int domain_segment_count(const BoundaryMesh& m, int domain) {
  assert(domain >= 1 && domain <= static_cast<int>(m.domains.size()));
  int n = 0;
  for (const auto& loop : m.domains[domain - 1].loops) n += static_cast<int>(loop.size());
  return n;
}

std::shared_ptr<BemSizeField> make_bem_size_field(const BoundaryMesh& m, int domain, BemOptions opt) {
  assert(domain >= 1 && domain <= static_cast<int>(m.domains.size()));
  const DomainBoundary& d = m.domains[domain - 1];
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::vector<double>> values;
  for (const auto& loop : d.loops) {
    loops.emplace_back();
    values.emplace_back();
    for (const LoopEdge& e : loop) {
      const Vec2& p = m.points[e.p0].x;
      const Vec2& q = m.points[e.p1].x;
      loops.back().push_back(p);
      values.back().push_back((q - p).norm());  // section 6: h on the boundary = the element's length
    }
  }
  if (d.maxh > 0) opt.cap = std::min(opt.cap, d.maxh);
  if (!opt.limit) opt.limit = m.size;
  return std::make_shared<BemSizeField>(loops, values, opt);
}

}  // namespace mg::geom2d
