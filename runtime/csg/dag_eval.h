// Point test of a solid tree that is really a DAG: solids refer to solids,
// so one node may have several parents (s1 = s0 and s0; s2 = s1 or s1; ...
// has 2^k paths through k nodes). Every walk over a tree therefore visits
// each node once per call (memoised by node index), never once per path.
#pragma once

#include <cstdint>
#include <vector>

#include "csg/geometry.h"

namespace mg::csg {

// Exact-sign point test of the tree nodes[root] over g's surfaces: Yes
// inside, No outside, Maybe if some deciding f is exactly 0. Each node is
// evaluated at most once (a per-thread stamp table, no allocation after the
// first calls).
Tri inside_dag(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x);

// Nodes evaluated by inside_dag and localize on this thread so far (a work
// counter for tests: linear in the node count, whatever the sharing).
std::uint64_t& dag_node_visits();

}  // namespace mg::csg
