#include "app/volume_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/progress.h"
#include "app/second_order.h"
#include "app/size_estimate.h"
#include "check/mesh_check.h"
#include "check/quality.h"
#include "curve/csg_curving.h"
#include "csg/parse_error.h"
#include "front3d/insert_point.h"
#include "front3d/volume_mesher.h"
#include "improve/volume_improve.h"
#include "io/write_mesh.h"
#include "mesh/element_quality.h"
#include "mesh/prism_split.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace mg::app {
namespace {

std::string volume_json(const Mesh& m, const check::TetQuality& q) {
  // check::to_json has issue 6's field names; add the point count, and the
  // prisms of identify closesurfaces (their volume apart from the tets').
  std::string s = check::to_json(q);
  std::string prisms;
  if (m.num_prisms() > 0) {
    double v = 0;
    for (const Prism& p : m.prisms())
      for (const auto& t : split_prism(p.v))
        v += tet_volume(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
    prisms = "\"prisms\": " + std::to_string(m.num_prisms()) + ", \"prism_volume\": " + json_number(v) + ", ";
  }
  return "{\"points\": " + std::to_string(m.num_points()) + ", " + prisms + s.substr(1);
}

// The peak resident set after each stage (issue 8's memory goal): the
// high-water mark only rises, so the stage after which it first reaches its
// final value is the one that set it.
struct RssMarks {
  std::vector<std::pair<std::string, long long>> after;
  void mark(const std::string& stage) { after.emplace_back(stage, peak_rss_bytes()); }
  std::string to_json(long long tets) const {
    const long long peak = peak_rss_bytes();
    std::string s = "{\"peak_rss_bytes\": " + std::to_string(peak);
    if (tets > 0) s += ", \"peak_rss_bytes_per_tet\": " + json_number(static_cast<double>(peak) / tets);
    s += ", \"peak_rss_bytes_after\": {";
    for (size_t i = 0; i < after.size(); ++i)
      s += (i ? ", " : "") + json_string(after[i].first) + ": " + std::to_string(after[i].second);
    return s + "}}";
  }
};

}  // namespace

void require_nonempty_tlos(const csg::Geometry& g, const Mesh& m) {
  std::vector<char> seen(g.tlos.size() + 1, 0);
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const FaceDescriptor& f = m.face_descriptor(m.triangle(i).face);
    for (const int d : {f.domain_in, f.domain_out})
      if (d > 0 && d <= static_cast<int>(g.tlos.size())) seen[d] = 1;
  }
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (!seen[t + 1])
      throw csg::ParseError(csg::format_error(g.file, g.tlos[t].loc,
                                              "tlo '" + g.tlos[t].name +
                                                  "' is empty: its solid has no volume (no face of it was found)"));
}

size3d::SizeOptions size_options(const Options& o) {
  size3d::SizeOptions zo;
  zo.maxh = o.maxh;
  zo.grading = o.grading;
  zo.curvature_safety = o.curvature_safety;
  zo.torus_factor = o.torus_factor;
  zo.chordal_error = o.chordal_error;
  zo.surface_curvature = o.surface_curvature;
  zo.segments_per_edge = o.segments_per_edge;
  zo.meshsize = o.meshsize;
  return zo;
}

surface::SurfaceOptions surface_options(const Options& o) {
  surface::SurfaceOptions so;
  so.maxh = o.maxh;
  so.grading = o.grading;
  so.curvature_safety = o.curvature_safety;
  so.torus_factor = o.torus_factor;
  so.chordal_error = o.chordal_error;
  so.surface_curvature = o.surface_curvature;
  so.optimize_steps = o.optimize_steps;
  so.interpret = o.interpret;
  so.threads = o.threads;  // faces side by side; the mesh is the same
  // Prisms have no second-order form here: --order 2 splits them.
  so.split_prisms = o.prisms == "split" || o.order == 2;
  so.split_why = o.prisms == "split" ? "--prisms split" : "--order 2 (no second-order prisms)";
  return so;
}

int run_volume_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, StageTimes& times,
                     Report& rep, Mesh* keep, SecondOrder* keep_so) {
  RssMarks rss;
  auto failed = [&](const std::string& what) {
    std::cerr << "mesher: error: " << what << "\n";
    rep.set_json("timings_s", times.to_json());
    rep.set_json("memory", rss.to_json(0));
    rep.set("ok", false);
    rep.set("error", what);
    return 1;
  };

  // One size field for faces and tets, so the front meets the surface mesh
  // with matching lengths (section 6).
  const size3d::SizeOptions zo = size_options(o);
  Progress size_stage("size field", o, "sources", &times);
  const size3d::SizeField3d field(g, es, zo);
  size_stage.done(field.num_sources());
  rss.mark("size field");

  surface::SurfaceOptions so = surface_options(o);
  if (keep && !so.split_prisms) {
    // A library caller (the Python module) reads tets and triangles only.
    so.split_prisms = true;
    so.split_why = "a library caller's mesh (tets and triangles only)";
  }
  Progress surf("surface", o, "triangles", &times);
  const double surface_estimate = o.surface_estimate_scale * estimate_surface_triangles(g, es, field);
  so.max_triangles = element_run_limit(surface_estimate, o);
  so.limit_why = run_limit_why(surface_estimate, so.max_triangles, o);
  so.progress = [&](long long n) {
    surf.update(n);
    surf.check_cancel();
  };
  surface::SurfaceResult sr = surface::mesh_surfaces(g, es, field, so);
  if (!sr.ok) {
    surf.fail();  // the stage's line ends "failed" before the message (a terminal's line is open)
    return failed("surface: " + sr.error);
  }
  surf.done(sr.mesh.num_triangles());
  rss.mark("surface");
  Mesh& m = sr.mesh;
  require_nonempty_tlos(g, m);
  {
    Progress chk("surface check", o, "triangles", &times);
    check::Options co;
    co.threads = o.threads;  // the same report for any count
    const check::Report cr = check::check_surface_mesh(m, co);
    if (!cr.ok) {
      chk.fail();
      return failed("surface: the surface mesh failed its own check: " + cr.to_string());
    }
    Index where = -1;
    const auto bb = m.bounding_box();
    const double diag = std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
    const double dist = surface::max_surface_distance(g, m, &where);
    if (!(dist <= 1e-10 * diag)) {
      chk.fail();
      const Vec3& p = m.point(where);
      char buf[200];
      std::snprintf(buf, sizeof buf, "surface: point %d at (%.12g, %.12g, %.12g) is %.3g off its surface", where,
                    p[0], p[1], p[2], dist);
      return failed(buf);
    }
    chk.done(m.num_triangles());
  }
  rss.mark("surface check");
  rep.set_json("surface", "{\"faces\": " + std::to_string(m.num_face_descriptors()) + ", \"triangles\": " +
                              std::to_string(m.num_triangles()) + ", \"min_angle\": " +
                              json_number(sr.stats.min_angle) + ", \"closed\": true}");

  // mg::Vec3 (mesh) is an array, csg::Vec3 an Eigen vector.
  const std::function<double(const mg::Vec3&)> h = [&field](const mg::Vec3& x) {
    return field.h(csg::Vec3(x[0], x[1], x[2]));
  };
  front3d::VolumeOptions vo;
  vo.interpret = o.interpret;
  vo.max_steps = o.max_front_steps;  // 0: the front's own limit from the expected tet count
  vo.threads = o.threads;            // domains and cells side by side; the mesh is the same
  vo.regions = o.regions;            // the mesh depends on this
  // A lattice core (front3d/lattice_core.h) for large domains: below ~50k
  // tets the shell is most of the volume and the mesh stays the front's.
  // Not by default where singular entities grade the size (slope 1 - q,
  // 0.5 by default, beyond the grading the front is tuned for): the shell
  // between the core and the refinement got stuck near the entity (the
  // depth-first, skip-blocked shell steps against its tiny faces). Netgen's
  // boxcyl.geo at h 0.109: 26.7 s with the core (784 failed fills, 411
  // repairs) against 4.9 s without (17, 4), at h 0.0795 21 s against 5.9 s;
  // the shipped singular.geo at h 0.1: 7.0 s against 3.2 s and min dihedral
  // 20.4 against 22.8, at h 0.07 6.1 s against 6.7 s and 22.0 against 27.2
  // (235 repairs against 24); a brick with a post and its singular edge at
  // -factor=0.3 failed with the core (more tets than the limit). --core on
  // still makes one.
  const bool core_auto = o.core != "off" && o.core != "on";
  vo.lattice.min_expected = o.core == "off" || (core_auto && field.has_singular()) ? 0 : o.core == "on" ? 1 : 50000;
  vo.lattice.max_shell_repairs = o.core_repairs;
  Progress front("volume front", o, "tets", &times);
  vo.progress = [&](long long n) { front.update(n); };
  const double tet_estimate = o.volume_estimate_scale * estimate_tets(g, m, field);
  vo.max_tets = element_run_limit(tet_estimate, o);
  vo.limit_why = run_limit_why(tet_estimate, vo.max_tets, o);
  vo.tets_made = std::make_shared<std::atomic<long long>>(0);
  // Keys of their own: readers look up "tets" and "triangles" by name.
  rep.set_json("estimate", "{\"estimated_triangles\": " + json_number(surface_estimate) +
                               ", \"triangle_limit\": " + std::to_string(so.max_triangles) +
                               ", \"estimated_tets\": " + json_number(tet_estimate) +
                               ", \"tet_limit\": " + std::to_string(vo.max_tets) + "}");
  if (o.control) vo.cancel = &o.control->cancel;
  // identify closesurfaces: the prism layers are meshed already; the front
  // sees their faces as no domain's (restored after it).
  std::vector<FaceDescriptor> saved_faces;
  if (!sr.layer_domains.empty()) {
    auto is_layer = [&](int d) {
      return std::find(sr.layer_domains.begin(), sr.layer_domains.end(), d) != sr.layer_domains.end();
    };
    for (Index i = 0; i < m.num_face_descriptors(); ++i) {
      saved_faces.push_back(m.face_descriptor(i));
      FaceDescriptor& f = m.face_descriptor(i);
      if (is_layer(f.domain_in)) f.domain_in = 0;
      if (is_layer(f.domain_out)) f.domain_out = 0;
    }
  }
  const front3d::VolumeResult vr = front3d::mesh_volumes(m, h, vo);
  for (size_t i = 0; i < saved_faces.size(); ++i) m.face_descriptor(Index(i)) = saved_faces[i];
  {
    // The front's own counters: why a run is slow or stuck (section 5.1 steps,
    // class raises, repairs), machine-readable for the benchmark scripts.
    const front3d::VolumeStats& st = vr.stats;
    auto n = [](long long v) { return std::to_string(v); };
    // Up to the highest class reached (the last entry holds any above it).
    auto per_class = [&](const long long* a) {
      std::string s = "[";
      for (int c = 0; c < std::min(st.highest_class, front3d::kCountedClasses); ++c)
        s += (c ? ", " : "") + n(a[c]);
      return s + "]";
    };
    auto list = [&](const std::vector<long long>& a) {
      std::string s = "[";
      for (size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + n(a[i]);
      return s + "]";
    };
    auto per_tet = [&](long long v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.3f", st.tets > 0 ? static_cast<double>(v) / static_cast<double>(st.tets) : 0.0);
      return std::string(b);
    };
    rep.set_json("volume_front",
                 "{\"steps\": " + n(st.steps) + ", \"applied\": " + n(st.applied) +
                     ", \"class_raises\": " + n(st.class_raises) + ", \"highest_class\": " + n(st.highest_class) +
                     ", \"repairs\": " + n(st.repairs) + ", \"removed_tets\": " + n(st.removed_tets) +
                     ", \"cavity_fills\": " + n(st.cavity_fills) + ", \"failed_fills\": " + n(st.failed_fills) +
                     ", \"fill_calls\": " + n(st.fill_calls) +
                     ", \"fill_apexes\": " + n(st.fill_apexes) + ", \"fill_cone_tets\": " + n(st.fill_cone_tets) +
                     ", \"fill_growths\": " + n(st.fill_growths) +
                     ", \"fill_grown_tets\": " + n(st.fill_grown_tets) + ", \"flat_tets\": " + n(st.flat_tets) +
                     ", \"parked\": " + n(st.parked) + ", \"max_front\": " + n(st.max_front) +
                     ", \"core_tets\": " + n(st.core_tets) + ", \"core_cubes\": " + n(st.core_cubes) +
                     ", \"cores_dropped\": " + n(st.cores_dropped) +
                     ", \"matches\": " + n(st.step.matches) + ", \"gathered_faces\": " + n(st.step.gathered) +
                     ", \"zone_rejects\": " + n(st.step.zone_rejects) + ", \"real_rejects\": " + n(st.step.real_rejects) +
                     ", \"quality_rejects\": " + n(st.step.quality_rejects) +
                     ", \"cached_rejects\": " + n(st.step.cached_rejects) + ", \"fallbacks\": " + n(st.step.fallbacks) +
                     ", \"blocked_retries\": " + n(st.step.blocked_retries) +
                     ", \"blocked_skips\": " + n(st.step.blocked_skips) +
                     ", \"steps_per_tet\": " + per_tet(st.steps) +
                     ", \"steps_in_class\": " + per_class(st.steps_in_class) +
                     ", \"applied_in_class\": " + per_class(st.applied_in_class) +
                     ", \"set_aside\": " + n(st.set_aside) + ", \"cell_steps\": " + list(st.cell_steps) +
                     ", \"serial_steps\": " + n(st.serial_steps) + "}");
  }
  // --verbose: the same counters as a line of text, also when the front fails.
  auto print_front_counters = [&] {
    if (!o.verbose || o.quiet) return;
    const front3d::VolumeStats& st = vr.stats;
    std::fprintf(stderr,
                 "volume front: %lld steps, %lld rules applied, %lld class raises (highest class %d), %lld local "
                 "repairs (%lld tets removed), %lld cavity fills, largest front %d faces; rejects: %lld free zone, "
                 "%lld real, %lld quality, %lld cached; %.2f steps per tet, %lld retries with every blocker still "
                 "there, %lld steps skipped so\n",
                 st.steps, st.applied, st.class_raises, st.highest_class, st.repairs, st.removed_tets,
                 st.cavity_fills, st.max_front, st.step.zone_rejects, st.step.real_rejects, st.step.quality_rejects,
                 st.step.cached_rejects, st.tets > 0 ? static_cast<double>(st.steps) / static_cast<double>(st.tets) : 0.0,
                 st.step.blocked_retries, st.step.blocked_skips);
    if (st.flat_tets > 0 || st.parked > 0)
      std::fprintf(stderr, "volume front: %lld flat tets past every rule, fill and repair; %lld faces parked\n",
                   st.flat_tets, st.parked);
    std::fprintf(stderr, "volume front per class (steps/applied):");
    for (int c = 0; c < std::min(st.highest_class, front3d::kCountedClasses); ++c)
      std::fprintf(stderr, " %d: %lld/%lld", c + 1, st.steps_in_class[c], st.applied_in_class[c]);
    std::fprintf(stderr, "\n");
    if (!st.cell_steps.empty()) {
      // How evenly a split domain's work went: steps per cell, phase by phase.
      std::fprintf(stderr, "volume front split: steps per cell");
      for (long long c : st.cell_steps) std::fprintf(stderr, " %lld", c);
      std::fprintf(stderr, "; %lld steps after the cells, %lld faces set aside\n", st.serial_steps, st.set_aside);
    }
  };
  if (!vr.ok) {
    front.fail();
    if (o.control) o.control->throw_if_cancelled();
    print_front_counters();
    return failed("volume: " + vr.error);
  }
  front.done(m.num_tets());
  rss.mark("volume front");
  print_front_counters();

  // The file's `point`s strictly inside a tlo (csg/geometry.h) become
  // vertices of the tet mesh, kept in place by the improvement.
  std::vector<Index> user_points;
  for (const csg::UserPoint& up : g.points) {
    if (up.tlo < 0) continue;  // on a face or edge: a vertex of the surface mesh already
    const front3d::InsertedPoint ip = front3d::insert_point(m, Vec3{up.p[0], up.p[1], up.p[2]});
    if (!ip.ok) {
      char at[128];
      std::snprintf(at, sizeof at, "point (%g, %g, %g) is not in the mesh: ", up.p[0], up.p[1], up.p[2]);
      return failed("volume: " + csg::format_error(g.file, up.loc, at + ip.error));
    }
    user_points.push_back(ip.index);
  }

  // The final mesh's quality, once (the improvement's figures after and
  // the "volume" report are the same numbers).
  std::optional<check::TetQuality> final_quality;
  if (o.optimize_steps > 0) {
    Progress imp("volume improve", o, "sweeps", &times);
    improve::VolumeImproveOptions io;
    io.sweeps = o.optimize_steps;
    // Parts side by side as the front's cells (the same threshold, on the
    // tets there are): the mesh depends on the count, never on --threads.
    io.regions = o.regions > 0 ? o.regions : m.num_tets() >= 150000 ? 2 : 1;
    io.threads = o.threads;
    io.fixed_points = user_points;
    io.full_stats = false;
    // With the front's larger interior tets (front3d::VolumeOptions::
    // interior_size) one of the two smoothing passes between two rounds of
    // swaps, and polishing up to 28.7 degrees (0.51 of the regular tet's
    // sine), keep the shipped examples' quality: the mean radius ratio
    // +0.002 to +0.01 and the worst dihedral up to +0.8 degrees against the
    // sweep as it was (swaps, two smoothing passes, polishing below 0.5).
    io.smooth_between = 1;
    io.smooth_passes = 1;
    io.polish_below = 0.51;
    if (o.control)  // the program's display shows the stage's end only, as before
      io.progress = [&imp](int sweeps) {
        imp.update(sweeps);
        imp.check_cancel();
      };
    const improve::VolumeImproveStats is = improve::improve_volume(m, h, io);
    final_quality = check::tet_mesh_quality(m, o.threads);
    imp.done(is.sweeps);
    rss.mark("volume improve");
    rep.set_json("volume_improve",
                 "{\"min_dihedral_before\": " + json_number(is.min_dihedral_before) +
                     ", \"min_dihedral_after\": " + json_number(final_quality->min_dihedral) +
                     ", \"radius_ratio_mean_before\": " + json_number(is.radius_ratio_mean_before) +
                     ", \"radius_ratio_mean_after\": " + json_number(final_quality->radius_ratio_mean) +
                     ", \"moves\": " + std::to_string(is.moves) + ", \"swaps23\": " + std::to_string(is.swaps23) +
                     ", \"swaps32\": " + std::to_string(is.swaps32) +
                     ", \"edge_removals\": " + std::to_string(is.edge_removals) +
                     ", \"splits\": " + std::to_string(is.splits) + "}");
  }

  // Split prism layers become tets now, after the improvement (which leaves
  // the layers' points alone: they are on the surface or in no tet).
  bool quality_stale = false;  // final_quality no longer of all of m's tets
  if (sr.prisms_split && m.num_prisms() > 0) {
    quality_stale = final_quality.has_value();
    const std::vector<Prism> prisms = m.prisms();
    m.clear_prisms();
    for (const Prism& p : prisms)
      for (const auto& t : split_prism(p.v)) m.add_tet({t, p.domain});
    rep.set("prisms_split", sr.prisms_split_why);
  }
  {
    // Never write an invalid mesh (issue 6, "Checks the mesher itself makes").
    Progress chk("volume check", o, "tets", &times);
    check::Options co;
    co.threads = o.threads;  // the same report for any count
    const check::Report cr = check::check_volume_mesh(m, co);
    if (!cr.ok) {
      chk.fail();
      return failed("volume: the tet mesh failed its own check: " + cr.to_string());
    }
    chk.done(m.num_tets());
  }
  rss.mark("volume check");
  if (!final_quality) final_quality = check::tet_mesh_quality(m, o.threads);
  rep.set_json("volume", volume_json(m, *final_quality));

  // --order 2: mid nodes onto the surfaces and edges, folds pulled back,
  // then checked again before anything is written.
  SecondOrder so2;
  curve::CurveStats cs;
  if (const std::string bad = csg_second_order_stage(o, g, es, m, times, rep, so2, cs); !bad.empty())
    return failed("second order: " + bad);
  if (o.order == 2) rss.mark("second order");

  Progress write("write", o, "files", &times);
  io::WriteOptions wo;
  wo.msh_version = o.msh_version == 22 ? io::MshVersion::V22 : io::MshVersion::V41;
  if (o.order == 2) wo.second_order = &so2;
  wo.threads = o.threads;  // the same bytes for any count
  long long nfiles = 0;
  for (const std::string& f : o.outputs) {
    io::write_mesh(m, f, wo);
    ++nfiles;
  }
  write.done(nfiles);
  rss.mark("write");

  // The summary's quality is the one just measured unless prisms became tets
  // after it (the "volume" figures above are of the tets alone, as before).
  const Summary sum = summarize(m, times, quality_stale ? nullptr : &*final_quality);
  rss.mark("summary");
  rep.set("ok", true);
  add_to_report(sum, rep);
  rep.set_json("timings_s", times.to_json());
  rep.set_json("memory", rss.to_json(m.num_tets()));
  if (!o.quiet) {
    std::cerr << to_text(sum, o.input);
    if (o.order == 2) std::cerr << second_order_text(m, cs);
    for (const std::string& f : o.outputs) std::cerr << "wrote " << f << "\n";
  }
  if (keep) *keep = std::move(m);
  if (keep_so && o.order == 2) *keep_so = std::move(so2);
  return 0;
}

}  // namespace mg::app
