#include "mesh/mesh.h"

#include <algorithm>

namespace mg {

Index Mesh::add_tet(const Tet& t) {
#ifndef NDEBUG
  for (Index v : t.v) assert(v >= 0 && v < num_points());
#endif
  tets_.push_back(t);
  return Index(tets_.size() - 1);
}

Index Mesh::add_triangle(const Triangle& t) {
#ifndef NDEBUG
  for (Index v : t.v) assert(v >= 0 && v < num_points());
#endif
  assert(t.face < num_face_descriptors());
  triangles_.push_back(t);
  return Index(triangles_.size() - 1);
}

Index Mesh::add_segment(const Segment& s) {
#ifndef NDEBUG
  for (Index v : s.v) assert(v >= 0 && v < num_points());
#endif
  segments_.push_back(s);
  return Index(segments_.size() - 1);
}

Index Mesh::find_or_add_face_descriptor(const FaceDescriptor& f) {
  for (size_t i = 0; i < faces_.size(); ++i) {
    const FaceDescriptor& g = faces_[i];
    if (g.surface == f.surface && g.bc == f.bc && g.domain_in == f.domain_in &&
        g.domain_out == f.domain_out)
      return Index(i);
  }
  return add_face_descriptor(f);
}

int Mesh::max_domain() const {
  int m = 0;
  for (const Tet& t : tets_) m = std::max(m, t.domain);
  for (const Prism& p : prisms_) m = std::max(m, p.domain);
  for (const Triangle& t : triangles_) m = std::max(m, t.domain);
  for (const FaceDescriptor& f : faces_) m = std::max({m, f.domain_in, f.domain_out});
  if (dim_ == 2)
    for (const Segment& s : segments_) m = std::max({m, s.left, s.right});
  return m;
}

std::array<Vec3, 2> Mesh::bounding_box() const {
  std::array<Vec3, 2> b{Vec3{0, 0, 0}, Vec3{0, 0, 0}};
  if (points_.empty()) return b;
  b[0] = b[1] = points_[0];
  for (const Vec3& p : points_)
    for (int k = 0; k < 3; ++k) {
      b[0][k] = std::min(b[0][k], p[k]);
      b[1][k] = std::max(b[1][k], p[k]);
    }
  return b;
}

}  // namespace mg
