#include "improve/volume_data.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "mesh/element_quality.h"
#include "mesh/parallel_for.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mg::improve {
namespace {

std::array<Index, 3> sorted3(Index a, Index b, Index c) {
  std::array<Index, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

inline void sub(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2];
}
inline void cross(const double* u, const double* v, double* r) {
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}
inline double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
inline double norm(const double* u) { return std::sqrt(dot(u, u)); }

}  // namespace

Index VolumeData::add_tet(const TetV& v, int dom) {
  Index i;
  if (!free_slots.empty()) {
    i = free_slots.back();
    free_slots.pop_back();
    tet[size_t(i)] = v;
    domain[size_t(i)] = dom;
    alive[size_t(i)] = 1;
  } else {
    i = Index(tet.size());
    tet.push_back(v);
    domain.push_back(dom);
    alive.push_back(1);
  }
  for (Index p : v) star[size_t(p)].push_back(i);
  if (tracking) {
    if (size_t(i) >= measure_cache.size()) measure_cache.resize(size_t(i) + 1), swap_tried.resize(size_t(i) + 1);
    measure_cache[size_t(i)] = std::numeric_limits<double>::quiet_NaN();
    swap_tried[size_t(i)] = 0;
    ++clock;
    for (Index p : v) changed(p, true);
  }
  return i;
}

void VolumeData::remove_tet(Index i) {
  assert(alive[size_t(i)]);
  for (Index p : tet[size_t(i)]) {
    auto& s = star[size_t(p)];
    auto it = std::find(s.begin(), s.end(), i);
    assert(it != s.end());
    *it = s.back();
    s.pop_back();
  }
  if (tracking) {
    ++clock;
    for (Index p : tet[size_t(i)]) changed(p, true);
  }
  alive[size_t(i)] = 0;
  free_slots.push_back(i);
}

void VolumeData::track(TetMeasure m) {
  if (tracking && tracked_measure == m) return;
  tracking = true;
  tracked_measure = m;
  measure_cache.assign(tet.size(), std::numeric_limits<double>::quiet_NaN());
  calm.assign(size_t(num_points()), 0);
  ++clock;
  topo_stamp.assign(size_t(num_points()), clock);
  geo_stamp.assign(size_t(num_points()), clock);
  swap_tried.assign(tet.size(), 0);
  nbr_cache.assign(size_t(num_points()), {});
  nbr_at.assign(size_t(num_points()), 0);
  // protected_faces is sorted: by smallest point already.
  prot_start.assign(size_t(num_points()) + 1, 0);
  prot_rest.clear();
  prot_rest.reserve(protected_faces.size());
  for (const auto& f : protected_faces) {
    if (size_t(f[0]) >= size_t(num_points())) continue;
    ++prot_start[size_t(f[0]) + 1];
    prot_rest.push_back({f[1], f[2]});
  }
  for (size_t i = 1; i < prot_start.size(); ++i) prot_start[i] += prot_start[i - 1];
  prot_count = prot_rest.size() == protected_faces.size() ? protected_faces.size() : size_t(-1);
}

void VolumeData::moved(Index p) {
  if (!tracking) return;
  ++clock;
  for (Index t : star[size_t(p)]) {
    measure_cache[size_t(t)] = std::numeric_limits<double>::quiet_NaN();
    for (Index x : tet[size_t(t)]) changed(x, false);
  }
}

void VolumeData::moved(Index p, TetMeasure m, const double* star_measures) {
  moved(p);
  if (!tracking || m != tracked_measure) return;
  const std::vector<Index>& s = star[size_t(p)];
  for (size_t i = 0; i < s.size(); ++i) measure_cache[size_t(s[i])] = star_measures[i];
}

bool VolumeData::swap_still_fails(Index t) const {
  if (!tracking) return false;
  const std::uint64_t at = swap_tried[size_t(t)];
  if (at == 0) return false;
  // Points appended since tracking began (splits) have no stamps: changed.
  const size_t n = geo_stamp.size();
  for (Index v : tet[size_t(t)]) {
    if (size_t(v) >= n || geo_stamp[size_t(v)] > at) return false;
    for (Index s : star[size_t(v)])
      for (Index x : tet[size_t(s)])
        if (size_t(x) >= n || topo_stamp[size_t(x)] > at) return false;
  }
  return true;
}

void VolumeData::swap_failed(Index t) {
  if (tracking) swap_tried[size_t(t)] = clock;
}

void VolumeData::set_calm(Index p, std::uint8_t bit) {
  if (!tracking) return;
  if (size_t(p) >= calm.size()) calm.resize(size_t(num_points()), 0);
  calm[size_t(p)] |= bit;
}

double VolumeData::star_measure(Index p, TetMeasure m) {
  double lo = 1e300;
  for (Index t : star[size_t(p)]) lo = std::min(lo, measure(t, m));
  return lo;
}

void neighbours(const VolumeData& d, Index p, std::vector<Index>& out) {
  // Insertion into the sorted list: a star's ~70 corners hold ~15 distinct
  // points, so this is cheaper than sorting them all.
  out.clear();
  for (Index t : d.star[size_t(p)])
    for (Index v : d.t(t)) {
      if (v == p) continue;
      const auto it = std::lower_bound(out.begin(), out.end(), v);
      if (it == out.end() || *it != v) out.insert(it, v);
    }
}

const std::vector<Index>& VolumeData::neighbours_of(Index p) {
  const size_t i = size_t(p);
  if (!tracking || i >= topo_stamp.size()) {  // appended points (splits) have no stamp
    neighbours(*this, p, nbr_scratch_);
    return nbr_scratch_;
  }
  if (nbr_cache.size() < topo_stamp.size()) nbr_cache.resize(topo_stamp.size()), nbr_at.resize(topo_stamp.size(), 0);
  if (nbr_at[i] == 0 || topo_stamp[i] > nbr_at[i]) {
    neighbours(*this, p, nbr_cache[i]);
    nbr_at[i] = clock;
  }
  return nbr_cache[i];
}

bool VolumeData::is_protected(Index a, Index b, Index c) const {
  // A surface triangle's points are all fixed: most faces are rejected here.
  if (!fixed[size_t(a)] || !fixed[size_t(b)] || !fixed[size_t(c)]) return false;
  const std::array<Index, 3> k = sorted3(a, b, c);
  if (prot_count != protected_faces.size() || size_t(k[0]) + 1 >= prot_start.size())
    return std::binary_search(protected_faces.begin(), protected_faces.end(), k);
  for (Index i = prot_start[size_t(k[0])]; i < prot_start[size_t(k[0]) + 1]; ++i)
    if (prot_rest[size_t(i)][0] == k[1] && prot_rest[size_t(i)][1] == k[2]) return true;
  return false;
}

void protect_surface(const Mesh& m, VolumeData& d) {
  for (const Triangle& t : m.triangles()) {
    d.protected_faces.push_back(sorted3(t.v[0], t.v[1], t.v[2]));
    for (Index p : t.v) d.fixed[size_t(p)] = 1;
  }
  std::sort(d.protected_faces.begin(), d.protected_faces.end());
  d.protected_faces.erase(std::unique(d.protected_faces.begin(), d.protected_faces.end()),
                          d.protected_faces.end());
  for (size_t p = 0; p < d.star.size(); ++p)
    if (d.star[p].empty()) d.fixed[p] = 1;
}

VolumeData volume_data(const Mesh& m) {
  VolumeData d;
  const size_t np = size_t(m.num_points());
  d.xyz.resize(3 * np);
  for (size_t i = 0; i < np; ++i)
    for (int k = 0; k < 3; ++k) d.xyz[3 * i + size_t(k)] = m.points()[i][size_t(k)];
  d.fixed.assign(np, 0);
  d.star.resize(np);
  d.tet.reserve(size_t(m.num_tets()));
  for (const Tet& t : m.tets()) d.add_tet(t.v, t.domain);
  protect_surface(m, d);
  return d;
}

void write_back(const VolumeData& d, Mesh& m, int threads) {
  // Points the improvement added (edge splits) are appended.
  assert(d.num_points() >= m.num_points());
  const Index n0 = m.num_points();
  // Side by side over fixed blocks (issue 18): the points in place; the live
  // tets counted per block of slots, then written at their block's place in
  // m's own array (its pages are touched already: no new one is filled on
  // one thread). The same tets in the same order for any `threads`.
  constexpr long long kBlock = 1 << 15;
  parallel_for(num_blocks(n0, kBlock), threads, [&](long long b) {
    for (Index i = Index(b * kBlock), e = Index(std::min<long long>(n0, (b + 1) * kBlock)); i < e; ++i)
      for (int k = 0; k < 3; ++k) m.point(i)[size_t(k)] = d.p(i)[k];
  });
  for (Index i = n0; i < d.num_points(); ++i) m.add_point(Vec3{d.p(i)[0], d.p(i)[1], d.p(i)[2]});
  const long long nb = num_blocks(d.num_slots(), kBlock);
  std::vector<Index> before(size_t(nb) + 1, 0);
  parallel_for(nb, threads, [&](long long b) {
    Index c = 0;
    for (Index i = Index(b * kBlock), e = Index(std::min<long long>(d.num_slots(), (b + 1) * kBlock)); i < e; ++i)
      c += d.alive[size_t(i)] ? 1 : 0;
    before[size_t(b) + 1] = c;
  });
  for (size_t b = 0; b < size_t(nb); ++b) before[b + 1] += before[b];
  const Index live = before.back();
  while (m.num_tets() > live) m.remove_tet(m.num_tets() - 1);  // from the end: no moves
  if (m.num_tets() < live) {
    m.reserve_tets(live);
    while (m.num_tets() < live) m.add_tet(Tet{});  // overwritten below
  }
  parallel_for(nb, threads, [&](long long b) {
    Index at = before[size_t(b)];
    for (Index i = Index(b * kBlock), e = Index(std::min<long long>(d.num_slots(), (b + 1) * kBlock)); i < e; ++i)
      if (d.alive[size_t(i)]) m.tet(at++) = Tet{d.t(i), d.domain[size_t(i)]};
  });
}

bool positive(const VolumeData& d, const TetV& v) {
  return pred::orient3d(d.p(v[0]), d.p(v[1]), d.p(v[2]), d.p(v[3])) > 0;
}

bool positive_with(const VolumeData& d, const TetV& v, Index moved, const double* q) {
  const double* c[4];
  for (int k = 0; k < 4; ++k) c[k] = v[size_t(k)] == moved ? q : d.p(v[size_t(k)]);
  return pred::orient3d(c[0], c[1], c[2], c[3]) > 0;
}

bool star_valid_with(const VolumeData& d, Index p, const double* q) {
  for (Index t : d.star[size_t(p)])
    if (!positive_with(d, d.t(t), p, q)) return false;
  return true;
}

double tet_measure(const double* a, const double* b, const double* c, const double* d, TetMeasure m) {
  if (m == TetMeasure::RadiusRatio || m == TetMeasure::Combined) {
    const double rr = tet_radius_ratio({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}, {d[0], d[1], d[2]});
    if (m == TetMeasure::RadiusRatio || !(rr > 0)) return rr;
    return std::min(rr, tet_measure(a, b, c, d, TetMeasure::MinSinDihedral));
  }
  // sin of the dihedral angle at edge e = 3 V |e| / (2 A1 A2), A1, A2 the
  // areas of the two faces at e; normalised by the regular tet's 2 sqrt(2)/3.
  // With N_k = |n_k|^2 = (2 A_k)^2 the smallest |e|^2 / (N1 N2) is found
  // without square roots (one at the end).
  double ab[3], ac[3], ad[3], bc[3], bd[3], cd[3];
  sub(b, a, ab), sub(c, a, ac), sub(d, a, ad), sub(c, b, bc), sub(d, b, bd), sub(d, c, cd);
#if defined(__SSE2__)
  {
    // The same operations two at a time (the crosses, dots and quotients
    // in pairs; IEEE rounds them packed as scalar, contraction is off), so
    // the same bits as the scalar code below (issue 18: the swaps and the
    // line searches measure ~10^6 tets a pass).
    auto pair = [](double lo, double hi) { return _mm_set_pd(hi, lo); };
    auto lo_of = [](__m128d x) { return _mm_cvtsd_f64(x); };
    auto hi_of = [](__m128d x) { return _mm_cvtsd_f64(_mm_unpackhi_pd(x, x)); };
    // cross(u, v) of the two lanes, then its squared norm; r0 of lane lo
    // kept for the volume.
    auto cross_n2 = [](const __m128d* u, const __m128d* v, __m128d* r) {
      r[0] = _mm_sub_pd(_mm_mul_pd(u[1], v[2]), _mm_mul_pd(u[2], v[1]));
      r[1] = _mm_sub_pd(_mm_mul_pd(u[2], v[0]), _mm_mul_pd(u[0], v[2]));
      r[2] = _mm_sub_pd(_mm_mul_pd(u[0], v[1]), _mm_mul_pd(u[1], v[0]));
      return _mm_add_pd(_mm_add_pd(_mm_mul_pd(r[0], r[0]), _mm_mul_pd(r[1], r[1])), _mm_mul_pd(r[2], r[2]));
    };
    const __m128d u1[3] = {_mm_set1_pd(ab[0]), _mm_set1_pd(ab[1]), _mm_set1_pd(ab[2])};
    const __m128d v1[3] = {pair(ac[0], ad[0]), pair(ac[1], ad[1]), pair(ac[2], ad[2])};
    __m128d r1[3];
    const __m128d n1 = cross_n2(u1, v1, r1);  // (Nd, Nc)
    // v6 = dot(cross(ab, ac), ad), as dot() sums.
    const double v6 = lo_of(r1[0]) * ad[0] + lo_of(r1[1]) * ad[1] + lo_of(r1[2]) * ad[2];
    if (!(v6 > 0)) return v6 < 0 ? -1.0 : 0.0;
    const __m128d u2[3] = {pair(ac[0], bc[0]), pair(ac[1], bc[1]), pair(ac[2], bc[2])};
    const __m128d v2[3] = {pair(ad[0], bd[0]), pair(ad[1], bd[1]), pair(ad[2], bd[2])};
    __m128d r2[3];
    const __m128d n2 = cross_n2(u2, v2, r2);  // (Nb, Na)
    const double Nd = lo_of(n1), Nc = hi_of(n1), Nb = lo_of(n2), Na = hi_of(n2);
    auto len2 = [](const double* x, const double* y) {  // (dot(x, x), dot(y, y))
      const __m128d p0 = _mm_set_pd(y[0], x[0]), p1 = _mm_set_pd(y[1], x[1]), p2 = _mm_set_pd(y[2], x[2]);
      return _mm_add_pd(_mm_add_pd(_mm_mul_pd(p0, p0), _mm_mul_pd(p1, p1)), _mm_mul_pd(p2, p2));
    };
    const __m128d q1 = _mm_div_pd(len2(ab, ac), pair(Nd * Nc, Nd * Nb));
    const __m128d q2 = _mm_div_pd(len2(ad, bc), pair(Nc * Nb, Nd * Na));
    const __m128d q3 = _mm_div_pd(len2(bd, cd), pair(Nc * Na, Nb * Na));
    const double s = std::min({lo_of(q1), hi_of(q1), lo_of(q2), hi_of(q2), lo_of(q3), hi_of(q3)});
    return v6 * std::sqrt(s) / (2.0 * std::sqrt(2.0) / 3.0);
  }
#endif
  double n[3];
  cross(ab, ac, n);
  const double v6 = dot(n, ad);
  if (!(v6 > 0)) return v6 < 0 ? -1.0 : 0.0;
  const double Nd = dot(n, n);  // face abc (opposite d)
  cross(ab, ad, n);
  const double Nc = dot(n, n);  // face abd
  cross(ac, ad, n);
  const double Nb = dot(n, n);  // face acd
  cross(bc, bd, n);
  const double Na = dot(n, n);  // face bcd
  // Edge ab is shared by abc and abd (opposite d and c), etc.
  const double s = std::min({dot(ab, ab) / (Nd * Nc), dot(ac, ac) / (Nd * Nb), dot(ad, ad) / (Nc * Nb),
                             dot(bc, bc) / (Nd * Na), dot(bd, bd) / (Nc * Na), dot(cd, cd) / (Nb * Na)});
  // sin = 3 V l / (2 A1 A2) = v6 l / sqrt(N1 N2).
  return v6 * std::sqrt(s) / (2.0 * std::sqrt(2.0) / 3.0);
}

double tet_measure(const VolumeData& d, const TetV& v, TetMeasure m) {
  return tet_measure(d.p(v[0]), d.p(v[1]), d.p(v[2]), d.p(v[3]), m);
}

double min_dihedral(const VolumeData& d) {
  double lo = 180;
  for (Index i = 0; i < d.num_slots(); ++i) {
    if (!d.alive[size_t(i)]) continue;
    const TetV& v = d.t(i);
    auto P = [&](int k) { const double* x = d.p(v[size_t(k)]); return Vec3{x[0], x[1], x[2]}; };
    for (double a : tet_dihedral_angles(P(0), P(1), P(2), P(3))) lo = std::min(lo, a);
  }
  return lo;
}

}  // namespace mg::improve
