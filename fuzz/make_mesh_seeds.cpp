// Writes the seed corpus of fuzz_mesh_readers: small sample meshes
// (mesh/mesh_samples.h) in every format the readers accept, so that the
// fuzzer starts from valid files of each and mutates their structure.
//   make_mesh_seeds OUTDIR
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "io/write_mesh.h"
#include "mesh/high_order.h"
#include "mesh/mesh_samples.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_mesh_seeds OUTDIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const std::vector<std::pair<const char*, mg::Mesh>> meshes = {
      {"cube5", mg::samples::cube5()},
      {"two_domain_block", mg::samples::two_domain_block()},
      {"regular_tet", mg::samples::regular_tet()},
      {"square2", mg::samples::unit_square(2)},
      {"two_domain_rectangle1", mg::samples::two_domain_rectangle(1)},
  };
  for (const auto& [name, m] : meshes) {
    const std::string base = dir + "/" + name;
    mg::io::write_mesh(m, base + ".vol");
    mg::io::write_mesh(m, base + ".mesh");
    mg::io::write_mesh(m, base + ".msh");
    mg::io::WriteOptions v22;
    v22.msh_version = mg::io::MshVersion::V22;
    mg::io::write_mesh(m, base + "_v22.msh", v22);
    // Second order (straight mid nodes) in each format with such elements.
    const mg::SecondOrder so = mg::make_second_order(m);
    mg::io::WriteOptions p2;
    p2.second_order = &so;
    mg::io::write_mesh(m, base + "_p2.vol", p2);
    mg::io::write_mesh(m, base + "_p2.mesh", p2);
    mg::io::write_mesh(m, base + "_p2.msh", p2);
  }
  return 0;
}
