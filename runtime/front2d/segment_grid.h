// The plane front's environment search (section 5.1, "get environment"): a
// uniform grid of buckets over the domain box, each holding the front
// segments whose bounding box meets its cell. The alternating digital tree
// of geom/box_tree.h visited ~200 nodes to return a dozen segments (8 % of a
// plane mesh's instructions); a query here reads the few cells under the
// query square. The cells are sized from the expected triangle count, so a
// query reads about as many entries at any h (tests/front2d/engine_test.cpp).
//
// Segments are never moved, only added and removed, and removal is lazy: an
// entry (id, a, b) is live while the front's segment id still runs a -> b;
// a query drops the dead entries of the cells it reads. Output is the ids in
// increasing order, each once (a segment spans several cells), so the
// environment's order does not depend on the search structure.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace mg::front2d {

class SegmentGrid {
 public:
  // The domain box and about `cells` cells (clamped to [1, 2^22]).
  void reset(double xmin, double ymin, double xmax, double ymax, double cells) {
    lo_[0] = xmin, lo_[1] = ymin;
    const double w = std::max(xmax - xmin, 1e-300), h = std::max(ymax - ymin, 1e-300);
    const double n = std::clamp(cells, 1.0, double(1 << 22));
    const double side = std::sqrt(w * h / n);
    nx_ = static_cast<int>(std::clamp(std::ceil(w / side), 1.0, 4096.0));
    ny_ = static_cast<int>(std::clamp(std::ceil(h / side), 1.0, 4096.0));
    inv_[0] = nx_ / w, inv_[1] = ny_ / h;
    cells_.assign(static_cast<size_t>(nx_) * ny_, {});
  }

  // Segment id runs a -> b, from pa to pb.
  void insert(int id, int a, int b, const double* pa, const double* pb) {
    int i0, i1, j0, j1;
    range(std::min(pa[0], pb[0]), std::max(pa[0], pb[0]), 0, i0, i1);
    range(std::min(pa[1], pb[1]), std::max(pa[1], pb[1]), 1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cells_[static_cast<size_t>(j) * nx_ + i].push_back({id, a, b});
  }

  // Appends (after clearing) the live segments whose closed bounding box
  // meets the closed box q = {xmin, ymin, xmax, ymax}, ids ascending;
  // live(id, a, b) says whether an entry is current, xy(p) gives point p.
  // Returns the entries read.
  template <class Live, class Xy>
  long long query(const double q[4], std::vector<int>& out, Live live, Xy xy) {
    out.clear();
    int i0, i1, j0, j1;
    range(q[0], q[2], 0, i0, i1);
    range(q[1], q[3], 1, j0, j1);
    long long read = 0;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        std::vector<Entry>& c = cells_[static_cast<size_t>(j) * nx_ + i];
        for (size_t k = 0; k < c.size();) {
          ++read;
          const Entry e = c[k];
          if (!live(e.id, e.a, e.b)) {
            c[k] = c.back();
            c.pop_back();
            continue;
          }
          ++k;
          const double *p = xy(e.a), *r = xy(e.b);
          if (std::max(p[0], r[0]) < q[0] || std::min(p[0], r[0]) > q[2] || std::max(p[1], r[1]) < q[1] ||
              std::min(p[1], r[1]) > q[3])
            continue;
          out.push_back(e.id);
        }
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return read;
  }

 private:
  struct Entry {
    int id, a, b;
  };
  // The cells [c0, c1] along axis k that the interval [x0, x1] meets
  // (points outside the box fall into the border cells).
  void range(double x0, double x1, int k, int& c0, int& c1) const {
    const int n = k == 0 ? nx_ : ny_;
    auto cell = [&](double x) {
      const double t = (x - lo_[k]) * inv_[k];
      return t < 0 ? 0 : t >= n ? n - 1 : static_cast<int>(t);
    };
    c0 = cell(x0);
    c1 = cell(x1);
  }

  double lo_[2] = {0, 0}, inv_[2] = {1, 1};
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<Entry>> cells_;
};

}  // namespace mg::front2d
