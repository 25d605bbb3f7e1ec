// Point moves on a surface (paper, section 7, in the tangent plane of
// section 5.1): every candidate position is found in the tangent plane of
// the point, projected onto the point's surface, and accepted only if the
// star stays valid (see surface_improve.h: exact orient2d in the tangent
// plane at the new place, normals along the surface normals, no
// degeneration) and the step's objective improves.
#pragma once

#include <vector>

#include "improve/surface_data.h"

namespace mg::improve {

struct SurfaceMoveContext {
  const FaceProjector& project;  // called side by side from several threads if threads > 1
  double min_normal_cos;
  // The faces' points side by side (the moves of one face never touch
  // another's): the same moves for any count.
  int threads = 1;
};

// True iff p's star is valid with p at q (on the surface, normal nq there):
// every triangle positive by the exact orient2d of the star projected into
// the tangent plane at q, and its corner alignment >= min_cos.
bool surface_star_valid(const SurfaceData& d, const SurfaceTopology& topo, Index p, const Vec3& q, const Vec3& nq,
                        double min_cos);
// The star's smallest corner alignment as it is.
double surface_star_alignment(const SurfaceData& d, const SurfaceTopology& topo, Index p);
// The part of err (3D) that depends on p, with p at q.
double surface_star_functional(const SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                               const FunctionalOptions& o, Index p, const Vec3& q);

// Laplace (Gauss-Seidel): towards the centre of the neighbours, the
// tangential part of that step, projected; halved up to 5 times if invalid.
long long surface_laplace(SurfaceData& d, const SurfaceTopology& topo, const SurfaceMoveContext& c);
// One node-wise minimisation pass of err: a Newton step of the functional
// of the star mapped into the tangent plane, then a line search on the
// projected positions with the true 3D functional.
long long surface_optimize(SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                           const FunctionalOptions& o, const SurfaceMoveContext& c);
// Compass search in the tangent plane maximising the star's min angle, for
// points with a triangle below `below` degrees; never lowers it.
long long surface_polish(SurfaceData& d, const SurfaceTopology& topo, double below, const SurfaceMoveContext& c);

}  // namespace mg::improve
