// The 3D mesh-size field h(x) of the surface and volume meshers (paper
// section 6: "the local mesh size is ... given by the user, curvature, and
// grading"), shared by both so that faces and tets see the same h.
//
//   h(x) = min( global -h,
//               -maxh of the domain containing x,
//               min over point sources p of  h_p + grading * |x - p| )
//
// Point sources: the points and segments of a mesh-size file
// (--meshsize-file, meshsize_file.h), every subdivided edge point with its edge h (so the faces
// meet the edges with matching lengths), and samples on every face of
// (curvature: smallest principal radius / curvature_safety; -maxh of the
// surface and of the domains on either side; chordal rule: the sag of a chord
// of length h on radius R, h^2 / (8 R), at most chordal_error * global h), and
// on edges that come close
// to another edge (see SizeOptions::close_edge_factor). The grading term is the linear
// limit h(x) <= h(p) + g |x - p| (g = --grading, Netgen's default 0.3).
// Sources live in a static kd-tree whose nodes know their smallest h, so a
// query prunes every node with min_h + g * dist(x, node box) >= best: exact
// (no cell interpolation) at O(log n) typical cost.
//
// Singular edges, faces and points (csg::SingularEntity) add their own
// term max(h_f, (1 - q) d(x, E)) roughly (as h_f + (1 - q) |x - p| over
// samples p of E): with q the factor, the element sizes of successive
// layers around E form the geometric sequence h, q h, q^2 h, ... (an
// element of size (1 - q) d at distance d reaches from q d to d), down to
// the floor h_f = q^levels h (or the statement's -maxh). Outside, the usual
// field takes over where it is smaller.
//
// On a face, h_on_face() adds the exact local limits at x: the surface's
// curvature at x, its -maxh, and the -maxh of both domains.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "edges/subdivide.h"
#include "size3d/meshsize_file.h"

namespace mg::size3d {

using csg::Vec3;

struct SizeOptions {
  double maxh = 0;              // global h; 0: the geometry's diameter
  double grading = 0.3;         // g in h(x) <= h(p) + g |x - p|
  double curvature_safety = 2;  // h <= smallest principal radius / safety
  double torus_factor = edges::kDefaultTorusFactor;  // a torus's safety: curvature_safety x this
  // Chordal rule (paper section 6, "curvature"): h <= sqrt(8 R delta) with
  // delta = chordal_error * global h, so the sag h^2 / (8 R) of an edge of
  // length h on a surface or curve of radius R stays below delta. The radius
  // rule alone lets the sag grow with R (R / (8 safety^2)); this bounds it
  // relative to the asked h, which bounds the volume error where R is a few
  // h. 0: off. The default is tuned on the bench rows (bench/README.md).
  double chordal_error = edges::kDefaultChordalError;
  int samples_per_axis = 40;    // grid of surface samples for curvature/maxh sources
  // Close edges (a local feature size, Netgen's "close edges"): a point of an
  // edge at distance d from an edge it shares no vertex with gets the source
  // h = close_edge_factor * d, so a face strip or slab thinner than h is
  // meshed with triangles that fit across it. 0: off.
  double close_edge_factor = 1.0;
  // ... across the gap; along it (in the plane of a strip or a wall) up to
  // close_edge_aspect * d (issue 19), as far as the chords of curved faces
  // allow and not where an edge's faces meet nearly tangentially
  // (SizeField3d::add_close_edge_sources): the elements across a thin
  // feature are flat, about d by aspect d, and the count the feature and
  // its grading add (about its length / (grading h) triangles, as many
  // tets per unit of h) falls by the aspect. 3: random seeds 44, 89, 108
  // from 13x, 7.7x, 8.3x Netgen 6.2's tets to 4.9x, 2.5x, 2.6x; 6 made the
  // surface front fail on 108, none (Netgen's way) the volume front on 89.
  // Two parts facing each other across empty space (no tlo in the gap:
  // two boxes or a cylinder and a box a gap apart) are no close pair.
  // 1: h = d everywhere near the gap.
  double close_edge_aspect = 3.0;
  // ... but not below close_edge_min_fraction * the global h: a gap far
  // thinner than h (a 2.2e-5 annulus where a sphere meets a cylinder's end
  // at h 0.2) would otherwise refine its surroundings by the grading to
  // about length / (grading * d) triangles, without end in practice; such
  // a strip is left to the surface front's flat triangles (face_mesher.h).
  // A tenth of h bounded the boss of a 2.8e-3 step at h 0.25 too (6k instead
  // of 24k triangles), but the volume front then got stuck on box faces
  // 0.009 apart at h 1.5 (random_union seed 1): gaps down to h / 200 keep
  // their size.
  double close_edge_min_fraction = 0.005;
  // Close surfaces without an edge between them (issue 19, random seed 29:
  // a cavity 0.016 inside its sphere at h 1.29): a face sample x of a curved
  // surface whose chords sag towards another face at distance d across
  // (normals within 20 degrees of colinear) gets h = sqrt(2 d / kappa),
  // kappa its curvature towards that face, so a triangle of edge h, whose
  // deviation from the surface is about h^2 kappa / 6, stays within d / 3
  // and the two faces' triangles cannot cross. Only gaps below the chordal
  // rule's sag (d < 4 chordal_error h) ask for less than h, so wider gaps,
  // planes (no sag), chords that sag away from the other face and two
  // surfaces that meet at an edge within 2 h of the sample (the edge's
  // sizes rule there: two cylinders' degenerated points) are untouched;
  // the same floor as close edges (close_edge_min_fraction h)
  // bounds the count. false: off.
  bool close_surfaces = true;
  // Curvature scope (--curvature-scope surface): a curved surface whose
  // curvature over its faces varies (by more than 5 %) but stays bounded
  // (within kSurfaceCurvatureRange of its smallest) takes the radius rule's h of its largest curvature on all its
  // faces, as Netgen 6.2 does on quadrics (the volume bar of issue 6: on an
  // ellipsoid a pointwise rule leaves the flatter parts' sag, and with it
  // the volume error, several times Netgen's); false: pointwise.
  bool surface_curvature = true;
  // A cone's apex on the boundary (a singular point, section 3): the
  // curvature 1 / (r tan alpha) at distance r from it along a generator
  // would make h go to 0 there. It is taken at r >= apex_radius * global h
  // at most, so h stays at the curvature rule's h of that ring inside it
  // (the face's triangles close onto the apex as a fan from that ring:
  // surface/face_mesher.cpp), and the count of rings from there outwards
  // is log(size / r) / log(1 + tan(alpha) / safety), bounded.
  double apex_radius = 0.1;
  // On a circular cone the pointwise curvature rules take kappa(x) +
  // curvature_reach * h * d kappa / ds (s along the generator towards the
  // apex; kappa = cos(alpha) / r grows as kappa^2 tan(alpha)): the sag of
  // an edge of length h from x is set by the curvature along it, on
  // average the one at its middle, h / 2 away (0.5), and kappa(x) alone let
  // the edges towards the narrow end sag more than the chordal rule allows.
  // Issue 20: Netgen's tutorial cone at h 0.15 lost -0.513 % of its volume,
  // its surface triangles 5-8 % over h at their centroids; -0.494 % with it
  // (Netgen 6.2 -0.504 %). The same with the curvature's gradient on every
  // curved surface (by differences) kept the other shipped examples' bars
  // at 0.5 but not at 0.45 or 0.55 (the 3D mesh's quality is that noisy on
  // cone, ellipsoid, elliptic_cylinder), and at 0.5 the surface front ran
  // away on the cut ellipsoid at h 2 with --curvature-scope point: left to
  // cones, whose curvature always grows along the generators. 0: off.
  double curvature_reach = 0.5;
  // Segments per edge (edges::EdgeOptions::segments_per_edge): h on an edge
  // at most its length / n; 0: off.
  double segments_per_edge = 0;
  // A mesh-size file's points and segments (meshsize_file.h): point
  // sources with their h, graded like the others; a segment is sampled at
  // most h / 2 apart, so the field along it is within 0.25 g h of h.
  std::shared_ptr<const MeshSizeFile> meshsize;
};

// See SizeOptions::surface_curvature.
inline constexpr double kSurfaceCurvatureRange = 100;
// ... but on a circular cone only where its curvature over its faces stays
// within 2x (its radius within 2x between the ends: nearly a cylinder, the
// rule costs at most 4x the triangles at the wide end and keeps the volume
// error of cylinders: random CSG seeds 43, 83, 107 lost 0.2-1 % of an
// inclusion's volume without it). A cone's curvature falls as one over the
// distance to the axis along each generator: on a more tapered one the
// small end's curvature everywhere refined Netgen's tutorial cone (radius 1
// to 0.1 over 3) at h 0.15 to 47k tets against Netgen 6.2's 4.4k, which
// refines towards the small end only; pointwise it is 9.3k (issue 20), and
// random seeds 35, 47, 79, 80, 99 went from 1.5-3.8x Netgen's count to
// 1.2-3.3x at volume errors still below Netgen's.
inline constexpr double kConeCurvatureRange = 2;

// Domain number of x: 1 + index of the first tlo containing x, 0 outside.
int domain_at(const csg::Geometry& g, const Vec3& x);
// Is x, on surface s, on a sheet (a surface tlo whose solid holds x -
// offset or x + offset)? Such a point is on a face although the domains on
// its two sides are the same.
bool on_sheet(const csg::Geometry& g, int s, const Vec3& x, const Vec3& offset);

// Largest absolute principal curvature of surface s at x (x near the surface):
// the Hessian restricted to the tangent plane over |grad f|.
double max_curvature(const csg::Surface& s, const Vec3& x);

class SizeField3d {
 public:
  SizeField3d() = default;
  SizeField3d(const csg::Geometry& g, const edges::EdgeSet& es, const SizeOptions& opt);

  // The graded field anywhere (also outside all domains: then no domain maxh).
  double h(const Vec3& x) const;
  // The largest curvature the rules use on surface s (SizeOptions::apex_radius), +inf: none.
  double curvature_cap(int s) const { return curvature_cap_.empty() ? INFINITY : curvature_cap_[s]; }
  // The field on a face of surface `surface` between domains din and dout.
  double h_on_face(const Vec3& x, int surface, int din, int dout) const;
  // Near a face whose domains are not known (the improvement's h): the
  // graded field without the domain lookup (the face samples carry the
  // curvature and -maxh limits of the faces).
  double h_near_faces(const Vec3& x) const { return graded(x, rules_.global); }
  // Adds a point source (before queries; rebuilds the tree lazily).
  void add_source(const Vec3& p, double h);
  // The narrowest place of a close-surface gap on surface s
  // (SizeOptions::close_surfaces): the face sample of s with the smallest
  // h of that rule; false where the rule set none on s. A face without
  // edges starts its front there (surface/mesh_surfaces.cpp).
  bool close_surface_start(int s, Vec3* x) const;

  double global() const { return rules_.global; }
  double grading() const { return grading_; }
  const edges::SizeRules& rules() const { return rules_; }
  long num_sources() const { return main_.size(); }
  // Sources of the singular entities (all of them), and whether there are any.
  long num_singular_sources() const;
  bool has_singular() const { return !singular_.empty(); }

 private:
  // Point sources p with their h_p, graded with one slope s: the field
  // min_p h_p + s |x - p|, in a kd-tree whose nodes know their smallest h.
  class Sources {
   public:
    explicit Sources(double slope = 0.3) : slope_(slope) {}
    void add(const Vec3& p, double h) {
      src_.push_back({p, h});
      dirty_ = true;
    }
    // min(best, the field at x).
    double query(const Vec3& x, double best) const;
    long size() const { return static_cast<long>(src_.size()); }

   private:
    struct Source {
      Vec3 p;
      double h;
    };
    struct Node {
      Vec3 lo, hi;
      double min_h;
      int begin, end;  // source range
      int child[2] = {-1, -1};
    };
    int build(int begin, int end, int depth) const;
    double slope_;
    mutable std::vector<Source> src_;  // reordered by the tree build
    mutable std::vector<Node> nodes_;
    mutable bool dirty_ = true;
  };
  double graded(const Vec3& x, double best) const;
  void add_meshsize_sources(const MeshSizeFile& m);
  // layer_side: per edge 2 id (+1 on S2) of the closesurfaces
  // identification whose plane it lies in, else -1; layer_ends: the same
  // for its two end points. Edges touching (in or ending on) the two planes
  // of one identification are not a close pair (the gap is a prism layer's).
  void add_close_edge_sources(const csg::Geometry& g, const edges::EdgeSet& es, double factor, double aspect,
                              double min_fraction,
                              const std::vector<int>& layer_side,
                              const std::vector<std::array<int, 2>>& layer_ends);
  struct CloseCandidate {
    Vec3 x;
    int surface;
    double h;  // the face sample's own h
  };
  void add_close_surface_sources(const csg::Geometry& g, const edges::EdgeSet& es,
                                 const std::vector<CloseCandidate>& cand, const Vec3& lo, const Vec3& hi,
                                 double min_fraction);
  void add_singular_sources(const csg::Geometry& g, const edges::EdgeSet& es, const Vec3& lo, const Vec3& hi);
  // The curvature the pointwise rules use at x on surface s (capped; on a
  // cone along its edges, SizeOptions::curvature_reach).
  double edge_kappa(const csg::Surface& s, int surface, const Vec3& x) const;

  const csg::Geometry* g_ = nullptr;
  edges::SizeRules rules_;
  // Some domain's maxh is below the global h: only then does h() look up
  // the domain at x (a CSG inside test per tlo, the dearest part of h()).
  bool domain_limits_ = false;
  std::vector<double> surface_curvature_h_;  // per surface, +inf: pointwise only
  struct CloseStart {
    double h = INFINITY;
    Vec3 x = Vec3::Zero();
  };
  std::vector<CloseStart> close_start_;  // per surface (close_surface_start)
  std::vector<double> curvature_cap_;        // per surface: largest curvature used (apex)
  std::vector<double> cone_tan_;             // per surface: tan(half angle) of a circular cone, else 0
  double curvature_reach_ = 0;
  double grading_ = 0.3;
  Sources main_;
  // One set per singular entity (csg::SingularEntity), graded with its
  // own slope 1 - factor.
  std::vector<Sources> singular_;
};

}  // namespace mg::size3d
