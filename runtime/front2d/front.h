// The advancing front of the plane mesher (section 5.1): an unordered set of
// directed segments, the unmeshed domain on each one's left. Index-based
// arrays with a free list; a directed-edge hash finds the reversed twin of a
// new segment (that is how fronts meet: both disappear); a BoxTree over the
// segments' bounding boxes finds a segment's environment without scanning.
//
// Base choice: the lowest quality class first, and within a class the oldest
// segment (FIFO). FIFO advances the front layer by layer, so the fronts meet
// late and along long lines where the connect and close rules fit well.
#pragma once

#include <cassert>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "front2d/box_tree.h"

namespace mg::front2d {

struct FrontSegment {
  int a = -1, b = -1;  // point indices (global); -1 a, b: a free slot
  int cls = 1;         // quality class (section 5.1), 1 = best
  int stamp = 0;       // invalidates stale queue entries
  bool alive() const { return a >= 0; }
};

class Front {
 public:
  // xy: the global point array (owned by the caller, grows while meshing);
  // the domain box bounds every point that will ever be on the front.
  void reset(const std::vector<double>* xy, double xmin, double ymin, double xmax, double ymax);

  // Adds segment a->b in class 1 unless b->a is on the front: then removes
  // that one instead (the fronts meet). Returns the new id or -1.
  int add_or_cancel(int a, int b);
  void remove(int s);
  // Id of the segment a->b, or -1.
  int find(int a, int b) const;

  const FrontSegment& segment(int s) const {
    assert(s >= 0 && s < static_cast<int>(segs_.size()));
    return segs_[s];
  }
  int size() const { return alive_; }
  bool empty() const { return alive_ == 0; }
  // Number of front segments through point p.
  int uses(int p) const { return p < static_cast<int>(uses_.size()) ? uses_[p] : 0; }

  // The next base: lowest class, oldest first; -1 if the front is empty.
  int pop_base();
  // Moves s to class cls (and queues it there).
  void set_class(int s, int cls);

  // Ids of the segments whose bounding box meets the query box; returns the
  // search work (tree nodes visited).
  long long gather(const double q[4], std::vector<int>& out) const { return tree_.query(q, out); }

  // Every alive segment id (for repair and diagnostics; O(capacity)).
  std::vector<int> alive_segments() const;

 private:
  static std::uint64_t key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  void box_of(int a, int b, double box[4]) const;
  void enqueue(int s);

  const std::vector<double>* xy_ = nullptr;
  std::vector<FrontSegment> segs_;
  std::vector<int> free_;
  std::vector<int> uses_;
  std::unordered_map<std::uint64_t, int> by_edge_;
  BoxTree tree_;
  struct Entry {
    int seg, stamp;
  };
  std::vector<std::deque<Entry>> queue_;  // per class (index = class)
  int alive_ = 0;
};

}  // namespace mg::front2d
