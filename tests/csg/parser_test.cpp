// Parser and builder: every diagnostic with its exact text and position,
// and all example files parse.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <string>

#include "csg/parse.h"

using namespace mg::csg;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_string(text, "t.geo");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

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
            "t.geo:2:27: error: flag '-maxh' needs a number, found 'big'");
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
