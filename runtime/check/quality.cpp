#include "check/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mesh/element_quality.h"
#include "mesh/parallel_for.h"

namespace mg::check {

void Histogram::add(double x) {
  int b = int((x - lo) / (hi - lo) * 10);
  count[size_t(std::clamp(b, 0, 9))]++;
}

std::string Histogram::to_string(const char* unit) const {
  long long most = *std::max_element(count.begin(), count.end());
  std::string s;
  char buf[128];
  for (int b = 0; b < 10; ++b) {
    double a = lo + (hi - lo) * b / 10, z = lo + (hi - lo) * (b + 1) / 10;
    int bar = most > 0 ? int(std::lround(40.0 * double(count[size_t(b)]) / double(most))) : 0;
    std::snprintf(buf, sizeof buf, "  [%5.1f, %5.1f%s %s %10lld  ", a, z, b == 9 ? "]" : ")", unit,
                  count[size_t(b)]);
    s += buf + std::string(size_t(bar), '#') + "\n";
  }
  return s;
}

TetQuality tet_mesh_quality(const Mesh& m, int threads) {
  TetQuality q;
  q.min_dihedral_hist.lo = 0;
  q.min_dihedral_hist.hi = std::acos(1.0 / 3.0) * 180.0 / M_PI;
  q.tets = m.num_tets();
  if (q.tets == 0) return q;
  q.min_volume = q.min_dihedral = q.radius_ratio_min = INFINITY;
  q.max_dihedral = -INFINITY;
  long long below20 = 0;
  double rr_sum = 0;
  // The per-tet figures (the costly part: angles and radii) are found side
  // by side, a round of tets at a time; they are summed on this thread in
  // tet order, so the result is that of one thread, bit for bit.
  struct PerTet {
    double volume, lo, hi, rr;
  };
  constexpr long long kBlock = 16384, kRound = 16 * kBlock;
  const long long n = m.num_tets();
  std::vector<PerTet> per(size_t(std::min(n, kRound)));
  for (long long r0 = 0; r0 < n; r0 += kRound) {
    const long long rn = std::min(kRound, n - r0);
    parallel_for(num_blocks(rn, kBlock), threads, [&](long long b) {
      for (long long i = b * kBlock, e = std::min(rn, i + kBlock); i < e; ++i) {
        const Tet& t = m.tet(Index(r0 + i));
        const Vec3 &a = m.point(t.v[0]), &b2 = m.point(t.v[1]), &c = m.point(t.v[2]), &d = m.point(t.v[3]);
        const auto dih = tet_dihedral_angles(a, b2, c, d);
        per[size_t(i)] = {tet_volume(a, b2, c, d), *std::min_element(dih.begin(), dih.end()),
                          *std::max_element(dih.begin(), dih.end()), tet_radius_ratio(a, b2, c, d)};
      }
    });
    for (long long i = 0; i < rn; ++i) {
      const PerTet& x = per[size_t(i)];
      q.volume += x.volume;
      q.min_volume = std::min(q.min_volume, x.volume);
      q.min_dihedral = std::min(q.min_dihedral, x.lo);
      q.max_dihedral = std::max(q.max_dihedral, x.hi);
      if (x.lo < 20) ++below20;
      q.min_dihedral_hist.add(x.lo);
      q.radius_ratio_min = std::min(q.radius_ratio_min, x.rr);
      rr_sum += x.rr;
    }
  }
  q.radius_ratio_mean = rr_sum / double(q.tets);
  q.pct_min_dihedral_below_20 = 100.0 * double(below20) / double(q.tets);
  return q;
}

TriangleQuality triangle_mesh_quality(const Mesh& m) {
  TriangleQuality q;
  q.min_angle_hist.lo = 0;
  q.min_angle_hist.hi = 60;
  q.triangles = m.num_triangles();
  if (q.triangles == 0) return q;
  q.min_angle = q.quality_min = INFINITY;
  q.max_angle = -INFINITY;
  long long below20 = 0;
  double qsum = 0;
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
    q.area += triangle_area(a, b, c);
    auto ang = triangle_angles(a, b, c);
    double lo = *std::min_element(ang.begin(), ang.end());
    q.min_angle = std::min(q.min_angle, lo);
    q.max_angle = std::max(q.max_angle, *std::max_element(ang.begin(), ang.end()));
    if (lo < 20) ++below20;
    q.min_angle_hist.add(lo);
    double tq = triangle_quality(m, i);
    q.quality_min = std::min(q.quality_min, tq);
    qsum += tq;
  }
  q.quality_mean = qsum / double(q.triangles);
  q.pct_min_angle_below_20 = 100.0 * double(below20) / double(q.triangles);
  return q;
}

std::string to_string(const TetQuality& q) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "tets: %lld, volume %.10g (smallest tet %.3g)\n"
                "dihedral angles: min %.2f, max %.2f degrees; %.2f%% of tets with min dihedral < 20\n"
                "radius ratio 3 r_in / R: min %.4f, mean %.4f\n"
                "minimum dihedral angle per tet:\n",
                q.tets, q.volume, q.min_volume, q.min_dihedral, q.max_dihedral, q.pct_min_dihedral_below_20,
                q.radius_ratio_min, q.radius_ratio_mean);
  return buf + q.min_dihedral_hist.to_string("deg");
}

std::string to_string(const TriangleQuality& q) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "triangles: %lld, area %.10g\n"
                "angles: min %.2f, max %.2f degrees; %.2f%% of triangles with min angle < 20\n"
                "quality 4 sqrt(3) A / sum l^2: min %.4f, mean %.4f\n"
                "minimum angle per triangle:\n",
                q.triangles, q.area, q.min_angle, q.max_angle, q.pct_min_angle_below_20, q.quality_min,
                q.quality_mean);
  return buf + q.min_angle_hist.to_string("deg");
}

namespace {

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string hist_json(const Histogram& h) {
  std::string s = "{\"lo\": " + num(h.lo) + ", \"hi\": " + num(h.hi) + ", \"count\": [";
  for (size_t b = 0; b < h.count.size(); ++b) s += (b ? ", " : "") + std::to_string(h.count[b]);
  return s + "]}";
}

}  // namespace

std::string to_json(const TetQuality& q) {
  return "{\"tets\": " + std::to_string(q.tets) + ", \"volume\": " + num(q.volume) +
         ", \"min_volume\": " + num(q.min_volume) + ", \"min_dihedral\": " + num(q.min_dihedral) +
         ", \"max_dihedral\": " + num(q.max_dihedral) + ", \"radius_ratio_min\": " + num(q.radius_ratio_min) +
         ", \"radius_ratio_mean\": " + num(q.radius_ratio_mean) +
         ", \"pct_min_dihedral_below_20\": " + num(q.pct_min_dihedral_below_20) +
         ", \"min_dihedral_histogram\": " + hist_json(q.min_dihedral_hist) + "}";
}

std::string to_json(const TriangleQuality& q) {
  return "{\"triangles\": " + std::to_string(q.triangles) + ", \"area\": " + num(q.area) +
         ", \"min_angle\": " + num(q.min_angle) + ", \"max_angle\": " + num(q.max_angle) +
         ", \"quality_min\": " + num(q.quality_min) + ", \"quality_mean\": " + num(q.quality_mean) +
         ", \"pct_min_angle_below_20\": " + num(q.pct_min_angle_below_20) +
         ", \"min_angle_histogram\": " + hist_json(q.min_angle_hist) + "}";
}

}  // namespace mg::check
