// Plain arrays of a tetrahedral mesh for the 3D improvers (paper, section 7;
// issue 6 "3D mesh improvement"): points, positively oriented tets with their
// domain, which points are fixed, and which faces are protected. The star of
// every point (its live tets) is kept up to date by add_tet / remove_tet, so
// swaps can change the topology in place; removed slots are reused.
//
// Rules the improvers keep, through this data:
// - a point used by any surface triangle (boundary or interface) is fixed;
// - a face that is a surface triangle is protected: never swapped away;
// - every swap replaces tets of one domain only.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace mg::improve {

using TetV = std::array<Index, 4>;

// The quality that decides swaps and the smoothing floor, in [0, 1] (1 for
// the regular tet, 0 or below for flat or inverted ones).
enum class TetMeasure {
  RadiusRatio,     // 3 r_in / R_circ
  MinSinDihedral,  // smallest sine of the six dihedral angles / sin(acos(1/3))
  Combined,        // the smaller of the two
};

// Bits of VolumeData::calm: a pass whose last visit of a point left it where
// it was (with the same options), while nothing around it changed since,
// would leave it again, so it may skip it.
enum CalmBit : std::uint8_t { kCalmSmooth = 1, kCalmPolish = 2 };

// (below)
double tet_measure(const double* a, const double* b, const double* c, const double* d, TetMeasure m);

struct VolumeData {
  std::vector<double> xyz;          // 3 per point
  std::vector<TetV> tet;            // positively oriented (see mesh.h)
  std::vector<int> domain;          // per tet slot
  std::vector<char> alive;          // per tet slot
  std::vector<Index> free_slots;    // dead slots, reused by add_tet
  std::vector<char> fixed;          // per point: 1 = never moves
  // Per point (may be shorter: 0 beyond): 1 = smoothing leaves it where it
  // is, as its star was near-regular when the improvement started (see
  // VolumeImproveOptions::settled_above); polishing and splits still may.
  std::vector<char> settled;
  std::vector<std::vector<Index>> star;  // per point: its live tets
  std::vector<std::array<Index, 3>> protected_faces;  // sorted triples, sorted

  // Change tracking (off until track()): the measure of every live slot
  // (NaN: not known yet) and per point the CalmBit's of the passes that may
  // skip it. add_tet, remove_tet and moved() keep both: a point's bits go
  // when a tet of its star comes or goes or a point of its star moves, a
  // slot's measure when one of its points moves. Exact: a skipped visit or
  // a cached measure is what the pass would have found, so the mesh is the
  // same as without tracking (issue 18: most points and tets, e.g. a
  // lattice core's, are settled after the first pass).
  bool tracking = false;
  TetMeasure tracked_measure = TetMeasure::MinSinDihedral;
  std::vector<double> measure_cache;  // per slot
  std::vector<std::uint8_t> calm;     // per point (points appended later: not calm)
  // For the swaps, by a clock that every change advances: per point when
  // its star last changed (topo: a tet came or went; geo: that, or a point
  // of its star moved); per slot when a swap pass last found nothing to do
  // at the tet (0: not since the slot was filled). Such a tet's search would
  // find nothing again while neither its points' stars nor the stars of
  // their neighbours (where the new edges are looked for) changed.
  std::uint64_t clock = 1;
  std::vector<std::uint64_t> topo_stamp, geo_stamp;  // per point
  std::vector<std::uint64_t> swap_tried;              // per slot
  // Per point its distinct neighbours as neighbours() gives them, and the
  // clock when they were found (0: not yet); still right while the point's
  // topo_stamp is not later. The smoothing and polishing passes ask for
  // them at every visit, the swaps between change few.
  std::vector<std::vector<Index>> nbr_cache;
  std::vector<std::uint64_t> nbr_at;
  // protected_faces by their smallest point (CSR, made by track(); the
  // other two points of each), for is_protected: a point has a few such
  // faces, the mesh tens of thousands. Used while it has as many faces as
  // protected_faces.
  std::vector<Index> prot_start;
  std::vector<std::array<Index, 2>> prot_rest;
  size_t prot_count = size_t(-1);

  Index num_points() const { return Index(xyz.size() / 3); }
  Index num_slots() const { return Index(tet.size()); }
  Index num_tets() const { return Index(tet.size() - free_slots.size()); }
  const double* p(Index i) const { assert(i >= 0 && i < num_points()); return &xyz[3 * size_t(i)]; }
  double* p(Index i) { assert(i >= 0 && i < num_points()); return &xyz[3 * size_t(i)]; }
  const TetV& t(Index i) const { assert(i >= 0 && i < num_slots()); return tet[size_t(i)]; }

  Index add_tet(const TetV& v, int dom);
  void remove_tet(Index i);
  bool is_protected(Index a, Index b, Index c) const;

  // Starts tracking with measure m (no-op if it tracks m already; another
  // measure starts afresh). The caller keeps the passes' options fixed
  // while it tracks.
  void track(TetMeasure m);
  // Point p was moved (call after every change of its coordinates).
  void moved(Index p);
  // The same, with measure m of every tet of p's star at p's new place in
  // star order (as tet_measure gives them): kept as the cache's if it
  // tracks m (issue 18: the line search and the polishing measured the
  // whole star before taking a move; the next visit of p or of a
  // neighbour would measure those tets again).
  void moved(Index p, TetMeasure m, const double* star_measures);
  // Measure m of live slot t (cached while tracking m).
  double measure(Index t, TetMeasure m) {
    const TetV& v = tet[size_t(t)];
    if (!tracking || m != tracked_measure) return tet_measure(p(v[0]), p(v[1]), p(v[2]), p(v[3]), m);
    double& q = measure_cache[size_t(t)];
    if (!(q == q)) q = tet_measure(p(v[0]), p(v[1]), p(v[2]), p(v[3]), m);
    return q;
  }
  bool is_settled(Index p) const { return size_t(p) < settled.size() && settled[size_t(p)]; }
  bool is_calm(Index p, std::uint8_t bit) const { return size_t(p) < calm.size() && (calm[size_t(p)] & bit); }
  void set_calm(Index p, std::uint8_t bit);
  // Whether a swap search at live slot t would fail as it did last time;
  // and noting that it failed now.
  bool swap_still_fails(Index t) const;
  void swap_failed(Index t);
  // The smallest measure m of p's star (cached measures while tracking m).
  double star_measure(Index p, TetMeasure m);
  // neighbours(*this, p, ...), cached while tracking; valid until a tet
  // comes or goes.
  const std::vector<Index>& neighbours_of(Index p);

 private:
  std::vector<Index> nbr_scratch_;
  // p's star changed (a tet came or went if topo) at `clock`. Points
  // appended after track() (splits) have no entries: never calm, always
  // changed.
  void changed(Index p, bool topo) {
    const size_t i = size_t(p);
    if (i < calm.size()) calm[i] = 0;
    if (i < geo_stamp.size()) {
      geo_stamp[i] = clock;
      if (topo) topo_stamp[i] = clock;
    }
  }
};

// The distinct neighbours of p (corners of its star other than p), in
// increasing order.
void neighbours(const VolumeData& d, Index p, std::vector<Index>& out);

// Arrays of a 3D mesh: its tets, its surface triangles as protected faces,
// their points fixed (also points in no tet).
VolumeData volume_data(const Mesh& m);
// The surface's triangles as d's protected faces (sorted, unique), their
// points and the points of no tet fixed; d's stars and fixed are sized.
void protect_surface(const Mesh& m, VolumeData& d);
// Writes points and the live tets back (tets compacted; their order may
// change; points added by edge splits appended); surface triangles are left
// as they are. `threads`: side by side (the same mesh for any count).
void write_back(const VolumeData& d, Mesh& m, int threads = 1);

// Exact orientation (geom/predicates.h): tet v positive; or positive with
// point `moved` placed at q.
bool positive(const VolumeData& d, const TetV& v);
bool positive_with(const VolumeData& d, const TetV& v, Index moved, const double* q);
// All tets of p's star positive with p at q.
bool star_valid_with(const VolumeData& d, Index p, const double* q);

double tet_measure(const double* a, const double* b, const double* c, const double* d, TetMeasure m);
double tet_measure(const VolumeData& d, const TetV& v, TetMeasure m);
// Smallest dihedral angle (degrees) of the live tets.
double min_dihedral(const VolumeData& d);

}  // namespace mg::improve
