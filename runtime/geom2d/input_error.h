// Error in a geometry input file, already formatted as
// "file:line:col: error: what is wrong" (1-based line and column), so that
// the program only has to print what() and exit with status 2.
#pragma once

#include <stdexcept>
#include <string>

#include "diag/diagnostic.h"

namespace mg::geom2d {

// Where something was read: file name plus 1-based line and column.
struct SourceLoc {
  std::string file;
  int line = 0;
  int col = 0;
};

class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& what)
      : std::runtime_error(format(loc, what)), loc_(loc), what_(what) {}
  const SourceLoc& loc() const { return loc_; }
  // The message without the "file:line:col: error: " prefix.
  const std::string& bare() const { return what_; }

  static std::string format(const SourceLoc& loc, const std::string& what) {
    return diag::format(loc.file, loc.line, loc.col, diag::printable(what));
  }

 private:
  SourceLoc loc_;
  std::string what_;
};

}  // namespace mg::geom2d
