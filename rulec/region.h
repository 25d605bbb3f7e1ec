// The tolerance region of a rule (the deviations the matcher accepts in one
// quality class) and the rule's points as affine functions on it, for the
// proofs of region_checker.h.
//
// A mapped point p with a tolerance matches in class c iff its deviation
// satisfies dev_pᵀ M_p dev_p <= s², s = 1 + widen·(c − 1) (rule_table.h).
// The transformation to reference position also pins the base: a sits at
// the origin, b on the +x axis, and in 3D c in the xy-plane (front2d's
// SimilarityMap, front3d's RuleStep3d::gather). So dev_p is confined to a
// subspace S_p (a: {0}; b: the x axis; 3D c: the xy-plane; the others: all of
// R^dim), and the region of p is the ellipsoid {dev ∈ S_p : devᵀ M dev <= s²}.
// In an orthonormal basis of S_p along that ellipsoid's principal axes it is
// the unit ball: dev_p = T_p z_p, |z_p| <= 1. The whole region is the product
// Z of those balls, and every new point, zone corner and mapped point is an
// affine function x(z) = x0 + G z on it (new points and corners are
// ref + D·dev, rule_table.h). z = ±e_i is the end of a principal axis.
//
// A base point without a tolerance is not tested by the matcher, so its
// deviation is unbounded; the region takes it at its reference position
// (the checker warns about it).
#pragma once

#include <string>
#include <vector>

#include "rulec/geometry.h"
#include "rulec/records.h"

namespace rulec::region {

struct Region {
  int dim = 2;
  int nz = 0;                 // coordinates of z
  double scale = 1;           // s = 1 + widen·(class − 1)
  std::vector<int> first;     // per mapped point: first coordinate of z_p
  std::vector<int> count;     // per mapped point: dim of S_p (0: fixed)
  std::vector<double> T;      // (npoints·dim) x nz, row-major: dev = T z
};

Region make_region(const RuleRecord& r, double scale);

// x(z) = x0 + G z; G is 3 x nz, row-major (row 2 is zero in 2D).
struct Affine {
  geo::P3 x0;
  std::vector<double> G;
};

// Any point of the rule (mapped or new) and a free-zone corner.
Affine point_affine(const RuleRecord& r, const Region& reg, int p);
Affine pos_affine(const LinearPos& pos, const Region& reg);

geo::P3 eval(const Affine& a, const std::vector<double>& z);
// Column i of G (how x moves with z_i).
geo::P3 column(const Affine& a, int i);
bool same_affine(const Affine& a, const Affine& b);

// True iff the box [lo, hi] meets Z (per point, the box's nearest point to
// the origin lies in the unit ball).
bool box_meets(const Region& reg, const std::vector<double>& lo, const std::vector<double>& hi);
// z with each z_p scaled back into the unit ball if it lies outside.
std::vector<double> clip(const Region& reg, std::vector<double> z);

// Deterministic sample deviations: z = 0 and, for every combination over the
// points, each z_p either 0, ± a principal axis end, or ± a normalised
// diagonal of the principal-axis box (all on the region's boundary).
std::vector<std::vector<double>> samples(const Region& reg);

// "dev(b) = (0.35, 0), dev(c) = (0, -0.3)", the points that deviate; "no
// deviation" for z = 0.
std::string describe(const RuleRecord& r, const Region& reg, const std::vector<double>& z);

}  // namespace rulec::region
