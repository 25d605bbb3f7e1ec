// Parser and builder: every diagnostic with its exact text and position,
// and all example files parse.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "csg/localize.h"
#include "csg/parse.h"
#include "parse_errors.h"

using namespace mg::csg;
using mg::csg::test::error_of;

namespace {

const std::string kHead = "algebraic3d\n";

}  // namespace

TEST(CsgParser, ParsesSimpleFile) {
  Geometry g = parse_string(kHead +
                                "solid a = sphere (0, 0, 0; 1) and not plane (0,0,0; 0,0,1) -maxh=0.5;\n"
                                "tlo a -col=[1,0.5,0];\n",
                            "t.geo");
  ASSERT_EQ(g.tlos.size(), 1u);
  EXPECT_EQ(g.tlos[0].name, "a");
  ASSERT_TRUE(g.tlos[0].flags.col.has_value());
  EXPECT_DOUBLE_EQ((*g.tlos[0].flags.col)[1], 0.5);
  EXPECT_DOUBLE_EQ(*g.solids[0].flags.maxh, 0.5);
  EXPECT_EQ(g.num_surfaces(), 2);
  // Bounded by the sphere.
  EXPECT_NEAR(g.tlos[0].bbox.lo[0], -1, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[2], 1, 1e-12);
}

TEST(CsgParser, PrecedenceOrAndNot) {
  // a or b and not c  ==  a or (b and (not c))
  Geometry g = parse_string(kHead +
                                "solid s = sphere(0,0,0;1) or sphere(5,0,0;1) and not sphere(5,0,0;0.5);\n"
                                "tlo s;\n",
                            "t.geo");
  int root = g.tlos[0].node;
  EXPECT_EQ(g.inside(root, Vec3(0, 0, 0)), Tri::Yes);   // in a
  EXPECT_EQ(g.inside(root, Vec3(5, 0, 0)), Tri::No);    // in the hole of b
  EXPECT_EQ(g.inside(root, Vec3(5.8, 0, 0)), Tri::Yes); // in b, outside c
  Geometry h = parse_string(kHead +
                                "solid s = (sphere(0,0,0;1) or sphere(5,0,0;1)) and not sphere(0,0,0;0.5);\n"
                                "tlo s;\n",
                            "t.geo");
  EXPECT_EQ(h.inside(h.tlos[0].node, Vec3(0, 0, 0)), Tri::No);
}

TEST(CsgParser, NumbersAndArithmetic) {
  Geometry g = parse_string(kHead + "solid s = sphere(-1.5e0, +.5, 2*3-6; 10/4);\ntlo s;\n", "t.geo");
  EXPECT_NEAR(g.tlos[0].bbox.lo[0], -1.5 - 2.5, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[1], 0.5 + 2.5, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[2], 2.5, 1e-12);
}

TEST(CsgParser, SharesIdenticalSurfaces) {
  // The same plane with opposite normals, and a sphere used twice.
  Geometry g = parse_string(kHead +
                                "solid a = sphere(0,0,0;2) and plane(0,0,0;1,0,0);\n"
                                "solid b = sphere(0,0,0;2) and plane(0,0,0;-2,0,0);\n"
                                "tlo a; tlo b;\n",
                            "t.geo");
  EXPECT_EQ(g.num_surfaces(), 2);
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(-1, 0, 0)), Tri::Yes);
  EXPECT_EQ(g.inside(g.tlos[1].node, Vec3(-1, 0, 0)), Tri::No);
  EXPECT_EQ(g.inside(g.tlos[1].node, Vec3(1, 0, 0)), Tri::Yes);
}

TEST(CsgParser, BoundaryConditionFlag) {
  Geometry g = parse_string(kHead + "solid a = orthobrick(0,0,0;1,1,1) -bc=3;\ntlo a;\n", "t.geo");
  ASSERT_EQ(g.num_surfaces(), 6);
  for (int s = 0; s < 6; ++s) EXPECT_EQ(g.surface_bc[s], 3);
}

// Netgen's names: -bcname on a solid names its surfaces (the first solid
// that names a surface wins, as with -bc), -material on a tlo; -col and
// -transparent are kept.
TEST(CsgParser, NamesAndColours) {
  Geometry g = parse_string(kHead +
                                "solid in = plane(0,0,0; -1,0,0) -bcname=inlet;\n"
                                "solid box = orthobrick(0,0,0; 1,1,1) and in -bc=3 -bcname=cylinder;\n"
                                "tlo box -material=steel -col=[1, 0, 0.5] -transparent;\n",
                            "t.geo");
  ASSERT_EQ(g.num_surfaces(), 6);
  EXPECT_EQ(g.surface_bcname[0], "inlet");
  for (int s = 1; s < 6; ++s) EXPECT_EQ(g.surface_bcname[s], "cylinder") << s;  // a primitive's word is a name too
  EXPECT_EQ(g.surface_bcname_loc[0].line, 2);
  EXPECT_EQ(g.surface_bcname_loc[0].col, 33);
  ASSERT_TRUE(g.tlos[0].flags.material.has_value());
  EXPECT_EQ(*g.tlos[0].flags.material, "steel");
  EXPECT_EQ(*g.tlos[0].flags.col, (std::array<double, 3>{1, 0, 0.5}));
  EXPECT_TRUE(g.tlos[0].flags.transparent);
  // The face's bc and name: surface 0 has its -bc from the box (3).
  EXPECT_EQ(g.face_bc(0, 1, 0).bc, 3);
  EXPECT_EQ(g.face_bc(0, 1, 0).name, "inlet");
  EXPECT_EQ(g.face_bc(4, 1, 0).name, "cylinder");
}

// Netgen's boundarycondition SOLID TLO N; and boundaryconditionname SOLID
// TLO NAME;: the faces of SOLID's surfaces next to TLO's domain.
TEST(CsgParser, BoundaryConditionStatements) {
  Geometry g = parse_string(kHead +
                                "solid box = orthobrick(0,0,0; 4,4,4);\n"
                                "solid ball = sphere(2,2,2; 1);\n"
                                "solid rest = box and not ball;\n"
                                "tlo rest; tlo ball;\n"
                                "boundaryconditionname ball rest iface;\n"
                                "boundarycondition box rest 9;\n"
                                "boundarycondition ball ball 12;\n",
                            "t.geo");
  ASSERT_EQ(g.bc_changes.size(), 3u);
  EXPECT_EQ(g.bc_changes[0].domain, 1);
  EXPECT_EQ(g.bc_changes[2].domain, 2);
  const int sphere = g.num_surfaces() - 1;  // added after the brick's six planes
  EXPECT_EQ(g.face_bc(0, 1, 0).bc, 9);
  EXPECT_EQ(g.face_bc(0, 1, 0).name, "");
  const Geometry::FaceBc f = g.face_bc(sphere, 2, 1);  // the interface: ball inside, rest outside
  EXPECT_EQ(f.bc, 12);
  EXPECT_EQ(f.name, "iface");
  EXPECT_EQ(f.name_loc.line, 6);
  // A face next to neither domain keeps the surface's own.
  EXPECT_EQ(g.face_bc(sphere, 3, 0).bc, sphere + 1);
  EXPECT_EQ(g.face_bc(sphere, 3, 0).name, "");
}

TEST(CsgParser, ExamplesParse) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MESHER_SOURCE_DIR) / "examples/csg")) {
    if (e.path().extension() != ".geo") continue;
    SCOPED_TRACE(e.path().string());
    Geometry g = parse_file(e.path().string());
    EXPECT_GE(g.tlos.size(), 1u);
    for (const auto& t : g.tlos) EXPECT_TRUE(t.bbox.lo.allFinite() && t.bbox.hi.allFinite());
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(CsgParser, PaperExampleThreeSurfaces) {
  Geometry g = parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/p3_cubespheres.geo");
  EXPECT_EQ(g.num_surfaces(), 8);
  const Box& b = g.tlos[0].bbox;
  EXPECT_NEAR(b.lo[0], 0, 1e-12);
  EXPECT_NEAR(b.hi[2], 100, 1e-12);
}

TEST(CsgParser, UnboundedNeedsOctreeButIsBounded) {
  // A cube rotated by 45 degrees about z: interval rules give an infinite
  // box in x and y, the large-box test proves it bounded.
  Geometry g = parse_string(kHead +
                                "solid c = plane(1,0,0;1,1,0) and plane(-1,0,0;-1,-1,0) and "
                                "plane(0,1,0;-1,1,0) and plane(0,-1,0;1,-1,0) and "
                                "plane(0,0,1;0,0,1) and plane(0,0,-1;0,0,-1);\ntlo c;\n",
                            "t.geo");
  const Box& b = g.tlos[0].bbox;
  EXPECT_LE(b.lo[0], -1);
  EXPECT_GE(b.hi[0], 1);
  EXPECT_LT(b.hi[0], 5);
}

TEST(CsgParserErrors, Syntax) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1)\ntlo a;\n"),
            "t.geo:3:1: error: syntax error, unexpected tlo, expecting ; or flag");
  EXPECT_EQ(error_of("solid a = sphere(0,0,0;1);\n"),
            "t.geo:1:1: error: syntax error, unexpected solid, expecting algebraic3d");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) and ;\n"),
            "t.geo:2:31: error: syntax error, unexpected ;, expecting not or ( or name or primitive");
}

TEST(CsgParserErrors, BadCharacter) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) @;\n"),
            "t.geo:2:27: error: invalid character '@'");
}

TEST(CsgParserErrors, UndefinedAndRedefined) {
  EXPECT_EQ(error_of(kHead + "solid a = b and sphere(0,0,0;1);\ntlo a;\n"),
            "t.geo:2:11: error: undefined solid 'b'");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\n  solid a = sphere(0,0,0;2);\ntlo a;\n"),
            "t.geo:3:9: error: redefinition of solid 'a' (first defined at 2:7)");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\ntlo c;\n"),
            "t.geo:3:5: error: undefined solid 'c'");
}

TEST(CsgParserErrors, WrongArgumentCount) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0);\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for sphere: expected (cx, cy, cz; r), got 3");
  EXPECT_EQ(error_of(kHead + "solid a = cylinder(0,0,0;1,0;1);\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for cylinder: expected "
            "(ax, ay, az; bx, by, bz; r), got 3; 2; 1");
  EXPECT_EQ(error_of(kHead + "solid a = torus(0,0,0;0,0,1;5);\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for torus: expected "
            "(cx, cy, cz; nx, ny, nz; R; r), got 3; 3; 1");
}

TEST(CsgParserErrors, DegeneratePrimitives) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;0);\ntlo a;\n"),
            "t.geo:2:11: error: sphere: radius must be positive (zero radius)");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) and plain(0,0,0;0,0,0);\ntlo a;\n"),
            "t.geo:2:31: error: plain: zero normal vector");
  EXPECT_EQ(error_of(kHead + "solid a = cylinder(1,2,3;1,2,3;1);\ntlo a;\n"),
            "t.geo:2:11: error: cylinder: the two axis points coincide");
  EXPECT_EQ(error_of(kHead + "solid a = cylinder(0,0,0;1,0,0;-1);\ntlo a;\n"),
            "t.geo:2:11: error: cylinder: radius must be positive (zero radius)");
  EXPECT_EQ(error_of(kHead + "solid a = cone(0,0,0;0;1,0,0;0);\ntlo a;\n"),
            "t.geo:2:11: error: cone: both radii are zero (zero radius)");
  EXPECT_EQ(error_of(kHead + "solid a = torus(0,0,0;0,0,1;2;3);\ntlo a;\n"),
            "t.geo:2:11: error: torus: minor radius must be smaller than major radius");
  EXPECT_EQ(error_of(kHead + "solid a = ellipsoid(0,0,0;1,0,0;2,0,0;0,0,1);\ntlo a;\n"),
            "t.geo:2:11: error: ellipsoid: the axis vectors are zero or linearly dependent");
  EXPECT_EQ(error_of(kHead + "solid a = orthobrick(0,0,0;1,0,1);\ntlo a;\n"),
            "t.geo:2:11: error: orthobrick: needs x1 < x2, y1 < y2 and z1 < z2");
}

TEST(CsgParserErrors, Flags) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -foo;\ntlo a;\n"),
            "t.geo:2:27: error: unknown flag '-foo'");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -maxh;\ntlo a;\n"),
            "t.geo:2:27: error: flag '-maxh' needs a value: -maxh=H");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -bc=1.5;\ntlo a;\n"),
            "t.geo:2:27: error: -bc needs a non-negative integer");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\ntlo a -col=[1,2];\n"),
            "t.geo:3:7: error: -col needs three numbers [r,g,b]");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1/0);\ntlo a;\n"),
            "t.geo:2:25: error: division by zero");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -bcname;\ntlo a;\n"),
            "t.geo:2:27: error: flag '-bcname' needs a name: -bcname=NAME");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -bcname=3;\ntlo a;\n"),
            "t.geo:2:27: error: flag '-bcname' needs a name: -bcname=NAME");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -maxh=big;\ntlo a;\n"),
            "t.geo:2:33: error: undefined constant `big`");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1) -material=steel;\ntlo a;\n"),
            "t.geo:2:7: error: -material is a flag of a tlo, not of solid 'a'");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\ntlo a -bcname=x;\n"),
            "t.geo:3:7: error: -bcname names the surfaces of a solid: give it in 'solid a = ...', not on the tlo");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\ntlo a;\nboundarycondition b a 3;\n"),
            "t.geo:4:19: error: undefined solid 'b'");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\nsolid b = a;\ntlo a;\nboundaryconditionname a b x;\n"),
            "t.geo:5:25: error: 'b' is not a tlo");
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\ntlo a;\nboundarycondition a a 1.5;\n"),
            "t.geo:4:23: error: boundarycondition needs a non-negative integer bc number");
}

TEST(CsgParserErrors, NoTlo) {
  EXPECT_EQ(error_of(kHead + "solid a = sphere(0,0,0;1);\n"),
            "t.geo:3:1: error: no tlo: the file defines no top-level object");
}

TEST(CsgParserErrors, UnboundedTlo) {
  EXPECT_EQ(error_of(kHead + "solid a = cylinder(0,0,0;1,0,0;1);\ntlo a;\n"),
            "t.geo:3:5: error: tlo 'a' is unbounded (not contained in a finite box)");
  EXPECT_EQ(error_of(kHead + "solid a = not sphere(0,0,0;1);\ntlo a;\n"),
            "t.geo:3:5: error: tlo 'a' is unbounded (not contained in a finite box)");
  // Rotated slab: interval rules fail, the large-box test finds it open.
  EXPECT_EQ(error_of(kHead + "solid a = plane(1,0,0;1,1,0) and plane(-1,0,0;-1,-1,0) "
                             "and sphere(0,0,0;100) or plane(0,0,0;1,1,1);\n tlo a;\n"),
            "t.geo:3:6: error: tlo 'a' is unbounded (not contained in a finite box)");
}

TEST(CsgParserErrors, MissingFile) {
  try {
    parse_file("/nonexistent/x.geo");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.geo:1:1: error: cannot open file");
  }
}

TEST(CsgParser, Constants) {
  // In arguments, with arithmetic, unary and binary minus with and without
  // spaces ("-r" inside parentheses is minus r, not a flag), in flags, and
  // defined from earlier constants.
  Geometry g = parse_string(kHead +
                                "define constant r = 0.5;\n"
                                "define constant d = 2*r+1;\n"
                                "define constant m = d-r;\n"      // 1.5
                                "define constant n = -r;\n"       // -0.5
                                "solid s = sphere(-r, d-r, n; m-r/2) -maxh=r/2;\n"
                                "tlo s -col=[r, 0, 1-r];\n",
                            "t.geo");
  const Box& b = g.tlos[0].bbox;
  EXPECT_NEAR(b.lo[0], -0.5 - 1.25, 1e-12);
  EXPECT_NEAR(b.hi[1], 1.5 + 1.25, 1e-12);
  EXPECT_NEAR(b.hi[2], -0.5 + 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(*g.solids[0].flags.maxh, 0.25);
  EXPECT_DOUBLE_EQ((*g.tlos[0].flags.col)[2], 0.5);
  // Flags are still flags after a solid's parentheses.
  Geometry h = parse_string(kHead + "define constant r = 2;\nsolid s = (sphere(0,0,0;r)) -maxh=r;\ntlo s;\n",
                            "t.geo");
  EXPECT_DOUBLE_EQ(*h.solids[0].flags.maxh, 2);
}

TEST(CsgParserErrors, Constants) {
  EXPECT_EQ(error_of(kHead + "define constant r = 1;\nsolid a = sphere(0,0,0;q);\ntlo a;\n"),
            "t.geo:3:24: error: undefined constant `q`");
  EXPECT_EQ(error_of(kHead + "define constant r = 1/0;\n"), "t.geo:2:22: error: division by zero");
  EXPECT_EQ(error_of(kHead + "define constant r = 1;\nsolid a = sphere(0,0,0;1) -maxh=rr;\ntlo a;\n"),
            "t.geo:3:33: error: undefined constant `rr`; did you mean `r`?");
}

TEST(CsgParser, BoundingBoxIsWhereUnboundedLookingSolidsAreExamined) {
  // The turned prism of examples/csg/language/boundingbox.geo: interval
  // rules leave x and y open, so the box comes from an octree of the
  // boundingbox (cells of 4/64) instead of the cube of half-size 11.
  const std::string prism =
      "solid c = plane(1,0,0;1,1,0) and plane(-1,0,0;-1,-1,0) and plane(0,1,0;-1,1,0) and "
      "plane(0,-1,0;1,-1,0) and plane(0,0,0.5;0,0,1) and plane(0,0,-0.5;0,0,-1);\ntlo c;\n";
  Geometry with = parse_string(kHead + "boundingbox (-2, -2, -1; 2, 2, 1);\n" + prism, "t.geo");
  Geometry without = parse_string(kHead + prism, "t.geo");
  ASSERT_TRUE(with.bounding_box.has_value());
  EXPECT_FALSE(without.bounding_box.has_value());
  EXPECT_EQ(with.bounding_box->hi, Vec3(2, 2, 1));
  const Box& b = with.tlos[0].bbox;
  const Box& w = without.tlos[0].bbox;
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(b.lo[k], -1);  // the prism's corners are at +-1
    EXPECT_GE(b.hi[k], 1);
    EXPECT_LE(b.hi[k], 1 + 4.0 / 64 + 1e-12);
    EXPECT_GE(b.lo[k], -1 - 4.0 / 64 - 1e-12);
    EXPECT_GT(w.hi[k], b.hi[k]);
  }
  // A solid that interval rules bound does not need the box.
  Geometry s = parse_string(kHead + "boundingbox (-2, -2, -2; 2, 2, 2);\n"
                                    "solid a = sphere(0,0,0;1);\ntlo a;\n", "t.geo");
  EXPECT_NEAR(s.tlos[0].bbox.hi[0], 1, 1e-12);
}

TEST(CsgParserErrors, BoundingBox) {
  // The prism reaches the faces of a box that is too small.
  EXPECT_EQ(error_of(kHead + "boundingbox (-0.5, -0.5, -1; 0.5, 0.5, 1);\n"
                     "solid c = plane(1,0,0;1,1,0) and plane(-1,0,0;-1,-1,0) and plane(0,1,0;-1,1,0) and "
                     "plane(0,-1,0;1,-1,0) and plane(0,0,0.5;0,0,1) and plane(0,0,-0.5;0,0,-1);\ntlo c;\n"),
            "t.geo:4:5: error: tlo 'c' is unbounded or reaches outside the boundingbox (at 2:1)");
  EXPECT_EQ(error_of(kHead + "boundingbox (-1, -1, -1; 1, 1, 1);\nsolid a = cylinder(0,0,0;0,0,1;1);\ntlo a;\n"),
            "t.geo:4:5: error: tlo 'a' is unbounded or reaches outside the boundingbox (at 2:1)");
}

TEST(CsgParser, EllipticCone) {
  auto cone = [](const std::string& args) {
    return parse_string(kHead + "solid s = ellipticcone (" + args +
                            ") and plane(0,0,0;0,0,-1) and plane(0,0,3;0,0,1);\ntlo s;\n",
                        "t.geo");
  };
  Geometry g = cone("0, 0, 0; 2, 0, 0; 0, 1, 0; 3; 0.5");
  const int root = g.tlos[0].node;
  // Semi-axes 2 and 1 at z = 0, 1 and 0.5 at z = 3, 1.5 and 0.75 at z = 1.5.
  EXPECT_EQ(g.inside(root, Vec3(1.99, 0, 0.001)), Tri::Yes);
  EXPECT_EQ(g.inside(root, Vec3(0, 1.01, 0.001)), Tri::No);
  EXPECT_EQ(g.inside(root, Vec3(0.99, 0, 2.999)), Tri::Yes);
  EXPECT_EQ(g.inside(root, Vec3(1.01, 0, 2.999)), Tri::No);
  EXPECT_EQ(g.inside(root, Vec3(0, 0.74, 1.5)), Tri::Yes);
  EXPECT_EQ(g.inside(root, Vec3(0, 0.76, 1.5)), Tri::No);
  EXPECT_NEAR(g.surface(0).value(Vec3(1.5, 0, 1.5)), 0, 1e-14);
  // vl and vs swapped, and the manual's form (a; vl, vs; h, r): the same
  // surface (Netgen 6.2 makes the same cone of both orders).
  for (const char* other : {"0, 0, 0; 0, 1, 0; 2, 0, 0; 3; 0.5", "0, 0, 0; 2, 0, 0, 0, 1, 0; 3, 0.5"}) {
    Geometry h = cone(other);
    ASSERT_EQ(h.num_surfaces(), g.num_surfaces()) << other;
    EXPECT_EQ(same_surface(h.surface(0), g.surface(0)), 1) << other;
  }
}

TEST(CsgParserErrors, EllipticCone) {
  EXPECT_EQ(error_of(kHead + "solid a = ellipticcone(0,0,0; 1,0,0; 2,0,0; 1; 0.5);\ntlo a;\n"),
            "t.geo:2:11: error: ellipticcone: the axis vectors are zero or parallel");
  EXPECT_EQ(error_of(kHead + "solid a = ellipticcone(0,0,0; 1,0,0; 0,1,0; 0; 0.5);\ntlo a;\n"),
            "t.geo:2:11: error: ellipticcone: height h must be positive");
  EXPECT_EQ(error_of(kHead + "solid a = ellipticcone(0,0,0; 1,0,0; 0,1,0; 1; -1);\ntlo a;\n"),
            "t.geo:2:11: error: ellipticcone: ratio r must not be negative");
  EXPECT_EQ(error_of(kHead + "solid a = ellipticcone(0,0,0; 1,0,0; 0,1,0; 1);\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for ellipticcone: expected "
            "(a; vl; vs; h; r), a, vl, vs 3 numbers each, got 3; 3; 3; 1");
}

namespace {
// The centre of the tlo's box (a single moved sphere: its centre).
Vec3 centre_of(const std::string& solid) {
  Geometry g = parse_string(kHead + "solid s = " + solid + ";\ntlo s;\n", "t.geo");
  return g.tlos[0].bbox.center();
}
}  // namespace

TEST(CsgParser, TranslateAndRotateMoveASolid) {
  const double h = M_PI / 2;
  EXPECT_LT((centre_of("translate (3, -1, 2; sphere (1, 1, 1; 0.5))") - Vec3(4, 0, 3)).norm(), 1e-12);
  // Netgen 6.2's rotate, measured on single spheres: each angle turns
  // clockwise (alpha and gamma about z, beta about x), alpha first.
  const std::string hs = std::to_string(h);
  EXPECT_LT((centre_of("rotate (0, 0, 0; 0, 0, " + hs + "; sphere (3, 0, 0; 1))") - Vec3(0, -3, 0)).norm(), 1e-5);
  EXPECT_LT((centre_of("rotate (0, 0, 0; " + hs + ", 0, 0; sphere (0, 3, 0; 1))") - Vec3(3, 0, 0)).norm(), 1e-5);
  EXPECT_LT((centre_of("rotate (0, 0, 0; 0, " + hs + ", 0; sphere (0, 3, 0; 1))") - Vec3(0, 0, -3)).norm(), 1e-5);
  EXPECT_LT((centre_of("rotate (0, 0, 0; " + hs + ", " + hs + ", 0; sphere (3, 0, 0; 1))") - Vec3(0, 0, 3)).norm(), 1e-5);
  // A general one about another centre; Netgen 6.2's mesh of it has its
  // box centre at (4.1232, -1.1741, 1.1829) (h 0.1).
  const Vec3 c = centre_of("rotate (1, -1, 0.5; 0.3, 0.5, 0.7; sphere (3, 1, 2; 0.5))");
  EXPECT_LT((c - Vec3(4.12275738, -1.17586727, 1.18370829)).norm(), 1e-7);
  EXPECT_LT((c - Vec3(4.1232, -1.1741, 1.1829)).norm(), 3e-3);
  // Transformations nest: the inner one first.
  EXPECT_LT((centre_of("translate (0, 0, 1; rotate (0, 0, 0; 0, 0, " + hs + "; sphere (3, 0, 0; 1)))") -
             Vec3(0, -3, 1)).norm(), 1e-5);
}

TEST(CsgParser, MultiTransformCopies) {
  // multitranslate (v; n; s): n + 1 copies, s itself first.
  Geometry g = parse_string(kHead + "solid s = multitranslate (2, 0, 0; 2; sphere (0, 0, 0; 0.5));\ntlo s;\n", "t.geo");
  EXPECT_EQ(g.num_surfaces(), 3);
  for (double x : {0.0, 2.0, 4.0}) EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(x, 0, 0)), Tri::Yes) << x;
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(6, 0, 0)), Tri::No);
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(1, 0, 0)), Tri::No);
  // multirotate (c; angles; n; s): n copies, s itself first (Netgen 6.2:
  // with n = 2, the sphere at (3, 0, 0) and its copy at (0, -3, 0)).
  const std::string q = std::to_string(M_PI / 2);
  Geometry r = parse_string(kHead + "solid s = multirotate (0, 0, 0; 0, 0, " + q +
                                "; 2; sphere (3, 0, 0; 1));\ntlo s;\n", "t.geo");
  EXPECT_EQ(r.num_surfaces(), 2);
  EXPECT_EQ(r.inside(r.tlos[0].node, Vec3(3, 0, 0)), Tri::Yes);
  EXPECT_EQ(r.inside(r.tlos[0].node, Vec3(0, -3, 0)), Tri::Yes);
  EXPECT_EQ(r.inside(r.tlos[0].node, Vec3(-3, 0, 0)), Tri::No);
  Geometry four = parse_string(kHead + "solid s = multirotate (0, 0, 0; 0, 0, " + q +
                                   "; 4; sphere (3, 0, 0; 1));\ntlo s;\n", "t.geo");
  EXPECT_EQ(four.num_surfaces(), 4);
  EXPECT_NEAR(four.tlos[0].bbox.lo[0], -4, 1e-5);
  EXPECT_NEAR(four.tlos[0].bbox.hi[1], 4, 1e-5);
}

TEST(CsgParser, MovedNamedSolidsAndFlags) {
  // A named solid moved: rebuilt once per motion (the two references to b
  // under one translate share it), its -bc carried to the copies; the
  // unmoved b keeps its nodes.
  Geometry g = parse_string(kHead +
                                "solid b = orthobrick (0, 0, 0; 1, 1, 1) -bc=4;\n"
                                "solid c = b or translate (5, 0, 0; b and b);\n"
                                "tlo c;\n",
                            "t.geo");
  EXPECT_EQ(g.num_surfaces(), 8);  // the copy shares the planes y = 0, 1 and z = 0, 1
  for (int s = 0; s < g.num_surfaces(); ++s) EXPECT_EQ(g.surface_bc[s], 4) << s;
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(5.5, 0.5, 0.5)), Tri::Yes);
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(0.5, 0.5, 0.5)), Tri::Yes);
  EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(3, 0.5, 0.5)), Tri::No);
  // A turned brick is six general planes, bounded by the octree.
  Geometry t = parse_string(kHead + "solid s = rotate (0, 0, 0; 0, 0, 0.5; orthobrick (-1, -1, -1; 1, 1, 1));\ntlo s;\n",
                            "t.geo");
  EXPECT_EQ(t.num_surfaces(), 6);
  // The corner (0.95, 0.95) turned clockwise by 0.5 is in, turned
  // counterclockwise it is not.
  EXPECT_EQ(t.inside(t.tlos[0].node, Vec3(1.28, 0.37, 0)), Tri::Yes);
  EXPECT_EQ(t.inside(t.tlos[0].node, Vec3(0.37, 1.28, 0)), Tri::No);
  EXPECT_EQ(t.inside(t.tlos[0].node, Vec3(0.95, 0.95, 0)), Tri::No);
}

TEST(CsgParserErrors, Transformations) {
  EXPECT_EQ(error_of(kHead + "solid a = translate (1, 0; sphere (0, 0, 0; 1));\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for translate: expected (vx, vy, vz; solid)");
  EXPECT_EQ(error_of(kHead + "solid a = rotate (0, 0, 0; 1; sphere (0, 0, 0; 1));\ntlo a;\n"),
            "t.geo:2:11: error: wrong number of arguments for rotate: expected "
            "(cx, cy, cz; alpha, beta, gamma; solid)");
  EXPECT_EQ(error_of(kHead + "solid a = multitranslate (1, 0, 0; 1.5; sphere (0, 0, 0; 1));\ntlo a;\n"),
            "t.geo:2:11: error: multitranslate: the number of copies n must be an integer from 0 to 10000");
  EXPECT_EQ(error_of(kHead + "solid a = multirotate (0, 0, 0; 0, 0, 1; 0; sphere (3, 0, 0; 1));\ntlo a;\n"),
            "t.geo:2:11: error: multirotate: the number of copies n must be at least 1");
  // The solid is the last argument; a name there is a solid, not a constant.
  EXPECT_EQ(error_of(kHead + "define constant r = 1;\nsolid a = translate (1, 0, 0; r);\ntlo a;\n"),
            "t.geo:3:31: error: undefined solid 'r'");
  // Copies of copies: 10001 x 10001 spheres are refused, not built.
  EXPECT_EQ(error_of(kHead + "solid a = multitranslate (1, 0, 0; 10000; multitranslate (0, 1, 0; 10000; "
                             "sphere (0, 0, 0; 0.1)));\ntlo a;\n"),
            "t.geo:2:11: error: multitranslate: the copies make more than 500000 solid nodes");
}

TEST(CsgParser, PointsInsideTlos) {
  // Each point knows its tlo; a plane cut away by the union does not make
  // a point near it a boundary point.
  Geometry g = parse_string(kHead +
                                "solid a = orthobrick (0, 0, 0; 1, 1, 1);\n"
                                "solid b = orthobrick (1, 0, 0; 2, 1, 1) or orthobrick (1.5, 0, 0; 3, 1, 1);\n"
                                "point (0.5, 0.5, 0.5);\npoint (1.5, 0.5, 0.5);\n"
                                "tlo a; tlo b;\n",
                            "t.geo");
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[0].tlo, 0);
  EXPECT_EQ(g.points[1].tlo, 1);
  EXPECT_EQ(g.points[1].p, Vec3(1.5, 0.5, 0.5));
  EXPECT_EQ(g.points[1].loc.line, 5);
  // On the interface of two tlos (or any face or edge): a boundary point,
  // of no tlo (the surface stage makes it a vertex).
  g = parse_string(kHead + "solid a = orthobrick (0, 0, 0; 1, 1, 1);\nsolid b = orthobrick (1, 0, 0; 2, 1, 1);\n"
                           "point (1, 0.5, 0.5);\npoint (0.5, 0, 0);\ntlo a; tlo b;\n",
                   "t.geo");
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[0].tlo, -1);
  EXPECT_EQ(g.points[1].tlo, -1);
}

// curve2d and revolution (README, "CSG language"): the ring of
// examples/csg/language/revolution.geo, turned about the z axis.
namespace {
const std::string kRing =
    "curve2d profile = (5; 0, 1; 2, 1; 2, 1.6; 1.8, 2.6; 0.6, 2.4;\n"
    "                   4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 1);\n";
}  // namespace

TEST(CsgParser, Curve2dSegments) {
  Curve2d c;
  ASSERT_EQ(make_curve2d("p", {{3}, {0, 1}, {2, 1}, {2, 3}, {2}, {2, 1, 2}, {3, 1, 2, 3}}, &c), "");
  ASSERT_EQ(c.segments.size(), 2u);
  EXPECT_TRUE(c.segments[0].line);
  EXPECT_FALSE(c.segments[1].line);
  // The spline's middle weight: |P0 P2| / sqrt(2 (|P0 P1|^2 + |P1 P2|^2)),
  // for legs 2 and 2 at a right angle cos(45 degrees): a quarter circle.
  EXPECT_NEAR(c.segments[1].w, std::sqrt(0.5), 1e-15);
  const CurveSegment& arc = c.segments[1];
  for (double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const Vec2 p = arc.eval(t);
    EXPECT_NEAR((p - Vec2(0, 3)).norm(), 2, 1e-12) << t;  // the circle about (0, 3)
    EXPECT_NEAR(arc.implicit().value(p), 0, 1e-12) << t;
  }
  // The implicit is negative left of the direction P0 -> P2 (towards the
  // circle's centre here) and has |grad| 1 at the midpoint.
  const Quadratic2 g = arc.implicit();
  EXPECT_LT(g.value(Vec2(0.5, 2.5)), 0);
  EXPECT_GT(g.value(Vec2(1.9, 1.1)), 0);
  EXPECT_NEAR(g.gradient(arc.eval(0.5)).norm(), 1, 1e-12);
  EXPECT_LT(c.segments[0].implicit().value(Vec2(1, 1.5)), 0);  // left of (0,1) -> (2,1)
  // Crossings of the ray up from a point: the arc once above (1, 1.5) (its
  // x = 1 is at y = 3 - sqrt(3)), none above (1, 1.5) for the line, which is below.
  EXPECT_EQ(ray_crossings(arc, Vec2(1, 1)), 1);
  EXPECT_EQ(ray_crossings(arc, Vec2(1, 1.3)), 0);
  EXPECT_EQ(ray_crossings(c.segments[0], Vec2(1, 0.5)), 1);
  EXPECT_EQ(ray_crossings(c.segments[0], Vec2(1, 1)), -1);  // on it
  EXPECT_EQ(make_curve2d("p", {{2}, {0, 1}, {1, 1}, {1}, {2, 1, 2, 2}}, &c),
            "segment 1 must be 2, i1, i2 (a line) or 3, i1, i2, i3 (a spline)");
  EXPECT_EQ(make_curve2d("p", {{3}, {0, 1}, {1, 1}, {2, 1}, {1}, {3, 1, 2, 3}}, &c),
            "segment 1: its three points are collinear");
  EXPECT_EQ(make_curve2d("p", {{2}, {0, 1}, {1, 1}, {2}, {2, 1, 2}}, &c),
            "expected 2 segments, found 1: (np; x1, y1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...)");
}

TEST(CsgParser, Revolution) {
  Geometry g = parse_string(kHead + kRing + "solid ring = revolution (0, 0, 0; 0, 0, 1; profile);\ntlo ring;\n",
                            "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  const Revolution& r = g.revolutions[0];
  ASSERT_EQ(r.surface.size(), 4u);
  EXPECT_EQ(g.num_surfaces(), 4);
  // The cylinder r = 1 and the plane z = 2 are the quadric primitives'.
  EXPECT_NE(g.surface(r.surface[0]).describe().find("cylinder"), std::string::npos);
  EXPECT_NE(g.surface(r.surface[1]).describe().find("plane"), std::string::npos);
  EXPECT_FALSE(g.surface(r.surface[2]).is_quadric());  // the conic's surface
  EXPECT_FALSE(g.surface(r.surface[3]).is_quadric());  // one nappe of a cone
  const int t = g.tlos[0].node;
  // x of the curve is z, y the distance from the axis.
  EXPECT_EQ(g.inside(t, Vec3(1.5, 0, 1)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(0, -1.5, 1)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(0.5, 0, 1)), Tri::No);   // the hole
  EXPECT_EQ(g.inside(t, Vec3(0, 0, 1)), Tri::No);     // on the axis
  EXPECT_EQ(g.inside(t, Vec3(2, 0, 2.2)), Tri::No);   // beyond the plane z = 2
  EXPECT_EQ(g.inside(t, Vec3(2.6, 0, 1.5)), Tri::No); // beyond the spline
  EXPECT_EQ(g.inside(t, Vec3(2.1, 0, 1.5)), Tri::Yes);  // the spline is at r = 2.25 there
  EXPECT_EQ(g.inside(t, Vec3(0, 2.35, 1.5)), Tri::No);
  // Every surface is zero where its segment is, and negative on its left.
  for (size_t k = 0; k < 4; ++k) {
    const CurveSegment& s = r.curve.segments[k];
    for (double u : {0.2, 0.5, 0.8}) {
      const Vec2 p = s.eval(u);
      const double ang = 0.7 + static_cast<double>(k);
      const Vec3 x(p[1] * std::cos(ang), p[1] * std::sin(ang), p[0]);
      EXPECT_NEAR(g.surface(r.surface[k]).value(x), 0, 1e-12) << k << " " << u;
    }
  }
  // Counterclockwise: positive area; the spline's and the cone's surfaces
  // are negative inside the solid next to their segments (for either
  // orientation of the curve).
  EXPECT_GT(signed_area(r.curve), 0);
  Geometry cw = parse_string(kHead +
                                 "curve2d p = (5; 0, 1; 2, 1; 2, 1.6; 1.8, 2.6; 0.6, 2.4;\n"
                                 "             4; 2, 1, 5; 3, 5, 4, 3; 2, 3, 2; 2, 2, 1);\n"
                                 "solid ring = revolution (0, 0, 0; 0, 0, 1; p);\ntlo ring;\n",
                             "t.geo");
  EXPECT_LT(signed_area(cw.revolutions[0].curve), 0);
  for (const Geometry* h : {&g, &cw}) {
    const Revolution& rv = h->revolutions[0];
    for (size_t k = 0; k < 4; ++k) {
      const CurveSegment& s = rv.curve.segments[k];
      if (h->surface(rv.surface[k]).is_quadric()) continue;  // the plane and cylinder primitives
      const Vec2 p = s.eval(0.5), t = s.tangent(0.5).normalized();
      for (double side : {-1.0, 1.0}) {
        const Vec2 q = p + 1e-3 * side * Vec2(-t[1], t[0]);
        const Vec3 x(q[1], 0, q[0]);
        const bool in = h->inside(h->tlos[0].node, x) == Tri::Yes;
        EXPECT_EQ(h->surface(rv.surface[k]).value(x) < 0, in) << k;
      }
    }
  }
  // The bounding box: |x|, |y| <= the largest radius of the curve's
  // control points (2.6), z in [0, 2].
  EXPECT_NEAR(g.tlos[0].bbox.hi[0], 2.6, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.lo[2], 0, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[2], 2, 1e-12);
  // Moved with its axis points by translate.
  Geometry m = parse_string(kHead + kRing +
                                "solid ring = translate (5, 0, 0; revolution (0, 0, 0; 0, 0, 1; profile));\n"
                                "tlo ring;\n",
                            "t.geo");
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(6.5, 0, 1)), Tri::Yes);
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(1.5, 0, 1)), Tri::No);
}

TEST(CsgParser, RevolutionLocalModel) {
  Geometry g = parse_string(kHead + kRing + "solid ring = revolution (0, 0, 0; 0, 0, 1; profile);\ntlo ring;\n",
                            "t.geo");
  const Revolution& r = g.revolutions[0];
  const int t = g.tlos[0].node;
  // Inside, away from the curve: full; in the hole: empty.
  EXPECT_TRUE(localize(g, g.nodes, t, Box::around(Vec3(1.5, 0, 1), 0.1)).full());
  EXPECT_TRUE(localize(g, g.nodes, t, Box::around(Vec3(0.2, 0, 1), 0.1)).empty());
  // At the corner (2, 1) of the curve (z = 2, r = 1): the cylinder and the
  // plane only; the extension of the cone does not count.
  LocalModel m = localize(g, g.nodes, t, Box::around(Vec3(1, 0, 2), 0.05));
  ASSERT_EQ(m.state, Tri::Maybe);
  std::vector<int> want = {r.surface[0], r.surface[1]};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(m.surfaces(), want);
  // A sub-box of that model keeps the point test of the whole solid.
  LocalModel c = localize(g, m, Box::around(Vec3(1, 0, 1.9), 0.03));
  ASSERT_EQ(c.state, Tri::Maybe);
  EXPECT_EQ(c.surfaces(), std::vector<int>{r.surface[0]});  // the plane z = 2 is beyond it
  EXPECT_EQ(inside(g, c, Vec3(1.02, 0, 1.9)), Tri::Yes);
  EXPECT_EQ(inside(g, c, Vec3(0.98, 0, 1.9)), Tri::No);
  // The whole box: all four.
  EXPECT_EQ(localize(g, g.nodes, t, g.tlos[0].bbox).surfaces().size(), 4u);
}

TEST(CsgParser, RevolutionErrors) {
  const std::string closed = "curve2d c = (3; 0, 1; 1, 1; 1, 2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n";
  EXPECT_EQ(error_of(kHead + closed + "solid a = revolution (0, 0, 0; 0, 0, 0; c);\ntlo a;\n"),
            "t.geo:3:11: error: revolution: the two axis points coincide");
  EXPECT_EQ(error_of(kHead + closed + closed + "solid a = revolution (0, 0, 0; 0, 0, 1; c);\ntlo a;\n"),
            "t.geo:3:9: error: redefinition of curve2d 'c' (first defined at 2:9)");
  EXPECT_EQ(error_of(kHead + "curve2d c = (3; 0, 1; 1, -1; 1, 2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n"
                             "solid a = revolution (0, 0, 0; 0, 0, 1; c);\ntlo a;\n"),
            "t.geo:3:41: error: revolution: curve2d 'c': point 2 lies below the axis (y < 0)");
  EXPECT_EQ(error_of(kHead + "curve2d c = (3; 0, 1; 1, 1; 1, 2; 2; 2, 1, 2; 2, 3, 1);\n"
                             "solid a = revolution (0, 0, 0; 0, 0, 1; c);\ntlo a;\n"),
            "t.geo:3:41: error: revolution: curve2d 'c': segment 2 does not start where segment 1 ends (point 2)");
  EXPECT_EQ(error_of(kHead + "curve2d c = (4; 0, 1; 1, 2; 1, 1; 0, 2; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n"
                             "solid a = revolution (0, 0, 0; 0, 0, 1; c);\ntlo a;\n"),
            "t.geo:3:41: error: revolution: curve2d 'c': segments 1 and 3 cross: the curve must not cross itself");
  EXPECT_EQ(error_of(kHead + closed + "solid a = revolution (0, 0, 0; 0, 0, 1; 0, 0, 2; c);\ntlo a;\n"),
            "t.geo:3:41: error: syntax error, unexpected number, expecting name");
}

TEST(CsgParser, BrickOfEitherHandedness) {
  // The sheared brick p1 + a (2, 0, 0) + b (0.5, 1, 0) + c (0.3, 0.2, 1):
  // six planes; a point is inside exactly when its (a, b, c) lie in [0, 1].
  for (const char* corners : {"0, 0, 0; 2, 0, 0; 0.5, 1, 0; 0.3, 0.2, 1",   // right-handed
                              "0, 0, 0; 0.5, 1, 0; 2, 0, 0; 0.3, 0.2, 1"}) {  // the same, left-handed
    SCOPED_TRACE(corners);
    Geometry g = parse_string(kHead + "solid b = brick (" + corners + ");\ntlo b;\n", "t.geo");
    EXPECT_EQ(g.num_surfaces(), 6);
    auto at = [](double a, double b, double c) -> Vec3 {
      return Vec3(0, 0, 0) + a * Vec3(2, 0, 0) + b * Vec3(0.5, 1, 0) + c * Vec3(0.3, 0.2, 1);
    };
    EXPECT_EQ(g.inside(g.tlos[0].node, at(0.5, 0.5, 0.5)), Tri::Yes);
    EXPECT_EQ(g.inside(g.tlos[0].node, at(0.99, 0.01, 0.99)), Tri::Yes);
    EXPECT_EQ(g.inside(g.tlos[0].node, at(1.01, 0.5, 0.5)), Tri::No);
    EXPECT_EQ(g.inside(g.tlos[0].node, at(0.5, -0.01, 0.5)), Tri::No);
    EXPECT_EQ(g.inside(g.tlos[0].node, at(0.5, 0.5, 1.01)), Tri::No);
    // Inside the box of the corners, not in the brick (b = -0.08 there).
    EXPECT_EQ(g.inside(g.tlos[0].node, Vec3(2.7, 0.1, 0.9)), Tri::No);
  }
}

TEST(CsgParser, SingularTloAndCloseEdges) {
  Geometry g = parse_string(kHead +
                                "solid a = orthobrick (0, 0, 0; 1, 1, 1);\n"
                                "solid b = orthobrick (1, 0, 0; 2, 1, 1);\n"
                                "solid top = plane (0, 0, 1; 0, 0, 1);\n"
                                "solid front = plane (0, 0, 0; 0, -1, 0);\n"
                                "solid left = plane (0, 0, 0; -1, 0, 0);\n"
                                "tlo a;\ntlo b;\n"
                                "singular edge top front -tlo=2;\n"
                                "singular point top front left -tlo=1 -maxh=0.1;\n"
                                "singular face a top -tlo=1;\n"
                                "identify closeedges top front left;\n",
                            "t.geo");
  ASSERT_EQ(g.singulars.size(), 3u);
  EXPECT_EQ(g.singulars[0].domain, 2);
  EXPECT_EQ(g.singulars[1].domain, 1);
  EXPECT_EQ(g.singulars[2].domain, 1);
  ASSERT_EQ(g.identifications.size(), 1u);
  const Identification& id = g.identifications[0];
  EXPECT_EQ(id.kind, Identification::Kind::CloseEdges);
  EXPECT_EQ(id.name1, "front");
  EXPECT_EQ(id.name2, "left");
  EXPECT_NE(id.facet, id.s1);
  EXPECT_NE(id.s1, id.s2);
  EXPECT_EQ(error_of(kHead + "solid a = orthobrick (0, 0, 0; 1, 1, 1);\ntlo a;\nsingular face a a -tlo=2;\n"),
            "t.geo:4:1: error: singular face: -tlo=2 names no tlo (the file has 1)");
  EXPECT_EQ(error_of(kHead + "solid a = orthobrick (0, 0, 0; 1, 1, 1);\nsolid b = orthobrick (1, 0, 0; 2, 1, 1);\n"
                             "tlo a;\ntlo b;\nsingular face a a -tlo=2;\n"),
            "t.geo:6:1: error: singular face: the tlo is given twice, as 'a' and as -tlo=2");
  EXPECT_EQ(error_of(kHead + "solid a = orthobrick (0, 0, 0; 1, 1, 1) -tlo=1;\ntlo a;\n"),
            "t.geo:2:7: error: -factor, -levels and -tlo are flags of a singular statement, not of solid 'a'");
}
