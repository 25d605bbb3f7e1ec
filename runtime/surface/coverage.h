// The check that no face piece was missed (issue 5: "a separate connected
// face piece ... must not be missed"). Pieces bounded by edges are meshed
// from their edges; whole closed surfaces without edges are seeded
// (faces.h). What could still be missed is a piece whose bounding edges the
// edge stage did not find. So after meshing, the surfaces are sampled
// independently: the nodes of a grid over the tlos' box near each surface
// are projected onto it, each sample's domains on both sides found by the
// point tests (first tlo containing p -+ eps n); a sample between two
// different domains must lie within half the local h of a triangle of the
// face descriptor (surface, domain_in, domain_out).
//
// Resolution: a missed piece smaller than the grid spacing (box diagonal /
// samples_per_axis) can slip through.
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"
#include "mesh/mesh.h"
#include "size3d/size_field3d.h"

namespace mg::surface {

struct CoverageStats {
  long samples = 0;       // samples on faces (between two domains)
  long uncovered = 0;
  std::string first;      // the first uncovered sample: surface, domains, position
};

// skip_face: descriptors not to test (the quad walls of a prism layer,
// made after this check).
CoverageStats check_coverage(const csg::Geometry& g, const Mesh& m, const size3d::SizeField3d& field,
                             int samples_per_axis = 12, const std::vector<char>* skip_face = nullptr);

}  // namespace mg::surface
