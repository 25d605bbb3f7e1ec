// The volume front's options and counters (volume_mesher.h), apart from
// its entry point, so that the per-domain and per-cell runs
// (domain_mesher.h, domain_split.h) share them without including the
// driver.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "front3d/rule_step3d.h"
#include "mesh/mesh.h"

namespace mg::front3d {

using SizeField3 = std::function<double(const Vec3&)>;

// A lattice core of the domain's interior (lattice_core.h).
struct LatticeOptions {
  // Minimal expected tets of a domain (expected_tets) for a core; 0: off.
  double min_expected = 0;
  // The domain's expected tets (expected_tets), 0 unknown: the core's tet
  // array is allocated with room for the shell's tets (at most as many
  // again as the core's), which a split domain's cells append to it: two
  // reallocations of the whole array were ~0.05 s of serial time on the
  // sphere at 1M tets. Room not used is never touched (not resident).
  double room_for = 0;
  double gap = 0.5;       // free distance from a core cell to a surface face near (within 14 degrees of) a grid plane, in h
  // ... and to any other face: on the sphere at ~57k tets the front takes
  // 51.3k steps at 0.5, 37.3k at 0.3, 32.4k at 0.2, 33.9k at 0.1 (p3 at
  // ~130k: 292k, 284k, 268k, 276k), the mean radius ratio 0.912 -> 0.923.
  double gap_tilted = 0.2;
  // ... and to a face on a grid plane (a plane of the geometry, its normal
  // within ~1 degree of an axis), whose shell then has one thickness T,
  // gap_plane <= T < gap_plane + half a cube, the grid shifted to bring T
  // nearest gap_plane + a quarter cube. T takes one of two values a fifth
  // of h or so apart, by h; at 0.3 the thinner one is taken more often: p3
  // at ~300k gained (h 1.67: T 0.53 h instead of 0.84 h, CPU per tet -6 %,
  // steps per tet 1.017 to 0.932; h 1.69: -4 %; h 1.643: the same T), a
  // cube of side 10 lost (h 0.40: T 0.49 h instead of 0.80 h, CPU per tet
  // +9 % in the improvement, mean radius ratio 0.924 to 0.919; h 0.38
  // the same CPU per tet), the sphere stayed within 0.4 % of its steps. Not
  // a gain everywhere, so it stays the gap of faces near a grid plane.
  double gap_plane = 0.5;
  double flat = 0.1;      // the size field within (1 - flat, 1] of the largest size
  // The cube's side, in units of h (edges 1.04 h and 1.2 h). With
  // interior_size 1 this was about the front's tets per volume (sphere,
  // ~300k tets: 6 % fewer than the front alone); with interior_size 1.2 the
  // front alone makes fewer (sphere at h 1.2: 13.0k, the core at 1.2 16.8k,
  // at 1.32 13.7k). 1.32 would match the count but it cost 8-11 % more CPU
  // per tet at ~300k (the sphere 12.9 against 11.9 us, p3 37.4 against 33.6
  // with the depth-first shell) and 0.003-0.009 of mean radius ratio: the
  // shell it leaves is thicker (issue 18 measures tets per CPU second at
  // equal counts), so the core stays 1.2 h, about a quarter denser than the
  // front's interior.
  double spacing = 1.2;
  // A shell that needs this many local repairs (section 5.3) gives the
  // core up: the domain is meshed again by the front alone (volume_mesher
  // run_domain, counted in VolumeStats::cores_dropped). Where the shell is
  // too thin to grade from a curved surface's small size to the cubes'
  // (Netgen's revolution tutorial at h 0.2: the chordal rule's 0.13 against
  // the cubes' 0.24 under a concave ridge) its last faces took 14 s of
  // fills, repairs and 159 flat tets, min dihedral 20.9; the front alone
  // 1.2 s, 29.0. Good shells need none (sphere and p3 at ~300k, cube,
  // torus, ellipsoid at ~50-300k); the trouble starts near the end, so the
  // first run costs little. 0: never.
  int max_shell_repairs = 8;
  // ... and so does a shell whose closure needs this many poor cavity
  // fills: stars that only closed at the lower floors (radius ratio 0.01
  // or 1e-3, DomainMesher::run's second tier group, or the last star or
  // grown star of any positive tets). Such a star leaves slivers between a curved
  // surface's small triangles that improvement cannot fix: Netgen's
  // revolution tutorial at h 0.156 took 8 of them (and no repair) under
  // its crest, min dihedral 6.4 after improvement against 28.8 for the
  // front alone. Good shells need none (sphere, p3, cube at ~100-300k
  // tets); 0: never.
  int max_shell_poor_fills = 4;
};

struct VolumeOptions {
  int max_class = 10;          // highest quality class before local repair
  int class_step = 1;          // classes a failing face moves up
  // From class late_from on, late_step classes at a time: a face that failed
  // three classes seldom succeeds in the next (p3, sphere: 6 % of the steps
  // in classes 3 to 9 apply a rule, ~25 % of all steps are there), and the
  // classes it skips cost steps without changing the quality after
  // improvement (issue 18: steps per tet -8 %, README table's figures the
  // same within 0.001 in mean radius ratio). The widest class stays max_class.
  int late_from = 3;
  int late_step = 2;
  // In a domain with a lattice core the front fills a shell one or two tets
  // thick between the surface and the core; there, within a class, the
  // newest face goes first (Front::set_depth_first): the faces a tet just
  // made are closed while their neighbourhood is simple, and fewer steps
  // fail (issue 18; p3 and the sphere at ~300k tets: 12-16 % fewer steps,
  // 13-17 % less CPU, mean radius ratio the same or higher). Not without a
  // core: in open growth the newest-first front runs ahead of itself and
  // meets itself at poor angles (the small shipped examples lost up to 6
  // degrees of min dihedral).
  bool depth_first_in_shell = true;
  bool depth_first = false;    // set per domain by the volume mesher (core or not)
  // In such a shell, a face whose cached rejections' blockers are all still
  // in the front takes no step below the widest class (StepOptions::
  // skip_blocked_below): it rises at once. In the next class such a retry
  // nearly always failed again (87 %); the widest class still runs the
  // rules (skipping there too sent ball_in_block's faces to the cavity
  // fills: 3x the fills, min dihedral 24.4 instead of 28.8). Issue 18:
  // p3 and the sphere at ~300k tets take 18 % and 21 % fewer steps that
  // gather and match, mean radius ratio the same within 0.0002. Waking such a face in its own class when a blocker left the
  // front was tried instead: 4 % more steps (the next tet blocks it again).
  bool skip_blocked_in_shell = true;
  bool interpret = false;      // rule interpreter instead of generated matchers
  double reach = 2.2;          // environment half-box, in local h (StepOptions::reach)
  // The size a step asks of its new tets where its base face has no
  // surface point, in units of the size field's h (the step clamps it to
  // 1.25x the base's rms edge). At 1 the interior tets came out smaller
  // than h (a 10-cube at h 1: 7360 tets, interior edges 1.09 h; Netgen 6.2
  // 5520 and 1.26 h); at 1.2 5987 and 1.22 h, mean radius ratio the same.
  // Faces with a surface point keep h: scaling them too (1.1 to 1.15)
  // cost the shipped examples 0.01-0.03 of mean radius ratio, the
  // tets between the surface's size and the larger one being graded too fast.
  double interior_size = 1.2;
  // Points below this index are the surface mesh's (set by mesh_volumes;
  // -1: the points the domain's run starts with).
  Index surface_points = -1;
  long long max_repairs = -1;  // per domain; -1: 20 + max(faces, expected tets) / 4
  int max_repair_level = 4;    // rings of tets removed around one stuck place
  long long max_steps = 0;     // per domain; 0: from the expected tet count
  // A stuck face's front component of at most this many faces is closed by a
  // star of tets (cavity_fill.h) if their radius ratios are >= cavity_quality.
  size_t max_cavity_faces = 400;
  double cavity_quality = 0.1;
  // A stuck component may absorb up to this many meshed tets to become a
  // star (cavity_fill.h, grow_star_fill).
  size_t max_grow_tets = 64;
  // Where rules and fills failed at a face (a thin wall or gap: every good
  // tet leaves it), before local repair, the fallback's tet to a front
  // point with radius ratio >= flat_floor, then down by tenths to 1e-2 of
  // it (RuleStep3d::run_flat); once repairs there are used up, down to
  // 1e-4 of it. 0 turns it off. A face where all that fails waits (parked)
  // while the rest of the front moves, and fails only when nothing moves.
  double flat_floor = 0.02;
  // Before a repair the flat step is taken only by a face across a wall or
  // gap thinner than flat_gap * min(h, the face's rms edge)
  // (DomainMesher::across_gap): elsewhere a
  // flat tet makes the next pocket worse (random_csg seed 42: 11 repairs
  // instead of 4, the front 4x slower) and a repair does better.
  double flat_gap = 0.1;
  // Local repairs next to a place where a flat tet was needed (the cells
  // around it, DomainMesher::near_flat): this many per domain, then such a
  // face waits (parked) until the front is otherwise stuck, when they are
  // allowed again. A repair there removes the flat tets that closed the
  // thin place, the front comes back to it, and the repairs chase each
  // other along it (cylinder_sphere_near_tangent, an annulus 2.2e-5 wide:
  // millions of steps without an end; random_csg seed 25: 15 repairs, the
  // whole run 0.87 s against 0.20 s with 2). With none allowed seed 73's
  // front waits longer (0.37 s against 0.20 s); with 2 it takes 0.17 s.
  int repairs_near_flat = 2;
  StepOptions step;            // quality floor and scoring (interpret/reach copied in)
  LatticeOptions lattice;      // off unless lattice.min_expected > 0
  // Domains meshed side by side (the mesh is the same for any count). The
  // size field must then allow concurrent calls after a first one.
  int threads = 1;
  // Cells per phase of a split domain (domain_split.h); the mesh depends on
  // this, not on threads. 0: 2 for a domain of ~150k or more expected tets,
  // else 1 (no split).
  int regions = 0;
  std::function<void(long long tets)> progress;  // every ~1000 tets (one call at a time)
  // More tets made than this (0: no limit), counted over all domains and
  // cells in `tets_made`, stop the run with an error naming the domain and
  // the place, `limit_why` after the count (a size field that keeps
  // shrinking). The count is shared by the threads.
  long long max_tets = 0;
  std::shared_ptr<std::atomic<long long>> tets_made;
  std::string limit_why;
  // Set by another thread (a library caller's progress hook): every domain
  // and cell stops within 256 steps, failing with error "cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

// Classes counted one by one in VolumeStats (a higher one counts in the last).
inline constexpr int kCountedClasses = 12;

struct VolumeStats {
  long long steps = 0, applied = 0, class_raises = 0, repairs = 0, removed_tets = 0;
  // Per quality class (index cls - 1, the last holds the rest): steps tried
  // and rules applied there, so the steps per tet and where the failures
  // happen can be read from any run.
  long long steps_in_class[kCountedClasses] = {}, applied_in_class[kCountedClasses] = {};

  long long cavity_fills = 0;
  // The grown star's work (cavity_fill.h, FillStats): calls, apexes tried,
  // cone tets evaluated, growths started, tets removed while growing.
  long long fill_calls = 0, fill_apexes = 0, fill_cone_tets = 0, fill_growths = 0, fill_grown_tets = 0;
  // Grown-star searches (cavity_fill.h) past the widest class that found no
  // fill: on a thin wall they are most of the front's time.
  long long failed_fills = 0;
  // Tets made by RuleStep3d::run_flat past every other means, and the times
  // a face waited for its neighbours (DomainMesher::run).
  long long flat_tets = 0, parked = 0;
  long long tets = 0, points = 0;
  // Tets and cubes of lattice cores (lattice_core.h), made before the front.
  long long core_tets = 0, core_cubes = 0;
  // Cores given up after LatticeOptions::max_shell_repairs (the domain
  // meshed again without one); the other counters are the second run's.
  long long cores_dropped = 0;
  int highest_class = 1;
  // Split domains (domain_split.h): faces a cell's run left for a later
  // phase (each time one is); the steps of each cell, phase 1's cells then
  // phase 2's (summed over domains), and of the last, unsplit phase: how
  // evenly the work splits.
  long long set_aside = 0;
  std::vector<long long> cell_steps;
  long long serial_steps = 0;
  int max_front = 0;
  StepStats step;
};

}  // namespace mg::front3d
