// The grown star's working sets (cavity_fill.cpp): the cavity boundary as a
// hash table of oriented faces keyed by their sorted triple, and the meshed
// tets behind a face, found once per fill. Both replace std::map / repeated
// walks through the tets at a point, which were most of the time of the
// random sweep's two-domain models (issue 19: seed 55, a ball in a box,
// tries ~800 apexes on one component and grows each by up to 256 tets).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace mg::front3d {

// A face of the cavity boundary: its key (sorted vertices), the face as
// oriented (normal into the cavity), and its cone tet's quality towards the
// apex once evaluated (cavity_fill.cpp: -1 not positive, a large value for
// a face through the apex, NaN not yet evaluated).
struct CavityFace {
  std::array<Index, 3> key;
  std::array<Index, 3> f;
  double q;
};

// (std::array's == is a call to memcmp, a tenth of the growth's time.)
inline bool same_key(const std::array<Index, 3>& a, const std::array<Index, 3>& b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}
inline bool key_less(const std::array<Index, 3>& a, const std::array<Index, 3>& b) {
  return a[0] != b[0] ? a[0] < b[0] : a[1] != b[1] ? a[1] < b[1] : a[2] < b[2];
}

inline std::uint64_t hash3(const std::array<Index, 3>& k) {
  std::uint64_t h = static_cast<std::uint32_t>(k[0]);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k[1]);
  h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k[2]);
  return h ^ (h >> 29);
}

// Open addressing with linear probing and backward-shift deletion; at most
// half full. Iteration order is the slots' (callers sort where order
// matters).
class CavityTable {
 public:
  void clear() {
    if (slots_.empty()) slots_.resize(64);
    for (Slot& s : slots_) s.used = false;
    size_ = 0;
  }
  size_t size() const { return size_; }
  CavityFace* find(const std::array<Index, 3>& key) {
    if (slots_.empty()) return nullptr;
    for (size_t i = hash3(key) & mask();; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (!s.used) return nullptr;
      if (same_key(s.face.key, key)) return &s.face;
    }
  }
  // The key must not be in the table.
  void insert(const CavityFace& face) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    place(face);
    ++size_;
  }
  void erase(CavityFace* face) {
    size_t i = static_cast<size_t>(reinterpret_cast<Slot*>(face) - slots_.data());
    slots_[i].used = false;
    --size_;
    // Backward shift: move later entries of the run into the hole when
    // their home slot does not lie cyclically in (hole, their slot].
    for (size_t j = (i + 1) & mask(); slots_[j].used; j = (j + 1) & mask()) {
      const size_t home = hash3(slots_[j].face.key) & mask();
      const bool stays = i <= j ? (i < home && home <= j) : (i < home || home <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      slots_[j].used = false;
      i = j;
    }
  }
  template <class F>
  void for_each(F&& f) {
    for (Slot& s : slots_)
      if (s.used) f(s.face);
  }

 private:
  struct Slot {
    CavityFace face;  // first: erase() maps the face back to its slot
    bool used = false;
  };
  size_t mask() const { return slots_.size() - 1; }
  void place(const CavityFace& face) {
    size_t i = hash3(face.key) & mask();
    while (slots_[i].used) i = (i + 1) & mask();
    slots_[i].face = face;
    slots_[i].used = true;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
    for (const Slot& s : old)
      if (s.used) place(s.face);
  }
  std::vector<Slot> slots_;
  size_t size_ = 0;
};

}  // namespace mg::front3d
