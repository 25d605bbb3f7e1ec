// mesher: the command-line program (issue 7). Grows with the pipeline: it
// dispatches on the input's kind, runs the stages that exist, checks what
// it made and writes the files. Exit status: 0 ok, 1 meshing failed or the
// checked mesh is invalid, 2 bad input or usage.
#include <chrono>
#include <cstdio>
#include <map>
#include <new>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "app/csg_pipeline.h"
#include "app/input_kind.h"
#include "app/options.h"
#include "app/plane_pipeline.h"
#include "app/report.h"
#include "app/second_order.h"
#include "app/summary.h"
#include "check/mesh_check.h"
#include "check/quality.h"
#include "csg/parse_error.h"
#include "geom2d/input_error.h"
#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"

namespace {

// --check: read, validate, and print the same summary as after meshing
// (on stdout: it is the result); --report FILE.json gets its figures.
int check_file(const mg::app::Options& o) {
  mg::app::StageTimes times;
  auto t = std::chrono::steady_clock::now();
  mg::SecondOrder so;  // a .msh of second-order elements: its mid nodes
  mg::Mesh m = mg::io::read_mesh(o.check_file, &so);
  times.add("read", std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  t = std::chrono::steady_clock::now();
  const mg::check::Report chk = mg::check::check_mesh(m);
  // The curved elements: every Jacobian ratio positive at the test points.
  const std::string curved = so.empty() ? "" : mg::app::check_second_order(m, so);
  times.add("check", std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  const mg::app::Summary sum = mg::app::summarize(m, times);
  std::cout << mg::app::to_text(sum, o.check_file);
  if (!so.empty()) {
    char line[200];
    std::snprintf(line, sizeof line, "  second order: %d mid nodes, min Jacobian ratio %.4f\n", so.num_nodes(),
                  mg::curve::min_jacobian_ratio(m, so));
    std::cout << line;
  }
  if (!o.report.empty()) {
    mg::app::Report rep;
    rep.set("input", o.check_file);
    rep.set("dimension", m.dim());
    rep.set("ok", chk.ok && curved.empty());
    if (!chk.ok) rep.set("error", chk.to_string());
    else if (!curved.empty()) rep.set("error", curved);
    mg::app::add_to_report(sum, rep);
    rep.write(o.report);
  }
  if (!chk.ok) {
    std::cerr << chk.to_string();
    std::cerr << o.check_file << ": invalid mesh (" << chk.num_problems << " problems)\n";
    return 1;
  }
  if (!curved.empty()) {
    std::cerr << o.check_file << ": invalid mesh: " << curved << "\n";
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
    const mg::app::InputKind kind = mg::app::input_kind(o.input);
    if (kind == mg::app::InputKind::Unknown) {
      std::cerr << o.input << ":1:1: error: not a CSG (.geo) or 2D (.in2d) geometry\n";
      return 2;
    }
    for (const std::string& f : o.outputs)
      if (mg::io::format_of(f) == mg::io::MeshFormat::Unknown) {
        std::cerr << "mesher: error: output '" << f << "': unknown format; use one of "
                  << mg::io::known_extensions() << "\n";
        return 2;
      }
    // Before any work, every file asked for must be creatable: an unwritable
    // one is found now, not after the meshing, with the others written.
    // (The probe is the temporary file of io::AtomicFile, removed again.)
    for (const std::string& f : o.outputs) mg::io::AtomicFile probe(f);
    if (!o.report.empty()) mg::io::AtomicFile probe(o.report);
    if (kind == mg::app::InputKind::Csg) {
      mg::app::Report rep;
      int rc = 1;
      try {
        rc = mg::app::run_csg(o, rep);
      } catch (const mg::csg::ParseError& e) {
        rep.set("ok", false);
        rep.set("error", e.what());
        if (!o.report.empty()) rep.write(o.report);
        std::cerr << e.what() << "\n";
        return 2;
      }
      if (!o.report.empty() && rc != 2) rep.write(o.report);
      return rc;
    }
    if (o.outputs.empty() && o.report.empty()) {
      std::cerr << "mesher: error: no output: give -o FILE (or --report FILE.json)\n";
      return 2;
    }
    mg::app::Report rep;
    int rc = 1;
    try {
      rc = mg::app::run_plane(o, nullptr, rep, nullptr);
    } catch (const mg::geom2d::InputError& e) {
      rep.set("ok", false);
      rep.set("error", e.what());
      if (!o.report.empty()) rep.write(o.report);
      std::cerr << e.what() << "\n";
      return 2;
    } catch (const mg::io::IoError& e) {
      // An output that cannot be written: the report says so, if it can.
      rep.set("ok", false);
      rep.set("error", e.what());
      if (!o.report.empty()) rep.write(o.report);
      throw;
    } catch (const std::bad_alloc&) {
      rep.set("ok", false);
      rep.set("error", "out of memory");
      if (!o.report.empty()) rep.write(o.report);
      throw;
    }
    if (!o.report.empty()) rep.write(o.report);
    return rc;
  } catch (const mg::geom2d::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const mg::io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const mg::io::IoError& e) {
    std::cerr << "mesher: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // The progress line above says which stage ran out.
    std::cerr << "mesher: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mesher: error: " << e.what() << "\n";
    return 1;
  }
}
