// The summary at the end of a run (issue 7, "What a person sees"): points,
// elements per type and per domain, time per stage and a ten-bin quality
// histogram (minimum angle per triangle, minimum dihedral angle per tet),
// built from the finished Mesh, so the same code serves 2D, surface and
// volume meshes. Printed as text on stderr (unless --quiet) and stored in
// the --report JSON with the same figures.
//
//   mg::app::StageTimes times;              // filled by Progress::done() or add()
//   mg::app::Summary s = mg::app::summarize(mesh, times);
//   std::cerr << mg::app::to_text(s, input);
//   mg::app::add_to_report(s, rep);
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/report.h"
#include "check/quality.h"
#include "mesh/mesh.h"

namespace mg::app {

// Wall time per stage, in the order the stages ran.
struct StageTimes {
  std::vector<std::pair<std::string, double>> seconds;
  void add(const std::string& stage, double s) { seconds.emplace_back(stage, s); }
  double total() const;
  std::string to_json() const;  // {"read": 0.001, ...}
};

struct Summary {
  enum class Kind { Plane, Surface, Volume };
  Kind kind = Kind::Plane;
  long long points = 0, tets = 0, triangles = 0, segments = 0;
  // identify closesurfaces' layers, their quality apart from the tets'
  // (mesh/element_quality.h): smallest dihedral angle, largest aspect.
  long long prisms = 0, quads = 0;
  double prism_min_dihedral = 0, prism_max_aspect = 0;
  double triangle_area = 0;  // sum over the triangles (2D: the area meshed)
  // Volume: tets per domain; plane: triangles per domain; surface: the
  // triangles bounding each domain (a triangle between two domains counts
  // for both).
  std::map<int, long long> per_domain;
  // 3D: triangles per surface (face descriptor's surface number).
  std::map<int, long long> per_surface;
  StageTimes times;
  // The histogram's measure: tets (Volume) or triangles (Plane, Surface).
  check::TetQuality tet_quality;
  check::TriangleQuality triangle_quality;
};

// tets: the tets' quality if the caller has it for m as it is now (else it
// is measured here).
Summary summarize(const Mesh& m, const StageTimes& times, const check::TetQuality* tets = nullptr);
// A few lines plus the histogram, every line ending in '\n'.
std::string to_text(const Summary& s, const std::string& input);
// Keys: "mesh_kind", "points", "tets", "triangles", "segments",
// "triangle_area",
// "elements_per_domain" {"1": n, ...}, "triangles_per_surface" (3D),
// "quality" (check::to_json: the histogram under
// "min_angle_histogram" or "min_dihedral_histogram"), "timings_s",
// "time_total_s".
void add_to_report(const Summary& s, Report& rep);

}  // namespace mg::app
