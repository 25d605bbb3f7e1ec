#include "front3d/insert_point.h"

#include <algorithm>
#include <array>
#include <vector>

#include "geom/predicates.h"

namespace mg::front3d {

InsertedPoint insert_point(Mesh& m, const Vec3& p) {
  InsertedPoint out;
  struct Holder {
    Index tet;
    std::array<int, 4> sign;  // orient3d of the tet with vertex i replaced by p
  };
  std::vector<Holder> holders;
  for (Index t = 0; t < m.num_tets(); ++t) {
    const Tet& T = m.tet(t);
    Holder h{t, {}};
    bool in = true;
    for (int i = 0; i < 4 && in; ++i) {
      std::array<const double*, 4> q;
      for (int j = 0; j < 4; ++j) q[j] = m.point(T.v[j]).data();
      q[i] = p.data();
      h.sign[i] = pred::orient3d(q[0], q[1], q[2], q[3]);
      in = h.sign[i] >= 0;
    }
    if (!in) continue;
    for (Index v : T.v)
      if (m.point(v) == p) {
        out.ok = true;
        out.index = v;
        return out;
      }
    holders.push_back(h);
  }
  if (holders.empty()) {
    out.error = "it lies outside the mesh (between a curved surface and the triangles meshing it?)";
    return out;
  }
  // A face holding p must be shared by two holders; one that is not lies on
  // the mesh's boundary, where p would need to be a surface vertex.
  std::vector<std::array<Index, 3>> zero_faces;
  for (const Holder& h : holders)
    for (int i = 0; i < 4; ++i)
      if (h.sign[i] == 0) {
        std::array<Index, 3> f;
        for (int j = 0, k = 0; j < 4; ++j)
          if (j != i) f[size_t(k++)] = m.tet(h.tet).v[size_t(j)];
        std::sort(f.begin(), f.end());
        zero_faces.push_back(f);
      }
  std::sort(zero_faces.begin(), zero_faces.end());
  for (size_t k = 0; k < zero_faces.size(); ++k) {
    const bool paired = (k + 1 < zero_faces.size() && zero_faces[k + 1] == zero_faces[k]) ||
                        (k > 0 && zero_faces[k - 1] == zero_faces[k]);
    if (!paired) {
      out.error = "it lies on the boundary of the mesh";
      return out;
    }
  }
  out.index = m.add_point(p);
  for (const Holder& h : holders) {
    const Tet old = m.tet(h.tet);
    bool first = true;
    for (int i = 0; i < 4; ++i) {
      if (h.sign[i] == 0) continue;
      Tet t = old;
      t.v[size_t(i)] = out.index;
      if (first) m.tet(h.tet) = t;
      else m.add_tet(t);
      first = false;
    }
  }
  out.tets_split = static_cast<int>(holders.size());
  out.ok = true;
  return out;
}

}  // namespace mg::front3d
