// libFuzzer target: the three mesh readers (.vol, .msh, .mesh) on one
// input each, through the stream-level readers that read_mesh() dispatches
// to (io/read_mesh.cpp), so no temporary file is needed. ParseError is the
// documented outcome of bad input (io/io_error.h); anything else that
// escapes, and every crash, sanitizer report, leak or hang, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/io_error.h"
#include "io/medit_format.h"
#include "io/msh_format.h"
#include "io/text_reader.h"
#include "io/vol_format.h"

namespace {

template <class Read>
void try_read(const char* name, const std::string& text, Read read) {
  try {
    mg::io::TextReader in(name, text);
    mg::Mesh m = read(in);
    (void)m;
  } catch (const mg::io::ParseError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // With a SecondOrder, so that second-order files run their whole path.
  mg::SecondOrder so;
  try_read("fuzz.vol", text, [&](mg::io::TextReader& in) { return mg::io::read_vol(in, &so); });
  try_read("fuzz.msh", text, [&](mg::io::TextReader& in) { return mg::io::read_msh(in, &so); });
  try_read("fuzz.mesh", text, [&](mg::io::TextReader& in) { return mg::io::read_medit(in, &so); });
  return 0;
}
