#include "front3d/box_tree3d.h"

#include <algorithm>
#include <cmath>

namespace mg::front3d {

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
  Item item;
  item.id = id;
  for (int k = 0; k < 3; ++k) item.x[k] = lo[k], item.x[3 + k] = hi[k], item.x[6 + k] = hi[k];
  std::fill(item.v, item.v + 3, -1);
  insert_item(item);
}

void BoxTree3d::insert_triangle(int id, const std::int32_t* v, const double* x) {
  Item item;
  item.id = id;
  std::copy(x, x + 9, item.x);
  std::copy(v, v + 3, item.v);
  insert_item(item);
}

void BoxTree3d::insert_item(const Item& item) {
  const int id = item.id;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = item.lo(k), hi[k] = item.hi(k);
  assert(id >= 0 && !contains(id));
  if (id >= static_cast<int>(where_.size())) {
    where_.resize(id + 1);
  }
  double ctr[3], ext = 0;
  for (int k = 0; k < 3; ++k) {
    ctr[k] = 0.5 * (lo[k] + hi[k]);
    ext = std::max(ext, hi[k] - lo[k]);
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
  for (int k = 0; k < 3; ++k) n.fbox.push_back(float_below(lo[k]));
  for (int k = 0; k < 3; ++k) n.fbox.push_back(float_above(hi[k]));
  for (int k = 0; k < 3; ++k) n.lo[k] = std::min(n.lo[k], lo[k]), n.hi[k] = std::max(n.hi[k], hi[k]);
  ++count_;
}

void BoxTree3d::remove(int id) {
  assert(contains(id));
  Where w = where_[id];
  auto& items = nodes_[w.node].items;
  auto& fbox = nodes_[w.node].fbox;
  const Item last = items.back();
  items[w.slot] = last;
  std::copy(fbox.end() - 6, fbox.end(), fbox.begin() + 6 * static_cast<long>(w.slot));
  fbox.resize(fbox.size() - 6);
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
  return visit(lo, hi, [&](const Item& it) { out.push_back(it.id); });
}

}  // namespace mg::front3d
