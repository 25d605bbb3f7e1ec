#include "rulec/checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "rulec/geometry.h"
#include "rulec/region_checker.h"

namespace rulec {
namespace {

using geo::P3;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

class RuleChecker {
 public:
  RuleChecker(const RuleRecord& r, bool region_errors, int proof_class, long max_boxes, Diagnostics& diag)
      : r_(r), diag_(diag), dim_(r.dim), region_errors_(region_errors), proof_class_(proof_class),
        max_boxes_(max_boxes) {}

  // Each stage assumes the ones before it passed; stop at the first that
  // fails rather than report its consequences. The reference position comes
  // first: the proofs over the tolerance region (region_checker.h) extend
  // its properties to every deviation the matcher accepts.
  void run() {
    const int before = diag_.errors();
    for (void (RuleChecker::*stage)() : {&RuleChecker::elements, &RuleChecker::fill,
                                         &RuleChecker::overlap, &RuleChecker::zones,
                                         &RuleChecker::region}) {
      (this->*stage)();
      if (diag_.errors() != before) return;
    }
    unused();
  }

 private:
  std::string pname(int p) const {
    const std::string& n = p < r_.npoints() ? r_.points[p].name : r_.newpoints[p - r_.npoints()].name;
    return n.empty() ? std::to_string(p + 1) : n;
  }
  std::string list(const int* pts, int n) const {
    std::string s = "(";
    for (int i = 0; i < n; ++i) s += (i ? " " : "") + pname(pts[i]);
    return s + ")";
  }
  P3 at(int p) const { return geo::make(r_.ref_of(p), dim_); }
  std::vector<P3> corners_of(const Element& e) const {
    std::vector<P3> v;
    for (int i = 0; i <= dim_; ++i) v.push_back(at(e.pts[i]));
    return v;
  }

  void elements() {
    for (size_t k = 0; k < r_.elements.size(); ++k) {
      const Element& e = r_.elements[k];
      auto c = corners_of(e);
      const double size = dim_ == 2 ? geo::area2(c[0], c[1], c[2]) / 2
                                    : geo::volume6(c[0], c[1], c[2], c[3]) / 6;
      const std::string what = std::string(dim_ == 2 ? "triangle " : "tetrahedron ") +
                               list(e.pts, dim_ + 1);
      if (size <= geo::kEps) {
        diag_.error(e.loc, what + (size < -geo::kEps ? " is inverted" : " is degenerate") +
                               " in reference position (signed " +
                               (dim_ == 2 ? "area " : "volume ") + fmt(size) + ")");
        if (size < -geo::kEps)
          diag_.hint(dim_ == 2 ? "list a triangle's points counterclockwise"
                               : "list a tetrahedron's points so that the fourth lies on the "
                                 "side the first three's normal points to");
        continue;
      }
      const double q = dim_ == 2 ? geo::triangle_quality(c[0], c[1], c[2])
                                 : geo::tet_quality(c[0], c[1], c[2], c[3]);
      if (q < r_.min_quality) {
        diag_.error(e.loc, what + " has quality " + fmt(q) + " in reference position, below " +
                               "minquality " + fmt(r_.min_quality));
      }
    }
  }

  // A front element or element side as an oriented cell of the boundary.
  using Cell = std::array<int, 3>;
  // Canonical rotation: smallest index first (orientation kept).
  Cell canon(const int* p) const {
    Cell c = {p[0], p[1], dim_ == 3 ? p[2] : -1};
    if (dim_ == 3) {
      while (c[0] > c[1] || c[0] > c[2]) c = {c[1], c[2], c[0]};
    }
    return c;
  }
  Cell reversed(Cell c) const { return dim_ == 2 ? Cell{c[1], c[0], -1} : canon(Cell{c[0], c[2], c[1]}.data()); }
  std::string cell_str(const Cell& c) const { return list(c.data(), dim_); }

  // The oriented boundary of the union of the elements must equal the
  // deleted front plus the new front, each in the orientation it has as
  // boundary of the elements (2D: deleted as is, new reversed; 3D: deleted
  // reversed, new as is — see rule_table.h for the conventions).
  void fill() {
    std::map<Cell, int> bnd;      // cell -> multiplicity after cancellation
    std::map<Cell, int> owner;    // cell -> element that produced it
    for (size_t k = 0; k < r_.elements.size(); ++k) {
      const int* p = r_.elements[k].pts;
      std::vector<Cell> sides;
      if (dim_ == 2) {
        for (int i = 0; i < 3; ++i) sides.push_back({p[i], p[(i + 1) % 3], -1});
      } else {
        const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};  // outward
        for (auto& t : f) {
          const int q[3] = {p[t[0]], p[t[1]], p[t[2]]};
          sides.push_back(canon(q));
        }
      }
      for (Cell s : sides) {
        s = canon(s.data());
        const Cell rs = reversed(s);
        if (bnd[rs] > 0) {
          --bnd[rs];
        } else {
          if (bnd[s] > 0) {
            diag_.error(r_.elements[k].loc,
                        "elements overlap: this element and element " + std::to_string(owner[s] + 1) +
                            " lie on the same side of " + cell_str(s));
            return;
          }
          ++bnd[s];
          owner[s] = static_cast<int>(k);
        }
      }
    }
    std::map<Cell, std::pair<SrcLoc, bool>> expect;  // cell -> (where, is_new)
    const char* fname = dim_ == 2 ? "front line " : "front face ";
    for (const FrontElem& f : r_.front) {
      if (!f.deleted) continue;
      Cell c = canon(f.pts);
      if (dim_ == 3) c = reversed(c);
      expect[c] = {f.loc, false};
    }
    for (const FrontElem& f : r_.newfront) {
      Cell c = canon(f.pts);
      if (dim_ == 2) c = reversed(c);
      if (expect.count(c) || expect.count(reversed(c))) {
        diag_.error(f.loc, std::string("new ") + fname + list(f.pts, dim_) +
                               " repeats a front element of this rule");
        return;
      }
      expect[c] = {f.loc, true};
    }
    for (const auto& [c, where] : expect) {
      auto it = bnd.find(c);
      if (it != bnd.end() && it->second > 0) {
        it->second = 0;
        continue;
      }
      const bool is_new = where.second;
      Cell shown = c;
      if ((dim_ == 3) != is_new) shown = reversed(c);
      if (bnd.count(reversed(c)) && bnd[reversed(c)] > 0) {
        diag_.error(where.first, std::string(is_new ? "new " : "deleted ") + fname +
                                     cell_str(shown) + " has the wrong orientation for the elements");
        diag_.hint(dim_ == 2 ? "front lines have the unmeshed domain on their left"
                             : "front faces have the unmeshed domain on their normal's side");
      } else {
        diag_.error(where.first, std::string("hole: ") + (is_new ? "new " : "deleted ") + fname +
                                     cell_str(shown) + " is not a side of any element");
      }
      return;
    }
    for (const auto& [c, n] : bnd) {
      if (n == 0) continue;
      diag_.error(r_.elements[owner[c]].loc,
                  "hole: side " + cell_str(c) + " of element " + std::to_string(owner[c] + 1) +
                      " is neither a deleted nor a new front element");
      diag_.hint("the elements must exactly fill the region between the deleted and the new front");
      return;
    }
  }

  void overlap() {
    for (size_t a = 0; a < r_.elements.size(); ++a)
      for (size_t b = a + 1; b < r_.elements.size(); ++b)
        if (geo::simplices_overlap(corners_of(r_.elements[a]), corners_of(r_.elements[b]), dim_)) {
          diag_.error(r_.elements[b].loc, "elements " + std::to_string(a + 1) + " " +
                                              list(r_.elements[a].pts, dim_ + 1) + " and " +
                                              std::to_string(b + 1) + " " +
                                              list(r_.elements[b].pts, dim_ + 1) + " overlap");
          return;
        }
  }

  void zones() {
    std::vector<std::vector<geo::HalfSpace>> parts;
    for (size_t z = 0; z < r_.zones.size(); ++z) {
      const Zone& zone = r_.zones[z];
      std::vector<P3> pts;
      for (const LinearPos& c : zone.corners) pts.push_back(geo::make(c.ref, dim_));
      const std::string zname = "free zone" + (r_.zones.size() > 1 ? " " + std::to_string(z + 1) : "");
      if (static_cast<int>(pts.size()) < dim_ + 1) {
        diag_.error(zone.loc, zname + " has " + std::to_string(pts.size()) +
                                  " corners; it needs at least " + std::to_string(dim_ + 1));
        return;
      }
      std::vector<geo::HalfSpace> hs;
      if (dim_ == 2) {
        bool cw = false;
        const int bad = geo::polygon_problem(pts, &cw);
        if (cw) {
          diag_.error(zone.loc, zname + " runs clockwise; list its corners counterclockwise");
          return;
        }
        if (bad >= 0) {
          diag_.error(zone.corners[bad].loc, zname + " is not convex at this corner");
          diag_.hint("split a non-convex free zone into several convex 'freezone' parts");
          return;
        }
        hs = geo::polygon_halfspaces(pts);
      } else {
        std::vector<bool> vertex;
        hs = geo::hull_halfspaces(pts, &vertex);
        if (hs.empty()) {
          diag_.error(zone.loc, zname + " has no volume: its corners are coplanar");
          return;
        }
        for (size_t i = 0; i < pts.size(); ++i)
          if (!vertex[i])
            diag_.warning(zone.corners[i].loc,
                          "free-zone corner lies inside the hull of the others and has no effect");
      }
      // Behind the base lies the meshed side: a zone reaching there would
      // make the rule fail on the base's own neighbours for nothing.
      for (size_t i = 0; i < pts.size(); ++i) {
        const double behind = dim_ == 2 ? pts[i].y : pts[i].z;
        if (behind < -geo::kEps) {
          diag_.error(zone.corners[i].loc, "free-zone corner lies behind the base " +
                                               std::string(dim_ == 2 ? "line (y < 0)" : "face (z < 0)"));
          return;
        }
      }
      for (int p = 0; p < dim_; ++p)
        if (!geo::inside(hs, at(p))) {
          diag_.error(zone.loc, zname + " does not contain the base element: base point " +
                                    pname(p) + " lies outside");
          return;
        }
      parts.push_back(std::move(hs));
    }
    for (const Element& e : r_.elements) {
      bool in = false;
      for (const auto& hs : parts) {
        bool all = true;
        for (int i = 0; i <= dim_; ++i) all &= geo::inside(hs, at(e.pts[i]));
        in |= all;
      }
      if (!in) {
        diag_.error(e.loc, "element " + list(e.pts, dim_ + 1) + " is not inside the free zone");
        diag_.hint("the free zone must cover every new element (each within one convex part)");
        return;
      }
    }
    for (size_t k = 0; k < r_.newpoints.size(); ++k) {
      bool in = false;
      const P3 p = at(r_.npoints() + static_cast<int>(k));
      for (const auto& hs : parts) in |= geo::inside(hs, p);
      if (!in) {
        diag_.error(r_.newpoints[k].loc, "new point " + pname(r_.npoints() + static_cast<int>(k)) +
                                             " lies outside the free zone");
        return;
      }
    }
  }

  void region() { check_region(r_, proof_class_, region_errors_, diag_, max_boxes_); }

  void unused() {
    std::vector<bool> used(r_.nall(), false);
    for (const auto* fs : {&r_.front, &r_.newfront})
      for (const FrontElem& f : *fs)
        for (int i = 0; i < dim_; ++i) used[f.pts[i]] = true;
    for (const Element& e : r_.elements)
      for (int i = 0; i <= dim_; ++i) used[e.pts[i]] = true;
    for (int p = 0; p < r_.nall(); ++p) {
      if (used[p]) continue;
      const SrcLoc loc = p < r_.npoints() ? r_.points[p].loc : r_.newpoints[p - r_.npoints()].loc;
      diag_.warning(loc, std::string(p < r_.npoints() ? "mapped" : "new") + " point " + pname(p) +
                             " is used by no front element and no element");
    }
  }

  const RuleRecord& r_;
  Diagnostics& diag_;
  int dim_;
  bool region_errors_;
  int proof_class_;
  long max_boxes_;
};

// Everything but name, description and locations.
bool same_rule(const RuleRecord& a, const RuleRecord& b) {
  auto pos_eq = [](const LinearPos& x, const LinearPos& y) {
    return std::equal(x.ref, x.ref + 3, y.ref) && x.disp == y.disp;
  };
  if (a.penalty != b.penalty || a.widen != b.widen || a.min_class != b.min_class ||
      a.points.size() != b.points.size() || a.front.size() != b.front.size() ||
      a.newpoints.size() != b.newpoints.size() || a.newfront.size() != b.newfront.size() ||
      a.elements.size() != b.elements.size() || a.zones.size() != b.zones.size())
    return false;
  for (size_t i = 0; i < a.points.size(); ++i)
    if (!std::equal(a.points[i].ref, a.points[i].ref + 3, b.points[i].ref) ||
        a.points[i].has_tol != b.points[i].has_tol ||
        !std::equal(a.points[i].tol, a.points[i].tol + 9, b.points[i].tol))
      return false;
  auto fe_eq = [](const FrontElem& x, const FrontElem& y) {
    return std::equal(x.pts, x.pts + 3, y.pts) && x.deleted == y.deleted;
  };
  if (!std::equal(a.front.begin(), a.front.end(), b.front.begin(), fe_eq) ||
      !std::equal(a.newfront.begin(), a.newfront.end(), b.newfront.begin(), fe_eq))
    return false;
  for (size_t i = 0; i < a.newpoints.size(); ++i)
    if (!pos_eq(a.newpoints[i].pos, b.newpoints[i].pos)) return false;
  for (size_t i = 0; i < a.elements.size(); ++i)
    if (!std::equal(a.elements[i].pts, a.elements[i].pts + 4, b.elements[i].pts)) return false;
  for (size_t z = 0; z < a.zones.size(); ++z) {
    if (a.zones[z].corners.size() != b.zones[z].corners.size()) return false;
    for (size_t i = 0; i < a.zones[z].corners.size(); ++i)
      if (!pos_eq(a.zones[z].corners[i], b.zones[z].corners[i])) return false;
  }
  return true;
}

}  // namespace

bool check_rules(const RuleFileRecord& file, Diagnostics& diag, bool region_errors, int proof_class,
                 long max_boxes) {
  const int before = diag.errors();
  for (const RuleRecord& r : file.rules) RuleChecker(r, region_errors, proof_class, max_boxes, diag).run();
  for (size_t i = 0; i < file.rules.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (same_rule(file.rules[i], file.rules[j])) {
        diag.error(file.rules[i].loc,
                   "rule '" + file.rules[i].name + "' is the same as rule '" + file.rules[j].name + "'");
        diag.note(file.rules[j].loc, "'" + file.rules[j].name + "' is defined here");
      }
  return diag.errors() == before;
}

}  // namespace rulec
