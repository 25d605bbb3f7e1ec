// Plane meshing from a .in2d file (issue 3): read the geometry, subdivide
// the boundary by the size field, run the 2D advancing front per domain on
// the shared boundary (so domains conform), check the mesh, and hand it to
// the program for writing.
#pragma once

#include <string>

#include "app/options.h"
#include "app/report.h"
#include "mesh/mesh.h"

namespace mg::app {

struct StageTimes {
  std::vector<std::pair<std::string, double>> seconds;
  void add(const std::string& stage, double s) { seconds.emplace_back(stage, s); }
  std::string to_json() const;
};

// Meshes o.input. Throws geom2d::InputError for bad input; returns false
// with `error` set (naming the stage and the place) if meshing fails.
bool mesh_plane(const Options& o, Mesh& out, Report& rep, StageTimes& times, std::string& error);

}  // namespace mg::app
