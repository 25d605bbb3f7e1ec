// identify periodic S1 S2 (issue 20; Netgen's manual: the surface meshes
// of the two faces match node for node). S1 and S2 are parallel planes and
// x on S1 is x + shift on S2 (csg::Identification). The edges on S2 take the
// subdivision of their partners on S1 shifted (section 4's segments match
// one for one), the faces on S1 are meshed by the front, and each face on
// S2 is the image of its partner face on S1: the same triangles with the
// shifted points, turned if the two planes' normals are opposite. The
// surface improvement moves and swaps each face on its own, so the images
// are made again afterwards (remap_periodic_faces).
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/mesh.h"
#include "surface/faces.h"

namespace mg::surface {

// "FILE:LINE:COL: " of an identify closesurfaces statement (its errors of
// the surface stage name it), "" for the other kinds.
std::string statement_place(const csg::Geometry& g, const csg::Identification& id);

// One edge on S2 and the edge on S1 it is the image of.
struct EdgePartner {
  int id = 0;           // index into Geometry::identifications
  int source = -1;      // edge on S1
  int image = -1;       // edge on S2
  bool reversed = false;  // image runs against the shifted source
};

// Pairs every edge on S1 with one on S2 (shifted end vertices, the nearest
// shifted curve) and gives each image the shifted points and h of its
// source. Returns "" or the error (an edge without partner: the two faces
// are not translates of each other).
std::string match_periodic_edges(const csg::Geometry& g, edges::EdgeSet& es, std::vector<EdgePartner>* pairs);

// One face on S2 and the face on S1 whose image it is.
struct FacePartner {
  int id = 0;
  int source = -1, image = -1;  // indices into FaceSet::faces
  bool turn = false;            // the planes' normals are opposite: image triangles turned
};

// The partner faces (by their edges), or the error in *error.
std::vector<FacePartner> match_periodic_faces(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                              const std::vector<EdgePartner>& edges, std::string* error);

// Image of the triangles `source` of face fp.source (points of fs): the
// point map `image_of` (boundary points from the edge partners, -1
// elsewhere) grows by new face points x + shift appended to fs.
std::vector<std::array<int, 3>> map_face(const csg::Geometry& g, const FacePartner& fp,
                                         const std::vector<std::array<int, 3>>& source, FaceSet& fs,
                                         std::vector<int>& image_of);

// The boundary-point map of the edge partners of identification id:
// image_of[p on S1's edges] = its point on S2's edges (fs's indices), -1
// elsewhere.
std::vector<int> edge_point_images(const FaceSet& fs, const std::vector<EdgePartner>& edges, int id);

// After the surface improvement: each image face's points set to the shifted
// source points and its triangles to the images of the source's triangles
// (face descriptors fp.source / fp.image of m). pairs: (source point, image
// point) of m for every point of the source faces. Returns "" or the error.
// point_kind: PointKind per point of m (only face points move).
std::string remap_periodic_faces(const csg::Geometry& g, const std::vector<FacePartner>& faces,
                                 const std::vector<Mesh::Identification>& pairs,
                                 const std::vector<char>& point_kind, Mesh& m);

}  // namespace mg::surface
