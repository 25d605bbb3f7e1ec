// Plane meshing from a .in2d file (issue 3): read the geometry, subdivide
// the boundary by the size field, run the 2D advancing front per domain on
// the shared boundary (so domains conform), check the mesh, and hand it to
// the program for writing.
#pragma once

#include <string>

#include "app/options.h"
#include "app/report.h"
#include "app/summary.h"
#include "curve/fold_repair.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::app {

// Meshes o.input, showing progress (app/progress.h) for the boundary, the
// front and the improvement and recording their times. Throws geom2d::InputError for bad input; returns false
// with `error` set (naming the stage and the place) if meshing fails.
// With o.order == 2 also the second-order nodes (mid nodes of boundary
// segments on their curves, runtime/curve/plane_curving.h) into so and cs.
bool mesh_plane(const Options& o, Mesh& out, Report& rep, StageTimes& times, std::string& error,
                SecondOrder* so = nullptr, curve::CurveStats* cs = nullptr);

}  // namespace mg::app
