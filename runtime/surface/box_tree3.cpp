#include "surface/box_tree3.h"

#include <algorithm>

namespace mg::surface {

void BoxTree3::reset(const double lo[3], const double hi[3]) {
  for (int k = 0; k < 3; ++k) {
    lo_[k] = lo_[k + 3] = lo[k];
    hi_[k] = hi_[k + 3] = hi[k];
  }
  nodes_.clear();
  node_of_.clear();
  count_ = 0;
}

void BoxTree3::insert(int item, const double box[6]) {
  assert(item >= 0 && !contains(item));
  if (static_cast<int>(node_of_.size()) <= item) node_of_.resize(item + 1, -1);
  ++count_;
  // Clamp into the domain cell (boxes outside it still get a node: the
  // query tests the stored box itself, the cell only prunes).
  double b[6];
  for (int k = 0; k < 6; ++k) b[k] = std::clamp(box[k], lo_[k], hi_[k]);
  auto fill = [&](int n) {
    Node& nd = nodes_[n];
    for (int k = 0; k < 6; ++k) nd.p[k] = box[k];
    nd.item = item;
    node_of_[item] = n;
  };
  if (nodes_.empty()) {
    nodes_.emplace_back();
    fill(0);
    return;
  }
  double lo[6], hi[6];
  for (int k = 0; k < 6; ++k) lo[k] = lo_[k], hi[k] = hi_[k];
  int n = 0;
  for (int depth = 0;; ++depth) {
    if (nodes_[n].item < 0) {
      fill(n);
      return;
    }
    const int k = depth % 6;
    const double mid = 0.5 * (lo[k] + hi[k]);
    const int side = b[k] < mid ? 0 : 1;
    (side == 0 ? hi[k] : lo[k]) = mid;
    int c = nodes_[n].child[side];
    if (c < 0) {
      c = static_cast<int>(nodes_.size());
      nodes_.emplace_back();
      nodes_[n].child[side] = c;
      fill(c);
      return;
    }
    n = c;
  }
}

void BoxTree3::remove(int item) {
  assert(contains(item));
  nodes_[node_of_[item]].item = -1;
  node_of_[item] = -1;
  --count_;
}

long long BoxTree3::query(const double q[6], std::vector<int>& out) const {
  if (nodes_.empty()) return 0;
  long long visited = 0;
  stack_.clear();
  Frame f0;
  f0.node = 0;
  f0.depth = 0;
  for (int k = 0; k < 6; ++k) f0.lo[k] = lo_[k], f0.hi[k] = hi_[k];
  stack_.push_back(f0);
  while (!stack_.empty()) {
    const Frame f = stack_.back();
    stack_.pop_back();
    ++visited;
    // A cell can hold a meeting box only if some point (lo, hi) in it has
    // lo <= q.hi and hi >= q.lo in every axis. Stored boxes may stick out of
    // the domain (clamped for the descent), so test the cell only where the
    // clamping cannot matter: lo side against q.hi, hi side against q.lo.
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k)
      miss = (f.lo[k] > q[3 + k] && f.lo[k] > lo_[k]) || (f.hi[3 + k] < q[k] && f.hi[3 + k] < hi_[3 + k]);
    if (miss) continue;
    const Node& nd = nodes_[f.node];
    if (nd.item >= 0) {
      bool meets = true;
      for (int k = 0; k < 3 && meets; ++k) meets = nd.p[k] <= q[3 + k] && nd.p[3 + k] >= q[k];
      if (meets) out.push_back(nd.item);
    }
    const int k = f.depth % 6;
    const double mid = 0.5 * (f.lo[k] + f.hi[k]);
    for (int side = 0; side < 2; ++side) {
      const int c = nd.child[side];
      if (c < 0) continue;
      Frame g = f;
      g.node = c;
      g.depth = f.depth + 1;
      (side == 0 ? g.hi[k] : g.lo[k]) = mid;
      stack_.push_back(g);
    }
  }
  return visited;
}

}  // namespace mg::surface
