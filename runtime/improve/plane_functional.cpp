#include "improve/plane_functional.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mg::improve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kScaleFree = 1.0 / (12.0 * std::sqrt(3.0));

// Rotates triangle t so that p is its first vertex: (p, b, c), ccw kept.
void star_corners(const PlaneData& d, Index t, Index p, Index& b, Index& c) {
  for (int k = 0; k < 3; ++k)
    if (d.v(t, k) == p) {
      b = d.v(t, (k + 1) % 3);
      c = d.v(t, (k + 2) % 3);
      return;
    }
  assert(false && "point not in triangle");
}

}  // namespace

double shape_grad_a(const double* a, const double* b, const double* c, const FunctionalOptions& o,
                    double* g) {
  const double abx = a[0] - b[0], aby = a[1] - b[1], acx = a[0] - c[0], acy = a[1] - c[1];
  const double bcx = b[0] - c[0], bcy = b[1] - c[1];
  const double lab = std::sqrt(abx * abx + aby * aby), lac = std::sqrt(acx * acx + acy * acy);
  const double lbc = std::sqrt(bcx * bcx + bcy * bcy);
  const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
  if (!(area > 0)) return kInf;
  const double perim = lab + lac + lbc;
  // d perim / d a and d area / d a = (b_y - c_y, c_x - b_x) / 2.
  const double dpx = (lab > 0 ? abx / lab : 0) + (lac > 0 ? acx / lac : 0);
  const double dpy = (lab > 0 ? aby / lab : 0) + (lac > 0 ? acy / lac : 0);
  const double dax = 0.5 * (b[1] - c[1]), day = 0.5 * (c[0] - b[0]);
  double s, sx, sy;
  if (o.shape == ShapeTerm::Paper) {
    s = perim / area;
    sx = dpx / area - perim * dax / (area * area);
    sy = dpy / area - perim * day / (area * area);
  } else {
    s = kScaleFree * perim * perim / area;
    sx = kScaleFree * (2 * perim * dpx / area - perim * perim * dax / (area * area));
    sy = kScaleFree * (2 * perim * dpy / area - perim * perim * day / (area * area));
  }
  if (o.shape_power != 1.0) {
    const double f = o.shape_power * std::pow(s, o.shape_power - 1);
    sx *= f;
    sy *= f;
    s = std::pow(s, o.shape_power);
  }
  if (g) {
    g[0] += sx;
    g[1] += sy;
  }
  return s;
}

double shape_value(const double* a, const double* b, const double* c, const FunctionalOptions& o) {
  return shape_grad_a(a, b, c, o, nullptr);
}

double edge_grad_a(const double* a, const double* b, double h, double* g) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  const double l = std::sqrt(dx * dx + dy * dy);
  if (!(l > 0) || !(h > 0)) return kInf;
  if (g) {
    const double f = (-h / (l * l) + 1.0 / h) / l;  // d/dl times dl/da = (a-b)/l
    g[0] += f * dx;
    g[1] += f * dy;
  }
  return h / l + l / h;
}

double edge_value(const double* a, const double* b, double h) { return edge_grad_a(a, b, h, nullptr); }

std::vector<double> node_sizes(const PlaneData& d, const PlaneTopology& topo, const PlaneSizeFunction& h) {
  std::vector<double> out(size_t(d.num_points()), 0.0);
  for (Index p = 0; p < d.num_points(); ++p) {
    const Index* s = topo.star_of(p);
    double best = kInf;
    int last_domain = -1;
    for (Index j = 0; j < topo.star_size(p); ++j) {
      const int dom = d.domain[size_t(s[j])];
      if (dom == last_domain) continue;  // a star is mostly one domain: one call
      last_domain = dom;
      best = std::min(best, h(d.p(p)[0], d.p(p)[1], dom));
    }
    out[size_t(p)] = best < kInf ? best : 0.0;
  }
  return out;
}

double total_functional(const PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                        const FunctionalOptions& o) {
  double sum = 0;
  for (Index t = 0; t < d.num_triangles(); ++t) {
    const double *a = d.p(d.v(t, 0)), *b = d.p(d.v(t, 1)), *c = d.p(d.v(t, 2));
    sum += shape_value(a, b, c, o);
    if (o.edge_weight == 0) continue;
    for (int k = 0; k < 3; ++k) {
      const Index i = d.v(t, k), j = d.v(t, (k + 1) % 3);
      if (topo.nbr[3 * size_t(t) + size_t(k)] >= 0 && i > j) continue;  // each edge once
      sum += o.edge_weight * edge_value(d.p(i), d.p(j), 0.5 * (node_h[size_t(i)] + node_h[size_t(j)]));
    }
  }
  return sum;
}

double star_functional(const PlaneData& d, const PlaneTopology& topo, const std::vector<double>& node_h,
                       const FunctionalOptions& o, Index p, const double* q, double* grad) {
  if (grad) grad[0] = grad[1] = 0;
  double eg[2] = {0, 0};
  double sum = 0;
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j) {
    Index b = -1, c = -1;
    star_corners(d, s[j], p, b, c);
    sum += shape_grad_a(q, d.p(b), d.p(c), o, grad);
    if (sum == kInf) return kInf;
    // In a closed star every neighbour is the b of exactly one triangle.
    if (o.edge_weight != 0)
      sum += o.edge_weight * edge_grad_a(q, d.p(b), 0.5 * (node_h[size_t(p)] + node_h[size_t(b)]), grad ? eg : nullptr);
  }
  if (grad) {
    grad[0] += o.edge_weight * eg[0];
    grad[1] += o.edge_weight * eg[1];
  }
  return sum;
}

}  // namespace mg::improve
