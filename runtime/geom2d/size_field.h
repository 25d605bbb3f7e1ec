// Local mesh size h(x) for the plane mesher (paper, section 6: the local
// parameter h is given on the boundary and extended into the domain). The
// boundary subdivision fills a PointSourceSizeField from the boundary; the
// advancing front queries the same field (capped per domain) for the size of
// new elements. This is the cheap graded field; the BEM extension of
// section 6 can implement the same SizeField interface.
#pragma once

#include <memory>
#include <vector>

#include "geom2d/curve.h"

namespace mg::geom2d {

class SizeField {
 public:
  virtual ~SizeField() = default;
  virtual double h(const Vec2& x) const = 0;
};

// h(x) = min(h0, min_i (h_i + grading * |x - x_i|)): every source x_i asks
// for size h_i there and lets h grow at most linearly with slope `grading`
// away from it, so |grad h| <= grading everywhere (the field is a minimum of
// cones, hence Lipschitz with that constant). Sources are kept in a uniform
// grid; a query visits rings of cells around x until the cone bound
// min_h + grading * distance exceeds the best value found, which is a few
// cells for a graded field.
class PointSourceSizeField : public SizeField {
 public:
  PointSourceSizeField(double h0, double grading);

  void add(const Vec2& x, double h);
  // Must be called after the last add and before queries.
  void build();

  double h(const Vec2& x) const override;
  double h_brute_force(const Vec2& x) const;  // the same by a scan, for tests

  double h0() const { return h0_; }
  double grading() const { return grading_; }
  std::size_t size() const { return xs_.size(); }
  const std::vector<Vec2>& source_points() const { return xs_; }
  const std::vector<double>& source_sizes() const { return hs_; }

 private:
  double h0_, grading_;
  std::vector<Vec2> xs_;
  std::vector<double> hs_;
  // grid
  Vec2 lo_ = Vec2::Zero();
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  double hmin_ = 0;
  std::vector<int> start_, items_;  // CSR: sources of cell c are items_[start_[c] .. start_[c+1])
  std::vector<double> cell_hmin_;
  bool built_ = false;
};

// min(cap, base.h(x)): the field of one domain, limited by its maxh.
class CappedSizeField : public SizeField {
 public:
  CappedSizeField(std::shared_ptr<const SizeField> base, double cap) : base_(std::move(base)), cap_(cap) {}
  double h(const Vec2& x) const override { return std::min(cap_, base_->h(x)); }
  double cap() const { return cap_; }

 private:
  std::shared_ptr<const SizeField> base_;
  double cap_;
};

}  // namespace mg::geom2d
