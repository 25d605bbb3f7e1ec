// Issue 19 ("Always a mesh"): seeded random CSG models (gen/random_csg.h)
// meshed by build/bin/mesher through the volume stage, each mesh read back,
// checked by the mesher's own checker (check_volume_mesh) and held against
// the model (gen/mesh_verify.h: every domain's volume within the bound
// derived from the surface triangles' cap heights and the reference's
// sigma, and the point test that finds a missing or extra piece).
//
// Seeds 1-24, six of each category, and the fixed seeds of kFixedSeeds
// (models the sweep found failing, kept once they mesh). A model that fails is a test failure
// unless it is in kKnownFailures, where the test asserts it still fails
// (so a fix shows: take the seed off the list). The larger sweep against
// Netgen is bench/random_csg_sweep.py.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>

#include "check/mesh_check.h"
#include "csg/parse.h"
#include "gen/csg_volume.h"
#include "gen/mesh_verify.h"
#include "gen/random_csg.h"
#include "io/read_mesh.h"

namespace {

namespace fs = std::filesystem;
using namespace mg::random_csg;

const std::string kMesher = std::string(MESHER_BINARY_DIR) + "/bin/mesher";
// A model's budget: it fails if it is not meshed in this time.
constexpr int kTimeoutS = 60;

// Seed -> what fails (measured); the test asserts these still fail.
// Seed 5 (a thin half shell) left it when the face front learned to swap
// sliver holes away (surface/face_mesher.cpp).
const std::map<unsigned, std::string> kKnownFailures = {};

fs::path tmp_dir() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("random_csg_" + std::to_string(getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

struct TmpCleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    if (!std::getenv("MESHER_KEEP_TMP")) fs::remove_all(tmp_dir(), ec);
  }
};
::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new TmpCleanup);

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Meshes text at h with the mesher; "" if the mesh is written, checked and
// holds against the model, else what failed.
std::string mesh_and_verify(const std::string& text, const std::string& name, double h,
                            unsigned seed, const mg::csg::Geometry* against = nullptr,
                            Verification* out = nullptr, const std::string& extra = "") {
  const fs::path geo = tmp_dir() / (name + ".geo"), vol = tmp_dir() / (name + ".vol"),
                 err = tmp_dir() / (name + ".err");
  std::ofstream(geo) << text;
  const std::string cmd = "timeout " + std::to_string(kTimeoutS) + " " + kMesher + " " +
                          geo.string() + " -h " + std::to_string(h) + " -o " + vol.string() +
                          " -q " + extra + " 2>" + err.string();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (status == 124) return "no mesh in " + std::to_string(kTimeoutS) + " s";
  if (status != 0) {
    std::string e = slurp(err);
    if (e.size() > 400) e = e.substr(0, 400) + "...";
    return "mesher exit " + std::to_string(status) + ": " + e;
  }
  const mg::Mesh m = mg::io::read_mesh(vol.string());
  const mg::check::Report rep = mg::check::check_volume_mesh(m);
  if (!rep.ok) return "check_volume_mesh: " + rep.to_string();
  const mg::csg::Geometry g = mg::csg::parse_string(text, name);
  const mg::csg::Geometry& model = against ? *against : g;
  const Verification v = verify_mesh(model, m, reference_volumes(model, seed), seed);
  std::printf("  %s h %g: %d tets in %.2f s;", name.c_str(), h, m.num_tets(), s);
  for (size_t k = 0; k < v.domains.size(); ++k)
    std::printf(" domain %zu volume error %+.4f %% (bound %.4f %%)", k + 1,
                100 * v.domains[k].rel_error(), 100 * v.domains[k].bound / v.domains[k].reference);
  std::printf("; %lld points tested, margin %.3g\n", v.points_tested, v.margin);
  if (out) *out = v;
  return v.message;
}

class RandomCsg : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomCsg, MeshesValidWithTheModelsVolume) {
  const unsigned seed = GetParam();
  const Model m = generate(seed);
  SCOPED_TRACE("seed " + std::to_string(seed) + " (" + category_name(m.category) + ", " + m.kind +
               "; bin/random_csg --seed " + std::to_string(seed) + " writes it):\n" + m.text);
  const std::string failure = mesh_and_verify(m.text, "seed_" + std::to_string(seed), m.h, seed);
  const auto known = kKnownFailures.find(seed);
  if (known == kKnownFailures.end()) {
    EXPECT_EQ(failure, "");
  } else {
    EXPECT_NE(failure, "") << "seed " << seed << " is on the known-failure list (" << known->second
                           << ") but now passes: take it off the list";
    std::printf("  seed %u still fails as listed: %s\n", seed, failure.c_str());
  }
}

// Seed 29: a cavity 0.016 inside its sphere at h 1.29, no edge between
// them (the close-surface size, size3d::SizeOptions::close_surfaces); seed
// 67: a cone's end disc crossing a box face by 0.012, a lens of two edges
// with the same ends on that face (edges/find_edges.cpp, split_digons).
constexpr unsigned kFixedSeeds[] = {29, 67};

std::vector<unsigned> seeds() {
  std::vector<unsigned> s(24);
  std::iota(s.begin(), s.end(), 1u);
  s.insert(s.end(), std::begin(kFixedSeeds), std::end(kFixedSeeds));
  return s;
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomCsg, ::testing::ValuesIn(seeds()),
                         ::testing::PrintToStringParamName());

TEST(RandomCsgGenerator, IsAFunctionOfTheSeed) {
  std::set<std::string> texts;
  for (unsigned s = 1; s <= 40; ++s) {
    const Model a = generate(s), b = generate(s);
    EXPECT_EQ(a.text, b.text) << s;
    EXPECT_EQ(a.h, b.h);
    EXPECT_EQ(a.category, category_of(s));
    EXPECT_GT(a.h, 0);
    texts.insert(a.text);
    // Every model is a valid file with one tlo, two for the two-domain category.
    const mg::csg::Geometry g = mg::csg::parse_string(a.text, "seed");
    EXPECT_EQ(g.tlos.size(), a.category == Category::TwoDomains ? 2u : 1u) << s;
  }
  EXPECT_EQ(texts.size(), 40u);
}

// The reference against closed forms: box (exact: the octree decides every
// cell), sphere, finite cylinder and torus within 4 sigma, and sigma small.
TEST(RandomCsgReference, MatchesClosedForms) {
  const double pi = std::acos(-1.0);
  struct Case { std::string solid; double exact; };
  const Case cases[] = {
      {"orthobrick (-1, -2, -3; 3, 2, 1)", 4 * 4 * 4},
      {"sphere (0.3, 0.1, -0.2; 2.5)", 4.0 / 3 * pi * 2.5 * 2.5 * 2.5},
      {"cylinder (0, 0, -2; 1, 1, 2; 1.5) and plane (1, 1, 2; 1, 1, 4) and plane (0, 0, -2; -1, -1, -4)",
       pi * 1.5 * 1.5 * std::sqrt(18.0)},
      {"torus (0, 0, 0; 1, 2, 3; 3; 1)", 2 * pi * pi * 3 * 1},
      {"orthobrick (-2, -2, -2; 2, 2, 2) and not sphere (0, 0, 0; 1)", 64 - 4.0 / 3 * pi}};
  for (const Case& c : cases) {
    const mg::csg::Geometry g =
        mg::csg::parse_string("algebraic3d\nsolid s = " + c.solid + ";\ntlo s;\n", "ref");
    const auto ref = reference_volumes(g, 1);
    ASSERT_EQ(ref.size(), 1u);
    EXPECT_NEAR(ref[0].value, c.exact, 4 * ref[0].sigma + 1e-9 * c.exact) << c.solid;
    EXPECT_LE(ref[0].lower, c.exact * (1 + 1e-12)) << c.solid;
    EXPECT_GE(ref[0].upper, c.exact * (1 - 1e-12)) << c.solid;
    EXPECT_LT(ref[0].sigma, 3e-4 * c.exact) << c.solid;
  }
}

// The verification catches a missing small piece (a 1/20-size ball beside
// a block, far below the volume bound) and a wrong domain, and passes the
// right mesh.
TEST(RandomCsgVerify, FindsAMissingSmallPieceAndPassesTheWholeModel) {
  const std::string block = "orthobrick (-4, -4, -4; 4, 4, 4)";
  const std::string with_ball =
      "algebraic3d\nsolid m = " + block + " or sphere (0, 0, 4.8; 0.25);\ntlo m;\n";
  const std::string without = "algebraic3d\nsolid m = " + block + ";\ntlo m;\n";
  const mg::csg::Geometry model = mg::csg::parse_string(with_ball, "with_ball");
  EXPECT_EQ(mesh_and_verify(with_ball, "with_ball", 1.2, 1), "");
  const std::string missing = mesh_and_verify(without, "without_ball", 1.2, 1, &model);
  EXPECT_NE(missing.find("sample points misplaced"), std::string::npos) << missing;
  // Two domains meshed as one: the point test names the domain.
  const std::string two =
      "algebraic3d\nsolid a = orthobrick (-4, -4, -4; 0, 4, 4);\n"
      "solid b = orthobrick (0, -4, -4; 4, 4, 4);\ntlo a;\ntlo b;\n";
  const std::string one = "algebraic3d\nsolid m = orthobrick (-4, -4, -4; 4, 4, 4);\ntlo m;\n";
  const mg::csg::Geometry g2 = mg::csg::parse_string(two, "two");
  const std::string merged = mesh_and_verify(one, "merged", 2, 1, &g2);
  EXPECT_NE(merged.find("domain 2"), std::string::npos) << merged;
}

// The volume bound is not vacuous: on a coarse ball (the chordal error
// large) our error is over half of it, so a missing piece of half the
// bound shows; and it holds.
TEST(RandomCsgVerify, VolumeBoundIsTightOnABall) {
  const std::string ball = "algebraic3d\nsolid m = sphere (0.2, -0.1, 0.3; 3);\ntlo m;\n";
  Verification v;
  EXPECT_EQ(mesh_and_verify(ball, "ball", 2, 1, nullptr, &v), "");
  ASSERT_EQ(v.domains.size(), 1u);
  const DomainVolume& d = v.domains[0];
  EXPECT_LT(d.mesh, d.reference);  // an inscribed polyhedron
  EXPECT_GT(std::abs(d.mesh - d.reference), 0.5 * d.bound);
  EXPECT_LE(std::abs(d.mesh - d.reference), d.bound);
}

// Seed 25, a box with a wall 2.7e-3 thick: the wall needs flat tets, and a
// local repair next to them removed them again and the front came back (15
// repairs, the run 4x slower). Now at most VolumeOptions::repairs_near_flat
// (2) there, the model's volume held.
TEST(RandomCsgThinWall, RepairsDoNotChaseTheFlatTetsOfAThinWall) {
  const Model m = generate(25);
  ASSERT_EQ(m.kind.rfind("box_wall", 0), 0u) << m.kind;
  const fs::path rep = tmp_dir() / "seed_25_wall.json";
  EXPECT_EQ(mesh_and_verify(m.text, "seed_25_wall", m.h, 25, nullptr, nullptr, "--report " + rep.string()), "");
  const std::string all = slurp(rep);
  const std::string json = all.substr(std::min(all.size(), all.find("\"volume_front\"")));
  auto count = [&](const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    return at == std::string::npos ? -1LL : std::stoll(json.substr(at + key.size() + 4));
  };
  EXPECT_GT(count("flat_tets"), 0) << json;
  EXPECT_LE(count("repairs"), 2) << json;
  EXPECT_GE(count("repairs"), 0) << json;
}

}  // namespace
