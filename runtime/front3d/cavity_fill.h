// Closing a small cavity of the front in one go: the star of a point that
// sees every face of a closed front component strictly from the inner side.
//
// Why it is valid: for a closed, consistently oriented component S (normals
// into the unmeshed cavity) and an apex P, the number of cone tets
// (a,b,c,P) containing a generic point x, counted with orientation signs, is
// the winding number of S around x: 1 inside the cavity, 0 outside. If every
// cone tet is positive (exact orient3d; faces through a vertex apex have
// empty cones and are skipped), each x inside lies in exactly one tet and
// no x outside in any: the tets tile the cavity. Other front faces nested
// in the cavity are excluded by testing them against the tets exactly.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "mesh/mesh.h"

namespace mg::front3d {

struct CavityFill {
  bool ok = false;
  bool new_point = false;  // apex is a new point at x, else mesh point `apex`
  Index apex = -1;
  Vec3 x{0, 0, 0};
  double min_quality = 0;  // smallest radius ratio of the tets
};

// faces: one closed front component; others: the front faces near it that
// are not in it. Tries every vertex of the component and its vertex
// centroid as apex; returns the valid one with the best worst tet, if its
// worst radius ratio is >= min_quality.
CavityFill star_fill(const Mesh& pts, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, double min_quality);

// Where the star of one apex cannot close a component (a flat or
// non-star-shaped cavity, typically the sliver-like last holes of the
// front), the cavity is grown like a point insertion: with the apex P fixed,
// every cavity face that P does not see strictly from the inner side, or
// whose cone tet has a radius ratio below min_quality, is removed together
// with the meshed tet behind it (the cavity absorbs that tet; its other
// faces join the cavity boundary, cancelling faces met from the other
// side). A surface face or a face of another front component cannot be
// crossed; then P fails. As a chain, the boundary of hole + removed tets is
// the cavity boundary S, so the winding argument above still holds: once
// every cone over S is positive, the cone tets tile hole + removed tets.
struct GrowSource {
  // The alive meshed tets with these three vertices (any order).
  std::function<void(Index a, Index b, Index c, std::vector<int>& out)> tets_with;
  std::function<std::array<Index, 4>(int tet)> tet;  // positive, vertices
  // True iff the oriented face (a,b,c) is a front face outside the component.
  std::function<bool(Index a, Index b, Index c)> other_front_face;
  // The front faces outside the component whose boxes meet [lo, hi].
  std::function<void(const double* lo, const double* hi, std::vector<std::array<Index, 3>>& out)>
      others_in_box;
};

struct GrownFill {
  bool ok = false;
  bool new_point = false;
  Index apex = -1;
  Vec3 x{0, 0, 0};
  std::vector<int> removed;                  // tets to remove first
  std::vector<std::array<Index, 3>> faces;   // then one tet (f, apex) per face
  double min_quality = 0;
};

// Tries the apexes of star_fill plus `extra` (new points); of those that
// close the component within max_removed removed tets, the one removing
// fewest (then best worst tet). Nothing is changed: the caller applies it.
GrownFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                         const std::vector<Vec3>& extra, const GrowSource& src,
                         double min_quality, size_t max_removed);

// The same for each quality floor of `tiers` in turn, on one component:
// the fill of the first tier that has one (tier its index; -1 none), as
// calling the above tier after tier, for about the cost of one call.
// The apexes grow_star_fill tries, in its order (for tests): a vertex of
// the component (is_new false, v its id) or a new point.
struct FillApex {
  bool is_new;
  Index v;
  Vec3 x;
};
std::vector<FillApex> fill_apexes(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                                  const std::vector<Vec3>& extra);

// The work of a call (the report's volume_front.fill_*): apexes tried,
// cone tets whose sign was taken over the component, growths started, tets removed
// while growing (tried, not kept), faces whose tets behind were looked up.
struct FillStats {
  long long apexes = 0, cone_tets = 0, growths = 0, grown_tets = 0, behind_lookups = 0;
};
struct TieredFill {
  GrownFill fill;
  int tier = -1;
  FillStats stats;
};
TieredFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                          const std::vector<Vec3>& extra, const GrowSource& src,
                          const std::vector<double>& tiers, size_t max_removed);

}  // namespace mg::front3d
