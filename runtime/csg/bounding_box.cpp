// How boundedness is decided:
// 1. Interval rules on the tree (Geometry::interval_bbox): spheres, ellipsoids
//    and tori are bounded, axis-parallel half-spaces bound one side of one
//    axis, cylinders bound the axes perpendicular to them, And intersects,
//    Or unites. If every side is finite this is a proof of boundedness.
// 2. Otherwise the solid is examined on a large cube B of half-size
//    10 * scale + 1, where scale is the largest coordinate or length in the
//    primitives' data, or on the file's boundingbox if it has one (clipped
//    by the finite sides of step 1). The faces of B
//    on the infinite sides are bisected (quadtree, localization of
//    section 3.1.1); if some face cell is not certainly empty the solid
//    reaches the boundary of B and is reported unbounded (conservatively).
//    If all are empty, the solid's part inside B is bounded by B; the box is
//    then the union of the non-empty cells of an octree of B.
//    This assumes that no component of the solid lies entirely outside B,
//    which holds for Boolean combinations of these primitives unless their
//    intersections lie far beyond their defining data (nearly parallel
//    planes); such files get a conservative "unbounded" or a box of B.
#include "csg/bounding_box.h"

#include <cmath>

#include "csg/localize.h"

namespace mg::csg {

namespace {

// Splits b in halves along every axis of positive extent (8, 4 or 2 boxes).
std::vector<Box> split(const Box& b) {
  std::vector<Box> out{b};
  Vec3 c = b.center();
  for (int k = 0; k < 3; ++k) {
    if (!(b.hi[k] > b.lo[k])) continue;
    std::vector<Box> next;
    for (const Box& x : out) {
      Box l = x, h = x;
      l.hi[k] = c[k];
      h.lo[k] = c[k];
      next.push_back(l);
      next.push_back(h);
    }
    out.swap(next);
  }
  return out;
}

// True if the solid certainly misses the (flat) face box.
bool face_empty(const Geometry& g, const LocalModel& m, const Box& b, int depth) {
  LocalModel lm = localize(g, m, b);
  if (lm.empty()) return true;
  if (lm.full() || depth == 0) return false;
  for (const Box& c : split(b))
    if (!face_empty(g, lm, c, depth - 1)) return false;
  return true;
}

void collect(const Geometry& g, const LocalModel& m, const Box& b, int depth, Box* acc,
             bool* any) {
  LocalModel lm = localize(g, m, b);
  if (lm.empty()) return;
  if (lm.full() || depth == 0) {
    if (!*any) *acc = b;
    acc->lo = acc->lo.cwiseMin(b.lo);
    acc->hi = acc->hi.cwiseMax(b.hi);
    *any = true;
    return;
  }
  for (const Box& c : split(b)) collect(g, lm, c, depth - 1, acc, any);
}

}  // namespace

bool solid_bounding_box(const Geometry& g, int root, Box* out, const Box* region) {
  Box ib = g.interval_bbox(root);
  if (ib.lo.allFinite() && ib.hi.allFinite()) {
    *out = ib;
    out->hi = out->hi.cwiseMax(out->lo);  // an empty solid gets a flat box
    return true;
  }
  double L = 10 * g.scale() + 1;
  Box B = region ? *region : Box(Vec3::Constant(-L), Vec3::Constant(L));
  for (int k = 0; k < 3; ++k) {
    if (std::isfinite(ib.lo[k])) B.lo[k] = ib.lo[k];
    if (std::isfinite(ib.hi[k])) B.hi[k] = ib.hi[k];
    if (B.lo[k] > B.hi[k]) B.hi[k] = B.lo[k];
  }
  LocalModel all = localize(g, g.nodes, root, B);
  if (all.empty()) {
    *out = Box(B.lo, B.lo);
    return true;
  }
  for (int k = 0; k < 3; ++k) {
    for (int side = 0; side < 2; ++side) {
      double v = side ? ib.hi[k] : ib.lo[k];
      if (std::isfinite(v)) continue;
      Box f = B;
      if (side) f.lo[k] = f.hi[k];
      else f.hi[k] = f.lo[k];
      if (!face_empty(g, all, f, 8)) return false;
    }
  }
  bool any = false;
  Box acc = B;
  collect(g, all, B, 6, &acc, &any);
  *out = any ? acc : Box(B.lo, B.lo);
  return true;
}

}  // namespace mg::csg
