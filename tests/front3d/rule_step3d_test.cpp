// The 3D step's environment (RuleStep3d::gather) against a brute force of
// its definition: every front face other than the base whose box meets the
// query box and not all of whose corners lie beyond one side of the class's
// region (reference coordinates, tolerance 1e-6 h), with each point's
// reference coordinates exactly those of to_ref. gather keeps a table of
// the points it has seen (their reference coordinates and outcodes computed
// once); dense random fronts make that table grow within one step.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <random>
#include <set>
#include <vector>

#include "front3d/box_tree3d.h"
#include "front3d/front3d.h"
#include "front3d/rule_step3d.h"
#include "mesh/mesh.h"

namespace mg::front3d {
namespace {

bool same_bits(const double* a, const double* b) { return std::memcmp(a, b, 3 * sizeof(double)) == 0; }

void add_face(const Mesh& m, Front& front, BoxTree3d& tree, Index a, Index b, Index c) {
  int id = -1;
  const Front::Add added = front.add(a, b, c, 1, &id);
  if (added == Front::Add::Cancelled) tree.remove(id);  // the reverse left
  if (added != Front::Add::Added) return;
  const std::int32_t v[3] = {a, b, c};
  double x[9];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] = m.point(v[i])[k];
  tree.insert_triangle(id, v, x);
}

// gather(f, h, cls) against the brute force (a fatal failure if they differ).
void expect_gather_as_defined(RuleStep3d& step, const Mesh& m, const Front& front, int f, double h,
                              int cls) {
  const rules::Environment& env = step.gather_only(f, h, cls);
  const std::vector<Index>& gp = step.env_points();
  const std::vector<int>& gf = step.env_faces();
  ASSERT_EQ(static_cast<int>(gp.size()), env.npoints());
  ASSERT_EQ(static_cast<int>(gf.size()), env.nfaces());
  ASSERT_EQ(gf[0], f);
  double qlo[3], qhi[3], glo[3], ghi[3];
  step.query_box(qlo, qhi);
  step.region_of(cls, glo, ghi);
  const Index origin = gp[0];  // the base's first point (its rotation's)
  auto ref = [&](Index g, double* r) {
    if (g == origin) r[0] = r[1] = r[2] = 0;
    else step.reference_of(m.point(g).data(), r);
  };
  const auto& bv = front.face(f).v;
  std::set<int> want;
  for (int g = 0; g < front.num_slots(); ++g) {
    const FrontFace& ff = front.face(g);
    if (!ff.alive || g == f) continue;
    bool on_base = true;
    for (Index v : ff.v) on_base &= std::find(bv.begin(), bv.end(), v) != bv.end();
    if (on_base) continue;
    bool meets = true;
    for (int k = 0; k < 3 && meets; ++k) {
      double lo = 1e300, hi = -1e300;
      for (Index v : ff.v) lo = std::min(lo, m.point(v)[k]), hi = std::max(hi, m.point(v)[k]);
      meets = lo <= qhi[k] && qlo[k] <= hi;
    }
    if (!meets) continue;
    double r[3][3];
    for (int i = 0; i < 3; ++i) ref(ff.v[i], r[i]);
    bool beyond = false;
    for (int k = 0; k < 3; ++k) {
      bool below = true, above = true;
      for (int i = 0; i < 3; ++i) below &= r[i][k] < glo[k] - 1e-6, above &= r[i][k] > ghi[k] + 1e-6;
      beyond |= below || above;
    }
    if (!beyond) want.insert(g);
  }
  const std::set<int> got(gf.begin() + 1, gf.end());
  ASSERT_EQ(got.size() + 1, gf.size()) << "a face gathered twice";
  ASSERT_EQ(got, want) << "face " << f << " class " << cls;
  // Local points: distinct mesh points, at exactly their reference
  // coordinates; faces map to their front faces' vertices in order.
  ASSERT_EQ(std::set<Index>(gp.begin(), gp.end()).size(), gp.size());
  for (int l = 0; l < env.npoints(); ++l) {
    double r[3];
    ref(gp[l], r);
    ASSERT_TRUE(same_bits(r, env.x(l))) << "point " << gp[l];
  }
  for (int lf = 1; lf < env.nfaces(); ++lf)
    for (int i = 0; i < 3; ++i) ASSERT_EQ(gp[env.face(lf)[i]], front.face(gf[lf]).v[i]);
}

// A random front of nearby triangles in [0, 6]^3, in front and tree.
void random_front(Mesh& m, Front& front, BoxTree3d& tree, std::mt19937& rng, int npts, int nfaces) {
  std::uniform_real_distribution<double> u(0, 6);
  for (int i = 0; i < npts; ++i) m.add_point({u(rng), u(rng), u(rng)});
  std::uniform_int_distribution<int> pick(0, npts - 1);
  int tries = 0;
  while (front.size() < nfaces && ++tries < 10000000) {
    const Index a = pick(rng);
    Index b = -1, c = -1;
    for (int t = 0; t < 4000 && c < 0; ++t) {
      const Index q = pick(rng);
      if (q == a || q == b) continue;
      bool near = true;
      for (int k = 0; k < 3; ++k) near &= std::abs(m.point(q)[k] - m.point(a)[k]) < 0.6;
      if (!near) continue;
      if (b < 0) b = q;
      else c = q;
    }
    if (c < 0) continue;
    add_face(m, front, tree, a, b, c);
  }
}

TEST(RuleStep3d, GatherMatchesBruteForceFilter) {
  std::mt19937 rng(18);
  Mesh m;
  Front front;
  BoxTree3d tree({0, 0, 0}, {6, 6, 6});
  random_front(m, front, tree, rng, 4000, 9000);
  for (int f = 0; f < front.num_slots(); ++f) ASSERT_EQ(front.face(f).alive, tree.contains(f)) << f;
  ASSERT_GT(front.size(), 5000);
  StepOptions opt;
  RuleStep3d step(m, front, tree, opt);
  long long checked = 0, most_points = 0;
  for (int f = 0; f < front.num_slots(); f += 97) {
    if (!front.face(f).alive) continue;
    for (int cls : {1, 2, 3, 5}) {
      expect_gather_as_defined(step, m, front, f, 1.0, cls);
      if (HasFatalFailure()) return;
      most_points = std::max<long long>(most_points, step.env_points().size());
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  // Dense enough that a step's local points outgrow the table's first
  // size (1024 slots at a load under a half).
  EXPECT_GT(most_points, 600);
}

// Faces whose corners lie within a few units in the last place, or 1e-9
// relative, of the filter's thresholds (where gather decides by the
// quotient, not by its division-free bounds): the same verdict as the
// definition.
TEST(RuleStep3d, GatherAtTheRegionsEdges) {
  std::mt19937 rng(5);
  Mesh m;
  Front front;
  BoxTree3d tree({0, 0, 0}, {6, 6, 6});
  random_front(m, front, tree, rng, 600, 800);
  StepOptions opt;
  RuleStep3d step(m, front, tree, opt);
  std::uniform_real_distribution<double> u01(0, 1);
  int checked = 0;
  for (int f = 0; f < front.num_slots() && checked < 40; f += 13) {
    if (!front.face(f).alive) continue;
    const int cls = 1 + checked % 5;
    const double h = 0.7 + 0.1 * (checked % 4);
    step.gather_only(f, h, cls);  // sets the frame
    double glo[3], ghi[3];
    step.region_of(cls, glo, ghi);
    for (int k = 0; k < 3; ++k)
      for (int side = 0; side < 2; ++side) {
        const double t = side ? ghi[k] + 1e-6 : glo[k] - 1e-6;
        for (double off : {0.0, 1e-15, -1e-15, 4e-16, -4e-16, 1e-9, -1e-9, 2e-9, -2e-9}) {
          Index v[3];
          for (int i = 0; i < 3; ++i) {
            double r[3];
            for (int j = 0; j < 3; ++j) r[j] = glo[j] + (ghi[j] - glo[j]) * u01(rng);
            r[k] = t + off * (std::abs(t) + 1) + (i == 0 ? 0 : (side ? 1 : -1) * 1e-3 * u01(rng));
            v[i] = m.add_point(step.real_of(r));
          }
          add_face(m, front, tree, v[0], v[1], v[2]);
        }
      }
    expect_gather_as_defined(step, m, front, f, h, cls);
    if (HasFatalFailure()) return;
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}

}  // namespace
}  // namespace mg::front3d
