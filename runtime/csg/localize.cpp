#include "csg/localize.h"

#include <algorithm>

#include "csg/dag_eval.h"

namespace mg::csg {

namespace {

// Result of localizing a subtree: a decided state, or an index into out.
struct Part {
  Tri state;
  int index;
};

// Scratch of the localisations on this thread (localize never nests).
thread_local StampedTable<Tri> tl_tests;  // per surface: its box test
thread_local StampedTable<Part> tl_memo;  // per input node: its result

class Localizer {
 public:
  Localizer(const Geometry& g, const std::vector<Node>& in, const Box& box)
      : g_(g), in_(in), box_(box), tests_(tl_tests), memo_(tl_memo) {
    tests_.begin(g.num_surfaces());
    memo_.begin(in.size());
  }

  // Each input node is simplified once; a node shared by several parents
  // (the tree is a DAG) gives one shared output node, so the work and the
  // output are linear in the number of nodes, not in the number of paths.
  Part run(int i) {
    if (memo_.has(i)) return memo_[i];
    ++dag_node_visits();
    const Part p = simplify(i);
    memo_.set(i, p);
    return p;
  }

  std::vector<Node> out;

 private:

  Part simplify(int i) {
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
        // not(primitive) folds into the primitive's flip: a new primitive
        // (out[a.index] may be shared with other parents).
        const Node& c = out[a.index];
        if (c.kind == Node::Kind::Primitive) return {Tri::Maybe, emit(Node::primitive(c.surface, !c.flip))};
        return {Tri::Maybe, emit(Node::op(Node::Kind::Not, a.index))};
      }
    }
    return {Tri::Maybe, -1};
  }

  // Each surface is box-tested once per localization.
  Tri test(int s) {
    if (!tests_.has(s)) tests_.set(s, g_.surface(s).box_test(box_));
    return tests_[s];
  }
  int emit(const Node& n) {
    out.push_back(n);
    return static_cast<int>(out.size()) - 1;
  }

  const Geometry& g_;
  const std::vector<Node>& in_;
  Box box_;
  StampedTable<Tri>& tests_;
  StampedTable<Part>& memo_;
};

// Copies the nodes reachable from root into dst (dropping subtrees that
// the simplification discarded), children before parents, each shared node
// once (moved[i]: its index in dst, or -1); returns the new index of root.
int compact(const std::vector<Node>& src, int root, std::vector<Node>& dst, std::vector<int>& moved) {
  if (moved[root] >= 0) return moved[root];
  Node n = src[root];
  if (n.kind != Node::Kind::Primitive) {
    n.a = compact(src, n.a, dst, moved);
    if (n.b >= 0) n.b = compact(src, n.b, dst, moved);
  }
  dst.push_back(n);
  return moved[root] = static_cast<int>(dst.size()) - 1;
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
    std::vector<int> moved(loc.out.size(), -1);
    m.root = compact(loc.out, p.index, m.nodes, moved);
  }
  return m;
}

LocalModel localize(const Geometry& g, const LocalModel& parent, const Box& box) {
  if (parent.state != Tri::Maybe) return parent;
  return localize(g, parent.nodes, parent.root, box);
}

Tri inside(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x) {
  return inside_dag(g, nodes, root, x);
}

Tri inside(const Geometry& g, const LocalModel& m, const Vec3& x) {
  if (m.state != Tri::Maybe) return m.state;
  return inside(g, m.nodes, m.root, x);
}

Tri classify(const Geometry& g, int root, const Vec3& x, double eps) {
  return localize(g, g.nodes, root, Box::around(x, eps)).state;
}

}  // namespace mg::csg
