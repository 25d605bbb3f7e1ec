// check_crossings: no two curves may meet except at shared end points.
//
// Each curve becomes a polyline of pieces (parameter intervals) with an
// estimate dev of how far the curve strays from the chord. Pieces whose
// boxes (widened by dev) overlap are compared: their chords are tested with
// the exact orient2d (geom/predicates.h), and where the decision is not
// clear from the chords alone (the chords come closer than the deviations,
// or the pieces share an end point) both pieces are halved and the halves
// compared again, down to pieces whose chords stand for the curve to
// rounding. Lines have dev = 0, so polygonal geometries are decided exactly.
//
// Cost: the pairs of overlapping boxes come from a uniform grid of cells
// (each box registered in the cells it covers, a pair examined in one cell
// only), so n pieces cost about O(n log n) plus the overlapping pairs, not
// O(n^2) when many pieces share an x range. A piece whose deviation from
// its chord is below the rounding margin is not halved any further (its
// chord is the curve to rounding): without that, two curves tangent at a
// shared end point doubled the number of close pairs per level below that
// scale (tests/hostile/cases/in2d/fuzz_slow_crossing.in2d).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "geom/predicates.h"
#include "geom2d/geometry_check.h"
#include "geom2d/segment_tests.h"

namespace mg::geom2d {

namespace {

struct Piece {
  int curve;
  double t0, t1;
  Vec2 a, b;   // chord
  double dev;  // the curve stays within dev of the chord (estimate)
  bool resolved;  // dev is the rounding margin alone: halving cannot sharpen it
  Vec2 lo, hi; // chord box widened by dev
};

double dist_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

Piece make_piece(const Geometry2D& g, int ci, double t0, double t1) {
  const Curve& c = g.curves[ci].curve;
  Piece p{ci, t0, t1, c.eval(t0), c.eval(t1), 0, true, {}, {}};
  if (c.kind() != CurveKind::Line) {
    // the largest distance of 7 inner samples from the chord, with a margin
    double d = 0;
    for (int k = 1; k <= 7; ++k) d = std::max(d, dist_point_segment(c.eval(t0 + (t1 - t0) * k / 8), p.a, p.b));
    const double scale = std::max(p.a.cwiseAbs().maxCoeff(), p.b.cwiseAbs().maxCoeff());
    const double rounding = 4e-16 * scale;
    p.dev = 1.5 * d + rounding;
    p.resolved = 1.5 * d <= rounding;
  }
  const Vec2 w = Vec2::Constant(p.dev);
  p.lo = p.a.cwiseMin(p.b) - w;
  p.hi = p.a.cwiseMax(p.b) + w;
  return p;
}

bool boxes_overlap(const Piece& p, const Piece& q) {
  return p.lo.x() <= q.hi.x() && q.lo.x() <= p.hi.x() && p.lo.y() <= q.hi.y() && q.lo.y() <= p.hi.y();
}

// Where the chords of p and q meet (for the message): their intersection
// if they are not parallel, else the midpoint of their overlap's ends.
Vec2 meeting_point(const Piece& p, const Piece& q) {
  const Vec2 d = p.b - p.a, e = q.b - q.a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (den != 0) {
    const double s = ((q.a - p.a).x() * e.y() - (q.a - p.a).y() * e.x()) / den;
    if (s >= 0 && s <= 1) return p.a + s * d;
  }
  for (const Vec2* x : {&q.a, &q.b})
    if (dist_point_segment(*x, p.a, p.b) == 0 && *x != p.a && *x != p.b) return *x;
  return 0.5 * (p.a + p.b);
}

double segment_distance(const Piece& p, const Piece& q) {
  return std::min({dist_point_segment(p.a, q.a, q.b), dist_point_segment(p.b, q.a, q.b),
                   dist_point_segment(q.a, p.a, p.b), dist_point_segment(q.b, p.a, p.b)});
}

class Checker {
 public:
  explicit Checker(const Geometry2D& g) : g_(g) {}

  // Returns true (and where) if the curves of p and q meet other than at
  // shared end points.
  bool meet(const Piece& p, const Piece& q, int depth, Vec2& where) {
    if (!boxes_overlap(p, q)) return false;
    if (++work_ > kWork) depth = kDepth;  // pathological input: decide by the chords
    // shared end points (exactly equal coordinates: curves are joined bit for bit)
    const Vec2* s = nullptr;
    const Vec2 *pu = nullptr, *qv = nullptr;
    if (p.a == q.a) s = &p.a, pu = &p.b, qv = &q.b;
    else if (p.a == q.b) s = &p.a, pu = &p.b, qv = &q.a;
    else if (p.b == q.a) s = &p.b, pu = &p.a, qv = &q.b;
    else if (p.b == q.b) s = &p.b, pu = &p.a, qv = &q.a;
    // lines are exact; pieces that cannot be halved any more are decided
    // by their chords
    const bool exact = (p.dev == 0 || !splittable(p)) && (q.dev == 0 || !splittable(q));
    const bool resolved = (p.dev == 0 || p.resolved || !splittable(p)) && (q.dev == 0 || q.resolved || !splittable(q));
    if (s) {
      // both pieces end at s; a second common point of the chords?
      if (p.a == p.b || q.a == q.b) return false;  // a chord of length 0 meets only at s
      const bool both = (p.a == q.a && p.b == q.b) || (p.a == q.b && p.b == q.a);
      const bool chord_hit = both || overlap_beyond_shared(*s, *pu, *qv);
      if (exact || resolved || depth >= kDepth) {
        if (chord_hit) where = meeting_point(p, q);
        return chord_hit;
      }
      if (!chord_hit) {
        // Smooth pieces leave s within about 4 dev / length of their chords
        // (a curve of curvature k strays k l^2 / 8 from a chord of length l
        // and turns by k l / 2 against it at the end); if the chords part at
        // a clearly larger angle, the pieces meet at s only.
        const Vec2 u = *pu - *s, v = *qv - *s;
        const double angle = std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
        if (angle > 8 * (p.dev / u.norm() + q.dev / v.norm())) return false;
      }
      return split(p, q, depth, where);
    }
    const bool hit = segments_meet(p.a, p.b, q.a, q.b);
    if (exact || resolved || depth >= kDepth) {
      if (hit) where = meeting_point(p, q);
      return hit;
    }
    const double dd = p.dev + q.dev;
    if (!hit && segment_distance(p, q) > dd) return false;
    if (hit) {
      // a clear crossing: each chord's ends lie on opposite sides of the
      // other chord and farther from it than the deviations
      const bool clear = dist_point_segment(p.a, q.a, q.b) > dd && dist_point_segment(p.b, q.a, q.b) > dd &&
                         dist_point_segment(q.a, p.a, p.b) > dd && dist_point_segment(q.b, p.a, p.b) > dd;
      if (clear) {
        where = meeting_point(p, q);
        return true;
      }
    }
    return split(p, q, depth, where);
  }

 private:
  bool split(const Piece& p, const Piece& q, int depth, Vec2& where) {
    Piece ps[2], qs[2];
    int np = 1, nq = 1;
    ps[0] = p;
    qs[0] = q;
    if (p.dev > 0 && !p.resolved && splittable(p)) {
      const double m = 0.5 * (p.t0 + p.t1);
      ps[0] = make_piece(g_, p.curve, p.t0, m);
      ps[1] = make_piece(g_, p.curve, m, p.t1);
      np = 2;
    }
    if (q.dev > 0 && !q.resolved && splittable(q)) {
      const double m = 0.5 * (q.t0 + q.t1);
      qs[0] = make_piece(g_, q.curve, q.t0, m);
      qs[1] = make_piece(g_, q.curve, m, q.t1);
      nq = 2;
    }
    for (int i = 0; i < np; ++i)
      for (int j = 0; j < nq; ++j) {
        if (meet(ps[i], qs[j], depth + 1, where)) return true;
      }
    return false;
  }

  static bool splittable(const Piece& p) {
    const double m = 0.5 * (p.t0 + p.t1);
    return m > p.t0 && m < p.t1 && p.t1 - p.t0 > 1e-13;
  }

  static constexpr int kDepth = 40;
  static constexpr long kWork = 2000000;
  const Geometry2D& g_;
  long work_ = 0;
};

std::string at(const Vec2& x) {
  std::ostringstream s;
  s.precision(6);
  s << '(' << x.x() << ", " << x.y() << ')';
  return s.str();
}

// Pairs (i, j), i < j, of ranks in order whose pieces' boxes overlap,
// sorted. A uniform grid of rectangular cells over the pieces' bounding box,
// cells about the mean width and height of a box, at most about 4 n of them
// (an axis wanting few cells gives its share to the other, so n stacked
// horizontal lines get thin rows); each box is registered in the cells it
// covers, the grid coarsened while that makes more than 16 n registrations,
// and a pair is reported only in the cell holding the lower corner of the
// two boxes' intersection, so once.
std::vector<std::pair<int, int>> overlapping_pairs(const std::vector<Piece>& pieces, const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  std::vector<std::pair<int, int>> pairs;
  if (n < 2) return pairs;
  Vec2 lo = pieces[0].lo, hi = pieces[0].hi, ext(0, 0);
  for (const Piece& p : pieces) {
    lo = lo.cwiseMin(p.lo);
    hi = hi.cwiseMax(p.hi);
    ext += p.hi - p.lo;
  }
  ext /= n;
  const Vec2 span = hi - lo;
  const double budget = 4.0 * n, root = std::sqrt(budget);
  // wanted cells along an axis: span / mean extent (a zero extent wants as
  // many as the budget allows)
  const auto wanted = [&](double s, double e) { return e > 0 ? std::clamp(s / e, 1.0, budget) : budget; };
  double fx = wanted(span.x(), ext.x()), fy = wanted(span.y(), ext.y());
  if (fx * fy > budget) {
    if (fx < root) fy = budget / fx;
    else if (fy < root) fx = budget / fy;
    else fx = fy = root;
  }
  long nx = std::max(1L, static_cast<long>(fx)), ny = std::max(1L, static_cast<long>(fy));
  double cw = 0, ch = 0;
  const auto cx = [&](double x) {
    return cw > 0 ? std::clamp(static_cast<long>(std::floor((x - lo.x()) / cw)), 0L, nx - 1) : 0L;
  };
  const auto cy = [&](double y) {
    return ch > 0 ? std::clamp(static_cast<long>(std::floor((y - lo.y()) / ch)), 0L, ny - 1) : 0L;
  };
  for (;;) {
    cw = span.x() / nx;
    ch = span.y() / ny;
    double total = 0;
    for (const Piece& p : pieces)
      total += double(cx(p.hi.x()) - cx(p.lo.x()) + 1) * double(cy(p.hi.y()) - cy(p.lo.y()) + 1);
    if (total <= 16.0 * n || (nx == 1 && ny == 1)) break;
    nx = (nx + 1) / 2;
    ny = (ny + 1) / 2;
  }
  std::vector<std::pair<long, int>> reg;  // (cell, rank)
  reg.reserve(2 * static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    const Piece& p = pieces[order[r]];
    const long x0 = cx(p.lo.x()), x1 = cx(p.hi.x()), y0 = cy(p.lo.y()), y1 = cy(p.hi.y());
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y) reg.push_back({x * ny + y, r});
  }
  std::sort(reg.begin(), reg.end());
  for (std::size_t a = 0; a < reg.size();) {
    std::size_t b = a;
    while (b < reg.size() && reg[b].first == reg[a].first) ++b;
    const long c = reg[a].first;
    for (std::size_t u = a; u < b; ++u)
      for (std::size_t v = u + 1; v < b; ++v) {
        const Piece& p = pieces[order[reg[u].second]];
        const Piece& q = pieces[order[reg[v].second]];
        if (!boxes_overlap(p, q)) continue;
        // the cell of the intersection's lower corner reports the pair
        if (cx(std::max(p.lo.x(), q.lo.x())) * ny + cy(std::max(p.lo.y(), q.lo.y())) != c) continue;
        pairs.push_back({reg[u].second, reg[v].second});  // ranks ascending (reg sorted)
      }
    a = b;
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

void check_crossings(const Geometry2D& g) {
  // initial polylines: 8 pieces per smooth part of a curve, halved while a
  // piece strays from its chord by more than 5 % of its length
  std::vector<Piece> pieces;
  for (std::size_t ci = 0; ci < g.curves.size(); ++ci) {
    const Curve& c = g.curves[ci].curve;
    const int parts = c.kind() == CurveKind::Line ? 1 : 8;
    const auto& br = c.breaks();
    for (std::size_t b = 0; b + 1 < br.size(); ++b)
      for (int k = 0; k < parts; ++k) {
        std::vector<std::pair<double, double>> todo = {
            {br[b] + (br[b + 1] - br[b]) * k / parts, k + 1 == parts ? br[b + 1] : br[b] + (br[b + 1] - br[b]) * (k + 1) / parts}};
        while (!todo.empty()) {
          auto [t0, t1] = todo.back();
          todo.pop_back();
          const Piece p = make_piece(g, static_cast<int>(ci), t0, t1);
          if (p.dev > 0.05 * (p.b - p.a).norm() && t1 - t0 > 1e-4) {
            const double m = 0.5 * (t0 + t1);
            todo.push_back({m, t1});
            todo.push_back({t0, m});
          } else {
            pieces.push_back(p);
          }
        }
      }
  }
  // The pairs of pieces whose boxes overlap, examined in the order of an x
  // sweep (pieces sorted by lo.x, pair (i, j) with i < j in that order,
  // lexicographically), so the first crossing reported does not depend on
  // the grid.
  std::vector<int> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pieces[a].lo.x() < pieces[b].lo.x(); });
  const std::vector<std::pair<int, int>> pairs = overlapping_pairs(pieces, order);
  Checker chk(g);
  for (const auto& [i, j] : pairs) {
    const Piece& p = pieces[order[i]];
    const Piece& q = pieces[order[j]];
    Vec2 where;
    if (!chk.meet(p, q, 0, where)) continue;
    const GeomCurve& a = g.curves[std::min(p.curve, q.curve)];
    const GeomCurve& b = g.curves[std::max(p.curve, q.curve)];
    if (p.curve == q.curve) throw InputError(a.loc, "this segment intersects itself near " + at(where));
    throw InputError(b.loc, "this segment crosses the segment of line " + std::to_string(a.loc.line) + " near " +
                                at(where));
  }
}

}  // namespace mg::geom2d
