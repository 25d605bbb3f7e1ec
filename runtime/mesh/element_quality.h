// Shape measures of single elements, in plain floating point (these are
// measures, not decisions: signs that decide validity go through the exact
// predicates in check/). Angles are in degrees.
#pragma once

#include <array>

#include "mesh/mesh.h"

namespace mg {

// Signed volume det[b-a, c-a, d-a] / 6 (positive for a valid tet).
double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The six dihedral angles, at edges ab, ac, ad, bc, bd, cd.
std::array<double, 6> tet_dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& d);
// 3 r_in / R_circ: 1 for the regular tet, 0 for a flat one; negative if the
// tet is inverted (keeps the sign of the volume).
double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Signed area of triangle abc in the xy-plane (2D meshes), positive if ccw.
double triangle_area_2d(const Vec3& a, const Vec3& b, const Vec3& c);
// Unsigned area in 3D.
double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);
// Interior angles at a, b, c.
std::array<double, 3> triangle_angles(const Vec3& a, const Vec3& b, const Vec3& c);
// Normalized quality 4 sqrt(3) A / (|ab|^2 + |bc|^2 + |ca|^2): 1 for the
// equilateral triangle, 0 for a degenerate one.
double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c);

// The per-element quality written as cell data: radius ratio of tet i,
// normalized quality of triangle i.
double tet_quality(const Mesh& m, Index i);
// Prisms (identify closesurfaces), reported apart from the tets: the
// smallest of the 9 dihedral angles between its faces (degrees; 90 and the
// base triangle's angles for a right prism), the longest over the shortest
// of its 9 edges, and as one number in [0, 1]: min dihedral / 90 degrees.
double prism_min_dihedral(const Mesh& m, Index i);
double prism_aspect(const Mesh& m, Index i);
double prism_quality(const Mesh& m, Index i);
double triangle_quality(const Mesh& m, Index i);

}  // namespace mg
