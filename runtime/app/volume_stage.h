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

namespace mg::app {

// Returns the exit status: 0 mesh written; 1 a stage failed (the message
// names the stage and the place; nothing is written but the report).
int run_volume_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, StageTimes& times,
                     Report& rep);

}  // namespace mg::app
