#include "front3d/box_tree3d.h"

#include <algorithm>
#include <cmath>

namespace mg::front3d {

namespace {
constexpr int kMaxDepth = 24;
}

BoxTree3d::BoxTree3d(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  double c[3], r = 0;
  for (int k = 0; k < 3; ++k) {
    c[k] = 0.5 * (lo[k] + hi[k]);
    r = std::max(r, 0.5 * (hi[k] - lo[k]));
  }
  new_node(c, r > 0 ? r * 1.01 : 1.0);
}

int BoxTree3d::new_node(const double* c, double r) {
  Node n;
  for (int k = 0; k < 3; ++k) n.c[k] = c[k];
  n.r = r;
  std::fill(n.child, n.child + 8, -1);
  for (int k = 0; k < 3; ++k) n.lo[k] = 1e300, n.hi[k] = -1e300;
  nodes_.push_back(std::move(n));
  return static_cast<int>(nodes_.size()) - 1;
}

void BoxTree3d::insert(int id, const double* lo, const double* hi) {
  assert(id >= 0 && !contains(id));
  if (id >= static_cast<int>(where_.size())) {
    where_.resize(id + 1);
  }
  Item item;
  item.id = id;
  double ctr[3], ext = 0;
  for (int k = 0; k < 3; ++k) {
    ctr[k] = 0.5 * (lo[k] + hi[k]);
    ext = std::max(ext, hi[k] - lo[k]);
    item.lo[k] = lo[k];
    item.hi[k] = hi[k];
  }
  int node = 0;
  // Descend while the child cell (side r) still holds the box's extent and
  // the centre lies inside this cell (else the loose bounds would not cover).
  // (ext <= 2 rc would also keep the box in the child's loose bounds; the
  // deeper tree made the queries slower.)
  for (int depth = 0; depth < kMaxDepth; ++depth) {
    const Node& n = nodes_[node];
    const double rc = 0.5 * n.r;
    if (ext > rc) break;
    bool inside = true;
    for (int k = 0; k < 3; ++k) inside &= std::abs(ctr[k] - n.c[k]) <= n.r;
    if (!inside) break;
    int oct = 0;
    double cc[3];
    for (int k = 0; k < 3; ++k) {
      const bool up = ctr[k] >= n.c[k];
      oct |= (up ? 1 : 0) << k;
      cc[k] = n.c[k] + (up ? rc : -rc);
    }
    int ch = n.child[oct];
    if (ch < 0) {
      ch = new_node(cc, rc);
      nodes_[node].child[oct] = ch;
    }
    node = ch;
  }
  Node& n = nodes_[node];
  where_[id] = {node, static_cast<int>(n.items.size())};
  n.items.push_back(item);
  for (int k = 0; k < 3; ++k) n.lo[k] = std::min(n.lo[k], lo[k]), n.hi[k] = std::max(n.hi[k], hi[k]);
  ++count_;
}

void BoxTree3d::remove(int id) {
  assert(contains(id));
  Where w = where_[id];
  auto& items = nodes_[w.node].items;
  const Item last = items.back();
  items[w.slot] = last;
  where_[last.id].slot = w.slot;
  items.pop_back();
  if (items.empty()) {  // the items' box only grows while items remain
    Node& n = nodes_[w.node];
    for (int k = 0; k < 3; ++k) n.lo[k] = 1e300, n.hi[k] = -1e300;
  }
  where_[id] = {};
  --count_;
}

long long BoxTree3d::query(const double* lo, const double* hi, std::vector<int>& out) const {
  long long visited = 0;
  int stack[8 * kMaxDepth + 16];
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
    if (scan)
      for (const Item& it : n.items) {
        // Branch-free: all six comparisons (most items near the query meet it).
        const bool hit = (it.lo[0] <= hi[0]) & (lo[0] <= it.hi[0]) & (it.lo[1] <= hi[1]) &
                         (lo[1] <= it.hi[1]) & (it.lo[2] <= hi[2]) & (lo[2] <= it.hi[2]);
        if (hit) out.push_back(it.id);
      }
    for (int ch : n.child)
      if (ch >= 0) stack[top++] = ch;
  }
  return visited;
}

}  // namespace mg::front3d
