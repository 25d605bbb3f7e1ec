// The one format of every input diagnostic (geometry, rule and mesh files):
// "file:line:col: error: message", 1-based line and column, as compilers and
// editors expect. Header only: every stage's errors go through it.
#pragma once

#include <string>

namespace mg::diag {

// Messages quote tokens of the file; bytes outside printable ASCII (binary
// garbage) appear as \xNN so that a message stays one readable line.
inline std::string printable(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string r;
  r.reserve(s.size());
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      r += static_cast<char>(c);
    } else {
      r += "\\x";
      r += hex[c >> 4];
      r += hex[c & 15];
    }
  }
  return r;
}

inline std::string format(const std::string& file, int line, int col, const std::string& message) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " + message;
}

}  // namespace mg::diag
