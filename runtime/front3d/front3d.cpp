#include "front3d/front3d.h"

#include <algorithm>
#include <cassert>

namespace mg::front3d {

Front::Key Front::sorted(Index a, Index b, Index c) {
  bool o = false;
  if (a > b) { std::swap(a, b); o = !o; }
  if (b > c) { std::swap(b, c); o = !o; }
  if (a > b) { std::swap(a, b); o = !o; }
  return {a, b, c, o};
}

void Front::insert_key(const Key& k, int face) {
  if (2 * (used_ + 1) > slots_.size()) {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.face >= 0) slots_[probe(s.key)] = s;
  }
  const size_t i = probe(k);
  assert(slots_[i].face < 0);
  slots_[i] = {k, face};
  ++used_;
}

void Front::erase_key(const Key& k) {
  const size_t mask = slots_.size() - 1;
  size_t i = probe(k);
  assert(slots_[i].face >= 0);
  // Backward shift: pull later entries of the run into the hole when their
  // home does not lie cyclically in (hole, their slot].
  for (size_t j = (i + 1) & mask; slots_[j].face >= 0; j = (j + 1) & mask) {
    const size_t h = home(slots_[j].key);
    const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
    if (stays) continue;
    slots_[i] = slots_[j];
    i = j;
  }
  slots_[i] = Slot{};
  --used_;
}

int Front::find(Index a, Index b, Index c) const {
  return slots_[probe(sorted(a, b, c))].face;
}

Front::Add Front::add(Index a, Index b, Index c, int cls, int* id) {
  const Key k = sorted(a, b, c);
  const int g = slots_[probe(k.reversed())].face;
  if (g >= 0) {
    remove(g);
    if (id) *id = g;
    return Add::Cancelled;
  }
  return insert_face(k, a, b, c, cls, id);
}

Front::Add Front::add_keeping_reverse(Index a, Index b, Index c, int cls, int* id) {
  return insert_face(sorted(a, b, c), a, b, c, cls, id);
}

Front::Add Front::insert_face(const Key& k, Index a, Index b, Index c, int cls, int* id) {
  const int same = slots_[probe(k)].face;
  if (same >= 0) {
    if (id) *id = same;
    return Add::Duplicate;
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
  insert_key(k, f);
  ++alive_;
  requeue(f, cls);
  if (id) *id = f;
  return Add::Added;
}

void Front::remove(int f) {
  FrontFace& ff = faces_[static_cast<size_t>(f)];
  assert(ff.alive);
  erase_key(sorted(ff.v[0], ff.v[1], ff.v[2]));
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
      int f;
      std::uint32_t st;
      if (depth_first_) {
        f = q.back(), st = s.back();
        q.pop_back(), s.pop_back();
      } else {
        f = q.front(), st = s.front();
        q.pop_front(), s.pop_front();
      }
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
