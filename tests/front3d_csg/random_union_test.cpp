// Property test (issue 6, "a property test meshing random unions of spheres
// and boxes"): for fixed seeds, a union of 2-4 random spheres and
// axis-parallel boxes, each overlapping the previous one, is meshed end to
// end at a small h; the result must be a valid tet mesh (check_volume_mesh:
// positive tets, conforming faces, boundary = surface, volume balance)
// whose volume is the surface's enclosed volume. Geometry the front's
// authors did not pick: arbitrary angles between spheres and planes, and
// boxes whose faces come within 0.01 of each other (face strips far thinner
// than h, close-edge refinement of the size field). Seeds 1..30 except 26
// and 30 (see slow_seed()); the ones whose mesh is large (over ~12k tets)
// or slow run as SlowSeeds (ctest label "slow", still run in CI), the
// others as Seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "csg_mesh.h"

namespace {

std::string random_union(unsigned seed, double* size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::ostringstream s;
  s.precision(6);
  s << "algebraic3d\n";
  const int n = 2 + static_cast<int>(seed % 3);
  double cx = 0, cy = 0, cz = 0, prev = 3;
  std::ostringstream all;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      // The next centre lies inside the previous primitive: the union is connected.
      cx += (u(rng) - 0.5) * prev;
      cy += (u(rng) - 0.5) * prev;
      cz += (u(rng) - 0.5) * prev;
    }
    const bool sphere = u(rng) < 0.5;
    if (sphere) {
      const double r = 2 + 2 * u(rng);
      s << "solid p" << i << " = sphere (" << cx << ", " << cy << ", " << cz << "; " << r << ");\n";
      prev = r;
    } else {
      const double a = 1.5 + 2 * u(rng), b = 1.5 + 2 * u(rng), c = 1.5 + 2 * u(rng);
      s << "solid p" << i << " = orthobrick (" << cx - a << ", " << cy - b << ", " << cz - c << "; "
        << cx + a << ", " << cy + b << ", " << cz + c << ");\n";
      prev = std::min({a, b, c});
    }
    all << (i ? " or " : "") << "p" << i;
  }
  s << "solid all = " << all.str() << ";\ntlo all;\n";
  *size = prev;
  return s.str();
}

class RandomUnion : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomUnion, MeshesToAValidMesh) {
  double size = 0;
  const std::string text = random_union(GetParam(), &size);
  SCOPED_TRACE(text);
  const mg::csg::Geometry g = mg::csg::parse_string(text, "random_union");
  const mg::test::Meshed r = mg::test::mesh_geometry(g, "seed " + std::to_string(GetParam()), 1.5);
  ASSERT_TRUE(r.surface_ok);
  ASSERT_TRUE(r.vol.ok) << r.vol.error;
  EXPECT_TRUE(r.report.ok) << r.report.to_string();
  EXPECT_GT(r.q.tets, 20);
  EXPECT_GT(r.q.min_dihedral, 0);
}

// Measured tets at h 1.5 (this test: improved surface, unimproved volume).
// Seeds with box faces 0.009-0.03 apart are refined to the gap by the size
// field's close-edge sources: 1 (52k tets), 4 (15k), 5 (19k), 14 (19k),
// 15 (38k), 17 (14k), 25 (27k), 29 (22k). Seed 7 has 7.4k tets but its
// volume front needs 6.5k removed tets and 27 repairs (about a minute).
// All others: 0.4k-11k tets. Seeds 26 (four boxes, five gaps of 0.01-0.03)
// and 30 (two boxes 0.0104 apart) gave valid meshes too, but of 111k and
// 126k tets (4-5 minutes each on the shared machine): beyond the suite's
// budget, they are left out (the volume front needs the gap-sized h: with a
// floor of h/10 on the close-edge size it gets stuck on the strips' flat
// triangles).
bool slow_seed(unsigned seed) {
  switch (seed) {
    case 1: case 4: case 5: case 7: case 14: case 15: case 17: case 25: case 29: return true;
    default: return false;
  }
}

std::vector<unsigned> seeds(bool slow) {
  std::vector<unsigned> out;
  for (unsigned s = 1; s <= 30; ++s)
    if (s != 26 && s != 30 && slow_seed(s) == slow) out.push_back(s);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomUnion, ::testing::ValuesIn(seeds(false)),
                         ::testing::PrintToStringParamName());
INSTANTIATE_TEST_SUITE_P(SlowSeeds, RandomUnion, ::testing::ValuesIn(seeds(true)),
                         ::testing::PrintToStringParamName());

}  // namespace
