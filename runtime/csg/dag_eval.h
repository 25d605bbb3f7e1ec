// Point test of a solid tree that is really a DAG: solids refer to solids,
// so one node may have several parents (s1 = s0 and s0; s2 = s1 or s1; ...
// has 2^k paths through k nodes). Every walk over a tree therefore visits
// each node once per call (memoised by node index), never once per path.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <vector>

#include "csg/geometry.h"

namespace mg::csg {

// A table over 0..n-1 whose entries all read as unset after begin(n), in
// O(1): a stamp per entry against a use counter. Kept per thread and
// purpose, so a walk allocates nothing after the first calls and costs
// nothing for the entries it does not touch (localising one small tlo of a
// file with 10^6 nodes must not clear 10^6 entries per call).
template <class T>
class StampedTable {
 public:
  void begin(size_t n) {
    if (stamp_.size() < n) {
      stamp_.resize(n, 0);
      value_.resize(n);
    }
    if (++epoch_ == 0) {  // the counter wrapped: forget every stamp
      std::fill(stamp_.begin(), stamp_.end(), 0);
      epoch_ = 1;
    }
  }
  bool has(size_t i) const { return stamp_[i] == epoch_; }
  const T& operator[](size_t i) const {
    assert(has(i));
    return value_[i];
  }
  void set(size_t i, const T& v) {
    stamp_[i] = epoch_;
    value_[i] = v;
  }

 private:
  std::vector<std::uint32_t> stamp_;
  std::vector<T> value_;
  std::uint32_t epoch_ = 0;
};

// Exact-sign point test of the tree nodes[root] over g's surfaces: Yes
// inside, No outside, Maybe if some deciding f is exactly 0. Each node is
// evaluated at most once (a per-thread stamp table, no allocation after the
// first calls).
Tri inside_dag(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x);

// Nodes evaluated by inside_dag and localize on this thread so far (a work
// counter for tests: linear in the node count, whatever the sharing).
std::uint64_t& dag_node_visits();

}  // namespace mg::csg
