#include "front2d/mesher2d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <bit>
#include <cstdint>
#include <optional>

#include "front2d/box_tree.h"
#include "front2d/front.h"
#include "front2d/segment_grid.h"
#include "front2d/local_frame.h"
#include "front2d/rule_step.h"
#include "geom/intersect.h"
#include "geom/predicates.h"
#include "rules/environment.h"
#include "rules/triangles_rules.h"

namespace mg::front2d {
namespace {

using rules::Rule;

struct BBox {
  double lo[2], hi[2];
  bool misses(const double* p, const double* q) const {
    return std::max(p[0], q[0]) < lo[0] || std::min(p[0], q[0]) > hi[0] ||
           std::max(p[1], q[1]) < lo[1] || std::min(p[1], q[1]) > hi[1];
  }
  bool outside(const double* p) const {
    return p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1];
  }
};

class PlaneMesher;

// Checks a candidate's triangles in real coordinates, exactly: positively
// oriented, no front point inside or on them (other than their vertices),
// no edge crossing or touching a front segment except at shared vertices,
// and no triangle on the meshed side of a front segment it shares.
class RealValidator final : public Validator {
 public:
  explicit RealValidator(PlaneMesher& m) : m_(m) {}
  bool accept(const Rule& rule, const Candidate& c) override;

 private:
  PlaneMesher& m_;
};

class PlaneMesher {
 public:
  PlaneMesher(const Input& in, const SizeFunction& h, const Options& opt, Result& res)
      : in_(in), h_(h), opt_(opt), res_(res), set_(opt.rules ? *opt.rules : rules::gen_triangles::rule_set),
        validator_(*this) {
    if (opt.map) {
      map_ = opt.map;
    } else if (opt.curvilinear) {
      curvilinear_.emplace(cached_h_, opt.curvilinear_threshold);
      map_ = &*curvilinear_;
    }
  }

  void run();

  // --- state the validator reads
  std::vector<double>& xy() { return res_.xy; }
  const rules::Environment& env() const { return env_; }
  const std::vector<int>& env_global() const { return env_global_; }
  const BaseMap& map() const { return *map_; }
  const BBox& domain_box() const { return box_; }
  const BBox& gather_box() const { return gbox_; }
 private:
  bool fail(const std::string& what, int seg);
  long long expected_triangles() const;
  void gather(int base);
  void apply(const Rule& rule, const Candidate& c, int cls);
  bool repair(int base, int max_level);
  bool clip_small_loop(int base);
  void index_triangle(int t);
  void finish();
  // front_.add_or_cancel, and a new segment into grid_.
  void add_segment(int a, int b) {
    const int s = front_.add_or_cancel(a, b);
    if (s >= 0) grid_.insert(s, a, b, &res_.xy[2 * a], &res_.xy[2 * b]);
  }

  const Input& in_;
  const SizeFunction& h_;
  // h_ remembered at the last points asked (h is a pure function): a base
  // that is retried in a higher class asks again at the same three points
  // (its midpoint and the curvilinear map's two samples), about a third of
  // the steps; the BEM field's direct evaluation near the boundary costs
  // thousands of instructions a point.
  struct HMemo {
    std::uint64_t x = ~0ull, y = ~0ull;
    double h = 0;
  };
  std::vector<HMemo> memo_ = std::vector<HMemo>(4096);
  double memo_h(double x, double y) {
    const std::uint64_t bx = std::bit_cast<std::uint64_t>(x), by = std::bit_cast<std::uint64_t>(y);
    HMemo& m = memo_[((bx * 0x9E3779B97F4A7C15ull) ^ (by * 0xC2B2AE3D27D4EB4Full)) >> 52];
    if (m.x != bx || m.y != by) m = {bx, by, h_(x, y)};
    return m.h;
  }
  const SizeFunction cached_h_ = [this](double x, double y) { return memo_h(x, y); };
  const Options& opt_;
  Result& res_;
  const rules::RuleSet& set_;
  RealValidator validator_;
  Front front_;
  SegmentGrid grid_;  // the environment search (front_'s own tree is not queried)
  BBox box_{};
  SimilarityMap similarity_;
  std::optional<CurvilinearMap> curvilinear_;
  BaseMap* map_ = &similarity_;
  BBox gbox_{};          // the square the environment was gathered in
  double reach_ref_ = 0;  // its radius in reference units (StepOptions::reach)
  rules::Environment env_{2};
  std::vector<int> env_global_;   // env point -> global point
  std::vector<int> local_of_;     // global point -> env point (valid if stamp matches)
  std::vector<int> local_stamp_;
  int stamp_ = 0;
  std::vector<int> gathered_;
  std::vector<char> tri_alive_;
  // The triangles, for local repair; built at the first repair (most runs
  // never need it), kept up to date after that.
  BoxTree tri_tree_;
  bool tri_tree_built_ = false;
  std::vector<int> repair_level_;  // per point: repairs that touched it
  long long repair_budget_ = 0;
};

bool RealValidator::accept(const Rule& rule, const Candidate& c) {
  const rules::Environment& env = m_.env();
  const std::vector<int>& glob = m_.env_global();
  const std::vector<double>& xy = m_.xy();
  double nxy[rules::kMaxNewPoints * 2];
  for (int i = 0; i < rule.nnew; ++i) {
    m_.map().from_ref(&c.new_points[2 * i], &nxy[2 * i]);
    if (m_.domain_box().outside(&nxy[2 * i])) return false;
    // Inside the gathered square, so every triangle is (convex hull): no
    // front segment outside the environment can meet it, whatever the map.
    if (m_.gather_box().outside(&nxy[2 * i])) return false;
  }
  // Rule point v -> (real coordinates, env index or -1 for a new point).
  auto pt = [&](int v) -> const double* {
    return v < rule.npoints ? &xy[2 * glob[c.match.env_point[v]]] : &nxy[2 * (v - rule.npoints)];
  };
  auto env_index = [&](int v) { return v < rule.npoints ? c.match.env_point[v] : -1; };
  for (int e = 0; e < rule.nelems; ++e) {
    const std::uint8_t* ev = rule.elems + 3 * e;
    const double* p[3] = {pt(ev[0]), pt(ev[1]), pt(ev[2])};
    const int id[3] = {env_index(ev[0]), env_index(ev[1]), env_index(ev[2])};
    if (pred::orient2d(p[0], p[1], p[2]) <= 0) return false;
    BBox tb{{p[0][0], p[0][1]}, {p[0][0], p[0][1]}};
    for (int k = 1; k < 3; ++k)
      for (int j = 0; j < 2; ++j) {
        tb.lo[j] = std::min(tb.lo[j], p[k][j]);
        tb.hi[j] = std::max(tb.hi[j], p[k][j]);
      }
    // Front points (and the rule's other new points) off the triangle.
    for (int q = 0; q < env.npoints(); ++q) {
      if (q == id[0] || q == id[1] || q == id[2]) continue;
      const double* x = &xy[2 * glob[q]];
      if (tb.outside(x)) continue;
      if (geom::point_in_triangle_2d(x, p[0], p[1], p[2]) != geom::Location::Outside) return false;
    }
    for (int i = 0; i < rule.nnew; ++i) {
      const int v = rule.npoints + i;
      if (v == ev[0] || v == ev[1] || v == ev[2]) continue;
      if (geom::point_in_triangle_2d(&nxy[2 * i], p[0], p[1], p[2]) != geom::Location::Outside)
        return false;
    }
    // Edges against the front segments.
    for (int f = 0; f < env.nfaces(); ++f) {
      const int* fp = env.face(f);
      const double* s0 = &xy[2 * glob[fp[0]]];
      const double* s1 = &xy[2 * glob[fp[1]]];
      if (tb.misses(s0, s1)) continue;
      for (int k = 0; k < 3; ++k) {
        const int u = id[k], w = id[(k + 1) % 3];
        if (fp[0] == u && fp[1] == w) continue;  // the front line this triangle consumes
        if (fp[0] == w && fp[1] == u) return false;  // triangle on its meshed side
        // Closed boxes apart: the segments are Disjoint and share no end
        // (a shared end is in both boxes), which passes the test below.
        const double* e0 = p[k];
        const double* e1 = p[(k + 1) % 3];
        const BBox eb{{std::min(e0[0], e1[0]), std::min(e0[1], e1[1])}, {std::max(e0[0], e1[0]), std::max(e0[1], e1[1])}};
        if (eb.misses(s0, s1)) continue;
        const int shared = (fp[0] == u || fp[0] == w) + (fp[1] == u || fp[1] == w);
        const geom::SegSeg ss = geom::segment_segment_2d(e0, e1, s0, s1);
        if (shared == 1 ? ss != geom::SegSeg::Touch : ss != geom::SegSeg::Disjoint) return false;
      }
    }
  }
  return true;
}

long long PlaneMesher::expected_triangles() const {
  // Area over the area of an equilateral triangle of the smallest sampled h.
  double area = 0;
  const int ns = static_cast<int>(in_.segments.size() / 2);
  for (int s = 0; s < ns; ++s) {
    const double* a = &in_.xy[2 * in_.segments[2 * s]];
    const double* b = &in_.xy[2 * in_.segments[2 * s + 1]];
    area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
  }
  double hmin = INFINITY;
  for (size_t p = 0; p < in_.xy.size() / 2; ++p) hmin = std::min(hmin, h_(in_.xy[2 * p], in_.xy[2 * p + 1]));
  const int g = 32;
  for (int i = 0; i <= g; ++i)
    for (int j = 0; j <= g; ++j)
      hmin = std::min(hmin, h_(box_.lo[0] + (box_.hi[0] - box_.lo[0]) * i / g,
                               box_.lo[1] + (box_.hi[1] - box_.lo[1]) * j / g));
  if (!(hmin > 0)) return 0;
  return static_cast<long long>(std::abs(area) / (0.25 * std::sqrt(3.0) * hmin * hmin)) + 1;
}

bool PlaneMesher::fail(const std::string& what, int seg) {
  const FrontSegment& fs = front_.segment(seg);
  const double* a = &res_.xy[2 * fs.a];
  const double* b = &res_.xy[2 * fs.b];
  res_.where[0] = a[0];
  res_.where[1] = a[1];
  res_.where[2] = b[0];
  res_.where[3] = b[1];
  res_.stuck_class = fs.cls;
  char buf[256];
  std::snprintf(buf, sizeof buf, " at front segment (%.17g, %.17g) -> (%.17g, %.17g), class %d", a[0],
                a[1], b[0], b[1], fs.cls);
  res_.error = what + buf;
  res_.ok = false;
  return false;
}

// The environment (section 5.1, "get environment", "transform to reference
// position"): every front segment whose box meets the square of half-width
// reach*h around the base midpoint, found in the search tree.
void PlaneMesher::gather(int base) {
  const FrontSegment& bs = front_.segment(base);
  const double* a = &res_.xy[2 * bs.a];
  const double* b = &res_.xy[2 * bs.b];
  const double mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const double h = cached_h_(mid[0], mid[1]);
  map_->set(a, b, h);
  double rb[2];
  map_->to_ref(b, rb);
  reach_ref_ = opt_.reach + 0.5 * std::hypot(rb[0], rb[1]);
  // For the similarity: reach * h + half the base length. A curvilinear map
  // stretches the disc on the side where h grows (by e^(g reach)); the
  // square is capped at 1.5 times the similarity's: rules reaching beyond
  // it are refused by the validator (new points must lie in the square), so
  // the cap costs no validity, only such rules.
  const double r = std::min(map_->real_radius(reach_ref_), 1.5 * reach_ref_ * h);
  const double q[4] = {mid[0] - r, mid[1] - r, mid[0] + r, mid[1] + r};
  gbox_ = {{q[0], q[1]}, {q[2], q[3]}};
  gathered_.clear();
  res_.stats.tree_visits += grid_.query(
      q, gathered_,
      [this](int s, int a, int b) {
        const FrontSegment& fs = front_.segment(s);
        return fs.a == a && fs.b == b;
      },
      [this](int p) { return &res_.xy[2 * p]; });
  res_.stats.gathered += static_cast<long long>(gathered_.size());

  if (++stamp_ == 0) std::fill(local_stamp_.begin(), local_stamp_.end(), 0), stamp_ = 1;
  if (local_of_.size() < res_.xy.size() / 2) {
    local_of_.resize(res_.xy.size() / 2);
    local_stamp_.resize(res_.xy.size() / 2, 0);
  }
  env_.clear(2);
  env_global_.clear();
  auto local = [&](int g) {
    if (local_stamp_[g] == stamp_) return local_of_[g];
    double x[2];
    map_->to_ref(&res_.xy[2 * g], x);
    const int l = env_.add_point(x);
    env_global_.push_back(g);
    local_of_[g] = l;
    local_stamp_[g] = stamp_;
    return l;
  };
  const int base_pts[2] = {local(bs.a), local(bs.b)};
  env_.add_face(base_pts);  // face 0 = the base
  for (int s : gathered_) {
    if (s == base) continue;
    const FrontSegment& fs = front_.segment(s);
    int f[2] = {local(fs.a), local(fs.b)};
    double x[2];
    if (map_->branch_ref(&res_.xy[2 * fs.a], &res_.xy[2 * fs.b], x)) {
      // Across the map's branch cut: the far end gets a point of its own
      // on the near end's branch (same global point).
      f[1] = env_.add_point(x);
      env_global_.push_back(fs.b);
    }
    env_.add_face(f);
  }
  env_.finalize();
  res_.stats.max_env_points = std::max<long long>(res_.stats.max_env_points, env_.npoints());
}

void PlaneMesher::apply(const Rule& rule, const Candidate& c, int cls) {
  int global[rules::kMaxPoints + rules::kMaxNewPoints];
  for (int v = 0; v < rule.npoints; ++v) global[v] = env_global_[c.match.env_point[v]];
  // New points inherit the repair level of the points they grew from, so
  // repeated repairs of one hole count as repairs at one place.
  int level = 0;
  if (!repair_level_.empty())
    for (int v = 0; v < rule.npoints; ++v)
      if (global[v] < static_cast<int>(repair_level_.size()))
        level = std::max(level, repair_level_[global[v]]);
  for (int i = 0; i < rule.nnew; ++i) {
    double x[2];
    map_->from_ref(&c.new_points[2 * i], x);
    global[rule.npoints + i] = static_cast<int>(res_.xy.size() / 2);
    res_.xy.push_back(x[0]);
    res_.xy.push_back(x[1]);
    if (level > 0) {
      repair_level_.resize(res_.xy.size() / 2, 0);
      repair_level_.back() = level;
    }
  }
  for (int e = 0; e < rule.nelems; ++e) {
    for (int k = 0; k < 3; ++k) res_.triangles.push_back(global[rule.elems[3 * e + k]]);
    if (tri_tree_built_) index_triangle(static_cast<int>(tri_alive_.size()));
    tri_alive_.push_back(1);
    res_.triangle_rule.push_back(c.rule);
    res_.triangle_class.push_back(cls);
  }
  for (int i = 0; i < rule.nfront; ++i) {
    if (!rule.front_deleted[i]) continue;  // a catalyst stays
    const int s = front_.find(global[rule.front[2 * i]], global[rule.front[2 * i + 1]]);
    assert(s >= 0);
    front_.remove(s);
  }
  for (int i = 0; i < rule.nnewfront; ++i)
    add_segment(global[rule.newfront[2 * i]], global[rule.newfront[2 * i + 1]]);
}

// Local repair: remove the triangles near the stuck segment and put their
// outline back on the front (cancelling against the front where they touch
// it), then start the hole over in class 1. Repeated repairs at the same
// place (counted on the points they touched) remove a wider patch; it gives
// up at max_level there, or when the global budget is spent.
bool PlaneMesher::repair(int base, int max_level) {
  const FrontSegment bs = front_.segment(base);
  if (repair_level_.size() < res_.xy.size() / 2) repair_level_.resize(res_.xy.size() / 2, 0);
  const int level = std::max(repair_level_[bs.a], repair_level_[bs.b]);
  if (level >= max_level || res_.stats.repairs >= repair_budget_) return false;
  ++res_.stats.repairs;
  if (!tri_tree_built_) {
    tri_tree_built_ = true;
    for (int t = 0; t < static_cast<int>(tri_alive_.size()); ++t)
      if (tri_alive_[t]) index_triangle(t);
  }
  const double* a = &res_.xy[2 * bs.a];
  const double* b = &res_.xy[2 * bs.b];
  const double mid[2] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  const double h = h_(mid[0], mid[1]);
  const double r = h * (1.0 + 0.75 * (level + 1)) + 0.5 * std::hypot(b[0] - a[0], b[1] - a[1]);
  const double q[4] = {mid[0] - r, mid[1] - r, mid[0] + r, mid[1] + r};
  std::vector<int> near_tris;
  tri_tree_.query(q, near_tris);
  std::sort(near_tris.begin(), near_tris.end());  // deterministic order
  for (int t : near_tris) {
    bool near = false;
    for (int k = 0; k < 3 && !near; ++k) {
      const double* p = &res_.xy[2 * res_.triangles[3 * t + k]];
      near = std::hypot(p[0] - mid[0], p[1] - mid[1]) <= r;
    }
    if (!near) continue;
    tri_alive_[t] = 0;
    tri_tree_.remove(t);
    for (int k = 0; k < 3; ++k) {
      const int v = res_.triangles[3 * t + k];
      add_segment(v, res_.triangles[3 * t + (k + 1) % 3]);
      repair_level_[v] = std::max(repair_level_[v], level + 1);
    }
  }
  repair_level_[bs.a] = std::max(repair_level_[bs.a], level + 1);
  repair_level_[bs.b] = std::max(repair_level_[bs.b], level + 1);
  // The stuck segment, if still there, starts over too.
  const int s = front_.find(bs.a, bs.b);
  if (s >= 0) front_.set_class(s, 1);
  return true;
}

// Last fallback before the wide repairs: when the base lies on a small closed
// front loop (at most kMaxLoop segments, all in the environment) that no rule
// fills - e.g. a concave quadrilateral dart - cut off the loop's best ear:
// the triangle of two consecutive loop segments that is positively
// oriented, holds no other front point inside or on it, and whose new edge
// meets no front segment (the same exact tests as RealValidator). Ears are
// chosen by shape; one per call, the main loop continues with the rest.
bool PlaneMesher::clip_small_loop(int base) {
  constexpr int kMaxLoop = 8;
  const FrontSegment bs = front_.segment(base);
  // The loop through the base, followed along the environment's faces.
  std::vector<int> loop = {bs.a, bs.b};
  while (true) {
    const int cur = loop.back();
    int next = -1, found = 0;
    for (int f = 0; f < env_.nfaces(); ++f) {
      const int* fp = env_.face(f);
      if (env_global_[fp[0]] == cur) next = env_global_[fp[1]], ++found;
    }
    if (found != 1) return false;  // open in the environment, or a pinch point
    if (next == bs.a) break;
    if (static_cast<int>(loop.size()) >= kMaxLoop) return false;
    if (std::find(loop.begin(), loop.end(), next) != loop.end()) return false;
    loop.push_back(next);
  }
  const int n = static_cast<int>(loop.size());
  const std::vector<double>& xy = res_.xy;
  int best = -1;
  double best_q = 0;
  for (int i = 0; i < n; ++i) {
    const int a = loop[(i + n - 1) % n], b = loop[i], c = loop[(i + 1) % n];
    const double *pa = &xy[2 * a], *pb = &xy[2 * b], *pc = &xy[2 * c];
    if (pred::orient2d(pa, pb, pc) <= 0) continue;
    // Inside the gathered square, so no front segment outside the
    // environment can meet the triangle.
    if (gbox_.outside(pa) || gbox_.outside(pb) || gbox_.outside(pc)) continue;
    bool ok = true;
    for (int q = 0; q < env_.npoints() && ok; ++q) {
      const int g = env_global_[q];
      if (g == a || g == b || g == c) continue;
      ok = geom::point_in_triangle_2d(&xy[2 * g], pa, pb, pc) == geom::Location::Outside;
    }
    // The new edge a-c against every front segment (the two consumed ones
    // share an end with it and meet it only there: Touch).
    for (int f = 0; f < env_.nfaces() && ok; ++f) {
      const int* fp = env_.face(f);
      const int u = env_global_[fp[0]], w = env_global_[fp[1]];
      if (u == c && w == a) continue;  // the loop is a triangle: its last side
      const int shared = (u == a || u == c) + (w == a || w == c);
      const geom::SegSeg ss = geom::segment_segment_2d(pa, pc, &xy[2 * u], &xy[2 * w]);
      ok = shared == 1 ? ss == geom::SegSeg::Touch : shared == 0 && ss == geom::SegSeg::Disjoint;
    }
    if (!ok) continue;
    const double q = triangle_shape(pa, pb, pc);
    if (best < 0 || q > best_q) best = i, best_q = q;
  }
  if (best < 0) return false;
  const int a = loop[(best + n - 1) % n], b = loop[best], c = loop[(best + 1) % n];
  res_.triangles.insert(res_.triangles.end(), {a, b, c});
  if (tri_tree_built_) index_triangle(static_cast<int>(tri_alive_.size()));
  tri_alive_.push_back(1);
  res_.triangle_rule.push_back(-1);
  res_.triangle_class.push_back(opt_.max_class);
  front_.remove(front_.find(a, b));
  front_.remove(front_.find(b, c));
  add_segment(a, c);
  ++res_.stats.ears;
  return true;
}

void PlaneMesher::index_triangle(int t) {
  double box[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < 3; ++k) {
    const int v = res_.triangles[3 * t + k];
    for (int j = 0; j < 2; ++j) {
      box[j] = std::min(box[j], res_.xy[2 * v + j]);
      box[2 + j] = std::max(box[2 + j], res_.xy[2 * v + j]);
    }
  }
  tri_tree_.insert(t, box);
}

void PlaneMesher::finish() {
  // Drop removed triangles and the new points no triangle uses any more.
  const int nin = static_cast<int>(in_.xy.size() / 2);
  const int np = static_cast<int>(res_.xy.size() / 2);
  std::vector<int> tris, rule, cls;
  std::vector<char> used(np, 0);
  for (size_t t = 0; t < tri_alive_.size(); ++t) {
    if (!tri_alive_[t]) continue;
    for (int k = 0; k < 3; ++k) {
      tris.push_back(res_.triangles[3 * t + k]);
      used[tris.back()] = 1;
    }
    rule.push_back(res_.triangle_rule[t]);
    cls.push_back(res_.triangle_class[t]);
  }
  res_.triangle_rule = std::move(rule);
  res_.triangle_class = std::move(cls);
  std::vector<int> renum(np, -1);
  std::vector<double> xy;
  xy.reserve(res_.xy.size());
  for (int p = 0; p < np; ++p)
    if (p < nin || used[p]) {
      renum[p] = static_cast<int>(xy.size() / 2);
      xy.push_back(res_.xy[2 * p]);
      xy.push_back(res_.xy[2 * p + 1]);
    }
  for (int& v : tris) v = renum[v];
  res_.xy = std::move(xy);
  res_.triangles = std::move(tris);
}

void PlaneMesher::run() {
  res_ = Result{};
  res_.xy = in_.xy;
  const int np = static_cast<int>(in_.xy.size() / 2);
  const int ns = static_cast<int>(in_.segments.size() / 2);
  if (np < 3 || ns < 3) {
    res_.error = "input: fewer than 3 points or segments";
    return;
  }
  for (int v : in_.segments)
    if (v < 0 || v >= np) {
      res_.error = "input: segment point index out of range";
      return;
    }
  box_ = {{in_.xy[0], in_.xy[1]}, {in_.xy[0], in_.xy[1]}};
  for (int p = 1; p < np; ++p)
    for (int k = 0; k < 2; ++k) {
      box_.lo[k] = std::min(box_.lo[k], in_.xy[2 * p + k]);
      box_.hi[k] = std::max(box_.hi[k], in_.xy[2 * p + k]);
    }
  // New points lie inside the domain, hence in its box; the margin only keeps
  // the tree's cells nondegenerate for flat inputs.
  const double pad = 1e-3 * std::max(box_.hi[0] - box_.lo[0], box_.hi[1] - box_.lo[1]) + 1e-300;
  for (int k = 0; k < 2; ++k) box_.lo[k] -= pad, box_.hi[k] += pad;
  front_.reset(&res_.xy, box_.lo[0], box_.lo[1], box_.hi[0], box_.hi[1]);
  tri_tree_.reset(box_.lo[0], box_.lo[1], box_.hi[0], box_.hi[1]);
  for (int s = 0; s < ns; ++s) {
    const int a = in_.segments[2 * s], b = in_.segments[2 * s + 1];
    if (a == b || front_.find(a, b) >= 0) {
      res_.error = "input: degenerate or repeated segment";
      return;
    }
    front_.add_or_cancel(a, b);
  }
  const long long expected = expected_triangles();
  if (expected <= 0) {
    res_.error = "input: mesh size h must be positive";
    return;
  }
  if (opt_.max_elements > 0 && expected > opt_.max_elements) {
    res_.error = "size: the size field asks for about " + std::to_string(expected) +
                 " triangles in this domain, more than the limit of " +
                 std::to_string(opt_.max_elements) +
                 " (the domain is thinner than h somewhere; see --max-elements and --force)";
    return;
  }
  // Cells of about 3.7 times the smallest h: a query square (about 7 h
  // wide) reads some nine cells where h is smallest.
  grid_.reset(box_.lo[0], box_.lo[1], box_.hi[0], box_.hi[1], static_cast<double>(expected) / 32.0);
  for (int s : front_.alive_segments()) {
    const FrontSegment& fs = front_.segment(s);
    grid_.insert(s, fs.a, fs.b, &res_.xy[2 * fs.a], &res_.xy[2 * fs.b]);
  }
  const long long max_steps = opt_.max_steps > 0 ? opt_.max_steps : 40 * (expected + ns) + 10000;
  repair_budget_ = opt_.max_repairs >= 0 ? opt_.max_repairs : 20 + expected / 20;
  StepOptions so;
  so.interpret = opt_.interpret;
  so.quality_weight = opt_.quality_weight;
  so.lazy_tests = true;  // same winner, fewer exact tests (RealValidator only reads)
  StepStats ss;
  // Reserve for the expected count, but never gigabytes up front: the
  // estimate uses the smallest h and overshoots strongly graded fields.
  const size_t reserve = static_cast<size_t>(std::min<long long>(expected, 1 << 22));
  res_.triangles.reserve(3 * (reserve + reserve / 4));
  res_.xy.reserve(res_.xy.size() + reserve);

  while (!front_.empty()) {
    if (opt_.progress && res_.stats.steps % 1024 == 0)
      opt_.progress(static_cast<long long>(res_.triangles.size() / 3), front_.size());
    const int base = front_.pop_base();
    if (res_.stats.steps++ >= max_steps) {
      fail("step limit reached", base);
      break;
    }
    res_.stats.max_front = std::max(res_.stats.max_front, front_.size());
    const int cls = front_.segment(base).cls;
    gather(base);
    so.reach = reach_ref_;
    // The shape floor falls with the class (and is dropped as a last resort).
    so.min_shape = std::max(0.0, opt_.shape_floor - opt_.shape_floor_step * (cls - 1));
    Candidate best;
    if (best_rule(set_, env_, cls, so, validator_, best, ss)) {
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
    // Stuck in the highest class: repair (6 times at one place), then accept
    // triangles below the shape floor, then repair with wider patches.
    if (repair(base, 6)) continue;
    if (so.min_shape > 0) {
      so.min_shape = 0;
      if (best_rule(set_, env_, cls, so, validator_, best, ss)) {
        apply(set_.rules[best.rule], best, cls);
        ++res_.stats.applied;
        ++res_.stats.last_resort;
        continue;
      }
    }
    if (clip_small_loop(base)) continue;
    if (repair(base, 12)) continue;
    fail("no rule applies in the highest class and local repair gave up", base);
    break;
  }
  res_.stats.matches = ss.matches;
  res_.stats.zone_rejects = ss.zone_rejects;
  res_.stats.real_rejects = ss.real_rejects;
  if (curvilinear_) res_.stats.curved_steps = curvilinear_->curved_sets;
  if (opt_.progress) opt_.progress(static_cast<long long>(res_.triangles.size() / 3), front_.size());
  finish();  // on failure: the partial mesh, for inspection
  res_.ok = front_.empty();
}

}  // namespace

Result mesh_domain(const Input& in, const SizeFunction& h, const Options& opt) {
  Result res;
  PlaneMesher m(in, h, opt, res);
  m.run();
  return res;
}

Mesh to_mesh(const Input& in, const Result& r) {
  Mesh m(2);
  for (size_t p = 0; p < r.xy.size() / 2; ++p) m.add_point({r.xy[2 * p], r.xy[2 * p + 1], 0.0});
  for (size_t t = 0; t < r.triangles.size() / 3; ++t) {
    Triangle tri;
    tri.v = {r.triangles[3 * t], r.triangles[3 * t + 1], r.triangles[3 * t + 2]};
    tri.domain = in.domain;
    m.add_triangle(tri);
  }
  for (size_t s = 0; s < in.segments.size() / 2; ++s) {
    Segment seg;
    seg.v = {in.segments[2 * s], in.segments[2 * s + 1]};
    seg.index = s < in.bc.size() ? in.bc[s] : 1;
    seg.left = in.domain;
    seg.right = 0;
    m.add_segment(seg);
  }
  return m;
}

}  // namespace mg::front2d
