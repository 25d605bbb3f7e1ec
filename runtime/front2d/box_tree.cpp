#include "front2d/box_tree.h"

#include <algorithm>
#include <cstddef>

namespace mg::front2d {

void BoxTree::reset(double xmin, double ymin, double xmax, double ymax) {
  // The 4D cell: (x0, y0) and (x1, y1) both range over the domain box.
  lo_[0] = lo_[2] = xmin;
  lo_[1] = lo_[3] = ymin;
  hi_[0] = hi_[2] = xmax;
  hi_[1] = hi_[3] = ymax;
  nodes_.clear();
  node_of_.clear();
  count_ = 0;
  extent_[0] = extent_[1] = 0;
}

void BoxTree::insert(int item, const double box[4]) {
  assert(item >= 0 && !contains(item));
  for (int k = 0; k < 4; ++k) assert(box[k] >= lo_[k] && box[k] <= hi_[k]);
  if (static_cast<int>(node_of_.size()) <= item) node_of_.resize(item + 1, -1);
  ++count_;
  extent_[0] = std::max(extent_[0], box[2] - box[0]);
  extent_[1] = std::max(extent_[1], box[3] - box[1]);
  auto fill = [&](int n) {
    Node& nd = nodes_[n];
    for (int k = 0; k < 4; ++k) nd.p[k] = box[k];
    nd.item = item;
    node_of_[item] = n;
  };
  if (nodes_.empty()) {
    nodes_.emplace_back();
    fill(0);
    return;
  }
  double lo[4], hi[4];
  for (int k = 0; k < 4; ++k) lo[k] = lo_[k], hi[k] = hi_[k];
  int n = 0;
  for (int depth = 0;; ++depth) {
    if (nodes_[n].item < 0) {  // an emptied node: its cell contains box
      fill(n);
      return;
    }
    const int k = depth & 3;
    const double mid = 0.5 * (lo[k] + hi[k]);
    const int side = box[k] < mid ? 0 : 1;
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

void BoxTree::remove(int item) {
  assert(contains(item));
  nodes_[node_of_[item]].item = -1;
  node_of_[item] = -1;
  --count_;
}

long long BoxTree::query(const double q[4], std::vector<int>& out) const {
  if (nodes_.empty()) return 0;
  long long visited = 0;
  // A cell can hold a meeting box only if some point in it has
  // x0 <= q.x1, y0 <= q.y1, x1 >= q.x0, y1 >= q.y0, and (boxes are small)
  // x0 >= q.x0 - extent, y0 >= q.y0 - extent, x1 <= q.x1 + extent, ...:
  // the range [qlo, qhi] in R^4.
  const double qlo[4] = {q[0] - extent_[0], q[1] - extent_[1], q[0], q[1]};
  const double qhi[4] = {q[2], q[3], q[2] + extent_[0], q[3] + extent_[1]};
  // Explicit stack of (node, depth, the cell's bounds in the split
  // coordinates). Only coordinate depth%4 changes per level, so a frame
  // keeps the whole cell (8 doubles) and children are made by one update.
  using Frame = QueryFrame;
  Frame* st = nullptr;
  std::size_t top = 0;
  auto push = [&](const Frame& f) {
    if (top == stack_.size()) stack_.resize(std::max<std::size_t>(64, 2 * stack_.size()));
    st = stack_.data();
    st[top++] = f;
  };
  Frame root{0, 0, {lo_[0], lo_[1], lo_[2], lo_[3]}, {hi_[0], hi_[1], hi_[2], hi_[3]}};
  push(root);
  while (top > 0) {
    const Frame f = st[--top];
    ++visited;
    bool miss = false;
    for (int k = 0; k < 4; ++k) miss |= f.lo[k] > qhi[k] || f.hi[k] < qlo[k];
    if (miss) continue;
    const Node& nd = nodes_[f.node];
    if (nd.item >= 0 && nd.p[0] <= q[2] && nd.p[1] <= q[3] && nd.p[2] >= q[0] && nd.p[3] >= q[1])
      out.push_back(nd.item);
    const int k = f.depth & 3;
    const double mid = 0.5 * (f.lo[k] + f.hi[k]);
    for (int side = 0; side < 2; ++side) {
      const int c = nd.child[side];
      if (c < 0) continue;
      if (side == 0 ? mid < qlo[k] : mid > qhi[k]) continue;  // the child's cell misses the range
      Frame g = f;
      g.node = c;
      g.depth = f.depth + 1;
      (side == 0 ? g.hi[k] : g.lo[k]) = mid;
      push(g);
    }
  }
  return visited;
}

}  // namespace mg::front2d
