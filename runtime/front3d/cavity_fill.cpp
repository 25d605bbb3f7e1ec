#include "front3d/cavity_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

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

// The cavity boundary as oriented faces keyed by their sorted triple.
// Each face carries its cone tet's quality once evaluated (the apex and the
// face do not change while it stays, so a round evaluates only new faces):
// -1 not positive, kOff a face through the apex, NaN not yet evaluated.
struct CavityFace {
  std::array<Index, 3> f;
  double q;
};
using Cavity = std::map<std::array<Index, 3>, CavityFace>;
constexpr double kOff = 1e300;
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// Grows the cavity until apex a sees every face with quality >= qmin.
// False if a face that must go has no meshed tet behind it, or the budget
// is exceeded.
// `bad` holds the faces of the first round (the caller evaluated it).
bool grow(const Mesh& m, Cavity& cav, std::vector<int>& removed, const Apex& a,
          const GrowSource& src, double qmin, size_t max_removed, double* worst,
          std::vector<std::array<Index, 3>> bad) {
  std::set<int> gone;
  std::vector<int> with;
  std::vector<std::array<Index, 3>> fresh;  // keys the round added
  std::vector<int> behind_of, distinct;     // per bad face the tet behind it
  for (bool first = true;; first = false) {
    if (!first) {
      // After a round every bad face is gone (its tet removed), so only the
      // faces it added can be bad: those still in the cavity, in key order
      // (as a scan of the cavity meets them).
      bad.clear();
      std::sort(fresh.begin(), fresh.end());
      fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
      for (const auto& fk : fresh) {
        auto it = cav.find(fk);
        if (it == cav.end()) continue;
        CavityFace& e = it->second;
        if (!std::isnan(e.q)) continue;
        const auto& f = e.f;
        if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) {
          e.q = kOff;
          continue;
        }
        const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(),
                                        m.point(f[2]).data(), a.x.data()) > 0;
        e.q = pos ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1;
        if (!(e.q >= qmin)) bad.push_back(f);
      }
      fresh.clear();
    }
    if (bad.empty()) {
      double q_all = 1e300;
      for (const auto& [key, e] : cav)
        if (e.q != kOff) q_all = std::min(q_all, e.q);
      *worst = q_all;
      return q_all < 1e300;
    }
    // The round removes exactly the tets behind its bad faces (a face whose
    // tet another face took is absorbed with it); a bad face with none
    // behind can never leave. Both are settled before the cavity changes.
    behind_of.clear();
    for (const auto& f : bad) {
      with.clear();
      src.tets_with(f[0], f[1], f[2], with);
      int behind = -1;
      for (int t : with) {
        if (gone.count(t)) continue;
        const auto v = src.tet(t);
        Index d = -1;
        for (Index w : v)
          if (w != f[0] && w != f[1] && w != f[2]) d = w;
        if (d >= 0 && pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(),
                                     m.point(f[2]).data(), m.point(d).data()) < 0)
          behind = t;
      }
      if (behind < 0) return false;
      behind_of.push_back(behind);
    }
    distinct = behind_of;
    std::sort(distinct.begin(), distinct.end());
    if (removed.size() + static_cast<size_t>(std::unique(distinct.begin(), distinct.end()) - distinct.begin()) >
        max_removed)
      return false;
    for (size_t b = 0; b < bad.size(); ++b) {
      const auto& f = bad[b];
      if (!cav.count(sorted3(f))) continue;  // absorbed by a tet removed this round
      const int behind = behind_of[b];
      if (removed.size() >= max_removed) return false;
      gone.insert(behind);
      removed.push_back(behind);
      const auto v = src.tet(behind);
      for (const auto& tf : kInward) {
        const std::array<Index, 3> g = {v[tf[0]], v[tf[1]], v[tf[2]]};
        const auto key = sorted3(g);
        auto it = cav.find(key);
        if (it != cav.end()) {
          // Must be the reverse (the face between cavity and tet).
          const auto& h = it->second.f;
          const bool same = (h[0] == g[0] && h[1] == g[1] && h[2] == g[2]) ||
                            (h[0] == g[1] && h[1] == g[2] && h[2] == g[0]) ||
                            (h[0] == g[2] && h[1] == g[0] && h[2] == g[1]);
          if (same) return false;
          cav.erase(it);
        } else {
          if (src.other_front_face(g[0], g[1], g[2])) return false;
          cav.emplace(key, CavityFace{g, kUnknown});
          fresh.push_back(key);
        }
      }
    }
  }
}

}  // namespace

GrownFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                         const std::vector<Vec3>& extra, const GrowSource& src,
                         double min_quality, size_t max_removed) {
  return grow_star_fill(m, comp, extra, src, std::vector<double>{min_quality}, max_removed).fill;
}

TieredFill grow_star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& comp,
                          const std::vector<Vec3>& extra, const GrowSource& src,
                          const std::vector<double>& tiers, size_t max_removed) {
  // The answer is that of growing every apex in full, tier after tier: in
  // the first tier where some apex closes the component, the one removing
  // fewest tets, then with the best worst tet, then the first in candidate
  // order. It is found by branch and bound (the thin walls of the random
  // sweep spent most of their time growing apexes that could not win):
  // round one of the growth removes exactly the distinct tets behind the
  // faces its apex sees badly, a lower bound on all it removes; the apexes
  // are grown in the order of that bound, each within the budget of the
  // best so far, until the bound passes it. A bad face with no tet behind
  // (a surface face; a sheet's) can never leave the cavity: the apex fails.
  TieredFill out;
  const int nt = static_cast<int>(tiers.size());
  if (comp.size() < 4 || nt == 0) return out;
  Cavity start;
  for (const auto& f : comp) start.emplace(sorted3(f), CavityFace{f, kUnknown});
  std::vector<Apex> cand = apex_candidates(m, comp);
  for (const Vec3& x : extra) cand.push_back({true, -1, x, 0});
  const size_t nf = start.size(), na = cand.size();

  // The tet behind each face of the component, as grow() finds it, by a
  // local number (-1: none).
  std::vector<int> behind(nf, -1);
  int nlocal = 0;
  {
    std::vector<int> with, ids;
    std::map<int, int> local;
    size_t k = 0;
    for (const auto& [key, e] : start) {
      const auto& f = e.f;
      with.clear();
      src.tets_with(f[0], f[1], f[2], with);
      int t_behind = -1;
      for (int t : with) {
        const auto v = src.tet(t);
        Index d = -1;
        for (Index w : v)
          if (w != f[0] && w != f[1] && w != f[2]) d = w;
        if (d >= 0 && pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                                     m.point(d).data()) < 0)
          t_behind = t;
      }
      if (t_behind >= 0) behind[k] = local.emplace(t_behind, nlocal).first->second, nlocal = static_cast<int>(local.size());
      ++k;
    }
  }

  // Round one of every apex: its lower bound per tier (kNone: it fails).
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  std::vector<size_t> bound(na * static_cast<size_t>(nt), kNone);
  {
    std::vector<int> stamp(static_cast<size_t>(nlocal) * static_cast<size_t>(nt), -1);
    std::vector<size_t> count(static_cast<size_t>(nt));
    std::vector<char> dead(static_cast<size_t>(nt));
    for (size_t i = 0; i < na; ++i) {
      const Apex& a = cand[i];
      std::fill(count.begin(), count.end(), 0);
      std::fill(dead.begin(), dead.end(), 0);
      int ndead = 0;
      bool any = false;  // a face not through the apex
      size_t k = 0;
      for (const auto& [key, e] : start) {
        const size_t fk = k++;
        const auto& f = e.f;
        if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) continue;
        any = true;
        const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(),
                                        m.point(f[2]).data(), a.x.data()) > 0;
        const double q = pos ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1;
        for (int t = 0; t < nt; ++t) {
          if (dead[t] || q >= tiers[t]) continue;
          const int l = behind[fk];
          if (l < 0) {
            dead[t] = 1, ++ndead;
            continue;
          }
          int& s = stamp[static_cast<size_t>(l) * static_cast<size_t>(nt) + static_cast<size_t>(t)];
          if (s == static_cast<int>(i)) continue;
          s = static_cast<int>(i);
          if (++count[t] > max_removed) dead[t] = 1, ++ndead;
        }
        if (ndead == nt) break;
      }
      if (!any) continue;
      for (int t = 0; t < nt; ++t)
        if (!dead[t]) bound[i * static_cast<size_t>(nt) + static_cast<size_t>(t)] = count[t];
    }
  }

  Cavity cav;
  std::vector<std::array<Index, 3>> bad;
  std::vector<double> qv;  // round one: the cone tet's quality per face, -1 not positive
  std::vector<char> off;   // the face is through the apex
  std::vector<size_t> order;
  for (int t = 0; t < nt; ++t) {
    order.clear();
    for (size_t i = 0; i < na; ++i)
      if (bound[i * static_cast<size_t>(nt) + static_cast<size_t>(t)] != kNone) order.push_back(i);
    auto lb = [&](size_t i) { return bound[i * static_cast<size_t>(nt) + static_cast<size_t>(t)]; };
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return lb(x) < lb(y); });
    GrownFill b;
    size_t b_index = 0;
    for (size_t i : order) {
      if (b.ok && lb(i) > b.removed.size()) break;
      const Apex& a = cand[i];
      const size_t bud = b.ok ? b.removed.size() : max_removed;
      qv.clear();
      off.clear();
      for (const auto& [key, e] : start) {
        const auto& f = e.f;
        if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) {
          qv.push_back(0);
          off.push_back(1);
          continue;
        }
        const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(),
                                        m.point(f[2]).data(), a.x.data()) > 0;
        qv.push_back(pos ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1);
        off.push_back(0);
      }
      std::vector<int> removed;
      double worst = 1e300;
      bool need_growth = false;
      bad.clear();
      size_t k = 0;
      for (const auto& [key, e] : start) {
        const size_t fk = k++;
        if (off[fk]) continue;
        if (!(qv[fk] >= tiers[t])) need_growth = true, bad.push_back(e.f);
        else worst = std::min(worst, qv[fk]);
      }
      // With no growth left in the budget the cone must beat the best's
      // worst tet (or tie it from an earlier candidate).
      if (b.ok && bud == 0 && !(worst > b.min_quality || (worst == b.min_quality && i < b_index))) continue;
      const Cavity* done = &start;
      if (need_growth) {
        if (bud == 0) continue;
        cav = start;
        k = 0;
        for (auto& [key, e] : cav) {
          const size_t fk = k++;
          e.q = off[fk] ? kOff : qv[fk];
        }
        if (!grow(m, cav, removed, a, src, tiers[t], bud, &worst, bad)) continue;
        done = &cav;
      } else if (!(worst < 1e300)) {
        continue;  // no face off the apex
      }
      if (b.ok && (removed.size() > b.removed.size() ||
                   (removed.size() == b.removed.size() &&
                    !(worst > b.min_quality || (worst == b.min_quality && i < b_index)))))
        continue;
      std::vector<std::array<Index, 3>> faces;
      double lo[3] = {a.x[0], a.x[1], a.x[2]}, hi[3] = {a.x[0], a.x[1], a.x[2]};
      for (const auto& [key, e] : *done) {
        const auto& f = e.f;
        faces.push_back(f);
        for (Index v : f)
          for (int d = 0; d < 3; ++d) {
            lo[d] = std::min(lo[d], m.point(v)[d]);
            hi[d] = std::max(hi[d], m.point(v)[d]);
          }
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
      b_index = i;
    }
    if (b.ok) {
      out.fill = std::move(b);
      out.tier = t;
      return out;
    }
  }
  return out;
}

}  // namespace mg::front3d
