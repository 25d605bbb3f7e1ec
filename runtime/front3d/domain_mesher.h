// The tetrahedral front of one domain (paper, sections 5.1, 5.2): steps,
// class raises, and past the widest class cavity fills and local repair
// (volume_mesher.h drives it per domain; domain_split.h per cell).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "front3d/box_tree3d.h"
#include "front3d/front3d.h"
#include "front3d/rule_step3d.h"
#include "front3d/volume_options.h"
#include "mesh/mesh.h"

namespace mg::front3d {

// A cell of a split domain (domain_split.h): the run only takes steps
// whose reach cube (RuleStep3d::reach_cube, holding the environment and
// every candidate) lies in the open box, and only applies a candidate
// whose tet faces cancel no front face outside it. Every face it makes,
// cancels or sees then lies in the open box: runs of disjoint cells never
// see each other's work and may run side by side. A face it cannot take,
// or one that fails in the widest class, is set aside (alive, not
// requeued) for a later phase; there are no cavity fills or repairs in a
// cell (they may reach out of it).
struct Cell {
  double lo[3], hi[3];
};

// One domain (or one cell of it): the front, its search tree, the tets made so far.
class DomainMesher {
 public:
  DomainMesher(Mesh& work, int domain, const SizeField3& h, const VolumeOptions& opt,
               VolumeStats& stats)
      : work_(work), domain_(domain), h_(h), opt_(opt), stats_(stats),
        tree_(work.bounding_box()[0], work.bounding_box()[1]),
        step_(work, front_, tree_, opt.step), first_new_(work.num_points()) {
    front_.set_depth_first(opt.depth_first);
  }

  void add_boundary(Index a, Index b, Index c, int cls = 1) {
    int id;
    if (front_.add(a, b, c, cls, &id) == Front::Add::Added) insert_tree(id);
    else if (front_.num_slots() > id && !front_.face(id).alive) tree_.remove(id);
  }

  // A sheet's triangle inside the domain (a surface tlo, csg::SheetObject):
  // both orientations go into the front and stay there until a tet on
  // that side takes each; a removed tet gives its side back (never
  // cancelling the other), and the grown star never reaches across it.
  void add_sheet(Index a, Index b, Index c) {
    for (const auto& f : {std::array<Index, 3>{a, b, c}, std::array<Index, 3>{a, c, b}}) {
      int id;
      if (front_.add_keeping_reverse(f[0], f[1], f[2], 1, &id) == Front::Add::Added) insert_tree(id);
    }
    sheet_.insert(sorted3(a, b, c));
  }

  // Tets made before (an earlier phase of a split domain), so that repairs
  // and fills can remove them.
  void add_existing_tet(const std::array<Index, 4>& t) { add_tet(t); }
  // The same for all of `tets` at once (before any other tet, with no
  // progress callback), the points' lists built side by side on `threads`.
  void add_existing_tets(std::vector<std::array<Index, 4>> tets, int threads);
  // Steps only inside cell c (nullptr: everywhere); c must outlive run().
  void set_cell(const Cell* c) { cell_ = c; }
  bool run(std::string& error, Vec3& where);
  // With n > 0 run() stops (false, repair_budget_spent() true) where it
  // would make its nth local repair: a lattice core's shell in trouble
  // (LatticeOptions::max_shell_repairs).
  void set_repair_budget(long long n) { repair_budget_ = n; }
  // The same at its nth poor cavity fill (LatticeOptions::max_shell_poor_fills).
  void set_poor_fill_budget(long long n) { poor_fill_budget_ = n; }
  bool repair_budget_spent() const { return budget_spent_; }
  std::vector<std::array<Index, 4>> take_tets() { return std::move(tets_); }
  std::vector<char> take_alive() { return std::move(tet_alive_); }
  // Calls f(v, cls) for each face left in the front, in slot order.
  template <class F>
  void for_front_faces(F&& f) const {
    for (int g = 0; g < front_.num_slots(); ++g)
      if (front_.face(g).alive) f(front_.face(g).v, front_.face(g).cls);
  }

 private:
  long long repair_budget_ = 0, poor_fill_budget_ = 0, poor_fills_ = 0;
  // Counts a poor fill; true (error set, budget_spent_) at the budget's last.
  bool poor_fill_spent(std::string& error) {
    if (poor_fill_budget_ <= 0 || ++poor_fills_ < poor_fill_budget_) return false;
    budget_spent_ = true;
    error = "the lattice core's shell needs " + std::to_string(poor_fill_budget_) + " poor cavity fills";
    return true;
  }
  bool budget_spent_ = false;
  // Front faces go into the tree with their corners (points do not move
  // while the front runs; improvement comes after).
  void insert_tree(int f) {
    const FrontFace& ff = front_.face(f);
    double x[9];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) x[3 * i + k] = work_.point(ff.v[i])[k];
    tree_.insert_triangle(f, ff.v.data(), x);
  }
  // Toggles face (a,b,c) against the front: its reverse there is removed,
  // otherwise it is added. False if the same oriented face is already there.
  static std::array<Index, 3> sorted3(Index a, Index b, Index c) {
    std::array<Index, 3> s{a, b, c};
    std::sort(s.begin(), s.end());
    return s;
  }
  bool is_sheet(Index a, Index b, Index c) const { return !sheet_.empty() && sheet_.count(sorted3(a, b, c)); }
  // A removed tet's inward face (a,b,c) back into the front: toggle, but a
  // sheet's triangle is added beside its other side (csg::SheetObject).
  bool untoggle(Index a, Index b, Index c) {
    if (!is_sheet(a, b, c)) return toggle(a, b, c);
    int id;
    if (front_.add_keeping_reverse(a, b, c, 1, &id) != Front::Add::Added) return false;
    insert_tree(id);
    return true;
  }
  bool toggle(Index a, Index b, Index c) {
    int id;
    switch (front_.add(a, b, c, 1, &id)) {
      case Front::Add::Added: insert_tree(id); return true;
      case Front::Add::Cancelled: tree_.remove(id); return true;
      case Front::Add::Duplicate: return false;
    }
    return false;
  }
  bool apply(const Candidate& c);
  bool inside_cell(Index p) const {
    const Vec3& x = work_.point(p);
    for (int k = 0; k < 3; ++k)
      if (!(x[k] > cell_->lo[k] && x[k] < cell_->hi[k])) return false;
    return true;
  }
  // Cell mode: face f's reach cube lies in the open cell.
  bool cube_in_cell(int f, double h) const;
  // Cell mode: every front face candidate c cancels lies in the open cell.
  bool cancels_in_cell(const Candidate& c) const;
  const Cell* cell_ = nullptr;
  void add_tet(const std::array<Index, 4>& t);
  int add_star(Index apex, const std::vector<std::array<Index, 3>>& faces);
  bool repair(int face, int level, double h);
  // Closes the front component of `face` by a star (cavity_fill.h) if it has
  // at most max_faces faces. -1: inconsistent front (fatal), 0: no, 1: done.
  int fill_component(int face, size_t max_faces, double min_quality);
  // The front component of `face` (breadth-first over shared edges), or
  // empty if it has more than max_faces faces.
  std::vector<int> component(int face, size_t max_faces) const;
  // Closes the component of `face` by a star after removing the fewest
  // meshed tets (cavity_fill.h, grow_star_fill), with the first of the
  // quality floors `tiers` that has such a star (its index in *tier). Same
  // return as above. found: the component of `face` to at least max_faces
  // faces (empty: more), if the caller has it.
  int grow_fill(int face, double h, size_t max_faces, const std::vector<double>& tiers, size_t max_grow,
                int* tier, const std::vector<int>* found = nullptr);
  void kill_tet(int t);
  // The flat tet of RuleStep3d::run_flat at face f, floors flat_floor, then
  // down by tenths to `lowest`: 1 applied, 0 none, -1 inconsistent front
  // (error set).
  int flat_step(int f, double h, int cls, double lowest, long long steps, std::string& error,
                const Vec3& where);
  // The ray from face f's centroid along its inner normal meets another
  // front face within distance d, both with only boundary points: f faces
  // a wall or gap of the geometry thinner than d.
  bool across_gap(int f, double d) const;
  // A flat tet was needed in the cell `key` (keyed as repairs_at_) or in
  // one of its 26 neighbours.
  bool near_flat(const std::array<long long, 3>& key) const;
  void dump_front() const {
    const char* path = std::getenv("MG_FRONT3D_DUMP");
    if (!path) return;
    FILE* fp = std::fopen(path, "w");
    if (!fp) return;
    for (int g = 0; g < front_.num_slots(); ++g) {
      if (!front_.face(g).alive) continue;
      std::fprintf(fp, "f");
      for (Index v : front_.face(g).v)
        std::fprintf(fp, " %d %.17g %.17g %.17g", v, work_.point(v)[0], work_.point(v)[1], work_.point(v)[2]);
      std::fprintf(fp, "\n");
    }
    std::fclose(fp);
  }
  double rms_edge(int f) const {
    const FrontFace& ff = front_.face(f);
    double s = 0;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        const double d = work_.point(ff.v[i])[k] - work_.point(ff.v[(i + 1) % 3])[k];
        s += d * d / 3;
      }
    return std::sqrt(s);
  }
  // The h a step of face f asks (VolumeOptions::interior_size).
  double step_size(int f) const;
  // "domain N: inconsistent front WHAT at (x, y, z)": the error of a front
  // update that does not match the front (a bug, never the geometry).
  std::string inconsistent(const char* what, const Vec3& where) const;
  // step_size per front slot, for the vertices it was computed for (a face
  // takes ~2-3 steps, class raises; the size field's query was ~2 % of a
  // small run): a slot whose face changed is computed again.
  struct StepSize {
    std::array<Index, 3> v{-1, -1, -1};
    double h = 0;
  };
  mutable std::vector<StepSize> step_size_;
  Vec3 centroid(int f) const {
    const FrontFace& ff = front_.face(f);
    Vec3 c{0, 0, 0};
    for (Index v : ff.v)
      for (int k = 0; k < 3; ++k) c[k] += work_.point(v)[k] / 3;
    return c;
  }

  Mesh& work_;
  int domain_;
  const SizeField3& h_;
  const VolumeOptions& opt_;
  VolumeStats& stats_;
  Front front_;
  BoxTree3d tree_;
  RuleStep3d step_;
  std::vector<std::array<Index, 4>> tets_;
  std::vector<char> tet_alive_;
  mutable std::vector<char> comp_mark_;  // component(): per front slot, all 0 between calls
  mutable std::vector<int> comp_near_;
  // The live tets at each point, oldest first, as lists threaded through
  // flat arrays (issue 8: no heap block per point): a corner is 4 * tet + i,
  // corner_next_ links a point's corners, first_/last_ are per point (-1:
  // none).
  std::vector<int> corner_next_, first_, last_;
  template <class F>
  void for_tets_at(Index p, F&& f) const {
    if (p >= static_cast<Index>(first_.size())) return;
    for (int c = first_[static_cast<size_t>(p)]; c >= 0; c = corner_next_[static_cast<size_t>(c)]) f(c >> 2);
  }
  // Repairs per place: a cell of size h around the stuck face's centroid
  // (a repeated repair there removes a larger ball).
  std::map<std::array<long long, 3>, int> repairs_at_;
  // Cells of size h (keyed as repairs_at_) where a face needed a flat tet
  // after the grown star failed: there the flat step comes first.
  std::set<std::array<long long, 3>> flat_at_;
  std::set<std::array<Index, 3>> sheet_;  // sorted triples of the sheets' triangles (add_sheet)
  Index first_new_;     // points from here on were made by the front
  long long made_ = 0;  // tets ever made (removed ones too): progress while faces are parked

};

// Tets to expect in the domain the closed front `faces` bounds (its
// volume over that of a regular tet at the smallest h at a face centroid),
// and the step limit that follows when none is given.
double expected_tets(const Mesh& m, const std::vector<std::array<Index, 3>>& faces, const SizeField3& h);
long long default_max_steps(double expected, long long faces);

// Counters of one run (a domain, a cell) added to those of the runs before it.
void accumulate(VolumeStats& to, const VolumeStats& d);

}  // namespace mg::front3d
