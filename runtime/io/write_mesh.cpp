#include "io/write_mesh.h"

#include <algorithm>
#include <cctype>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/medit_format.h"
#include "io/stl_format.h"
#include "io/vol_format.h"
#include "io/vtu_format.h"

namespace mg::io {

MeshFormat format_of(const std::string& path) {
  auto dot = path.find_last_of('.');
  auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return MeshFormat::Unknown;
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".vol") return MeshFormat::Vol;
  if (ext == ".msh") return MeshFormat::Msh;
  if (ext == ".vtu") return MeshFormat::Vtu;
  if (ext == ".mesh") return MeshFormat::Medit;
  if (ext == ".stl") return MeshFormat::Stl;
  return MeshFormat::Unknown;
}

const char* known_extensions() { return ".vol .msh .vtu .mesh .stl"; }

void write_mesh(const Mesh& m, const std::string& path, const WriteOptions& opt) {
  MeshFormat f = format_of(path);
  if (f == MeshFormat::Unknown)
    throw IoError("cannot write '" + path + "': unknown mesh format (known extensions: " +
                  known_extensions() + ")");
  AtomicFile file(path, f == MeshFormat::Vtu && opt.vtu_binary);
  switch (f) {
    case MeshFormat::Vol: write_vol(m, file.stream(), opt.second_order, opt.threads); break;
    case MeshFormat::Msh: write_msh(m, file.stream(), opt.msh_version, opt.second_order); break;
    case MeshFormat::Vtu: write_vtu(m, file.stream(), opt.vtu_binary, opt.second_order); break;
    case MeshFormat::Medit: write_medit(m, file.stream(), opt.second_order); break;
    case MeshFormat::Stl: write_stl(m, file.stream()); break;
    case MeshFormat::Unknown: break;
  }
  file.commit();
}

}  // namespace mg::io
