// Element-count estimate before meshing (issue 9, "an h a thousand times
// smaller than the object"): a mesh that would need more elements than
// --max-elements (default 50 million) is refused at once with the estimate,
// instead of running out of memory hours later; --force meshes anyway.
#pragma once

#include <stdexcept>
#include <string>

#include "app/options.h"
#include "csg/geometry.h"
#include "geom2d/geometry2d.h"

namespace mg::app {

// About how many elements a mesh of h would have: per tlo its box volume /
// h^3 (volume stage) or box surface / h^2 (surface stage), h the smallest of
// -h and the tlo's and its solid's -maxh (none: the box's diameter).
double estimate_csg_elements(const csg::Geometry& g, double maxh, bool volume);
// The geometry's box area / h^2, h the smallest of -h and the domains' -maxh.
double estimate_plane_elements(const geom2d::Geometry2D& g, double maxh);

// "" if the estimate is within o.max_elements (or o.force); else the error
// message: the estimate, the limit and the way out.
std::string element_limit_error(double estimate, const Options& o, const std::string& elements);

// A surface mesh growing far beyond its estimate: the size field keeps
// shrinking (a singular point such as a cone's apex, where the curvature
// grows without bound) and the surface stage would not end. The limit is
// 100 x the estimate, at least 10^6, at most --max-elements; 0 (none) with
// --force or --max-elements 0.
long long surface_triangle_limit(const csg::Geometry& g, const Options& o);
// Thrown from the surface stage's progress callback over the limit; the
// stage reports it as a failure (exit 1) with this message.
struct SurfaceRunaway : std::runtime_error {
  explicit SurfaceRunaway(long long limit);
};

}  // namespace mg::app
