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
  std::vector<int> active;                   // the output's active segments
  const std::vector<int>* in_active_ = nullptr;  // the input's, if a local model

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
      case Node::Kind::Revolution: return revolution(n);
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

  // A revolution is decided in the box if none of its segments may meet
  // the box's image in the half plane (then one point tells); else it
  // stays, its surfaces those of the segments (and a Slide's caps) that
  // may meet it. A local model's node lists its active segments, so a
  // sub-box tests only those.
  Part revolution(const Node& n) {
    const Revolution& rv = g_.revolutions[size_t(n.surface)];
    const Rect2 r = rv.rect(box_);
    const int at = static_cast<int>(active.size());
    auto test_segment = [&](int k) {
      const bool tested = size_t(k) < rv.box_tested.size() && rv.box_tested[size_t(k)];
      if (rv.may_meet(size_t(k), box_, r) && (!tested || test(rv.surface[size_t(k)]) == Tri::Maybe)) {
        active.push_back(k);
        active.push_back(rv.surface[size_t(k)]);
      }
    };
    if (n.a >= 0 && in_active_) {
      for (int j = 0; j < n.b; ++j) test_segment((*in_active_)[size_t(n.a + 2 * j)]);
    } else {
      for (int k = 0; k < static_cast<int>(rv.surface.size()); ++k) test_segment(k);
    }
    const int count = (static_cast<int>(active.size()) - at) / 2;
    if (count == 0) {
      const Tri t = rv.inside(box_.center());
      // No segment meets the box, so its centre is off the curve.
      return {t == Tri::Yes ? Tri::Yes : Tri::No, -1};
    }
    return {Tri::Maybe, emit(Node::revolution(n.surface, at, count))};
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
  if (n.kind != Node::Kind::Primitive && n.kind != Node::Kind::Revolution) {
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
  for (const Node& n : nodes) {
    if (n.kind == Node::Kind::Primitive) s.push_back(n.surface);
    if (n.kind == Node::Kind::Revolution)
      for (int j = 0; j < n.b; ++j) s.push_back(active[size_t(n.a + 2 * j + 1)]);
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

namespace {

LocalModel run_localizer(const Geometry& g, const std::vector<Node>& nodes, int root, const Box& box,
                         const std::vector<int>* active) {
  Localizer loc(g, nodes, box);
  loc.in_active_ = active;
  Part p = loc.run(root);
  LocalModel m;
  m.state = p.state;
  if (p.state == Tri::Maybe) {
    m.nodes.reserve(loc.out.size());
    std::vector<int> moved(loc.out.size(), -1);
    m.root = compact(loc.out, p.index, m.nodes, moved);
    m.active = std::move(loc.active);
  }
  return m;
}

}  // namespace

LocalModel localize(const Geometry& g, const std::vector<Node>& nodes, int root, const Box& box) {
  return run_localizer(g, nodes, root, box, nullptr);
}

LocalModel localize(const Geometry& g, const LocalModel& parent, const Box& box) {
  if (parent.state != Tri::Maybe) return parent;
  return run_localizer(g, parent.nodes, parent.root, box, &parent.active);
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
