#include "front2d/front.h"

#include <algorithm>

namespace mg::front2d {

void Front::reset(const std::vector<double>* xy, double xmin, double ymin, double xmax,
                  double ymax) {
  xy_ = xy;
  segs_.clear();
  free_.clear();
  uses_.clear();
  by_edge_.clear();
  tree_.reset(xmin, ymin, xmax, ymax);
  queue_.clear();
  alive_ = 0;
}

void Front::box_of(int a, int b, double box[4]) const {
  const double* pa = &(*xy_)[2 * a];
  const double* pb = &(*xy_)[2 * b];
  box[0] = std::min(pa[0], pb[0]);
  box[1] = std::min(pa[1], pb[1]);
  box[2] = std::max(pa[0], pb[0]);
  box[3] = std::max(pa[1], pb[1]);
}

int Front::find(int a, int b) const {
  auto it = by_edge_.find(key(a, b));
  return it == by_edge_.end() ? -1 : it->second;
}

int Front::add_or_cancel(int a, int b) {
  assert(a != b && a >= 0 && b >= 0);
  const int twin = find(b, a);
  if (twin >= 0) {
    remove(twin);
    return -1;
  }
  assert(find(a, b) < 0 && "segment already on the front");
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
  double box[4];
  box_of(a, b, box);
  tree_.insert(s, box);
  ++alive_;
  enqueue(s);
  return s;
}

void Front::remove(int s) {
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

void Front::enqueue(int s) {
  const FrontSegment& fs = segs_[s];
  if (static_cast<int>(queue_.size()) <= fs.cls) queue_.resize(fs.cls + 1);
  queue_[fs.cls].push_back({s, fs.stamp});
}

void Front::set_class(int s, int cls) {
  FrontSegment& fs = segs_[s];
  assert(fs.alive() && cls >= 1);
  fs.cls = cls;
  ++fs.stamp;
  enqueue(s);
}

int Front::pop_base() {
  for (auto& q : queue_) {
    while (!q.empty()) {
      const Entry e = q.front();
      q.pop_front();
      if (segs_[e.seg].alive() && segs_[e.seg].stamp == e.stamp) {
        // Stays the base until the caller removes it or changes its class:
        // re-queue it under a fresh stamp so a failed caller cannot lose it.
        ++segs_[e.seg].stamp;
        q.push_front({e.seg, segs_[e.seg].stamp});
        return e.seg;
      }
    }
  }
  return -1;
}

std::vector<int> Front::alive_segments() const {
  std::vector<int> out;
  for (int s = 0; s < static_cast<int>(segs_.size()); ++s)
    if (segs_[s].alive()) out.push_back(s);
  return out;
}

}  // namespace mg::front2d
