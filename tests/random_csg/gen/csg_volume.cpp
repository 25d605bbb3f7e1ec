#include "csg_volume.h"

#include <cmath>
#include <random>

namespace mg::random_csg {

using csg::Box;
using csg::Node;
using csg::Tri;
using csg::Vec3;

Tri box_inside(const csg::Geometry& g, int node, const Box& b) {
  const Node& n = g.node(node);
  switch (n.kind) {
    case Node::Kind::Primitive: {
      const Tri t = g.surface(n.surface).box_test(b);
      return n.flip ? csg::tri_not(t) : t;
    }
    case Node::Kind::And: {
      const Tri a = box_inside(g, n.a, b);
      return a == Tri::No ? Tri::No : csg::tri_and(a, box_inside(g, n.b, b));
    }
    case Node::Kind::Or: {
      const Tri a = box_inside(g, n.a, b);
      return a == Tri::Yes ? Tri::Yes : csg::tri_or(a, box_inside(g, n.b, b));
    }
    case Node::Kind::Not: return csg::tri_not(box_inside(g, n.a, b));
    case Node::Kind::Revolution: break;  // never generated: undecided
  }
  return Tri::Maybe;
}

namespace {

struct Walk {
  const csg::Geometry& g;
  int root;
  int depth, k;
  std::mt19937_64 rng;
  bool keep;
  VolumeEstimate out;
  double var = 0;

  double u() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

  // Every box is tested against the whole tree (the trees are small).
  void visit(const Box& b, int level) {
    const Vec3 e = b.hi - b.lo;
    const double vol = e[0] * e[1] * e[2];
    const Tri t = box_inside(g, root, b);
    if (t == Tri::Yes) {
      out.value += vol;
      out.lower += vol;
      return;
    }
    if (t == Tri::No) return;
    if (level < depth) {
      for (int i = 0; i < 8; ++i) visit(b.child(i), level + 1);
      return;
    }
    double hits = 0;
    for (int s = 0; s < k; ++s) {
      const Vec3 x(b.lo[0] + u() * e[0], b.lo[1] + u() * e[1], b.lo[2] + u() * e[2]);
      const Tri in = g.inside(root, x);
      hits += in == Tri::Yes ? 1 : in == Tri::Maybe ? 0.5 : 0;
    }
    out.value += vol * hits / k;
    out.upper += vol;
    var += vol * vol / (4.0 * k);
    ++out.undecided;
    if (keep) out.boundary_cells.push_back(b.center());
  }
};

}  // namespace

VolumeEstimate csg_volume(const csg::Geometry& g, int root, const Box& box, int depth,
                          unsigned seed, int k, bool keep_boundary_cells) {
  Walk w{g, root, depth, k, std::mt19937_64(seed), keep_boundary_cells, {}, 0};
  w.visit(box, 0);
  w.out.upper += w.out.lower;
  w.out.sigma = std::sqrt(w.var);
  w.out.leaf_size = (box.hi - box.lo).maxCoeff() / std::ldexp(1.0, depth);
  return std::move(w.out);
}

}  // namespace mg::random_csg
