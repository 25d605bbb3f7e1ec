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
  const double q0x = q[0] - extent_[0], q0y = q[1] - extent_[1];
  const double q1x = q[2] + extent_[0], q1y = q[3] + extent_[1];
  // Explicit stack of (node, depth) with the node's cell.
  stack_.clear();
  cells_.clear();
  stack_.push_back(0);
  stack_.push_back(0);
  cells_.insert(cells_.end(), lo_, lo_ + 4);
  cells_.insert(cells_.end(), hi_, hi_ + 4);
  while (!stack_.empty()) {
    const int depth = stack_.back();
    stack_.pop_back();
    const int n = stack_.back();
    stack_.pop_back();
    double lo[4], hi[4];
    const std::size_t base = cells_.size() - 8;
    for (int k = 0; k < 4; ++k) lo[k] = cells_[base + k], hi[k] = cells_[base + 4 + k];
    cells_.resize(base);
    ++visited;
    // A cell can hold a meeting box only if some point in it has
    // x0 <= q.x1, y0 <= q.y1, x1 >= q.x0, y1 >= q.y0.
    if (lo[0] > q[2] || lo[1] > q[3] || hi[2] < q[0] || hi[3] < q[1]) continue;
    // ... and x0 >= q.x0 - extent, x1 <= q.x1 + extent (boxes are small).
    if (hi[0] < q0x || hi[1] < q0y || lo[2] > q1x || lo[3] > q1y) continue;
    const Node& nd = nodes_[n];
    if (nd.item >= 0 && nd.p[0] <= q[2] && nd.p[1] <= q[3] && nd.p[2] >= q[0] && nd.p[3] >= q[1])
      out.push_back(nd.item);
    const int k = depth & 3;
    const double mid = 0.5 * (lo[k] + hi[k]);
    for (int side = 0; side < 2; ++side) {
      const int c = nd.child[side];
      if (c < 0) continue;
      double clo[4], chi[4];
      for (int j = 0; j < 4; ++j) clo[j] = lo[j], chi[j] = hi[j];
      (side == 0 ? chi[k] : clo[k]) = mid;
      stack_.push_back(c);
      stack_.push_back(depth + 1);
      cells_.insert(cells_.end(), clo, clo + 4);
      cells_.insert(cells_.end(), chi, chi + 4);
    }
  }
  return visited;
}

}  // namespace mg::front2d
