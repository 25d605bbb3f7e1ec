// Validity checks of a finished mesh (issues 5 and 6, "Checks the mesher
// itself makes"): orientation, conformity, boundary = surface mesh, volume
// (area) balance, closed consistently oriented surfaces, no intersecting
// surface triangles. Signs are exact (check/orientation.h).
#pragma once

#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace mg::check {

enum class ElementKind { Tet, Triangle, Segment, Point, Domain };

struct Problem {
  std::string what;              // e.g. "inverted tet"
  ElementKind kind;              // what the indices in `elements` index
  std::vector<Index> elements;   // 0-based indices
  Vec3 where;                    // a point at the problem (centroid)
};

struct Report {
  bool ok = true;
  std::vector<Problem> problems;  // at most Options::max_problems
  long long num_problems = 0;     // all found, also those not stored
  // One line per problem: "error: inverted tet 3 at (x, y, z)".
  std::string to_string() const;
  void add(Problem p, size_t max);
  void merge(const Report& r, size_t max);
};

struct Options {
  double volume_tolerance = 1e-9;  // relative, for the volume/area balance
  bool intersections = true;       // surface self-intersection test
  size_t max_problems = 100;
  int threads = 1;                 // check_tet_mesh and the surface check side by side (the same report for any count)
};

// Tets: all positively oriented; each face shared by at most two tets, with
// opposite orientation; the boundary of every domain's tets equals the
// surface triangles of that domain (oriented, see mesh.h); per domain the
// tet volume equals the volume enclosed by its surface to the tolerance.
Report check_volume_mesh(const Mesh& m, const Options& opt = {});
// Surface triangles (3D): per domain a closed, consistently and outward
// oriented 2-manifold, or manifold pieces meeting only along edges or at
// points (solids touching there: around such an edge the orientations
// alternate); no degenerate triangles; no two triangles intersect.
Report check_surface_mesh(const Mesh& m, const Options& opt = {});
// 2D: ccw triangles; each edge shared by at most two (opposite direction);
// boundary = segments (per domain, left side); area balance per domain.
Report check_plane_mesh(const Mesh& m, const Options& opt = {});
// Both for meshes with prisms and quads (identify closesurfaces): checked as
// their split (mesh/prism_split.h), and every quad planar. The triangle- and
// tet-only checks themselves:
Report check_tet_mesh(const Mesh& m, const Options& opt = {});
Report check_surface_mesh_triangles(const Mesh& m, const Options& opt = {});
// By content: 2D -> plane; 3D -> surface, plus volume if there are tets.
Report check_mesh(const Mesh& m, const Options& opt = {});

}  // namespace mg::check
