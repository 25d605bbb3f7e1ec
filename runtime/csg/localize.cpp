#include "csg/localize.h"

#include <algorithm>

namespace mg::csg {

namespace {

// Result of localizing a subtree: a decided state, or an index into out.
struct Part {
  Tri state;
  int index;
};

class Localizer {
 public:
  Localizer(const Geometry& g, const std::vector<Node>& in, const Box& box)
      : g_(g), in_(in), box_(box), tests_(g.num_surfaces(), kUnknown) {}

  Part run(int i) {
    const Node& n = in_[i];
    switch (n.kind) {
      case Node::Kind::Primitive: {
        Tri t = test(n.surface);
        if (n.flip) t = tri_not(t);
        if (t != Tri::Maybe) return {t, -1};
        return {Tri::Maybe, emit(n)};
      }
      case Node::Kind::And: {
        // Intersection table: empty dominates, full is neutral.
        Part a = run(n.a);
        if (a.state == Tri::No) return a;
        Part b = run(n.b);
        if (b.state == Tri::No) return b;
        if (a.state == Tri::Yes) return b;
        if (b.state == Tri::Yes) return a;
        return {Tri::Maybe, emit(Node::op(Node::Kind::And, a.index, b.index))};
      }
      case Node::Kind::Or: {
        // Union table: full dominates, empty is neutral.
        Part a = run(n.a);
        if (a.state == Tri::Yes) return a;
        Part b = run(n.b);
        if (b.state == Tri::Yes) return b;
        if (a.state == Tri::No) return b;
        if (b.state == Tri::No) return a;
        return {Tri::Maybe, emit(Node::op(Node::Kind::Or, a.index, b.index))};
      }
      case Node::Kind::Not: {
        Part a = run(n.a);
        if (a.state != Tri::Maybe) return {tri_not(a.state), -1};
        // not(primitive) folds into the primitive's flip.
        Node& c = out[a.index];
        if (c.kind == Node::Kind::Primitive && a.index == static_cast<int>(out.size()) - 1) {
          c.flip = !c.flip;
          return a;
        }
        return {Tri::Maybe, emit(Node::op(Node::Kind::Not, a.index))};
      }
    }
    return {Tri::Maybe, -1};
  }

  std::vector<Node> out;

 private:
  static constexpr signed char kUnknown = -1;

  // Each surface is box-tested once per localization.
  Tri test(int s) {
    if (tests_[s] == kUnknown) tests_[s] = static_cast<signed char>(g_.surface(s).box_test(box_));
    return static_cast<Tri>(tests_[s]);
  }
  int emit(const Node& n) {
    out.push_back(n);
    return static_cast<int>(out.size()) - 1;
  }

  const Geometry& g_;
  const std::vector<Node>& in_;
  Box box_;
  std::vector<signed char> tests_;
};

// Copies the nodes reachable from root into dst (dropping subtrees that
// the simplification discarded); returns the new index of root.
int compact(const std::vector<Node>& src, int root, std::vector<Node>& dst) {
  Node n = src[root];
  if (n.kind != Node::Kind::Primitive) {
    n.a = compact(src, n.a, dst);
    if (n.b >= 0) n.b = compact(src, n.b, dst);
  }
  dst.push_back(n);
  return static_cast<int>(dst.size()) - 1;
}

}  // namespace

std::vector<int> LocalModel::surfaces() const {
  std::vector<int> s;
  if (state != Tri::Maybe) return s;
  for (const Node& n : nodes)
    if (n.kind == Node::Kind::Primitive) s.push_back(n.surface);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

LocalModel localize(const Geometry& g, const std::vector<Node>& nodes, int root, const Box& box) {
  Localizer loc(g, nodes, box);
  Part p = loc.run(root);
  LocalModel m;
  m.state = p.state;
  if (p.state == Tri::Maybe) {
    m.nodes.reserve(loc.out.size());
    m.root = compact(loc.out, p.index, m.nodes);
  }
  return m;
}

LocalModel localize(const Geometry& g, const LocalModel& parent, const Box& box) {
  if (parent.state != Tri::Maybe) return parent;
  return localize(g, parent.nodes, parent.root, box);
}

Tri inside(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x) {
  const Node& n = nodes[root];
  switch (n.kind) {
    case Node::Kind::Primitive: {
      double f = g.surface(n.surface).value(x);
      if (n.flip) f = -f;
      return f < 0 ? Tri::Yes : f > 0 ? Tri::No : Tri::Maybe;
    }
    case Node::Kind::And: return tri_and(inside(g, nodes, n.a, x), inside(g, nodes, n.b, x));
    case Node::Kind::Or: return tri_or(inside(g, nodes, n.a, x), inside(g, nodes, n.b, x));
    case Node::Kind::Not: return tri_not(inside(g, nodes, n.a, x));
  }
  return Tri::Maybe;
}

Tri inside(const Geometry& g, const LocalModel& m, const Vec3& x) {
  if (m.state != Tri::Maybe) return m.state;
  return inside(g, m.nodes, m.root, x);
}

Tri classify(const Geometry& g, int root, const Vec3& x, double eps) {
  return localize(g, g.nodes, root, Box::around(x, eps)).state;
}

}  // namespace mg::csg
