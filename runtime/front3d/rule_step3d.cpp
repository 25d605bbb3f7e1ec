#include "front3d/rule_step3d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "front3d/free_zone3d.h"
#include "front3d/rule_analysis.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"
#include "rules/interpreter.h"
#include "rules/tetrahedra_rules.h"

namespace mg::front3d {
namespace {

using rules::Match;
using rules::Rule;

// The inward faces of a positive tet (a,b,c,d): normals point into it.
constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
// validate's codes of a front face against a new tet (tet_face_code).
constexpr int kSeparated = 0, kOutside = 1, kUndecided = 2;

double dist2(const double* a, const double* b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

// MG_FRONT3D_DEBUG=1 prints why candidates are rejected (development aid).
bool debug_on() {
  static const bool on = std::getenv("MG_FRONT3D_DEBUG") != nullptr;
  return on;
}
bool reject(long long& counter, int line) {
  ++counter;
  if (debug_on()) std::fprintf(stderr, "  reject at rule_step3d.cpp:%d\n", line);
  return false;
}

struct Collect final : rules::MatchSink {
  std::vector<Match>* out;
  int cap;
  bool on_match(const Match& m) override {
    out->push_back(m);
    return static_cast<int>(out->size()) >= cap;
  }
};

}  // namespace

RuleStep3d::RuleStep3d(const Mesh& m, const Front& front, const BoxTree3d& tree,
                       const StepOptions& opt)
    : m_(m), front_(front), tree_(tree), opt_(opt),
      set_(opt.rules ? opt.rules : &rules::gen_tetrahedra::rule_set) {
  int parts = 0, most = 0;
  for (int r = 0; r < set_->nrules; ++r) {
    part_first_.push_back(parts);
    parts += set_->rules[r].nzones;
    most = std::max(most, set_->rules[r].nzones);
  }
  hints_.resize(static_cast<size_t>(parts));
  twin_ = opt_.drop_twins ? rule_twins(*set_) : std::vector<int>(static_cast<size_t>(set_->nrules), -1);
  // The region: every reference position a rule can use (at zero
  // deviation), and the fallback's apexes over the base, grown by margin.
  double lo[3] = {0, 0, 0}, hi[3] = {1, std::sqrt(0.75), std::sqrt(2.0 / 3.0)};
  auto add = [&](const double* x) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  };
  for (int r = 0; r < set_->nrules; ++r) {
    const Rule& rule = set_->rules[r];
    for (int i = 0; i < rule.npoints; ++i) add(&rule.ref[3 * i]);
    for (int i = 0; i < rule.nnew; ++i) add(&rule.new_ref[3 * i]);
    for (int i = 0; i < rule.ncorners(); ++i) add(&rule.zone_ref[3 * i]);
  }
  for (int k = 0; k < 3; ++k) {
    region_lo_[k] = lo[k] - opt_.margin;
    region_hi_[k] = hi[k] + opt_.margin;
  }
  region_lo_[2] = std::min(lo[2], 0.0) - opt_.below;
  for (int c = 1; opt_.class_regions && c < opt_.fallback_class; ++c) {
    std::array<double, 6> box;
    for (int k = 0; k < 3; ++k) box[k] = region_lo_[k], box[3 + k] = region_hi_[k];
    double rlo[3], rhi[3];
    if (class_reach(*set_, c, rlo, rhi))
      for (int k = 0; k < 3; ++k) {
        // 1e-6 h more: rounding in to_ref and the placers is ~1e-15 h.
        box[k] = std::max(box[k], rlo[k] - 1e-6);
        box[3 + k] = std::min(box[3 + k], rhi[k] + 1e-6);
      }
    class_region_.push_back(box);
  }
  zone_hulls_.assign(static_cast<size_t>(most), unit_tet_hull());
  tet_hulls_.assign(8, unit_tet_hull());
}

void RuleStep3d::to_ref(const double* x, double* r) const {
  const double d[3] = {x[0] - frame_o_[0], x[1] - frame_o_[1], x[2] - frame_o_[2]};
  for (int i = 0; i < 3; ++i)
    r[i] = (d[0] * frame_e_[i][0] + d[1] * frame_e_[i][1] + d[2] * frame_e_[i][2]) / scale_;
}

bool RuleStep3d::in_region(const double* x) const {
  double r[3];
  to_ref(x, r);
  for (int k = 0; k < 3; ++k)
    if (!(r[k] >= region_lo_[k] && r[k] <= region_hi_[k])) return false;
  return true;
}

Vec3 RuleStep3d::to_real(const double* r) const {
  Vec3 x;
  for (int k = 0; k < 3; ++k)
    x[k] = frame_o_[k] + scale_ * (r[0] * frame_e_[0][k] + r[1] * frame_e_[1][k] +
                                   r[2] * frame_e_[2][k]);
  return x;
}

// Environment in reference position (section 5.1): the base's first point at
// the origin, its first edge along +x, its normal (into the domain) as +z,
// lengths divided by the local size h. The map is a similarity, so the base
// maps onto the reference triangle up to deviations of b and c that the
// rules' tolerances absorb. Of the three rotations of the base the one that
// fits the reference triangle best is used (the rules cover the others by
// their per-edge variants).
double RuleStep3d::step_scale(const double* const* P, double h) {
  const double l2[3] = {dist2(P[0], P[1]), dist2(P[1], P[2]), dist2(P[2], P[0])};
  const double fit = std::sqrt((l2[0] + l2[1] + l2[2]) / 3);
  return std::clamp(h, fit / 1.25, fit * 1.25);
}

void RuleStep3d::cube_of(const double* const* P, double scale, double* lo, double* hi) const {
  const double R = opt_.reach * scale;
  for (int k = 0; k < 3; ++k) {
    const double c = (P[0][k] + P[1][k] + P[2][k]) / 3;
    lo[k] = c - R;
    hi[k] = c + R;
  }
}

void RuleStep3d::region_of(int cls, double* lo, double* hi) const {
  const bool own = cls >= 1 && cls <= static_cast<int>(class_region_.size());
  for (int k = 0; k < 3; ++k) {
    lo[k] = own ? class_region_[cls - 1][k] : region_lo_[k];
    hi[k] = own ? class_region_[cls - 1][3 + k] : region_hi_[k];
  }
}

void RuleStep3d::reach_cube(int face, double h, double* lo, double* hi) const {
  const FrontFace& f = front_.face(face);
  const double* P[3] = {m_.point(f.v[0]).data(), m_.point(f.v[1]).data(), m_.point(f.v[2]).data()};
  cube_of(P, step_scale(P, h), lo, hi);
}

// (flatten: the tree visit, its per-face lambda and the environment's adds
// inlined into one loop; on a small model the scan meets most of the front.)
[[gnu::flatten]] void RuleStep3d::gather(int face, double h, int cls) {
  const FrontFace& f = front_.face(face);
  const double* P[3] = {m_.point(f.v[0]).data(), m_.point(f.v[1]).data(),
                        m_.point(f.v[2]).data()};
  scale_ = step_scale(P, h);
  // Normal (b-a)x(c-a), unit.
  double u[3], w[3], n[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = P[1][k] - P[0][k];
    w[k] = P[2][k] - P[0][k];
  }
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
  const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& x : n) x /= nl;
  int best = 0;
  double best_err = 1e300;
  for (int r = 0; r < 3; ++r) {
    const double* a = P[r];
    const double* b = P[(r + 1) % 3];
    const double* c = P[(r + 2) % 3];
    const double lab = std::sqrt(dist2(a, b));
    double cx = 0;
    for (int k = 0; k < 3; ++k) cx += (c[k] - a[k]) * (b[k] - a[k]) / lab;
    const double cy = std::sqrt(std::max(0.0, dist2(a, c) - cx * cx));
    const double e = (lab / scale_ - 1) * (lab / scale_ - 1) +
                     (cx / scale_ - 0.5) * (cx / scale_ - 0.5) +
                     (cy / scale_ - 0.8660254037844386) * (cy / scale_ - 0.8660254037844386);
    if (e < best_err) best_err = e, best = r;
  }
  const Index base[3] = {f.v[best], f.v[(best + 1) % 3], f.v[(best + 2) % 3]};
  const double* a = m_.point(base[0]).data();
  const double* b = m_.point(base[1]).data();
  const double lab = std::sqrt(dist2(a, b));
  for (int k = 0; k < 3; ++k) {
    frame_o_[k] = a[k];
    frame_e_[0][k] = (b[k] - a[k]) / lab;
    frame_e_[2][k] = n[k];
  }
  frame_e_[1][0] = n[1] * frame_e_[0][2] - n[2] * frame_e_[0][1];
  frame_e_[1][1] = n[2] * frame_e_[0][0] - n[0] * frame_e_[0][2];
  frame_e_[1][2] = n[0] * frame_e_[0][1] - n[1] * frame_e_[0][0];

  // The query box: the box around the centroid, clipped to the real box of
  // the region's corners grown by a little more than the filter's tolerance
  // below (so it holds every face the filter keeps).
  constexpr double kEps = 1e-6;  // in h; rounding of to_ref is ~1e-15
  double glo[3], ghi[3];  // this class's region
  region_of(cls, glo, ghi);
  double rlo[3] = {1e300, 1e300, 1e300}, rhi[3] = {-1e300, -1e300, -1e300};
  for (int corner = 0; corner < 8; ++corner) {
    double r[3];
    for (int i = 0; i < 3; ++i)
      r[i] = (corner >> i & 1) ? ghi[i] + 2 * kEps : glo[i] - 2 * kEps;
    const Vec3 x = to_real(r);
    for (int k = 0; k < 3; ++k) rlo[k] = std::min(rlo[k], x[k]), rhi[k] = std::max(rhi[k], x[k]);
  }
  cube_of(P, scale_, cube_lo_, cube_hi_);
  for (int k = 0; k < 3; ++k) {
    box_lo_[k] = std::max(cube_lo_[k], rlo[k]);
    box_hi_[k] = std::min(cube_hi_[k], rhi[k]);
  }
  env_.clear(3);
  hot_faces_.clear();
  hot_points_.clear();
  env_global_.clear();
  env_face_.clear();
  ep_.clear();
  fg_.clear();
  // Mesh point -> local point, in a small open-addressing table (a step
  // sees a few hundred points: it stays in L1, where a per-mesh-point array
  // missed the caches on large meshes).
  // A slot is empty unless its stamp is this step's (no clearing pass).
  if (slot_key_.empty()) {
    slot_key_.assign(1024, -1);
    slot_val_.assign(1024, -1);
    slot_gen_.assign(1024, 0);
  }
  if (++gen_ == 0) std::fill(slot_gen_.begin(), slot_gen_.end(), 0), gen_ = 1;
  auto slot_of = [&](Index g) {
    const size_t mask = slot_key_.size() - 1;
    size_t i = (static_cast<std::uint32_t>(g) * 0x9E3779B1u) & mask;
    while (slot_gen_[i] == gen_ && slot_key_[i] != g) i = (i + 1) & mask;
    return i;
  };
  auto grow_table = [&] {  // keeps the load under a half
    const size_t n = slot_key_.size() * 2;
    slot_key_.assign(n, -1);
    slot_val_.assign(n, -1);
    slot_gen_.assign(n, 0);
    for (size_t p = 0; p < env_global_.size(); ++p) {
      const size_t i = slot_of(env_global_[p]);
      slot_key_[i] = env_global_[p];
      slot_val_[i] = static_cast<int>(p);
      slot_gen_[i] = gen_;
    }
  };
  // The local point of mesh point g (real x; ref(r) gives its reference
  // coordinates), added if new.
  auto local = [&](Index g, const double* x, auto&& ref) {
    size_t i = slot_of(g);
    if (slot_gen_[i] == gen_) return slot_val_[i];
    if (2 * (env_global_.size() + 1) > slot_key_.size()) {
      grow_table();
      i = slot_of(g);
    }
    double r[3];
    ref(r);
    const int l = env_.add_point(r);
    slot_key_[i] = g;
    slot_val_[i] = l;
    slot_gen_[i] = gen_;
    env_global_.push_back(g);
    for (int k = 0; k < 3; ++k) ep_.push_back(x[k]);  // (a range insert calls memmove)
    return l;
  };
  auto add_face = [&](const int* ids, int id, const double* x, const double* lo, const double* hi) {
    env_.add_face(ids);
    env_face_.push_back(id);
    FaceGeom& g = fg_.emplace_back();  // one growth check, not fifteen
    for (int k = 0; k < 9; ++k) g.x[k] = x[k];
    for (int k = 0; k < 3; ++k) g.b[k] = lo[k], g.b[3 + k] = hi[k];
  };
  {
    double x[9], br[9] = {};
    for (int i = 0; i < 3; ++i) {
      const double* p = m_.point(base[i]).data();
      for (int k = 0; k < 3; ++k) x[3 * i + k] = p[k];
      if (i > 0) to_ref(p, &br[3 * i]);  // base[0] is the origin, exactly
    }
    int ids[3];
    for (int i = 0; i < 3; ++i)
      ids[i] = local(base[i], &x[3 * i], [&](double* r) { std::copy(&br[3 * i], &br[3 * i] + 3, r); });
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min({x[k], x[3 + k], x[6 + k]});
      hi[k] = std::max({x[k], x[3 + k], x[6 + k]});
    }
    add_face(ids, face, x, lo, hi);
  }
  // The filter's outcode of a corner (bit k: r[k] < glo[k] - kEps, bit
  // 3 + k: r[k] > ghi[k] + kEps, r its reference coordinates), without the
  // division of to_ref where the answer is certain: r[k] is the rounded
  // quotient dot / scale_ of the dot product to_ref forms (the same
  // operations, so the same bits), and a dot beyond threshold * scale_ by
  // a relative 1e-9 (rounding is ~1e-16) gives the same comparison as that
  // quotient. Within the band, the quotient itself decides.
  double sure[3][4];  // per axis: below if dot < [0], not below if > [1]; above if > [3], not if < [2]
  for (int k = 0; k < 3; ++k) {
    const double tl = glo[k] - kEps, th = ghi[k] + kEps;
    const double ml = 1e-9 * scale_ * (std::abs(tl) + 1), mh = 1e-9 * scale_ * (std::abs(th) + 1);
    sure[k][0] = tl * scale_ - ml;
    sure[k][1] = tl * scale_ + ml;
    sure[k][2] = th * scale_ - mh;
    sure[k][3] = th * scale_ + mh;
  }
  unsigned origin_code = 0;  // base[0]'s (reference coordinates 0)
  for (int k = 0; k < 3; ++k)
    origin_code |= (0.0 < glo[k] - kEps ? 1u : 0u) << k | (0.0 > ghi[k] + kEps ? 1u : 0u) << (3 + k);
  // The code's bits in mask only: a later corner's code matters only where
  // the earlier corners' share a side (mostly one axis of three).
  auto code_of = [&](Index v, const double* x, unsigned mask) {
    if (v == base[0]) return origin_code & mask;
    const double d[3] = {x[0] - frame_o_[0], x[1] - frame_o_[1], x[2] - frame_o_[2]};
    unsigned o = 0;
    for (int k = 0; k < 3; ++k) {
      if (!(mask >> k & 1u) && !(mask >> (3 + k) & 1u)) continue;
      const double dot = d[0] * frame_e_[k][0] + d[1] * frame_e_[k][1] + d[2] * frame_e_[k][2];
      bool below, above;
      if (dot < sure[k][0]) below = true;
      else if (dot > sure[k][1]) below = false;
      else below = dot / scale_ < glo[k] - kEps;
      if (dot > sure[k][3]) above = true;
      else if (dot < sure[k][2]) above = false;
      else above = dot / scale_ > ghi[k] + kEps;
      o |= (below ? 1u : 0u) << k | (above ? 1u : 0u) << (3 + k);
    }
    return o & mask;
  };
  auto on_base = [&](Index v) { return v == f.v[0] || v == f.v[1] || v == f.v[2]; };
  tree_visits_ += tree_.visit(box_lo_, box_hi_, [&](const BoxTree3d::Item& it) {
    if (it.id == face) return;
    // The base's reverse (the other side of a sheet's triangle, a surface
    // tlo: DomainMesher::add_sheet) lies on the base and bounds the other
    // side only.
    if (on_base(it.v[0]) && on_base(it.v[1]) && on_base(it.v[2])) return;
    // A face whose corners all lie beyond one side of the region (by more
    // than kEps, which covers the rounding of to_ref) misses it: no
    // candidate in the region (validate checks that) can meet it.
    // (The corners' outcodes one at a time: a corner inside the region
    // keeps the face, as do two whose outcodes share no side.)
    unsigned out = code_of(it.v[0], &it.x[0], 63u);
    if (out) out = code_of(it.v[1], &it.x[3], out);
    if (out) out = code_of(it.v[2], &it.x[6], out);
    if (out) return;
    // Reference coordinates for the face's new points only.
    int ids[3];
    for (int i = 0; i < 3; ++i) {
      const double* x = &it.x[3 * i];
      ids[i] = local(it.v[i], x, [&](double* r) {
        if (it.v[i] == base[0]) r[0] = r[1] = r[2] = 0;
        else to_ref(x, r);
      });
    }
    const double lo[3] = {it.lo(0), it.lo(1), it.lo(2)}, hi[3] = {it.hi(0), it.hi(1), it.hi(2)};
    add_face(ids, it.id, it.x, lo, hi);
  });
  env_.finalize();
}

// The rule's new points and zone corners in reference coordinates, by the
// generated placer or (opt_.interpret) the reference interpreter; score
// wants the points, place_zone the corners, and both run it.
void RuleStep3d::run_placer(const Match& mt, double* newp, double* zone) const {
  if (opt_.interpret)
    rules::interpret_place(set_->rules[mt.rule], mt.dev, newp, zone);
  else
    set_->placers[mt.rule](mt.dev, newp, zone);
}

void RuleStep3d::score(const Match& mt, int cls, std::vector<Scored>& out, StepStats& stats) {
  const Rule& rule = set_->rules[mt.rule];
  double newp[rules::kMaxNewPoints * 3];
  double zone[rules::kMaxZoneCorners * 3];
  run_placer(mt, newp, zone);
  out.emplace_back();
  Scored& s = out.back();
  s.match = mt;
  Candidate& c = s.cand;
  c.rule = mt.rule;
  c.nnew = rule.nnew;
  for (int i = 0; i < rule.nnew; ++i) c.new_points[i] = to_real(&newp[3 * i]);
  // (The zone corners are placed when the candidate is validated:
  // place_zone.)
  c.ntets = rule.nelems;
  const double floor = std::max(opt_.floor_min, opt_.quality_floor - opt_.floor_step * (cls - 1));
  double sum = 0, qmin = 1e300;
  for (int e = 0; e < rule.nelems; ++e) {
    Vec3 x[4];
    for (int i = 0; i < 4; ++i) {
      const int p = rule.elems[4 * e + i];
      if (p < rule.npoints) {
        const Index g = env_global_[mt.env_point[p]];
        c.tets[e][i] = g;
        x[i] = m_.point(g);
      } else {
        c.tets[e][i] = -(p - rule.npoints) - 1;
        x[i] = c.new_points[p - rule.npoints];
      }
    }
    const double q = tet_radius_ratio(x[0], x[1], x[2], x[3]);
    if (!(q >= floor)) {
      ++stats.quality_rejects;
      out.pop_back();
      return;
    }
    qmin = std::min(qmin, q);
    sum += 1 / q - 1;
  }
  c.min_quality = qmin;
  c.score = rule.penalty + opt_.quality_weight * sum;
}

void RuleStep3d::place_zone(Scored& s) {
  if (s.cand.rule < 0 || s.zone != kNoZone) return;
  const Match& mt = s.match;
  const Rule& rule = set_->rules[mt.rule];
  double newp[rules::kMaxNewPoints * 3];
  double zone[rules::kMaxZoneCorners * 3];
  run_placer(mt, newp, zone);
  // Zone corners in real coordinates; a corner at a matched point is that
  // point exactly, so faces through it touch the zone instead of cutting it.
  s.zone = zone_buf_.size();
  for (int k = 0; k < rule.ncorners(); ++k) {
    const double* z = &zone[3 * k];
    int snap = -1;
    for (int p = 0; p < mt.npoints && snap < 0; ++p)
      if (dist2(z, env_.x(mt.env_point[p])) < 1e-20) snap = p;
    Vec3 x = snap >= 0 ? m_.point(env_global_[mt.env_point[snap]]) : to_real(z);
    zone_buf_.insert(zone_buf_.end(), x.begin(), x.end());
  }
}

// Validation in real coordinates, exact (the free zone test of section 5.2,
// plus the conditions that make the mesh valid whatever the zone says).
bool RuleStep3d::validate(const Scored& s, StepStats& stats) {
  blocker_ = kUnknown;
  auto blocked = [&](int who, bool r) {
    blocker_ = who;
    return r;
  };
  // A front face through environment point lp (every front point has one).
  auto point_face = [&](int lp) {
    return env_.incident_begin(lp) != env_.incident_end(lp) ? env_face_[*env_.incident_begin(lp)]
                                                            : kUnknown;
  };
  const Candidate& c = s.cand;
  const int nzones = c.rule >= 0 ? set_->rules[c.rule].nzones : 0;
  auto X = [&](long id) -> const double* {
    return id >= 0 ? m_.point(static_cast<Index>(id)).data() : c.new_points[-id - 1].data();
  };
  auto inside_box = [&](const double* x) {
    for (int k = 0; k < 3; ++k)
      if (x[k] < cube_lo_[k] || x[k] > cube_hi_[k]) return false;
    return in_region(x);
  };
  // 1. Tets positive; each outward face must not be in the front (the tet
  //    would lie on the meshed side of it); everything inside the query box.
  const geom::ConvexHull* tets = tet_hulls_.data();
  for (int e = 0; e < c.ntets; ++e) {
    const double* x[4];
    for (int i = 0; i < 4; ++i) {
      x[i] = X(c.tets[e][i]);
      if (!inside_box(x[i])) return blocked(kForever, reject(stats.real_rejects, __LINE__));
    }
    if (pred::orient3d(x[0], x[1], x[2], x[3]) <= 0)
      return blocked(kForever, reject(stats.real_rejects, __LINE__));
    for (const auto& f : kTetFace) {
      const long a = c.tets[e][f[0]], b = c.tets[e][f[1]], cc = c.tets[e][f[2]];
      if (a < 0 || b < 0 || cc < 0) continue;
      const int out = front_.find(static_cast<Index>(a), static_cast<Index>(cc), static_cast<Index>(b));
      // (Unless the face itself is there too: a sheet's two sides, the
      // tet takes this one.)
      if (out >= 0 && front_.find(static_cast<Index>(a), static_cast<Index>(b), static_cast<Index>(cc)) < 0)
        return blocked(out, reject(stats.real_rejects, __LINE__));
    }
  }
  // 2. Free-zone parts: every corner in the box (all parts first, the cheap
  //    test), then the hulls.
  const Rule* rule = c.rule >= 0 ? &set_->rules[c.rule] : nullptr;
  const double* zc = nzones > 0 ? &zone_buf_[s.zone] : nullptr;
  for (int z = 0; z < nzones; ++z)
    for (int k = rule->zone_first[z]; k < rule->zone_first[z + 1]; ++k)
      if (!inside_box(&zc[3 * k])) return blocked(kForever, reject(stats.zone_rejects, __LINE__));
  for (int e = 0; e < c.ntets; ++e)
    tet_hull(X(c.tets[e][0]), X(c.tets[e][1]), X(c.tets[e][2]), X(c.tets[e][3]), tet_hulls_[e]);
  // Front face lf against tet e, by the tet's facet planes (exact; a corner
  // of lf that is a tet vertex, by id, is on its facets' planes and inside
  // the others, without arithmetic): kSeparated if some facet plane leaves
  // lf on its closed outer side, touching the plane only at vertices lf
  // shares with the tet and strictly outside at another; then lf meets the
  // closed tet only in the hull of those shared vertices (a vertex or an
  // edge of the tet), so it misses the open tet and triangles_intersect,
  // which discounts shared vertices and edges, is false for it and every
  // face of the tet (step 5). kOutside if some facet plane leaves it on its
  // closed outer side otherwise (it misses the open tet: triangle_blocks is
  // false); kUndecided else. Once per pair and validation (a stamp).
  const size_t sep_need = static_cast<size_t>(env_.nfaces()) * 8;
  if (sep_stamp_.size() < sep_need) sep_stamp_.resize(sep_need, 0);
  if (++sep_gen_ >= 1u << 29) std::fill(sep_stamp_.begin(), sep_stamp_.end(), 0), sep_gen_ = 1;
  auto tet_face_code = [&](int e, int lf) {
    std::uint32_t& st = sep_stamp_[8 * static_cast<size_t>(lf) + static_cast<size_t>(e)];
    if ((st >> 2) == sep_gen_) return static_cast<int>(st & 3u);
    const int* v = env_.face(lf);
    const double* fx = fg_[static_cast<size_t>(lf)].x;
    const geom::ConvexHull& th = tets[e];
    int code = kUndecided;
    for (int f = 0; f < 4 && code != kSeparated; ++f) {
      const int* fv = &th.facets[3 * static_cast<size_t>(f)];
      const long f0 = c.tets[e][fv[0]], f1 = c.tets[e][fv[1]], f2 = c.tets[e][fv[2]];
      const long opp = c.tets[e][6 - fv[0] - fv[1] - fv[2]];
      bool outer = true, strict = false, loose = false;
      for (int j = 0; j < 3 && outer; ++j) {
        const long g = env_global_[v[j]];
        if (g == f0 || g == f1 || g == f2) continue;
        if (g == opp) { outer = false; break; }
        const int sd = th.side(static_cast<size_t>(f), fx + 3 * j);
        if (sd < 0) outer = false;
        else if (sd > 0) strict = true;
        else loose = true;
      }
      if (outer) code = strict && !loose ? kSeparated : kOutside;
    }
    st = sep_gen_ << 2 | static_cast<std::uint32_t>(code);
    return code;
  };
  // Front face lf in tet e (triangle_blocks does its facet planes first:
  // taking tet_face_code here instead leaves the count about the same).
  auto face_in_tet = [&](int lf, int e) {
    const double* a = fg_[static_cast<size_t>(lf)].x;
    return triangle_blocks(a, a + 3, a + 6, tets[e]);
  };
  // The faces and points that blocked earlier candidates of this step,
  // against the new tets alone, before the zone hulls are built (the dear
  // part): a third of all rejections is a front triangle in a new tet, and
  // mostly by the same few. Any blocker found is a true one; the answer of
  // validate does not depend on the order of its tests.
  for (int lf : hot_faces_) {
    for (int e = 0; e < c.ntets; ++e)
      if (face_in_tet(lf, e))
        return blocked(env_face_[lf], reject(stats.real_rejects, __LINE__));
  }
  for (int lp : hot_points_) {
    const double* x = &ep_[3 * static_cast<size_t>(lp)];
    const Index g = env_global_[lp];
    for (int e = 0; e < c.ntets; ++e) {
      bool vertex = false;
      for (long v : c.tets[e]) vertex |= v == g;
      if (!vertex && point_blocks(x, tets[e]))
        return blocked(point_face(lp), reject(stats.real_rejects, __LINE__));
    }
  }
  // Every front triangle against the new tets, also before the zone hulls.
  {
    double tlo[3] = {1e300, 1e300, 1e300}, thi[3] = {-1e300, -1e300, -1e300};
    for (int e = 0; e < c.ntets; ++e)
      for (int k = 0; k < 3; ++k) tlo[k] = std::min(tlo[k], tets[e].lo[k]), thi[k] = std::max(thi[k], tets[e].hi[k]);
    for (int lf = 0; lf < env_.nfaces(); ++lf) {
      const double* fb = fg_[static_cast<size_t>(lf)].b;
      bool apart = false;
      for (int k = 0; k < 3 && !apart; ++k) apart = fb[3 + k] <= tlo[k] || thi[k] <= fb[k];
      if (apart) continue;
      for (int e = 0; e < c.ntets; ++e)
        if (face_in_tet(lf, e)) {
          if (hot_faces_.size() < 8 && std::find(hot_faces_.begin(), hot_faces_.end(), lf) == hot_faces_.end())
            hot_faces_.push_back(lf);
          return blocked(env_face_[lf], reject(stats.real_rejects, __LINE__));
        }
    }
  }
  const geom::ConvexHull* zones = zone_hulls_.data();
  for (int z = 0; z < nzones; ++z) {
    const int b = rule->zone_first[z], e = rule->zone_first[z + 1];
    if (!build_hull_3d(std::span<const double>(&zc[3 * b], 3 * (e - b)), zone_hulls_[z],
                       &hints_[part_first_[c.rule] + z]))
      return blocked(kForever, reject(stats.zone_rejects, __LINE__));
  }
  // A tet whose four corners lie in one closed zone part lies in it (both
  // convex), so its interior is in the part's: a non-matched point in the
  // closed tet, or a front triangle meeting its interior, is caught by that
  // part's test first (same answer, same blocker), which skips its own.
  bool covered[8] = {};
  for (int e = 0; e < c.ntets; ++e)
    for (int z = 0; z < nzones && !covered[e]; ++z) {
      bool in = true;
      for (int i = 0; i < 4 && in; ++i) in = point_blocks(X(c.tets[e][i]), zones[z]);
      covered[e] = in;
    }
  // The box of all parts and tets: a point or face outside it meets none
  // (point_blocks and triangle_blocks begin with the same box test).
  double ulo[3] = {1e300, 1e300, 1e300}, uhi[3] = {-1e300, -1e300, -1e300};
  auto unite = [&](const geom::ConvexHull& h) {
    for (int k = 0; k < 3; ++k) ulo[k] = std::min(ulo[k], h.lo[k]), uhi[k] = std::max(uhi[k], h.hi[k]);
  };
  for (int z = 0; z < nzones; ++z) unite(zones[z]);
  for (int e = 0; e < c.ntets; ++e) unite(tets[e]);
  auto is_tet_vertex = [&](int e, Index g) {
    for (long v : c.tets[e]) if (v == g) return true;
    return false;
  };
  auto is_matched = [&](int lp) {
    for (int p = 0; p < s.match.npoints; ++p) if (s.match.env_point[p] == lp) return true;
    return false;
  };
  // 3. Points: none in a zone part (matched points excepted: they are the
  //    zone's own corners), none in or on a new tet except its vertices.
  auto point_ok = [&](int lp) {
    const double* x = &ep_[3 * static_cast<size_t>(lp)];
    for (int k = 0; k < 3; ++k)
      if (x[k] < ulo[k] || x[k] > uhi[k]) return true;
    const Index g = env_global_[lp];
    const bool matched = is_matched(lp);
    if (!matched)
      for (int z = 0; z < nzones; ++z)
        if (point_blocks(x, zones[z])) return blocked(point_face(lp), reject(stats.zone_rejects, __LINE__));
    for (int e = 0; e < c.ntets; ++e)
      if (!(covered[e] && !matched) && !is_tet_vertex(e, g) && point_blocks(x, tets[e]))
        return blocked(point_face(lp), reject(stats.real_rejects, __LINE__));
    return true;
  };
  // 4. Front triangles: none meets a zone part's or a new tet's interior.
  auto face_ok = [&](int lf) {
    const double* fb = fg_[static_cast<size_t>(lf)].b;
    for (int k = 0; k < 3; ++k)
      if (fb[3 + k] <= ulo[k] || uhi[k] <= fb[k]) return true;
    const double* a = fg_[static_cast<size_t>(lf)].x;
    const double* b = a + 3;
    const double* cc = a + 6;
    for (int z = 0; z < nzones; ++z)
      if (triangle_blocks(a, b, cc, zones[z])) return blocked(env_face_[lf], reject(stats.zone_rejects, __LINE__));
    return true;  // (the tets were tested above)
  };
  // The faces and points that blocked earlier candidates of this step are
  // tried first: candidates of one base are mostly blocked by the same few.
  // (Only the order changes: the answer is the same, and any blocker found
  // is a true one for the reject cache.)
  for (int lf : hot_faces_)
    if (!face_ok(lf)) return false;
  for (int lp : hot_points_)
    if (!point_ok(lp)) return false;
  for (int lp = 0; lp < env_.npoints(); ++lp)
    if (!point_ok(lp)) {
      if (hot_points_.size() < 8) hot_points_.push_back(lp);
      return false;
    }
  for (int lf = 0; lf < env_.nfaces(); ++lf)
    if (!face_ok(lf)) {
      if (hot_faces_.size() < 8) hot_faces_.push_back(lf);
      return false;
    }
  // 5. The new front faces (tet faces the front does not cancel) cross no
  //    front triangle (coplanar overlaps included).
  //    (A face whose pair with tet e is separated, see tet_face_code, meets
  //    no face of the tet but in shared vertices and edges: skipped.)
  for (int e = 0; e < c.ntets; ++e) {
    for (const auto& f : kTetFace) {
      const long id[3] = {c.tets[e][f[0]], c.tets[e][f[2]], c.tets[e][f[1]]};  // outward
      if (id[0] >= 0 && id[1] >= 0 && id[2] >= 0 &&
          front_.find(static_cast<Index>(id[0]), static_cast<Index>(id[2]),
                      static_cast<Index>(id[1])) >= 0)
        continue;  // cancels a front face
      const double* t[3] = {X(id[0]), X(id[1]), X(id[2])};
      double lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min({t[0][k], t[1][k], t[2][k]});
        hi[k] = std::max({t[0][k], t[1][k], t[2][k]});
      }
      for (int lf = 0; lf < env_.nfaces(); ++lf) {
        const double* fb = fg_[static_cast<size_t>(lf)].b;
        bool apart = false;  // disjoint boxes: no common point
        for (int k = 0; k < 3 && !apart; ++k) apart = fb[3 + k] < lo[k] || hi[k] < fb[k];
        if (apart) continue;
        if (tet_face_code(e, lf) == kSeparated) continue;
        const int* v = env_.face(lf);
        const long is[3] = {env_global_[v[0]], env_global_[v[1]], env_global_[v[2]]};
        const double* fx = fg_[static_cast<size_t>(lf)].x;
        const double* sp[3] = {fx, fx + 3, fx + 6};
        if (geom::triangles_intersect(t, sp, id, is))
          return blocked(env_face_[lf], reject(stats.real_rejects, __LINE__));
      }
    }
  }
  return true;
}

// The last resort past the rules (from class fallback_class on): the tet
// from the base to an existing front point on its inner side, or to a new
// point on the base's normal at a few heights. No free zone: such a tet is
// accepted on the real-coordinate validation alone (exact, as for rules:
// positive, no point in or on it, no front triangle through it, its new faces
// cross no front triangle), with a quality floor, and a new point must keep a
// clearance of 0.4 h from the environment's points.
void RuleStep3d::fallback(int cls, std::vector<Scored>& out, double floor_override) {
  const double floor = floor_override > 0
                           ? floor_override
                           : std::max(opt_.floor_min, opt_.quality_floor - opt_.floor_step * (cls - 1));
  const Index a = env_global_[0], b = env_global_[1], c = env_global_[2];
  const double *A = m_.point(a).data(), *B = m_.point(b).data(), *C = m_.point(c).data();
  auto add = [&](long d, const Vec3& x) {
    const double q = tet_radius_ratio(m_.point(a), m_.point(b), m_.point(c), x);
    if (!(q >= floor)) return;
    Scored s;
    s.match.npoints = 0;
    s.cand.rule = -1;
    s.cand.ntets = 1;
    s.cand.tets[0] = {a, b, c, d};
    s.cand.min_quality = q;
    s.cand.score = 1 / q + (d < 0 ? 0.5 : 0);
    if (d < 0) {
      s.cand.nnew = 1;
      s.cand.new_points[0] = x;
    }
    out.push_back(std::move(s));
  };
  for (int lp = 3; lp < env_.npoints(); ++lp) {
    const Index g = env_global_[lp];
    if (pred::orient3d(A, B, C, m_.point(g).data()) > 0) add(g, m_.point(g));
  }
  // New points over the base's centroid at a few heights, each at least
  // 0.4 h from every point of the environment.
  const double ht = std::sqrt(2.0 / 3.0);
  for (double f : {1.0, 0.8, 0.6, 0.45}) {
    const double r[3] = {0.5 * std::sqrt(dist2(A, B)) / scale_, 0.2886751345948129, f * ht};
    const Vec3 x = to_real(r);
    bool clear = true;
    for (int lp = 0; lp < env_.npoints() && clear; ++lp)
      clear = dist2(m_.point(env_global_[lp]).data(), x.data()) >= 0.16 * scale_ * scale_;
    if (clear) add(-1, x);
  }
}

bool RuleStep3d::run_flat(int face, double h, int cls, double floor, Candidate& out, StepStats& stats) {
  tree_visits_ = 0;
  gather(face, h, std::max(cls, opt_.fallback_class));
  stats.tree_visits += tree_visits_;
  scored_.clear();
  zone_buf_.clear();
  fallback(std::max(cls, opt_.fallback_class), scored_, floor);
  order_.resize(scored_.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int i, int j) { return scored_[i].cand.score < scored_[j].cand.score; });
  for (int i : order_)
    if (validate(scored_[i], stats)) {
      out = scored_[i].cand;
      return true;
    }
  return false;
}

bool RuleStep3d::blocker_holds(const std::vector<Index>& rec, size_t r) const {
  const Index b = rec[r + 1];
  return b == kForever || (b >= 0 && front_.face(b).alive &&
                           std::equal(front_.face(b).v.begin(), front_.face(b).v.end(),
                                      rec.begin() + static_cast<long>(r) + 2));
}

void RuleStep3d::drop_twin_matches() {
  size_t w = 0;
  for (int r = 0; r < set_->nrules; ++r) {
    const int first = rule_first_[r], end = rule_end_[r];
    rule_first_[r] = static_cast<int>(w);
    const int t = twin_[r];
    for (int i = first; i < end; ++i) {
      const Match& m = matches_[static_cast<size_t>(i)];
      bool dominated = false;
      if (t >= 0)  // the twin's matches are already compacted to [rule_first_, rule_end_)
        for (int j = rule_first_[t]; j < rule_end_[t] && !dominated; ++j)
          dominated = std::equal(m.env_point, m.env_point + m.npoints, matches_[static_cast<size_t>(j)].env_point);
      if (!dominated) matches_[w++] = m;
    }
    rule_end_[r] = static_cast<int>(w);
  }
  matches_.resize(w);
}

void RuleStep3d::prune_cache() {
  for (size_t f = 0; f < cache_.size(); ++f) {
    Cache& c = cache_[f];
    if (c.rec.empty()) continue;
    const FrontFace& ff = front_.face(static_cast<int>(f));
    if (!ff.alive || ff.v != c.base) {
      c.base = {-1, -1, -1};
      std::vector<Index>().swap(c.rec);
      continue;
    }
    size_t w = 0;
    for (size_t r = 0; r < c.rec.size();) {
      const size_t len = kRecHead + static_cast<size_t>(c.rec[r] & kRecCount);
      const bool keep = blocker_holds(c.rec, r);
      if (keep) {
        if (w != r) std::copy(c.rec.begin() + static_cast<long>(r), c.rec.begin() + static_cast<long>(r + len),
                              c.rec.begin() + static_cast<long>(w));
        w += len;
      }
      r += len;
    }
    c.rec.resize(w);
    if (c.rec.capacity() > 2 * w + 16) c.rec.shrink_to_fit();
  }
}

bool RuleStep3d::run(int face, double h, int cls, Candidate& out, StepStats& stats) {
  // A sweep over all slots once per as many steps as there are slots (at
  // least 4096): linear in the cache, so O(1) a step.
  if (++runs_since_prune_ >= std::max<long long>(4096, static_cast<long long>(cache_.size()))) {
    runs_since_prune_ = 0;
    prune_cache();
  }
  if (cls < opt_.skip_blocked_below && face < static_cast<int>(cache_.size())) {
    const Cache& c = cache_[static_cast<size_t>(face)];
    if (c.base == front_.face(face).v && !c.rec.empty()) {
      bool all = true;
      for (size_t r = 0; r < c.rec.size() && all; r += kRecHead + static_cast<size_t>(c.rec[r] & kRecCount))
        all = blocker_holds(c.rec, r);
      if (all) {
        ++stats.blocked_skips;
        return false;
      }
    }
  }
  tree_visits_ = 0;
  gather(face, h, cls);
  stats.tree_visits += tree_visits_;
  stats.gathered += env_.nfaces();
  stats.max_env_points = std::max<long long>(stats.max_env_points, env_.npoints());
  matches_.clear();
  Collect sink;
  sink.out = &matches_;
  rule_first_.assign(static_cast<size_t>(set_->nrules), 0);
  rule_end_.assign(static_cast<size_t>(set_->nrules), 0);
  for (int r = 0; r < set_->nrules; ++r) {
    rule_first_[r] = static_cast<int>(matches_.size());
    if (cls >= set_->rules[r].min_class) {
      sink.cap = static_cast<int>(matches_.size()) + opt_.max_matches;
      if (opt_.interpret)
        rules::interpret_match(*set_, r, env_, cls, sink);
      else
        set_->matchers[r](env_, cls, sink);
    }
    rule_end_[r] = static_cast<int>(matches_.size());
  }
  drop_twin_matches();
  stats.matches += static_cast<long long>(matches_.size());
  scored_.clear();
  zone_buf_.clear();
  for (const Match& mt : matches_) score(mt, cls, scored_, stats);
  auto sort_order = [&] {
    order_.resize(scored_.size());
    for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int i, int j) { return scored_[i].cand.score < scored_[j].cand.score; });
  };
  sort_order();
  // Rejections of this base face in earlier classes: the same match gives
  // the same zone and tets (points do not move), so while its blocker is in
  // the front it is blocked again.
  if (static_cast<int>(cache_.size()) <= face) cache_.resize(static_cast<size_t>(face) + 1);
  Cache& cache = cache_[static_cast<size_t>(face)];
  const FrontFace& bf = front_.face(face);
  // Dropped lists give their storage back (swap, not clear): a slot's
  // capacity would otherwise stay at the largest list any of its faces had.
  if (cache.base != bf.v) {
    cache.base = bf.v;
    std::vector<Index>().swap(cache.rec);
  }
  {
    bool all_known = !cache.rec.empty();
    for (size_t r = 0; r < cache.rec.size() && all_known;
         r += kRecHead + static_cast<size_t>(cache.rec[r] & kRecCount))
      all_known = blocker_holds(cache.rec, r);
    if (all_known) ++stats.blocked_retries;
  }
  auto forget = [&] {  // the face is done with (a slot may be reused later)
    cache.base = {-1, -1, -1};
    std::vector<Index>().swap(cache.rec);
  };
  Index key[rules::kMaxPoints];
  constexpr size_t kNone = static_cast<size_t>(-1);
  for (int i : order_) {
    const Scored& sc = scored_[i];
    // A match that maps the rule's base to local points 0, 1, 2 (the base
    // face, gathered first) keeps only its other points.
    const int* ep = sc.match.env_point;
    const int skip = sc.match.npoints >= 3 && ep[0] == 0 && ep[1] == 1 && ep[2] == 2 ? 3 : 0;
    const int n = sc.match.npoints - skip;
    const Index head = static_cast<Index>(sc.cand.rule << 6 | (skip ? kRecBased : 0) | n);
    for (int p = 0; p < n; ++p) key[p] = env_global_[ep[skip + p]];
    // The record of this key, or npos.
    size_t at = kNone;
    for (size_t r = 0; r < cache.rec.size(); r += kRecHead + static_cast<size_t>(cache.rec[r] & kRecCount))
      if (cache.rec[r] == head && std::equal(key, key + n, cache.rec.begin() + static_cast<long>(r) + kRecHead)) {
        at = r;
        break;
      }
    if (at != kNone) {
      if (blocker_holds(cache.rec, at)) {
        ++stats.cached_rejects;
        continue;
      }
    }
    if (debug_on())
      std::fprintf(stderr, "face %d cls %d: %s score %.3f q %.3f\n", face, cls,
                   set_->rules[sc.cand.rule].name, sc.cand.score, sc.cand.min_quality);
    place_zone(scored_[static_cast<size_t>(i)]);
    if (validate(sc, stats)) {
      out = sc.cand;
      forget();
      return true;
    }
    if (blocker_ != kUnknown) {
      std::array<Index, 3> bv{};
      if (blocker_ >= 0) bv = front_.face(blocker_).v;
      if (at == kNone) {
        at = cache.rec.size();
        cache.rec.resize(at + kRecHead + static_cast<size_t>(n));
        cache.rec[at] = head;
        std::copy(key, key + n, cache.rec.begin() + static_cast<long>(at) + kRecHead);
      }
      cache.rec[at + 1] = blocker_;
      std::copy(bv.begin(), bv.end(), cache.rec.begin() + static_cast<long>(at) + 2);
    }
  }
  if (cls < opt_.fallback_class) return false;
  scored_.clear();
  zone_buf_.clear();
  fallback(cls, scored_);
  sort_order();
  for (int i : order_)
    if (validate(scored_[i], stats)) {
      out = scored_[i].cand;
      ++stats.fallbacks;
      forget();
      return true;
    }
  return false;
}

}  // namespace mg::front3d
