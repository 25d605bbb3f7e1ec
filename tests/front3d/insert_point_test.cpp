// insert_point: a point inside a tet, on a face between two, on an edge,
// at a vertex, on the boundary and outside; the mesh stays valid
// (check_volume_mesh: positive, conforming, boundary = surface, volume).
#include <gtest/gtest.h>

#include "check/mesh_check.h"
#include "front3d/insert_point.h"
#include "mesh/mesh_samples.h"

using namespace mg;
using mg::front3d::insert_point;
using mg::front3d::InsertedPoint;
using mg::samples::cube6;

namespace {

// Every tet of the mesh that has vertex v.
int tets_at(const Mesh& m, Index v) {
  int n = 0;
  for (const Tet& t : m.tets())
    for (Index w : t.v) n += w == v;
  return n;
}

}  // namespace

TEST(InsertPoint, InsideAFaceAnEdgeAndAtAVertex) {
  struct Case {
    Vec3 p;
    int split;  // tets replaced
  };
  // cube6: six tets around the diagonal (0,0,0)-(1,1,1).
  const Case cases[] = {
      {{0.6, 0.3, 0.1}, 1},   // inside one tet
      {{0.5, 0.5, 0.25}, 2},  // on a face the two tets share (x = y)
      {{0.4, 0.4, 0.4}, 6},   // on the diagonal: all six
  };
  for (const Case& c : cases) {
    Mesh m = cube6();
    const Index n0 = m.num_points();
    const Index t0 = m.num_tets();
    const InsertedPoint ip = insert_point(m, c.p);
    ASSERT_TRUE(ip.ok) << ip.error;
    EXPECT_EQ(ip.index, n0);
    EXPECT_EQ(m.point(ip.index), c.p);
    EXPECT_EQ(ip.tets_split, c.split);
    // Inside a tet 1 -> 4, on a face 2 x (1 -> 3), on an edge each -> 2.
    const int made = c.split == 1 ? 4 : c.split == 2 ? 6 : 12;
    EXPECT_EQ(m.num_tets(), t0 - c.split + made);
    EXPECT_EQ(tets_at(m, ip.index), made);
    const check::Report r = check::check_volume_mesh(m);
    EXPECT_TRUE(r.ok) << r.to_string();
  }
  Mesh m = cube6();
  const InsertedPoint at = insert_point(m, m.point(0));
  ASSERT_TRUE(at.ok);
  EXPECT_EQ(at.index, 0);
  EXPECT_EQ(at.tets_split, 0);
}

TEST(InsertPoint, RefusesBoundaryAndOutside) {
  Mesh m = cube6();
  const Index t0 = m.num_tets();
  InsertedPoint b = insert_point(m, {0.5, 0.25, 0.0});
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.error, "it lies on the boundary of the mesh");
  InsertedPoint o = insert_point(m, {2, 0.5, 0.5});
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.error, "it lies outside the mesh (between a curved surface and the triangles meshing it?)");
  EXPECT_EQ(m.num_tets(), t0);  // untouched
  EXPECT_TRUE(check::check_volume_mesh(m).ok);
}
