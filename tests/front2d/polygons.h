// Test inputs for the plane front: polygons with holes, subdivided by h.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "front2d/mesher2d.h"

namespace mg::front2d::test {

using Loop = std::vector<std::array<double, 2>>;  // corners in order

// Boundary of the loops (outer ccw, holes cw), every edge cut into
// round(length/h(midpoint)) equal pieces.
inline Input polygon_input(const std::vector<Loop>& loops, const SizeFunction& h) {
  Input in;
  for (const Loop& loop : loops) {
    const int first = static_cast<int>(in.xy.size() / 2);
    const size_t n = loop.size();
    for (size_t i = 0; i < n; ++i) {
      const auto& a = loop[i];
      const auto& b = loop[(i + 1) % n];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double hm = h(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
      const int pieces = std::max(1, static_cast<int>(std::lround(len / hm)));
      for (int k = 0; k < pieces; ++k) {
        const double t = double(k) / pieces;
        in.xy.push_back(k == 0 ? a[0] : a[0] + t * (b[0] - a[0]));
        in.xy.push_back(k == 0 ? a[1] : a[1] + t * (b[1] - a[1]));
      }
    }
    const int last = static_cast<int>(in.xy.size() / 2);
    for (int p = first; p < last; ++p) {
      in.segments.push_back(p);
      in.segments.push_back(p + 1 < last ? p + 1 : first);
    }
  }
  return in;
}

// The same with graded pieces: the points are equally spaced in the
// integral of 1/h along each edge (trapezoidal rule on 512 samples).
inline Input graded_polygon_input(const std::vector<Loop>& loops, const SizeFunction& h) {
  Input in;
  constexpr int kSamples = 512;
  for (const Loop& loop : loops) {
    const int first = static_cast<int>(in.xy.size() / 2);
    const size_t n = loop.size();
    for (size_t i = 0; i < n; ++i) {
      const auto& a = loop[i];
      const auto& b = loop[(i + 1) % n];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      std::vector<double> cum(kSamples + 1, 0.0);
      auto inv_h = [&](double t) { return 1.0 / h(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])); };
      for (int k = 1; k <= kSamples; ++k) {
        const double t0 = double(k - 1) / kSamples, t1 = double(k) / kSamples;
        cum[k] = cum[k - 1] + 0.5 * (inv_h(t0) + inv_h(t1)) * len / kSamples;
      }
      const int pieces = std::max(1, static_cast<int>(std::lround(cum[kSamples])));
      int k = 0;
      for (int j = 0; j < pieces; ++j) {
        const double target = cum[kSamples] * j / pieces;
        while (k < kSamples && cum[k + 1] < target) ++k;
        const double f = cum[k + 1] > cum[k] ? (target - cum[k]) / (cum[k + 1] - cum[k]) : 0.0;
        const double t = j == 0 ? 0.0 : (k + f) / kSamples;
        in.xy.push_back(j == 0 ? a[0] : a[0] + t * (b[0] - a[0]));
        in.xy.push_back(j == 0 ? a[1] : a[1] + t * (b[1] - a[1]));
      }
    }
    const int last = static_cast<int>(in.xy.size() / 2);
    for (int p = first; p < last; ++p) {
      in.segments.push_back(p);
      in.segments.push_back(p + 1 < last ? p + 1 : first);
    }
  }
  return in;
}

// Signed area enclosed by the segments (domain on the left: positive).
inline double boundary_area(const Input& in) {
  double a = 0;
  for (size_t s = 0; s < in.segments.size() / 2; ++s) {
    const double* p = &in.xy[2 * in.segments[2 * s]];
    const double* q = &in.xy[2 * in.segments[2 * s + 1]];
    a += 0.5 * (p[0] * q[1] - p[1] * q[0]);
  }
  return a;
}

inline Loop rectangle(double x0, double y0, double x1, double y1, bool ccw = true) {
  Loop l = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (!ccw) std::reverse(l.begin(), l.end());
  return l;
}

inline Loop regular_polygon(double cx, double cy, double r, int n, bool ccw = true) {
  Loop l;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n * (ccw ? 1 : -1);
    l.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return l;
}

// Star-shaped polygon around (cx, cy) with n corners at random radii in
// [rmin, rmax] and evenly spaced angles.
inline Loop random_star(std::mt19937& rng, double cx, double cy, double rmin, double rmax, int n) {
  std::uniform_real_distribution<double> ur(rmin, rmax);
  Loop l;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = ur(rng);
    l.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return l;
}

}  // namespace mg::front2d::test
