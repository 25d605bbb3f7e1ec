#include "app/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace mg::app {
namespace {

double number(const std::string& opt, const char* text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (errno || end == text || *end || !std::isfinite(v))
    throw UsageError("option '" + opt + "' needs a number, not '" + text + "'");
  return v;
}

long long integer(const std::string& opt, const char* text, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi)
    throw UsageError("option '" + opt + "' needs an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", not '" + text + "'");
  return v;
}

}  // namespace

const char* help_text() {
  return
      "usage: mesher INPUT [options] -o OUTPUT [-o OUTPUT2 ...]\n"
      "       mesher --check MESHFILE\n"
      "\n"
      "INPUT is a CSG geometry (.geo, Netgen's algebraic3d language) or a 2D\n"
      "geometry (.in2d, Netgen's splinecurves2dv2), recognised by content.\n"
      "The output format follows each OUTPUT's extension: .vol (Netgen),\n"
      ".msh (Gmsh), .vtu (ParaView), .mesh (Medit), .stl (surface only).\n"
      "\n"
      "options (default in brackets):\n"
      "  -o, --output FILE        write the mesh to FILE; repeatable\n"
      "  -h, --maxh H             global maximal mesh size [from the geometry]\n"
      "      --grading G          how fast the mesh size may change, 0..1 [0.3]\n"
      "      --curvature-safety S h at most radius of curvature / S [2]\n"
      "      --torus-factor F     on a torus the radius rule uses curvature\n"
      "                           safety x F (2: h <= minor radius / 4; 1: as on\n"
      "                           other surfaces) [2]\n"
      "      --chordal-error E    chordal rule: the sag h^2/(8 radius) of a mesh\n"
      "                           edge on a curved surface or edge at most E * the\n"
      "                           global h (-h), 0 turns it off [0.02]\n"
      "      --curvature-scope S  point: the curvature rules use the curvature at\n"
      "                           each place; surface: a surface's largest (on a\n"
      "                           surface of bounded curvature, as Netgen on\n"
      "                           quadrics) on all its faces [surface]\n"
      "      --segments-per-edge N  h on an edge at most its length / N (a short\n"
      "                           edge gets about N segments), 0: off [0]\n"
      "      --fineness F         one of Netgen's presets [none]: very-coarse,\n"
      "                           coarse, moderate, fine, very-fine set\n"
      "                           --curvature-safety, --segments-per-edge and\n"
      "                           --grading to 1 0.3 0.7, 1.5 0.5 0.5, 2 1 0.3,\n"
      "                           3 2 0.2, 5 3 0.1; those options given\n"
      "                           explicitly win\n"
      "      --meshsize-file FILE local h from a file (Netgen's -meshsizefile):\n"
      "                           N, N lines 'x y z h', M, M lines\n"
      "                           'x1 y1 z1 x2 y2 z2 h' (points and segments),\n"
      "                           graded like the other sizes (.geo input)\n"
      "      --optimize-steps N   mesh improvement sweeps, 0 turns it off [3]\n"
      "      --stage S            stop after points|edges|surface|volume [volume]\n"
      "      --report FILE.json   write a machine-readable report (also on failure)\n"
      "      --msh-version V      4.1 or 2.2 for .msh output [4.1]\n"
      "      --order N            1: linear elements; 2: second order, curved\n"
      "                           (10-node tets, 6-node triangles, 3-node\n"
      "                           segments, mid-edge nodes on the surfaces,\n"
      "                           edges and curves; .stl stays linear) [1]\n"
      "      --threads N          threads for the faces, the volume front (domains,\n"
      "                           cells of a split domain), the improvements [1]\n"
      "                           (the mesh is the same for any N)\n"
      "      --regions K          cells of a split domain, and parts of the\n"
      "                           volume improvement [0: 2 from ~150k tets]\n"
      "                           (slabs across its longest, then its second\n"
      "                           axis, seams closed after): the mesh depends on\n"
      "                           K, never on --threads; 1: no split\n"
      "      --prisms MODE        identify closesurfaces' prism layers: keep (prisms\n"
      "                           and quads in the files) or split (each prism as 3\n"
      "                           tets, each quad as 2 triangles: tets only)\n"
      "      --core MODE          a lattice core of the volume's interior: tets of\n"
      "                           a body-centred cubic lattice fill it where the\n"
      "                           size field is flat, 0.5 h away from the\n"
      "                           surface, and the front meshes the shell (on:\n"
      "                           every domain; auto: domains of about 50k tets\n"
      "                           or more; off: the front alone) [auto]\n"
      "      --core-repairs N     a core whose shell needs N local repairs is\n"
      "                           given up and the domain meshed again by the\n"
      "                           front alone; 0: never [8]\n"
      "      --max-front-steps N  give a front up, as failed, after N steps; for\n"
      "                           seeing where a front gets to [0: automatic]\n"
      "      --max-elements N     refuse a mesh estimated (box size / h) to have\n"
      "                           more elements, 0: no limit [50000000]; a\n"
      "                           surface or volume run stops past 10 times\n"
      "                           its estimate from the size field (+1000)\n"
      "      --force              mesh even above --max-elements, no run limit\n"
      "      --estimate-scale STAGE=F\n"
      "                           (for tests) multiply the surface or volume\n"
      "                           stage's estimate by F before its run limit\n"
      "                           is taken (STAGE surface or volume) [1]\n"
      "      --interpret          match rules with the table interpreter instead\n"
      "                           of the generated matchers (for rule authors)\n"
      "      --check MESHFILE     validate an existing mesh and print its quality\n"
      "  -q, --quiet              no progress and no summary\n"
      "  -v, --verbose            more detail: progress lines every second in a log,\n"
      "                           the volume front's counters (see volume_front)\n"
      "      --help, --version\n"
      "\n"
      "report (--report FILE.json, written also on failure): \"ok\", \"error\" (what\n"
      "failed, stage and place), \"special_points\", \"edges\", \"surface\" (faces,\n"
      "triangles, min_angle, closed), \"volume\" (tets, points, volume, min and max\n"
      "dihedral, radius_ratio_mean, pct_min_dihedral_below_20), \"volume_front\" (the\n"
      "tetrahedral front's counters, also when it fails: steps, applied rules,\n"
      "class_raises, highest_class, repairs, removed_tets, cavity_fills, failed_fills,\n"
      "flat_tets, parked, max_front, the grown star's work: fill_calls, fill_apexes,\n"
      "fill_cone_tets, fill_growths, fill_grown_tets (tets removed while growing),\n"
      "matches, gathered_faces, zone_rejects, real_rejects, quality_rejects,\n"
      "cached_rejects, fallbacks, blocked_retries, blocked_skips (steps with no\n"
      "gather: every blocker still there), steps_per_tet, and per quality\n"
      "class steps_in_class and applied_in_class; of a split domain set_aside,\n"
      "cell_steps per cell and phase, serial_steps), \"volume_improve\" (before/after\n"
      "quality, moves, swaps), \"second_order\" (with --order 2: mid_nodes, on_surface,\n"
      "on_edge, projection_failures, corrected_tets/_triangles (a mid node pulled\n"
      "back to keep the Jacobian positive), straightened_tets/_triangles,\n"
      "pulled_back_nodes, min_jacobian_ratio, curved_measure), \"points\", \"tets\", \"triangles\",\n"
      "\"elements_per_domain\", \"quality\"\n"
      "(with the ten-bin histogram), \"timings_s\" (seconds per stage).\n"
      "\n"
      "exit status: 0 mesh written (or --check passed); 1 meshing failed (or the\n"
      "checked mesh is invalid); 2 bad input or usage.\n";
}

Options parse_options(int argc, const char* const* argv) {
  Options o;
  bool set_safety = false, set_segments = false, set_grading = false;
  auto value = [&](int& i, const std::string& opt) -> const char* {
    if (i + 1 >= argc) throw UsageError("option '" + opt + "' needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    // --opt=value is the same as --opt value.
    std::string inline_value;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      inline_value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
    }
    auto val = [&]() -> const char* { return inline_value.empty() ? value(i, a) : inline_value.c_str(); };
    if (a == "--help") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "-o" || a == "--output") {
      o.outputs.push_back(val());
    } else if (a == "-h" || a == "--maxh") {
      o.maxh = number(a, val());
      if (!(o.maxh > 0)) throw UsageError("option '" + a + "' needs a mesh size > 0");
    } else if (a == "--grading") {
      o.grading = number(a, val());
      if (o.grading < 0 || o.grading > 1) throw UsageError("option '--grading' needs a value from 0 to 1");
      set_grading = true;
    } else if (a == "--curvature-safety") {
      o.curvature_safety = number(a, val());
      if (!(o.curvature_safety > 0)) throw UsageError("option '--curvature-safety' needs a value > 0");
      set_safety = true;
    } else if (a == "--torus-factor") {
      o.torus_factor = number(a, val());
      if (!(o.torus_factor >= 1)) throw UsageError("option '--torus-factor' needs a value >= 1");
    } else if (a == "--chordal-error") {
      o.chordal_error = number(a, val());
      if (!(o.chordal_error >= 0)) throw UsageError("option '--chordal-error' needs a value >= 0");
    } else if (a == "--segments-per-edge") {
      o.segments_per_edge = number(a, val());
      if (!(o.segments_per_edge >= 0)) throw UsageError("option '--segments-per-edge' needs a value >= 0");
      set_segments = true;
    } else if (a == "--fineness") {
      o.fineness = val();
      bool known = false;
      for (const Fineness& f : kFineness) known = known || o.fineness == f.name;
      if (!known)
        throw UsageError("option '--fineness' needs very-coarse, coarse, moderate, fine or very-fine, not '" +
                         o.fineness + "'");
    } else if (a == "--meshsize-file") {
      o.meshsize_file = val();
      if (o.meshsize_file.empty()) throw UsageError("option '--meshsize-file' needs a file name");
    } else if (a == "--curvature-scope") {
      const std::string v = val();
      if (v == "point") o.surface_curvature = false;
      else if (v == "surface") o.surface_curvature = true;
      else throw UsageError("option '--curvature-scope' needs point or surface");
    } else if (a == "--optimize-steps") {
      o.optimize_steps = static_cast<int>(integer(a, val(), 0, 1000));
    } else if (a == "--stage") {
      const std::string s = val();
      if (s == "points") o.stage = Stage::Points;
      else if (s == "edges") o.stage = Stage::Edges;
      else if (s == "surface") o.stage = Stage::Surface;
      else if (s == "volume") o.stage = Stage::Volume;
      else throw UsageError("option '--stage' takes points, edges, surface or volume, not '" + s + "'");
    } else if (a == "--report") {
      o.report = val();
    } else if (a == "--msh-version") {
      const std::string s = val();
      if (s == "4.1" || s == "4") o.msh_version = 41;
      else if (s == "2.2" || s == "2") o.msh_version = 22;
      else throw UsageError("option '--msh-version' takes 4.1 or 2.2, not '" + s + "'");
    } else if (a == "--order") {
      o.order = static_cast<int>(integer(a, val(), 1, 2));
    } else if (a == "--threads") {
      o.threads = static_cast<int>(integer(a, val(), 1, 256));
    } else if (a == "--regions") {
      o.regions = static_cast<int>(integer(a, val(), 0, 256));
    } else if (a == "--prisms") {
      o.prisms = val();
      if (o.prisms != "keep" && o.prisms != "split")
        throw UsageError("option '--prisms' needs keep or split, not '" + o.prisms + "'");
    } else if (a == "--core") {
      o.core = val();
      if (o.core != "auto" && o.core != "on" && o.core != "off")
        throw UsageError("option '--core' needs auto, on or off, not '" + o.core + "'");
    } else if (a == "--core-repairs") {
      o.core_repairs = static_cast<int>(integer(a, val(), 0, 1000000000));
    } else if (a == "--max-front-steps") {
      o.max_front_steps = integer(a, val(), 0, 1000000000000L);
    } else if (a == "--max-elements") {
      o.max_elements = integer(a, val(), 0, 1000000000000000L);
    } else if (a == "--force") {
      o.force = true;
    } else if (a == "--estimate-scale") {
      const std::string v = val();
      const size_t eq = v.find('=');
      const std::string stage = v.substr(0, eq);
      if (eq == std::string::npos || (stage != "surface" && stage != "volume"))
        throw UsageError("option '--estimate-scale' needs surface=F or volume=F, not '" + v + "'");
      const double f = number(a, v.substr(eq + 1).c_str());
      if (!(f > 0) || !std::isfinite(f)) throw UsageError("option '--estimate-scale' needs a factor F > 0");
      (stage == "surface" ? o.surface_estimate_scale : o.volume_estimate_scale) = f;
    } else if (a == "--check") {
      o.check_file = val();
    } else if (a == "--interpret") {
      o.interpret = true;
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (a == "-v" || a == "--verbose") {
      o.verbose = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (see mesher --help)");
    } else if (o.input.empty()) {
      o.input = a;
    } else {
      throw UsageError("more than one input file: '" + o.input + "' and '" + a + "'");
    }
  }
  for (const Fineness& f : kFineness)
    if (o.fineness == f.name) {
      if (!set_safety) o.curvature_safety = f.curvature_safety;
      if (!set_segments) o.segments_per_edge = f.segments_per_edge;
      if (!set_grading) o.grading = f.grading;
    }
  if (o.help || o.version) return o;
  if (o.check_file.empty() && o.input.empty()) throw UsageError("no input file (see mesher --help)");
  if (!o.check_file.empty() && !o.input.empty())
    throw UsageError("--check takes a mesh file and no geometry input");
  return o;
}

}  // namespace mg::app
