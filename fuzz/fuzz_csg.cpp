// libFuzzer target: the CSG language's public entry point. ParseError is
// the documented outcome of bad input (csg/parse.h); anything else that
// escapes, and every crash, sanitizer report, leak or hang, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "csg/parse.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mg::csg::Geometry g = mg::csg::parse_string(text, "fuzz.geo");
    (void)g;
  } catch (const mg::csg::ParseError&) {
  }
  return 0;
}
