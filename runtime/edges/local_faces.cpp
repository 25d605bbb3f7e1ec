#include "edges/local_faces.h"

#include <algorithm>
#include <cmath>

namespace mg::edges {

namespace {

// A few Newton steps along the gradient onto f = 0.
Vec3 onto(const csg::Surface& s, Vec3 x) {
  for (int it = 0; it < 8; ++it) {
    const Vec3 gr = s.gradient(x);
    const double g2 = gr.squaredNorm();
    if (!(g2 > 0)) break;
    x -= (s.value(x) / g2) * gr;
  }
  return x;
}

// Surfaces other than s1, s2 through p with the normal colinear to that of
// surface `of` (section 3.3); +1 / -1: the same or the opposite normal.
std::vector<std::pair<int, int>> tangent_surfaces(const csg::Geometry& g, int s1, int s2, int of,
                                                  const Vec3& p, double tol) {
  std::vector<std::pair<int, int>> out;
  const Vec3 n = g.surface(of).gradient(p).normalized();
  for (int c = 0; c < g.num_surfaces(); ++c) {
    if (c == s1 || c == s2) continue;
    const csg::Surface& sc = g.surface(c);
    const Vec3 gr = sc.gradient(p);
    const double gn = gr.norm();
    if (!(gn > 0) || std::abs(sc.value(p)) > tol * gn) continue;
    const Vec3 nc = gr / gn;
    if (nc.cross(n).norm() > 1e-6) continue;
    out.push_back({c, nc.dot(n) > 0 ? 1 : -1});
  }
  return out;
}

// The face found on the half of surface `slot` (0: s1, 1: s2) of the pair at
// p, extending along w: which of that surface and the ones tangent to it
// carries it. Each candidate's point at distance probe along w; the domain
// is compared just inside and outside each, a quarter of the smallest gap
// between the candidates away. Index into `cand` (0 = the pair's surface),
// or 0 when undecided.
size_t face_carrier(const csg::Geometry& g, const std::vector<std::pair<int, int>>& cand,
                    const Vec3& p, const Vec3& w, double probe) {
  std::vector<Vec3> q(cand.size());
  const Vec3 q0 = p + probe * w;
  for (size_t k = 0; k < cand.size(); ++k) q[k] = onto(g.surface(cand[k].first), q0);
  double gap = INFINITY;
  for (size_t a = 0; a < q.size(); ++a)
    for (size_t b = a + 1; b < q.size(); ++b) gap = std::min(gap, (q[a] - q[b]).norm());
  // Surfaces that agree to second order here cannot be told apart.
  if (!(gap > 1e-9 * probe)) return 0;
  const double d = 0.25 * std::min(gap, probe);
  size_t found = 0;
  int count = 0;
  for (size_t k = 0; k < cand.size(); ++k) {
    if ((q[k] - q0).norm() > 0.5 * probe) continue;  // its projection went elsewhere
    const Vec3 n = g.surface(cand[k].first).gradient(q[k]).normalized();
    if (domain_at(g, q[k] - d * n) != domain_at(g, q[k] + d * n)) found = k, ++count;
  }
  return count == 1 ? found : 0;
}

// The sheets (surface tlos) on s1 or s2 at p: each half of the surface
// (along the dual basis vector m of the other surface, sign other_sign)
// whose point at distance eps lies in the sheet's solid (on either side of
// the surface, by eps / 10: a sheet may lie on its solid's boundary) is a
// face of the sheet, the domain there on both sides. Where the domains on
// the two sides differ the sheet lies on a face between them: that half of
// the face is the sheet's (its -bc, -bcname, -col), so the sheet's free
// boundary splits the face (Netgen's tutorial circle_on_cube: a disc marked
// on a cube's top face is a face of its own, *measured*).
void add_sheet_faces(const csg::Geometry& g, const Vec3& p, double eps, const Vec3& m1, const Vec3& m2,
                     LocalFaces& lf) {
  for (size_t k = 0; k < g.sheets.size(); ++k) {
    const csg::SheetObject& o = g.sheets[k];
    for (int slot = 0; slot < 2; ++slot) {
      const int s = slot ? lf.s2 : lf.s1;
      if (o.surface != s) continue;
      const Vec3 m = slot ? m1 : m2;  // along s, across the other surface
      const Vec3 n = g.surface(s).gradient(p).normalized();
      for (int h = 0; h < 2; ++h) {
        const double sg = h ? 1 : -1;
        const Vec3 x = p + eps * sg * m.normalized();
        const Vec3 a = x - 0.1 * eps * n, b = x + 0.1 * eps * n;
        if (g.inside(o.region, a) != csg::Tri::Yes && g.inside(o.region, b) != csg::Tri::Yes) continue;
        const int da = domain_at(g, a), db = domain_at(g, b);
        if (da != db) {
          for (EdgeFace& f : lf.faces)
            if (f.surface == s && f.other_sign == (h ? 1 : -1) && f.sheet < 0) f.sheet = static_cast<int>(k);
          continue;
        }
        EdgeFace f;
        f.surface = s;
        f.other_sign = h ? 1 : -1;
        f.domain_in = f.domain_out = da;
        f.sheet = static_cast<int>(k);
        lf.faces.push_back(f);
      }
    }
  }
}

}  // namespace

int domain_at(const csg::Geometry& g, const Vec3& x) {
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (g.inside(g.tlos[t].node, x) == csg::Tri::Yes) return static_cast<int>(t) + 1;
  return 0;
}

bool LocalFaces::is_edge() const {
  if (face_surfaces().size() >= 2) return true;
  // A sheet ending here (its free boundary, inside a domain or not): its
  // face on one half of the surface and not on the other.
  for (const EdgeFace& f : faces) {
    if (f.sheet < 0) continue;
    bool other = false;
    for (const EdgeFace& o : faces)
      other = other || (o.sheet == f.sheet && o.surface == f.surface && o.other_sign != f.other_sign);
    if (!other) return true;
  }
  return false;
}

std::vector<int> LocalFaces::face_surfaces() const {
  std::vector<int> s;
  for (const EdgeFace& f : faces) s.push_back(f.surface);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

LocalFaces local_faces(const csg::Geometry& g, int s1, int s2, const Vec3& p, double eps,
                       double probe) {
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
  add_sheet_faces(g, p, eps, m1, m2, lf);
  if (!(probe > eps)) return lf;
  const double tol = 1e-5 * probe;
  for (int slot = 0; slot < 2; ++slot) {
    const int s = slot ? s2 : s1;
    std::vector<std::pair<int, int>> cand = tangent_surfaces(g, s1, s2, s, p, tol);
    if (cand.empty()) continue;
    cand.insert(cand.begin(), {s, 1});
    // The half of s on the side other_sign of the other surface extends
    // along other_sign (n_other - (n_s.n_other) n_s).
    const Vec3 ns = slot ? n2 : n1, no = slot ? n1 : n2;
    const Vec3 along = (no - ns.dot(no) * ns).normalized();
    for (EdgeFace& f : lf.faces) {
      if (f.surface != s) continue;
      const size_t k = face_carrier(g, cand, p, f.other_sign * along, probe);
      if (k == 0) continue;
      f.surface = cand[k].first;
      f.tangent_to = slot;
      f.flipped = cand[k].second < 0;
      if (f.flipped) std::swap(f.domain_in, f.domain_out);
      lf.tangent = true;
    }
  }
  return lf;
}

}  // namespace mg::edges
