#include "app/csg_pipeline.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/plane_pipeline.h"
#include "app/progress.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/edge_output.h"
#include "edges/find_edges.h"
#include "io/atomic_file.h"
#include "size3d/meshsize_file.h"
#include "io/write_mesh.h"
#include "app/second_order.h"
#include "curve/csg_curving.h"
#include "check/mesh_check.h"
#include "surface/mesh_surfaces.h"
#include "app/size_estimate.h"
#include "app/summary.h"
#include "app/volume_stage.h"

namespace mg::app {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string list(const std::vector<long>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::string int_list(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

// One object per edge, for the later stages and for checking by hand: its
// surfaces, length, pieces, domains and faces (surface, domains where f < 0
// and f > 0, whether the edge runs counterclockwise around the face).
std::string edge_list_json(const edges::EdgeSet& es) {
  std::string s = "[";
  for (size_t i = 0; i < es.edges.size(); ++i) {
    const edges::Edge& e = es.edges[i];
    s += std::string(i ? ",\n    " : "\n    ") + "{\"surfaces\": " +
         int_list({e.surfaces[0], e.surfaces[1]}) + ", \"closed\": " + (e.closed ? "true" : "false") +
         ", \"length\": " + json_number(e.length) + ", \"segments\": " +
         std::to_string(e.points.size() - 1) + ", \"domains\": " + int_list(e.domains()) + ", \"faces\": [";
    for (size_t k = 0; k < e.faces.size(); ++k) {
      const edges::EdgeFace& f = e.faces[k];
      s += std::string(k ? ", " : "") + "{\"surface\": " + std::to_string(f.surface) +
           ", \"in\": " + std::to_string(f.domain_in) + ", \"out\": " + std::to_string(f.domain_out) +
           ", \"ccw\": " + (e.runs_ccw(f) ? "true" : "false") + "}";
    }
    s += "]}";
  }
  return s + (es.edges.empty() ? "]" : "\n  ]");
}

// --stage surface (issue 5): mesh all faces, check the result (closed,
// oriented, no intersections, points on their surfaces), write -o files.
int run_surface_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, StageTimes& times,
                      Report& rep, Mesh* keep, SecondOrder* keep_so) {
  auto t = std::chrono::steady_clock::now();
  Progress progress("surface", o, "triangles", &times);
  surface::SurfaceOptions so = surface_options(o);
  // The size field first: the triangle limit comes from it (issue 20).
  const size3d::SizeField3d field(g, es, size_options(o));
  const double estimate = o.surface_estimate_scale * estimate_surface_triangles(g, es, field);
  so.max_triangles = element_run_limit(estimate, o);
  so.limit_why = run_limit_why(estimate, so.max_triangles, o);
  so.progress = [&progress](long long triangles) {
    progress.update(triangles);
    progress.check_cancel();
  };
  surface::SurfaceResult sr = surface::mesh_surfaces(g, es, field, so);
  sr.mesh.clear_prisms();  // identify closesurfaces: the surface keeps the layer's quads, not its prisms
  if (sr.ok)
    progress.done(sr.mesh.num_triangles());
  else
    progress.fail();
  const Mesh& m = sr.mesh;
  auto surface_json = [&](bool closed) {
    return "{\"faces\": " + std::to_string(m.num_face_descriptors()) + ", \"triangles\": " +
           std::to_string(m.num_triangles()) + ", \"points\": " + std::to_string(m.num_points()) +
           ", \"min_angle\": " + json_number(sr.stats.min_angle) + ", \"min_angle_before_improve\": " +
           json_number(sr.stats.min_angle_before) + ", \"improved\": " + (sr.stats.improved ? "true" : "false") +
           ", \"closed\": " + (closed ? "true" : "false") + ", \"applied\": " + std::to_string(sr.stats.applied) +
           ", \"class_raises\": " + std::to_string(sr.stats.class_raises) + ", \"repairs\": " +
           std::to_string(sr.stats.repairs) + ", \"highest_class\": " + std::to_string(sr.stats.highest_class) + "}";
  };
  auto failed = [&](const std::string& what) {
    std::cerr << "mesher: error: surface: " << what << "\n";
    rep.set_json("surface", surface_json(false));
    rep.set_json("timings_s", times.to_json());
    rep.set("ok", false);
    rep.set("error", "surface: " + what);
    return 1;
  };
  if (!sr.ok) return failed(sr.error);
  require_nonempty_tlos(g, m);
  t = std::chrono::steady_clock::now();
  check::Options co;
  co.threads = o.threads;  // the same report for any count
  const check::Report cr = check::check_surface_mesh(m, co);
  Index where = -1;
  const auto bb = m.bounding_box();
  const double diag = std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
  const double dist = surface::max_surface_distance(g, m, &where);
  times.add("check", since(t));
  if (!cr.ok) return failed("check: " + cr.to_string());
  if (!(dist <= 1e-10 * diag)) {
    const Vec3& p = m.point(where);
    char buf[200];
    std::snprintf(buf, sizeof buf, "point %d at (%.12g, %.12g, %.12g) is %.3g off its surface", where, p[0], p[1],
                  p[2], dist);
    return failed(buf);
  }
  rep.set_json("surface", surface_json(true));
  // --order 2: 6-node triangles and 3-node segments on the geometry.
  SecondOrder so2;
  curve::CurveStats cs;
  if (const std::string bad = csg_second_order_stage(o, g, es, m, times, rep, so2, cs); !bad.empty())
    return failed("second order: " + bad);
  t = std::chrono::steady_clock::now();
  io::WriteOptions wo;
  wo.msh_version = o.msh_version == 22 ? io::MshVersion::V22 : io::MshVersion::V41;
  if (o.order == 2) wo.second_order = &so2;
  for (const std::string& f : o.outputs) io::write_mesh(m, f, wo);
  times.add("write", since(t));
  // The same summary as the plane and volume runs (issue 7): points,
  // triangles per surface and per domain, time per stage, the ten-bin
  // histogram of the triangles' minimum angles; its figures in the report.
  const Summary sum = summarize(m, times);
  rep.set("ok", true);
  add_to_report(sum, rep);
  rep.set_json("timings_s", times.to_json());
  if (!o.quiet) {
    std::cerr << to_text(sum, o.input);
    if (o.order == 2) std::cerr << second_order_text(m, cs);
    for (const std::string& f : o.outputs) std::cerr << "wrote " << f << "\n";
  }
  if (keep) *keep = std::move(sr.mesh);
  if (keep_so && o.order == 2) *keep_so = std::move(so2);
  return 0;
}

}  // namespace

int run_csg(const Options& o, Report& rep) { return run_csg(o, nullptr, rep, nullptr); }

int run_csg(const Options& o, const csg::Geometry* given, Report& rep, Mesh* keep, SecondOrder* keep_so) {
  if (!o.meshsize_file.empty() && !o.meshsize) {
    // Read once, before any work: a bad file is an input error (exit 2).
    Options with = o;
    with.meshsize = std::make_shared<const size3d::MeshSizeFile>(size3d::read_meshsize_file(o.meshsize_file));
    return run_csg(with, given, rep, keep, keep_so);
  }
  if (!keep && o.outputs.empty() && o.report.empty()) {
    std::cerr << "mesher: error: no output: give -o FILE.vtu (or --report FILE.json)\n";
    return 2;
  }
  const bool want_volume = o.stage == Stage::Volume;
  const bool want_surface = o.stage == Stage::Surface || want_volume;
  for (const std::string& f : o.outputs)
    if (!want_surface && io::format_of(f) != io::MeshFormat::Vtu) {
      std::cerr << "mesher: error: output '" << f
                << "': the points and edges stages write only .vtu files\n";
      return 2;
    }
  if (o.order == 2 && !want_surface) {
    std::cerr << "mesher: error: --order 2 needs the surface or volume stage (the points and edges stages have "
                 "no elements)\n";
    return 2;
  }
  const bool want_edges = o.stage == Stage::Edges || want_surface;
  rep.set("input", o.input);
  rep.set("dimension", 3);
  rep.set("threads", o.threads);
  rep.set("regions", o.regions);
  rep.set("stage", want_volume ? "volume" : want_surface ? "surface" : want_edges ? "edges" : "points");
  StageTimes times;

  auto t = std::chrono::steady_clock::now();
  csg::Geometry parsed;
  if (!given) {
    parsed = csg::parse_file(o.input);
    times.add("read", since(t));
  }
  const csg::Geometry& g = given ? *given : parsed;
  {
    // The size rules in force (section 6): global h, grading, the radius and
    // the chordal curvature rules (chord_tolerance = chordal_error * h).
    const double hg = o.maxh > 0 ? o.maxh : edges::geometry_scale(g);
    rep.set_json("size", "{\"maxh\": " + json_number(hg) + ", \"grading\": " + json_number(o.grading) +
                             ", \"curvature_safety\": " + json_number(o.curvature_safety) +
                             ", \"torus_factor\": " + json_number(o.torus_factor) +
                             ", \"chordal_error\": " + json_number(o.chordal_error) +
                             ", \"chord_tolerance\": " + json_number(o.chordal_error * hg) +
                             ", \"curvature_scope\": \"" + (o.surface_curvature ? "surface" : "point") +
                             "\", \"segments_per_edge\": " + json_number(o.segments_per_edge) +
                             ", \"fineness\": \"" + (o.fineness.empty() ? "none" : o.fineness) + "\"" +
                             ", \"meshsize_points\": " + std::to_string(o.meshsize ? o.meshsize->points.size() : 0) +
                             ", \"meshsize_segments\": " +
                             std::to_string(o.meshsize ? o.meshsize->segments.size() : 0) + "}");
  }
  if (want_surface) {
    // an h far below the object's size: refuse with the estimate (exit 2)
    const std::string too_many = element_limit_error(estimate_csg_elements(g, o.maxh, want_volume), o,
                                                     want_volume ? "tetrahedra" : "surface triangles");
    if (!too_many.empty()) throw csg::ParseError(o.input + ": error: " + too_many);
  }

  t = std::chrono::steady_clock::now();
  const csg::SpecialPoints sp = csg::find_special_points(g);
  times.add("special_points", since(t));
  const long nc = sp.count(csg::SpecialPoint::Kind::Cross);
  const long ne = sp.count(csg::SpecialPoint::Kind::Extremal);
  const long nd = sp.count(csg::SpecialPoint::Kind::Degenerate);
  rep.set_json("special_points", "{\"crosspoints\": " + std::to_string(nc) + ", \"extremal_points\": " +
                                     std::to_string(ne) + ", \"degenerate_points\": " + std::to_string(nd) + "}");
  rep.set_json("boxes_per_level", "{\"crosspoints\": " + list(sp.cross.boxes_per_level) +
                                      ", \"extremal_points\": " + list(sp.extremal.boxes_per_level) +
                                      ", \"degenerate_points\": " + list(sp.degenerate.boxes_per_level) + "}");
  const bool truncated = sp.cross.truncated || sp.extremal.truncated || sp.degenerate.truncated;
  rep.set("special_points_truncated", truncated);
  if (truncated && !o.quiet)
    std::cerr << "mesher: warning: a special-point bisection gave up (too many boxes on a level: "
                 "surfaces touching along a curve?); some special points may be missing\n";

  edges::EdgeSet es;
  es.vertices = sp.vertices;
  if (want_edges) {
    t = std::chrono::steady_clock::now();
    edges::EdgeOptions eo;
    eo.maxh = o.maxh;
    eo.curvature_safety = o.curvature_safety;
    eo.torus_factor = o.torus_factor;
    eo.chordal_error = o.chordal_error;
    eo.segments_per_edge = o.segments_per_edge;
    es = edges::find_edges(g, sp, eo);
    times.add("edges", since(t));
    rep.set("edges", static_cast<long long>(es.edges.size()));
    rep.set("edge_length_total", es.total_length());
    rep.set("edge_segments", static_cast<long long>(es.num_segments()));
    rep.set_json("edge_list", edge_list_json(es));
  }
  rep.set_json("timings_s", times.to_json());
  if (!es.problems.empty()) {
    std::string all;
    for (const std::string& p : es.problems) {
      std::cerr << "mesher: error: edges: " << p << "\n";
      all += (all.empty() ? "" : "; ") + p;
    }
    rep.set("ok", false);
    rep.set("error", "edges: " + all);
    return 1;
  }

  if (o.control) o.control->throw_if_cancelled();
  if (want_volume) return run_volume_stage(o, g, es, times, rep, keep, keep_so);
  if (want_surface) return run_surface_stage(o, g, es, times, rep, keep, keep_so);

  t = std::chrono::steady_clock::now();
  for (const std::string& f : o.outputs) {
    io::AtomicFile out(f);
    edges::write_edges_vtu(out.stream(), sp, es.edges);
    out.commit();
  }
  times.add("write", since(t));
  rep.set("ok", true);
  rep.set_json("timings_s", times.to_json());

  if (!o.quiet) {
    double total = 0;
    for (const auto& [stage, sec] : times.seconds) total += sec;
    std::cout << o.input << ": " << nc << " crosspoints, " << ne << " extremal points, " << nd
              << " degenerated points";
    if (want_edges)
      std::printf("; %zu edges of total length %.6g in %ld segments", es.edges.size(), es.total_length(),
                  es.num_segments());
    std::printf("; %.3f s (", total);
    bool first = true;
    for (const auto& [stage, sec] : times.seconds) {
      std::printf("%s%s %.3f", first ? "" : ", ", stage.c_str(), sec);
      first = false;
    }
    std::printf(").\n");
    std::fflush(stdout);
    for (const std::string& f : o.outputs) std::cout << "wrote " << f << "\n";
  }
  return 0;
}

}  // namespace mg::app
