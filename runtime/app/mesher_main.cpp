// mesher: the command-line program (issue 7). Grows with the pipeline: it
// dispatches on the input's kind, runs the stages that exist, checks what
// it made and writes the files. Exit status: 0 ok, 1 meshing failed or the
// checked mesh is invalid, 2 bad input or usage.
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "app/options.h"
#include "check/mesh_check.h"
#include "check/quality.h"
#include "io/io_error.h"
#include "io/read_mesh.h"

namespace {

enum class InputKind { Csg, Plane, Unknown };

// By content first ("algebraic3d" or a "splinecurves2d..." header), then
// by extension.
InputKind input_kind(const std::string& path) {
  std::ifstream in(path);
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
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".geo")) return InputKind::Csg;
  if (ends(".in2d")) return InputKind::Plane;
  return InputKind::Unknown;
}

int check_file(const mg::app::Options& o) {
  mg::Mesh m = mg::io::read_mesh(o.check_file);
  const mg::check::Report rep = mg::check::check_mesh(m);
  std::cout << o.check_file << ": " << m.num_points() << " points, " << m.num_tets() << " tets, "
            << m.num_triangles() << " triangles, " << m.num_segments() << " segments\n";
  if (m.num_tets() > 0)
    std::cout << mg::check::to_string(mg::check::tet_mesh_quality(m));
  else if (m.num_triangles() > 0)
    std::cout << mg::check::to_string(mg::check::triangle_mesh_quality(m));
  if (!rep.ok) {
    std::cerr << rep.to_string();
    std::cerr << o.check_file << ": invalid mesh (" << rep.num_problems << " problems)\n";
    return 1;
  }
  std::cout << o.check_file << ": valid\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  mg::app::Options o;
  try {
    o = mg::app::parse_options(argc, argv);
  } catch (const mg::app::UsageError& e) {
    std::cerr << "mesher: error: " << e.what() << "\n";
    return 2;
  }
  if (o.help) {
    std::cout << mg::app::help_text();
    return 0;
  }
  if (o.version) {
    std::cout << "mesher " << MESHER_VERSION << "\n";
    return 0;
  }
  try {
    if (!o.check_file.empty()) return check_file(o);
    if (!std::ifstream(o.input)) {
      std::cerr << "mesher: error: cannot read '" << o.input << "'\n";
      return 2;
    }
    const InputKind kind = input_kind(o.input);
    if (kind == InputKind::Unknown) {
      std::cerr << o.input << ":1:1: error: not a CSG (.geo) or 2D (.in2d) geometry\n";
      return 2;
    }
    std::cerr << "mesher: error: the " << (kind == InputKind::Csg ? "CSG" : "plane")
              << " meshing stages are not built into mesher yet (see README, Status)\n";
    return 1;
  } catch (const mg::io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const mg::io::IoError& e) {
    std::cerr << "mesher: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mesher: error: " << e.what() << "\n";
    return 1;
  }
}
