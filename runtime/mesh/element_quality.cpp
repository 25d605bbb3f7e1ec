#include "mesh/element_quality.h"

#include <algorithm>
#include <cmath>

namespace mg {
namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
constexpr double kDeg = 180.0 / 3.14159265358979323846;

double angle_between(const Vec3& u, const Vec3& v) {
  double nu = norm(u), nv = norm(v);
  if (nu == 0 || nv == 0) return 0;
  double c = std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0);
  return std::acos(c) * kDeg;
}

}  // namespace

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(sub(b, a), sub(c, a)), sub(d, a)) / 6.0;
}

std::array<double, 6> tet_dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c,
                                          const Vec3& d) {
  const Vec3* p[4] = {&a, &b, &c, &d};
  // n[k]: normal of the face opposite vertex k, pointing away from vertex k.
  Vec3 n[4];
  for (int k = 0; k < 4; ++k) {
    const Vec3& q0 = *p[(k + 1) % 4];
    const Vec3& q1 = *p[(k + 2) % 4];
    const Vec3& q2 = *p[(k + 3) % 4];
    n[k] = cross(sub(q1, q0), sub(q2, q0));
    if (dot(n[k], sub(*p[k], q0)) > 0) n[k] = {-n[k][0], -n[k][1], -n[k][2]};
  }
  // The edge ij is shared by the faces opposite the other two vertices k, l;
  // the interior angle there is pi minus the angle of the outward normals.
  static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::array<double, 6> out{};
  for (int e = 0; e < 6; ++e) {
    int k = -1, l = -1;
    for (int v = 0; v < 4; ++v)
      if (v != edge[e][0] && v != edge[e][1]) (k < 0 ? k : l) = v;
    out[size_t(e)] = 180.0 - angle_between(n[k], n[l]);
  }
  return out;
}

double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Vec3 u = sub(b, a), v = sub(c, a), w = sub(d, a);
  double vol6 = dot(cross(u, v), w);
  if (vol6 == 0) return 0;
  double area = 0.5 * (norm(cross(u, v)) + norm(cross(v, w)) + norm(cross(w, u)) +
                       norm(cross(sub(c, b), sub(d, b))));
  double vol = std::abs(vol6) / 6.0;
  double r_in = 3.0 * vol / area;
  // Circumcentre offset from a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 det).
  Vec3 vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  double uu = dot(u, u), vv = dot(v, v), ww = dot(w, w);
  Vec3 num{uu * vw[0] + vv * wu[0] + ww * uv[0], uu * vw[1] + vv * wu[1] + ww * uv[1],
           uu * vw[2] + vv * wu[2] + ww * uv[2]};
  double R = norm(num) / (2.0 * std::abs(vol6));
  double rr = 3.0 * r_in / R;
  return vol6 > 0 ? rr : -rr;
}

double triangle_area_2d(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * norm(cross(sub(b, a), sub(c, a)));
}

std::array<double, 3> triangle_angles(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {angle_between(sub(b, a), sub(c, a)), angle_between(sub(c, b), sub(a, b)),
          angle_between(sub(a, c), sub(b, c))};
}

double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  double l2 = dot(sub(b, a), sub(b, a)) + dot(sub(c, b), sub(c, b)) + dot(sub(a, c), sub(a, c));
  if (l2 == 0) return 0;
  return 4.0 * std::sqrt(3.0) * triangle_area(a, b, c) / l2;
}

double tet_quality(const Mesh& m, Index i) {
  const Tet& t = m.tet(i);
  return tet_radius_ratio(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
}

double triangle_quality(const Mesh& m, Index i) {
  const Triangle& t = m.triangle(i);
  double q = triangle_quality(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]));
  // In a 2D mesh a clockwise element is invalid: show it as negative quality.
  if (m.dim() == 2 && triangle_area_2d(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2])) < 0)
    return -q;
  return q;
}

namespace {

Vec3 psub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 pcross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double pdot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

double prism_min_dihedral(const Mesh& m, Index i) {
  const Prism& p = m.prism(i);
  Vec3 x[6];
  Vec3 c{0, 0, 0};
  for (int k = 0; k < 6; ++k) {
    x[k] = m.point(p.v[size_t(k)]);
    for (int j = 0; j < 3; ++j) c[j] += x[k][j] / 6;
  }
  // The five faces (corners), their outward normals (a quad's from its
  // diagonals), and the faces meeting at each of the 9 edges.
  static const int kFaces[5][4] = {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static const int kEdgeFaces[9][2] = {{0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}, {2, 4}, {2, 3}, {3, 4}};
  Vec3 n[5];
  for (int f = 0; f < 5; ++f) {
    const int* v = kFaces[f];
    n[f] = v[3] < 0 ? pcross(psub(x[v[1]], x[v[0]]), psub(x[v[2]], x[v[0]]))
                    : pcross(psub(x[v[2]], x[v[0]]), psub(x[v[3]], x[v[1]]));
    Vec3 fc = x[v[0]];
    if (pdot(n[f], psub(fc, c)) < 0) n[f] = {-n[f][0], -n[f][1], -n[f][2]};
    const double l = std::sqrt(pdot(n[f], n[f]));
    if (l > 0) n[f] = {n[f][0] / l, n[f][1] / l, n[f][2] / l};
  }
  double best = 180;
  for (const auto& e : kEdgeFaces) {
    const double cosang = std::clamp(pdot(n[e[0]], n[e[1]]), -1.0, 1.0);
    best = std::min(best, 180 - std::acos(cosang) * 180 / M_PI);
  }
  return best;
}

double prism_aspect(const Mesh& m, Index i) {
  const Prism& p = m.prism(i);
  static const int kEdges[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}};
  double lo = INFINITY, hi = 0;
  for (const auto& e : kEdges) {
    const Vec3 d = psub(m.point(p.v[size_t(e[0])]), m.point(p.v[size_t(e[1])]));
    const double l = std::sqrt(pdot(d, d));
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  return lo > 0 ? hi / lo : INFINITY;
}

double prism_quality(const Mesh& m, Index i) { return prism_min_dihedral(m, i) / 90; }

}  // namespace mg
