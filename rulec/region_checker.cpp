#include "rulec/region_checker.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "rulec/geometry.h"
#include "rulec/region.h"

namespace rulec {
namespace {

using geo::P3;
using region::Affine;
using Z = std::vector<double>;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  if (std::fabs(v) < 1e-12) v = 0;
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double det3(P3 a, P3 b, P3 c) { return geo::dot(geo::cross(a, b), c); }

// 2D convex hull (counterclockwise, no collinear corners), monotone chain.
std::vector<P3> hull2(std::vector<P3> p) {
  std::sort(p.begin(), p.end(), [](P3 a, P3 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<P3> h(2 * p.size());
  size_t k = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const size_t start = k;
    for (size_t i = 0; i < p.size(); ++i) {
      const P3 q = pass == 0 ? p[i] : p[p.size() - 1 - i];
      while (k >= start + 2 && geo::area2(h[k - 2], h[k - 1], q) <= 1e-15) --k;
      h[k++] = q;
    }
    --k;  // the last point starts the other chain
  }
  h.resize(k);
  return h;
}

enum class Verdict { Proven, Violated, GivenUp };

struct Outcome {
  Verdict verdict = Verdict::Proven;
  Z witness;         // Violated: a deviation inside the region
  double value = 0;  // the quantity there
};

class RegionChecker {
 public:
  RegionChecker(const RuleRecord& r, int cls, bool errors, Diagnostics& diag, long max_boxes)
      : max_boxes_(max_boxes),
        r_(r),
        diag_(diag),
        dim_(r.dim),
        cls_(cls),
        errors_(errors),
        reg_(region::make_region(r, 1 + r.widen * (cls - 1))),
        samples_(region::samples(reg_)) {
    for (int p = 0; p < r_.nall(); ++p) pts_.push_back(region::point_affine(r_, reg_, p));
    for (const Zone& z : r_.zones) {
      std::vector<Affine> c;
      for (const LinearPos& pos : z.corners) c.push_back(region::pos_affine(pos, reg_));
      zones_.push_back(std::move(c));
    }
  }

  void run() {
    for (int p = 1; p < dim_ && p < r_.npoints(); ++p)
      if (!r_.points[p].has_tol)
        diag_.warning(r_.points[p].loc, "base point " + pname(p) +
                                            " has no tolerance: the proof over the tolerance "
                                            "region takes it at its reference position");
    if (reg_.nz == 0) return;  // nothing deviates: the reference proof is all
    for (void (RegionChecker::*stage)() : {&RegionChecker::orientation, &RegionChecker::overlap,
                                           &RegionChecker::zones, &RegionChecker::behind}) {
      (this->*stage)();
      if (failed_) return;
    }
  }

 private:
  long max_boxes_;
  std::string pname(int p) const {
    const std::string& n =
        p < r_.npoints() ? r_.points[p].name : r_.newpoints[p - r_.npoints()].name;
    return n.empty() ? std::to_string(p + 1) : n;
  }
  std::string list(const int* pts, int n) const {
    std::string s = "(";
    for (int i = 0; i < n; ++i) s += (i ? " " : "") + pname(pts[i]);
    return s + ")";
  }
  // The variant matters here (the tolerances differ), so messages name it.
  std::string of_rule() const { return " of rule '" + r_.name + "'"; }
  // A violation: an error, or a warning when the caller only compiles.
  void fail(SrcLoc loc, const std::string& msg) {
    failed_ = true;
    if (errors_)
      diag_.error(loc, msg);
    else
      diag_.warning(loc, msg);
  }
  std::string at(const Z& z) const {
    return "at " + region::describe(r_, reg_, z) + ", within the class-" + std::to_string(cls_) +
           " tolerances";
  }
  void gave_up(SrcLoc loc, const std::string& what) {
    diag_.warning(loc, "could not prove that " + what + " over the class-" + std::to_string(cls_) +
                           " tolerances (" + std::to_string(max_boxes_) +
                           " boxes); it holds at the " + std::to_string(samples_.size()) +
                           " sampled deviations");
  }

  // The samples first (worst value reported), then branch and bound.
  // value(z): the quantity; bad(v): a violation. bound(zc, r, &split): a
  // lower bound of the quantity over the box, and the coordinate whose
  // halving tightens it most (default: the widest); good(b): the box is
  // proven.
  Outcome prove(const std::function<double(const Z&)>& value,
                const std::function<bool(double)>& bad,
                const std::function<double(const Z&, const Z&, int*)>& bound,
                const std::function<bool(double)>& good) const {
    Outcome out;
    double worst = kInf;
    for (const Z& z : samples_) {
      const double v = value(z);
      if (bad(v) && v < worst) {
        worst = v;
        out = {Verdict::Violated, z, v};
      }
    }
    if (out.verdict == Verdict::Violated) return out;
    struct Box {
      Z lo, hi;
    };
    std::vector<Box> stack = {{Z(reg_.nz, -1.0), Z(reg_.nz, 1.0)}};
    long boxes = 0;
    Z zc(reg_.nz), r(reg_.nz);
    while (!stack.empty()) {
      Box b = std::move(stack.back());
      stack.pop_back();
      if (!region::box_meets(reg_, b.lo, b.hi)) continue;
      int widest = 0;
      for (int i = 0; i < reg_.nz; ++i) {
        zc[i] = (b.lo[i] + b.hi[i]) / 2;
        r[i] = (b.hi[i] - b.lo[i]) / 2;
        if (r[i] > r[widest]) widest = i;
      }
      int split = widest;
      if (good(bound(zc, r, &split))) continue;
      const Z zw = region::clip(reg_, zc);
      const double v = value(zw);
      if (bad(v)) return {Verdict::Violated, zw, v};
      if (++boxes > max_boxes_ || r[widest] < 1e-7) return {Verdict::GivenUp, {}, 0};
      Box hi = b;
      b.hi[split] = hi.lo[split] = zc[split];
      stack.push_back(std::move(hi));
      stack.push_back(std::move(b));
    }
    return out;
  }

  // --- Orientation -----------------------------------------------------------

  // Signed area (2D) or volume (3D) of element k at z.
  double size_at(const Element& e, const Z& z) const {
    P3 x[4];
    for (int i = 0; i <= dim_; ++i) x[i] = region::eval(pts_[e.pts[i]], z);
    return dim_ == 2 ? geo::area2(x[0], x[1], x[2]) / 2 : geo::volume6(x[0], x[1], x[2], x[3]) / 6;
  }

  // Lower bound of the signed size over the box zc ± r. With e_k = x_k(zc) −
  // x_0(zc) and F_k = G_k − G_0, the size is (1/2) cross(e1 + F1 w, e2 + F2 w)
  // or (1/6) det(e1 + F1 w, e2 + F2 w, e3 + F3 w), |w_i| <= r_i: expand and
  // bound every monomial by |coefficient| times the product of its r's.
  double size_bound(const Element& e, const Z& zc, const Z& r, int* split) const {
    const int n = reg_.nz;
    P3 ev[3];
    std::vector<P3> F[3];
    const P3 x0 = region::eval(pts_[e.pts[0]], zc);
    for (int k = 0; k < dim_; ++k) {
      const Affine& a = pts_[e.pts[k + 1]];
      ev[k] = geo::sub(region::eval(a, zc), x0);
      for (int i = 0; i < n; ++i)
        F[k].push_back(geo::sub(region::column(a, i), region::column(pts_[e.pts[0]], i)));
    }
    // slack_i: the terms whose first factor is w_i (split where it is largest).
    double v = 0, slack = 0, most = -1;
    for (int i = 0; i < n; ++i) {
      if (r[i] == 0) continue;
      double si = 0;
      if (dim_ == 2) {
        si += std::fabs(geo::cross(F[0][i], ev[1]).z + geo::cross(ev[0], F[1][i]).z) * r[i];
        for (int j = 0; j < n; ++j) si += std::fabs(geo::cross(F[0][i], F[1][j]).z) * r[i] * r[j];
      } else {
        si += std::fabs(det3(F[0][i], ev[1], ev[2]) + det3(ev[0], F[1][i], ev[2]) +
                        det3(ev[0], ev[1], F[2][i])) *
              r[i];
        for (int j = 0; j < n; ++j) {
          if (r[j] == 0) continue;
          si += std::fabs(det3(F[0][i], F[1][j], ev[2]) + det3(F[0][i], ev[1], F[2][j]) +
                          det3(ev[0], F[1][i], F[2][j])) *
                r[i] * r[j];
          for (int k = 0; k < n; ++k)
            si += std::fabs(det3(F[0][i], F[1][j], F[2][k])) * r[i] * r[j] * r[k];
        }
      }
      slack += si;
      if (si > most) most = si, *split = i;
    }
    v = dim_ == 2 ? geo::cross(ev[0], ev[1]).z : det3(ev[0], ev[1], ev[2]);
    return (v - slack) / (dim_ == 2 ? 2 : 6);
  }

  void orientation() {
    for (const Element& e : r_.elements) {
      const Outcome o =
          prove([&](const Z& z) { return size_at(e, z); }, [](double v) { return v <= geo::kEps; },
                [&](const Z& zc, const Z& r, int* split) { return size_bound(e, zc, r, split); },
                [](double b) { return b > geo::kEps; });
      const std::string what =
          std::string(dim_ == 2 ? "triangle " : "tetrahedron ") + list(e.pts, dim_ + 1);
      if (o.verdict == Verdict::GivenUp) gave_up(e.loc, what + of_rule() + " stays positive");
      if (o.verdict != Verdict::Violated) continue;
      const bool inverted = o.value < -geo::kEps;
      fail(e.loc, what + of_rule() + (inverted ? " is inverted " : " is degenerate ") +
                      at(o.witness) + " (signed " + (dim_ == 2 ? "area " : "volume ") +
                      fmt(o.value) + ")");
      diag_.hint(
          "every element must stay positive for every deviation the tolerances admit: "
          "narrow the tolerances or move the points");
      return;
    }
  }

  // --- Overlap (sampled) -----------------------------------------------------

  bool share_side(const Element& a, const Element& b) const {
    int common = 0;
    for (int i = 0; i <= dim_; ++i)
      for (int j = 0; j <= dim_; ++j) common += a.pts[i] == b.pts[j];
    return common >= dim_;
  }

  void overlap() {
    const size_t n = r_.elements.size();
    for (const Z& z : samples_)
      for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
          const Element &ea = r_.elements[a], &eb = r_.elements[b];
          if (share_side(ea, eb)) continue;
          std::vector<P3> sa, sb;
          for (int i = 0; i <= dim_; ++i) {
            sa.push_back(region::eval(pts_[ea.pts[i]], z));
            sb.push_back(region::eval(pts_[eb.pts[i]], z));
          }
          if (!geo::simplices_overlap(sa, sb, dim_)) continue;
          fail(eb.loc, "elements " + std::to_string(a + 1) + " " + list(ea.pts, dim_ + 1) +
                           " and " + std::to_string(b + 1) + " " + list(eb.pts, dim_ + 1) +
                           of_rule() + " overlap " + at(z));
          diag_.hint(
              "the new front must not fold over the old one for any deviation the "
              "tolerances admit");
          return;
        }
  }

  // --- Free zone ----------------------------------------------------------------

  // Signed depth of point q in the hull of zone part `part` at z (see the
  // header); -inf if the hull has no volume.
  double depth(const Affine& q, int part, const Z& z) const {
    std::vector<P3> c;
    for (const Affine& a : zones_[part]) c.push_back(region::eval(a, z));
    const P3 x = region::eval(q, z);
    double d = kInf;
    if (dim_ == 2) {
      const std::vector<P3> h = hull2(c);
      if (h.size() < 3) return -kInf;
      for (const geo::HalfSpace& s : geo::polygon_halfspaces(h))
        d = std::min(d, s.c - geo::dot(s.n, x));
      return d;
    }
    // The supporting planes of the hull: every plane through three corners
    // with no corner strictly outside (duplicates do not change the minimum).
    const size_t n = c.size();
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        for (size_t k = j + 1; k < n; ++k) {
          P3 nrm = geo::cross(geo::sub(c[j], c[i]), geo::sub(c[k], c[i]));
          const double l = std::sqrt(geo::dot(nrm, nrm));
          if (l < geo::kEps) continue;
          nrm = {nrm.x / l, nrm.y / l, nrm.z / l};
          const double off = geo::dot(nrm, c[i]);
          bool above = false, below = false;
          for (size_t m = 0; m < n && !(above && below); ++m) {
            const double s = geo::dot(nrm, c[m]) - off;
            above |= s > geo::kEps;
            below |= s < -geo::kEps;
          }
          if (above == below) continue;  // not supporting, or all corners coplanar
          const double sd = geo::dot(nrm, x) - off;
          d = std::min(d, above ? sd : -sd);
        }
    return d == kInf ? -kInf : d;
  }

  // q moves exactly as a corner, or as a fixed blend of two corners.
  bool follows_corners(const Affine& q, int part) const {
    const std::vector<Affine>& c = zones_[part];
    for (const Affine& a : c)
      if (region::same_affine(q, a)) return true;
    for (size_t i = 0; i < c.size(); ++i)
      for (size_t j = i + 1; j < c.size(); ++j) {
        const P3 d = geo::sub(c[j].x0, c[i].x0);
        const double l2 = geo::dot(d, d);
        if (l2 < 1e-18) continue;
        const double t = geo::dot(geo::sub(q.x0, c[i].x0), d) / l2;
        if (t < 0 || t > 1) continue;
        Affine m;
        m.x0 = {c[i].x0.x + t * d.x, c[i].x0.y + t * d.y, c[i].x0.z + t * d.z};
        m.G.resize(c[i].G.size());
        for (size_t k = 0; k < m.G.size(); ++k) m.G[k] = (1 - t) * c[i].G[k] + t * c[j].G[k];
        if (region::same_affine(q, m)) return true;
      }
    return false;
  }

  // Memoised: a new point is also a vertex of its elements.
  Outcome in_part(int p, int part) {
    auto it = memo_.find({p, part});
    if (it == memo_.end())
      it = memo_.emplace(std::make_pair(p, part), in_part(pts_[p], part)).first;
    return it->second;
  }
  Outcome in_part(const Affine& q, int part) const {
    if (follows_corners(q, part)) return {};
    return prove([&](const Z& z) { return depth(q, part, z); },
                 [](double v) { return v < -geo::kEps; },
                 [&](const Z& zc, const Z& r, int* split) {
                   // Split where some corner's motion relative to q is largest.
                   double lip = 0, most = -1;
                   for (const Affine& a : zones_[part]) {
                     double l = 0;
                     for (int i = 0; i < reg_.nz; ++i) {
                       const P3 g = geo::sub(region::column(a, i), region::column(q, i));
                       const double li = std::sqrt(geo::dot(g, g)) * r[i];
                       l += li;
                       if (li > most) most = li, *split = i;
                     }
                     lip = std::max(lip, l);
                   }
                   return depth(q, part, zc) - lip;
                 },
                 [](double b) { return b >= -geo::kEps; });
  }

  // The parts that hold all of `pts` in reference position.
  std::vector<int> parts_holding(const std::vector<int>& pts) const {
    std::vector<int> out;
    const Z zero(reg_.nz, 0.0);
    for (int z = 0; z < static_cast<int>(zones_.size()); ++z) {
      bool all = true;
      for (int p : pts) all &= depth(pts_[p], z, zero) >= -geo::kEps;
      if (all) out.push_back(z);
    }
    return out;
  }

  void zones() {
    const std::string hint_corners =
        "free-zone corners must follow the deviations of the points they cover, e.g. '(1, 0) + "
        "dev(b)' at b";
    for (size_t k = 0; k < r_.newpoints.size(); ++k) {
      const int p = r_.npoints() + static_cast<int>(k);
      Outcome first;
      bool proven = false, gave = false;
      for (int part : parts_holding({p})) {
        const Outcome o = in_part(p, part);
        proven |= o.verdict == Verdict::Proven;
        gave |= o.verdict == Verdict::GivenUp;
        if (o.verdict == Verdict::Violated && first.verdict != Verdict::Violated) first = o;
      }
      if (proven || (!gave && first.witness.empty()))
        continue;  // no part holds it: checker.cpp said so
      if (gave) {
        gave_up(r_.newpoints[k].loc,
                "new point " + pname(p) + of_rule() + " stays inside the free zone");
        continue;
      }
      fail(r_.newpoints[k].loc, "new point " + pname(p) + of_rule() + " leaves the free zone " +
                                    at(first.witness) + " (" + fmt(-first.value) + " outside)");
      diag_.hint("its dev() terms move it away from the zone's corners; " + hint_corners);
      return;
    }
    for (const Element& e : r_.elements) {
      const std::vector<int> pts(e.pts, e.pts + dim_ + 1);
      Outcome first;
      int first_pt = -1;
      bool proven = false, gave = false;
      for (int part : parts_holding(pts)) {
        bool all = true;
        for (int p : pts) {
          const Outcome o = in_part(p, part);
          if (o.verdict == Verdict::Proven) continue;
          all = false;
          gave |= o.verdict == Verdict::GivenUp;
          if (o.verdict == Verdict::Violated && first_pt < 0) first = o, first_pt = p;
          break;
        }
        proven |= all;
        if (proven) break;
      }
      const std::string what = "element " + list(e.pts, dim_ + 1) + of_rule();
      if (proven) continue;
      if (first_pt < 0) {
        if (gave) gave_up(e.loc, what + " stays inside the free zone");
        continue;
      }
      fail(e.loc, what + " leaves the free zone " + at(first.witness) + ": its point " +
                      pname(first_pt) + " is " + fmt(-first.value) + " outside");
      diag_.hint(hint_corners);
      return;
    }
  }

  // Behind the base: min over the region of the corner's y (2D) or z (3D),
  // an affine function x0 + g·z, is x0 − Σ_p |g_p| at z_p = −g_p/|g_p|.
  void behind() {
    const int row = dim_ - 1;
    for (size_t zi = 0; zi < r_.zones.size(); ++zi)
      for (size_t k = 0; k < zones_[zi].size(); ++k) {
        const Affine& a = zones_[zi][k];
        Z w(reg_.nz, 0.0);
        double lo = row == 1 ? a.x0.y : a.x0.z;
        for (size_t p = 0; p < reg_.count.size(); ++p) {
          double n2 = 0;
          for (int j = reg_.first[p]; j < reg_.first[p] + reg_.count[p]; ++j)
            n2 += a.G[row * reg_.nz + j] * a.G[row * reg_.nz + j];
          if (n2 == 0) continue;
          lo -= std::sqrt(n2);
          for (int j = reg_.first[p]; j < reg_.first[p] + reg_.count[p]; ++j)
            w[j] = -a.G[row * reg_.nz + j] / std::sqrt(n2);
        }
        if (lo >= -geo::kEps) continue;
        fail(r_.zones[zi].corners[k].loc,
             "free-zone corner" + of_rule() + " reaches behind the base " +
                 (dim_ == 2 ? "line (y = " : "face (z = ") + fmt(lo) + ") " + at(w));
        return;
      }
  }

  const RuleRecord& r_;
  Diagnostics& diag_;
  int dim_;
  int cls_;
  bool errors_;
  bool failed_ = false;
  region::Region reg_;
  std::vector<Z> samples_;
  std::vector<Affine> pts_;                      // every rule point, mapped then new
  std::vector<std::vector<Affine>> zones_;       // per part, its corners
  std::map<std::pair<int, int>, Outcome> memo_;  // (point, part) -> in_part
};

}  // namespace

void check_region(const RuleRecord& r, int proof_class, bool errors, Diagnostics& diag, long max_boxes) {
  RegionChecker(r, proof_class, errors, diag, max_boxes).run();
}

}  // namespace rulec
