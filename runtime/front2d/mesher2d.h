// The plane advancing-front mesher (paper, section 5.1, figure 7) on a rule
// set (default: the generated triangle rules, rules/triangles.rules).
//
// Input is plain arrays: points, directed boundary segments with the domain
// on their left (outer loops counterclockwise, holes clockwise), a domain
// number and a mesh-size function h(x, y). Output: the input points followed
// by the new ones, and counterclockwise triangles, or a failure that names
// the stuck front segment.
//
//   mg::front2d::Input in;   in.xy = {...}; in.segments = {...};
//   auto res = mg::front2d::mesh_domain(in, [](double, double) { return 0.1; });
//   if (res.ok) { mg::Mesh m = mg::front2d::to_mesh(in, res); }
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "front2d/local_frame.h"
#include "mesh/mesh.h"
#include "rules/rule_table.h"

namespace mg::front2d {

using SizeFunction = std::function<double(double x, double y)>;

struct Input {
  std::vector<double> xy;     // 2 per point
  std::vector<int> segments;  // 2 per segment: a -> b, domain on the left
  std::vector<int> bc;        // optional: boundary condition per segment
  int domain = 1;
};

struct Options {
  int max_class = 12;            // highest quality class tried (section 5.1)
  bool interpret = false;        // rule interpreter instead of generated matchers
  long long max_steps = 0;       // 0: 40 x (expected triangles + segments) + 10000
  double quality_weight = 3.0;   // see rule_step.h: penalty + w * sum(1/q - 1)
  double reach = 3.0;            // environment radius around the base, in h
  long long max_repairs = -1;    // local repairs in all; -1: 20 + expected triangles / 20
  // Shape floor: in class c a rule may make no triangle with shape
  // 4 sqrt(3) A / sum l^2 below shape_floor - shape_floor_step * (c - 1).
  double shape_floor = 0.7;
  double shape_floor_step = 0.02;
  const rules::RuleSet* rules = nullptr;  // nullptr: the generated triangle rules
  // The map to reference position; nullptr: the curvilinear system of
  // section 6 (CurvilinearMap in local_frame.h: log-polar where |grad h| >=
  // curvilinear_threshold, else the similarity of a locally constant h), or
  // only the similarity when curvilinear is false.
  BaseMap* map = nullptr;
  bool curvilinear = true;
  double curvilinear_threshold = 0.3;
  // Progress report: called from the main loop about every 1000 steps and
  // once at the end with the triangles made so far and the front's size
  // (nullptr: off). For a progress display; must not touch the mesher.
  std::function<void(long long triangles, int front_size)> progress;
  // Refuse (error, nothing meshed) when the size field asks for more than
  // this many triangles in the domain (area / area of the equilateral
  // triangle of the smallest sampled h); 0: no limit. A 1 x 1e-9 strip with
  // h = 1 asks for ~1e9: better an error with the estimate than out of memory.
  long long max_elements = 0;
};

struct Stats {
  long long steps = 0;          // loop iterations (rule applied or class raised)
  long long applied = 0;        // rules applied
  long long class_raises = 0;
  long long repairs = 0;
  long long last_resort = 0;    // rules applied below the shape floor
  long long ears = 0;           // triangles cut off small stuck loops (no rule)
  long long tree_visits = 0;    // search-tree nodes visited gathering environments
  long long gathered = 0;       // front segments gathered into environments
  long long max_env_points = 0;
  long long curved_steps = 0;   // steps done in the log-polar system (section 6)
  long long matches = 0, zone_rejects = 0, real_rejects = 0;
  int max_front = 0;
  int highest_class = 1;        // highest class any applied rule needed
};

struct Result {
  bool ok = false;
  std::string error;            // on failure: what and where
  double where[4] = {0, 0, 0, 0};  // the stuck segment's end points (x0, y0, x1, y1)
  int stuck_class = 0;
  std::vector<double> xy;       // input points, then the new points
  std::vector<int> triangles;   // 3 per triangle, counterclockwise
  std::vector<int> triangle_rule;   // per triangle: the rule that made it (-1: an ear of a stuck loop)
  std::vector<int> triangle_class;  // per triangle: the class it was made in
  Stats stats;
};

Result mesh_domain(const Input& in, const SizeFunction& h, const Options& opt = {});

// The 2D Mesh of a result: points (z = 0), triangles with in.domain, the
// input segments with the domain on their left and their bc.
Mesh to_mesh(const Input& in, const Result& r);

}  // namespace mg::front2d
