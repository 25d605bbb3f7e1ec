// identify closesurfaces S1 S2 (issue 20; Netgen's manual: the gap between
// two close surfaces is meshed by prisms). S1 and S2 are parallel planes
// (x on S1 is x + shift on S2), coaxial cylinders, concentric spheres,
// coaxial cones of one half-angle, tori of one core circle or two
// ellipsoids (x on S1 is the point of S2 on S1's normal through x):
// csg::Identification::image. Their
// surface meshes match node for node by the periodic machinery
// (periodic.h). The tlo between them (on S2's side of S1's faces) becomes
// 2^reflevels layers of prisms, one over each triangle of S1, the points
// in between on the normal lines (planes: the shift); its side faces
// (walls: faces whose edges are S1's, S2's, or straight edges across the
// gap, their surfaces holding those lines) are strips of quads
// (a,b,image(b),image(a)), never meshed by the front. Where a wall
// is an interface with a tet domain, a prism's quad would meet two tet
// triangles: then every layer is split into tets and every wall quad into
// two triangles by the rule of mesh/prism_split.h, before the volume front,
// so the tets meet the split prisms face to face (`split`).
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/mesh.h"
#include "surface/faces.h"
#include "surface/periodic.h"

namespace mg::surface {

// The straight edges from S1 to S2 of each closesurfaces identification
// get 2^reflevels equal segments. Returns per edge the identification it
// crosses, -1 for the others.
std::vector<int> subdivide_gap_edges(const csg::Geometry& g, edges::EdgeSet& es);

struct PrismLayer {
  int id = -1;                 // index into Geometry::identifications
  int domain = 0;              // the tlo between the planes (domain number)
  int layers = 1;              // 2^reflevels
  std::vector<int> sources;    // its faces on S1 (FaceSet indices = descriptor indices)
  std::vector<int> walls;      // its side faces
  std::vector<int> source_edges;  // edges on S1 of this identification
};

// The layers, or the error in *error (a tlo between the planes with a face
// that neither lies on S1 or S2 nor spans the gap).
std::vector<PrismLayer> find_prism_layers(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                          const std::vector<EdgePartner>& edges, const std::vector<int>& gap_of,
                                          std::string* error);

// Must the layers be split? "" when not, else why (a wall that is an
// interface with tet domain k).
std::string layers_need_split(const std::vector<PrismLayer>& layers, const FaceSet& fs);

// After the surface improvement and the images' remap: the wall quads (or,
// split, their triangles) and the prisms into m. edge_chain: per edge its
// points in m along it; gap_of: subdivide_gap_edges' answer. Returns "" or
// the error.
std::string build_prism_layers(const csg::Geometry& g, const std::vector<PrismLayer>& layers, const FaceSet& fs,
                               const std::vector<std::vector<Index>>& edge_chain, const std::vector<int>& gap_of,
                               bool split, Mesh& m);

}  // namespace mg::surface
