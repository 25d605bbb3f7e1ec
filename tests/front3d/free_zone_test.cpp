// Unit tests of the 3D free-zone tests (exact hull construction, point and
// triangle against a convex hull) on constructed degenerate configurations:
// coplanar, touching, shared edge, shared corner; and of the front's
// cancellation hash and the loose octree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>

#include "front3d/box_tree3d.h"
#include "front3d/free_zone3d.h"
#include "front3d/front3d.h"
#include "geom/intersect.h"

namespace mg::front3d {
namespace {

// The unit cube's 8 corners (coplanar facets: each square is two or more
// overlapping triangles).
std::vector<double> cube_corners() {
  std::vector<double> v;
  for (int i = 0; i < 8; ++i) v.insert(v.end(), {double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  return v;
}

TEST(FreeZone, HullOfCubeCorners) {
  auto h = convex_hull_3d(cube_corners());
  ASSERT_TRUE(h);
  EXPECT_EQ(h->xyz.size(), 24u);
  const double in[3] = {0.5, 0.5, 0.5}, face[3] = {0.5, 0.5, 1}, corner[3] = {1, 1, 1},
               edge[3] = {1, 0.5, 0}, out[3] = {0.5, 0.5, 1.0000001}, far[3] = {3, 3, 3};
  EXPECT_TRUE(point_blocks(in, *h));
  EXPECT_TRUE(point_blocks(face, *h));    // on a facet: in the closed hull
  EXPECT_TRUE(point_blocks(corner, *h));
  EXPECT_TRUE(point_blocks(edge, *h));
  EXPECT_FALSE(point_blocks(out, *h));
  EXPECT_FALSE(point_blocks(far, *h));
  EXPECT_EQ(geom::point_in_convex_hull(in, *h), geom::Location::Inside);
  EXPECT_EQ(geom::point_in_convex_hull(face, *h), geom::Location::Boundary);
}

TEST(FreeZone, HullDropsInnerPointsAndRejectsFlatSets) {
  std::vector<double> v = cube_corners();
  v.insert(v.end(), {0.5, 0.5, 0.5});  // strictly inside
  v.insert(v.end(), {0.5, 0.5, 1.0});  // on a facet
  auto h = convex_hull_3d(v);
  ASSERT_TRUE(h);
  // The inner point carries no facet; the facet point may (coplanar facets).
  for (size_t i = 0; i < h->xyz.size(); i += 3)
    EXPECT_FALSE(h->xyz[i] == 0.5 && h->xyz[i + 1] == 0.5 && h->xyz[i + 2] == 0.5);
  // All coplanar: no volume.
  const std::vector<double> flat = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.3, 0.2, 0};
  EXPECT_FALSE(convex_hull_3d(flat));
  // Collinear and repeated points.
  const std::vector<double> line = {0, 0, 0, 1, 1, 1, 2, 2, 2, 1, 1, 1};
  EXPECT_FALSE(convex_hull_3d(line));
}

TEST(FreeZone, TrianglesAgainstACube) {
  auto h = convex_hull_3d(cube_corners());
  ASSERT_TRUE(h);
  auto blocks = [&](std::array<double, 9> t) {
    const bool r = triangle_blocks(&t[0], &t[3], &t[6], *h);
    // The prefilters of triangle_blocks agree with the full exact test.
    EXPECT_EQ(r, geom::triangle_meets_convex_hull(&t[0], &t[3], &t[6], *h));
    return r;
  };
  // Far away; through the middle; corner strictly inside.
  EXPECT_FALSE(blocks({5, 5, 5, 6, 5, 5, 5, 6, 5}));
  EXPECT_TRUE(blocks({-1, 0.5, 0.5, 2, 0.5, 0.5, 0.5, 0.6, 3}));
  EXPECT_TRUE(blocks({0.5, 0.5, 0.5, 3, 3, 3, 3, 0, 3}));
  // Coplanar with a facet, flat against it (overlapping it): touches only.
  EXPECT_FALSE(blocks({0.2, 0.2, 1, 0.8, 0.2, 1, 0.5, 0.8, 1}));
  EXPECT_FALSE(blocks({-1, -1, 0, 3, -1, 0, -1, 3, 0}));
  // Shared edge, outward (a neighbour face beyond the edge): touches.
  EXPECT_FALSE(blocks({0, 0, 0, 1, 0, 0, 0.5, -1, 0.5}));
  EXPECT_FALSE(blocks({0, 0, 0, 1, 0, 0, 0.5, -1, 0}));   // coplanar continuation
  // Shared edge, folded inward: meets the interior.
  EXPECT_TRUE(blocks({0, 0, 0, 1, 0, 0, 0.5, 0.5, 0.5}));
  // Shared corner, outside; through the corner into the cube.
  EXPECT_FALSE(blocks({1, 1, 1, 2, 1, 1, 1, 2, 1}));
  EXPECT_TRUE(blocks({1, 1, 1, 0.2, 0.3, 0.4, 2, 2, 0.5}));
  EXPECT_FALSE(blocks({-1, 0, 1, 2, 0, 1, 0.5, -1, 2}));  // touches the edge y=0,z=1
  // Every corner outside, edges outside, but the face cuts a corner off.
  EXPECT_TRUE(blocks({1.5, 1.5, -0.3, 1.5, -0.3, 1.5, -0.3, 1.5, 1.5}));
  // The plane x+y+z = 3 touches the cube at its corner (1,1,1) only.
  EXPECT_FALSE(blocks({1.5, 1.5, 0, 1.5, 0, 1.5, 0, 1.5, 1.5}));
  // Degenerate triangles: a segment through the interior; a point inside;
  // a segment along an edge.
  EXPECT_TRUE(blocks({-1, 0.5, 0.5, 2, 0.5, 0.5, 2, 0.5, 0.5}));
  EXPECT_TRUE(blocks({0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}));
  EXPECT_FALSE(blocks({0, 0, 0, 1, 0, 0, 1, 0, 0}));
}

// Random triangles with lattice coordinates (many exact degeneracies)
// against random lattice hulls: the prefilters never change the answer.
TEST(FreeZone, PrefiltersAgreeWithFullTestOnLattice) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(0, 4);
  int tested = 0, hits = 0;
  for (int round = 0; round < 120; ++round) {
    std::vector<double> pts;
    for (int i = 0; i < 7; ++i)
      for (int k = 0; k < 3; ++k) pts.push_back(c(rng));
    auto h = convex_hull_3d(pts);
    if (!h) continue;
    for (int t = 0; t < 40; ++t) {
      double tri[9];
      for (double& x : tri) x = c(rng);
      const bool full = geom::triangle_meets_convex_hull(tri, tri + 3, tri + 6, *h);
      EXPECT_EQ(triangle_blocks(tri, tri + 3, tri + 6, *h), full);
      ++tested;
      hits += full;
    }
  }
  EXPECT_GT(tested, 2000);
  EXPECT_GT(hits, 200);
}

// build_hull_3d (the hinted, storage-reusing hull) gives exactly the hull of
// convex_hull_3d: same corners and facets in the same order, same edges and
// box, whether its hint is fresh, stale (corners moved past a facet) or from
// a degenerate (lattice) set; tet_hull matches ConvexHull on the tet.
TEST(FreeZone, HintedHullEqualsBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> lat(0, 2);
  HullHint hint;
  geom::ConvexHull out = unit_tet_hull();
  int from_hint = 0;
  std::vector<double> base;
  for (int i = 0; i < 8 * 3; ++i) base.push_back(u(rng));
  for (int round = 0; round < 600; ++round) {
    std::vector<double> pts = base;
    const double amp = round % 3 == 0 ? 0.5 : 0.01;  // small moves keep the hint
    for (double& x : pts) x += amp * u(rng);
    if (round % 7 == 0)  // lattice corners: coplanar facets, inner points
      for (double& x : pts) x = lat(rng);
    const std::vector<int> before = hint.facets;
    auto ref = convex_hull_3d(pts);
    const bool ok = build_hull_3d(pts, out, &hint);
    ASSERT_EQ(ok, ref.has_value());
    if (!ok) continue;
    from_hint += hint.facets == before && !before.empty();
    EXPECT_EQ(out.xyz, ref->xyz);
    EXPECT_EQ(out.facets, ref->facets);
    EXPECT_EQ(out.edges, ref->edges);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(out.lo[k], ref->lo[k]);
      EXPECT_EQ(out.hi[k], ref->hi[k]);
    }
  }
  EXPECT_GT(from_hint, 100);
  const double t[12] = {0, 0, 0, 2, 0, 0, 0, 1, 0, 0.3, 0.2, 1};
  const int facets[12] = {0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3};
  const geom::ConvexHull ref(std::span<const double>(t, 12), facets);
  tet_hull(t, t + 3, t + 6, t + 9, out);
  EXPECT_EQ(out.xyz, ref.xyz);
  EXPECT_EQ(out.facets, ref.facets);
  EXPECT_EQ(out.edges, ref.edges);
}

// Triangles with a corner at a hull corner (the tangent-cone decision of
// triangle_blocks) against the full separating-axis test, on lattice hulls
// (coplanar facets, shared edges) and random real hulls.
TEST(FreeZone, SharedCornerDecisionAgreesWithFullTest) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> c(0, 4);
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0, hits = 0, misses = 0;
  for (int round = 0; round < 300; ++round) {
    const bool lattice = round % 2 == 0;
    std::vector<double> pts;
    for (int i = 0; i < 7; ++i)
      for (int k = 0; k < 3; ++k) pts.push_back(lattice ? c(rng) : u(rng));
    auto h = convex_hull_3d(pts);
    if (!h) continue;
    const int nv = static_cast<int>(h->xyz.size() / 3);
    for (int t = 0; t < 30; ++t) {
      double tri[9];
      for (double& x : tri) x = lattice ? c(rng) : 2 * u(rng);
      const int v = static_cast<int>(rng() % nv), k = static_cast<int>(rng() % 3);
      for (int i = 0; i < 3; ++i) tri[3 * k + i] = h->xyz[3 * v + i];
      if (t % 3 == 0) {  // a second corner at a neighbouring hull corner: a shared edge
        const auto& e = h->edges[rng() % h->edges.size()];
        for (int i = 0; i < 3; ++i) {
          tri[3 * k + i] = h->xyz[3 * e.first + i];
          tri[3 * ((k + 1) % 3) + i] = h->xyz[3 * e.second + i];
        }
      }
      const bool full = geom::triangle_meets_convex_hull(tri, tri + 3, tri + 6, *h);
      ASSERT_EQ(triangle_blocks(tri, tri + 3, tri + 6, *h), full) << "round " << round << " t " << t;
      ++tested;
      hits += full;
      misses += !full;
    }
  }
  EXPECT_GT(tested, 5000);
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 500);
}

TEST(Front, CancellationAndOrder) {
  Front f;
  int a = -1, b = -1, c = -1, id = -1;
  EXPECT_EQ(f.add(0, 1, 2, 1, &a), Front::Add::Added);
  EXPECT_EQ(f.add(1, 2, 3, 2, &b), Front::Add::Added);
  EXPECT_EQ(f.add(2, 3, 4, 1, &c), Front::Add::Added);
  EXPECT_EQ(f.size(), 3);
  EXPECT_EQ(f.find(1, 2, 0), a);  // rotations are the same face
  EXPECT_EQ(f.find(0, 2, 1), -1); // the reverse is not
  EXPECT_EQ(f.find_reverse(0, 2, 1), a);
  EXPECT_EQ(f.add(2, 0, 1, 1, &id), Front::Add::Duplicate);
  EXPECT_EQ(id, a);
  // Lowest class first, FIFO within a class.
  EXPECT_EQ(f.pop(), a);
  EXPECT_EQ(f.pop(), c);
  EXPECT_EQ(f.pop(), b);
  EXPECT_EQ(f.pop(), -1);
  f.requeue(b, 1);
  f.requeue(a, 3);
  EXPECT_EQ(f.pop(), b);
  // Adding the reverse cancels both.
  EXPECT_EQ(f.add(0, 2, 1, 1, &id), Front::Add::Cancelled);
  EXPECT_EQ(id, a);
  EXPECT_EQ(f.size(), 2);
  EXPECT_EQ(f.find(0, 1, 2), -1);
  EXPECT_EQ(f.pop(), -1);  // a's queue entry died with it; b, c are out
}

// The face table under many adds, cancels and removes (growth and the
// backward-shift deletion of its open addressing), against a plain map.
TEST(Front3d, FindMatchesMapUnderChurn) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> pt(0, 60);
  Front f;
  std::map<std::array<Index, 3>, int> want;  // sorted triple -> face
  auto key = [](Index a, Index b, Index c) {
    std::array<Index, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (int it = 0; it < 40000; ++it) {
    Index a = pt(rng), b = pt(rng), c = pt(rng);
    if (a == b || b == c || a == c) continue;
    if (it % 3 == 2 && !want.empty()) {  // remove a random live face
      auto w = want.begin();
      std::advance(w, static_cast<long>(rng() % want.size()));
      f.remove(w->second);
      want.erase(w);
      continue;
    }
    int id = -1;
    const auto r = f.add(a, b, c, 1, &id);
    auto w = want.find(key(a, b, c));
    if (w == want.end()) {
      ASSERT_EQ(r, Front::Add::Added);
      want[key(a, b, c)] = id;
    } else if (f.num_slots() > id && f.face(id).alive) {
      ASSERT_EQ(r, Front::Add::Duplicate);  // same orientation (any rotation)
    } else {
      ASSERT_EQ(r, Front::Add::Cancelled);
      want.erase(w);
    }
    ASSERT_EQ(f.size(), static_cast<int>(want.size()));
  }
  for (const auto& [k, g] : want) {
    const auto& v = f.face(g).v;
    EXPECT_EQ(f.find(v[0], v[1], v[2]), g);
    EXPECT_EQ(f.find(v[1], v[2], v[0]), g);
    EXPECT_EQ(f.find_reverse(v[0], v[1], v[2]), -1);
  }
  int alive = 0;
  for (int g = 0; g < f.num_slots(); ++g)
    if (f.face(g).alive) {
      ++alive;
      const auto& v = f.face(g).v;
      EXPECT_EQ(want.at(key(v[0], v[1], v[2])), g);
    }
  EXPECT_EQ(alive, static_cast<int>(want.size()));
  EXPECT_GT(alive, 100);
}

TEST(BoxTree3d, QueriesMatchBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 10), s(0, 0.8);
  BoxTree3d tree({0, 0, 0}, {10, 10, 10});
  std::vector<std::array<double, 6>> box(2000);
  std::vector<char> in(box.size(), 0);
  for (size_t i = 0; i < box.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      box[i][k] = u(rng) - (i % 50 == 0 ? 5 : 0);  // some outside the root
      box[i][3 + k] = box[i][k] + s(rng) * (i % 97 == 0 ? 10 : 1);
    }
    tree.insert(int(i), &box[i][0], &box[i][3]);
    in[i] = 1;
  }
  for (size_t i = 0; i < box.size(); i += 3) tree.remove(int(i)), in[i] = 0;
  // Some removed ones come back elsewhere (nodes that were emptied get
  // items again: their items' box starts afresh).
  for (size_t i = 0; i < box.size(); i += 9) {
    for (int k = 0; k < 3; ++k) {
      box[i][k] = u(rng);
      box[i][3 + k] = box[i][k] + s(rng);
    }
    tree.insert(int(i), &box[i][0], &box[i][3]);
    in[i] = 1;
  }
  for (int q = 0; q < 200; ++q) {
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = u(rng) - 1, hi[k] = lo[k] + s(rng) * 3;
    std::vector<int> got;
    tree.query(lo, hi, got);
    std::sort(got.begin(), got.end());
    std::vector<int> want;
    for (size_t i = 0; i < box.size(); ++i) {
      bool hit = in[i];
      for (int k = 0; k < 3 && hit; ++k) hit = box[i][k] <= hi[k] && lo[k] <= box[i][3 + k];
      if (hit) want.push_back(int(i));
    }
    EXPECT_EQ(got, want);
  }
  EXPECT_EQ(tree.size(), int(std::count(in.begin(), in.end(), 1)));
}

// Triangles carry their corners and vertex ids; the float pre-test of the
// scan keeps boxes that touch the query exactly (closed boxes), at values
// floats cannot represent.
TEST(BoxTree3d, TrianglesCarryCornersAndTouchingBoxesCount) {
  BoxTree3d tree({0, 0, 0}, {1, 1, 1});
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1), s(0, 0.05);
  std::vector<std::array<double, 9>> x(500);
  for (size_t i = 0; i < x.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) x[i][3 * c + k] = (c == 0 ? u(rng) : x[i][k] + s(rng));
    const std::int32_t v[3] = {int(3 * i), int(3 * i + 1), int(3 * i + 2)};
    tree.insert_triangle(int(i), v, x[i].data());
  }
  int touching = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    // The query box ends exactly where triangle i's box begins (in x).
    const double lo0 = std::min({x[i][0], x[i][3], x[i][6]});
    const double lo[3] = {lo0 - 0.01, 0, 0}, hi[3] = {lo0, 1.1, 1.1};
    bool seen = false;
    tree.visit(lo, hi, [&](const BoxTree3d::Item& it) {
      if (it.id != int(i)) return;
      seen = true;
      for (int k = 0; k < 9; ++k) EXPECT_EQ(it.x[k], x[i][k]);
      EXPECT_EQ(it.v[0], int(3 * i));
      EXPECT_EQ(it.v[2], int(3 * i + 2));
    });
    EXPECT_TRUE(seen) << i;
    touching += seen;
    // One ulp short of it: not met.
    const double hi2[3] = {std::nextafter(lo0, -1.0), 1.1, 1.1};
    bool seen2 = false;
    tree.visit(lo, hi2, [&](const BoxTree3d::Item& it) { seen2 |= it.id == int(i); });
    EXPECT_FALSE(seen2) << i;
  }
  EXPECT_EQ(touching, 500);
}

// Every side of the scan's box test (the float pre-test takes the six
// comparisons as two compares of four lanes with SSE2): a query ending
// exactly where a triangle's box begins or ends, on each axis and at either
// end, meets it; one ulp short of it does not.
TEST(BoxTree3d, TouchingOnEverySideCounts) {
  BoxTree3d tree({0, 0, 0}, {1, 1, 1});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.1, 0.9), s(0, 0.05);
  std::vector<std::array<double, 9>> x(200);
  for (size_t i = 0; i < x.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) x[i][3 * c + k] = (c == 0 ? u(rng) : x[i][k] + s(rng));
    const std::int32_t v[3] = {int(3 * i), int(3 * i + 1), int(3 * i + 2)};
    tree.insert_triangle(int(i), v, x[i].data());
  }
  auto meets = [&](int i, const double* lo, const double* hi) {
    bool seen = false;
    tree.visit(lo, hi, [&](const BoxTree3d::Item& it) { seen |= it.id == i; });
    return seen;
  };
  int touching = 0, short_of = 0;
  for (size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double blo = std::min({x[i][k], x[i][3 + k], x[i][6 + k]});
      const double bhi = std::max({x[i][k], x[i][3 + k], x[i][6 + k]});
      double lo[3] = {-1, -1, -1}, hi[3] = {2, 2, 2};
      hi[k] = blo, lo[k] = blo - 0.01;  // the query ends at the box's low side
      touching += meets(int(i), lo, hi);
      hi[k] = std::nextafter(blo, -1.0);
      short_of += meets(int(i), lo, hi);
      lo[k] = bhi, hi[k] = bhi + 0.01;  // it begins at the box's high side
      touching += meets(int(i), lo, hi);
      lo[k] = std::nextafter(bhi, 2.0);
      short_of += meets(int(i), lo, hi);
    }
  EXPECT_EQ(touching, 6 * 200);
  EXPECT_EQ(short_of, 0);
}

}  // namespace
}  // namespace mg::front3d
