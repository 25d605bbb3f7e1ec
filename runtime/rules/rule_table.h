// The compiled form of a rule set (paper, section 5.2), as rulec emits it.
//
// rulec writes these tables as constexpr data; the runtime's interpreter
// (interpreter.h) and the generated per-rule matchers both read the same
// numbers, so the generated code can be held against the interpreter.
//
// Conventions (the same in the rule language, see README "Rule authors"):
// - Reference position: in 2D the base line runs from (0,0) to (1,0) and the
//   unmeshed domain lies to its left (y > 0); in 3D the base triangle is
//   (0,0,0), (1,0,0), (1/2, sqrt(3)/2, 0) and the domain lies on the side its
//   normal (b-a)x(c-a) points to (z > 0). Lengths are in units of the local h.
// - Points 0..npoints-1 are the mapped points; the first `dim` of them are the
//   base element's. New points are numbered npoints..npoints+nnew-1 in the
//   topology arrays (front, newfront, elems).
// - A front element's orientation: 2D lines have the domain on their left;
//   3D triangles have it on their normal's side.
// - Deviations: dev[p*dim + i] = x_env(p)_i - ref(p)_i. Point p fits its
//   tolerance ellipse in quality class c >= 1 iff
//       sum_ij tol[p][i][j] * dev_i * dev_j  <=  (1 + widen*(c-1))^2 .
// - New points and free-zone corners: ref + D * dev, with D a dense
//   (rows*dim) x (npoints*dim) row-major matrix.
#pragma once

#include <cstdint>

namespace mg::rules {

inline constexpr int kMaxDim = 3;
inline constexpr int kMaxPoints = 16;   // mapped points of one rule
inline constexpr int kMaxNewPoints = 8;
inline constexpr int kMaxZoneCorners = 32;

// One step of a rule's match plan. rulec orders the steps so that every
// point is bound by walking the front from the base element (sections 5.1,
// 5.2: the rule's lines "must be connected in a given way").
enum class StepKind : std::uint8_t {
  // Rule front element `face` has its point at position `anchor` bound:
  // try every environment face through that point, aligned at `anchor`,
  // binding the face's other points.
  Face,
  // Rule front element `face` has all points bound: require it to exist.
  Check,
  // Rule point `point` is on no front element: try every unused environment
  // point.
  Point,
};

struct PlanStep {
  StepKind kind;
  std::uint8_t face;    // Face, Check
  std::uint8_t anchor;  // Face: position of the bound point in the face
  std::uint8_t point;   // Point
};

struct Rule {
  const char* name;
  int dim;
  double penalty;       // lower is preferred
  double widen;         // tolerance growth per quality class
  int min_class;        // rule is tried only from this class on
  double min_quality;   // proven by rulec for the ideal elements

  int npoints;
  const double* ref;            // npoints*dim
  const std::uint8_t* has_tol;  // npoints; base points may have none
  const double* tol;            // npoints*dim*dim, symmetric

  int nfront;
  const std::uint8_t* front;          // nfront*dim point indices
  const std::uint8_t* front_deleted;  // nfront: 1 deleted, 0 kept (catalyst)

  int nnew;
  const double* new_ref;   // nnew*dim
  const double* new_disp;  // (nnew*dim) x (npoints*dim)

  int nnewfront;
  const std::uint8_t* newfront;  // nnewfront*dim
  int nelems;
  const std::uint8_t* elems;     // nelems*(dim+1), positively oriented

  int nzones;
  const std::uint16_t* zone_first;  // nzones+1 offsets into the corners
  const double* zone_ref;           // ncorners*dim
  const double* zone_disp;          // (ncorners*dim) x (npoints*dim)

  int nsteps;
  const PlanStep* plan;

  int ncorners() const { return zone_first[nzones]; }
};

// A successful match of one rule: which environment point each rule point
// was bound to, and the deviations from the reference position.
struct Match {
  int rule = -1;
  int npoints = 0;
  int env_point[kMaxPoints];
  double dev[kMaxPoints * kMaxDim];
};

// Receives matches in plan order; returning true stops the enumeration.
struct MatchSink {
  virtual ~MatchSink() = default;
  virtual bool on_match(const Match& m) = 0;
};

class Environment;
using MatchFn = bool (*)(const Environment& env, int quality_class, MatchSink& sink);
// Places the new points (nnew*dim) and free-zone corners (ncorners*dim).
using PlaceFn = void (*)(const double* dev, double* new_points, double* zone);

struct RuleSet {
  const char* name;
  const char* source;
  int dim;
  int nrules;
  const Rule* rules;
  const MatchFn* matchers;  // generated, one per rule
  const PlaceFn* placers;   // generated, one per rule
};

}  // namespace mg::rules
