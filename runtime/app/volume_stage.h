// The volume stage of a CSG run (issue 6): surface mesh (issue 5) on the
// shared size field, the tetrahedral advancing front per domain
// (runtime/front3d), 3D improvement (runtime/improve/volume_*), the mesher's
// own checks, then the -o files, the summary and the report.
#pragma once

#include "app/options.h"
#include "app/report.h"
#include "app/summary.h"
#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"
#include "surface/mesh_surfaces.h"

namespace mg::app {

// Returns the exit status: 0 mesh written; 1 a stage failed (the message
// names the stage and the place; nothing is written but the report). With
// `keep`, the checked mesh is moved there after the -o files (and with
// --order 2 its curved nodes to `keep_so`, for the Python module). Throws
// Cancelled when o.control cancelled the run.
int run_volume_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, StageTimes& times,
                     Report& rep, Mesh* keep = nullptr, SecondOrder* keep_so = nullptr);

// Throws csg::ParseError (exit 2) naming the first tlo whose domain has no
// surface triangle in m: its solid is empty or has no volume (two disjoint
// balls intersected, a box minus itself, z <= 0 and z >= 0), which would
// otherwise give an empty mesh and exit 0.
void require_nonempty_tlos(const csg::Geometry& g, const Mesh& m);

// The surface mesher's options from the command line (h, grading, the
// curvature rules, improvement, interpreter): one place for --stage surface
// and the volume stage, so both mesh the same surface.
surface::SurfaceOptions surface_options(const Options& o);
// The size field's options (h, grading, the curvature rules, segments per
// edge, the mesh-size file's sources): the same for both stages.
size3d::SizeOptions size_options(const Options& o);

}  // namespace mg::app
