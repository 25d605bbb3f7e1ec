// Resolved rules: what the builder makes of the syntax tree, one record per
// rule variant, all numbers evaluated and all point references turned into
// indices. The checker proves properties of these records and the emitters
// write them out; nothing downstream looks at the syntax tree again.
#pragma once

#include <string>
#include <vector>

#include "rules/rule_table.h"
#include "rulec/source_loc.h"

namespace rulec {

// Index space of a rule's points: 0..npoints-1 mapped, then new points.
struct MappedPoint {
  SrcLoc loc;
  std::string name;
  double ref[3] = {0, 0, 0};
  bool has_tol = false;
  double tol[9] = {0};   // dim x dim, row-major
};

// ref + disp * dev, disp being dim x (npoints*dim), row-major.
struct LinearPos {
  SrcLoc loc;
  double ref[3] = {0, 0, 0};
  std::vector<double> disp;
};

struct NewPoint {
  SrcLoc loc;
  std::string name;
  LinearPos pos;
};

struct FrontElem {
  SrcLoc loc;
  int pts[3] = {0, 0, 0};
  bool deleted = true;
};

struct Element {
  SrcLoc loc;
  int pts[4] = {0, 0, 0, 0};
};

struct Zone {
  SrcLoc loc;
  std::vector<LinearPos> corners;
};

struct RuleRecord {
  SrcLoc loc;
  std::string name;         // with ".variant" appended for variants
  std::string description;
  int dim = 2;
  double penalty = 0;
  double widen = 0;
  int min_class = 1;
  double min_quality = 0;
  std::vector<MappedPoint> points;
  std::vector<FrontElem> front;
  std::vector<NewPoint> newpoints;
  std::vector<FrontElem> newfront;
  std::vector<Element> elements;
  std::vector<Zone> zones;
  std::vector<mg::rules::PlanStep> plan;   // filled by match_plan.h

  int npoints() const { return static_cast<int>(points.size()); }
  int nall() const { return npoints() + static_cast<int>(newpoints.size()); }
  // Reference coordinates of any point (mapped or new).
  const double* ref_of(int p) const {
    return p < npoints() ? points[p].ref : newpoints[p - npoints()].pos.ref;
  }
};

struct RuleFileRecord {
  std::string path;
  int dim = 0;
  std::vector<RuleRecord> rules;
};

}  // namespace rulec
