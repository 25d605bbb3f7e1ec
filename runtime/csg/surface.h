// Boundary surfaces of the primitives (section 2.1) and what the bisection
// and Newton algorithms of sections 2.3 and 3 need from them.
//
// Sign convention: every surface has an implicit function f with f < 0 inside
// the primitive, f > 0 outside, f = 0 on the surface. f is scaled so that
// |grad f| is about 1 near the surface (for a sphere and a cylinder exactly
// 1 on it), which makes the Kantorovich constants (Theorem 1) comparable
// between surfaces and the tolerance of point tests a length.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "csg/box.h"
#include "csg/tri.h"

namespace mg::csg {

class Surface {
 public:
  virtual ~Surface() = default;

  virtual double value(const Vec3& x) const = 0;
  virtual Vec3 gradient(const Vec3& x) const = 0;
  virtual Mat3 hessian(const Vec3& x) const = 0;
  // Upper bound of the spectral norm of the Hessian over the box: the
  // Lipschitz constant of grad f there (gamma of Theorem 1, curvature).
  virtual double hessian_bound(const Box& b) const = 0;
  // Upper bound of the norm of the third derivative over the box (zero for
  // quadrics); needed for gamma of the extremal-point system (3).
  virtual double third_bound(const Box&) const { return 0; }

  // A lower bound of the distance from x to the surface, with the sign of
  // f(x): |d| <= dist(x, surface). Usually g(x)/L for a Lipschitz function g
  // with the zero set of f, so it is within a constant factor of the true
  // distance; this keeps 'maybe' to boxes within the order of their
  // diameter from the surface (section 2.3).
  virtual double distance_bound(const Vec3& x) const = 0;

  // Is the box inside the primitive? Sound: Yes only if f < 0 on the whole
  // box, No only if f > 0 on the whole box.
  virtual Tri box_test(const Box& b) const;

  // Box containing the inside {f <= 0}; components may be +-infinity.
  virtual Box bounding_box() const;

  // 10 coefficients of f as a quadric (xx yy zz xy xz yz x y z 1), scaled to
  // max |c| = 1 with f's sign, for finding identical surfaces. Surfaces that
  // are not quadrics (is_quadric() false) are compared by same_nonquadric().
  virtual std::array<double, 10> quadric() const { return {}; }
  virtual bool is_quadric() const { return true; }
  // For non-quadrics: +1 if other is the same surface with the same inside.
  virtual int same_nonquadric(const Surface&) const { return 0; }

  virtual std::string describe() const = 0;

  // The minor radius of a torus (a tube around a circle), 0 for any other
  // surface: the size rules may treat a tube apart (edges::SizeRules).
  virtual double tube_radius() const { return 0; }

  // A singular point of the surface (section 3: a point of f = 0 where grad
  // f vanishes, so no tangent plane and no Newton step there) whose tangent
  // cone is circular: a circular cone's apex, whose tangent cone is the cone
  // itself, the two nappes around +-axis at half angle `half_angle`.
  struct Apex {
    Vec3 p = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();  // unit
    double half_angle = 0;      // radians, in (0, pi/2)
  };
  // All of them, each once: none for a smooth surface, one for a cone, two
  // for a revolution's spline with a tip on the axis at both ends (a lens).
  // The size field, the special points and the faces' fans take each apex
  // on its own (apex_at finds the one at a point).
  virtual std::vector<Apex> apexes() const { return {}; }

  // A torus's centre c, unit axis n, major radius R and minor radius r
  // (identify closesurfaces maps a torus onto one of the same core circle).
  // False: not a torus.
  struct TorusShape {
    Vec3 c = Vec3::Zero(), n = Vec3::UnitZ();
    double R = 0, r = 0;
  };
  virtual bool torus(TorusShape*) const { return false; }
};

// The apex of s within tol of p (a special point's location): true and *out
// set if there is one.
bool apex_at(const Surface& s, const Vec3& p, double tol, Surface::Apex* out);

// The point at distance r from the apex along the generator of nappe
// `side` (+1 along the axis, -1 against it) at angle phi around the axis.
Vec3 apex_generator_point(const Surface::Apex& a, int side, double r, double phi);

// Returns +1 if a and b are the same surface with the same inside, -1 if
// the same surface with insides swapped, 0 otherwise (relative tolerance tol).
int same_surface(const Surface& a, const Surface& b, double tol = 1e-10);

// For same_nonquadric of surfaces given by n coefficients of one form (a
// conic composed with coordinates of one path or axis): +1 if b equals a,
// -1 if it equals -a, within 1e-10 of a's largest, 0 otherwise.
int same_coefficients(const double* a, const double* b, int n);

// Factories; they assume already-validated arguments (see builder.cpp).
// Plane through p with outward normal n (n != 0).
std::unique_ptr<Surface> make_plane(const Vec3& p, const Vec3& n);
std::unique_ptr<Surface> make_sphere(const Vec3& c, double r);
// Infinite circular cylinder with axis through a and b.
std::unique_ptr<Surface> make_cylinder(const Vec3& a, const Vec3& b, double r);
// Quadric cone through the circles (a, ra) and (b, rb) perpendicular to the
// axis ab (both nappes, as a quadric).
std::unique_ptr<Surface> make_cone(const Vec3& a, double ra, const Vec3& b, double rb);
// Elliptic cone through the ellipse {a + s1 vl + s2 vs : s1^2 + s2^2 = 1}
// and, at height h > 0 along n = unit(vl x vs), the same ellipse scaled by
// r >= 0 (both nappes, as a quadric); vl, vs linearly independent.
std::unique_ptr<Surface> make_elliptic_cone(const Vec3& a, const Vec3& vl, const Vec3& vs, double h,
                                            double r);
// {c + s1 v1 + s2 v2 + s3 v3 : s1^2 + s2^2 + s3^2 <= 1}, v linearly independent.
std::unique_ptr<Surface> make_ellipsoid(const Vec3& c, const Vec3& v1, const Vec3& v2,
                                        const Vec3& v3);
// {a + s1 v1 + s2 v2 + t (v1 x v2) : s1^2 + s2^2 <= 1}.
std::unique_ptr<Surface> make_elliptic_cylinder(const Vec3& a, const Vec3& v1, const Vec3& v2);
// Torus with centre c, axis n, major radius R > minor radius r > 0.
std::unique_ptr<Surface> make_torus(const Vec3& c, const Vec3& n, double R, double r);

}  // namespace mg::csg
