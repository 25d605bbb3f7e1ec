#include "geom2d/boundary_mesh.h"

#include <cassert>

namespace mg::geom2d {

CappedSizeField BoundaryMesh::size_field(int domain) const {
  assert(domain >= 1 && domain <= static_cast<int>(domains.size()));
  return CappedSizeField(size, domains[domain - 1].maxh);
}

double loop_area(const BoundaryMesh& m, const std::vector<LoopEdge>& loop) {
  double a = 0;
  for (const LoopEdge& e : loop) {
    const Vec2& p = m.points[e.p0].x;
    const Vec2& q = m.points[e.p1].x;
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

DomainArrays domain_arrays(const BoundaryMesh& m, int domain) {
  assert(domain >= 1 && domain <= static_cast<int>(m.domains.size()));
  DomainArrays a;
  std::vector<int> local(m.points.size(), -1);
  auto point = [&](int p) {
    if (local[p] < 0) {
      local[p] = static_cast<int>(a.point_ids.size());
      a.point_ids.push_back(p);
      a.xy.push_back(m.points[p].x.x());
      a.xy.push_back(m.points[p].x.y());
    }
    return local[p];
  };
  for (const auto& loop : m.domains[domain - 1].loops)
    for (const LoopEdge& e : loop) {
      a.segments.push_back(point(e.p0));
      a.segments.push_back(point(e.p1));
      a.bc.push_back(m.segments[e.segment].bc);
      a.segment_ids.push_back(e.segment);
    }
  return a;
}

}  // namespace mg::geom2d
