// The faces of the surface stage side by side (issue 18, "threads inside
// one domain"): each face is meshed by its own front (face_mesher.h) on the
// thread pool (mesh/parallel_for.h), and the results are merged in face
// order, so the mesh is the one the faces give meshed one after the other
// on one shared point list, for any thread count.
//
// Why that holds: a face reads only its boundary's and apexes' points (edge
// and vertex points, all there before the faces start) and the points it
// makes itself; its front uses point numbers as names only (hash keys,
// array slots, equality), never their order. So each face runs on its own
// point list (the points it reads, in increasing global order, then the
// ones it makes), and in the merge its new points get the numbers the serial
// loop gives them: after all points of the faces before it.
//
// The stage's triangle limit (FaceMeshOptions::max_triangles) counts from
// the triangles of the faces before (progress_offset), which a face run
// side by side does not know: it runs against the limit alone, and where
// the faces before it plus its own made triangles pass the limit, the merge
// runs it again with the true offset (only then, and on the caller's
// thread): the same error, at the same front segment, as one thread gives.
// The first face in face order that fails decides the error; faces after it
// are dropped (and not started once a failure is known).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "size3d/size_field3d.h"
#include "surface/face_mesher.h"
#include "surface/faces.h"
#include "surface/mesh_surfaces.h"

namespace mg::surface {

struct FaceJobsResult {
  long long triangles = 0;  // triangles kept, over the faces merged
  int failed = -1;          // the first face (in face order) that failed, -1: none
  FaceMeshResult failure;   // its result (error, at_front, where; triangles moved to tris)
};

// Meshes the faces `todo` (increasing face indices) of fs with the size
// field's h on each face, on up to `threads` threads. Appends their new
// points to fs.points / fs.kind, sets tris[face], adds the faces' counters
// to *stats (in face order). fo.progress, if set, is called with the running
// total of triangles made, from one thread at a time, increasing.
FaceJobsResult mesh_faces(const csg::Geometry& g, FaceSet& fs, const std::vector<int>& todo,
                          const size3d::SizeField3d& field, const FaceMeshOptions& fo, int threads,
                          std::vector<std::vector<std::array<int, 3>>>& tris, SurfaceStats* stats);

}  // namespace mg::surface
