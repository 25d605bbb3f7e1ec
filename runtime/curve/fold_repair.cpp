#include "curve/fold_repair.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <vector>

namespace mg::curve {
namespace {

std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

std::string CurveStats::to_json() const {
  auto n = [](long long v) { return std::to_string(v); };
  return "{\"order\": 2, \"mid_nodes\": " + n(mid_nodes) + ", \"on_surface\": " + n(on_surface) +
         ", \"on_edge\": " + n(on_edge) + ", \"projection_failures\": " + n(projection_failures) +
         ", \"corrected_tets\": " + n(corrected_tets) + ", \"corrected_triangles\": " + n(corrected_triangles) +
         ", \"straightened_tets\": " + n(straightened_tets) +
         ", \"straightened_triangles\": " + n(straightened_triangles) +
         ", \"pulled_back_nodes\": " + n(pulled_back_nodes) + ", \"rounds\": " + std::to_string(rounds) +
         ", \"min_jacobian_ratio\": " + number(min_jacobian_ratio) + ", \"curved_measure\": " + number(volume) +
         "}";
}

void repair_folds(const Mesh& m, SecondOrder& so, CurveStats& st, double min_ratio) {
  const Index np = m.num_points();
  const size_t nn = so.nodes.size();
  std::vector<Vec3> straight(nn), target = so.nodes;
  std::vector<char> moved(nn, 0);
  for (size_t k = 0; k < nn; ++k) {
    straight[k] = straight_midpoint(m, so, Index(k));
    moved[k] = target[k] != straight[k];
  }
  std::vector<double> scale(nn, 1.0);
  auto curved = [&](const Index* ids, int n) {
    for (int e = 0; e < n; ++e)
      if (moved[size_t(ids[e] - np)]) return true;
    return false;
  };
  // Only elements with a moved mid node can fail.
  const bool three_d = m.dim() == 3;
  std::vector<Index> tets, tris;
  if (three_d)
    for (Index t = 0; t < m.num_tets(); ++t)
      if (curved(so.tet[size_t(t)].data(), 6)) tets.push_back(t);
  for (Index t = 0; t < m.num_triangles(); ++t)
    if (curved(so.triangle[size_t(t)].data(), 3)) tris.push_back(t);
  std::vector<char> tet_hit(size_t(m.num_tets()), 0), tri_hit(size_t(m.num_triangles()), 0);

  for (st.rounds = 0;; ++st.rounds) {
    std::vector<char> halve(nn, 0);
    bool any = false;
    auto mark = [&](const Index* ids, int n) {
      for (int e = 0; e < n; ++e) {
        const size_t k = size_t(ids[e] - np);
        if (scale[k] > 0) halve[k] = 1, any = true;
      }
    };
    for (Index t : tets)
      if (!(min_tet_jacobian_ratio(tet_nodes(m, so, t)) > min_ratio)) {
        tet_hit[size_t(t)] = 1;
        mark(so.tet[size_t(t)].data(), 6);
      }
    for (Index t : tris)
      if (!(min_triangle_jacobian_ratio(triangle_nodes(m, so, t), !three_d) > min_ratio)) {
        tri_hit[size_t(t)] = 1;
        mark(so.triangle[size_t(t)].data(), 3);
      }
    if (!any) break;  // every element passes (or only straight ones fail, which cannot happen)
    for (size_t k = 0; k < nn; ++k) {
      if (!halve[k]) continue;
      scale[k] = scale[k] > 1.0 / 32 ? 0.5 * scale[k] : 0.0;
      for (int c = 0; c < 3; ++c)
        so.nodes[k][size_t(c)] = straight[k][size_t(c)] + scale[k] * (target[k][size_t(c)] - straight[k][size_t(c)]);
      if (scale[k] == 0) so.nodes[k] = straight[k];
    }
  }

  auto at_straight = [&](const Index* ids, int n) {
    for (int e = 0; e < n; ++e)
      if (so.nodes[size_t(ids[e] - np)] != straight[size_t(ids[e] - np)]) return false;
    return true;
  };
  for (Index t : tets)
    if (tet_hit[size_t(t)]) {
      ++st.corrected_tets;
      st.straightened_tets += at_straight(so.tet[size_t(t)].data(), 6);
    }
  for (Index t : tris)
    if (tri_hit[size_t(t)]) {
      ++st.corrected_triangles;
      st.straightened_triangles += at_straight(so.triangle[size_t(t)].data(), 3);
    }
  for (size_t k = 0; k < nn; ++k) st.pulled_back_nodes += moved[k] && scale[k] < 1;
  st.min_jacobian_ratio = min_jacobian_ratio(m, so);
  st.volume = curved_measure(m, so);
}

double min_jacobian_ratio(const Mesh& m, const SecondOrder& so) {
  double lo = std::numeric_limits<double>::infinity();
  const bool three_d = m.dim() == 3;
  if (three_d)
    for (Index t = 0; t < m.num_tets(); ++t) lo = std::min(lo, min_tet_jacobian_ratio(tet_nodes(m, so, t)));
  for (Index t = 0; t < m.num_triangles(); ++t)
    lo = std::min(lo, min_triangle_jacobian_ratio(triangle_nodes(m, so, t), !three_d));
  return lo;
}

double curved_measure(const Mesh& m, const SecondOrder& so) {
  double s = 0;
  if (m.dim() == 3) {
    for (Index t = 0; t < m.num_tets(); ++t) s += curved_tet_volume(tet_nodes(m, so, t));
  } else {
    for (Index t = 0; t < m.num_triangles(); ++t) s += curved_triangle_area_2d(triangle_nodes(m, so, t));
  }
  return s;
}

}  // namespace mg::curve
