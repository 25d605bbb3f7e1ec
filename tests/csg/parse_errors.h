// The message a parse fails with, for tests of the CSG language's errors.
#pragma once

#include <string>

#include "csg/parse.h"

namespace mg::csg::test {

// What parsing text (as the file "t.geo") throws, or "(no error)".
inline std::string error_of(const std::string& text) {
  try {
    parse_string(text, "t.geo");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace mg::csg::test
