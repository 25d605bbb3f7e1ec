// The environment of a base front element in reference position (section
// 5.1: "get environment", "transform to reference position").
//
// Points 0..dim-1 are the base element's points and face 0 is the base
// element itself. Faces are front lines (2D) or front triangles (3D), oriented
// as in rule_table.h. The incidence lists let a matcher follow the front
// from point to point without scanning it.
#pragma once

#include <cassert>
#include <vector>

namespace mg::rules {

class Environment {
 public:
  explicit Environment(int dim = 2) : dim_(dim) {}

  void clear(int dim);
  // (Inline, by element: the 3D step adds ~50 points and ~90 faces a step,
  // and the out-of-line range inserts were a tenth of its gather.)
  int add_point(const double* x) {
    for (int i = 0; i < dim_; ++i) x_.push_back(x[i]);
    finalized_ = false;
    return npoints() - 1;
  }
  int add_face(const int* pts) {
    for (int i = 0; i < dim_; ++i) {
      assert(pts[i] >= 0 && pts[i] < npoints());
      face_.push_back(pts[i]);
    }
    finalized_ = false;
    return nfaces() - 1;
  }
  // Builds the point -> face incidence lists; call after the last add_face.
  void finalize();

  int dim() const { return dim_; }
  int npoints() const { return static_cast<int>(x_.size()) / dim_; }
  int nfaces() const { return static_cast<int>(face_.size()) / dim_; }
  const double* x(int p) const {
    assert(p >= 0 && p < npoints());
    return &x_[p * dim_];
  }
  const int* face(int f) const {
    assert(f >= 0 && f < nfaces());
    return &face_[f * dim_];
  }
  // Faces through point p, in increasing face order.
  const int* incident_begin(int p) const {
    assert(finalized_ && p >= 0 && p < npoints());
    return incident_.data() + first_[p];
  }
  const int* incident_end(int p) const { return incident_.data() + first_[p + 1]; }

 private:
  int dim_;
  bool finalized_ = false;
  std::vector<double> x_;
  std::vector<int> face_;
  std::vector<int> first_;
  std::vector<int> incident_;
  std::vector<int> fill_;  // finalize's cursors
};

}  // namespace mg::rules
