// Environment::finalize's incidence lists against their definition: the
// faces through each point, in increasing face order, a face listing a
// point twice recorded once; in 2D and 3D (which has its own unrolled
// loop), with degenerate faces among random ones.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rules/environment.h"

namespace mg::rules {
namespace {

TEST(Environment, IncidenceMatchesDefinition) {
  std::mt19937 rng(18);
  for (int dim : {2, 3})
    for (int trial = 0; trial < 200; ++trial) {
      Environment env(dim);
      const int np = 1 + trial % 40;
      std::uniform_int_distribution<int> pick(0, np - 1);
      const double x[3] = {0, 0, 0};
      for (int p = 0; p < np; ++p) env.add_point(x);
      const int nf = trial % 60;
      int repeats = 0;
      for (int f = 0; f < nf; ++f) {
        int v[3];
        for (int i = 0; i < dim; ++i) v[i] = pick(rng);
        if (f % 7 == 3) v[dim - 1] = v[0], ++repeats;  // degenerate on purpose
        env.add_face(v);
      }
      env.finalize();
      for (int p = 0; p < np; ++p) {
        std::vector<int> want;
        for (int f = 0; f < nf; ++f) {
          bool has = false;
          for (int i = 0; i < dim; ++i) has |= env.face(f)[i] == p;
          if (has) want.push_back(f);
        }
        const std::vector<int> got(env.incident_begin(p), env.incident_end(p));
        ASSERT_EQ(got, want) << "dim " << dim << " trial " << trial << " point " << p;
      }
      if (nf > 10) {
        ASSERT_GT(repeats, 0);
      }
    }
}

}  // namespace
}  // namespace mg::rules
