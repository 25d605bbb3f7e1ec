// The graded size field of paper section 6: h is given on the boundary (the
// length of each boundary segment) and extended into the domain by solving
// the Dirichlet problem for the Laplace equation with a boundary element
// method; h(x) in the interior is then a sum over the boundary.
//
// Formulation: double-layer potential with piecewise constant density per
// segment, collocation at segment midpoints (a second-kind equation).
//   u(x) = 1/(2 pi) sum_j phi_j theta_j(x) + sum_k a_k log|x - z_k|
// theta_j(x) is the signed angle under which segment j is seen from x; it is
// exactly the double-layer integral of a constant density over a straight
// segment, so assembly and evaluation need no quadrature, there is no
// singular self-term (the kernel vanishes on the segment's own line; the
// jump gives the diagonal 1/2), and evaluation stays exact for the discrete
// density arbitrarily close to the boundary. Why not the single layer: its
// first-kind system has condition number growing like N and is singular
// when the domain's logarithmic capacity is 1; the double layer is well
// conditioned and reproduces constants exactly (row sums are 1).
// Holes: the interior double layer has the hole indicators as null space;
// as in Greenbaum, Greengard & McFadden (J. Comput. Phys. 1993) one adds a
// log source a_k log|x - z_k| with z_k inside hole k and the condition
// sum_{j in hole k} phi_j len_j = 0, which makes the system regular.
//
// The result is clamped to [min boundary h, max boundary h] (maximum
// principle of the exact solution; the clamp guards discretisation error)
// and capped by the domain's maxh. For fast queries during meshing, h is
// cached on a quadtree with bilinear interpolation, refined until the
// interpolation error at each cell's centre and edge midpoints is below
// cache_tol relative; within near_factor segment lengths of the boundary
// (where the discrete potential varies on the segment scale) and outside
// the domain the boundary sum is evaluated directly.
//
// Evaluation (h_direct, and the cache's corner values) uses a treecode: the
// segments are grouped in a binary tree of spatial clusters; a cluster seen
// from x under a small angle (radius <= half the distance) contributes
// through its multipole expansion Im sum_k C_k (x - z0)^-k of the complex
// form of the double layer, sum_j phi_j [log(b_j - x) - log(a_j - x)]
// (kMultipoleTerms terms; error below 1e-6 of the boundary values, tested);
// near clusters are summed exactly. O(log N) per point instead of N atan2.
// u() stays the exact sum.
//
// When used (runtime/app/plane_pipeline.cpp): for domains with at most
// kBemMaxSegments boundary segments; larger boundaries use the cheaper
// graded PointSourceSizeField (the dense LU is O(N^3)).
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "geom2d/boundary_mesh.h"
#include "geom2d/size_field.h"

namespace mg::geom2d {

// The dense solve (assembly + LU) for 2000 segments takes about 0.56 s CPU
// on the shared 2-core box, 3000 about 1.6 s (bench/bem_bench.cpp).
constexpr int kBemMaxSegments = 2000;

struct BemOptions {
  double cap = std::numeric_limits<double>::infinity();  // the domain's maxh
  bool clamp = true;         // to [min, max] of the boundary values
  bool cache = true;         // build the quadtree cache
  double cache_tol = 1e-3;   // relative bilinear interpolation error at check points
  double near_factor = 2.0;  // direct evaluation within this many segment lengths
  int max_depth = 12;        // quadtree depth limit
  // Optional: h = min(BEM value, limit->h(x)). The harmonic extension has no
  // bound on |grad h| (near a small hole it grows like a logarithm), and the
  // front without the curvilinear system of section 6 needs a graded h;
  // make_bem_size_field limits by the boundary's graded point-source field.
  std::shared_ptr<const SizeField> limit;
};

class BemSizeField : public SizeField {
 public:
  // loops[l][i] is a point; segment i of loop l goes from loops[l][i] to
  // loops[l][(i+1) % n], the domain on its left (outer loops
  // counterclockwise, holes clockwise). values[l][i] is the boundary value
  // on that segment.
  BemSizeField(const std::vector<std::vector<Vec2>>& loops, const std::vector<std::vector<double>>& values,
               const BemOptions& opt = {});

  double h(const Vec2& x) const override;  // cached, clamped, capped
  double h_direct(const Vec2& x) const;    // boundary sum, clamped, capped
  double u(const Vec2& x) const;           // raw boundary sum (no clamp, no cap)
  double u_tree(const Vec2& x) const;      // the same by the treecode

  int segments() const { return static_cast<int>(a_.size()); }
  double min_boundary_value() const { return vmin_; }
  double max_boundary_value() const { return vmax_; }
  int cache_leaves() const { return leaves_; }
  int cache_direct_leaves() const { return direct_leaves_; }
  const std::vector<double>& density() const { return phi_; }
  const std::vector<double>& log_coefficients() const { return logc_; }

 private:
  double finish(double v) const;
  bool inside(const Vec2& x) const;  // crossing parity of a horizontal ray
  void build_cache();
  void build_tree();

  // segments as flat arrays
  std::vector<Vec2> a_, b_;
  std::vector<double> len_;
  std::vector<double> phi_;   // density per segment
  std::vector<Vec2> z_;       // one point inside each hole
  std::vector<double> logc_;  // log source strength per hole
  double vmin_ = 0, vmax_ = 0;
  BemOptions opt_;

  // quadtree cache: node n covers the square lo_ + size_ * 2^-depth * (i, j)
  struct Node {
    Vec2 lo = Vec2::Zero();
    double size = 0;
    int child = -1;  // first of 4 children (x-major: 0 = lower left, 1 = lower right, 2 = upper left, 3 = upper right)
    int kind = 0;    // 0 inner node, 1 bilinear leaf, 2 direct leaf
    double v[4] = {0, 0, 0, 0};  // corner values (ll, lr, ul, ur) for bilinear leaves
  };
  std::vector<Node> nodes_;
  int leaves_ = 0, direct_leaves_ = 0;

  // treecode: clusters of segments perm_[lo, hi)
  static constexpr int kMultipoleTerms = 20;
  struct Cluster {
    int lo = 0, hi = 0;
    int child = -1;     // first of two children, -1 for a leaf
    double cx = 0, cy = 0, r2 = 0;  // centre, squared radius (all end points)
    double cre[kMultipoleTerms], cim[kMultipoleTerms];  // C_1..C_P
  };
  std::vector<Cluster> clusters_;
  std::vector<int> perm_;
};

// The BEM field of one domain of a subdivided boundary: boundary values are
// the segment lengths (paper section 6), the cap is the domain's maxh, the
// limit (unless opt.limit is set) the boundary's graded field m.size.
std::shared_ptr<BemSizeField> make_bem_size_field(const BoundaryMesh& m, int domain, BemOptions opt = {});

// Number of boundary segments of a domain (for choosing the field).
int domain_segment_count(const BoundaryMesh& m, int domain);

}  // namespace mg::geom2d
