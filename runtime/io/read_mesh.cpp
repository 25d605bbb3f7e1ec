#include "io/read_mesh.h"

#include "io/io_error.h"
#include "io/medit_format.h"
#include "io/msh_format.h"
#include "io/text_reader.h"
#include "io/vol_format.h"
#include "io/write_mesh.h"

namespace mg::io {

Mesh read_mesh(const std::string& path, SecondOrder* so) {
  MeshFormat f = format_of(path);
  if (f != MeshFormat::Vol && f != MeshFormat::Msh && f != MeshFormat::Medit)
    throw IoError("cannot read '" + path + "': unknown mesh format (readable: .vol .msh .mesh)");
  TextReader in = TextReader::from_file(path);
  if (so) *so = SecondOrder{};  // stays empty for a linear file
  switch (f) {
    case MeshFormat::Vol: return read_vol(in, so);
    case MeshFormat::Msh: return read_msh(in, so);
    default: return read_medit(in, so);
  }
}

}  // namespace mg::io
