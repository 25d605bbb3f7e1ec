// Meshing a .in2d file domain by domain the way the plane pipeline does
// (runtime/app/plane_pipeline.cpp): boundary subdivision, the BEM size field
// for boundaries up to kBemMaxSegments segments (else the graded
// point-source field), then the front per domain. For the sweep tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "front2d/mesher2d.h"
#include "geom2d/bem_size_field.h"
#include "geom2d/boundary_mesh.h"
#include "geom2d/boundary_subdivision.h"
#include "geom2d/in2d_reader.h"

namespace mg::front2d::test {

struct DomainRun {
  int domain = 0;
  Input in;
  Result res;
  std::shared_ptr<geom2d::CappedSizeField> size;
};

// maxh <= 0: the geometry's default. Stops at the first failing domain.
inline std::vector<DomainRun> mesh_in2d(const std::string& path, double maxh, double grading,
                                        const Options& opt = {}) {
  const geom2d::Geometry2D geo = geom2d::read_in2d(path);
  geom2d::SubdivisionOptions sub;
  if (maxh > 0) sub.maxh = maxh;
  sub.grading = grading;
  const geom2d::BoundaryMesh bm = geom2d::subdivide_boundary(geo, sub);
  std::vector<DomainRun> runs;
  for (const auto& dom : bm.domains) {
    if (dom.loops.empty()) continue;
    const geom2d::DomainArrays arr = geom2d::domain_arrays(bm, dom.domain);
    DomainRun r;
    r.domain = dom.domain;
    r.in.xy = arr.xy;
    r.in.segments = arr.segments;
    r.in.bc = arr.bc;
    r.in.domain = dom.domain;
    const bool bem = geom2d::domain_segment_count(bm, dom.domain) <= geom2d::kBemMaxSegments;
    r.size = bem ? std::make_shared<geom2d::CappedSizeField>(geom2d::make_bem_size_field(bm, dom.domain), dom.maxh)
                 : std::make_shared<geom2d::CappedSizeField>(bm.size_field(dom.domain));
    const auto size = r.size;
    r.res = mesh_domain(r.in, [size](double x, double y) { return size->h(geom2d::Vec2(x, y)); }, opt);
    const bool ok = r.res.ok;
    runs.push_back(std::move(r));
    if (!ok) break;
  }
  return runs;
}

}  // namespace mg::front2d::test
