// libFuzzer target: the .in2d reader with its geometry check (the default
// ReadOptions). InputError is the documented outcome of bad input
// (geom2d/input_error.h); anything else that escapes, and every crash,
// sanitizer report, leak or hang, is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "geom2d/in2d_reader.h"
#include "geom2d/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    mg::geom2d::Geometry2D g = mg::geom2d::parse_in2d(text, "fuzz.in2d");
    (void)g;
  } catch (const mg::geom2d::InputError&) {
  }
  return 0;
}
