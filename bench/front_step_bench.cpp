// One advancing-front step (issue 8, "one 2D front step, one 3D front step"),
// generated matchers against the table interpreter, time per step:
//
//  * 3D (front3d::RuleStep3d::run, section 5.1 in three dimensions): gather
//    the environment from the search tree, map it to reference position,
//    match all tetrahedron rules, place the new points, test the free zones
//    exactly, validate in real coordinates, return the best candidate. The
//    front is a closed surface (cube: n x n grids split by diagonals; sphere:
//    subdivided icosahedron, tests/front3d/surfaces.h) set up as the volume
//    mesher does; each iteration steps the next face of the surface in class
//    1, nothing is applied, so every step sees the same front.
//  * 2D (front2d::best_rule, sections 5.1-5.2): match all triangle rules,
//    place, exact free-zone test, score, keep the best, on a pool of
//    environments in reference position cut from a front (a wavy chain of
//    segments through the base and an opposite chain at a random distance
//    of 0.8..2.5 h); the validator accepts every candidate. The plane
//    front's environment gathering is in front2d_bench's whole-front rows.
//
// Run: build/bench/front_step_bench [--benchmark_filter=3d]
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "../tests/front3d/surfaces.h"
#include "front2d/rule_step.h"
#include "front3d/box_tree3d.h"
#include "front3d/front3d.h"
#include "front3d/rule_step3d.h"
#include "rules/environment.h"
#include "rules/triangles_rules.h"

namespace {

// ---------------------------------------------------------------- 3D

// The front of domain 1 as volume_mesher.cpp builds it: faces with the domain
// on the normal's side (domain_in == 1 reversed), each in the search tree.
struct Front3dSetup {
  mg::Mesh m;
  mg::front3d::Front front;
  mg::front3d::BoxTree3d tree;
  std::vector<int> faces;
  double h;

  Front3dSetup(mg::Mesh surface, double h_)
      : m(std::move(surface)), tree(m.bounding_box()[0], m.bounding_box()[1]), h(h_) {
    for (const mg::Triangle& t : m.triangles()) {
      const mg::FaceDescriptor& fd = m.face_descriptor(t.face);
      int id = -1;
      mg::front3d::Front::Add r = mg::front3d::Front::Add::Duplicate;
      if (fd.domain_out == 1) r = front.add(t.v[0], t.v[1], t.v[2], 1, &id);
      else if (fd.domain_in == 1) r = front.add(t.v[0], t.v[2], t.v[1], 1, &id);
      if (r != mg::front3d::Front::Add::Added) continue;
      const auto& v = front.face(id).v;
      double x[9];
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) x[3 * i + k] = m.point(v[i])[k];
      tree.insert_triangle(id, v.data(), x);
      faces.push_back(id);
    }
  }
};

void step3d(benchmark::State& state, const Front3dSetup& s, bool interpret) {
  const int cls = static_cast<int>(state.range(0));
  mg::front3d::StepOptions opt;
  opt.interpret = interpret;
  opt.reach = 2.2;  // VolumeOptions' default, copied into the step by mesh_volumes
  mg::front3d::RuleStep3d step(s.m, s.front, s.tree, opt);
  mg::front3d::StepStats st;
  long long found = 0, steps = 0;
  size_t i = 0;
  for (auto _ : state) {
    mg::front3d::Candidate c;
    found += step.run(s.faces[i++ % s.faces.size()], s.h, cls, c, st);
    ++steps;
    benchmark::DoNotOptimize(c.score);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["front_faces"] = double(s.faces.size());
  state.counters["found_pct"] = 100.0 * double(found) / double(steps);
  state.counters["matches_per_step"] = double(st.matches) / double(steps);
  state.counters["env_faces_per_step"] = double(st.gathered) / double(steps);
}

const Front3dSetup& cube() {
  static const Front3dSetup s(mg::front3d::test::cube_surface(11), 1.0 / 11);
  return s;
}
const Front3dSetup& sphere() {
  static const Front3dSetup s(mg::front3d::test::sphere_surface(3), [] {
    return mg::front3d::test::mean_edge(mg::front3d::test::sphere_surface(3));
  }());
  return s;
}

void BM_Step3d_Cube_Generated(benchmark::State& s) { step3d(s, cube(), false); }
void BM_Step3d_Cube_Interpreted(benchmark::State& s) { step3d(s, cube(), true); }
void BM_Step3d_Sphere_Generated(benchmark::State& s) { step3d(s, sphere(), false); }
void BM_Step3d_Sphere_Interpreted(benchmark::State& s) { step3d(s, sphere(), true); }

// ---------------------------------------------------------------- 2D

struct AcceptAll : mg::front2d::Validator {
  bool accept(const mg::rules::Rule&, const mg::front2d::Candidate&) override { return true; }
};

// Reference position: base (0,0) -> (1,0), domain above. A chain through the
// base, continued by wavy segments of length ~1 to x = -2 and x = 3, and an
// opposite chain (right to left) at height d with noisy points.
std::vector<mg::rules::Environment> pool2d() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), dist(0.8, 2.5);
  std::vector<mg::rules::Environment> pool;
  for (int k = 0; k < 256; ++k) {
    mg::rules::Environment env(2);
    std::vector<std::array<double, 2>> low = {{0, 0}, {1, 0}};
    for (int i = 2; i <= 3; ++i) low.push_back({double(i) + 0.15 * u(rng), 0.35 * u(rng) * (i - 1)});
    for (int i = -1; i >= -2; --i) low.push_back({double(i) + 0.15 * u(rng), 0.35 * u(rng) * -i});
    // points 0,1 = base; then right part (2,3), then left part (4,5)
    for (const auto& p : low) env.add_point(p.data());
    const double d = dist(rng);
    const int top0 = env.npoints();
    for (int i = 3; i >= -2; --i) {
      const double p[2] = {i + 0.3 * u(rng), d + 0.2 * u(rng)};
      env.add_point(p);
    }
    auto face = [&](int a, int b) {
      const int f[2] = {a, b};
      env.add_face(f);
    };
    face(0, 1);  // face 0 = the base
    face(1, 2);
    face(2, 3);
    face(5, 4);
    face(4, 0);
    for (int i = top0; i + 1 < env.npoints(); ++i) face(i, i + 1);
    env.finalize();
    pool.push_back(std::move(env));
  }
  return pool;
}

void step2d(benchmark::State& state, bool interpret) {
  const auto pool = pool2d();
  mg::front2d::StepOptions opt;
  opt.interpret = interpret;
  opt.min_shape = 0.7;  // Options::shape_floor in class 1
  AcceptAll ok;
  mg::front2d::StepStats st;
  long long found = 0, steps = 0;
  size_t i = 0;
  for (auto _ : state) {
    mg::front2d::Candidate best;
    found += mg::front2d::best_rule(mg::rules::gen_triangles::rule_set, pool[i++ % pool.size()], 1, opt,
                                    ok, best, st);
    ++steps;
    benchmark::DoNotOptimize(best.score);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found_pct"] = 100.0 * double(found) / double(steps);
  state.counters["matches_per_step"] = double(st.matches) / double(steps);
  state.counters["zone_rejects_per_step"] = double(st.zone_rejects) / double(steps);
}

void BM_Step2d_Generated(benchmark::State& s) { step2d(s, false); }
void BM_Step2d_Interpreted(benchmark::State& s) { step2d(s, true); }

}  // namespace

BENCHMARK(BM_Step2d_Generated);
BENCHMARK(BM_Step2d_Interpreted);
BENCHMARK(BM_Step3d_Cube_Generated)->DenseRange(1, 4);
BENCHMARK(BM_Step3d_Cube_Interpreted)->DenseRange(1, 4);
BENCHMARK(BM_Step3d_Sphere_Generated)->DenseRange(1, 4);
BENCHMARK(BM_Step3d_Sphere_Interpreted)->DenseRange(1, 4);

BENCHMARK_MAIN();
