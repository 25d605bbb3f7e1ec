// Writing a mesh in the format chosen by the file's extension:
//   .vol  Netgen / NGSolve      .msh  Gmsh 4.1 (or 2.2)
//   .vtu  ParaView (VTK XML)    .mesh Medit / INRIA      .stl  surface only
// The file is written under a temporary name and renamed at the end; an
// unknown extension or an unwritable path throws IoError naming the path.
#pragma once

#include <string>

#include "io/msh_format.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

struct WriteOptions {
  MshVersion msh_version = MshVersion::V41;
  bool vtu_binary = false;  // raw appended data instead of ASCII
  // Second-order elements (mesh/high_order.h) in .msh .vtu .vol .mesh;
  // .stl has no such elements and gets the straight triangles.
  const SecondOrder* second_order = nullptr;
  int threads = 1;  // .vol: its large sections formatted side by side (the same bytes for any count)
};

enum class MeshFormat { Vol, Msh, Vtu, Medit, Stl, Unknown };

// The format of a path by its extension (case-insensitive).
MeshFormat format_of(const std::string& path);
// ".vol .msh .vtu .mesh .stl", for messages and --help.
const char* known_extensions();

void write_mesh(const Mesh& m, const std::string& path, const WriteOptions& opt = {});

}  // namespace mg::io
