// random_csg: the seeded random CSG models of tests/random_csg as a program,
// for the sweep (bench/random_csg_sweep.py) and for reproducing a model.
//
//   random_csg --seed N                 the model's .geo on stdout
//   random_csg --seed N -o FILE.geo     ... into FILE.geo
//   random_csg --seed N --info          one JSON line: category, kind, h and
//                                       the reference volume of each tlo
//   random_csg --seed N --verify MESH   the mesh (ours or Netgen's .vol, or
//                                       .msh/.mesh) against the model: per-domain
//                                       volume within its bound and the point
//                                       test (gen/mesh_verify.h); JSON line;
//                                       exit 0 if it holds, 1 if not, 2 on errors
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "csg/parse.h"
#include "gen/mesh_verify.h"
#include "gen/random_csg.h"
#include "io/read_mesh.h"

namespace {

std::string json_str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    o += c;
  }
  return o + "\"";
}

int usage() {
  std::fprintf(stderr, "usage: random_csg --seed N [-o FILE.geo] [--info] [--verify MESHFILE]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  long seed = -1;
  std::string out, verify;
  bool info = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seed" && i + 1 < argc) seed = std::strtol(argv[++i], nullptr, 10);
    else if (a == "-o" && i + 1 < argc) out = argv[++i];
    else if (a == "--verify" && i + 1 < argc) verify = argv[++i];
    else if (a == "--info") info = true;
    else return usage();
  }
  if (seed < 0) return usage();
  try {
    using namespace mg::random_csg;
    const Model m = generate(static_cast<unsigned>(seed));
    if (!out.empty()) {
      std::ofstream f(out);
      f << m.text;
      if (!f) { std::fprintf(stderr, "random_csg: cannot write %s\n", out.c_str()); return 2; }
    } else if (!info && verify.empty()) {
      std::cout << m.text;
    }
    if (!info && verify.empty()) return 0;
    const mg::csg::Geometry g = mg::csg::parse_string(m.text, "seed_" + std::to_string(seed) + ".geo");
    const std::vector<VolumeEstimate> ref = reference_volumes(g, static_cast<unsigned>(seed));
    std::printf("{\"seed\": %ld, \"category\": \"%s\", \"kind\": %s, \"h\": %.6f", seed,
                category_name(m.category), json_str(m.kind).c_str(), m.h);
    std::printf(", \"reference\": [");
    for (size_t k = 0; k < ref.size(); ++k)
      std::printf("%s{\"volume\": %.9g, \"sigma\": %.3g}", k ? ", " : "", ref[k].value, ref[k].sigma);
    std::printf("]");
    int rc = 0;
    if (!verify.empty()) {
      const mg::Mesh mesh = mg::io::read_mesh(verify);
      const Verification v = verify_mesh(g, mesh, ref, static_cast<unsigned>(seed));
      std::printf(", \"ok\": %s, \"message\": %s, \"max_sag\": %.6g, \"margin\": %.6g, "
                  "\"points_tested\": %lld, \"points_wrong\": %lld, \"domains\": [",
                  v.ok() ? "true" : "false", json_str(v.message).c_str(), v.max_sag, v.margin,
                  v.points_tested, v.points_wrong);
      for (size_t k = 0; k < v.domains.size(); ++k) {
        const DomainVolume& d = v.domains[k];
        std::printf("%s{\"mesh\": %.9g, \"reference\": %.9g, \"bound\": %.6g, \"rel_error\": %.6g}",
                    k ? ", " : "", d.mesh, d.reference, d.bound, d.rel_error());
      }
      std::printf("]");
      rc = v.ok() ? 0 : 1;
    }
    std::printf("}\n");
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "random_csg: %s\n", e.what());
    return 2;
  }
}
