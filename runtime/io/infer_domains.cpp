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
  if (m.num_tets() == 0) return;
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
