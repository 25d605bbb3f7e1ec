// The advancing front of the 2D meshers (section 5.1): an unordered set of
// directed segments, the unmeshed domain on each one's left. Index-based
// arrays with a free list; a directed-edge hash finds the reversed twin of a
// new segment (that is how fronts meet: both disappear); an alternating
// digital tree over the segments' bounding boxes (geom/box_tree.h) finds a
// segment's environment without scanning.
//
// One template serves the plane mesher (points in the plane, a flat x,y
// array) and the surface mesher (a face's front in space, points Vec3):
// SegmentFront<D, Points> with D the dimension of the points.
//
// Base choice: the lowest quality class first, and within a class the oldest
// segment (FIFO). FIFO advances the front layer by layer, so the fronts meet
// late and along long lines where the connect and close rules fit well.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <deque>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "geom/box_tree.h"

namespace mg::front2d {

struct FrontSegment {
  int a = -1, b = -1;  // point indices (global); -1 a, b: a free slot
  int cls = 1;         // quality class (section 5.1), 1 = best
  int stamp = 0;       // invalidates stale queue entries
  bool alive() const { return a >= 0; }
};

// Points: std::vector<double> (point p at [D p, D p + D)) or a vector of
// std::array<double, D>; owned by the caller, it grows while meshing.
template <int D, class Points>
class SegmentFront {
 public:
  // The domain box bounds every point that will ever be on the front (points
  // outside are found too, only not in logarithmic time).
  void reset(const Points* pts, const double lo[D], const double hi[D]) {
    pts_ = pts;
    for (int k = 0; k < D; ++k) lo_[k] = lo[k], hi_[k] = hi[k];
    segs_.clear();
    free_.clear();
    uses_.clear();
    by_edge_.clear();
    tree_.reset(lo_, hi_);
    queue_.clear();
    alive_ = 0;
  }
  // Removed segments leave empty tree nodes behind; when they outnumber the
  // live segments by `factor` (a front sweeping a whole face), the tree is
  // rebuilt from the live ones. 0: never (the default).
  void set_rebuild_factor(int factor) { rebuild_factor_ = factor; }

  // Adds segment a->b in class 1 unless b->a is on the front: then removes
  // that one instead (the fronts meet). Returns the new id, -1 if cancelled,
  // -2 if a->b is on the front already (an invalid front).
  int add_or_cancel(int a, int b) {
    assert(a != b && a >= 0 && b >= 0);
    const int twin = find(b, a);
    if (twin >= 0) {
      remove(twin);
      return -1;
    }
    return add_keeping_twin(a, b);
  }
  // Adds a->b even if b->a is on the front (an edge inside a face, meshed
  // on both sides: a sheet's edge, csg::SheetObject). -2 if a->b is there.
  int add_keeping_twin(int a, int b) {
    assert(a != b && a >= 0 && b >= 0);
    if (find(a, b) >= 0) return -2;
    int s;
    if (!free_.empty()) {
      s = free_.back();
      free_.pop_back();
    } else {
      s = static_cast<int>(segs_.size());
      segs_.emplace_back();
    }
    FrontSegment& fs = segs_[s];
    fs.a = a;
    fs.b = b;
    fs.cls = 1;
    ++fs.stamp;
    by_edge_.emplace(key(a, b), s);
    const int need = std::max(a, b) + 1;
    if (static_cast<int>(uses_.size()) < need) uses_.resize(need, 0);
    ++uses_[a];
    ++uses_[b];
    insert_box(s);
    ++alive_;
    enqueue(s);
    if (rebuild_factor_ > 0 && tree_.num_nodes() > rebuild_factor_ * alive_ + 1024) rebuild_tree();
    return s;
  }
  void remove(int s) {
    FrontSegment& fs = segs_[s];
    assert(fs.alive());
    by_edge_.erase(key(fs.a, fs.b));
    --uses_[fs.a];
    --uses_[fs.b];
    tree_.remove(s);
    fs.a = fs.b = -1;
    ++fs.stamp;
    free_.push_back(s);
    --alive_;
  }
  // Id of the segment a->b, or -1.
  int find(int a, int b) const {
    auto it = by_edge_.find(key(a, b));
    return it == by_edge_.end() ? -1 : it->second;
  }

  const FrontSegment& segment(int s) const {
    assert(s >= 0 && s < static_cast<int>(segs_.size()));
    return segs_[s];
  }
  int size() const { return alive_; }
  bool empty() const { return alive_ == 0; }
  // Number of front segments through point p.
  int uses(int p) const { return p < static_cast<int>(uses_.size()) ? uses_[p] : 0; }

  // The next base: lowest class, oldest first; -1 if the front is empty. It
  // stays the base until the caller removes it or changes its class: it is
  // re-queued under a fresh stamp so a failed caller cannot lose it.
  int pop_base() {
    for (auto& q : queue_)
      while (!q.empty()) {
        const Entry e = q.front();
        q.pop_front();
        if (segs_[e.seg].alive() && segs_[e.seg].stamp == e.stamp) {
          ++segs_[e.seg].stamp;
          q.push_front({e.seg, segs_[e.seg].stamp});
          return e.seg;
        }
      }
    return -1;
  }
  // Moves s to class cls (and queues it there).
  void set_class(int s, int cls) {
    FrontSegment& fs = segs_[s];
    assert(fs.alive() && cls >= 1);
    fs.cls = cls;
    ++fs.stamp;
    enqueue(s);
  }

  // Ids of the segments whose bounding box meets the query box {lo.., hi..};
  // returns the search work (tree nodes visited).
  long long gather(const double q[2 * D], std::vector<int>& out) const { return tree_.query(q, out); }

  // Every alive segment id (for repair and diagnostics; O(capacity)).
  std::vector<int> alive_segments() const {
    std::vector<int> out;
    for (int s = 0; s < static_cast<int>(segs_.size()); ++s)
      if (segs_[s].alive()) out.push_back(s);
    return out;
  }

 private:
  static std::uint64_t key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  double coord(int p, int k) const {
    if constexpr (std::is_same_v<Points, std::vector<double>>)
      return (*pts_)[static_cast<std::size_t>(D) * p + k];
    else
      return (*pts_)[p][k];
  }
  void insert_box(int s) {
    double box[2 * D];
    for (int k = 0; k < D; ++k) {
      const double u = coord(segs_[s].a, k), v = coord(segs_[s].b, k);
      box[k] = std::min(u, v);
      box[D + k] = std::max(u, v);
    }
    tree_.insert(s, box);
  }
  void rebuild_tree() {
    tree_.reset(lo_, hi_);
    for (int s = 0; s < static_cast<int>(segs_.size()); ++s)
      if (segs_[s].alive()) insert_box(s);
  }
  void enqueue(int s) {
    const FrontSegment& fs = segs_[s];
    if (static_cast<int>(queue_.size()) <= fs.cls) queue_.resize(fs.cls + 1);
    queue_[fs.cls].push_back({s, fs.stamp});
  }

  const Points* pts_ = nullptr;
  double lo_[D] = {}, hi_[D] = {};
  int rebuild_factor_ = 0;
  std::vector<FrontSegment> segs_;
  std::vector<int> free_;
  std::vector<int> uses_;
  std::unordered_map<std::uint64_t, int> by_edge_;
  geom::AdtBoxTree<D> tree_;
  struct Entry {
    int seg, stamp;
  };
  std::vector<std::deque<Entry>> queue_;  // per class (index = class)
  int alive_ = 0;
};

// The plane mesher's front: points in a flat x,y array.
class Front : public SegmentFront<2, std::vector<double>> {
 public:
  using SegmentFront<2, std::vector<double>>::reset;
  void reset(const std::vector<double>* xy, double xmin, double ymin, double xmax, double ymax) {
    const double lo[2] = {xmin, ymin}, hi[2] = {xmax, ymax};
    reset(xy, lo, hi);
  }
};

}  // namespace mg::front2d
