#include "front3d/front3d.h"

#include <algorithm>
#include <cassert>

namespace mg::front3d {

Front::Key Front::sorted(Index a, Index b, Index c, bool* odd) {
  bool o = false;
  if (a > b) { std::swap(a, b); o = !o; }
  if (b > c) { std::swap(b, c); o = !o; }
  if (a > b) { std::swap(a, b); o = !o; }
  *odd = o;
  return {a, b, c};
}

int Front::find(Index a, Index b, Index c) const {
  bool odd;
  auto it = by_key_.find(sorted(a, b, c, &odd));
  if (it == by_key_.end()) return -1;
  const FrontFace& f = faces_[static_cast<size_t>(it->second)];
  bool fodd;
  sorted(f.v[0], f.v[1], f.v[2], &fodd);
  return fodd == odd ? it->second : -1;
}

Front::Add Front::add(Index a, Index b, Index c, int cls, int* id) {
  bool odd;
  const Key k = sorted(a, b, c, &odd);
  auto it = by_key_.find(k);
  if (it != by_key_.end()) {
    const int g = it->second;
    const FrontFace& f = faces_[static_cast<size_t>(g)];
    bool fodd;
    sorted(f.v[0], f.v[1], f.v[2], &fodd);
    if (fodd == odd) {
      if (id) *id = g;
      return Add::Duplicate;
    }
    remove(g);
    if (id) *id = g;
    return Add::Cancelled;
  }
  int f;
  if (!free_.empty()) {
    f = free_.back();
    free_.pop_back();
  } else {
    f = static_cast<int>(faces_.size());
    faces_.emplace_back();
    stamp_.push_back(0);
  }
  faces_[f] = {{a, b, c}, cls, true};
  by_key_.emplace(k, f);
  ++alive_;
  requeue(f, cls);
  if (id) *id = f;
  return Add::Added;
}

void Front::remove(int f) {
  FrontFace& ff = faces_[static_cast<size_t>(f)];
  assert(ff.alive);
  bool odd;
  by_key_.erase(sorted(ff.v[0], ff.v[1], ff.v[2], &odd));
  ff.alive = false;
  ++stamp_[f];  // invalidates its queue entry
  free_.push_back(f);
  --alive_;
}

void Front::requeue(int f, int cls) {
  assert(faces_[f].alive && cls >= 1);
  faces_[f].cls = cls;
  ++stamp_[f];
  if (static_cast<int>(queue_.size()) <= cls) {
    queue_.resize(cls + 1);
    qstamp_.resize(cls + 1);
  }
  queue_[cls].push_back(f);
  qstamp_[cls].push_back(stamp_[f]);
  lowest_ = std::min(lowest_, cls);
}

int Front::pop() {
  if (alive_ == 0) return -1;
  for (int c = std::max(lowest_, 1); c < static_cast<int>(queue_.size()); ++c) {
    auto& q = queue_[c];
    auto& s = qstamp_[c];
    while (!q.empty()) {
      const int f = q.front();
      const std::uint32_t st = s.front();
      q.pop_front();
      s.pop_front();
      if (faces_[f].alive && stamp_[f] == st) {
        lowest_ = c;
        ++stamp_[f];  // out of the queue until requeued
        return f;
      }
    }
  }
  return -1;
}

}  // namespace mg::front3d
