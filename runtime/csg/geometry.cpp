#include "csg/geometry.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <unordered_set>

namespace mg::csg {

int Geometry::add_surface(std::unique_ptr<Surface> s, bool* flipped) {
  *flipped = false;
  for (int i = 0; i < num_surfaces(); ++i) {
    int same = same_surface(*surfaces_[i], *s);
    if (same != 0) {
      *flipped = same < 0;
      return i;
    }
  }
  surfaces_.push_back(std::move(s));
  surface_bc.push_back(-1);
  return num_surfaces() - 1;
}

Tri Geometry::inside(int root, const Vec3& x) const {
  const Node& n = node(root);
  switch (n.kind) {
    case Node::Kind::Primitive: {
      double f = surface(n.surface).value(x);
      if (n.flip) f = -f;
      return f < 0 ? Tri::Yes : f > 0 ? Tri::No : Tri::Maybe;
    }
    case Node::Kind::And: return tri_and(inside(n.a, x), inside(n.b, x));
    case Node::Kind::Or: return tri_or(inside(n.a, x), inside(n.b, x));
    case Node::Kind::Not: return tri_not(inside(n.a, x));
  }
  return Tri::Maybe;
}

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
  const Node& n = node(root);
  switch (n.kind) {
    case Node::Kind::Primitive:
      return n.flip ? all : surface(n.surface).bounding_box();
    case Node::Kind::And: {
      Box a = interval_bbox(n.a), b = interval_bbox(n.b);
      Box r;
      r.lo = a.lo.cwiseMax(b.lo);
      r.hi = a.hi.cwiseMin(b.hi);
      return r;  // may be inverted (empty); callers check
    }
    case Node::Kind::Or: {
      Box a = interval_bbox(n.a), b = interval_bbox(n.b);
      auto empty = [](const Box& x) { return (x.lo.array() > x.hi.array()).any(); };
      if (empty(a)) return b;
      if (empty(b)) return a;
      Box r;
      r.lo = a.lo.cwiseMin(b.lo);
      r.hi = a.hi.cwiseMax(b.hi);
      return r;
    }
    case Node::Kind::Not:
      return all;
  }
  return all;
}

}  // namespace mg::csg
