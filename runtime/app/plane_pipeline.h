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
#include "geom2d/geometry2d.h"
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
// The same on a geometry already read (o.input only names it in messages).
bool mesh_plane(const Options& o, const geom2d::Geometry2D& geo, Mesh& out, Report& rep, StageTimes& times,
                std::string& error, SecondOrder* so = nullptr, curve::CurveStats* cs = nullptr);

// The plane pipeline end to end: mesh, check, write the -o files (with
// o.order == 2 of second-order elements), the summary (unless --quiet) and
// the report's figures. Returns the exit status (0, or 1 with the error
// printed and in the report). geo: as above, or null to read o.input; the
// checked (linear) mesh is moved to `keep` if given (with o.order == 2 its
// second-order nodes to `keep_so` if given). Throws
// geom2d::InputError for bad input, Cancelled when o.control cancelled the
// run.
int run_plane(const Options& o, const geom2d::Geometry2D* geo, Report& rep, Mesh* keep,
              SecondOrder* keep_so = nullptr);

}  // namespace mg::app
