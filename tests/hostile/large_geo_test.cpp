// A 100 MB .geo file (issue 9: "a 100 MB file, no quadratic behaviour in the
// parser"), generated at test time in a temporary folder (never in git):
// many primitives (three per solid), comments, and long lines (a union of
// 500 spheres on one line every 1000 lines). A 10 MB file is parsed in the
// test process and its solids and surfaces are counted; the 100 MB one goes
// through `mesher --stage points` under `timeout 300`: a linear reader takes
// 10-40 s for it on a loaded 2-core machine, a quadratic one (a scan over
// the earlier solids per solid: 10^11 steps) hours, so the bound decides by
// construction, not by timing. Slow: not run under the sanitizers.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../app/run_mesher.h"
#include "csg/geometry.h"
#include "csg/parse.h"

namespace fs = std::filesystem;
using mesher_test::Result;
using mesher_test::tmp;

namespace {

struct Generated {
  long solids = 0;         // named solids written (the final box included)
  long short_spheres = 0;  // spheres of the ordinary lines, all different
  long bytes = 0;
};

// Writes about `target` bytes; the tlo is a unit box (the other solids are
// parsed and built but not meshed).
Generated write_large_geo(const fs::path& p, long target) {
  std::ofstream out(p, std::ios::binary);
  Generated g;
  auto put = [&](const std::string& s) {
    out << s;
    g.bytes += static_cast<long>(s.size());
  };
  put("algebraic3d\n# a generated hostile file: many primitives, long lines, comments\n");
  char buf[512];
  for (long i = 0; g.bytes < target; ++i) {
    if (i % 1000 == 999) {  // a long line: 500 spheres in one union
      std::string line = "solid s" + std::to_string(i) + " =";
      for (int j = 0; j < 500; ++j) {
        std::snprintf(buf, sizeof buf, "%s sphere(%g, %ld, 0; 0.25)", j ? " or" : "", 0.5 * j, i % 7);
        line += buf;
      }
      put(line + "; # a long line\n");
      ++g.solids;
    } else if (i % 10 == 0) {  // a comment of about 400 characters
      std::string c = "#";
      while (c.size() < 400) c += " comment " + std::to_string(i);
      put(c + "\n");
    } else {
      std::snprintf(buf, sizeof buf,
                    "solid s%ld = sphere(%.3f, 1.5, -2.25; 0.5) and not orthobrick(-1, -1, -1; %ld, 2, 3) or "
                    "plane(0, 0, %ld; 0, 0, 1); # s%ld\n",
                    i, 0.001 * i, 1 + i % 5, i % 11, i);
      put(buf);
      ++g.solids;
      ++g.short_spheres;
    }
  }
  put("solid box = orthobrick(0, 0, 0; 1, 1, 1);\ntlo box;\n");
  ++g.solids;
  return g;
}

TEST(LargeGeo, TenMegabytesParsedCompletelySlow) {
  const fs::path p = tmp("large10.geo");
  const Generated gen = write_large_geo(p, 10'000'000);
  ASSERT_GE(fs::file_size(p), 10'000'000u);
  const mg::csg::Geometry g = mg::csg::parse_file(p.string());
  EXPECT_EQ(static_cast<long>(g.solids.size()), gen.solids);
  ASSERT_EQ(g.tlos.size(), 1u);
  EXPECT_EQ(g.tlos[0].name, "box");
  // every ordinary line's sphere is its own surface; the long lines add at
  // most 7 x 500 spheres, the bricks and planes a few dozen
  EXPECT_GE(g.num_surfaces(), gen.short_spheres);
  EXPECT_LE(g.num_surfaces(), gen.short_spheres + 3500 + 40);
  fs::remove(p);
}

TEST(LargeGeo, HundredMegabytesThroughTheMesherSlow) {
  const fs::path p = tmp("large100.geo");
  const Generated gen = write_large_geo(p, 100'000'000);
  ASSERT_GE(fs::file_size(p), 100'000'000u);
  const std::string out = tmp("large100.vtu").string();
  const fs::path err = tmp("large100.err");
  const int rc = std::system(("timeout 300 " + mesher_test::kMesher + " " + p.string() + " --stage points -q -o " +
                              out + " 2>" + err.string())
                                 .c_str());
  const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  EXPECT_NE(status, 124) << "not read within 300 s (" << gen.solids << " solids)";
  EXPECT_EQ(status, 0) << mesher_test::slurp(err);
  // the box's 8 corners are its special points
  const std::string vtu = mesher_test::slurp(out);
  EXPECT_NE(vtu.find("NumberOfPoints=\"8\""), std::string::npos) << vtu.substr(0, 400);
  fs::remove(p);
}

}  // namespace
