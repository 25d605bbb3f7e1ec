#include "geom2d/size_field.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace mg::geom2d {

PointSourceSizeField::PointSourceSizeField(double h0, double grading) : h0_(h0), grading_(grading) {
  assert(h0 > 0 && grading >= 0);
}

void PointSourceSizeField::add(const Vec2& x, double h) {
  assert(h > 0);
  xs_.push_back(x);
  hs_.push_back(std::min(h, h0_));
  built_ = false;
}

void PointSourceSizeField::build() {
  built_ = true;
  start_.clear();
  items_.clear();
  cell_hmin_.clear();
  nx_ = ny_ = 0;
  if (xs_.empty()) return;
  Vec2 lo = xs_[0], hi = xs_[0];
  hmin_ = hs_[0];
  for (std::size_t i = 0; i < xs_.size(); ++i) {
    lo = lo.cwiseMin(xs_[i]);
    hi = hi.cwiseMax(xs_[i]);
    hmin_ = std::min(hmin_, hs_[i]);
  }
  const Vec2 ext = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  // Sources lie on curves, so a cell of about 8 L / n (L the larger extent)
  // holds a few of them; at most about 4 n cells in all.
  const double n = static_cast<double>(xs_.size());
  const double L = std::max(ext.x(), ext.y());
  const double cell = std::max(8 * L / n, L / std::sqrt(4 * n));
  lo_ = lo;
  cell_ = cell;
  nx_ = std::max(1, static_cast<int>(ext.x() / cell) + 1);
  ny_ = std::max(1, static_cast<int>(ext.y() / cell) + 1);
  const std::size_t nc = static_cast<std::size_t>(nx_) * ny_;
  std::vector<int> cell_of(xs_.size());
  start_.assign(nc + 1, 0);
  cell_hmin_.assign(nc, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < xs_.size(); ++i) {
    const int cx = std::min(nx_ - 1, static_cast<int>((xs_[i].x() - lo.x()) / cell));
    const int cy = std::min(ny_ - 1, static_cast<int>((xs_[i].y() - lo.y()) / cell));
    cell_of[i] = cy * nx_ + cx;
    ++start_[cell_of[i] + 1];
    cell_hmin_[cell_of[i]] = std::min(cell_hmin_[cell_of[i]], hs_[i]);
  }
  for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  items_.resize(xs_.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < xs_.size(); ++i) items_[fill[cell_of[i]]++] = static_cast<int>(i);
}

double PointSourceSizeField::h_brute_force(const Vec2& x) const {
  double best = h0_;
  for (std::size_t i = 0; i < xs_.size(); ++i) best = std::min(best, hs_[i] + grading_ * (x - xs_[i]).norm());
  return best;
}

double PointSourceSizeField::h(const Vec2& x) const {
  assert(built_ && "PointSourceSizeField::build() missing");
  if (xs_.empty()) return h0_;
  double best = h0_;
  // x's cell, clamped to the grid (clamping never increases index distances
  // to grid cells, so ring k is still at least (k-1) cells away from x)
  const int cx = std::clamp(static_cast<int>(std::floor((x.x() - lo_.x()) / cell_)), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((x.y() - lo_.y()) / cell_)), 0, ny_ - 1);
  const int kmax = std::max(nx_, ny_);
  auto visit = [&](int ix, int iy) {
    const int c = iy * nx_ + ix;
    if (start_[c] == start_[c + 1]) return;
    // distance from x to the cell's box bounds every source in it
    const double bx0 = lo_.x() + ix * cell_, by0 = lo_.y() + iy * cell_;
    const double dx = std::max({bx0 - x.x(), 0.0, x.x() - bx0 - cell_});
    const double dy = std::max({by0 - x.y(), 0.0, x.y() - by0 - cell_});
    if (cell_hmin_[c] + grading_ * std::sqrt(dx * dx + dy * dy) >= best) return;
    for (int k = start_[c]; k < start_[c + 1]; ++k) {
      const int i = items_[k];
      best = std::min(best, hs_[i] + grading_ * (x - xs_[i]).norm());
    }
  };
  for (int k = 0; k <= kmax; ++k) {
    if (k >= 1 && hmin_ + grading_ * (k - 1) * cell_ >= best) break;
    const int x0 = cx - k, x1 = cx + k, y0 = cy - k, y1 = cy + k;
    for (int ix = std::max(x0, 0); ix <= std::min(x1, nx_ - 1); ++ix) {
      if (y0 >= 0) visit(ix, y0);
      if (k > 0 && y1 < ny_) visit(ix, y1);
    }
    for (int iy = std::max(y0 + 1, 0); iy <= std::min(y1 - 1, ny_ - 1); ++iy) {
      if (x0 >= 0) visit(x0, iy);
      if (k > 0 && x1 < nx_) visit(x1, iy);
    }
  }
  return best;
}

}  // namespace mg::geom2d
