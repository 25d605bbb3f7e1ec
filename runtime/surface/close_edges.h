// identify closeedges F S1 S2 (issue 20). In Netgen the points of the edge
// between the facet F and S1 are identified with the close points of the
// edge between F and S2, and the strip of F between the two edges is made
// of one layer of quadrilaterals. We write triangles only, so the nearest
// meaning: the edge F-S2 takes the images of the points of F-S1 (each the
// nearest point of its curve), and the strip gets one layer of triangles
// across, each quadrilateral of two matched segments cut along its shorter
// diagonal (no point inside the strip); the identified pairs go into the
// Mesh (Netgen's identification type 4, close edges).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "surface/faces.h"

namespace mg::surface {

// One edge F-S2 whose points are the images of the edge F-S1's.
struct CloseEdgePair {
  int id = 0;             // index into Geometry::identifications
  int source = -1;        // edge on F and S1
  int image = -1;         // edge on F and S2
  bool reversed = false;  // the image runs against the source
  // Closed edges (circles): image point i is the image of source point
  // (shift + i) mod n, or (shift - i) mod n when reversed, n the segments.
  bool closed = false;
  int shift = 0;
  // Source point k's image for closed pairs: image point i with k = that.
  int source_of(int i, int n) const { return ((shift + (reversed ? -i : i)) % n + n) % n; }
};

// Pairs each edge F-S1 with the edge F-S2 nearest to it (its end points the
// image's end vertices; for a closed edge a closed one, whose vertex takes
// the place of the nearest image) and gives the image the source's points
// moved to their nearest points on its curve, in the same order. Returns "" or the
// error (no edge, an edge without a close partner, points out of order).
std::string match_close_edges(const csg::Geometry& g, edges::EdgeSet& es, std::vector<CloseEdgePair>* pairs);

// The strip faces: each face of F bounded by a pair's two edges (and, at the
// ends of open edges, by edges joining theirs) gets its triangles in
// tris[face] (fs's point indices, along grad f of F) and made[face] = 1; the
// identified point pairs (source point, image point, identification number
// from 1) are appended to *idents. Returns "" or the error (a face that is
// not such a strip, or whose triangles would fold).
std::string mesh_close_edge_strips(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                   const std::vector<CloseEdgePair>& pairs,
                                   std::vector<std::vector<std::array<int, 3>>>& tris, std::vector<char>& made,
                                   std::vector<std::array<int, 3>>* idents);

}  // namespace mg::surface
