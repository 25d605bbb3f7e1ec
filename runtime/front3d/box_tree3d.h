// A loose octree of axis-aligned boxes (the 3D front's search tree, paper
// section 5.1: "get environment" must not scan the front). Each item sits in
// the deepest node whose cell contains its box centre and whose cell is at
// least as large as the box; a node's loose bounds are its cell doubled, so a
// query visits only nodes whose loose bounds meet the query box: O(log n +
// k) for a front of well-shaped faces. A node also keeps the box of its own
// items, tested before they are scanned.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mg::front3d {

class BoxTree3d {
 public:
  // lo/hi: the region the items live in (items outside go to the root).
  BoxTree3d(const std::array<double, 3>& lo, const std::array<double, 3>& hi);

  // An item: a triangle's corners and vertex ids, its box derived from the
  // corners (the front step reads a face's geometry from here, next to the
  // box it just tested, instead of chasing the face and its points through
  // the mesh: issue 8, those cache misses were a third of the front's time).
  // A plain box is stored as the "triangle" (lo, hi, hi): the same box.
  struct Item {
    double x[9];            // corners
    std::int32_t v[3];      // vertex ids (triangles; -1 for plain boxes)
    int id;
    // (Two-argument min and max: the same values as the list forms, without
    // their loops in the step's hot path.)
    double lo(int k) const { return std::min(std::min(x[k], x[3 + k]), x[6 + k]); }
    double hi(int k) const { return std::max(std::max(x[k], x[3 + k]), x[6 + k]); }
  };

  // Inserts item id (>= 0, ids need not be dense but index a vector) with box.
  void insert(int id, const double* lo, const double* hi);
  // Inserts triangle id with vertex ids v and corners x (9 doubles, the
  // corners in order); its box is theirs.
  void insert_triangle(int id, const std::int32_t* v, const double* x);
  void remove(int id);
  bool contains(int id) const {
    return id >= 0 && id < static_cast<int>(where_.size()) && where_[id].node >= 0;
  }
  // Appends the ids whose boxes meet [lo, hi] (closed) to out; returns the
  // number of nodes visited.
  long long query(const double* lo, const double* hi, std::vector<int>& out) const;
  // Calls visit(const Item&) for each item whose box meets [lo, hi], in the
  // order query() appends them; returns the number of nodes visited.
  template <class Visit>
  long long visit(const double* lo, const double* hi, Visit&& visit) const;
  int size() const { return count_; }

 private:
  static constexpr int kMaxDepth = 24;
  struct Node {
    double c[3];
    double r;                 // half the cell's side
    int child[8];             // -1: none
    std::vector<Item> items;
    // The items' boxes, as floats rounded outward, in item order: the scan
    // reads these 24 bytes an item, and the item (88 bytes) only on a hit
    // (most items scanned miss the query).
    std::vector<float> fbox;  // 6 per item: lo xyz, hi xyz
    double lo[3], hi[3];      // a box holding its items' boxes (empty: lo > hi)
  };
  struct Where {
    int node = -1, slot = -1;
  };
  std::vector<Node> nodes_;
  std::vector<Where> where_;
  int count_ = 0;
  int new_node(const double* c, double r);
  void insert_item(const Item& item);
  // The nearest float at most / at least x (for huge |x|, +-FLT_MAX or inf).
  static float float_below(double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -HUGE_VALF) : f;
  }
  static float float_above(double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, HUGE_VALF) : f;
  }
};

template <class Visit>
long long BoxTree3d::visit(const double* lo, const double* hi, Visit&& visit) const {
  constexpr int kStack = 8 * kMaxDepth + 16;  // at most 7 siblings wait per level
  float flo[3], fhi[3];
  for (int k = 0; k < 3; ++k) flo[k] = float_below(lo[k]), fhi[k] = float_above(hi[k]);
#if defined(__SSE2__)
  const __m128 qhi = _mm_setr_ps(fhi[0], fhi[1], fhi[2], HUGE_VALF);
  const __m128 qlo = _mm_setr_ps(-HUGE_VALF, flo[0], flo[1], flo[2]);
  const __m128d dlo = _mm_loadu_pd(lo), dhi = _mm_loadu_pd(hi);
#endif
  long long visited = 0;
  int stack[kStack];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    ++visited;
    bool meets = true;
    // Loose bounds: the cell doubled (centre +- 2r); the root also holds
    // items outside its cell, so it is always visited.
    if (&n != &nodes_[0])
      for (int k = 0; k < 3 && meets; ++k)
        meets = n.c[k] - 2 * n.r <= hi[k] && lo[k] <= n.c[k] + 2 * n.r;
    if (!meets) continue;
    bool scan = !n.items.empty();
    for (int k = 0; k < 3 && scan; ++k) scan = n.lo[k] <= hi[k] && lo[k] <= n.hi[k];
    if (scan) {
      const float* b = n.fbox.data();
      const size_t count = n.items.size();
      for (size_t i = 0; i < count; ++i, b += 6) {
        // Branch-free: all six comparisons. Float boxes are rounded outward,
        // the query too, so this keeps every item the exact test keeps.
#if defined(__SSE2__)
        // The same six comparisons, four at a time: (lo xyz, hi x) against
        // (query hi xyz, inf) and (query lo xyz) against (hi xyz), the
        // spare lanes true (the scan was most of a small model's gather).
        const __m128 c1 = _mm_cmple_ps(_mm_loadu_ps(b), qhi);
        const __m128 c2 = _mm_cmple_ps(qlo, _mm_loadu_ps(b + 2));
        if (_mm_movemask_ps(_mm_and_ps(c1, c2)) != 15) continue;
#else
        const bool may = (b[0] <= fhi[0]) & (flo[0] <= b[3]) & (b[1] <= fhi[1]) &
                         (flo[1] <= b[4]) & (b[2] <= fhi[2]) & (flo[2] <= b[5]);
        if (!may) continue;
#endif
        const Item& it = n.items[i];
#if defined(__SSE2__)
        // The exact test, x and y in two lanes (minpd and maxpd give the
        // same values as min and max up to the sign of a zero, which no
        // comparison sees).
        const __m128d p0 = _mm_loadu_pd(it.x), p1 = _mm_loadu_pd(it.x + 3), p2 = _mm_loadu_pd(it.x + 6);
        const __m128d ilo = _mm_min_pd(_mm_min_pd(p0, p1), p2), ihi = _mm_max_pd(_mm_max_pd(p0, p1), p2);
        if ((_mm_movemask_pd(_mm_and_pd(_mm_cmple_pd(ilo, dhi), _mm_cmple_pd(dlo, ihi))) == 3) &
            (it.lo(2) <= hi[2]) & (lo[2] <= it.hi(2)))
          visit(it);
#else
        if ((it.lo(0) <= hi[0]) & (lo[0] <= it.hi(0)) & (it.lo(1) <= hi[1]) &
            (lo[1] <= it.hi(1)) & (it.lo(2) <= hi[2]) & (lo[2] <= it.hi(2)))
          visit(it);
#endif
      }
    }
    for (int ch : n.child)
      if (ch >= 0) stack[top++] = ch;
  }
  return visited;
}

}  // namespace mg::front3d
