#include "front3d/cavity_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <utility>

#include "front3d/cavity_table.h"
#include "front3d/free_zone3d.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"

namespace mg::front3d {
namespace {

struct Apex {
  bool is_new;
  Index v;
  Vec3 x;
  double q;
};

// Smallest radius ratio of the cone, or -1 if a cone tet is not positive.
double cone_quality(const Mesh& m, const std::vector<std::array<Index, 3>>& faces, const Apex& a) {
  double q = 1e300;
  for (const auto& f : faces) {
    if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) continue;
    if (pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                       a.x.data()) <= 0)
      return -1;
    q = std::min(q, tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x));
  }
  return q;
}

bool clear_of_others(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, const Apex& a) {
  if (others.empty()) return true;
  std::set<Index> others_pts;
  for (const auto& f : others) others_pts.insert(f.begin(), f.end());
  for (const auto& f : faces) {
    if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) continue;
    std::vector<double> xyz;
    for (Index v : f) xyz.insert(xyz.end(), m.point(v).begin(), m.point(v).end());
    xyz.insert(xyz.end(), a.x.begin(), a.x.end());
    const int facets[12] = {0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3};  // outward
    const geom::ConvexHull tet(xyz, facets);
    for (Index p : others_pts) {
      if (p == f[0] || p == f[1] || p == f[2] || (!a.is_new && p == a.v)) continue;
      if (point_blocks(m.point(p).data(), tet)) return false;
    }
    for (const auto& o : others)
      if (triangle_blocks(m.point(o[0]).data(), m.point(o[1]).data(), m.point(o[2]).data(), tet))
        return false;
  }
  return true;
}

// Apex candidates for a component: each vertex, the vertex centroid, half
// way from the centroid to each vertex, and over each face's centroid along
// its (inward) normal at 0.3 and 0.6 of its size.
std::vector<Apex> apex_candidates(const Mesh& m, const std::vector<std::array<Index, 3>>& faces) {
  std::set<Index> verts;
  for (const auto& f : faces) verts.insert(f.begin(), f.end());
  std::vector<Apex> cand;
  Vec3 c{0, 0, 0};
  for (Index v : verts) {
    cand.push_back({false, v, m.point(v), 0});
    for (int k = 0; k < 3; ++k) c[k] += m.point(v)[k] / static_cast<double>(verts.size());
  }
  cand.push_back({true, -1, c, 0});
  for (Index v : verts) {
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = 0.5 * (c[k] + m.point(v)[k]);
    cand.push_back({true, -1, x, 0});
  }
  for (const auto& f : faces) {
    const Vec3 &a = m.point(f[0]), &b = m.point(f[1]), &d = m.point(f[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(nl > 0)) continue;
    const double size = std::sqrt(nl);  // ~ edge length
    for (double t : {0.3, 0.6}) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = (a[k] + b[k] + d[k]) / 3 + t * size * n[k] / nl;
      cand.push_back({true, -1, x, 0});
    }
  }
  return cand;
}

}  // namespace

CavityFill star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, double min_quality) {
  CavityFill out;
  if (faces.size() < 4) return out;
  std::vector<Apex> cand = apex_candidates(m, faces);
  std::vector<Apex> good;
  for (Apex& a : cand) {
    a.q = cone_quality(m, faces, a);
    if (a.q >= min_quality && a.q > 0) good.push_back(a);
  }
  std::sort(good.begin(), good.end(), [](const Apex& x, const Apex& y) { return x.q > y.q; });
  for (const Apex& a : good)
    if (clear_of_others(m, faces, others, a)) {
      out.ok = true;
      out.new_point = a.is_new;
      out.apex = a.v;
      out.x = a.x;
      out.min_quality = a.q;
      return out;
    }
  return out;
}

}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// The inward faces of a positive tet (a,b,c,d): normals point into it.
constexpr int kInward[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};

std::array<Index, 3> sorted3(const std::array<Index, 3>& f) {
  std::array<Index, 3> s = f;
  std::sort(s.begin(), s.end());
  return s;
}

bool by_key(const CavityFace& a, const CavityFace& b) { return key_less(a.key, b.key); }

// A cavity face's cone tet quality (CavityFace::q): the apex and the face
// do not change while it stays, so a round evaluates only new faces.
constexpr double kOff = 1e300;  // a face through the apex
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// A small set of tet ids, cleared in the time of its size: open addressing
// over a table sized to what it holds (a flag per tet of the mesh cost a
// clear of the whole table whenever a fill met a tet id beyond it: at ~1M
// tets most of a fill's time, the rest phase of a split domain).
class TetMarks {
 public:
  void clear() {
    for (size_t i : used_) slots_[i] = -1;
    used_.clear();
  }
  bool has(int t) const {
    if (used_.empty()) return false;
    for (size_t i = home(t);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == t) return true;
      if (slots_[i] < 0) return false;
    }
  }
  // True if t was not in the set.
  bool add(int t) {
    if (2 * (used_.size() + 1) > slots_.size()) rehash(2 * slots_.size());
    size_t i = home(t);
    for (; slots_[i] >= 0; i = (i + 1) & (slots_.size() - 1))
      if (slots_[i] == t) return false;
    slots_[i] = t;
    used_.push_back(i);
    return true;
  }

 private:
  size_t home(int t) const {
    return static_cast<size_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) * 0x9E3779B97F4A7C15ull) >>
                               32) &
           (slots_.size() - 1);
  }
  void rehash(size_t n) {
    std::vector<int> old;
    for (size_t i : used_) old.push_back(slots_[i]);
    slots_.assign(n, -1);
    used_.clear();
    for (int t : old) add(t);
  }
  std::vector<int> slots_ = std::vector<int>(64, -1);
  std::vector<size_t> used_;
};

// The meshed tets behind an oriented face (their fourth vertex on its
// negative side; one in a valid mesh), in tets_with's order, found once per
// fill: the mesh does not change while the apexes are tried, and their
// cavities share most faces (the walks through the tets at a point were a
// tenth of the two-domain models' time).
class BehindTets {
 public:
  BehindTets(const Mesh& m, const GrowSource& src) : m_(m), src_(src), slots_(256) {}
  // The last of them not in `gone`, -1 if none: the tet a growth removes
  // behind f (as the walk through the tets at f's first point finds it).
  int last_not_in(const std::array<Index, 3>& f, const TetMarks& gone) {
    const Slot& s = find(f);
    for (std::uint32_t i = s.first + s.count; i != s.first; --i)
      if (!gone.has(pool_[i - 1])) return pool_[i - 1];
    return -1;
  }
  long long lookups = 0;  // distinct faces looked up

 private:
  // Open addressing on f rotated to its smallest vertex (the orientation
  // stays), at most half full.
  struct Slot {
    std::array<Index, 3> key{-1, -1, -1};
    std::uint32_t first = 0, count = 0;
  };
  const Slot& find(const std::array<Index, 3>& f) {
    const int r = f[0] < f[1] ? (f[0] < f[2] ? 0 : 2) : (f[1] < f[2] ? 1 : 2);
    const std::array<Index, 3> key = {f[r], f[(r + 1) % 3], f[(r + 2) % 3]};
    const size_t mask = slots_.size() - 1;
    size_t i = hash3(key) & mask;
    for (; slots_[i].key[0] >= 0; i = (i + 1) & mask)
      if (slots_[i].key[0] == key[0] && slots_[i].key[1] == key[1] && slots_[i].key[2] == key[2])
        return slots_[i];
    if (2 * (used_ + 1) > slots_.size()) {
      std::vector<Slot> old = std::move(slots_);
      slots_.assign(2 * old.size(), Slot{});
      for (const Slot& o : old)
        if (o.key[0] >= 0) {
          size_t j = hash3(o.key) & (slots_.size() - 1);
          while (slots_[j].key[0] >= 0) j = (j + 1) & (slots_.size() - 1);
          slots_[j] = o;
        }
      return find(f);
    }
    ++used_;
    ++lookups;
    Slot& s = slots_[i];
    s.key = key;
    s.first = static_cast<std::uint32_t>(pool_.size());
    with_.clear();
    src_.tets_with(f[0], f[1], f[2], with_);
    for (int t : with_) {
      const auto v = src_.tet(t);
      Index d = -1;
      for (Index w : v)
        if (w != f[0] && w != f[1] && w != f[2]) d = w;
      if (d >= 0 && pred::orient3d(m_.point(f[0]).data(), m_.point(f[1]).data(), m_.point(f[2]).data(),
                                   m_.point(d).data()) < 0)
        pool_.push_back(t);
    }
    s.count = static_cast<std::uint32_t>(pool_.size()) - s.first;
    return s;
  }
  const Mesh& m_;
  const GrowSource& src_;
  std::vector<Slot> slots_;
  size_t used_ = 0;
  std::vector<int> pool_, with_;
};

// The distinct tets behind the faces `bad` (none in `gone`), or -1 if a face
// has none. A round of the growth removes exactly these (a bad face absorbed
// by a tet removed before it in the round has that tet behind it).
long long behind_count(BehindTets& behind, const std::vector<std::array<Index, 3>>& bad,
                       const TetMarks& gone, TetMarks& seen) {
  seen.clear();
  long long n = 0;
  for (const auto& f : bad) {
    const int t = behind.last_not_in(f, gone);
    if (t < 0) return -1;
    n += seen.add(t);
  }
  return n;
}

// How a growth ended. kNeedsMore: it needs more tets than the budget, a
// bad face has no meshed tet behind it (a surface face), or a removed tet
// has another component's front face; each of these also stops the growth
// of the same apex at any higher floor (its cavity contains this one's,
// round by round: a face bad here is bad there or already inside it), so a
// growth at the lowest floor bounds the others (grow_star_fill). kOdd: no
// face off the apex, or an inconsistent orientation (no bound follows).
enum class Grown { kDone, kNeedsMore, kOdd };

// Grows the cavity until apex a sees every face with quality >= qmin. The
// budget is checked from the tets behind a round's bad faces before the
// round changes the cavity. `bad` holds the faces of the first round (the
// caller evaluated it); `stats` counts the tets removed.
Grown grow(const Mesh& m, CavityTable& cav, std::vector<int>& removed, const Apex& a,
          const GrowSource& src, BehindTets& behind, double qmin, size_t max_removed, double* worst,
          std::vector<std::array<Index, 3>> bad, TetMarks& gone, TetMarks& seen, FillStats& stats) {
  ++stats.growths;
  gone.clear();  // the tets removed
  // The keys of the faces a round added: after a round every bad face is
  // gone (its tet removed), so only these can be bad, and only they are
  // evaluated (a scan of the whole cavity per round made the growth
  // quadratic in the tets it absorbs). In key order, as before.
  std::vector<std::array<Index, 3>> fresh;
  for (bool first = true;; first = false) {
    if (!first) {
      bad.clear();
      std::sort(fresh.begin(), fresh.end(), key_less);
      fresh.erase(std::unique(fresh.begin(), fresh.end(), same_key), fresh.end());
      for (const auto& key : fresh) {
        CavityFace* e = cav.find(key);
        if (!e || !std::isnan(e->q)) continue;  // cancelled again
        const auto& f = e->f;
        if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) {
          e->q = kOff;
          continue;
        }
        const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(),
                                        m.point(f[2]).data(), a.x.data()) > 0;
        e->q = pos ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1;
        if (!(e->q >= qmin)) bad.push_back(f);
      }
      fresh.clear();
    }
    if (bad.empty()) {
      double q_all = 1e300;
      cav.for_each([&](const CavityFace& e) {
        if (e.q != kOff) q_all = std::min(q_all, e.q);
      });
      *worst = q_all;
      return q_all < 1e300 ? Grown::kDone : Grown::kOdd;
    }
    const long long n = behind_count(behind, bad, gone, seen);
    if (n < 0 || removed.size() + static_cast<size_t>(n) > max_removed) return Grown::kNeedsMore;
    for (const auto& f : bad) {
      if (!cav.find(sorted3(f))) continue;  // absorbed by a tet removed this round
      const int t = behind.last_not_in(f, gone);
      gone.add(t);
      removed.push_back(t);
      ++stats.grown_tets;
      const auto v = src.tet(t);
      for (const auto& tf : kInward) {
        const std::array<Index, 3> g = {v[tf[0]], v[tf[1]], v[tf[2]]};
        const auto key = sorted3(g);
        if (CavityFace* e = cav.find(key)) {
          // Must be the reverse (the face between cavity and tet).
          const auto& h = e->f;
          const bool same = (h[0] == g[0] && h[1] == g[1] && h[2] == g[2]) ||
                            (h[0] == g[1] && h[1] == g[2] && h[2] == g[0]) ||
                            (h[0] == g[2] && h[1] == g[0] && h[2] == g[1]);
          if (same) return Grown::kOdd;
          cav.erase(e);
        } else {
          if (src.other_front_face(g[0], g[1], g[2])) return Grown::kNeedsMore;
          cav.insert(CavityFace{key, g, kUnknown});
          fresh.push_back(key);
        }
      }
    }
  }
}

}  // namespace

std::vector<FillApex> fill_apexes(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                                  const std::vector<Vec3>& extra) {
  std::vector<FillApex> out;
  for (const Apex& a : apex_candidates(m, comp)) out.push_back({a.is_new, a.v, a.x});
  for (const Vec3& x : extra) out.push_back({true, -1, x});
  return out;
}

GrownFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                         const std::vector<Vec3>& extra, const GrowSource& src,
                         double min_quality, size_t max_removed) {
  return grow_star_fill(m, comp, extra, src, std::vector<double>{min_quality}, max_removed).fill;
}

TieredFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                          const std::vector<Vec3>& extra, const GrowSource& src,
                          const std::vector<double>& tiers, size_t max_removed) {
  TieredFill out;
  const int nt = static_cast<int>(tiers.size());
  if (comp.size() < 4 || nt == 0) return out;
  // The component's faces in key order: the order in which the growth
  // takes the bad faces and the star's faces are listed.
  std::vector<CavityFace> start;
  for (const auto& f : comp) start.push_back({sorted3(f), f, kUnknown});
  std::stable_sort(start.begin(), start.end(), by_key);  // the first of a key stays, as in a map
  start.erase(std::unique(start.begin(), start.end(),
                          [](const CavityFace& a, const CavityFace& b) { return same_key(a.key, b.key); }),
              start.end());
  std::vector<Apex> cand = apex_candidates(m, comp);
  for (const Vec3& x : extra) cand.push_back({true, -1, x, 0});
  std::vector<GrownFill> best(static_cast<size_t>(nt));
  CavityTable cav;
  BehindTets behind(m, src);
  std::vector<std::array<Index, 3>> bad;
  std::vector<double> qv;  // round one: the cone tet's quality per face, -1 not positive
  std::vector<char> off;   // the face is through the apex
  std::vector<signed char> sign;  // round one's orientation per face: 1, -1, 0 through the apex
  std::vector<char> fail(static_cast<size_t>(nt));
  std::vector<size_t> nbad(static_cast<size_t>(nt));  // round one's bad faces per tier
  TetMarks none, gone, seen;  // none: always empty
  for (const Apex& a : cand) {
    ++out.stats.apexes;
    // The tiers are independent runs on the same component and apexes, so
    // the cone over the component (round one) is evaluated once for all.
    // Only tiers up to the first that has a fill matter (the answer is the
    // first tier with one). In a tier, only an apex removing no more tets
    // than its best so far (the budget) can win (fewest removed, then the
    // best worst tet), and a growth fails as soon as it is known to need
    // more: the cone has more than 4 x budget bad faces (a removed tet takes
    // at most its four faces out of the cavity), or a round more tets
    // behind its bad faces than the budget leaves. With a budget of 0 the
    // cone must be good and beat the best's worst tet, so the first face
    // that is not settles it. When every live tier has failed round one
    // stops. Round one runs on the component itself: most apexes fail
    // there or need no growth, and then the cavity is not copied. The
    // result is the one of growing every apex in full, tier after tier (the
    // thin walls and two-domain models of the random sweep spent most of
    // their time here; CavityFill's test compares it with that).
    int live = nt;
    for (int t = 0; t < nt; ++t)
      if (best[static_cast<size_t>(t)].ok) {
        live = t + 1;
        break;
      }
    auto budget = [&](int t) { return best[t].ok ? best[t].removed.size() : max_removed; };
    std::fill(fail.begin(), fail.end(), 0);
    std::fill(nbad.begin(), nbad.end(), 0);
    int failed = 0;
    qv.clear();
    off.clear();
    // A face bad at the lowest live floor is bad at all of them, and round
    // one of each growth removes the tet behind it: a face with none, or
    // more such tets than the largest live budget, and no tier can close.
    const int low = live - 1;
    size_t top = 0;
    for (int t = 0; t < live; ++t) top = std::max(top, budget(t));
    // The signs first, without a radius ratio: a face the apex does not see
    // strictly is bad at every floor, so the tets behind such faces alone
    // bound the growth (the test below on a subset of its bad faces: the
    // same apexes end, sooner). On a large stuck component most apexes end
    // here: Netgen's tutorial revolution at h 0.2 spent 21 of its 23 s of
    // front in 104 failing calls on components of 700-1300 faces; this
    // takes 16 % off its CPU, the mesh the same.
    seen.clear();
    size_t behind_low = 0;
    bool hopeless = false;
    sign.resize(start.size());
    for (size_t k = 0; k < start.size(); ++k) {
      const auto& f = start[k].f;
      if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) {
        sign[k] = 0;
        continue;
      }
      ++out.stats.cone_tets;
      const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                                      a.x.data()) > 0;
      sign[k] = pos ? 1 : -1;
      if (pos) continue;
      const int bt = behind.last_not_in(f, none);
      if (bt < 0 || (behind_low += seen.add(bt)) > top) {
        hopeless = true;
        break;
      }
    }
    if (hopeless) continue;
    seen.clear();
    behind_low = 0;
    for (size_t k = 0; k < start.size(); ++k) {
      const auto& f = start[k].f;
      if (sign[k] == 0) {
        qv.push_back(0);
        off.push_back(1);
        continue;
      }
      const double q = sign[k] > 0 ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1;
      qv.push_back(q);
      off.push_back(0);
      if (!(q >= tiers[low])) {
        const int bt = behind.last_not_in(f, none);
        if (bt < 0 || (behind_low += seen.add(bt)) > top) {
          hopeless = true;
          break;
        }
      }
      for (int t = 0; t < live; ++t) {
        if (fail[t]) continue;
        const GrownFill& b = best[static_cast<size_t>(t)];
        const size_t bud = budget(t);
        if (!(q >= tiers[t]) ? ++nbad[static_cast<size_t>(t)] > 4 * bud : (bud == 0 && b.ok && q <= b.min_quality))
          fail[t] = 1, ++failed;
      }
      if (failed == live) break;
    }
    if (hopeless || failed == live) continue;
    // One tier's run for this apex with budget bud: the tets it removes,
    // its worst tet and (if it grew) the grown cavity in `cav`.
    struct Run {
      Grown how = Grown::kOdd;
      bool grew = false;
      std::vector<int> removed;
      double worst = 1e300;
    };
    auto run = [&](int t, size_t bud) {
      Run r;
      bad.clear();
      for (size_t k = 0; k < start.size(); ++k) {
        if (off[k]) continue;
        if (!(qv[k] >= tiers[t])) bad.push_back(start[k].f);
        else r.worst = std::min(r.worst, qv[k]);
      }
      if (bad.empty()) {
        r.how = r.worst < 1e300 ? Grown::kDone : Grown::kOdd;  // kOdd: no face off the apex
        return r;
      }
      r.how = Grown::kNeedsMore;
      if (bud == 0) return r;
      const long long n = behind_count(behind, bad, none, seen);  // round one, before the copy
      if (n < 0 || static_cast<size_t>(n) > bud) return r;
      cav.clear();
      for (size_t k = 0; k < start.size(); ++k) cav.insert({start[k].key, start[k].f, off[k] ? kOff : qv[k]});
      r.grew = true;
      r.how = grow(m, cav, r.removed, a, src, behind, tiers[t], bud, &r.worst, bad, gone, seen, out.stats);
      return r;
    };
    // The lowest live floor first, with the largest budget of the live
    // tiers: a growth there that needs more than that stops every live
    // tier of this apex, and the tets it removes bound theirs from below
    // (Grown). Its run is that tier's own when within its budget.
    top = 0;
    for (int t = 0; t < live; ++t)
      if (!fail[t]) top = std::max(top, budget(t));
    // The faces of a run's cavity in key order (the star's faces).
    auto cavity_faces = [&](const Run& r) {
      std::vector<std::array<Index, 3>> faces;
      if (r.grew) {
        std::vector<CavityFace> grown;
        cav.for_each([&](const CavityFace& e) { grown.push_back(e); });
        std::sort(grown.begin(), grown.end(), by_key);
        for (const CavityFace& e : grown) faces.push_back(e.f);
      } else {
        for (const CavityFace& e : start) faces.push_back(e.f);
      }
      return faces;
    };
    Run probe = run(low, top);
    if (probe.how == Grown::kNeedsMore) continue;
    std::vector<std::array<Index, 3>> probe_faces;  // kept: another tier's run reuses cav
    if (probe.how == Grown::kDone && !fail[low] && probe.removed.size() <= budget(low))
      probe_faces = cavity_faces(probe);
    for (int t = 0; t < live; ++t) {
      if (fail[t]) continue;
      GrownFill& b = best[static_cast<size_t>(t)];
      const size_t bud = budget(t);
      if (probe.how == Grown::kDone && probe.removed.size() > bud) continue;
      const bool reuse = t == low && probe.how == Grown::kDone;
      Run r = reuse ? std::move(probe) : run(t, bud);
      if (r.how != Grown::kDone) continue;
      if (b.ok && (r.removed.size() > b.removed.size() ||
                   (r.removed.size() == b.removed.size() && r.worst <= b.min_quality)))
        continue;
      std::vector<std::array<Index, 3>> faces = reuse ? std::move(probe_faces) : cavity_faces(r);
      std::vector<int>& removed = r.removed;
      const double worst = r.worst;
      double lo[3] = {a.x[0], a.x[1], a.x[2]}, hi[3] = {a.x[0], a.x[1], a.x[2]};
      for (const auto& f : faces)
        for (Index v : f)
          for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], m.point(v)[k]);
            hi[k] = std::max(hi[k], m.point(v)[k]);
          }
      std::vector<std::array<Index, 3>> others;
      src.others_in_box(lo, hi, others);
      if (!clear_of_others(m, faces, others, a)) continue;
      b.ok = true;
      b.new_point = a.is_new;
      b.apex = a.v;
      b.x = a.x;
      b.removed = std::move(removed);
      b.faces = std::move(faces);
      b.min_quality = worst;
      break;  // the tiers after t no longer matter for this apex's successors
    }
  }
  out.stats.behind_lookups = behind.lookups;
  for (int t = 0; t < nt; ++t)
    if (best[static_cast<size_t>(t)].ok) {
      out.fill = std::move(best[static_cast<size_t>(t)]);
      out.tier = t;
      return out;
    }
  return out;
}

}  // namespace mg::front3d
