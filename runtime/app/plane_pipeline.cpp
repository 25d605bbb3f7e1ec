#include "app/plane_pipeline.h"
#include "app/second_order.h"

#include "app/progress.h"
#include "app/size_estimate.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

#include "check/mesh_check.h"
#include "front2d/mesher2d.h"
#include "geom2d/bem_size_field.h"
#include "geom2d/boundary_mesh.h"
#include "geom2d/boundary_subdivision.h"
#include "geom2d/in2d_reader.h"
#include "geom2d/input_error.h"
#include "improve/plane_improve.h"
#include "curve/plane_curving.h"
#include "io/write_mesh.h"

namespace mg::app {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool mesh_plane(const Options& o, Mesh& out, Report& rep, StageTimes& times, std::string& error, SecondOrder* so,
                curve::CurveStats* cs) {
  auto t = std::chrono::steady_clock::now();
  const geom2d::Geometry2D geo = geom2d::read_in2d(o.input);
  times.add("read", since(t));
  return mesh_plane(o, geo, out, rep, times, error, so, cs);
}

bool mesh_plane(const Options& o, const geom2d::Geometry2D& geo, Mesh& out, Report& rep, StageTimes& times,
                std::string& error, SecondOrder* so, curve::CurveStats* cs) {
  {
    // an h far below the domain's size: refuse with the estimate (exit 2)
    const std::string too_many = element_limit_error(estimate_plane_elements(geo, o.maxh), o, "triangles");
    if (!too_many.empty()) throw geom2d::InputError({o.input, 1, 1}, too_many);
  }

  Progress boundary("boundary", o, "segments", &times);
  geom2d::SubdivisionOptions sub;
  if (o.maxh > 0) sub.maxh = o.maxh;
  sub.grading = o.grading;
  sub.curvature_factor = 1.0 / o.curvature_safety;
  const geom2d::BoundaryMesh bm = geom2d::subdivide_boundary(geo, sub);
  boundary.done(static_cast<long long>(bm.segments.size()));
  rep.set("boundary_segments", static_cast<long long>(bm.segments.size()));

  // The boundary points first, shared by all domains; each domain's new
  // points after them.
  out = Mesh(2);
  for (const auto& p : bm.points) out.add_point({p.x.x(), p.x.y(), 0.0});
  for (const auto& s : bm.segments) {
    Segment seg;
    seg.v = {s.p0, s.p1};
    seg.index = s.bc;
    seg.left = s.left;
    seg.right = s.right;
    out.add_segment(seg);
  }
  // Names: the materials' and the -bcname of the curves (a name belongs to
  // a bc number, as in the .vol and .msh files).
  for (int d = 1; d <= geo.num_domains(); ++d)
    if (geo.domain(d).has_material) out.domain_names[d] = geo.domain(d).name;
  for (const geom2d::GeomCurve& c : geo.curves) {
    if (c.bcname.empty()) continue;
    auto [it, fresh] = out.bc_names.emplace(c.bc, c.bcname);
    if (!fresh && it->second != c.bcname)
      throw geom2d::InputError(c.loc, "bc " + std::to_string(c.bc) + " gets a second name, '" + c.bcname +
                                          "' (it is '" + it->second + "'): give this segment its own -bc");
  }

  // Section 6: h extended from the boundary by the BEM Laplace solve for
  // boundaries up to kBemMaxSegments segments (dense O(N^3) solve, up to
  // about a second), the graded point-source field above that. Its own
  // stage, so the front's rate is the front's.
  Progress size_stage("size field", o, "domains", &times);
  std::map<int, geom2d::CappedSizeField> sizes;  // per domain, also for the improver
  for (const auto& dom : bm.domains) {
    if (dom.loops.empty()) continue;
    const bool bem = geom2d::domain_segment_count(bm, dom.domain) <= geom2d::kBemMaxSegments;
    sizes.emplace(dom.domain, bem ? geom2d::CappedSizeField(geom2d::make_bem_size_field(bm, dom.domain), dom.maxh)
                                  : bm.size_field(dom.domain));
    size_stage.update(static_cast<long long>(sizes.size()));
  }
  size_stage.done(static_cast<long long>(sizes.size()));

  // One display for all domains: triangles of the finished domains plus
  // those of the current one.
  Progress front("front", o, "triangles", &times);
  front2d::Options fo;
  fo.interpret = o.interpret;
  fo.max_steps = o.max_front_steps;
  fo.max_elements = o.force ? 0 : o.max_elements;  // the graded field's count (issue 9)
  long long steps = 0, repairs = 0;
  int highest_class = 1;
  for (const auto& dom : bm.domains) {
    if (dom.loops.empty()) continue;
    const geom2d::DomainArrays arr = geom2d::domain_arrays(bm, dom.domain);
    front2d::Input in;
    in.xy = arr.xy;
    in.segments = arr.segments;
    in.bc = arr.bc;
    in.domain = dom.domain;
    const geom2d::CappedSizeField& size = sizes.at(dom.domain);
    const long long before = out.num_triangles();
    fo.progress = [&front, before](long long triangles, int) {
      front.update(before + triangles);
      front.check_cancel();
    };
    const front2d::Result res =
        front2d::mesh_domain(in, [&](double x, double y) { return size.h(geom2d::Vec2(x, y)); }, fo);
    if (!res.ok) {
      // res.error already names the stuck front segment and its class.
      error = "plane front failed in domain " + std::to_string(dom.domain) + ": " + res.error;
      return false;
    }
    const int nlocal = static_cast<int>(arr.point_ids.size());
    std::vector<Index> global(res.xy.size() / 2);
    for (int i = 0; i < static_cast<int>(global.size()); ++i)
      global[i] = i < nlocal ? arr.point_ids[i] : out.add_point({res.xy[2 * i], res.xy[2 * i + 1], 0.0});
    for (size_t k = 0; k + 2 < res.triangles.size(); k += 3) {
      Triangle tri;
      tri.v = {global[res.triangles[k]], global[res.triangles[k + 1]], global[res.triangles[k + 2]]};
      tri.domain = dom.domain;
      out.add_triangle(tri);
    }
    steps += res.stats.steps;
    repairs += res.stats.repairs;
    highest_class = std::max(highest_class, res.stats.highest_class);
  }
  front.done(out.num_triangles());
  rep.set("front_steps", steps);
  rep.set("front_repairs", repairs);
  rep.set("front_highest_class", highest_class);

  if (o.optimize_steps > 0) {  // section 7: swaps and smoothing
    Progress improve("improve", o, "triangles", &times);
    improve::PlaneImproveOptions io;
    io.sweeps = o.optimize_steps;
    const auto st = improve::improve_plane(
        out, [&](double x, double y, int d) { return sizes.at(d).h(geom2d::Vec2(x, y)); }, io);
    improve.done(out.num_triangles());
    rep.set("improve_min_angle_before", st.min_angle_before);
    rep.set("improve_min_angle_after", st.min_angle_after);
    rep.set("improve_functional_before", st.functional_before);
    rep.set("improve_functional_after", st.functional_after);
  }
  if (o.order == 2 && so && cs) {
    // out's segments are bm's, in order (added above).
    Progress curving("second order", o, "mid nodes", &times);
    std::vector<curve::SegmentOnCurve> on(bm.segments.size());
    for (size_t i = 0; i < bm.segments.size(); ++i) {
      const geom2d::BoundarySegment& s = bm.segments[i];
      if (s.curve >= 0) on[i] = {&geo.curves[size_t(s.curve)].curve, s.t0, s.t1};
    }
    *so = curve::curve_plane_mesh(out, on, *cs);
    curving.done(cs->mid_nodes);
  }
  return true;
}

int run_plane(const Options& o, const geom2d::Geometry2D* geo, Report& rep, Mesh* keep, SecondOrder* keep_so) {
  if (!o.meshsize_file.empty()) {
    rep.set("ok", false);
    rep.set("error", "--meshsize-file applies to .geo (3D) input only");
    std::cerr << "mesher: error: --meshsize-file applies to .geo (3D) input only\n";
    return 2;
  }
  Mesh mesh(2);
  StageTimes times;
  std::string error;
  SecondOrder so;
  curve::CurveStats cs;
  const bool ok = geo ? mesh_plane(o, *geo, mesh, rep, times, error, &so, &cs)
                      : mesh_plane(o, mesh, rep, times, error, &so, &cs);
  rep.set("input", o.input);
  rep.set("dimension", 2);
  rep.set("threads", o.threads);
  rep.set_json("timings_s", times.to_json());
  if (!ok) {
    rep.set("ok", false);
    rep.set("error", error);
    std::cerr << "mesher: error: " << error << "\n";
    return 1;
  }
  auto t = std::chrono::steady_clock::now();
  const check::Report chk = check::check_plane_mesh(mesh);
  times.add("check", std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
  if (!chk.ok) {
    // Never write an invalid mesh: say where it is wrong instead.
    rep.set("ok", false);
    rep.set("error", "the plane mesh failed its own check: " + chk.to_string());
    std::cerr << "mesher: error: the plane mesh failed its own check (" << chk.num_problems
              << " problems):\n" << chk.to_string();
    return 1;
  }
  if (o.order == 2) {
    const std::string bad = check_second_order(mesh, so);
    if (!bad.empty()) {
      rep.set("ok", false);
      rep.set("error", "second order: " + bad);
      std::cerr << "mesher: error: second order: " << bad << "\n";
      return 1;
    }
    report_second_order(cs, rep);
  }
  t = std::chrono::steady_clock::now();
  io::WriteOptions wo;
  wo.msh_version = o.msh_version == 22 ? io::MshVersion::V22 : io::MshVersion::V41;
  if (o.order == 2) wo.second_order = &so;
  for (const std::string& f : o.outputs) io::write_mesh(mesh, f, wo);
  times.add("write", std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());

  const Summary sum = summarize(mesh, times);
  rep.set("ok", true);
  add_to_report(sum, rep);
  if (!o.quiet) {
    std::cerr << to_text(sum, o.input);
    if (o.order == 2) std::cerr << second_order_text(mesh, cs);
    for (const std::string& f : o.outputs) std::cerr << "wrote " << f << "\n";
  }
  if (keep) *keep = std::move(mesh);
  if (keep_so && o.order == 2) *keep_so = std::move(so);
  return 0;
}

}  // namespace mg::app
