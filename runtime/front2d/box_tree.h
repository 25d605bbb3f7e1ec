// A geometric search tree over axis-aligned 2D boxes (the front segments'
// bounding boxes): an alternating digital tree (Bonet & Peraire 1991). A box
// [x0,x1]x[y0,y1] is the point (x0,y0,x1,y1) of R^4; node depth d splits
// coordinate d%4 of its cell at the midpoint, so the depth depends on the
// ratio of the domain size to the box size, not on the insertion order (the
// advancing front inserts in a spatially coherent order, which would
// unbalance a comparison-based tree). Section 5.1: "If one uses geometric
// search trees the search can be done in logarithmic time".
//
// Items are small integers (front segment ids). Removing an item empties its
// node; an empty node on an insertion path is reused, so the node count stays
// near the largest number of items alive at once.
#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

namespace mg::front2d {

class BoxTree {
 public:
  // The domain box all inserted boxes must lie in (inclusive).
  void reset(double xmin, double ymin, double xmax, double ymax);

  void insert(int item, const double box[4]);  // box = {x0, y0, x1, y1}
  void remove(int item);
  bool contains(int item) const {
    return item >= 0 && item < static_cast<int>(node_of_.size()) && node_of_[item] >= 0;
  }

  // Appends to `out` every item whose box meets the closed query box
  // q = {x0, y0, x1, y1}. Returns the number of nodes visited (the work of
  // the query: the test that the front is never scanned counts it).
  long long query(const double q[4], std::vector<int>& out) const;

  int num_items() const { return count_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    double p[4];
    int item = -1;  // -1: empty (kept for its children)
    int child[2] = {-1, -1};
  };
  double lo_[4] = {0, 0, 0, 0}, hi_[4] = {1, 1, 1, 1};
  // Largest x and y extent of any box inserted since reset: a box meeting
  // the query also has x0 >= q.x0 - extent and x1 <= q.x1 + extent, which
  // bounds the 4D range from both sides (front segments are short).
  double extent_[2] = {0, 0};
  std::vector<Node> nodes_;
  std::vector<int> node_of_;  // item -> node, -1 if absent
  struct QueryFrame {
    int node, depth;
    double lo[4], hi[4];
  };
  int count_ = 0;
  mutable std::vector<QueryFrame> stack_;
};

}  // namespace mg::front2d
