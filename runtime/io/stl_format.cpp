#include "io/stl_format.h"

#include <cmath>

#include "io/text_out.h"
#include "mesh/prism_split.h"

namespace mg::io {

void write_stl(const Mesh& mixed, std::ostream& os) {
  // STL has triangles only: a prism layer's quads as their two triangles.
  const Mesh split = mixed.num_quads() > 0 ? split_mixed(mixed) : Mesh(3);
  const Mesh& m = mixed.num_quads() > 0 ? split : mixed;
  TextOut o(os);
  o << "solid mesher\n";
  for (const Triangle& t : m.triangles()) {
    const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (double& x : n) x /= len;
    o << "facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n outer loop\n";
    for (Index k : t.v) {
      const Vec3& p = m.point(k);
      o << "  vertex " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
    o << " endloop\nendfacet\n";
  }
  o << "endsolid mesher\n";
}

}  // namespace mg::io
