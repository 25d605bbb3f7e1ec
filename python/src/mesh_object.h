// The mesh as the Python module hands it out (python/README.md): the
// finished mg::Mesh behind a shared pointer, its arrays numpy views of the
// Mesh's own storage (no copy) kept alive by a capsule holding the pointer,
// read-only because the mesh they view is checked and final. With order=2
// (or a second-order file read) also its mid-edge nodes (mesh/high_order.h).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "app/summary.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::pymod {

struct MeshObject {
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<const SecondOrder> so;  // null at order 1
  std::string report_json;  // the run's --report object ("{}" for a read mesh)
  app::StageTimes times;
  std::string name;         // the input, for the summary
};

// Defines the Python class Mesh on module m.
void bind_mesh(pybind11::module_& m);

}  // namespace mg::pymod
