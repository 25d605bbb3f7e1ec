// Second-order files written and read by our own io (the peers read them in
// tests/app/second_order_test.cpp): every format we read gives back the
// corners as the mesh and the same mid nodes; malformed second-order input
// is an error naming the place.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/io_error.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/high_order.h"
#include "mesh/mesh_samples.h"

using namespace mg;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  const fs::path d = fs::path(MESHER_BINARY_DIR) / "io_test_tmp" / "second_order";
  fs::create_directories(d);
  return d;
}

// The cube's straight second-order mesh with every mid node moved a little,
// so that a node put on the wrong edge is seen.
SecondOrder bent(const Mesh& m) {
  SecondOrder so = make_second_order(m);
  for (size_t k = 0; k < so.nodes.size(); ++k) so.nodes[k][2] += 1e-3 * double(k % 7);
  return so;
}

template <class T>
std::vector<T> sorted(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(SecondOrderIo, EveryReadableFormatGivesBackTheCurvedElements) {
  const Mesh m = samples::cube6();
  const SecondOrder so = bent(m);
  std::vector<std::array<Vec3, 10>> tets;
  std::vector<std::array<Vec3, 6>> tris;
  for (Index t = 0; t < m.num_tets(); ++t) tets.push_back(tet_nodes(m, so, t));
  for (Index t = 0; t < m.num_triangles(); ++t) tris.push_back(triangle_nodes(m, so, t));
  for (const char* name : {"c.msh", "c22.msh", "c.vol", "c.mesh"}) {
    SCOPED_TRACE(name);
    io::WriteOptions wo;
    wo.second_order = &so;
    if (std::string(name) == "c22.msh") wo.msh_version = io::MshVersion::V22;
    const std::string path = (dir() / name).string();
    io::write_mesh(m, path, wo);
    SecondOrder back;
    const Mesh r = io::read_mesh(path, &back);
    ASSERT_EQ(r.num_points(), m.num_points());
    ASSERT_EQ(back.num_nodes(), so.num_nodes());
    ASSERT_EQ(r.num_tets(), m.num_tets());
    ASSERT_EQ(back.tet.size(), tets.size());
    ASSERT_EQ(back.triangle.size(), tris.size());
    ASSERT_EQ(back.segment.size(), size_t(r.num_segments()));
    std::vector<std::array<Vec3, 10>> t2;
    std::vector<std::array<Vec3, 6>> f2;
    for (Index t = 0; t < r.num_tets(); ++t) t2.push_back(tet_nodes(r, back, t));
    for (Index t = 0; t < r.num_triangles(); ++t) f2.push_back(triangle_nodes(r, back, t));
    EXPECT_EQ(sorted(t2), sorted(tets));
    EXPECT_EQ(sorted(f2), sorted(tris));
    for (Index k = 0; k < back.num_nodes(); ++k) {
      // the ends recorded for each mid node are its edge's
      const Vec3 s = straight_midpoint(r, back, k);
      for (int c = 0; c < 2; ++c) EXPECT_EQ(s[c], back.nodes[size_t(k)][c]) << k;
    }
    // Read without asking for the mid nodes: the linear mesh.
    const Mesh lin = io::read_mesh(path);
    EXPECT_EQ(lin.num_points(), m.num_points());
  }
}

TEST(SecondOrderIo, MalformedSecondOrderInputIsAnError) {
  auto expect_error = [&](const std::string& name, const std::string& text, const std::string& what) {
    const fs::path p = dir() / name;
    { std::ofstream(p) << text; }
    try {
      SecondOrder so;
      io::read_mesh(p.string(), &so);
      ADD_FAILURE() << "no error for " << name;
    } catch (const io::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(p.string() + ":", 0), 0u) << e.what();
    }
  };
  const std::string nodes = "$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 .5 0 0\n5 .5 .5 0\n6 0 .5 0\n$EndNodes\n";
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + nodes;
  expect_error("mixed.msh", head + "$Elements\n2\n1 9 0 1 2 3 4 5 6\n2 1 0 1 2\n$EndElements\n",
               "a linear element in a file of second-order elements");
  expect_error("corner.msh", head + "$Elements\n1\n1 9 0 1 2 3 4 5 1\n$EndElements\n",
               "a mid-edge node that is also an element corner");
  expect_error("mixed.vol",
               "mesh3d\ndimension\n3\nsurfaceelements\n2\n1 1 1 0 6 1 2 3 5 6 4\n1 1 1 0 3 1 2 3\npoints\n6\n0 0 0\n1 0 "
               "0\n0 1 0\n.5 0 0\n.5 .5 0\n0 .5 0\nendmesh\n",
               "linear and second-order elements in one file");
  expect_error("range.vol",
               "mesh3d\ndimension\n3\nsurfaceelements\n1\n1 1 1 0 6 1 2 3 5 6 9\npoints\n6\n0 0 0\n1 0 0\n0 1 0\n.5 0 "
               "0\n.5 .5 0\n0 .5 0\nendmesh\n",
               "refers to point 9");
  expect_error("mixed.mesh",
               "MeshVersionFormatted 2\nDimension 3\nVertices\n6\n0 0 0 0\n1 0 0 0\n0 1 0 0\n.5 0 0 0\n.5 .5 0 0\n0 .5 0 "
               "0\nTrianglesP2\n1\n1 2 3 4 5 6 1\nEdges\n1\n1 2 1\nEnd\n",
               "P1 and P2 elements in one file");
}

}  // namespace
