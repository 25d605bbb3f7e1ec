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
  double h() const { return h_; }

 private:
  double o_[2] = {0, 0}, u_[2] = {1, 0};
  double h_ = 1;
};

}  // namespace mg::front2d
