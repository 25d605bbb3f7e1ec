// The surface stage (issue 5, paper sections 5.1 and 6): all faces of a CSG
// geometry meshed by the advancing front in tangent planes, conforming
// across faces (edge points shared) and domains (an interface is one face).
//
//   mg::surface::SurfaceOptions so;  so.maxh = 0.5;
//   mg::surface::SurfaceResult r = mg::surface::mesh_surfaces(g, es, so);
//   if (r.ok) write_mesh(r.mesh, "s.vtu");
//
// The Mesh (mesh/mesh.h conventions): one face descriptor per face
// (surface, bc, domain_in where f < 0, domain_out where f > 0), triangles
// with normal (b-a)x(c-a) along grad f (from domain_in to domain_out), one
// Segment per edge piece (index = edge number, 0-based into EdgeSet::edges;
// left/right = the first two face descriptors meeting the edge, -1 if none),
// points: the special vertices first (EdgeSet::vertices order), then the
// edge points, then the face points; point_kind tells which. The edges are
// re-subdivided first with the faces' h (surface/edge_sizes.h), so the
// segments may be more than the edge stage's.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/mesh.h"
#include "size3d/size_field3d.h"
#include "surface/faces.h"

namespace mg::surface {

struct SurfaceOptions {
  double maxh = 0;              // global h; 0: the geometry's diameter
  double grading = 0.3;
  double curvature_safety = 2;
  double torus_factor = edges::kDefaultTorusFactor;  // size3d::SizeOptions::torus_factor
  double chordal_error = edges::kDefaultChordalError;  // size3d::SizeOptions::chordal_error
  bool surface_curvature = true;                        // size3d::SizeOptions::surface_curvature
  int optimize_steps = 3;       // sweeps of the surface improvement (0: none)
  bool interpret = false;       // rule interpreter instead of generated matchers
  int max_class = 12;
  // Called with the running triangle count about every 1000 triangles.
  std::function<void(long long triangles)> progress;
  // More triangles than this (0: no limit) stop the stage with an error
  // naming the face and its front segment there, `limit_why` after the
  // count (a size field that keeps shrinking, a face running away).
  long long max_triangles = 0;
  std::string limit_why;
  // identify closesurfaces: the prism layers as tets (surface/prism_layer.h;
  // `--prisms split`, `--order 2`), split_why says which.
  bool split_prisms = false;
  std::string split_why;
  // The faces side by side (surface/face_jobs.h): the mesh is the same for any count.
  int threads = 1;
};

struct SurfaceStats {
  long long steps = 0, applied = 0, class_raises = 0, repairs = 0, last_resort = 0;
  long long tree_visits = 0, gathered = 0;
  int highest_class = 1;
  int resubdivided_edges = 0;
  long coverage_samples = 0;    // samples of the missed-piece check (coverage.h)   // edges whose subdivision the faces' h changed
  double min_angle_before = 0;  // degrees, before improvement
  double min_angle = 0;         // degrees, of the final mesh
  bool improved = false;
};

struct SurfaceResult {
  bool ok = false;
  std::string error;            // on failure: what and where (face, point)
  Mesh mesh{3};
  std::vector<char> point_kind;  // PointKind per mesh point
  std::vector<int> face_surface; // per face descriptor: its surface (= descriptor.surface)
  // identify closesurfaces: the domains made of prisms (mesh.prisms), which
  // the volume front leaves alone; split: to become tets, and why.
  std::vector<int> layer_domains;
  bool prisms_split = false;
  std::string prisms_split_why;
  SurfaceStats stats;
};

SurfaceResult mesh_surfaces(const csg::Geometry& g, const edges::EdgeSet& es, const SurfaceOptions& opt = {});

// Same, with a size field the caller built (the volume mesher shares it).
SurfaceResult mesh_surfaces(const csg::Geometry& g, const edges::EdgeSet& es, const size3d::SizeField3d& field,
                            const SurfaceOptions& opt);

// Largest |f(x)| / |grad f(x)| over the points of the face triangles (their
// own surface), and where: the points-on-surface check of issue 5.
double max_surface_distance(const csg::Geometry& g, const Mesh& m, Index* where = nullptr);

// Smallest triangle angle in degrees (0 for an empty mesh).
double min_angle_degrees(const Mesh& m);

}  // namespace mg::surface
