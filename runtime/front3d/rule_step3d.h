// One step of the 3D advancing front (paper, section 5.1, figure 7, in three
// dimensions): for a base front face, gather the environment from the search
// tree, transform it to reference position, run the tetrahedron rules, place
// the new points, test the free zones exactly, validate in real coordinates,
// and return the best applicable candidate.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "front3d/box_tree3d.h"
#include "front3d/free_zone3d.h"
#include "front3d/front3d.h"
#include "front3d/rule_analysis.h"
#include "geom/intersect.h"
#include "mesh/mesh.h"
#include "rules/environment.h"
#include "rules/rule_table.h"

namespace mg::front3d {

struct StepOptions {
  bool interpret = false;        // table interpreter instead of generated matchers
  // The environment: the front faces meeting both the box of half-size
  // reach * h around the base centroid and the region, in reference
  // position (units of h), spanned by every rule's points, new points and
  // zone corners (and the fallback's apexes) grown by `margin` on each side
  // except below the base plane (z < 0, the meshed side, where no rule
  // reaches), where it ends at -below. A candidate must lie in both
  // (validate), so a front face that misses either cannot block one.
  double reach = 2.2;
  double margin = 1.0;
  double below = 0.25;
  // Below fallback_class, cut the region to what the rules can reach in
  // the step's class (RuleStep3d::class_region_); off only for the tests.
  bool class_regions = true;
  double quality_weight = 3.0;   // score = penalty + w * sum(1/q - 1), q = radius ratio
  // Class c accepts no tet with radius ratio below
  // max(floor_min, quality_floor - floor_step * (c - 1)).
  double quality_floor = 0.35;
  double floor_step = 0.03;
  double floor_min = 0.08;
  // Drop the matches of a rule's twin (RuleStep3d::twin_); off only to
  // show in the tests that the mesh stays the same.
  bool drop_twins = true;
  int max_matches = 256;
  // Below this class a face whose earlier rejections' blockers are all
  // still in the front takes no step: its class rises at once. Such retries
  // are a fifth of all steps and nearly all fail again (the same matches
  // give the same zones and tets while the blockers stay). Off (0) by
  // default: at 6 the sphere at ~60k takes 17 % fewer steps and ~9 % less
  // CPU at the same quality, but the cone's min dihedral falls to 28.1
  // degrees, under its bar of 28.6 (tests/app/quality_bars_test.cpp), and
  // dropped twins (drop_twins) no longer leave the mesh unchanged. In a
  // lattice core's shell it is on below the widest class
  // (VolumeOptions::skip_blocked_in_shell).
  int skip_blocked_below = 0;
  int fallback_class = 4;        // from this class on, the last resort of fallback()         // matches scored per step (all rules)
  const rules::RuleSet* rules = nullptr;
};

struct StepStats {
  long long tree_visits = 0, gathered = 0, matches = 0;
  long long zone_rejects = 0, real_rejects = 0, quality_rejects = 0;
  long long max_env_points = 0;
  long long fallbacks = 0;       // steps done by the last resort
  long long cached_rejects = 0;  // candidates skipped: blocked in an earlier class
  // Steps that retried a face while every blocker of its earlier rejections
  // was still in the front (only what the higher class admits can help).
  long long blocked_retries = 0;
  long long blocked_skips = 0;    // steps skipped so (skip_blocked_below): no gather, no match
};

// A chosen rule application in real coordinates. Tet vertex ids: >= 0 an
// existing mesh point, < 0 new point -(id+1).
struct Candidate {
  int rule = -1;
  double score = 0;
  int nnew = 0;
  Vec3 new_points[rules::kMaxNewPoints];
  int ntets = 0;
  std::array<long, 4> tets[8];
  double min_quality = 0;
};

class RuleStep3d {
 public:
  RuleStep3d(const Mesh& m, const Front& front, const BoxTree3d& tree, const StepOptions& opt);

  // The best applicable candidate for base face `face` at local size h and
  // quality class cls; false if none.
  bool run(int face, double h, int cls, Candidate& out, StepStats& stats);
  // The box of half-size reach * s around face's centroid (s: h clamped to
  // the face's size, the scale of its reference position) that holds its
  // step's environment and every candidate validate accepts, exactly as
  // the step computes it.
  void reach_cube(int face, double h, double* lo, double* hi) const;
  // The last resort of fallback() alone, with quality floor `floor` instead
  // of the class's: the flat tets a thin wall or gap forces (a tet from the
  // base to a front point across the gap), on the same exact validation.
  // For faces where the rules, fills and repairs have all failed
  // (DomainMesher::run); no rejection is cached.
  bool run_flat(int face, double h, int cls, double floor, Candidate& out, StepStats& stats);

  // For the tests: the environment of face at h in class cls alone (local
  // point -> mesh point, local face -> front face), the box the tree was
  // asked for, and the reference coordinates in that step's frame; region
  // (lo, hi: reference coordinates) is the one the filter used.
  const rules::Environment& gather_only(int face, double h, int cls) {
    gather(face, h, cls);
    return env_;
  }
  const std::vector<Index>& env_points() const { return env_global_; }
  const std::vector<int>& env_faces() const { return env_face_; }
  void query_box(double* lo, double* hi) const {
    for (int k = 0; k < 3; ++k) lo[k] = box_lo_[k], hi[k] = box_hi_[k];
  }
  void reference_of(const double* x, double* r) const { to_ref(x, r); }
  Vec3 real_of(const double* r) const { return to_real(r); }
  void region_of(int cls, double* lo, double* hi) const;

 private:
  static constexpr size_t kNoZone = static_cast<size_t>(-1);
  struct Scored {
    rules::Match match;
    Candidate cand;
    // Offset of its zone corners (real coordinates, ncorners*3) in
    // zone_buf_, kNoZone until place_zone (only validated candidates need
    // them).
    size_t zone = kNoZone;
  };
  void place_zone(Scored& s);
  void run_placer(const rules::Match& mt, double* newp, double* zone) const;
  void gather(int face, double h, int cls);
  // The reference position's scale for a base with corners P at size h,
  // and the reach cube around it (reach_cube).
  static double step_scale(const double* const* P, double h);
  void cube_of(const double* const* P, double scale, double* lo, double* hi) const;
  void score(const rules::Match& mt, int cls, std::vector<Scored>& out, StepStats& stats);
  // floor_override > 0 replaces the class's quality floor (run_flat).
  void fallback(int cls, std::vector<Scored>& out, double floor_override = 0);
  bool validate(const Scored& s, StepStats& stats);
  Vec3 to_real(const double* r) const;
  void to_ref(const double* x, double* r) const;
  // x in the region (computed reference coordinates, closed box).
  bool in_region(const double* x) const;

  static constexpr int kUnknown = -1, kForever = -2;
  // Rejections of one base face, packed (issue 8: this cache was most of the
  // front's peak memory): records of 5 + n Index, one per rejected match,
  //   [rule << 6 | based << 5 | n, blocker, bv0, bv1, bv2, pts[0 .. n-1]]
  // blocker: front face or kForever; bv: its vertices (slots are reused);
  // pts: the match's mesh points, without the base face's three if `based`
  // (the rule's base mapped to the base face in its own order, as nearly
  // always). A key (head, pts) appears at most once.
  static constexpr int kRecHead = 5, kRecBased = 32, kRecCount = 31;
  struct Cache {
    std::array<Index, 3> base{-1, -1, -1};
    std::vector<Index> rec;
  };
  // Gives back the lists of dead or reused slots and the records whose
  // blocker left the front: they can never skip a candidate again (a record
  // only skips while its blocker is there), so the chosen candidates stay
  // the same; only the memory goes.
  void prune_cache();
  // Record r of a list: its blocker is still the front face it was (or the
  // rejection holds forever), so the match it keys is blocked again.
  bool blocker_holds(const std::vector<Index>& rec, size_t r) const;
  std::vector<Cache> cache_;              // per front face slot
  long long runs_since_prune_ = 0;
  int blocker_ = kUnknown;                // set by validate on rejection

  const Mesh& m_;
  const Front& front_;
  const BoxTree3d& tree_;
  StepOptions opt_;
  const rules::RuleSet* set_;

  // The current environment.
  rules::Environment env_{3};
  std::vector<Index> env_global_;   // local point -> mesh point
  std::vector<int> env_face_;       // local face -> front face
  // gather's map mesh point -> local point: open addressing, a slot in use
  // iff its stamp is gen_.
  std::vector<Index> slot_key_;
  std::vector<int> slot_val_;
  std::vector<std::uint32_t> slot_gen_;
  std::uint32_t gen_ = 0;
  std::vector<int> hot_faces_, hot_points_;  // local ids that blocked a candidate this step
  // Per-step buffers, reused (no allocation per candidate once warm).
  std::vector<rules::Match> matches_;
  std::vector<Scored> scored_;
  std::vector<int> order_;
  std::vector<double> zone_buf_;
  std::vector<geom::ConvexHull> zone_hulls_, tet_hulls_;
  // validate's codes of a front face against a new tet, per face and tet
  // (8 a face): (generation << 2) | code (a stamp: no clearing).
  std::vector<std::uint32_t> sep_stamp_;
  std::uint32_t sep_gen_ = 0;
  // twin_[r]: a rule that places exactly what r places (the same points,
  // new points, zones and tets: variants that differ in tolerance or
  // penalty alone) at no higher penalty and earlier in the rule order, or
  // -1. A match of r binding the same points as a match of its twin gives
  // the same candidate, scored no better and validated to the same verdict,
  // so it is dropped (the chosen candidate stays the same).
  std::vector<int> twin_;
  std::vector<int> rule_first_, rule_end_;  // per rule: its matches in matches_
  void drop_twin_matches();
  std::vector<int> part_first_;     // rule -> index of its first zone part in hints_
  std::vector<HullHint> hints_;     // per zone part of every rule
  // Copies of the environment's real coordinates, contiguous for the
  // validation loops: per point xyz, per face its corners and its box.
  struct FaceGeom {
    FaceGeom() {}  // (no zeroing: gather's emplace_back fills every member)
    double x[9];   // corners
    double b[6];   // box: lo xyz, hi xyz
  };
  std::vector<double> ep_;
  std::vector<FaceGeom> fg_;
  double frame_o_[3], frame_e_[3][3], scale_ = 1;
  double region_lo_[3], region_hi_[3];  // reference coordinates
  // gather's region in class c < fallback_class (index c - 1): the region
  // cut to the box every point, new point and zone corner of the rules can
  // reach there (their tolerances at that class, exactly; see the
  // constructor). In it lies every candidate validate can accept, so a face
  // that misses it blocks none; from fallback_class on (the fallback may
  // use any point of the region) it is the region.
  std::vector<std::array<double, 6>> class_region_;
  double cube_lo_[3], cube_hi_[3];      // the box around the centroid
  double box_lo_[3], box_hi_[3];        // the tree query: it clipped to the region's real box
  long long tree_visits_ = 0;
};

}  // namespace mg::front3d
