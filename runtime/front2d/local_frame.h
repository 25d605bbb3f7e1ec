// The map between the plane and the reference position of one base segment
// (section 5.1, "transform to reference position"): base start at the
// origin, base along +x, lengths divided by the local mesh size h.
//
// The rule step (rule_step.h) sees only reference coordinates through this
// interface, so the surface mesher can drive the same step with a map into a
// tangent plane, and graded plane meshes can use the local curvilinear system
// of section 6 (|grad h| >= 0.3) by supplying another BaseMap (the hook:
// Options::map in mesher2d.h).
#pragma once

#include <functional>

namespace mg::front2d {

class RefMap {
 public:
  virtual ~RefMap() = default;
  virtual void to_ref(const double* x, double* r) const = 0;
  virtual void from_ref(const double* r, double* x) const = 0;
};

// A RefMap the mesher re-targets at every base segment.
class BaseMap : public RefMap {
 public:
  // a, b: the base's real end points; h: the mesh size at its midpoint.
  virtual void set(const double* a, const double* b, double h) = 0;
  // The real distance from the base midpoint within which lies every point
  // whose reference position is within ref_radius of the base's reference
  // midpoint (the mesher gathers the environment in that radius).
  virtual double real_radius(double ref_radius) const = 0;
  // For maps with a branch cut: if the segment from `from` to x crosses it,
  // writes x's reference position continued along the segment (the other
  // branch) and returns true; else false.
  virtual bool branch_ref(const double* from, const double* x, double* r) const {
    (void)from, (void)x, (void)r;
    return false;
  }
};

// The similarity of the locally constant h: rotation, translation, 1/h.
class SimilarityMap final : public BaseMap {
 public:
  void set(const double* a, const double* b, double h) override;
  void to_ref(const double* x, double* r) const override {
    const double dx = x[0] - o_[0], dy = x[1] - o_[1];
    r[0] = (u_[0] * dx + u_[1] * dy) / h_;
    r[1] = (u_[0] * dy - u_[1] * dx) / h_;
  }
  void from_ref(const double* r, double* x) const override {
    const double px = r[0] * h_, py = r[1] * h_;
    x[0] = o_[0] + (u_[0] * px - u_[1] * py);
    x[1] = o_[1] + (u_[1] * px + u_[0] * py);
  }
  double real_radius(double ref_radius) const override { return ref_radius * h_; }
  double h() const { return h_; }

 private:
  double o_[2] = {0, 0}, u_[2] = {1, 0};
  double h_ = 1;
};

// The local orthogonal curvilinear system of section 6 ("if h changes fast,
// |grad h| >= 0.3, ... such that the unit length in this system corresponds
// to h"). At each base the field is linearised, h(x) ~ h_m + grad h . (x - m)
// at the base midpoint m, and replaced by the cone h(x) = g |x - c| with
// g = |grad h| and apex c = m - (h_m / g) grad h / g, which has the same value
// and gradient at m. For that cone the conformal map
//   w(x) = log(x - c) / g          (complex logarithm, log-polar coordinates)
// has |dw/dx| = 1 / (g |x - c|) = 1 / h(x) exactly: unit length in w is h
// everywhere, the system is orthogonal (conformal), and a rule applied there
// grows its triangles with h (a layer of equal rule triangles in w gets
// wider and taller by the factor h changes across it). w is then moved so
// that the base starts at 0 and runs along +x, as for the similarity.
// Where |grad h| < threshold the map is the similarity of SimilarityMap.
//
// The branch cut of the logarithm is the ray from c away from m (behind
// the apex, at least h_m / g_max from m); a front segment crossing it is
// given the continued branch (branch_ref). Validity never depends on the
// map: the mesher checks every triangle in real coordinates.
class CurvilinearMap final : public BaseMap {
 public:
  using Field = std::function<double(double x, double y)>;
  // h: the mesh size; threshold: |grad h| from which the log-polar system
  // is used; g_max caps g (keeps the apex at least h_m / g_max behind m).
  explicit CurvilinearMap(const Field& h, double threshold = 0.3, double g_max = 0.8)
      : h_(h), threshold_(threshold), g_max_(g_max) {}

  void set(const double* a, const double* b, double h) override;
  void to_ref(const double* x, double* r) const override;
  void from_ref(const double* r, double* x) const override;
  double real_radius(double ref_radius) const override;
  bool branch_ref(const double* from, const double* x, double* r) const override;

  bool curved() const { return curved_; }  // the last set() used the log-polar system
  double gradient() const { return grad_; }  // |grad h| estimated at the last base
  long long curved_sets = 0, sets = 0;     // statistics

 private:
  void w_of(const double* x, double* w) const;  // log-polar coordinates (u-rotated)
  void ref_of_w(const double* w, double* r) const;

  const Field& h_;
  double threshold_, g_max_;
  SimilarityMap sim_;
  bool curved_ = false;
  double grad_ = 0;
  double g_ = 1, c_[2] = {0, 0}, u_[2] = {1, 0};  // cone slope, apex, gradient direction
  double wa_[2] = {0, 0}, e_[2] = {1, 0};         // base start in w, base direction in w
  double m_[2] = {0, 0}, ref_mid_[2] = {0.5, 0};  // real base midpoint, ref base midpoint
};

}  // namespace mg::front2d
