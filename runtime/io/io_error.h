// Exceptions of the mesh readers and writers.
#pragma once

#include <stdexcept>
#include <string>

#include "diag/diagnostic.h"

namespace mg::io {

// A file cannot be opened, written or renamed; the message names the path.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A mesh file is malformed: "file:line:col: error: what is wrong".
struct ParseError : IoError {
  ParseError(const std::string& file, int line, int col, const std::string& what)
      : IoError(diag::format(file, line, col, what)),
        line(line), col(col) {}
  int line, col;
};

}  // namespace mg::io
