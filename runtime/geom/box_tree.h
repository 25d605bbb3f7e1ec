// A geometric search tree over axis-aligned boxes in D dimensions (the
// front's segments in 2D, the surface mesher's segments and triangles in 3D):
// an alternating digital tree (Bonet & Peraire 1991). A box [lo, hi] is the
// point (lo, hi) of R^(2D); node depth d splits coordinate d % 2D of its cell
// at the midpoint, so the depth depends on the ratio of the domain size to
// the box size, not on the insertion order (an advancing front inserts in a
// spatially coherent order, which would unbalance a comparison-based tree).
// Section 5.1: "If one uses geometric search trees the search can be done in
// logarithmic time".
//
// Items are small integers (front ids). Removing an item empties its node; an
// empty node on an insertion path is reused, so the node count stays near the
// largest number of items alive at once.
//
// Boxes and queries may stick out of the domain box given to reset(): the
// descent and the pruning use both clamped into it (clamping keeps "two
// intervals meet"), the final test uses the boxes as given.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace mg::geom {

template <int D>
class AdtBoxTree {
  static constexpr int K = 2 * D;  // coordinates of a box as a point

 public:
  // The domain box; boxes outside it are allowed (see above) but only boxes
  // inside it are found in logarithmic time.
  void reset(const double lo[D], const double hi[D]) {
    for (int k = 0; k < D; ++k) {
      lo_[k] = lo_[k + D] = lo[k];
      hi_[k] = hi_[k + D] = hi[k];
      extent_[k] = 0;
    }
    nodes_.clear();
    node_of_.clear();
    count_ = 0;
  }

  // box = {lo_0..lo_{D-1}, hi_0..hi_{D-1}}, lo <= hi.
  void insert(int item, const double box[K]) {
    assert(item >= 0 && !contains(item));
    if (static_cast<int>(node_of_.size()) <= item) node_of_.resize(item + 1, -1);
    ++count_;
    double b[K];
    for (int k = 0; k < K; ++k) b[k] = std::clamp(box[k], lo_[k], hi_[k]);
    for (int k = 0; k < D; ++k) extent_[k] = std::max(extent_[k], b[k + D] - b[k]);
    auto fill = [&](int n) {
      Node& nd = nodes_[n];
      for (int k = 0; k < K; ++k) nd.p[k] = box[k];
      nd.item = item;
      node_of_[item] = n;
    };
    if (nodes_.empty()) {
      nodes_.emplace_back();
      fill(0);
      return;
    }
    double lo[K], hi[K];
    for (int k = 0; k < K; ++k) lo[k] = lo_[k], hi[k] = hi_[k];
    int n = 0;
    for (int depth = 0;; ++depth) {
      if (nodes_[n].item < 0) {  // an emptied node: its cell contains b
        fill(n);
        return;
      }
      const int k = depth % K;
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

  void remove(int item) {
    assert(contains(item));
    nodes_[node_of_[item]].item = -1;
    node_of_[item] = -1;
    --count_;
  }

  bool contains(int item) const {
    return item >= 0 && item < static_cast<int>(node_of_.size()) && node_of_[item] >= 0;
  }

  // Appends to `out` every item whose box meets the closed query box q
  // (same layout as a box). Returns the number of nodes visited (the work of
  // the query: tests that the front is never scanned count it).
  long long query(const double q[K], std::vector<int>& out) const {
    if (nodes_.empty()) return 0;
    long long visited = 0;
    // A cell can hold a meeting box only if some point (lo, hi) in it has
    // lo <= q.hi and hi >= q.lo, and (boxes are small) lo >= q.lo - extent
    // and hi <= q.hi + extent: the range [qlo, qhi] in R^(2D), in clamped
    // coordinates.
    double qlo[K], qhi[K];
    for (int k = 0; k < D; ++k) {
      const double a = std::clamp(q[k], lo_[k], hi_[k]), b = std::clamp(q[k + D], lo_[k], hi_[k]);
      qlo[k] = a - extent_[k];
      qhi[k] = b;
      qlo[k + D] = a;
      qhi[k + D] = b + extent_[k];
    }
    // Explicit stack of (node, depth, the cell); only coordinate depth % 2D
    // changes per level, so children are made by one update of the frame.
    std::size_t top = 0;
    auto push = [&](const Frame& f) {
      if (top == stack_.size()) stack_.resize(std::max<std::size_t>(64, 2 * stack_.size()));
      stack_[top++] = f;
    };
    Frame root;
    root.node = 0;
    root.depth = 0;
    for (int k = 0; k < K; ++k) root.lo[k] = lo_[k], root.hi[k] = hi_[k];
    push(root);
    while (top > 0) {
      const Frame f = stack_[--top];
      ++visited;
      bool miss = false;
      for (int k = 0; k < K; ++k) miss |= f.lo[k] > qhi[k] || f.hi[k] < qlo[k];
      if (miss) continue;
      const Node& nd = nodes_[f.node];
      if (nd.item >= 0) {
        bool meets = true;
        for (int k = 0; k < D; ++k) meets &= nd.p[k] <= q[k + D] && nd.p[k + D] >= q[k];
        if (meets) out.push_back(nd.item);
      }
      const int k = f.depth % K;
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

  int num_items() const { return count_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    double p[K];
    int item = -1;  // -1: empty (kept for its children)
    int child[2] = {-1, -1};
  };
  struct Frame {
    int node, depth;
    double lo[K], hi[K];
  };
  double lo_[K] = {}, hi_[K] = {};
  // Largest extent per axis of any (clamped) box inserted since reset: it
  // bounds the range from both sides (front items are short).
  double extent_[D] = {};
  std::vector<Node> nodes_;
  std::vector<int> node_of_;  // item -> node, -1 if absent
  int count_ = 0;
  mutable std::vector<Frame> stack_;
};

}  // namespace mg::geom
