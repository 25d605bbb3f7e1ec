#include "app/summary.h"

#include <algorithm>
#include <cstdio>

#include "mesh/element_quality.h"

namespace mg::app {
namespace {

const char* kind_name(Summary::Kind k) {
  switch (k) {
    case Summary::Kind::Plane: return "plane";
    case Summary::Kind::Surface: return "surface";
    case Summary::Kind::Volume: return "volume";
  }
  return "?";
}

std::string count_map_json(const std::map<int, long long>& m) {
  std::string s = "{";
  bool first = true;
  for (const auto& [k, n] : m) {
    s += (first ? "\"" : ", \"") + std::to_string(k) + "\": " + std::to_string(n);
    first = false;
  }
  return s + "}";
}

std::string count_map_text(const std::map<int, long long>& m) {
  std::string s;
  for (const auto& [k, n] : m) s += (s.empty() ? "" : ", ") + std::to_string(k) + ": " + std::to_string(n);
  return s;
}

}  // namespace

double StageTimes::total() const {
  double t = 0;
  for (const auto& [stage, s] : seconds) t += s;
  return t;
}

std::string StageTimes::to_json() const {
  std::string out = "{";
  for (size_t i = 0; i < seconds.size(); ++i)
    out += (i ? ", " : "") + json_string(seconds[i].first) + ": " + json_number(seconds[i].second);
  return out + "}";
}

Summary summarize(const Mesh& m, const StageTimes& times, const check::TetQuality* tets) {
  Summary s;
  s.kind = m.dim() == 2                                   ? Summary::Kind::Plane
           : m.num_tets() > 0 || m.num_prisms() > 0 ? Summary::Kind::Volume
                                                    : Summary::Kind::Surface;
  s.prisms = m.num_prisms();
  s.quads = m.num_quads();
  if (s.prisms > 0) {
    s.prism_min_dihedral = 180;
    for (Index i = 0; i < m.num_prisms(); ++i) {
      s.prism_min_dihedral = std::min(s.prism_min_dihedral, prism_min_dihedral(m, i));
      s.prism_max_aspect = std::max(s.prism_max_aspect, prism_aspect(m, i));
    }
  }
  s.points = m.num_points();
  s.tets = m.num_tets();
  s.triangles = m.num_triangles();
  s.segments = m.num_segments();
  s.times = times;
  for (const Triangle& t : m.triangles())
    s.triangle_area += triangle_area(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]));
  if (s.kind == Summary::Kind::Volume) {
    for (const Tet& t : m.tets()) ++s.per_domain[t.domain];
    for (const Prism& p : m.prisms()) ++s.per_domain[p.domain];
    s.tet_quality = tets ? *tets : check::tet_mesh_quality(m);
  } else {
    s.triangle_quality = check::triangle_mesh_quality(m);
  }
  if (s.kind == Summary::Kind::Plane) {
    for (const Triangle& t : m.triangles()) ++s.per_domain[t.domain];
  } else {
    for (const Triangle& t : m.triangles()) {
      if (t.face < 0 || t.face >= m.num_face_descriptors()) continue;
      const FaceDescriptor& f = m.face_descriptor(t.face);
      ++s.per_surface[f.surface];
      if (s.kind == Summary::Kind::Surface) {
        if (f.domain_in > 0) ++s.per_domain[f.domain_in];
        if (f.domain_out > 0 && f.domain_out != f.domain_in) ++s.per_domain[f.domain_out];
      }
    }
  }
  return s;
}

std::string to_text(const Summary& s, const std::string& input) {
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s: %s mesh, %lld points", input.c_str(), kind_name(s.kind), s.points);
  out += buf;
  if (s.tets) out += ", " + std::to_string(s.tets) + " tets";
  if (s.prisms) out += ", " + std::to_string(s.prisms) + " prisms";
  out += ", " + std::to_string(s.triangles) + (s.kind == Summary::Kind::Plane ? " triangles" : " surface triangles");
  if (s.quads) out += ", " + std::to_string(s.quads) + " surface quads";
  out += ", " + std::to_string(s.segments) + (s.kind == Summary::Kind::Plane ? " boundary segments" : " edge segments");
  out += "\n";
  const char* unit = s.kind != Summary::Kind::Volume ? "triangles" : s.prisms ? "elements" : "tets";
  const size_t nd = s.per_domain.size();
  out += "  " + std::string(s.kind == Summary::Kind::Surface ? "boundary triangles" : unit) + " per domain (" +
         std::to_string(nd) + (nd == 1 ? " domain" : " domains") + "): " + count_map_text(s.per_domain) + "\n";
  if (!s.per_surface.empty())
    out += "  triangles per surface: " + count_map_text(s.per_surface) + "\n";
  if (s.prisms) {
    std::snprintf(buf, sizeof buf, "  prisms: min dihedral %.2f degrees, max aspect (longest / shortest edge) %.3g\n",
                  s.prism_min_dihedral, s.prism_max_aspect);
    out += buf;
  }
  out += "  time:";
  bool first = true;
  for (const auto& [stage, sec] : s.times.seconds) {
    std::snprintf(buf, sizeof buf, "%s %s %.3f s", first ? "" : ",", stage.c_str(), sec);
    out += buf;
    first = false;
  }
  std::snprintf(buf, sizeof buf, "; total %.3f s\n", s.times.total());
  out += buf;
  // check::to_string gives the measures and the histogram, unindented.
  const std::string q = s.kind == Summary::Kind::Volume ? check::to_string(s.tet_quality)
                                                        : check::to_string(s.triangle_quality);
  size_t a = 0;
  while (a < q.size()) {
    size_t b = q.find('\n', a);
    if (b == std::string::npos) b = q.size();
    out += "  " + q.substr(a, b - a) + "\n";
    a = b + 1;
  }
  return out;
}

void add_to_report(const Summary& s, Report& rep) {
  rep.set("mesh_kind", kind_name(s.kind));
  rep.set("points", s.points);
  rep.set("tets", s.tets);
  rep.set("triangles", s.triangles);
  rep.set("segments", s.segments);
  if (s.prisms || s.quads) {
    rep.set("prisms", s.prisms);
    rep.set("quads", s.quads);
    rep.set_json("prism_quality", "{\"min_dihedral\": " + json_number(s.prism_min_dihedral) +
                                      ", \"max_aspect\": " + json_number(s.prism_max_aspect) + "}");
  }
  rep.set("triangle_area", s.triangle_area);
  rep.set_json("elements_per_domain", count_map_json(s.per_domain));
  if (s.kind != Summary::Kind::Plane) rep.set_json("triangles_per_surface", count_map_json(s.per_surface));
  rep.set("quality_measure", s.kind == Summary::Kind::Volume ? "min_dihedral" : "min_angle");
  rep.set_json("quality", s.kind == Summary::Kind::Volume ? check::to_json(s.tet_quality)
                                                          : check::to_json(s.triangle_quality));
  rep.set_json("timings_s", s.times.to_json());
  rep.set("time_total_s", s.times.total());
}

}  // namespace mg::app
