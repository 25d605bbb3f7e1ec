#include "random_csg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <sstream>
#include <vector>

#include "csg/parse.h"
#include "csg_volume.h"

namespace mg::random_csg {

namespace {

using V3 = std::array<double, 3>;

V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 mul(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(const V3& a) { return mul(a, 1 / std::sqrt(dot(a, a))); }

// Uniform [0, 1) from the top 53 bits: unlike std::uniform_real_distribution
// the mapping is ours, so a seed gives the same model with any library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double u() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double u(double a, double b) { return a + (b - a) * u(); }
  int i(int n) { return std::min(n - 1, static_cast<int>(u() * n)); }
  // 40 % of the time an axis direction (faces then parallel to box faces:
  // the configurations people draw), else uniform on the sphere.
  V3 direction() {
    if (u() < 0.4) {
      V3 d{0, 0, 0};
      d[static_cast<size_t>(i(3))] = u() < 0.5 ? -1 : 1;
      return d;
    }
    for (;;) {
      V3 d{u(-1, 1), u(-1, 1), u(-1, 1)};
      double n = dot(d, d);
      if (n > 1e-4 && n <= 1) return mul(d, 1 / std::sqrt(n));
    }
  }
  V3 point(double r) { return {u(-r, r), u(-r, r), u(-r, r)}; }

 private:
  std::mt19937_64 g_;
};

// Fixed six decimals: the text, and so the model, does not depend on the
// printing library's shortest-representation choices.
std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return b;
}
std::string vec(const V3& v) { return num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]); }

// Round to the printed precision, so geometry computed here (gaps, contact
// points) is the geometry the file describes.
double rnd(double v) { return std::round(v * 1e6) / 1e6; }
V3 rnd(const V3& v) { return {rnd(v[0]), rnd(v[1]), rnd(v[2])}; }

std::string box(const V3& lo, const V3& hi) {
  return "orthobrick (" + vec(lo) + "; " + vec(hi) + ")";
}
std::string box_c(const V3& c, const V3& a) { return box(add(c, mul(a, -1)), add(c, a)); }
std::string sphere(const V3& c, double r) { return "sphere (" + vec(c) + "; " + num(r) + ")"; }
std::string plane(const V3& p, const V3& n) { return "plane (" + vec(p) + "; " + vec(n) + ")"; }
// Finite cylinder: the infinite one between the planes through its end centres.
std::string cylinder(const V3& c, const V3& u, double r, double hl) {
  V3 a = add(c, mul(u, -hl)), b = add(c, mul(u, hl));
  return "(cylinder (" + vec(a) + "; " + vec(b) + "; " + num(r) + ") and " + plane(b, u) + " and " +
         plane(a, mul(u, -1)) + ")";
}
// Truncated cone between its end planes (both radii > 0: the apex is outside).
std::string cone(const V3& c, const V3& u, double r1, double r2, double hl) {
  V3 a = add(c, mul(u, -hl)), b = add(c, mul(u, hl));
  return "(cone (" + vec(a) + "; " + num(r1) + "; " + vec(b) + "; " + num(r2) + ") and " +
         plane(b, u) + " and " + plane(a, mul(u, -1)) + ")";
}
std::string torus(const V3& c, const V3& n, double R, double r) {
  return "torus (" + vec(c) + "; " + vec(n) + "; " + num(R) + "; " + num(r) + ")";
}
std::string ellipsoid(const V3& c, const V3& a, const V3& b, const V3& d) {
  return "ellipsoid (" + vec(c) + "; " + vec(a) + "; " + vec(b) + "; " + vec(d) + ")";
}

// Orthonormal frame with first axis u (printed to six decimals: the file's
// vectors are orthogonal to about 1e-6, which the reader accepts).
std::array<V3, 3> frame(const V3& u) {
  V3 t = std::abs(u[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  V3 v = unit(cross(u, t));
  return {u, v, cross(u, v)};
}

// One random primitive of characteristic radius s at c.
std::string primitive(Rng& r, const V3& c, double s) {
  switch (r.i(6)) {
    case 0:
      return box_c(c, {s * r.u(0.5, 1), s * r.u(0.5, 1), s * r.u(0.5, 1)});
    case 1:
      return sphere(c, s * r.u(0.6, 1));
    case 2:
      return cylinder(c, r.direction(), s * r.u(0.3, 0.7), s * r.u(0.5, 1));
    case 3: {
      double r1 = s * r.u(0.35, 0.75);
      return cone(c, r.direction(), r1, r1 * r.u(0.2, 0.8), s * r.u(0.5, 1));
    }
    case 4: {
      double R = s * r.u(0.55, 0.8);
      return torus(c, r.direction(), R, R * r.u(0.2, 0.45));
    }
    default: {
      auto f = frame(r.direction());
      return ellipsoid(c, mul(f[0], s * r.u(0.4, 1)), mul(f[1], s * r.u(0.4, 1)),
                       mul(f[2], s * r.u(0.4, 1)));
    }
  }
}

struct Draft {
  std::string kind;
  std::ostringstream text;
};

void generic(Rng& r, Draft& d) {
  const int n = 2 + r.i(5);
  V3 c{0, 0, 0};
  double s = r.u(2.5, 4);
  std::string expr = "p0";
  d.kind = "ops";
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      c = rnd(add(c, mul(r.point(1), 0.6 * s)));
      s = r.u(2, 4);
      double t = r.u();
      const char* op = t < 0.5 ? " or " : t < 0.8 ? " and not " : " and ";
      expr = "(" + expr + op + "p" + std::to_string(i) + ")";
      d.kind += t < 0.5 ? "_or" : t < 0.8 ? "_not" : "_and";
    }
    d.text << "solid p" << i << " = " << primitive(r, c, s) << ";\n";
  }
  d.text << "solid m = " << expr << ";\ntlo m;\n";
}

void thin(Rng& r, Draft& d, double L) {
  const double eps = rnd(L * std::pow(10.0, r.u(-3, -2)));  // the gap or the wall
  const V3 dir = r.direction();
  std::ostringstream& t = d.text;
  switch (r.i(8)) {
    case 0: {  // two spheres eps apart (a near-tangent exterior gap)
      double r1 = rnd(r.u(2, 3.5)), r2 = rnd(r.u(1.5, 3));
      V3 c2 = rnd(mul(dir, r1 + r2 + eps));
      d.kind = "sphere_gap";
      t << "solid m = " << sphere({0, 0, 0}, r1) << " or " << sphere(c2, r2) << ";\n";
      break;
    }
    case 1: {  // a spherical cavity eps below a box face (a local thin wall)
      double a = 4, rr = rnd(r.u(1, 3));
      V3 c = rnd(r.point(1));
      int k = r.i(3);
      c[static_cast<size_t>(k)] = rnd(a - eps - rr);
      d.kind = "cavity_near_face";
      t << "solid m = " << box({-a, -a, -a}, {a, a, a}) << " and not " << sphere(c, rr) << ";\n";
      break;
    }
    case 2: {  // a box with one face thinned to a wall eps thick over a patch
      double a = 4;
      V3 lo = rnd(mul(r.point(1), 1)), hi = lo;
      lo = add(lo, {-2.5, -2.5, -2.5});
      hi = add(hi, {2.5, 2.5, 2.5});
      int k = r.i(3);
      hi[static_cast<size_t>(k)] = a - eps;
      lo[static_cast<size_t>(k)] = rnd(r.u(-2, 0));
      d.kind = "box_wall";
      t << "solid m = " << box({-a, -a, -a}, {a, a, a}) << " and not " << box(lo, hi) << ";\n";
      break;
    }
    case 3: {  // a cylinder parallel to a box face, eps from it (a near-contact line)
      double a = 3, rr = rnd(r.u(1, 2));
      int k = r.i(3), j = (k + 1) % 3;
      V3 u{0, 0, 0}, c{0, 0, 0};
      u[static_cast<size_t>(j)] = 1;
      c[static_cast<size_t>(k)] = a + eps + rr;
      d.kind = "cylinder_gap";
      t << "solid m = " << box({-a, -a, -a}, {a, a, a}) << " or " << cylinder(c, u, rr, 2.5)
        << ";\n";
      break;
    }
    case 4: {  // a fin eps thick standing on a block
      double a = 3, w = rnd(r.u(1.5, 2.5));
      int k = r.i(3), j = (k + 1) % 3;
      V3 lo{-w, -w, -w}, hi{w, w, w};
      lo[static_cast<size_t>(k)] = a - 0.5;
      hi[static_cast<size_t>(k)] = rnd(a + r.u(1, 2.5));
      lo[static_cast<size_t>(j)] = -eps / 2;
      hi[static_cast<size_t>(j)] = rnd(eps / 2);
      d.kind = "fin";
      t << "solid m = " << box({-a, -a, -a}, {a, a, a}) << " or " << box(lo, hi) << ";\n";
      break;
    }
    case 5: {  // half a spherical shell eps thick (a thin wall everywhere)
      double ro = rnd(r.u(3, 4.5));
      d.kind = "half_shell";
      t << "solid m = " << sphere({0, 0, 0}, ro) << " and not " << sphere({0, 0, 0}, rnd(ro - eps))
        << " and " << plane({0, 0, 0}, dir) << ";\n";
      break;
    }
    case 6: {  // two boxes eps apart face to face
      double a = 2.5;
      int k = r.i(3);
      V3 lo2 = rnd(r.point(1.5)), hi2 = add(lo2, {4, 4, 4});
      lo2[static_cast<size_t>(k)] = a + eps;
      hi2[static_cast<size_t>(k)] = rnd(a + eps + r.u(1.5, 3));
      d.kind = "box_gap";
      t << "solid m = " << box({-a, -a, -a}, {a, a, a}) << " or " << box(lo2, hi2) << ";\n";
      break;
    }
    default: {  // a ball inside a ball, eps from touching it (a thin spot inside)
      double ro = rnd(r.u(3.5, 4.5)), ri = rnd(r.u(1.5, 2.5));
      V3 c = rnd(mul(dir, ro - ri - eps));
      d.kind = "inner_ball_near";
      t << "solid m = " << sphere({0, 0, 0}, ro) << " and not " << sphere(c, ri) << ";\n";
      break;
    }
  }
  t << "tlo m;\n";
  d.kind += "_" + num(eps / L).substr(0, 6);
}

// A point on the base's surface and its outward normal.
void on_base(Rng& r, int base, double a, V3* p, V3* n) {
  if (base == 1) {  // sphere of radius a
    *n = r.direction();
    *p = mul(*n, a);
    return;
  }
  if (base == 2 && r.u() < 0.7) {  // side of the cylinder of radius a along z
    double phi = r.u(0, 2 * M_PI);
    *n = {std::cos(phi), std::sin(phi), 0};
    *p = {a * (*n)[0], a * (*n)[1], r.u(-0.7 * a, 0.7 * a)};
    return;
  }
  int k = base == 2 ? 2 : r.i(3);
  double sg = r.u() < 0.5 ? -1 : 1;
  V3 q{r.u(-0.7 * a, 0.7 * a), r.u(-0.7 * a, 0.7 * a), r.u(-0.7 * a, 0.7 * a)};
  if (base == 2) {  // keep a point of a cap inside its disc
    double rho = std::hypot(q[0], q[1]);
    if (rho > 0.7 * a) q = {q[0] * 0.7 * a / rho, q[1] * 0.7 * a / rho, 0};
  }
  q[static_cast<size_t>(k)] = sg * a;
  *n = {0, 0, 0};
  (*n)[static_cast<size_t>(k)] = sg;
  *p = q;
}

void small(Rng& r, Draft& d, double L) {
  const double s = L / 20;  // the feature's size (its diameter)
  const double a = 4;
  const int base = r.i(3);
  std::ostringstream& t = d.text;
  t << "solid b = "
    << (base == 0   ? box({-a, -a, -a}, {a, a, a})
        : base == 1 ? sphere({0, 0, 0}, a)
                    : cylinder({0, 0, 0}, {0, 0, 1}, a, a))
    << ";\n";
  const int n = 1 + r.i(5);
  std::string expr = "b";
  d.kind = base == 0 ? "box" : base == 1 ? "sphere" : "cylinder";
  for (int i = 0; i < n; ++i) {
    V3 p, nrm;
    on_base(r, base, a, &p, &nrm);
    const int role = r.i(4);  // bump, dimple, cavity, island
    if (role == 2) p = add(p, mul(nrm, -r.u(1.5, 3) * s));
    if (role == 3) p = add(p, mul(nrm, r.u(1.5, 3) * s));
    if (role <= 1) p = add(p, mul(nrm, r.u(-0.25, 0.25) * s));
    p = rnd(p);
    std::string f;
    switch (r.i(3)) {
      case 0: f = sphere(p, s / 2); break;
      case 1: f = box_c(p, {s / 2, s / 2, s / 2}); break;
      default: f = cylinder(p, r.direction(), 0.3 * s, s / 2); break;
    }
    t << "solid f" << i << " = " << f << ";\n";
    const bool add_it = role == 0 || role == 3;
    expr = "(" + expr + (add_it ? " or f" : " and not f") + std::to_string(i) + ")";
    d.kind += role == 0 ? "_bump" : role == 1 ? "_dimple" : role == 2 ? "_cavity" : "_island";
  }
  t << "solid m = " << expr << ";\ntlo m;\n";
}

void two_domains(Rng& r, Draft& d) {
  const int container = r.i(3);
  const double a = 4;
  std::ostringstream& t = d.text;
  t << "solid c = "
    << (container == 0   ? box({-a, -a, -a}, {a, a, a})
        : container == 1 ? sphere({0, 0, 0}, 4.5)
                         : cylinder({0, 0, 0}, r.direction(), a, a))
    << ";\n";
  d.kind = container == 0 ? "in_box" : container == 1 ? "in_sphere" : "in_cylinder";
  const int n = 1 + r.i(3);
  std::string expr = "i0";
  for (int i = 0; i < n; ++i) {
    // Centres within 3 of the middle: most inclusions lie inside, some cross
    // the container's boundary (the interface then ends on its surface).
    t << "solid i" << i << " = " << primitive(r, rnd(r.point(2.5)), r.u(1.2, 2.5)) << ";\n";
    if (i > 0) {
      const bool u = r.u() < 0.7;
      expr = "(" + expr + (u ? " or i" : " and not i") + std::to_string(i) + ")";
      d.kind += u ? "_or" : "_not";
    }
  }
  t << "solid inc = c and " << expr << ";\nsolid rest = c and not " << expr
    << ";\ntlo inc;\ntlo rest;\n";
}

}  // namespace

const char* category_name(Category c) {
  switch (c) {
    case Category::Generic: return "generic";
    case Category::Thin: return "thin";
    case Category::Small: return "small";
    case Category::TwoDomains: return "two_domains";
  }
  return "?";
}

Category category_of(unsigned seed) { return static_cast<Category>(seed % 4); }

double h_for_volume(double volume, double target) {
  return std::cbrt(8.5 * 3 * volume / target);
}

Model generate(unsigned seed) {
  Model m;
  m.seed = seed;
  m.category = category_of(seed);
  Rng r(0x9E3779B97F4A7C15ull * (seed + 1));
  for (int attempt = 0;; ++attempt) {
    Draft d;
    d.text << "algebraic3d\n# random_csg seed " << seed << ", category " << category_name(m.category)
           << "\n";
    switch (m.category) {
      case Category::Generic: generic(r, d); break;
      case Category::Thin: thin(r, d, m.size); break;
      case Category::Small: small(r, d, m.size); break;
      case Category::TwoDomains: two_domains(r, d); break;
    }
    // Reject nearly empty solids (an intersection of primitives that barely
    // meet, a difference that removes almost all) by a coarse volume.
    const csg::Geometry g = csg::parse_string(d.text.str(), "random_csg");
    double total = 0;
    bool ok = true;
    for (const csg::TopLevelObject& tlo : g.tlos) {
      const VolumeEstimate v = csg_volume(g, tlo.node, tlo.bbox, 5, 1, 2);
      const csg::Vec3 e = tlo.bbox.hi - tlo.bbox.lo;
      // A thin wall's volume is a small part of its box by design: it only
      // has to be there.
      const double least = m.category == Category::Thin ? 0 : 0.02 * e[0] * e[1] * e[2];
      if (!(v.value > least) || (m.category != Category::Thin && v.value < 1)) ok = false;
      total += v.value;
    }
    if (!ok && attempt < 100) continue;
    m.kind = d.kind;
    m.text = d.text.str();
    m.h = rnd(h_for_volume(total, 3000));
    m.text += "# h " + num(m.h) + " (" + m.kind + ")\n";
    return m;
  }
}

}  // namespace mg::random_csg
