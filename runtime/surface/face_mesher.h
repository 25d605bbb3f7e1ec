// The advancing front on one face (paper section 5.1: "the generalization
// from plane to surface meshing is almost contained in this transformation.
// The local system spans the tangential plane to the surface").
//
// At every base segment a->b: the unit normal n (grad f / |grad f|) at its
// midpoint, the frame e1 = (b-a)/|b-a|, e3 = n orthogonalised against e1,
// e2 = e3 x e1; the front segments within reach (a 3D search tree, never a
// scan) whose points' normals face the same way (so far-away parts of the
// surface do not enter) are mapped to ((x-a).e1/h, (x-a).e2/h), and the
// plane's rule step (front2d/rule_step.h) picks the best rule. New points
// are mapped back and projected onto the surface by Newton on f to machine
// precision. The validator re-maps the projected points into the reference
// plane and checks them there exactly like the plane mesher (orientation,
// no front point inside, no crossing), and in 3D that no triangle is
// flipped against the surface normals at its corners.
//
// Quality classes, the shape floor and local repair work as in the plane
// (front2d/mesher2d.h), except that a base stuck in the highest class first
// tries the rules without shape floor, then closes a small front loop (at
// most 8 segments, nothing inside) by ear clipping, then repairs; where
// repair gives up, the base gets a triangle to the front point that sees it
// under the largest angle (a face strip far thinner than h, which no rule
// reaches across); a face that cannot be finished fails with a message
// naming the face and the stuck segment. Points within the rounding bound
// of a triangle in the reference plane count as on it (collinear boundary
// points stay out of triangles). Diagnostics: MG_SURF_DEBUG=1 in the environment prints
// per-face statistics and the environment of a base that gives up.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "csg/surface.h"
#include "rules/rule_table.h"
#include "surface/faces.h"

namespace mg::surface {

using SizeAt = std::function<double(const Vec3&)>;

struct FaceMeshOptions {
  int max_class = 12;
  bool interpret = false;
  double quality_weight = 3.0;
  double reach = 3.0;            // environment radius around the base, in h
  double shape_floor = 0.7;      // as front2d::Options
  double shape_floor_step = 0.02;
  double min_normal_dot = 0.3;   // environment / new points: n(x).n(base) above this
  double tol = 0;                // Newton tolerance (length); 0: 1e-15 * box size
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();  // contains the face (search trees)
  const rules::RuleSet* rules = nullptr;  // nullptr: the generated triangle rules
  // Called with the running triangle count about every 1000 triangles.
  std::function<void(long long)> progress;
  long long progress_offset = 0;
  // The stage's triangle limit (SurfaceOptions::max_triangles), counted
  // from progress_offset; 0: none.
  long long max_triangles = 0;
  std::string limit_why;
  // The boundary's segments a->b and b->a both go into the front (an edge
  // inside the face: a sheet's edge on it, csg::SheetObject) instead of
  // cancelling; set when the geometry has surface tlos.
  bool keep_twin_segments = false;
};

struct FaceMeshStats {
  long long steps = 0, applied = 0, class_raises = 0, repairs = 0, last_resort = 0;
  long long tree_visits = 0, gathered = 0, filtered = 0;
  long long matches = 0, zone_rejects = 0, real_rejects = 0;
  int highest_class = 1;
};

struct FaceMeshResult {
  bool ok = false;
  std::string error;
  bool at_front = false;      // the error is at a front segment, whose
  Vec3 where = Vec3::Zero();  // midpoint this is
  std::vector<std::array<int, 3>> triangles;  // normal along grad f
  // Triangles made, also those local repair took out again (what the
  // triangle limit counts).
  long long made = 0;
  FaceMeshStats stats;
};

// Meshes face `face_index` of `fs` on surface `surf`. New points are
// appended to points/kind (kFacePoint). Reads only the points of the
// face's boundary and apexes and its own: safe side by side with other
// faces on other point lists (surface/face_jobs.h).
FaceMeshResult mesh_face(const csg::Surface& surf, const FaceInfo& face, int face_index,
                         const SizeAt& h, std::vector<Vec3>& points, std::vector<char>& kind,
                         const FaceMeshOptions& opt);

}  // namespace mg::surface
