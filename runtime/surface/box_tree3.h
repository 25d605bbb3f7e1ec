// A geometric search tree over axis-aligned 3D boxes (front segments and
// triangles of the surface mesher): the alternating digital tree of
// front2d/box_tree.h one dimension up. A box [lo, hi] is the point
// (lo, hi) of R^6; node depth d splits coordinate d % 6 of its cell at the
// midpoint, so the shape of the tree does not depend on insertion order.
// Section 5.1: "If one uses geometric search trees the search can be done in
// logarithmic time".
#pragma once

#include <cassert>
#include <vector>

namespace mg::surface {

class BoxTree3 {
 public:
  // The domain box all inserted boxes must lie in (inclusive).
  void reset(const double lo[3], const double hi[3]);

  void insert(int item, const double box[6]);  // {x0, y0, z0, x1, y1, z1}
  void remove(int item);
  bool contains(int item) const {
    return item >= 0 && item < static_cast<int>(node_of_.size()) && node_of_[item] >= 0;
  }
  // Appends every item whose box meets the closed query box; returns the
  // number of nodes visited.
  long long query(const double q[6], std::vector<int>& out) const;
  int num_items() const { return count_; }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    double p[6];
    int item = -1;
    int child[2] = {-1, -1};
  };
  double lo_[6] = {0, 0, 0, 0, 0, 0}, hi_[6] = {1, 1, 1, 1, 1, 1};
  std::vector<Node> nodes_;
  std::vector<int> node_of_;
  int count_ = 0;
  struct Frame {
    int node, depth;
    double lo[6], hi[6];
  };
  mutable std::vector<Frame> stack_;
};

}  // namespace mg::surface
