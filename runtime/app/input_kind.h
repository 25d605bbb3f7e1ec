// What kind of geometry an input is: by content first (the first word
// "algebraic3d" or "solid", a "splinecurves2d..." header), then by the
// name's extension (.geo, .in2d). The program and the Python module use
// the same rule.
#pragma once

#include <string>

namespace mg::app {

enum class InputKind { Csg, Plane, Unknown };

InputKind input_kind(const std::string& path);
// The same for text in memory; `name` supplies the extension.
InputKind input_kind_of_text(const std::string& text, const std::string& name);

}  // namespace mg::app
