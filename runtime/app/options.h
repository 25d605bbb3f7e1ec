// The command line of `mesher` (issue 7): every option with its default,
// parsed into one struct. Usage errors name the option and exit with 2.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mg::size3d {
struct MeshSizeFile;
}

namespace mg::app {

struct RunControl;

enum class Stage { Points, Edges, Surface, Volume };

struct Options {
  std::string input;                 // .geo or .in2d
  std::vector<std::string> outputs;  // -o, repeatable
  std::string check_file;            // --check MESHFILE
  std::string report;                // --report FILE.json
  double maxh = 0;                   // -h/--maxh; 0: the geometry's size
  double grading = 0.3;              // --grading, 0..1
  double curvature_safety = 2.0;     // --curvature-safety
  double chordal_error = 0.02;       // --chordal-error (edges::kDefaultChordalError)
  double torus_factor = 2.0;         // --torus-factor (edges::kDefaultTorusFactor)
  bool surface_curvature = true;     // --curvature-scope surface (true) | point
  double segments_per_edge = 0;      // --segments-per-edge N: h on an edge <= length / N; 0: off
  // --fineness: one of Netgen's presets (kFineness), "" none. It sets
  // curvature_safety, segments_per_edge and grading where the command line
  // does not give them (in any order).
  std::string fineness;
  // --meshsize-file FILE (size3d/meshsize_file.h); run_csg reads it into
  // meshsize before the first stage (its errors: file:line:col, exit 2).
  std::string meshsize_file;
  std::shared_ptr<const size3d::MeshSizeFile> meshsize;
  int optimize_steps = 3;            // --optimize-steps, 0 turns improvement off
  Stage stage = Stage::Volume;       // --stage
  // --threads: the result never depends on it (the volume front meshes
  // domains side by side and takes them in domain order; a stage that
  // becomes threaded must keep its output identical for every value).
  // Nothing in the mesher is randomised, so there is no --seed.
  int threads = 1;                   // --threads
  int regions = 0;                   // --regions: cells of a split domain, 0: automatic
  std::string prisms = "keep";       // --prisms: identify closesurfaces' layers as prisms (keep) or tets (split)
  std::string core = "auto";         // --core: a lattice core of the volume's interior (auto, on, off)
  int core_repairs = 8;              // --core-repairs (front3d::LatticeOptions::max_shell_repairs)
  long long max_front_steps = 0;     // --max-front-steps, 0: automatic
  // --max-elements N: refuse a mesh estimated larger (app/size_estimate.h),
  // 0: no limit; --force: mesh anyway.
  long long max_elements = 50000000;
  bool force = false;
  // --estimate-scale STAGE=F (for tests of the run limits, issue 19): the
  // surface or volume stage's estimate from the size field is multiplied by
  // F before its run limit (10 x estimate + 1000) is taken, so an ordinary
  // run can be made to exceed it; 1: the estimate as computed.
  double surface_estimate_scale = 1, volume_estimate_scale = 1;
  int msh_version = 41;              // --msh-version 4.1 | 2.2
  // --order 2: curved second-order elements (runtime/curve), mid-edge nodes
  // on the geometry; 1: the linear mesh, unchanged.
  int order = 1;
  bool interpret = false;            // --interpret
  bool quiet = false, verbose = false;
  bool help = false, version = false;
  // Not a command-line option: a library caller's progress hook and cancel
  // flag (app/run_control.h); null for the program.
  RunControl* control = nullptr;
};

// Netgen's mesh-size presets (its documented values of curvaturesafety,
// segmentsperedge and grading for meshsize.very_coarse ... very_fine).
struct Fineness {
  const char* name;
  double curvature_safety, segments_per_edge, grading;
};
inline constexpr Fineness kFineness[] = {{"very-coarse", 1, 0.3, 0.7},
                                         {"coarse", 1.5, 0.5, 0.5},
                                         {"moderate", 2, 1, 0.3},
                                         {"fine", 3, 2, 0.2},
                                         {"very-fine", 5, 3, 0.1}};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws UsageError ("unknown option '--x'", "-h needs a number > 0", ...).
Options parse_options(int argc, const char* const* argv);

const char* help_text();

}  // namespace mg::app
