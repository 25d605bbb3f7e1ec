#include "app/input_kind.h"

#include <fstream>
#include <sstream>

namespace mg::app {
namespace {

InputKind kind_of(std::istream& in, const std::string& name) {
  std::string word;
  while (in >> word) {
    if (word[0] == '#') {
      std::getline(in, word);
      continue;
    }
    if (word == "algebraic3d" || word == "solid") return InputKind::Csg;
    if (word.rfind("splinecurves2d", 0) == 0) return InputKind::Plane;
    break;
  }
  auto ends = [&](const char* ext) {
    const std::string e = ext;
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".geo")) return InputKind::Csg;
  if (ends(".in2d")) return InputKind::Plane;
  return InputKind::Unknown;
}

}  // namespace

InputKind input_kind(const std::string& path) {
  std::ifstream in(path);
  return kind_of(in, path);
}

InputKind input_kind_of_text(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return kind_of(in, name);
}

}  // namespace mg::app
