// Error in a geometry file; what() is "file:line:col: error: message".
#pragma once

#include <stdexcept>
#include <string>

#include "csg/ast.h"
#include "diag/diagnostic.h"

namespace mg::csg {

class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline std::string format_error(const std::string& file, SourceLoc loc, const std::string& msg) {
  return diag::format(file, loc.line, loc.col, msg);
}

}  // namespace mg::csg
