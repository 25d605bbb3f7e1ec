// The 3D advancing front (paper, section 5.1, in three dimensions): a set of
// oriented triangles, each with the domain on its normal's side, a quality
// class, and a queue per class (lowest class first; within a class oldest
// first, or newest first when depth-first).
// A hash on the sorted vertex triple and its orientation finds a face and
// its reverse in O(1): adding a face whose reverse is in the front cancels
// both (the two fronts met there). A face and its reverse may both be in
// the front (add_keeping_reverse: the two sides of a sheet's triangle, a
// surface tlo inside the domain).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "mesh/mesh.h"

namespace mg::front3d {

struct FrontFace {
  std::array<Index, 3> v;
  int cls = 1;
  bool alive = false;
};

class Front {
 public:
  enum class Add { Added, Cancelled, Duplicate };

  // Adds (a,b,c) in class cls; if (a,c,b) (any rotation) is in the front it
  // is removed instead (Cancelled, *id = the removed face). Duplicate: the
  // same oriented face is already there (nothing changes).
  Add add(Index a, Index b, Index c, int cls, int* id = nullptr);
  // Adds (a,b,c) whether or not its reverse is in the front (Added, or
  // Duplicate as above).
  Add add_keeping_reverse(Index a, Index b, Index c, int cls, int* id = nullptr);
  void remove(int f);
  // The face (a,b,c) with this orientation (any rotation), or -1.
  int find(Index a, Index b, Index c) const;
  // The face on the same vertices with the opposite orientation, or -1.
  int find_reverse(Index a, Index b, Index c) const { return find(a, c, b); }

  // Lowest class, then oldest (newest if depth_first); -1 if the front is empty.
  int pop();
  // Within a class, newest face first (a stack) instead of oldest first
  // (a queue): see VolumeOptions::depth_first_in_shell.
  void set_depth_first(bool on) { depth_first_ = on; }
  // Puts an alive face back at the end of its class's queue.
  void requeue(int f, int cls);

  const FrontFace& face(int f) const { return faces_[static_cast<size_t>(f)]; }
  int num_slots() const { return static_cast<int>(faces_.size()); }
  int size() const { return alive_; }

 private:
  struct Key {
    Index a, b, c;
    bool odd;  // the parity of the permutation that sorts the face's (a,b,c)
    bool operator==(const Key& o) const { return a == o.a && b == o.b && c == o.c && odd == o.odd; }
    Key reversed() const { return {a, b, c, !odd}; }
  };
  // Sorted triple with the parity of the permutation that sorts (a,b,c).
  static Key sorted(Index a, Index b, Index c);
  Add insert_face(const Key& k, Index a, Index b, Index c, int cls, int* id);

  // The faces by sorted triple: open addressing, linear probing, deletion by
  // backward shift (no tombstones), load at most a half. One probe is
  // usually one cache line, where a node-based map took two or three misses
  // on large fronts (issue 8).
  struct Slot {
    Key key{-1, -1, -1, false};
    int face = -1;  // -1: empty
  };
  size_t home(const Key& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.a);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.b);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.c);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.odd);
    h *= 0x9E3779B97F4A7C15ull;
    return static_cast<size_t>(h >> 32) & (slots_.size() - 1);
  }
  // The slot holding k, or the empty slot where it would go.
  size_t probe(const Key& k) const {
    size_t i = home(k);
    while (slots_[i].face >= 0 && !(slots_[i].key == k)) i = (i + 1) & (slots_.size() - 1);
    return i;
  }
  void insert_key(const Key& k, int face);
  void erase_key(const Key& k);

  std::vector<FrontFace> faces_;
  std::vector<int> free_;
  std::vector<Slot> slots_ = std::vector<Slot>(64);
  size_t used_ = 0;
  std::vector<std::deque<int>> queue_;  // per class
  std::vector<std::uint32_t> stamp_;    // per face slot: bumped on reuse / requeue
  std::vector<std::deque<std::uint32_t>> qstamp_;
  int alive_ = 0;
  int lowest_ = 1;
  bool depth_first_ = false;
};

}  // namespace mg::front3d
