// Plane meshing from a .in2d file (issue 3): read the geometry, subdivide
// the boundary by the size field, run the 2D advancing front per domain on
// the shared boundary (so domains conform), check the mesh, and hand it to
// the program for writing.
#pragma once

#include <string>

#include "app/options.h"
#include "app/report.h"
#include "app/summary.h"
#include "mesh/mesh.h"

namespace mg::app {

// Meshes o.input, showing progress (app/progress.h) for the boundary, the
// front and the improvement and recording their times. Throws geom2d::InputError for bad input; returns false
// with `error` set (naming the stage and the place) if meshing fails.
bool mesh_plane(const Options& o, Mesh& out, Report& rep, StageTimes& times, std::string& error);

}  // namespace mg::app
