#include "front3d/rule_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mg::front3d {
namespace {

using rules::Rule;

// Rules a and b place the same things: the same points, front topology,
// new points, tets and zone parts, with the same displacements. (Tolerances
// and penalties may differ: they decide whether and how well a rule
// matches, not what it places.)
bool same_placement(const Rule& a, const Rule& b) {
  const int d = a.dim;
  auto eq = [](const auto* x, const auto* y, int n) { return n == 0 || std::equal(x, x + n, y); };
  if (a.dim != b.dim || a.npoints != b.npoints || a.nfront != b.nfront || a.nnew != b.nnew ||
      a.nnewfront != b.nnewfront || a.nelems != b.nelems || a.nzones != b.nzones ||
      a.ncorners() != b.ncorners())
    return false;
  const int np = a.npoints * d, nc = a.ncorners() * d, nn = a.nnew * d;
  return eq(a.ref, b.ref, np) && eq(a.front, b.front, a.nfront * d) &&
         eq(a.front_deleted, b.front_deleted, a.nfront) && eq(a.new_ref, b.new_ref, nn) &&
         eq(a.new_disp, b.new_disp, nn * np) && eq(a.newfront, b.newfront, a.nnewfront * d) &&
         eq(a.elems, b.elems, a.nelems * (d + 1)) && eq(a.zone_first, b.zone_first, a.nzones + 1) &&
         eq(a.zone_ref, b.zone_ref, nc) && eq(a.zone_disp, b.zone_disp, nc * np);
}

}  // namespace

std::vector<int> rule_twins(const rules::RuleSet& set) {
  std::vector<int> twin(static_cast<size_t>(set.nrules), -1);
  for (int r = 0; r < set.nrules; ++r)
    for (int t = 0; t < r && twin[r] < 0; ++t)
      if (twin[t] < 0 && set.rules[t].penalty <= set.rules[r].penalty &&
          same_placement(set.rules[t], set.rules[r]))
        twin[r] = t;
  return twin;
}

// The box (reference coordinates) that every point a rule of `set` binds in
// class c, and every new point and zone corner it places there, lies in;
// false if some rule can reach arbitrarily far (a point without a tolerance
// other than the base's first). A point p matches iff dev_p' T_p dev_p <=
// s^2, s = 1 + widen (c - 1): an ellipsoid, on which a linear form l' dev_p
// is at most s sqrt(l' T_p^-1 l). A placed point is ref + D dev, so its
// coordinate k reaches ref_k +- sum_p s_p sqrt(l_kp' T_p^-1 l_kp), l_kp the
// row's entries for p.
bool class_reach(const rules::RuleSet& set, int c, double* lo, double* hi) {
  for (int k = 0; k < 3; ++k) lo[k] = 1e300, hi[k] = -1e300;
  for (int r = 0; r < set.nrules; ++r) {
    const Rule& rule = set.rules[r];
    if (rule.dim != 3) return false;
    if (c < rule.min_class) continue;
    const double sc = 1 + rule.widen * (c - 1);
    // Inverse tolerance matrices (cofactors / determinant).
    std::vector<std::array<double, 9>> inv(static_cast<size_t>(rule.npoints));
    std::vector<char> bounded(static_cast<size_t>(rule.npoints), 0);
    for (int p = 0; p < rule.npoints; ++p) {
      if (!rule.has_tol[p]) {
        bounded[p] = p == 0;  // the base's first point is the origin, exactly
        inv[p].fill(0);
        continue;
      }
      const double* t = rule.tol + 9 * p;
      double* v = inv[p].data();
      v[0] = t[4] * t[8] - t[5] * t[7];
      v[1] = t[2] * t[7] - t[1] * t[8];
      v[2] = t[1] * t[5] - t[2] * t[4];
      v[3] = t[5] * t[6] - t[3] * t[8];
      v[4] = t[0] * t[8] - t[2] * t[6];
      v[5] = t[2] * t[3] - t[0] * t[5];
      v[6] = t[3] * t[7] - t[4] * t[6];
      v[7] = t[1] * t[6] - t[0] * t[7];
      v[8] = t[0] * t[4] - t[1] * t[3];
      const double det = t[0] * v[0] + t[1] * v[3] + t[2] * v[6];
      if (!(det > 0)) return false;  // not an ellipsoid: no bound
      for (double& x : inv[p]) x /= det;
      bounded[p] = 1;
    }
    // s sqrt(l' T^-1 l) for point p (0 for the base's exact first point).
    auto reach = [&](int p, const double* l) {
      const double* v = inv[p].data();
      double q = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) q += l[i] * v[3 * i + j] * l[j];
      return sc * std::sqrt(std::max(0.0, q));
    };
    auto add = [&](int k, double x0, double e) {
      lo[k] = std::min(lo[k], x0 - e);
      hi[k] = std::max(hi[k], x0 + e);
    };
    for (int p = 0; p < rule.npoints; ++p) {
      if (!bounded[p]) return false;
      for (int k = 0; k < 3; ++k) {
        const double l[3] = {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
        add(k, rule.ref[3 * p + k], reach(p, l));
      }
    }
    // New points and zone corners: ref + D dev.
    auto placed = [&](int rows, const double* ref, const double* disp) {
      const int cols = 3 * rule.npoints;
      for (int i = 0; i < rows; ++i)
        for (int k = 0; k < 3; ++k) {
          const double* row = disp + static_cast<size_t>(3 * i + k) * cols;
          double e = 0;
          for (int p = 0; p < rule.npoints; ++p) {
            const double* l = row + 3 * p;
            if (l[0] == 0 && l[1] == 0 && l[2] == 0) continue;
            if (!rule.has_tol[p]) {
              if (p != 0) return false;
              continue;  // dev of the origin is 0
            }
            e += reach(p, l);
          }
          add(k, ref[3 * i + k], e);
        }
      return true;
    };
    if (!placed(rule.nnew, rule.new_ref, rule.new_disp)) return false;
    if (!placed(rule.ncorners(), rule.zone_ref, rule.zone_disp)) return false;
  }
  return lo[0] <= hi[0];
}

}  // namespace mg::front3d
