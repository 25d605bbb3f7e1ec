// The faces of a CSG geometry (issue 5): a face is the part of one surface
// between two given domains (domain_in on the f < 0 side, domain_out on the
// f > 0 side; 0 = outside), bounded by the subdivided edges of section 4.
// An interface between two tlos is one face, meshed once. A face may have
// several disconnected pieces (all meshed by one front); a piece bounded by
// no edge at all is a whole closed surface (sphere, ellipsoid, torus without
// edges on it) and gets a seed point instead.
//
// Points: the special vertices first (EdgeSet::vertices, same indices), then
// the inner points of every edge, so an edge point has one index on all the
// faces meeting there.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"
#include "mesh/mesh.h"

namespace mg::surface {

using csg::Vec3;

enum PointKind : char { kFacePoint = 0, kEdgePoint = 1, kVertexPoint = 2 };

struct FaceInfo {
  int surface = -1;
  int bc = 0;          // Geometry::face_bc: -bc, else surface index + 1, then boundarycondition
  std::string bcname;  // -bcname or boundaryconditionname, "" = none
  csg::SourceLoc bcname_loc;
  int domain_in = 0;   // domain where f < 0
  int domain_out = 0;  // domain where f > 0
  // A sheet's face (a surface tlo, csg::SheetObject): its index into
  // Geometry::sheets, and domain_in == domain_out; -1 otherwise. Its
  // boundary may hold an edge in both directions (none is cancelled).
  int sheet = -1;
  // Directed boundary segments (point indices), the face on their left seen
  // against the normal grad f (Edge::runs_ccw).
  std::vector<std::array<int, 2>> boundary;
  std::vector<int> edges;  // edge numbers bounding the face (sorted)
  std::vector<Vec3> seeds;  // one per piece without edges: a point on it
  // A cone's apex on this face (a special point, csg::find_apex_points):
  // the face's nappe `side` around it is closed by a fan of triangles that
  // share the apex (point index `point`), face_mesher.h.
  struct ApexStart {
    int point = -1;
    int side = 1;  // +1: the nappe along the axis, -1 against it
    csg::Surface::Apex apex;
  };
  std::vector<ApexStart> apexes;
};

struct FaceSet {
  std::vector<Vec3> points;
  std::vector<char> kind;                     // PointKind per point
  std::vector<std::vector<int>> edge_points;  // per edge: its point indices along it
  std::vector<FaceInfo> faces;
  std::vector<std::string> problems;          // e.g. a boundary that is not closed
};

// Groups the edges' faces by (surface, domain_in, domain_out, sheet) and adds the
// closed surfaces without edges that separate two domains, and the cones'
// apexes that are vertices (each nappe that bounds two domains there goes
// to its face; both nappes on one face, where two parts of one domain touch
// at the apex, give that face two fans there: the apex is then a vertex
// with two closed fans, as where two boxes touch at a corner).
FaceSet find_faces(const csg::Geometry& g, const edges::EdgeSet& es);

// The names of a mesh of these faces: bc number -> name (a name belongs to
// a bc number in every file format), domain -> the tlo's -material. Throws
// csg::ParseError at the second name when one bc number gets two names.
void name_mesh(const csg::Geometry& g, const FaceSet& fs, Mesh& m);
// Each face descriptor of m gets the -col of the tlo on its inner side, else
// of the one on its outer side (none if neither has one).
void colour_faces(const csg::Geometry& g, Mesh& m);

// Newton on f along grad f, x -= f grad f / |grad f|^2, until the step is
// below tol (or stalls at machine precision). False if it does not converge.
bool project_to_surface(const csg::Surface& s, Vec3& x, double tol);

}  // namespace mg::surface
