#include "io/infer_domains.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace mg::io {
namespace {

// Sorted vertex triple and the parity of the permutation that sorts it.
std::pair<std::array<Index, 3>, int> sorted_with_parity(std::array<Index, 3> f) {
  int parity = 0;
  if (f[0] > f[1]) { std::swap(f[0], f[1]); parity ^= 1; }
  if (f[1] > f[2]) { std::swap(f[1], f[2]); parity ^= 1; }
  if (f[0] > f[1]) { std::swap(f[0], f[1]); parity ^= 1; }
  return {f, parity};
}

}  // namespace

void infer_face_domains(Mesh& m) {
  if (m.num_tets() == 0 && m.num_prisms() == 0) return;
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  // Triangle keys sorted, then every tet face looked up among them: a
  // binary search per tet face, no table of all tet faces.
  struct Key { std::array<Index, 3> v; Index tri; };
  std::vector<Key> keys;
  std::vector<int> tri_parity(size_t(m.num_triangles()));
  for (Index i = 0; i < m.num_triangles(); ++i) {
    auto [key, par] = sorted_with_parity(m.triangle(i).v);
    keys.push_back({key, i});
    tri_parity[size_t(i)] = par;
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.v < b.v; });
  std::vector<std::array<int, 2>> in_out(size_t(m.num_triangles()), {0, 0});
  for (const Tet& t : m.tets())
    for (const auto& fi : kFace) {
      auto [key, par] = sorted_with_parity({t.v[fi[0]], t.v[fi[1]], t.v[fi[2]]});
      auto it = std::lower_bound(keys.begin(), keys.end(), key,
                                 [](const Key& a, const std::array<Index, 3>& k) { return a.v < k; });
      for (; it != keys.end() && it->v == key; ++it)
        in_out[size_t(it->tri)][par == tri_parity[size_t(it->tri)] ? 0 : 1] = t.domain;
    }
  // Prisms (identify closesurfaces): their two triangles, outward as a
  // tet's faces above; their sides set the quads' descriptors (a quad's
  // descriptor is its own: the writers give each face one).
  std::map<std::array<Index, 4>, std::array<int, 2>> quad_sides;  // sorted corners -> (in, out)
  auto cyclic_key = [](std::array<Index, 4> q) {
    // The rotation starting at the smallest corner, and whether it runs
    // the other way round (by its second corner against its last).
    const int i = int(std::min_element(q.begin(), q.end()) - q.begin());
    std::rotate(q.begin(), q.begin() + i, q.end());
    const bool reversed = q[1] > q[3];
    if (reversed) std::swap(q[1], q[3]);
    return std::make_pair(q, reversed);
  };
  for (const Prism& p : m.prisms()) {
    static const int kTri[2][3] = {{0, 2, 1}, {3, 4, 5}};
    for (const auto& fi : kTri) {
      auto [key, par] = sorted_with_parity({p.v[fi[0]], p.v[fi[1]], p.v[fi[2]]});
      auto it = std::lower_bound(keys.begin(), keys.end(), key,
                                 [](const Key& a, const std::array<Index, 3>& k) { return a.v < k; });
      for (; it != keys.end() && it->v == key; ++it)
        in_out[size_t(it->tri)][par == tri_parity[size_t(it->tri)] ? 0 : 1] = p.domain;
    }
    static const int kQuad[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
    for (const auto& fq : kQuad) {
      auto [key, rev] = cyclic_key({p.v[fq[0]], p.v[fq[1]], p.v[fq[2]], p.v[fq[3]]});
      quad_sides[key][rev ? 1 : 0] = p.domain;  // outward: the prism is its domain_in
    }
  }
  for (const Quad& q : m.quads()) {
    if (q.face < 0) continue;
    auto [key, rev] = cyclic_key(q.v);
    auto it = quad_sides.find(key);
    if (it == quad_sides.end()) continue;
    FaceDescriptor& d = m.face_descriptor(q.face);
    d.domain_in = it->second[rev ? 1 : 0];
    d.domain_out = it->second[rev ? 0 : 1];
  }
  std::map<std::pair<Index, std::pair<int, int>>, Index> split;  // (old fd, in/out) -> new fd
  std::vector<FaceDescriptor> old;
  for (Index i = 0; i < m.num_face_descriptors(); ++i) old.push_back(m.face_descriptor(i));
  std::vector<bool> used(old.size(), false);
  for (Index ti = 0; ti < m.num_triangles(); ++ti) {
    Triangle& tr = m.triangle(ti);
    if (tr.face < 0) continue;
    int in = in_out[size_t(ti)][0], out = in_out[size_t(ti)][1];
    auto k = std::make_pair(tr.face, std::make_pair(in, out));
    auto f = split.find(k);
    if (f == split.end()) {
      Index fd = tr.face;
      if (used[size_t(fd)]) {
        FaceDescriptor d = old[size_t(fd)];
        d.domain_in = in;
        d.domain_out = out;
        fd = m.add_face_descriptor(d);
      } else {
        used[size_t(fd)] = true;
        m.face_descriptor(fd).domain_in = in;
        m.face_descriptor(fd).domain_out = out;
      }
      f = split.emplace(k, fd).first;
    }
    tr.face = f->second;
  }
}

void infer_segment_domains(Mesh& m) {
  std::unordered_map<long long, int> left_of;  // directed edge a->b -> domain on its left
  auto key = [](Index a, Index b) { return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b); };
  for (const Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) left_of[key(t.v[k], t.v[(k + 1) % 3])] = t.domain;
  for (Index i = 0; i < m.num_segments(); ++i) {
    Segment& s = m.segment(i);
    auto l = left_of.find(key(s.v[0], s.v[1]));
    auto r = left_of.find(key(s.v[1], s.v[0]));
    s.left = l == left_of.end() ? 0 : l->second;
    s.right = r == left_of.end() ? 0 : r->second;
  }
}

}  // namespace mg::io
