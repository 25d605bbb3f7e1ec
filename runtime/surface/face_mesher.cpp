#include "surface/face_mesher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <unordered_map>

#include "front2d/front.h"
#include "front2d/rule_step.h"
#include "geom/intersect.h"
#include "geom/predicates.h"
#include "rules/environment.h"
#include "rules/triangles_rules.h"
#include "surface/box_tree3.h"

namespace mg::surface {
namespace {

using front2d::Candidate;
using rules::Rule;

// Distance from x to segment ab (reference plane).
double dist_to_segment(const double* x, const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x[0] - a[0] - t * dx, x[1] - a[1] - t * dy);
}

// Is x in or on the triangle p[0..2], or within tol of its sides? Points of
// the surface that are collinear in space (a face's boundary edge along a
// straight line) are mapped to the reference plane with rounding: the exact
// test alone may see such a point a hair outside a triangle whose side runs
// along the line over it, and accept a triangle that covers boundary points
// (a slit in the front the face never recovers from: random_union seed 1).
bool in_or_near_triangle(const double* x, const double* const* p, double tol) {
  if (geom::point_in_triangle_2d(x, p[0], p[1], p[2]) != geom::Location::Outside) return true;
  for (int k = 0; k < 3; ++k)
    if (dist_to_segment(x, p[k], p[(k + 1) % 3]) <= tol) return true;
  return false;
}

// The front of one face: directed segments a->b with the unmeshed face on
// their left seen against the normal, the plane mesher's front
// (front2d/front.h) over points in space. Base choice as in the plane:
// lowest class, oldest first.
using Front3 = front2d::SegmentFront<3, std::vector<Vec3>>;

class FaceMesher;

class SurfaceValidator final : public front2d::Validator {
 public:
  explicit SurfaceValidator(FaceMesher& m) : m_(m) {}
  bool accept(const Rule& rule, const Candidate& c) override;

 private:
  FaceMesher& m_;
};

class FaceMesher {
 public:
  FaceMesher(const csg::Surface& s, const FaceInfo& f, int fi, const SizeAt& h, std::vector<Vec3>& pts,
             std::vector<char>& kind, const FaceMeshOptions& opt, FaceMeshResult& res)
      : s_(s), f_(f), fi_(fi), h_(h), pts_(pts), kind_(kind), opt_(opt), res_(res),
        set_(opt.rules ? *opt.rules : rules::gen_triangles::rule_set), validator_(*this) {}

  void run();
  long long made() const { return made_; }

  // --- for the validator
  const rules::Environment& env() const { return env_; }
  const std::vector<int>& env_global() const { return env_global_; }
  const Vec3& normal(int p) {
    ensure_normals();
    return nrm_[p];
  }
  Vec3 unit_normal(const Vec3& x) const { return s_.gradient(x).normalized(); }
  // Reference <-> real (tangent plane of the current base).
  void to_ref(const Vec3& x, double* r) const {
    const Vec3 d = x - o_;
    r[0] = d.dot(e1_) / h_base_;
    r[1] = d.dot(e2_) / h_base_;
  }
  Vec3 from_ref(const double* r) const { return o_ + h_base_ * (r[0] * e1_ + r[1] * e2_); }
  // Maps a rule's new point to the surface; false if it leaves the chart.
  bool place(const double* r, Vec3& y) const {
    const Vec3 x = from_ref(r);
    y = x;
    if (!project_to_surface(s_, y, tol_)) return false;
    if ((y - x).norm() > 0.7 * h_base_) return false;
    return unit_normal(y).dot(n_) > opt_.min_normal_dot;
  }
  const Vec3& base_normal() const { return n_; }
  // Is x inside the box the environment was gathered from? Only there is
  // the environment complete: a rule may match the far point of a segment
  // that reaches out of the box, and its triangle could then cover front
  // the validator never saw (a safeguard; no case of ours needed it).
  bool in_gathered_box(const Vec3& x) const { return (x - box_mid_).cwiseAbs().maxCoeff() <= box_r_; }
  // Does the flat triangle (A, B, C) cover an environment point (other
  // than its corners, env indices ids) or one of the new points xs, seen
  // along its own normal? The base's tangent plane is only a chart: a long
  // side nearly along a boundary curve may pass a hair outside the curve's
  // points there and far over them in space (random_csg seed 7 at
  // --torus-factor 2: a side 0.58 long, 3.2 h, along a torus face's edge
  // 0.025 from another; its points 0.00004 outside it in the chart, 0.045
  // inside in the triangle's plane; the face closed over itself).
  bool covers_in_own_plane(const Vec3& A, const Vec3& B, const Vec3& C, const int* ids, const Vec3* xs,
                           int nxs) const;
  // Rounding bound of the reference coordinates (units of h): points closer
  // than this to a triangle count as on it.
  double ref_tol() const { return 1e-10 * (1 + o_.cwiseAbs().maxCoeff() / h_base_); }
  double base_h() const { return h_base_; }
  const std::vector<Vec3>& pts() const { return pts_; }

 private:
  void ensure_normals() {
    while (nrm_.size() < pts_.size()) nrm_.push_back(unit_normal(pts_[nrm_.size()]));
  }
  bool fail(const std::string& what, int seg);
  void gather(int base);
  void apply(const Rule& rule, const Candidate& c, int cls);
  bool repair(int base, int max_level);
  bool close_small_loop(int base);
  bool bridge(int base);
  bool flip_sliver_hole(int base);
  bool sliver_hole_at(int base);
  std::vector<int> sliver_at_base() const;
  bool flip_sliver_hole(int base, std::vector<int> loop);
  std::vector<int> small_loop(int base);
  void build_tri_tree();
  bool triangle_ok(int a, int b, int c);
  void index_triangle(int t);
  int add_point(const Vec3& x) {
    pts_.push_back(x);
    kind_.push_back(kFacePoint);
    return static_cast<int>(pts_.size()) - 1;
  }
  void add_triangle(int a, int b, int c) {
    res_.triangles.push_back({a, b, c});
    tri_alive_.push_back(1);
    if (tri_tree_built_) index_triangle(static_cast<int>(tri_alive_.size()) - 1);
    ++made_;
    if (opt_.progress && made_ % 1000 == 0) opt_.progress(opt_.progress_offset + made_);
  }
  bool seed(const Vec3& p);
  bool apex_fan(const FaceInfo::ApexStart& a);

  const csg::Surface& s_;
  const FaceInfo& f_;
  int fi_;
  const SizeAt& h_;
  std::vector<Vec3>& pts_;
  std::vector<char>& kind_;
  const FaceMeshOptions& opt_;
  FaceMeshResult& res_;
  const rules::RuleSet& set_;
  SurfaceValidator validator_;
  Front3 front_;
  double tol_ = 0;
  // The current base's frame.
  Vec3 o_, e1_, e2_, n_;
  double h_base_ = 1;
  Vec3 box_mid_ = Vec3::Zero();  // the gathered box: centre, half side
  double box_r_ = 0;
  bool env_ok_ = true;     // the environment's reference coordinates are finite
  std::vector<Vec3> nrm_;  // unit normal per point (this face's surface)
  rules::Environment env_{2};
  std::vector<int> env_global_;
  std::vector<int> local_of_, local_stamp_;
  int stamp_ = 0;
  std::vector<int> gathered_;
  std::vector<char> tri_alive_;
  BoxTree3 tri_tree_;
  bool tri_tree_built_ = false;
  std::vector<int> repair_level_;
  long long made_ = 0;
};

bool SurfaceValidator::accept(const Rule& rule, const Candidate& c) {
  const rules::Environment& env = m_.env();
  const std::vector<int>& glob = m_.env_global();
  double q[rules::kMaxNewPoints * 2];
  Vec3 y[rules::kMaxNewPoints];
  for (int i = 0; i < rule.nnew; ++i) {
    if (!m_.place(&c.new_points[2 * i], y[i])) return false;
    m_.to_ref(y[i], &q[2 * i]);
  }
  auto pt = [&](int v) -> const double* {
    return v < rule.npoints ? env.x(c.match.env_point[v]) : &q[2 * (v - rule.npoints)];
  };
  auto env_index = [&](int v) { return v < rule.npoints ? c.match.env_point[v] : -1; };
  auto pos3 = [&](int v) -> const Vec3& {
    return v < rule.npoints ? m_.pts()[glob[c.match.env_point[v]]] : y[v - rule.npoints];
  };
  const double h = m_.base_h();
  for (int e = 0; e < rule.nelems; ++e) {
    const std::uint8_t* ev = rule.elems + 3 * e;
    // 3D: not degenerate, not flipped against the surface at any corner.
    for (int k = 0; k < 3; ++k)
      if (!m_.in_gathered_box(pos3(ev[k]))) return false;
    const Vec3 nt = (pos3(ev[1]) - pos3(ev[0])).cross(pos3(ev[2]) - pos3(ev[0]));
    const double an = nt.norm();
    if (!(an > 1e-6 * h * h)) return false;
    for (int k = 0; k < 3; ++k) {
      const int v = ev[k];
      const Vec3 nv = v < rule.npoints ? m_.normal(glob[c.match.env_point[v]]) : m_.unit_normal(y[v - rule.npoints]);
      if (!(nt.dot(nv) > 0.2 * an)) return false;
    }
    // In the reference plane, exactly, on the projected positions.
    const double* p[3] = {pt(ev[0]), pt(ev[1]), pt(ev[2])};
    const int id[3] = {env_index(ev[0]), env_index(ev[1]), env_index(ev[2])};
    if (pred::orient2d(p[0], p[1], p[2]) <= 0) return false;
    {
      Vec3 others[rules::kMaxNewPoints];
      int nothers = 0;
      for (int i = 0; i < rule.nnew; ++i) {
        const int v = rule.npoints + i;
        if (v != ev[0] && v != ev[1] && v != ev[2]) others[nothers++] = y[i];
      }
      if (m_.covers_in_own_plane(pos3(ev[0]), pos3(ev[1]), pos3(ev[2]), id, others, nothers)) return false;
    }
    double lo[2], hi[2];
    for (int j = 0; j < 2; ++j) {
      lo[j] = std::min({p[0][j], p[1][j], p[2][j]});
      hi[j] = std::max({p[0][j], p[1][j], p[2][j]});
    }
    const double tol = m_.ref_tol();
    auto outside = [&](const double* x) {
      return x[0] < lo[0] - tol || x[0] > hi[0] + tol || x[1] < lo[1] - tol || x[1] > hi[1] + tol;
    };
    for (int qq = 0; qq < env.npoints(); ++qq) {
      if (qq == id[0] || qq == id[1] || qq == id[2]) continue;
      const double* x = env.x(qq);
      if (outside(x)) continue;
      if (in_or_near_triangle(x, p, tol)) return false;
    }
    for (int i = 0; i < rule.nnew; ++i) {
      const int v = rule.npoints + i;
      if (v == ev[0] || v == ev[1] || v == ev[2]) continue;
      if (in_or_near_triangle(&q[2 * i], p, tol)) return false;
    }
    for (int f = 0; f < env.nfaces(); ++f) {
      const int* fp = env.face(f);
      const double* s0 = env.x(fp[0]);
      const double* s1 = env.x(fp[1]);
      if (std::max(s0[0], s1[0]) < lo[0] || std::min(s0[0], s1[0]) > hi[0] ||
          std::max(s0[1], s1[1]) < lo[1] || std::min(s0[1], s1[1]) > hi[1])
        continue;
      for (int k = 0; k < 3; ++k) {
        const int u = id[k], w = id[(k + 1) % 3];
        if (fp[0] == u && fp[1] == w) continue;
        if (fp[0] == w && fp[1] == u) return false;
        const int shared = (fp[0] == u || fp[0] == w) + (fp[1] == u || fp[1] == w);
        const geom::SegSeg ss = geom::segment_segment_2d(p[k], p[(k + 1) % 3], s0, s1);
        if (shared == 1 ? ss != geom::SegSeg::Touch : ss != geom::SegSeg::Disjoint) return false;
      }
    }
  }
  return true;
}

bool FaceMesher::covers_in_own_plane(const Vec3& A, const Vec3& B, const Vec3& C, const int* ids, const Vec3* xs,
                                     int nxs) const {
  const Vec3 nt = (B - A).cross(C - A);
  const double an = nt.norm();
  if (!(an > 0)) return false;
  const Vec3 n = nt / an;
  const double lmax = std::max({(B - A).norm(), (C - B).norm(), (A - C).norm()});
  // Inside by a margin: a point on a side (collinear in space) is the
  // reference plane's test's to judge, with its rounding bound.
  const double margin = 1e-9 * lmax;
  const Vec3 P[3] = {A, B, C};
  Vec3 side_n[3];
  for (int k = 0; k < 3; ++k) side_n[k] = n.cross(P[(k + 1) % 3] - P[k]).normalized();  // points inwards
  auto inside = [&](const Vec3& x) {
    if (std::abs((x - A).dot(n)) > lmax) return false;  // another part of the surface
    for (int k = 0; k < 3; ++k)
      if (!((x - P[k]).dot(side_n[k]) > margin)) return false;
    return true;
  };
  for (int q = 0; q < env_.npoints(); ++q) {
    if (q == ids[0] || q == ids[1] || q == ids[2]) continue;
    if (inside(pts_[env_global_[q]])) return true;
  }
  for (int i = 0; i < nxs; ++i)
    if (inside(xs[i])) return true;
  return false;
}

bool FaceMesher::fail(const std::string& what, int seg) {
  const front2d::FrontSegment& fs = front_.segment(seg);
  const Vec3 &a = pts_[fs.a], &b = pts_[fs.b];
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "face %d (surface %d, domains %d|%d): %s at front segment (%.12g, %.12g, %.12g) -> "
                "(%.12g, %.12g, %.12g), class %d",
                fi_, f_.surface, f_.domain_in, f_.domain_out, what.c_str(), a.x(), a.y(), a.z(), b.x(),
                b.y(), b.z(), fs.cls);
  res_.error = buf;
  res_.at_front = true;
  res_.where = (a + b) / 2;
  res_.ok = false;
  return false;
}

void FaceMesher::gather(int base) {
  const front2d::FrontSegment& bs = front_.segment(base);
  const Vec3 a = pts_[bs.a], b = pts_[bs.b];
  const Vec3 mid = 0.5 * (a + b);
  n_ = unit_normal(mid);
  h_base_ = h_(mid);
  const double len = (b - a).norm();
  o_ = a;
  e1_ = (b - a) / len;
  Vec3 e3 = n_ - n_.dot(e1_) * e1_;
  e3.normalize();
  e2_ = e3.cross(e1_);
  const double r = opt_.reach * h_base_ + 0.5 * len;
  const double q[6] = {mid.x() - r, mid.y() - r, mid.z() - r, mid.x() + r, mid.y() + r, mid.z() + r};
  box_mid_ = mid;
  box_r_ = r;
  gathered_.clear();
  res_.stats.tree_visits += front_.gather(q, gathered_);
  res_.stats.gathered += static_cast<long long>(gathered_.size());
  std::sort(gathered_.begin(), gathered_.end());  // deterministic environment order
  ensure_normals();
  if (++stamp_ == 0) std::fill(local_stamp_.begin(), local_stamp_.end(), 0), stamp_ = 1;
  if (local_of_.size() < pts_.size()) {
    local_of_.resize(pts_.size());
    local_stamp_.resize(pts_.size(), 0);
  }
  env_.clear(2);
  env_global_.clear();
  env_ok_ = std::isfinite(h_base_) && h_base_ > 0;
  auto local = [&](int g) {
    if (local_stamp_[g] == stamp_) return local_of_[g];
    double x[2];
    to_ref(pts_[g], x);
    // A frame at a point where the surface's normal is undefined or along
    // the base (a tangency, a singular point) maps to NaN: no rule may be
    // tried on such an environment (its signs would be meaningless).
    if (!std::isfinite(x[0]) || !std::isfinite(x[1])) {
      env_ok_ = false;
      x[0] = x[1] = 0;
    }
    const int l = env_.add_point(x);
    env_global_.push_back(g);
    local_of_[g] = l;
    local_stamp_[g] = stamp_;
    return l;
  };
  const int base_pts[2] = {local(bs.a), local(bs.b)};
  env_.add_face(base_pts);
  for (int s : gathered_) {
    if (s == base) continue;
    const front2d::FrontSegment& fs = front_.segment(s);
    // The base's twin (an edge inside the face, keep_twin_segments) is the
    // other side's: it lies on the base and bounds nothing on this side.
    if (fs.a == bs.b && fs.b == bs.a) continue;
    // Other parts of the surface (normals turned away) stay out of the chart.
    if (nrm_[fs.a].dot(n_) <= opt_.min_normal_dot || nrm_[fs.b].dot(n_) <= opt_.min_normal_dot) {
      ++res_.stats.filtered;
      continue;
    }
    const int f[2] = {local(fs.a), local(fs.b)};
    env_.add_face(f);
  }
  env_.finalize();
}

void FaceMesher::apply(const Rule& rule, const Candidate& c, int cls) {
  int global[rules::kMaxPoints + rules::kMaxNewPoints];
  for (int v = 0; v < rule.npoints; ++v) global[v] = env_global_[c.match.env_point[v]];
  int level = 0;
  if (!repair_level_.empty())
    for (int v = 0; v < rule.npoints; ++v)
      if (global[v] < static_cast<int>(repair_level_.size())) level = std::max(level, repair_level_[global[v]]);
  for (int i = 0; i < rule.nnew; ++i) {
    Vec3 y;
    const bool ok = place(&c.new_points[2 * i], y);
    assert(ok);
    (void)ok;
    global[rule.npoints + i] = add_point(y);
    if (level > 0) {
      repair_level_.resize(pts_.size(), 0);
      repair_level_.back() = level;
    }
  }
  for (int e = 0; e < rule.nelems; ++e)
    add_triangle(global[rule.elems[3 * e]], global[rule.elems[3 * e + 1]], global[rule.elems[3 * e + 2]]);
  (void)cls;
  for (int i = 0; i < rule.nfront; ++i) {
    if (!rule.front_deleted[i]) continue;
    const int s = front_.find(global[rule.front[2 * i]], global[rule.front[2 * i + 1]]);
    assert(s >= 0);
    front_.remove(s);
  }
  for (int i = 0; i < rule.nnewfront; ++i)
    front_.add_or_cancel(global[rule.newfront[2 * i]], global[rule.newfront[2 * i + 1]]);
}

void FaceMesher::index_triangle(int t) {
  double box[6];
  for (int k = 0; k < 3; ++k) {
    box[k] = INFINITY;
    box[3 + k] = -INFINITY;
  }
  for (int v : res_.triangles[t])
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], pts_[v][k]);
      box[3 + k] = std::max(box[3 + k], pts_[v][k]);
    }
  tri_tree_.insert(t, box);
}

void FaceMesher::build_tri_tree() {
  if (tri_tree_built_) return;
  tri_tree_built_ = true;
  const double lo[3] = {opt_.box_lo.x(), opt_.box_lo.y(), opt_.box_lo.z()};
  const double hi[3] = {opt_.box_hi.x(), opt_.box_hi.y(), opt_.box_hi.z()};
  tri_tree_.reset(lo, hi);
  for (int t = 0; t < static_cast<int>(tri_alive_.size()); ++t)
    if (tri_alive_[t]) index_triangle(t);
}

// Local repair as in the plane (front2d/mesher2d.cpp): remove the triangles
// near the stuck segment, put their outline back on the front, start over.
bool FaceMesher::repair(int base, int max_level) {
  const front2d::FrontSegment bs = front_.segment(base);
  if (repair_level_.size() < pts_.size()) repair_level_.resize(pts_.size(), 0);
  const int level = std::max(repair_level_[bs.a], repair_level_[bs.b]);
  const long long budget = 20 + made_ / 20;
  if (level >= max_level || res_.stats.repairs >= budget) return false;
  ++res_.stats.repairs;
  build_tri_tree();
  const Vec3 a = pts_[bs.a], b = pts_[bs.b];
  const Vec3 mid = 0.5 * (a + b);
  const double h = h_(mid);
  const double r = h * (1.0 + 0.75 * (level + 1)) + 0.5 * (b - a).norm();
  const double q[6] = {mid.x() - r, mid.y() - r, mid.z() - r, mid.x() + r, mid.y() + r, mid.z() + r};
  std::vector<int> near_tris;
  tri_tree_.query(q, near_tris);
  std::sort(near_tris.begin(), near_tris.end());
  for (int t : near_tris) {
    bool near = false;
    for (int v : res_.triangles[t]) near = near || (pts_[v] - mid).norm() <= r;
    if (!near) continue;
    tri_alive_[t] = 0;
    tri_tree_.remove(t);
    for (int k = 0; k < 3; ++k) {
      const int v = res_.triangles[t][k];
      front_.add_or_cancel(v, res_.triangles[t][(k + 1) % 3]);
      repair_level_[v] = std::max(repair_level_[v], level + 1);
    }
  }
  repair_level_[bs.a] = std::max(repair_level_[bs.a], level + 1);
  repair_level_[bs.b] = std::max(repair_level_[bs.b], level + 1);
  const int s = front_.find(bs.a, bs.b);
  if (s >= 0) front_.set_class(s, 1);
  return true;
}

// Last resort for a small hole no rule closes (a thin or reflex quad left
// where fronts meet): if the base lies on a closed front loop of at most 8
// segments with no other front point inside, triangulate the loop by ear
// clipping in the reference plane (exact orientation and point-in-triangle
// tests; of the valid ears the one with the best shape first), each
// triangle also checked in 3D against the surface normals.
// The front loop through base (env indices, gather() just ran for base), at
// most 8 points; empty if it is longer or does not close.
std::vector<int> FaceMesher::small_loop(int base) {
  const front2d::FrontSegment bs = front_.segment(base);
  std::vector<int> loop = {local_of_[bs.a]};
  int cur = local_of_[bs.b];
  const int start = loop[0];
  int prev = start;
  while (cur != start) {
    if (loop.size() >= 8) return {};
    loop.push_back(cur);
    // At a pinch point (several segments leave cur) the loop bounding the
    // region on the left goes on along the segment that turns most to the
    // right: largest counterclockwise angle from the way back to prev.
    int next = -1;
    double best = -1;
    const double* pc = env_.x(cur);
    const double back = std::atan2(env_.x(prev)[1] - pc[1], env_.x(prev)[0] - pc[0]);
    for (const int* f = env_.incident_begin(cur); f != env_.incident_end(cur); ++f) {
      if (env_.face(*f)[0] != cur) continue;
      const int w = env_.face(*f)[1];
      double a = std::atan2(env_.x(w)[1] - pc[1], env_.x(w)[0] - pc[0]) - back;
      while (a <= 0) a += 2 * M_PI;
      while (a > 2 * M_PI) a -= 2 * M_PI;
      if (a > best) best = a, next = w;
    }
    if (next < 0) return {};
    prev = cur;
    cur = next;
  }
  return loop;
}

bool FaceMesher::close_small_loop(int base) {
  const std::vector<int> loop = small_loop(base);
  if (loop.size() < 3) return false;
  std::vector<char> in_loop(env_.npoints(), 0);
  for (int v : loop) in_loop[v] = 1;
  // Is (a, b, c) a valid triangle: positive, no other environment point in
  // or on it, not flipped against the surface in 3D. Its shape in *q.
  auto ear_ok = [&](int a, int b, int c, double* q) {
    const double *pa = env_.x(a), *pb = env_.x(b), *pc = env_.x(c);
    if (pred::orient2d(pa, pb, pc) <= 0) return false;
    const double* p[3] = {pa, pb, pc};
    for (int k = 0; k < env_.npoints(); ++k)
      if (k != a && k != b && k != c && in_or_near_triangle(env_.x(k), p, ref_tol())) return false;
    const Vec3 &A = pts_[env_global_[a]], &B = pts_[env_global_[b]], &C = pts_[env_global_[c]];
    const int id[3] = {a, b, c};
    if (covers_in_own_plane(A, B, C, id, nullptr, 0)) return false;
    const Vec3 nt = (B - A).cross(C - A);
    const double an = nt.norm();
    for (int v : {a, b, c})
      if (!(an > 0) || !(nt.dot(nrm_[env_global_[v]]) > 0.2 * an)) return false;
    *q = front2d::triangle_shape(pa, pb, pc);
    return true;
  };
  std::vector<std::array<int, 3>> ears;
  std::vector<int> poly = loop;
  while (poly.size() > 3) {
    const int n = static_cast<int>(poly.size());
    int best = -1;
    double best_q = -1, q = 0;
    for (int i = 0; i < n; ++i)
      if (ear_ok(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n], &q) && q > best_q) best_q = q, best = i;
    if (best < 0) return false;
    ears.push_back({poly[(best + n - 1) % n], poly[best], poly[(best + 1) % n]});
    poly.erase(poly.begin() + best);
  }
  double q = 0;
  if (!ear_ok(poly[0], poly[1], poly[2], &q)) return false;
  ears.push_back({poly[0], poly[1], poly[2]});
  if (ears.size() != loop.size() - 2) return false;
  for (size_t i = 0; i < loop.size(); ++i) {
    const int s = front_.find(env_global_[loop[i]], env_global_[loop[(i + 1) % loop.size()]]);
    assert(s >= 0);
    front_.remove(s);
  }
  for (const auto& t : ears) add_triangle(env_global_[t[0]], env_global_[t[1]], env_global_[t[2]]);
  return true;
}

// Is the triangle (a, b, c) of environment points valid to add: positive in
// the reference plane, no other environment point in, on or within the
// rounding tolerance of it, no environment segment crossing or overlapping
// its sides (a segment may share one endpoint with a side, or be that side
// in the triangle's direction), not flipped against the surface in 3D.
bool FaceMesher::triangle_ok(int a, int b, int c) {
  const double* p[3] = {env_.x(a), env_.x(b), env_.x(c)};
  const int id[3] = {a, b, c};
  if (pred::orient2d(p[0], p[1], p[2]) <= 0) return false;
  const double tol = ref_tol();
  for (int k = 0; k < env_.npoints(); ++k)
    if (k != a && k != b && k != c && in_or_near_triangle(env_.x(k), p, tol)) return false;
  for (int f = 0; f < env_.nfaces(); ++f) {
    const int* fp = env_.face(f);
    for (int k = 0; k < 3; ++k) {
      const int u = id[k], w = id[(k + 1) % 3];
      if (fp[0] == u && fp[1] == w) continue;
      if (fp[0] == w && fp[1] == u) return false;
      const int shared = (fp[0] == u || fp[0] == w) + (fp[1] == u || fp[1] == w);
      const geom::SegSeg ss = geom::segment_segment_2d(p[k], p[(k + 1) % 3], env_.x(fp[0]), env_.x(fp[1]));
      if (shared == 1 ? ss != geom::SegSeg::Touch : ss != geom::SegSeg::Disjoint) return false;
    }
  }
  const Vec3 &A = pts_[env_global_[a]], &B = pts_[env_global_[b]], &C = pts_[env_global_[c]];
  if (covers_in_own_plane(A, B, C, id, nullptr, 0)) return false;
  const Vec3 nt = (B - A).cross(C - A);
  const double an = nt.norm();
  if (!(an > 1e-10 * h_base_ * h_base_)) return false;
  for (int v : {a, b, c})
    if (!(nt.dot(nrm_[env_global_[v]]) > 0.2 * an)) return false;
  return true;
}

// Last resort after local repair gave up: close the stuck base a->b with a
// triangle to an existing front point c, of the valid ones (triangle_ok,
// inside the gathered box) the one that sees the base under the largest
// angle (the Delaunay choice). This is what a face strip much thinner than h
// needs (two boundary edges 0.01 apart, random_union seed 1: the rules'
// reference points lie about h away, no rule matches a point at 0.1 h across
// the strip): the strip is closed by a zigzag of flat triangles, the only
// triangles it has room for unless h drops to its width.
bool FaceMesher::bridge(int base) {
  if (!env_ok_) return false;
  const front2d::FrontSegment bs = front_.segment(base);
  const int a = local_of_[bs.a], b = local_of_[bs.b];
  const Vec3 mid = 0.5 * (pts_[bs.a] + pts_[bs.b]);
  const double r = opt_.reach * h_base_ + 0.5 * (pts_[bs.b] - pts_[bs.a]).norm();
  int best = -1;
  double best_angle = 0;
  for (int c = 0; c < env_.npoints(); ++c) {
    if (c == a || c == b) continue;
    if (((pts_[env_global_[c]] - mid).cwiseAbs().maxCoeff()) > r) continue;  // the triangle stays in the box
    const double *pa = env_.x(a), *pb = env_.x(b), *pc = env_.x(c);
    if (pred::orient2d(pa, pb, pc) <= 0) continue;
    const double ux = pa[0] - pc[0], uy = pa[1] - pc[1], vx = pb[0] - pc[0], vy = pb[1] - pc[1];
    const double angle = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    if (angle <= best_angle) continue;
    if (!triangle_ok(a, b, c)) continue;
    best = c;
    best_angle = angle;
  }
  if (best < 0) return false;
  const int ga = bs.a, gb = bs.b, gc = env_global_[best];
  front_.remove(base);
  add_triangle(ga, gb, gc);
  front_.add_or_cancel(ga, gc);
  front_.add_or_cancel(gc, gb);
  return true;
}

// Last resort for a small hole whose points lie almost on a curve (fronts
// meeting along a circle of latitude of a sphere leave such slivers): its
// own triangles would stand across the surface (their plane is the
// circle's) and fail the normal test. The triangle behind the hole's
// longest side is taken out and the polygon of the two fanned from its
// third point (a swap, section 7), if every new triangle faces along the
// surface.
bool FaceMesher::flip_sliver_hole(int base) { return flip_sliver_hole(base, small_loop(base)); }

// As above, for the loop `loop` (env indices) through the base.
bool FaceMesher::flip_sliver_hole(int, std::vector<int> loop) {
  if (loop.size() < 3) return false;
  for (int& v : loop) v = env_global_[v];
  const size_t n = loop.size();
  size_t li = 0;
  double longest = -1;
  for (size_t i = 0; i < n; ++i) {
    const double l = (pts_[loop[(i + 1) % n]] - pts_[loop[i]]).norm();
    if (l > longest) longest = l, li = i;
  }
  const int u = loop[li], w = loop[(li + 1) % n];
  build_tri_tree();
  const Vec3 mid = 0.5 * (pts_[u] + pts_[w]);
  const double r = 0.5 * longest + 1e-9;
  const double q[6] = {mid.x() - r, mid.y() - r, mid.z() - r, mid.x() + r, mid.y() + r, mid.z() + r};
  std::vector<int> near_tris;
  tri_tree_.query(q, near_tris);
  std::sort(near_tris.begin(), near_tris.end());
  int nb = -1, x = -1;
  for (int t : near_tris) {
    if (!tri_alive_[t]) continue;
    const auto& T = res_.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (T[k] == w && T[(k + 1) % 3] == u) nb = t, x = T[(k + 2) % 3];
    if (nb >= 0) break;
  }
  if (nb < 0 || std::find(loop.begin(), loop.end(), x) != loop.end()) return false;
  ensure_normals();
  auto faces_along = [&](int p0, int p1, int p2) {
    const Vec3 nt = (pts_[p1] - pts_[p0]).cross(pts_[p2] - pts_[p0]);
    const double an = nt.norm();
    if (!(an > 1e-10 * h_base_ * h_base_)) return false;
    for (int k : {p0, p1, p2})
      if (!(nt.dot(nrm_[k]) > 0.2 * an)) return false;
    return true;
  };
  // The polygon u, x, w, then the loop from w back to u, fanned from x.
  std::vector<std::array<int, 3>> fan;
  for (size_t i = 1; i < n; ++i) {
    const int p0 = loop[(li + i) % n], p1 = loop[(li + i + 1) % n];
    if (!faces_along(x, p0, p1)) return false;
    fan.push_back({x, p0, p1});
  }
  for (size_t i = 0; i < n; ++i) front_.remove(front_.find(loop[i], loop[(i + 1) % n]));
  tri_alive_[nb] = 0;
  tri_tree_.remove(nb);
  for (const auto& t : fan) add_triangle(t[0], t[1], t[2]);
  return true;
}

// Is the base a side of a front loop of three segments whose triangle
// stands across the surface (its points almost on a curve: the triangle on
// the base fails the normal test)? Such a hole has no inside a chart can
// be sure of: the third point is a hair to the left of the base in one
// tangent plane and to its right in another, so a rule that puts a new
// point there would fold over the triangles behind the hole (random_csg
// seed 56 at --torus-factor 2). gather() has run for base.
bool FaceMesher::sliver_hole_at(int base) {
  const front2d::FrontSegment& bs = front_.segment(base);
  const int lb = local_of_[bs.b];
  for (const int* f = env_.incident_begin(lb); f != env_.incident_end(lb); ++f) {
    if (env_.face(*f)[0] != lb) continue;
    const int p = env_global_[env_.face(*f)[1]];
    if (p == bs.a || front_.find(p, bs.a) < 0) continue;
    // Across the surface, not reversed: a loop around a meshed triangle (a
    // seed's) faces against the normal and is no hole.
    const Vec3 nt = (pts_[bs.b] - pts_[bs.a]).cross(pts_[p] - pts_[bs.a]);
    const double an = nt.norm();
    if (!(an > 0)) return true;  // on a line: all sliver
    double lo = INFINITY;
    for (int v : {bs.a, bs.b, p}) lo = std::min(lo, nt.dot(nrm_[v]) / an);
    if (lo <= 0.2 && lo > -0.5) return true;
  }
  return false;
}

// A piece without edges starts from one triangle of side h at p in the
// tangent plane (projected onto the surface); its reversed sides are the front.
bool FaceMesher::seed(const Vec3& p) {
  const Vec3 n = unit_normal(p);
  const Vec3 ax = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = n.cross(ax).normalized();
  const Vec3 t2 = n.cross(t1);
  const double h = h_(p);
  Vec3 b = p + h * t1, c = p + h * (0.5 * t1 + 0.5 * std::sqrt(3.0) * t2);
  if (!project_to_surface(s_, b, tol_) || !project_to_surface(s_, c, tol_)) return false;
  const int ia = add_point(p), ib = add_point(b), ic = add_point(c);
  add_triangle(ia, ib, ic);
  front_.add_or_cancel(ib, ia);
  front_.add_or_cancel(ic, ib);
  front_.add_or_cancel(ia, ic);
  return true;
}

// A cone's apex (a singular point: no normal, no Newton step there, no
// rule can be applied with it in the environment) is not left to the
// front: the face starts there with a fan of k triangles that share the
// apex, along generators to a ring at distance r0 (the tangent cone at the
// apex is the cone itself). r0 is the first radius whose ring is at least
// kRing h long (h of the size field on the ring, which stays bounded at the
// apex, size3d::SizeOptions::apex_radius), at most half the distance to
// the face's boundary and its other apexes; k = ring length / h, at least
// 3. The reversed ring sides are the front, which meets the one from the
// face's edges (or another apex's fan).
bool FaceMesher::apex_fan(const FaceInfo::ApexStart& a) {
  constexpr double kRing = 8;
  const double sa = std::sin(a.apex.half_angle);
  double rmax = INFINITY;
  for (const auto& seg : f_.boundary) rmax = std::min(rmax, (pts_[seg[0]] - a.apex.p).norm());
  // And to the face's other apexes (a lens's two tips), whose fans must
  // not meet this one.
  for (const FaceInfo::ApexStart& o : f_.apexes)
    if (o.point != a.point) rmax = std::min(rmax, (o.apex.p - a.apex.p).norm());
  rmax *= 0.5;
  const double h0 = h_(a.apex.p);
  if (!(h0 > 0) || !(rmax > 0)) return false;
  double r0 = std::min(h0, rmax);
  auto ring_h = [&](double r) { return h_(csg::apex_generator_point(a.apex, a.side, r, 0)); };
  for (int it = 0; it < 2000 && r0 < rmax && 2 * M_PI * r0 * sa < kRing * ring_h(r0); ++it) r0 *= 1.02;
  r0 = std::min(r0, rmax);
  const int k = std::max(3, static_cast<int>(std::lround(2 * M_PI * r0 * sa / ring_h(r0))));
  std::vector<int> ring;
  for (int j = 0; j < k; ++j) {
    Vec3 x = csg::apex_generator_point(a.apex, a.side, r0, 2 * M_PI * j / k);
    if (!project_to_surface(s_, x, tol_)) return false;
    ring.push_back(add_point(x));
  }
  // Orientation: the triangles' normal along grad f at the ring.
  const Vec3& A = pts_[a.point];
  const Vec3 nt = (pts_[ring[0]] - A).cross(pts_[ring[1]] - A);
  if (nt.dot(unit_normal(pts_[ring[0]])) < 0) std::reverse(ring.begin(), ring.end());
  for (int j = 0; j < k; ++j) {
    const int b = ring[j], c = ring[(j + 1) % k];
    add_triangle(a.point, b, c);
    front_.add_or_cancel(c, b);
  }
  return true;
}

// Is the base one side of a hole of no width: does the front go from its
// end b back to its start a through points on the base's segment (within
// 3 % of its length of its line, at most 8 segments)? Then the hole's
// points lie on the boundary of every rule's free zone (to rounding), so
// the zone looks clear, and a rule's triangle would cover the meshed side
// behind the hole (fronts meeting along a circle of latitude: a half
// spherical shell 0.1 thick cut off-centre at h 0.27 ran on over itself
// to the triangle limit). The loop in env indices (gathered for the base),
// from a; empty if there is none.
std::vector<int> FaceMesher::sliver_at_base() const {
  const double *p0 = env_.x(0), *p1 = env_.x(1);
  const double ux = p0[0] - p1[0], uy = p0[1] - p1[1];
  const double l2 = ux * ux + uy * uy;
  if (!(l2 > 0)) return {};
  std::vector<int> loop = {0, 1};
  int cur = 1;
  while (loop.size() <= 8) {
    int next = -1;
    double best_t = 2;
    for (const int* f = env_.incident_begin(cur); f != env_.incident_end(cur); ++f) {
      if (env_.face(*f)[0] != cur) continue;
      const int w = env_.face(*f)[1];
      const double* pw = env_.x(w);
      const double vx = pw[0] - p1[0], vy = pw[1] - p1[1];
      const double t = (ux * vx + uy * vy) / l2;               // 0 at b, 1 at a
      const double d = std::abs(ux * vy - uy * vx) / l2;       // distance / length
      const double tc = cur == 1 ? 0 : ((env_.x(cur)[0] - p1[0]) * ux + (env_.x(cur)[1] - p1[1]) * uy) / l2;
      if (d < 0.03 && t > tc && t <= 1 + 1e-9 && t < best_t) best_t = t, next = w;
    }
    if (next < 0) return {};
    if (next == 0) return loop;
    if (std::find(loop.begin(), loop.end(), next) != loop.end()) return {};
    loop.push_back(next);
    cur = next;
  }
  return {};
}

void FaceMesher::run() {
  res_ = FaceMeshResult{};
  tol_ = opt_.tol > 0 ? opt_.tol : 1e-15 * (opt_.box_hi - opt_.box_lo).norm();
  front_.reset(&pts_, opt_.box_lo.data(), opt_.box_hi.data());
  // The front sweeps the whole face: its emptied tree nodes would outnumber
  // the live segments by far and every query would walk them.
  front_.set_rebuild_factor(4);
  for (const auto& s : f_.boundary) {
    const int added = s[0] == s[1]                      ? -2
                      : opt_.keep_twin_segments ? front_.add_keeping_twin(s[0], s[1])
                                                : front_.add_or_cancel(s[0], s[1]);
    if (added == -2) {
      res_.error = "face " + std::to_string(fi_) + " (surface " + std::to_string(f_.surface) +
                   "): degenerate or repeated boundary segment";
      return;
    }
  }
  for (const Vec3& p : f_.seeds)
    if (!seed(p)) {
      res_.error = "face " + std::to_string(fi_) + " (surface " + std::to_string(f_.surface) +
                   "): the seed triangle does not project onto the surface";
      return;
    }
  for (const FaceInfo::ApexStart& a : f_.apexes)
    if (!apex_fan(a)) {
      res_.error = "face " + std::to_string(fi_) + " (surface " + std::to_string(f_.surface) +
                   "): the triangles around the cone's apex do not project onto the surface";
      return;
    }
  front2d::StepOptions so;
  so.interpret = opt_.interpret;
  so.quality_weight = opt_.quality_weight;
  front2d::StepStats ss;
  const long long nseg = static_cast<long long>(f_.boundary.size());
  bool failed = false;
  while (!front_.empty()) {
    const int base = front_.pop_base();
    if (res_.stats.steps++ > 60 * (made_ + nseg) + 100000) {
      fail("step limit reached", base);
      failed = true;
      break;
    }
    if (opt_.max_triangles > 0 && opt_.progress_offset + made_ > opt_.max_triangles) {
      fail("more than " + std::to_string(opt_.max_triangles) + " surface triangles" + opt_.limit_why +
               "; the front is", base);
      failed = true;
      break;
    }
    const int cls = front_.segment(base).cls;
    gather(base);
    if (std::vector<int> hole; env_ok_ && !(hole = sliver_at_base()).empty() && flip_sliver_hole(base, hole)) {
      ++res_.stats.last_resort;
      continue;
    }
    const double* xb = env_.x(1);
    so.reach = opt_.reach + 0.5 * std::hypot(xb[0], xb[1]);
    so.min_shape = std::max(0.0, opt_.shape_floor - opt_.shape_floor_step * (cls - 1));
    Candidate best;
    // A sliver hole is swapped away at once; no rule may touch it.
    const bool sliver = env_ok_ && sliver_hole_at(base);
    if (sliver && flip_sliver_hole(base)) {
      ++res_.stats.last_resort;
      continue;
    }
    if (!sliver && env_ok_ && front2d::best_rule(set_, env_, cls, so, validator_, best, ss)) {
      apply(set_.rules[best.rule], best, cls);
      ++res_.stats.applied;
      res_.stats.highest_class = std::max(res_.stats.highest_class, cls);
      continue;
    }
    if (cls < opt_.max_class) {
      front_.set_class(base, cls + 1);
      ++res_.stats.class_raises;
      continue;
    }
    // Stuck in the highest class: first accept triangles below the shape
    // floor (a thin quad or triangle left between meeting fronts is closed at
    // once; the improvement fixes its shape), then repair locally.
    if (so.min_shape > 0 && !sliver) {
      so.min_shape = 0;
      if (env_ok_ && front2d::best_rule(set_, env_, cls, so, validator_, best, ss)) {
        apply(set_.rules[best.rule], best, cls);
        ++res_.stats.applied;
        ++res_.stats.last_resort;
        continue;
      }
    }
    if (close_small_loop(base)) {
      ++res_.stats.last_resort;
      continue;
    }
    // Before a repair: a sliver hole along a circle of latitude comes back
    // after the repair, a little further on (a half spherical shell 0.1
    // thick cut through its centre at h 0.27: 71 repairs and a runaway to
    // the triangle limit; flipped first, none).
    if (!sliver && flip_sliver_hole(base)) {
      ++res_.stats.last_resort;
      continue;
    }
    if (repair(base, 12)) continue;
    if (!sliver && bridge(base)) {
      ++res_.stats.last_resort;
      continue;
    }
    if (std::getenv("MG_SURF_DEBUG")) {
      std::fprintf(stderr, "env of the stuck base (h %g):\n", h_base_);
      for (int q = 0; q < env_.npoints(); ++q) {
        const Vec3& X = pts_[env_global_[q]];
        std::fprintf(stderr, "  p%d g%d %g %g  (%.9g, %.9g, %.9g) kind %d\n", q, env_global_[q], env_.x(q)[0], env_.x(q)[1], X.x(), X.y(),
                     X.z(), int(kind_[env_global_[q]]));
      }
      for (int f = 0; f < env_.nfaces(); ++f) std::fprintf(stderr, "  f %d %d\n", env_.face(f)[0], env_.face(f)[1]);
    }
    fail("no rule applies in the highest class and local repair gave up", base);
    failed = true;
    break;
  }
  res_.stats.matches = ss.matches;
  res_.stats.zone_rejects = ss.zone_rejects;
  res_.stats.real_rejects = ss.real_rejects;
  // Keep the triangles still alive.
  std::vector<std::array<int, 3>> tris;
  for (size_t t = 0; t < res_.triangles.size(); ++t)
    if (tri_alive_[t]) tris.push_back(res_.triangles[t]);
  res_.triangles = std::move(tris);
  res_.ok = !failed && front_.empty();
  if (std::getenv("MG_SURF_DEBUG"))
    std::fprintf(stderr, "face %d surface %d: %zu triangles, %lld applied, %lld raises, %lld repairs, class %d\n", fi_,
                 f_.surface, res_.triangles.size(), res_.stats.applied, res_.stats.class_raises, res_.stats.repairs,
                 res_.stats.highest_class);
}

}  // namespace

FaceMeshResult mesh_face(const csg::Surface& surf, const FaceInfo& face, int face_index, const SizeAt& h,
                         std::vector<Vec3>& points, std::vector<char>& kind, const FaceMeshOptions& opt) {
  const size_t n0 = points.size();
  FaceMeshResult res;
  auto attempt = [&](const FaceInfo& f) {
    FaceMesher m(surf, f, face_index, h, points, kind, opt, res);
    m.run();
    res.made = m.made();
  };
  attempt(face);
  // A face of several apexes and no edge (a lens: one spline with a tip at
  // both ends): the fans' first layers around their small rings all need a
  // higher class, and the first fan's front, through it first, sweeps the
  // whole face at the lowest class while the other rings wait in the
  // higher one's queue, then closes onto them. Where that closure fails
  // (measured: the lens of examples/csg/language/revolution_lens.geo with
  // its curve reversed, about x, at h 0.1), the sweep from the next apex.
  FaceInfo turned = face;
  for (size_t k = 1; !res.ok && face.boundary.empty() && k < face.apexes.size(); ++k) {
    std::rotate(turned.apexes.begin(), turned.apexes.begin() + 1, turned.apexes.end());
    points.resize(n0);
    kind.resize(n0);
    res = FaceMeshResult{};
    attempt(turned);
  }
  return res;
}

}  // namespace mg::surface
