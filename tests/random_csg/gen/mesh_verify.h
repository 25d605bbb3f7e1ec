// A tet mesh of a CSG model held against the model itself (any mesher's
// mesh: ours or Netgen's, read from a file). Domain k is tlo k (1-based, in
// file order, as both meshers number them).
//
// 1. Volume. A surface triangle T (circumradius rho, circumcentre o,
//    centroid g) whose corners lie on a surface of curvature at most
//    kappa = 1/R there is covered by the cap of the sphere of radius R
//    through its circumcircle (exact for a sphere: an inscribed triangle's
//    circumcircle is a circle on it). Above a point of T at distance d from
//    o the cap is sqrt(R^2 - d^2) - sqrt(R^2 - rho^2) <= (rho^2 - d^2) /
//    (2 sqrt(R^2 - rho^2)) high, and the mean of d^2 over T is |g - o|^2 +
//    (la^2 + lb^2 + lc^2) / 36, so the slab between T and the surface has
//    volume at most area(T) m(T), m(T) = (rho^2 - mean d^2) /
//    (2 sqrt(R^2 - rho^2)). kappa is the largest principal curvature at T's
//    corners and centroid, times 1.25 (the curvature may grow over T; a
//    cylinder, curved one way only, gets about twice its real error). So
//      |V_mesh(k) - V(k)| <= B(k) = sum_{T on domain k} area(T) m(T)
//                                    + 4 sigma(k) + 1e-9 V(k),
//    sigma the reference's own standard-deviation bound (csg_volume.h).
//    On a sphere B is about 1.25x the true error (1.25 from kappa); on
//    plane faces m = 0, so a box model's bound is the reference's 4 sigma
//    alone (~1e-4 of the volume); a curved model's is about the chordal
//    error the size rules allow (~0.5-5 % at these h).
// 2. Points. A piece smaller than B (a missing 1/20-size feature) escapes
//    the volume test; the point test does not: every sample point x whose
//    cube of half-size m around it the interval test proves inside tlo k
//    must lie in a tet of domain k, and one proven outside every tlo in no
//    tet, with m = 2 max_T s(T) + 1e-7 L, s(T) = R - sqrt(R^2 - rho^2) the
//    cap's height (the mesh surface is within max s of the true one).
//    Points are drawn uniformly in the box and, ten times as many, near the
//    boundary (around the reference's undecided leaves, so small features
//    get their share).
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"
#include "csg_volume.h"
#include "mesh/mesh.h"

namespace mg::random_csg {

struct DomainVolume {
  double mesh = 0, reference = 0, sigma = 0, bound = 0;
  double rel_error() const { return reference > 0 ? (mesh - reference) / reference : 0; }
  bool ok() const { return std::abs(mesh - reference) <= bound; }
};

struct Verification {
  std::vector<DomainVolume> domains;  // per tlo
  double max_sag = 0, margin = 0;
  long long points_tested = 0, points_wrong = 0;
  std::string first_wrong;  // the first misplaced point, described
  std::string message;      // "" if everything holds, else what failed
  bool ok() const { return message.empty(); }
};

// The reference volume of each tlo (octree depth 7, 4 samples a leaf),
// with the boundary cells the point test samples around.
std::vector<VolumeEstimate> reference_volumes(const csg::Geometry& g, unsigned seed);

Verification verify_mesh(const csg::Geometry& g, const Mesh& m,
                         const std::vector<VolumeEstimate>& ref, unsigned seed);

}  // namespace mg::random_csg
