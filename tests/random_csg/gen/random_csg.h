// Seeded random CSG models (issue 19, "Always a mesh"): algebraic3d text
// built from boxes, spheres, finite cylinders and cones (each between two
// planes), tori and ellipsoids, combined by union, intersection and
// difference, in four categories. The model is a function of the seed
// alone (mt19937_64 and our own uniform mapping, fixed-precision printing),
// so `random_csg --seed N` rebuilds any model of a test or a sweep.
#pragma once

#include <string>

namespace mg::random_csg {

enum class Category {
  Generic,     // 2-6 primitives of similar size, random unions/intersections/differences
  Thin,        // near-tangent gaps and thin walls of 1e-3..1e-2 of the model size
  Small,       // a base solid with 1-5 features of 1/20 of its size
  TwoDomains,  // two tlos sharing an interface: container and inclusion
};

const char* category_name(Category c);
// The category of a seed: seed % 4 in the order above, so any 4 consecutive
// seeds hold one model of each and a quarter of any sweep is thin-walled.
Category category_of(unsigned seed);

struct Model {
  unsigned seed = 0;
  Category category = Category::Generic;
  std::string kind;  // the construction within the category, e.g. "sphere_gap"
  std::string text;  // algebraic3d
  double size = 10;  // the model size L (all models fit in about [-6, 6]^3)
  double h = 1;      // the global h for a few thousand tets (see h_for_volume)
};

// The model of a seed. A candidate whose solid is nearly empty (coarse
// reference volume below 2 % of its box; a thin model's need only be
// nonzero) is drawn again from the same generator, so the result is still
// a function of the seed.
Model generate(unsigned seed);

// h for about `target` tets in a solid of volume V: a regular tet of edge h
// has volume h^3 / (6 sqrt 2) ~ h^3 / 8.5, and our meshes of these models
// hold about 3x fewer tets than V / that at the global h alone, because
// curvature and small features refine them locally (measured on seeds
// 1-24: 2.5-13k tets for a target of 3000); h = (8.5 * 3 V / N)^(1/3).
double h_for_volume(double volume, double target);

}  // namespace mg::random_csg
