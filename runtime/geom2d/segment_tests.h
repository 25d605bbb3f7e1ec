// Exact tests on straight segments (through geom/predicates.h), shared by
// the crossing check of the input curves and the check of the subdivided
// boundary.
#pragma once

#include <algorithm>

#include "geom/predicates.h"
#include "geom2d/curve.h"

namespace mg::geom2d {

inline int orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return mg::pred::orient2d(a.data(), b.data(), c.data());
}

// For collinear p, q, r: is r on the closed segment pq?
inline bool on_segment(const Vec2& p, const Vec2& q, const Vec2& r) {
  return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
         r.y() <= std::max(p.y(), q.y());
}

// Exact: do the closed segments ab and cd have a common point?
inline bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Exact, for segments s-u and s-v sharing the end point s: do they have a
// common point other than s? Only if they overlap along a line.
inline bool overlap_beyond_shared(const Vec2& s, const Vec2& u, const Vec2& v) {
  if (orient(s, u, v) != 0) return false;
  return (u - s).dot(v - s) > 0;  // same direction from s
}

// Exact: do segments ab and cd meet anywhere but at a common end point?
inline bool segments_meet_elsewhere(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if ((a == c && b == d) || (a == d && b == c)) return true;
  if (a == c) return overlap_beyond_shared(a, b, d);
  if (a == d) return overlap_beyond_shared(a, b, c);
  if (b == c) return overlap_beyond_shared(b, a, d);
  if (b == d) return overlap_beyond_shared(b, a, c);
  return segments_meet(a, b, c, d);
}

}  // namespace mg::geom2d
