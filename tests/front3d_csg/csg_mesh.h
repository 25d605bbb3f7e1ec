// Shared by the tests of this folder: CSG text or file -> special points ->
// edges -> surface mesh (mg::surface::mesh_surfaces, with the size field it
// shares) -> volume (mg::front3d::mesh_volumes, no improvement), checked by
// check_volume_mesh (positive tets, conforming faces, boundary = surface,
// volume balance 1e-9).
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "front3d/volume_mesher.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace mg::test {

inline const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";

struct Meshed {
  bool surface_ok = false;
  mg::front3d::VolumeResult vol;
  mg::check::Report report;
  mg::check::TetQuality q;
  mg::Mesh mesh{3};
};

// torus_factor: SizeOptions::torus_factor (the default: the program's).
inline Meshed mesh_geometry(const mg::csg::Geometry& g, const std::string& name, double h,
                            double torus_factor = mg::edges::kDefaultTorusFactor) {
  Meshed out;
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  const mg::edges::EdgeSet es = mg::edges::find_edges(g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = h;
  zo.torus_factor = torus_factor;
  const mg::size3d::SizeField3d field(g, es, zo);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  mg::surface::SurfaceResult sr = mg::surface::mesh_surfaces(g, es, field, so);
  out.surface_ok = sr.ok;
  EXPECT_TRUE(sr.ok) << name << ": " << sr.error;
  if (!sr.ok) return out;
  out.mesh = std::move(sr.mesh);
  out.vol = mg::front3d::mesh_volumes(
      out.mesh, [&](const mg::Vec3& x) { return field.h(mg::csg::Vec3(x[0], x[1], x[2])); });
  EXPECT_TRUE(out.vol.ok) << name << ": " << out.vol.error;
  if (!out.vol.ok) return out;
  out.report = mg::check::check_volume_mesh(out.mesh);
  EXPECT_TRUE(out.report.ok) << name << ": " << out.report.to_string();
  out.q = mg::check::tet_mesh_quality(out.mesh);
  const auto& s = out.vol.stats;
  std::printf("  %s h %g: tets %lld min dihedral %.1f mean radius ratio %.3f below 20deg %.1f%% "
              "steps %lld raises %lld fills %lld removed %lld repairs %lld fallbacks %lld\n",
              name.c_str(), h, out.q.tets, out.q.min_dihedral, out.q.radius_ratio_mean,
              out.q.pct_min_dihedral_below_20, s.steps, s.class_raises, s.cavity_fills,
              s.removed_tets, s.repairs, s.step.fallbacks);
  return out;
}

inline Meshed mesh_file(const std::string& name, double h) {
  return mesh_geometry(mg::csg::parse_file(kGeo + name), name, h);
}

}  // namespace mg::test
