#include "front3d/domain_mesher.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "front3d/cavity_fill.h"
#include "geom/predicates.h"
#include "mesh/parallel_for.h"

namespace mg::front3d {
namespace {

// The inward faces of a positive tet (a,b,c,d): normals point into it.
constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};

// MG_FRONT3D_TRACE=1 prints each local repair and cavity fill (place, front
// size); MG_FRONT3D_DUMP=FILE writes the front of a stuck domain, one face
// per line "f v x y z v x y z v x y z" (development aids).
bool trace_on() {
  static const bool on = std::getenv("MG_FRONT3D_TRACE") != nullptr;
  return on;
}

std::string fmt(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

}  // namespace

std::string DomainMesher::inconsistent(const char* what, const Vec3& where) const {
  return "domain " + std::to_string(domain_) + ": inconsistent front " + what + " at " + fmt(where);
}

void DomainMesher::add_tet(const std::array<Index, 4>& t) {
  const int id = static_cast<int>(tets_.size());
  ++made_;
  tets_.push_back(t);
  tet_alive_.push_back(1);
  if (static_cast<Index>(first_.size()) < work_.num_points()) {
    first_.resize(static_cast<size_t>(work_.num_points()), -1);
    last_.resize(static_cast<size_t>(work_.num_points()), -1);
  }
  for (int i = 0; i < 4; ++i) {
    const int c = 4 * id + i;
    const size_t v = static_cast<size_t>(t[static_cast<size_t>(i)]);
    corner_next_.push_back(-1);
    if (last_[v] >= 0) corner_next_[static_cast<size_t>(last_[v])] = c;
    else first_[v] = c;
    last_[v] = c;
  }
  ++stats_.tets;
  if (opt_.tets_made) opt_.tets_made->fetch_add(1, std::memory_order_relaxed);
  if (opt_.progress && stats_.tets % 1000 == 0) opt_.progress(stats_.tets);
}

void DomainMesher::add_existing_tets(std::vector<std::array<Index, 4>> tets, int threads) {
  if (!tets_.empty() || opt_.progress) {
    for (const auto& t : tets) add_tet(t);
    return;
  }
  // As add_tet one by one: the tets in order, each point's corners linked
  // in increasing order. Each task links the points of its own range,
  // scanning all corners (issue 18: ~0.08 s a million tets on one thread).
  const size_t n = tets.size(), np = static_cast<size_t>(work_.num_points());
  tets_ = std::move(tets);
  tets_.reserve(n + n / 8);  // room for the steps still to come
  tet_alive_.reserve(n + n / 8);
  tet_alive_.assign(n, 1);
  if (first_.size() < np) first_.resize(np, -1), last_.resize(np, -1);
  corner_next_.reserve(4 * (n + n / 8));
  corner_next_.assign(4 * n, -1);
  const long long ranges = std::max(1, threads);
  parallel_for(ranges, threads, [&](long long r) {
    const Index lo = static_cast<Index>(np * static_cast<size_t>(r) / static_cast<size_t>(ranges));
    const Index hi = static_cast<Index>(np * static_cast<size_t>(r + 1) / static_cast<size_t>(ranges));
    for (size_t c = 0; c < 4 * n; ++c) {
      const Index v = tets_[c / 4][c % 4];
      if (v < lo || v >= hi) continue;
      int& last = last_[static_cast<size_t>(v)];
      if (last >= 0) corner_next_[static_cast<size_t>(last)] = static_cast<int>(c);
      else first_[static_cast<size_t>(v)] = static_cast<int>(c);
      last = static_cast<int>(c);
    }
  });
  made_ += static_cast<long long>(n);
  stats_.tets += static_cast<long long>(n);
  if (opt_.tets_made) opt_.tets_made->fetch_add(static_cast<long long>(n), std::memory_order_relaxed);
}

// New points, tets, and the front update: each tet face toggles against the
// front (a face meeting its reverse cancels, section 5.1's front update).
bool DomainMesher::apply(const Candidate& c) {
  Index base = work_.num_points();
  for (int i = 0; i < c.nnew; ++i) work_.add_point(c.new_points[i]);
  for (int e = 0; e < c.ntets; ++e) {
    std::array<Index, 4> t;
    for (int i = 0; i < 4; ++i) {
      const long v = c.tets[e][i];
      t[i] = v >= 0 ? static_cast<Index>(v) : base + static_cast<Index>(-v - 1);
    }
    add_tet(t);
    // The outward face: cancels the inward one if that is in the front
    // (consumed), else it is a new front face.
    for (const auto& f : kTetFace)
      if (!toggle(t[f[0]], t[f[2]], t[f[1]])) return false;
  }
  return true;
}

// Local repair (past the widest class): remove the tets around the stuck
// face's vertices (level rings deep) and re-front the hole. Removing a tet
// toggles its inward faces: its front faces cancel, its faces against kept
// tets or the surface become front faces pointing into the hole.
bool DomainMesher::repair(int face, int level, double h) {
  // The tets around the stuck face's vertices, and every tet with a vertex
  // within level * h of its centroid: a round hole (level 1: about one
  // layer) that the rules re-front with room to spare.
  std::vector<int> kill;
  for (Index p : front_.face(face).v) for_tets_at(p, [&](int t) { kill.push_back(t); });
  const Vec3 c = centroid(face);
  const double r2 = (level * h) * (level * h);
  for (size_t t = 0; t < tets_.size(); ++t) {
    if (!tet_alive_[t]) continue;
    for (Index p : tets_[t]) {
      const Vec3& x = work_.point(p);
      const double d2 = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
                        (x[2] - c[2]) * (x[2] - c[2]);
      if (d2 <= r2) {
        kill.push_back(static_cast<int>(t));
        break;
      }
    }
  }
  std::sort(kill.begin(), kill.end());
  kill.erase(std::unique(kill.begin(), kill.end()), kill.end());
  for (int t : kill) {
    kill_tet(t);
    const auto& v = tets_[t];
    for (const auto& f : kTetFace)
      if (!untoggle(v[f[0]], v[f[1]], v[f[2]])) return false;
  }
  stats_.removed_tets += static_cast<long long>(kill.size());
  stats_.tets -= static_cast<long long>(kill.size());
  return true;
}

std::vector<int> DomainMesher::component(int face, size_t max_faces) const {
  // Breadth-first over shared edges: the neighbour across (u,v) holds (v,u).
  // Membership by a mark per front slot, cleared on return (a std::set
  // here was a third of the stuck faces' fill time on seed 5's half shell,
  // whose large fronts the search crosses to its limit).
  std::vector<char>& in = comp_mark_;
  if (in.size() < static_cast<size_t>(front_.num_slots())) in.resize(static_cast<size_t>(front_.num_slots()), 0);
  std::vector<int> comp{face};
  in[static_cast<size_t>(face)] = 1;
  auto done = [&](std::vector<int> r) {
    for (int g : comp) in[static_cast<size_t>(g)] = 0;
    return r;
  };
  std::vector<int>& near = comp_near_;
  for (size_t i = 0; i < comp.size(); ++i) {
    const auto v = front_.face(comp[i]).v;
    for (int e = 0; e < 3; ++e) {
      const Index a = v[e], b = v[(e + 1) % 3];
      near.clear();
      tree_.query(work_.point(a).data(), work_.point(a).data(), near);
      for (int g : near) {
        if (in[static_cast<size_t>(g)]) continue;
        const auto& w = front_.face(g).v;
        for (int k = 0; k < 3; ++k)
          if (w[k] == b && w[(k + 1) % 3] == a) {
            in[static_cast<size_t>(g)] = 1;
            comp.push_back(g);
            break;
          }
      }
      if (comp.size() > max_faces) return done({});
    }
  }
  // Both sides of a sheet's triangle in one component: no star closes it
  // (the sheet lies inside the hole, csg::SheetObject); the rules must.
  if (!sheet_.empty())
    for (int g : comp) {
      const auto& v = front_.face(g).v;
      const int r = front_.find_reverse(v[0], v[1], v[2]);
      if (r >= 0 && in[static_cast<size_t>(r)]) return done({});
    }
  return done(comp);
}

void DomainMesher::kill_tet(int t) {
  tet_alive_[t] = 0;
  for (int i = 0; i < 4; ++i) {  // unlink corner 4t+i from its point's list
    const size_t v = static_cast<size_t>(tets_[t][static_cast<size_t>(i)]);
    const int c = 4 * t + i;
    int prev = -1;
    for (int k = first_[v]; k != c; k = corner_next_[static_cast<size_t>(k)]) {
      assert(k >= 0);  // a live tet is in the lists of its points
      prev = k;
    }
    const int next = corner_next_[static_cast<size_t>(c)];
    if (prev >= 0) corner_next_[static_cast<size_t>(prev)] = next;
    else first_[v] = next;
    if (last_[v] == c) last_[v] = prev;
  }
}

int DomainMesher::grow_fill(int face, double h, size_t max_faces, const std::vector<double>& tiers,
                           size_t max_grow, int* tier, const std::vector<int>* found) {
  const std::vector<int> comp = found ? *found : component(face, max_faces);
  if (comp.empty() || comp.size() > max_faces) return 0;
  // The component's faces marked (comp_mark_, cleared on every return).
  std::vector<char>& mark = comp_mark_;
  if (mark.size() < static_cast<size_t>(front_.num_slots())) mark.resize(static_cast<size_t>(front_.num_slots()), 0);
  for (int g : comp) mark[static_cast<size_t>(g)] = 1;
  struct Unmark {
    std::vector<char>& m;
    const std::vector<int>& c;
    ~Unmark() {
      for (int g : c) m[static_cast<size_t>(g)] = 0;
    }
  } unmark{mark, comp};
  auto in_comp = [&](int g) { return g >= 0 && static_cast<size_t>(g) < mark.size() && mark[static_cast<size_t>(g)]; };
  std::vector<std::array<Index, 3>> faces;
  for (int g : comp) faces.push_back(front_.face(g).v);
  GrowSource src;
  src.tets_with = [&](Index a, Index b, Index c, std::vector<int>& out) {
    // A tet with a sheet's triangle is never absorbed: the cavity would
    // reach across the sheet (the tet behind a sheet is on its other side).
    if (is_sheet(a, b, c)) return;
    for_tets_at(a, [&](int t) {
      const auto& v = tets_[t];
      if (std::find(v.begin(), v.end(), b) == v.end() || std::find(v.begin(), v.end(), c) == v.end()) return;
      for (const auto& f : kTetFace)
        if (is_sheet(v[f[0]], v[f[1]], v[f[2]])) return;
      out.push_back(t);
    });
  };
  src.tet = [&](int t) { return tets_[t]; };
  src.other_front_face = [&](Index a, Index b, Index c) {
    const int g = front_.find(a, b, c);
    return g >= 0 && !in_comp(g);
  };
  src.others_in_box = [&](const double* lo, const double* hi, std::vector<std::array<Index, 3>>& out) {
    std::vector<int> near;
    tree_.query(lo, hi, near);
    for (int g : near)
      if (!in_comp(g)) out.push_back(front_.face(g).v);
  };
  // Extra apexes: over the stuck face's centroid at the heights of a good tet.
  std::vector<Vec3> extra;
  {
    const auto& v = front_.face(face).v;
    const Vec3 &a = work_.point(v[0]), &b = work_.point(v[1]), &c = work_.point(v[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (nl > 0)
      for (double t : {0.4, 0.6, 0.8}) {
        Vec3 x;
        for (int k = 0; k < 3; ++k) x[k] = (a[k] + b[k] + c[k]) / 3 + t * h * n[k] / nl;
        extra.push_back(x);
      }
  }
  const TieredFill tf = grow_star_fill(work_, faces, extra, src, tiers, max_grow);
  ++stats_.fill_calls;
  stats_.fill_apexes += tf.stats.apexes;
  stats_.fill_cone_tets += tf.stats.cone_tets;
  stats_.fill_growths += tf.stats.growths;
  stats_.fill_grown_tets += tf.stats.grown_tets;
  const GrownFill& g = tf.fill;
  if (!g.ok) {
    ++stats_.failed_fills;
    return 0;
  }
  *tier = tf.tier;
  for (int t : g.removed) {
    kill_tet(t);
    const auto& v = tets_[t];
    for (const auto& f : kTetFace)
      if (!untoggle(v[f[0]], v[f[1]], v[f[2]])) return -1;
  }
  stats_.removed_tets += static_cast<long long>(g.removed.size());
  stats_.tets -= static_cast<long long>(g.removed.size());
  const Index apex = g.new_point ? work_.add_point(g.x) : g.apex;
  return add_star(apex, g.faces);
}

// The tets from apex to every face not through it (a star that closes a
// component, cavity_fill.h); 1 done, -1 inconsistent front update.
int DomainMesher::add_star(Index apex, const std::vector<std::array<Index, 3>>& faces) {
  for (const auto& f : faces) {
    if (f[0] == apex || f[1] == apex || f[2] == apex) continue;
    const std::array<Index, 4> t = {f[0], f[1], f[2], apex};
    add_tet(t);
    for (const auto& tf : kTetFace)
      if (!toggle(t[tf[0]], t[tf[2]], t[tf[1]])) return -1;
  }
  ++stats_.cavity_fills;
  return 1;
}

int DomainMesher::fill_component(int face, size_t max_faces, double min_quality) {
  const std::vector<int> comp = component(face, max_faces);
  if (comp.empty()) return 0;
  const std::set<int> in(comp.begin(), comp.end());
  std::vector<int> near;
  std::vector<std::array<Index, 3>> faces, others;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int g : comp) {
    faces.push_back(front_.face(g).v);
    for (Index v : front_.face(g).v)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], work_.point(v)[k]);
        hi[k] = std::max(hi[k], work_.point(v)[k]);
      }
  }
  near.clear();
  tree_.query(lo, hi, near);
  for (int g : near)
    if (!in.count(g)) others.push_back(front_.face(g).v);
  const CavityFill fill = star_fill(work_, faces, others, min_quality);
  if (!fill.ok) return 0;
  const Index apex = fill.new_point ? work_.add_point(fill.x) : fill.apex;
  return add_star(apex, faces);
}

bool DomainMesher::across_gap(int f, double d) const {
  const auto& v = front_.face(f).v;
  const Vec3 &a = work_.point(v[0]), &b = work_.point(v[1]), &c = work_.point(v[2]);
  double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                 (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                 (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
  const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(nl > 0)) return false;
  for (double& x : n) x /= nl;
  const Vec3 o = centroid(f);
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(o[k], o[k] + d * n[k]);
    hi[k] = std::max(o[k], o[k] + d * n[k]);
  }
  std::vector<int> near;
  tree_.query(lo, hi, near);
  // A heuristic gate only (floating point): the ray o + t n, 0 < t <= d,
  // through another front triangle (Moller-Trumbore).
  for (int g : near) {
    if (g == f) continue;
    const auto& w = front_.face(g).v;
    const Vec3 &p = work_.point(w[0]), &q = work_.point(w[1]), &r = work_.point(w[2]);
    const double e1[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double e2[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const double pv[3] = {n[1] * e2[2] - n[2] * e2[1], n[2] * e2[0] - n[0] * e2[2], n[0] * e2[1] - n[1] * e2[0]};
    const double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
    if (std::abs(det) < 1e-300) continue;
    const double tv[3] = {o[0] - p[0], o[1] - p[1], o[2] - p[2]};
    const double u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
    if (u < 0 || u > 1) continue;
    const double qv[3] = {tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2], tv[0] * e1[1] - tv[1] * e1[0]};
    const double vv = (n[0] * qv[0] + n[1] * qv[1] + n[2] * qv[2]) / det;
    if (vv < 0 || u + vv > 1) continue;
    const double t = (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
    if (t > 0 && t <= d) {
      // Both sides on the domain's boundary (points there before the
      // front): a wall or gap of the geometry, not a pocket of the front.
      int old = 0;
      for (int i = 0; i < 3; ++i) old += (v[i] < first_new_) + (w[i] < first_new_);
      if (old == 6) return true;
    }
  }
  return false;
}

int DomainMesher::flat_step(int f, double h, int cls, double lowest, long long steps, std::string& error,
                            const Vec3& where) {
  if (!(opt_.flat_floor > 0)) return 0;
  for (double floor = opt_.flat_floor; floor >= lowest * 0.999; floor *= 0.1) {
    Candidate cand;
    if (!step_.run_flat(f, h, cls, floor, cand, stats_.step)) continue;
    if (!apply(cand)) {
      error = inconsistent("update", where);
      return -1;
    }
    ++stats_.flat_tets;
    if (trace_on())
      std::fprintf(stderr, "flat tet step %lld at %s floor %g q %g front %d\n", steps, fmt(where).c_str(), floor,
                   cand.min_quality, front_.size());
    if (front_.face(f).alive) front_.requeue(f, cls);
    return 1;
  }
  return 0;
}

double DomainMesher::step_size(int f) const {
  const FrontFace& ff = front_.face(f);
  if (step_size_.size() <= static_cast<size_t>(f)) step_size_.resize(static_cast<size_t>(f) + 1);
  StepSize& known = step_size_[static_cast<size_t>(f)];
  if (known.v == ff.v) return known.h;
  const Index surface = opt_.surface_points >= 0 ? opt_.surface_points : first_new_;
  const bool interior = ff.v[0] >= surface && ff.v[1] >= surface && ff.v[2] >= surface;
  known.v = ff.v;
  known.h = (interior ? opt_.interior_size : 1.0) * h_(centroid(f));
  return known.h;
}

bool DomainMesher::near_flat(const std::array<long long, 3>& key) const {
  if (flat_at_.empty()) return false;
  for (long long i = -1; i <= 1; ++i)
    for (long long j = -1; j <= 1; ++j)
      for (long long k = -1; k <= 1; ++k)
        if (flat_at_.count({key[0] + i, key[1] + j, key[2] + k})) return true;
  return false;
}

bool DomainMesher::run(std::string& error, Vec3& where) {
  const long long faces0 = front_.size();
  std::vector<std::array<Index, 3>> alive;
  for (int f = 0; f < front_.num_slots(); ++f)
    if (front_.face(f).alive) alive.push_back(front_.face(f).v);
  const double expected = expected_tets(work_, alive, h_);
  const long long max_steps = opt_.max_steps > 0 ? opt_.max_steps : default_max_steps(expected, faces0);
  const long long max_repairs =
      opt_.max_repairs >= 0 ? opt_.max_repairs
                            : 20 + std::max<long long>(faces0 / 4, static_cast<long long>(expected / 4));
  long long repairs = 0;
  // Faces on which everything failed (rules, fills, repairs at their limit,
  // flat tets) wait here while the rest of the front moves: a neighbour's
  // tet may free them. Once the queue is empty they go back into the widest
  // class if a tet was made since they last did; else the front is stuck.
  struct Parked {
    int f;
    std::array<Index, 3> v;
  };
  std::vector<Parked> parked;
  // VolumeOptions::repairs_near_flat: once the front is stuck, repairs next
  // to flat tets are no longer held back (near_flat_released).
  bool near_flat_released = false;
  // Repair levels granted next to flat tets; a granted level past
  // max_repair_level makes no repair but counts, as it did when measured.
  int near_flat_granted = 0;
  long long made_at_unpark = -1;
  std::string stuck_error;
  Vec3 stuck_where{0, 0, 0};

  for (long long steps = 0;; ++steps) {
    stats_.max_front = std::max(stats_.max_front, front_.size());
    int f = front_.pop();
    if (f < 0 && !parked.empty()) {
      const bool moved = made_ != made_at_unpark;
      made_at_unpark = made_;
      for (const Parked& p : parked)
        if (front_.face(p.f).alive && front_.face(p.f).v == p.v && moved) front_.requeue(p.f, opt_.max_class);
      parked.clear();
      if (!moved && !near_flat_released) {
        // Stuck with repairs held back near flat tets: allow them and give
        // every face one more round before giving up.
        near_flat_released = true;
        for (int g = 0; g < front_.num_slots(); ++g)
          if (front_.face(g).alive) front_.requeue(g, opt_.max_class);
      } else if (!moved) {
        dump_front();
        error = stuck_error;
        where = stuck_where;
        return false;
      }
      f = front_.pop();
    }
    if (f < 0) break;
    if (opt_.cancel && (steps & 255) == 0 && opt_.cancel->load(std::memory_order_relaxed)) {
      where = centroid(f);
      error = "cancelled";
      return false;
    }
    if (steps >= max_steps) {
      dump_front();
      where = centroid(f);
      error = "domain " + std::to_string(domain_) + ": step limit reached with " +
              std::to_string(front_.size()) + " front faces left, one at " + fmt(where);
      return false;
    }
    if (opt_.max_tets > 0 && opt_.tets_made && opt_.tets_made->load(std::memory_order_relaxed) > opt_.max_tets) {
      where = centroid(f);
      error = "domain " + std::to_string(domain_) + ": more than " + std::to_string(opt_.max_tets) + " tets" +
              opt_.limit_why + "; the front is at " + fmt(where);
      return false;
    }
    const int cls = front_.face(f).cls;
    const double hf = step_size(f);
    if (cell_ && !cube_in_cell(f, hf)) {
      ++stats_.set_aside;  // stays alive, out of the queue: a later phase takes it
      continue;
    }
    ++stats_.steps;
    const int ci = std::min(cls, kCountedClasses) - 1;
    ++stats_.steps_in_class[ci];
    Candidate cand;
    if (step_.run(f, hf, cls, cand, stats_.step)) {
      if (cell_ && !cancels_in_cell(cand)) {
        ++stats_.set_aside;
        continue;
      }
      if (!apply(cand)) {
        where = centroid(f);
        error = inconsistent("update", where);
        return false;
      }
      ++stats_.applied;
      ++stats_.applied_in_class[ci];
      stats_.highest_class = std::max(stats_.highest_class, cls);
      if (front_.face(f).alive) front_.requeue(f, cls);  // a rule kept its base
      continue;
    }
    const int up = cls >= opt_.late_from ? opt_.late_step : opt_.class_step;
    if (cell_ && cls >= opt_.max_class) {
      // Past the widest class the fills and repairs reach out of the cell:
      // the next phase retries it, with its neighbours advanced.
      ++stats_.set_aside;
      continue;
    }
    if (cls < opt_.max_class) {
      ++stats_.class_raises;
      front_.requeue(f, std::min(opt_.max_class, cls + up));
      continue;
    }
    // Past the widest class: close a small cavity by a star of good tets;
    // else local repair, deeper each time at one place; at the end a star
    // of any positive tets.
    where = centroid(f);
    const double hw = h_(where);
    const std::array<long long, 3> key = {std::llround(std::floor(where[0] / hw)),
                                          std::llround(std::floor(where[1] / hw)),
                                          std::llround(std::floor(where[2] / hw))};
    // At a place where a flat tet was needed already, or next to one (the
    // cells around it: a thin wall goes on there) at a face across a wall
    // or gap thinner than flat_gap * min(h, its rms edge) (across_gap):
    // every good tet leaves the thin wall, and the grown star's tiers fail
    // there too (random_csg's thin walls: 1 fill in ~1000 such calls, which
    // were most of those runs' time), so the flat tet comes first. Where no
    // flat tet was needed near (all 13 examples) the fills come first; a
    // domain-wide rule made seed 42's worst dihedral 5.9° instead of 9.6°.
    const bool near = near_flat(key);
    if (flat_at_.count(key) || (near && across_gap(f, opt_.flat_gap * std::min(hw, rms_edge(f))))) {
      const int flat = flat_step(f, hw, cls, opt_.flat_floor * 1e-4, steps, error, where);
      if (flat < 0) return false;
      if (flat > 0) {
        flat_at_.insert(key);
        continue;
      }
    }
    int fill = 0;
    const bool gap_first = !near;
    // Good tets first; then worse ones, and a component and budget 4 times
    // larger, before tets are removed by rings (repair below).
    // Each group of tiers shares its component and budget, so one call
    // tries its floors in turn (cavity_fill.h, TieredFill).
    const struct { std::vector<double> q; size_t faces, grow; } tiers[] = {
        {{0.25, 0.1, 0.02}, opt_.max_cavity_faces, opt_.max_grow_tets},
        {{0.01, 1e-3}, 4 * opt_.max_cavity_faces, 4 * opt_.max_grow_tets}};
    double tier_q = 0;
    // The component once, to the largest group's size (the same faces in
    // the same order as each group's own search up to its size).
    size_t most = 0;
    for (const auto& t : tiers) most = std::max(most, t.faces);
    const std::vector<int> comp = component(f, most);
    for (const auto& t : tiers) {
      int k = 0;
      fill = grow_fill(f, h_(where), t.faces, t.q, t.grow, &k, &comp);
      tier_q = t.q[static_cast<size_t>(k)];
      if (fill != 0) break;
    }
    if (fill < 0) {
      error = inconsistent("in cavity fill", where);
      return false;
    }
    if (fill > 0) {
      if (trace_on())
        std::fprintf(stderr, "fill step %lld at %s front %d tier %g removed so far %lld\n", steps,
                     fmt(where).c_str(), front_.size(), tier_q, stats_.removed_tets);
      if (tier_q < tiers[0].q.back() && poor_fill_spent(error)) return false;
      continue;
    }
    const auto& v = front_.face(f).v;
    if (gap_first && across_gap(f, opt_.flat_gap * std::min(hw, rms_edge(f)))) {
      // Before tets are removed: where a face is stuck because every good
      // tet leaves a thin wall or gap, a flat one across it is the answer
      // (elsewhere a flat tet only makes the next pocket worse: repair).
      const int flat = flat_step(f, hw, cls, opt_.flat_floor * 1e-4, steps, error, where);
      if (flat < 0) return false;
      if (flat > 0) {
        flat_at_.insert(key);
        continue;
      }
    }
    const bool hold = !near_flat_released && near && near_flat_granted >= opt_.repairs_near_flat;
    const int level = hold ? opt_.max_repair_level + 1 : ++repairs_at_[key];
    if (near && !hold) ++near_flat_granted;
    if (level > opt_.max_repair_level || repairs >= max_repairs) {
      const int last = fill_component(f, 4 * opt_.max_cavity_faces, 1e-6);
      if (last < 0) {
        error = inconsistent("in cavity fill", where);
        return false;
      }
      if (last > 0) {
        if (poor_fill_spent(error)) return false;
        continue;
      }
      const int flat = flat_step(f, hw, cls, opt_.flat_floor * 1e-4, steps, error, where);
      if (flat < 0) return false;
      if (flat > 0) continue;
      // The last resort before the face is parked: a grown star of any
      // positive tets (the last star's floor; the tiers above stop at 1e-3).
      // Every tet on a sliver surface triangle is a sliver: random seed
      // 57's half-shell rim, three rim points spanning the cut plane's strip,
      // ended in a pocket of zero volume between it and the faces of two
      // tets in that plane (its two triangulations of one quad): the tiers
      // failed down to 1e-3 (the tets' far vertices, on the outer sphere
      // as the rim points, give 6e-4), this grown star closes it. Only
      // here, so that a front which closed before closes as it did.
      {
        int k = 0;
        const int grown = grow_fill(f, hw, 4 * opt_.max_cavity_faces, {1e-6}, 4 * opt_.max_grow_tets, &k);
        if (grown < 0) {
          error = inconsistent("in cavity fill", where);
          return false;
        }
        if (grown > 0) {
          if (trace_on())
            std::fprintf(stderr, "last fill step %lld at %s front %d removed so far %lld\n", steps,
                         fmt(where).c_str(), front_.size(), stats_.removed_tets);
          if (poor_fill_spent(error)) return false;
          continue;
        }
      }
      std::ostringstream s;
      s << "domain " << domain_ << ": the front is stuck at the face with corners "
        << fmt(work_.point(v[0])) << ", " << fmt(work_.point(v[1])) << ", "
        << fmt(work_.point(v[2])) << " (no rule applies in class " << cls << " after "
        << repairs << " local repairs; " << front_.size() << " front faces left)";
      if (parked.empty()) {
        stuck_error = s.str();
        stuck_where = where;
      }
      ++stats_.parked;
      parked.push_back({f, v});
      continue;
    }
    if (repair_budget_ > 0 && repairs + 1 >= repair_budget_) {
      budget_spent_ = true;
      error = "the lattice core's shell needs " + std::to_string(repair_budget_) + " local repairs";
      return false;
    }
    ++repairs;
    ++stats_.repairs;
    if (trace_on())
      std::fprintf(stderr, "repair %lld step %lld at %s level %d front %d tets %lld\n", repairs, steps,
                   fmt(where).c_str(), level, front_.size(), stats_.tets);
    front_.requeue(f, 1);
    if (!repair(f, level, h_(where))) {
      error = inconsistent("in repair", where);
      return false;
    }
    // The enlarged hole may now be a star (its removed tets shared vertices).
    if (front_.face(f).alive && fill_component(f, opt_.max_cavity_faces, opt_.cavity_quality) < 0) {
      error = inconsistent("in cavity fill", where);
      return false;
    }
  }
  return true;
}


bool DomainMesher::cube_in_cell(int f, double h) const {
  double lo[3], hi[3];
  step_.reach_cube(f, h, lo, hi);
  for (int k = 0; k < 3; ++k)
    if (!(lo[k] > cell_->lo[k] && hi[k] < cell_->hi[k])) return false;
  return true;
}

bool DomainMesher::cancels_in_cell(const Candidate& c) const {
  for (int e = 0; e < c.ntets; ++e)
    for (const auto& tf : kTetFace) {
      const long a = c.tets[e][tf[0]], b = c.tets[e][tf[1]], d = c.tets[e][tf[2]];
      if (a < 0 || b < 0 || d < 0) continue;  // a new point: no front face through it
      // apply() toggles the outward face (a, d, b): it cancels (a, b, d).
      if (front_.find(static_cast<Index>(a), static_cast<Index>(b), static_cast<Index>(d)) < 0) continue;
      if (!inside_cell(static_cast<Index>(a)) || !inside_cell(static_cast<Index>(b)) ||
          !inside_cell(static_cast<Index>(d)))
        return false;
    }
  return true;
}


// Counters of one domain added to those of the domains before it.
double expected_tets(const Mesh& m, const std::vector<std::array<Index, 3>>& faces, const SizeField3& h) {
  double vol = 0, hmin = 1e300;
  for (const auto& v : faces) {
    const Vec3 &a = m.point(v[0]), &b = m.point(v[1]), &c = m.point(v[2]);
    // Normals point into the domain: the enclosed volume is -sum a.(b x c)/6.
    vol -= (a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
            a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    Vec3 g{0, 0, 0};
    for (Index p : v)
      for (int k = 0; k < 3; ++k) g[k] += m.point(p)[k] / 3;
    hmin = std::min(hmin, h(g));
  }
  return hmin > 0 && hmin < 1e300 ? std::abs(vol) / (0.1178 * hmin * hmin * hmin) : 0;
}

long long default_max_steps(double expected, long long faces) {
  return static_cast<long long>(std::min(4e9, 30 * expected)) + 50 * faces + 10000;
}

void accumulate(VolumeStats& to, const VolumeStats& d) {
  to.set_aside += d.set_aside;
  to.serial_steps += d.serial_steps;
  if (to.cell_steps.size() < d.cell_steps.size()) to.cell_steps.resize(d.cell_steps.size(), 0);
  for (size_t i = 0; i < d.cell_steps.size(); ++i) to.cell_steps[i] += d.cell_steps[i];
  to.steps += d.steps;
  to.applied += d.applied;
  to.class_raises += d.class_raises;
  to.repairs += d.repairs;
  to.removed_tets += d.removed_tets;
  to.cavity_fills += d.cavity_fills;
  to.fill_calls += d.fill_calls;
  to.fill_apexes += d.fill_apexes;
  to.fill_cone_tets += d.fill_cone_tets;
  to.fill_growths += d.fill_growths;
  to.fill_grown_tets += d.fill_grown_tets;
  to.failed_fills += d.failed_fills;
  to.flat_tets += d.flat_tets;
  to.core_tets += d.core_tets;
  to.core_cubes += d.core_cubes;
  to.cores_dropped += d.cores_dropped;
  to.parked += d.parked;
  for (int c = 0; c < kCountedClasses; ++c) {
    to.steps_in_class[c] += d.steps_in_class[c];
    to.applied_in_class[c] += d.applied_in_class[c];
  }
  to.tets += d.tets;
  to.points += d.points;
  to.highest_class = std::max(to.highest_class, d.highest_class);
  to.max_front = std::max(to.max_front, d.max_front);
  StepStats& s = to.step;
  const StepStats& e = d.step;
  s.tree_visits += e.tree_visits;
  s.gathered += e.gathered;
  s.matches += e.matches;
  s.zone_rejects += e.zone_rejects;
  s.real_rejects += e.real_rejects;
  s.quality_rejects += e.quality_rejects;
  s.max_env_points = std::max(s.max_env_points, e.max_env_points);
  s.fallbacks += e.fallbacks;
  s.cached_rejects += e.cached_rejects;
  s.blocked_retries += e.blocked_retries;
  s.blocked_skips += e.blocked_skips;
}


}  // namespace mg::front3d
