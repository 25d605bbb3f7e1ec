// A loose octree of axis-aligned boxes (the 3D front's search tree, paper
// section 5.1: "get environment" must not scan the front). Each item sits in
// the deepest node whose cell contains its box centre and whose cell is at
// least as large as the box; a node's loose bounds are its cell doubled, so a
// query visits only nodes whose loose bounds meet the query box: O(log n +
// k) for a front of well-shaped faces. A node also keeps the box of its own
// items, tested before they are scanned.
#pragma once

#include <array>
#include <cassert>
#include <vector>

namespace mg::front3d {

class BoxTree3d {
 public:
  // lo/hi: the region the items live in (items outside go to the root).
  BoxTree3d(const std::array<double, 3>& lo, const std::array<double, 3>& hi);

  // Inserts item id (>= 0, ids need not be dense but index a vector) with box.
  void insert(int id, const double* lo, const double* hi);
  void remove(int id);
  bool contains(int id) const {
    return id >= 0 && id < static_cast<int>(where_.size()) && where_[id].node >= 0;
  }
  // Appends the ids whose boxes meet [lo, hi] (closed) to out; returns the
  // number of nodes visited.
  long long query(const double* lo, const double* hi, std::vector<int>& out) const;
  int size() const { return count_; }

 private:
  // An item's box is kept beside its id in the node (the query scans a
  // node's items contiguously instead of looking each box up by id).
  struct Item {
    double lo[3], hi[3];
    int id;
  };
  struct Node {
    double c[3];
    double r;                 // half the cell's side
    int child[8];             // -1: none
    std::vector<Item> items;
    double lo[3], hi[3];      // a box holding its items' boxes (empty: lo > hi)
  };
  struct Where {
    int node = -1, slot = -1;
  };
  std::vector<Node> nodes_;
  std::vector<Where> where_;
  int count_ = 0;
  int new_node(const double* c, double r);
};

}  // namespace mg::front3d
