// Syntax tree of a CSG geometry file (the algebraic3d language, paper
// section 5.3). The parser only records what it read; all semantic checks
// (undefined names, argument counts, degenerate primitives, missing tlo)
// happen in builder.cpp, which turns the tree into a Geometry.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mg::csg {

// 1-based line and column of a token's first character.
struct SourceLoc {
  int line = 1;
  int col = 1;
};

// Flags after a solid or tlo: -maxh=H, -bc=N, -bcname=NAME (solids),
// -material=NAME (tlos), -col=[r,g,b], -transparent.
struct Flags {
  std::optional<double> maxh;
  std::optional<int> bc;
  std::optional<std::string> bcname;
  SourceLoc bcname_loc;
  std::optional<std::string> material;
  std::optional<std::array<double, 3>> col;
  bool transparent = false;
  // Of a singular statement only: -factor=Q (the size ratio of neighbouring
  // layers) and -levels=N (layers down to the finest size).
  std::optional<double> factor;
  std::optional<int> levels;
  // -tlo=N (the N-th tlo, 1-based, file order) or -tlo=NAME: of a singular
  // statement or of identify closesurfaces (the layer's tlo).
  std::optional<int> tlo;
  std::optional<std::string> tlo_name;
  SourceLoc tlo_loc;
  // Of identify closesurfaces only: -reflevels=N (2^N prism layers, as
  // Netgen's z-refinement bisects the layer N times) and -direction=[x,y,z]
  // (must be along the planes' normal).
  std::optional<int> reflevels;
  std::optional<std::array<double, 3>> direction;
  SourceLoc direction_loc;
};

// One node of a solid expression; children are indices into Ast::exprs.
// Transform: name is translate, rotate, multitranslate or multirotate, args
// its number groups, a the solid it moves.
struct Expr {
  enum class Kind { Primitive, Ref, And, Or, Not, Transform };
  Kind kind = Kind::Ref;
  std::string name;                       // primitive or transformation keyword, or solid name
  std::vector<std::vector<double>> args;  // ';'-separated groups of numbers
  int a = -1, b = -1;
  SourceLoc loc;
  std::string curve;  // revolution, extrusion: the curve2d's name
  SourceLoc curve_loc;
  std::string path;  // extrusion: the curve3d's name
  SourceLoc path_loc;
};

// curve2d NAME = (np; x1, y1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...);
// as read (csg/curve2d.h makes the curve).
struct Curve2dDecl {
  std::string name;
  std::vector<std::vector<double>> groups;
  SourceLoc loc;  // of the name
};

// curve3d NAME = (np; x1, y1, z1; ...; ns; ...); as read (csg/curve3d.h).
using Curve3dDecl = Curve2dDecl;

struct SolidDecl {
  std::string name;
  int expr = -1;
  Flags flags;
  SourceLoc loc;  // of the name
};

struct TloDecl {
  std::string name;
  Flags flags;
  SourceLoc loc;  // of the name
  // tlo SOLID SURFACE [flags];  a surface tlo (csg/geometry.h, SheetObject)
  std::string surface;
  SourceLoc surface_loc;
};

// Netgen's "boundarycondition SOLID TLO N;" and "boundaryconditionname
// SOLID TLO NAME;": the faces on SOLID's surfaces that bound TLO's domain
// get bc N, or the name NAME (keeping their bc number).
struct BcStatement {
  std::string solid, tlo;
  std::optional<int> bc;
  std::string name;
  SourceLoc loc, solid_loc, tlo_loc;
};

// boundingbox (x1, y1, z1; x2, y2, z2);
struct BoundingBoxDecl {
  std::array<double, 3> lo{}, hi{};
  SourceLoc loc;  // of the keyword
};

// point (x, y, z);
struct PointDecl {
  std::array<double, 3> p{};
  SourceLoc loc;  // of the keyword
};

// singular edge|face|point [q] NAME... [q] [flags];  the names and the
// optional factor in the order read (the builder checks them).
struct SingularItem {
  std::string name;  // empty: a number
  double value = 0;
  SourceLoc loc;
};
struct SingularDecl {
  std::string kind;  // "edge", "face" or "point"
  std::vector<SingularItem> items;
  Flags flags;
  SourceLoc loc;  // of the keyword
};

// identify periodic S1 S2; / identify closesurfaces S1 S2; / identify
// closeedges F S1 S2; (F the facet: s1, s2 are F, S1 and S2 is s3 then).
struct IdentifyDecl {
  enum class Kind { Periodic, CloseSurfaces, CloseEdges };
  Kind kind = Kind::Periodic;
  std::string s1, s2, s3;
  Flags flags;
  SourceLoc loc, s1_loc, s2_loc, s3_loc;  // of the kind word and the names
};

struct Ast {
  std::vector<Expr> exprs;
  std::vector<SolidDecl> solids;
  std::vector<TloDecl> tlos;
  std::vector<BcStatement> bc_statements;
  std::optional<BoundingBoxDecl> bounding_box;
  std::vector<PointDecl> points;
  std::vector<SingularDecl> singulars;
  std::vector<Curve2dDecl> curves;
  std::vector<Curve3dDecl> curves3d;
  std::vector<IdentifyDecl> identifications;
  SourceLoc end;  // end of input, for "no tlo"

  int add(Expr e) {
    exprs.push_back(std::move(e));
    return static_cast<int>(exprs.size()) - 1;
  }
};

}  // namespace mg::csg
