#include "csg/dag_eval.h"

namespace mg::csg {

namespace {

using Memo = StampedTable<Tri>;
thread_local Memo tl_memo;
thread_local std::uint64_t tl_visits = 0;

class Evaluator {
 public:
  Evaluator(const Geometry& g, const std::vector<Node>& nodes, const Vec3& x, Memo& m)
      : g_(g), nodes_(nodes), x_(x), m_(m) {}

  Tri eval(int i) {
    if (m_.has(i)) return m_[i];
    ++tl_visits;
    const Node& n = nodes_[i];
    Tri r = Tri::Maybe;
    switch (n.kind) {
      case Node::Kind::Primitive: {
        double f = g_.surface(n.surface).value(x_);
        if (n.flip) f = -f;
        r = f < 0 ? Tri::Yes : f > 0 ? Tri::No : Tri::Maybe;
        break;
      }
      case Node::Kind::And: {
        r = eval(n.a);
        if (r != Tri::No) r = tri_and(r, eval(n.b));
        break;
      }
      case Node::Kind::Or: {
        r = eval(n.a);
        if (r != Tri::Yes) r = tri_or(r, eval(n.b));
        break;
      }
      case Node::Kind::Not: r = tri_not(eval(n.a)); break;
      case Node::Kind::Revolution: r = g_.revolutions[size_t(n.surface)].inside(x_); break;
    }
    m_.set(i, r);
    return r;
  }

 private:
  const Geometry& g_;
  const std::vector<Node>& nodes_;
  const Vec3& x_;
  Memo& m_;
};

}  // namespace

Tri inside_dag(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x) {
  Memo& m = tl_memo;
  m.begin(nodes.size());
  return Evaluator(g, nodes, x, m).eval(root);
}

std::uint64_t& dag_node_visits() { return tl_visits; }

}  // namespace mg::csg
