#include "csg/geometry.h"

#include "csg/dag_eval.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_set>

namespace mg::csg {

namespace {

// same_surface's default tolerance (add_surface keeps its semantics).
constexpr double kSameTol = 1e-10;
// Cell size of the coefficient hash: a power of two, so that 0 and the
// common binary fractions (+-1, 0.5) sit at cell centres and a coefficient
// within kSameTol of them never straddles a cell boundary.
constexpr double kCell = 1.0 / (1 << 20);

// Coefficients usable as a hash key: finite and of moderate size (the
// quadrics are scaled to max |c| = 1).
bool indexable(const std::array<double, 10>& q) {
  for (double v : q)
    if (!(std::abs(v) <= 1e6)) return false;
  return true;
}

}  // namespace

int Geometry::add_surface(std::unique_ptr<Surface> s, bool* flipped) {
  *flipped = false;
  // The first stored surface that same_surface matches, as a scan over all
  // of them in order would find: candidates from the cells within the
  // tolerance of q (same inside) and of -q (swapped inside), and all
  // unindexed surfaces; the smallest matching index wins.
  int best = -1, best_same = 0;
  auto consider = [&](int i) {
    if (best >= 0 && i >= best) return;
    const int same = same_surface(*surfaces_[i], *s, kSameTol);
    if (same != 0) best = i, best_same = same;
  };
  const bool quadric = s->is_quadric();
  const std::array<double, 10> q = quadric ? s->quadric() : std::array<double, 10>{};
  const bool keyed = quadric && indexable(q);
  if (keyed) {
    for (const double sign : {1.0, -1.0}) {
      // per coefficient the one or two cells within 2 kSameTol (margin for
      // the rounding of the division), all combinations
      std::array<std::int64_t, 10> first, count;
      for (int k = 0; k < 10; ++k) {
        const double v = sign * q[k];
        first[k] = std::llround((v - 2 * kSameTol) / kCell);
        count[k] = std::llround((v + 2 * kSameTol) / kCell) - first[k] + 1;
      }
      CellKey key;
      std::array<std::int64_t, 10> digit{};
      for (;;) {
        for (int k = 0; k < 10; ++k) key[k] = first[k] + digit[k];
        auto it = quadric_cells_.find(key);
        if (it != quadric_cells_.end())
          for (int i : it->second) consider(i);
        int k = 0;
        while (k < 10 && ++digit[k] == count[k]) digit[k++] = 0;
        if (k == 10) break;
      }
    }
  }
  for (int i : unindexed_) consider(i);
  if (best >= 0) {
    *flipped = best_same < 0;
    return best;
  }
  const int index = num_surfaces();
  if (keyed) {
    CellKey key;
    for (int k = 0; k < 10; ++k) key[k] = std::llround(q[k] / kCell);
    quadric_cells_[key].push_back(index);
  } else {
    unindexed_.push_back(index);
  }
  surfaces_.push_back(std::move(s));
  surface_bc.push_back(-1);
  surface_bcname.emplace_back();
  surface_bcname_loc.emplace_back();
  return index;
}

Geometry::FaceBc Geometry::face_bc(int surface, int domain_in, int domain_out) const {
  FaceBc r;
  const size_t s = static_cast<size_t>(surface);
  r.bc = s < surface_bc.size() && surface_bc[s] >= 0 ? surface_bc[s] : surface + 1;
  if (s < surface_bcname.size()) {
    r.name = surface_bcname[s];
    r.name_loc = surface_bcname_loc[s];
  }
  for (const BcChange& c : bc_changes) {
    if (c.domain != domain_in && c.domain != domain_out) continue;
    if (!std::binary_search(c.surfaces.begin(), c.surfaces.end(), surface)) continue;
    if (c.bc) {
      r.bc = *c.bc;
    } else {
      r.name = c.name;
      r.name_loc = c.loc;
    }
  }
  return r;
}

Box Geometry::objects_box() const {
  Box b;
  bool first = true;
  for (int k = 0; k < num_point_objects(); ++k) {
    const Box& o = point_object(k).bbox;
    if (first) b = o, first = false;
    else b = Box(b.lo.cwiseMin(o.lo), b.hi.cwiseMax(o.hi));
  }
  return b;
}

Tri Geometry::inside(int root, const Vec3& x) const { return inside_dag(*this, nodes, root, x); }

std::vector<int> Geometry::surfaces_of(int root) const {
  std::vector<int> out;
  std::unordered_set<int> seen;  // shared subtrees once (the tree is a DAG)
  std::function<void(int)> walk = [&](int i) {
    if (!seen.insert(i).second) return;
    const Node& n = node(i);
    if (n.kind == Node::Kind::Primitive) {
      out.push_back(n.surface);
      return;
    }
    if (n.kind == Node::Kind::Revolution) {
      for (int s : revolutions[size_t(n.surface)].surface) out.push_back(s);
      return;
    }
    walk(n.a);
    if (n.b >= 0) walk(n.b);
  };
  walk(root);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Box Geometry::interval_bbox(int root) const {
  const double inf = std::numeric_limits<double>::infinity();
  const Box all(Vec3::Constant(-inf), Vec3::Constant(inf));
  // memo per node: shared subtrees are evaluated once (the recursion depth
  // is bounded by the parser's limit on the height of a solid)
  std::unordered_map<int, Box> memo;
  std::function<Box(int)> eval = [&](int i) -> Box {
    if (auto it = memo.find(i); it != memo.end()) return it->second;
    const Node& n = node(i);
    Box r = all;
    switch (n.kind) {
      case Node::Kind::Primitive:
        r = n.flip ? all : surface(n.surface).bounding_box();
        break;
      case Node::Kind::And: {
        const Box a = eval(n.a), b = eval(n.b);
        r.lo = a.lo.cwiseMax(b.lo);
        r.hi = a.hi.cwiseMin(b.hi);
        break;  // may be inverted (empty); callers check
      }
      case Node::Kind::Or: {
        const Box a = eval(n.a), b = eval(n.b);
        auto empty = [](const Box& x) { return (x.lo.array() > x.hi.array()).any(); };
        if (empty(a)) r = b;
        else if (empty(b)) r = a;
        else {
          r.lo = a.lo.cwiseMin(b.lo);
          r.hi = a.hi.cwiseMax(b.hi);
        }
        break;
      }
      case Node::Kind::Not:
        r = all;
        break;
      case Node::Kind::Revolution:
        r = revolutions[size_t(n.surface)].bounding_box();
        break;
    }
    memo.emplace(i, r);
    return r;
  };
  return eval(root);
}

}  // namespace mg::csg
