#include "edges/local_faces.h"

namespace mg::edges {

int domain_at(const csg::Geometry& g, const Vec3& x) {
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (g.inside(g.tlos[t].node, x) == csg::Tri::Yes) return static_cast<int>(t) + 1;
  return 0;
}

bool LocalFaces::is_edge() const {
  bool on1 = false, on2 = false;
  for (const EdgeFace& f : faces) (f.surface == s1 ? on1 : on2) = true;
  return on1 && on2;
}

LocalFaces local_faces(const csg::Geometry& g, int s1, int s2, const Vec3& p, double eps) {
  LocalFaces lf;
  lf.s1 = s1;
  lf.s2 = s2;
  const Vec3 n1 = g.surface(s1).gradient(p).normalized();
  const Vec3 n2 = g.surface(s2).gradient(p).normalized();
  const Vec3 t = n1.cross(n2);
  if (!(t.norm() > 1e-10)) return lf;
  lf.regular = true;
  // Dual basis of (n1, n2) in the normal plane: m1.n1 = 1, m1.n2 = 0, ...
  const Vec3 a = n2.cross(t), b = t.cross(n1);
  const Vec3 m1 = a / n1.dot(a), m2 = b / n2.dot(b);
  for (int q = 0; q < 4; ++q) {
    const double sg1 = (q & 2) ? 1 : -1, sg2 = (q & 1) ? 1 : -1;
    const Vec3 w = (sg1 * m1 + sg2 * m2).normalized();
    lf.label[q] = domain_at(g, p + eps * w);
  }
  // Half of surface 1 on the side sg2 of surface 2: between (-, sg2) and (+, sg2).
  for (int h = 0; h < 2; ++h) {
    const int in = lf.label[h], out = lf.label[2 + h];
    if (in != out) lf.faces.push_back({s1, h ? 1 : -1, in, out});
  }
  for (int h = 0; h < 2; ++h) {
    const int in = lf.label[2 * h], out = lf.label[2 * h + 1];
    if (in != out) lf.faces.push_back({s2, h ? 1 : -1, in, out});
  }
  return lf;
}

}  // namespace mg::edges
