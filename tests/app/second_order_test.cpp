// `mesher --order 2` (issue 21), on what the program writes:
//  (a) every curved element of every shipped examples/csg file at its listed
//      h (tests/app/quality_bars_test.cpp) has a positive Jacobian
//      determinant at 84 lattice points (barycentric multiples of 1/6, which
//      include the nodes) and at the 11 Keast points, evaluated here from
//      the written .msh by central differences of the quadratic map (exact
//      for a quadratic), independently of the program's own test points;
//  (b) the mid nodes of surface triangles lie on a surface through the
//      triangle's corners, and those of edge segments on two such surfaces
//      (|f| / |grad f| below 1e-10 of the box), except the nodes the report
//      says were pulled back;
//  (c) the files load in Gmsh (.msh 4.1 and 2.2, .mesh), meshio (.msh,
//      .vtu) and Netgen (.vol) with our node and element counts, and in each
//      tool's own node order every mid node sits near its edge's midpoint
//      (a wrong order puts it half an edge away);
//  (d) the volume of a ball at order 2 is far closer to the exact one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "csg/parse.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh/mesh_samples.h"
#include "mesh/element_quality.h"
#include "mesh/high_order.h"
#include "peer_tools.h"
#include "run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::slurp;
using mesher_test::tmp;

namespace {

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

double json_value(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": (-?[0-9.eE+-]+)"))) return -1e300;
  return std::stod(m[1]);
}

using V = mg::Vec3;
V operator-(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The quadratic map of an element at reference point r (tet: 3 coordinates,
// triangle: 2), nodes in our order (mesh/high_order.h: corners, then the
// mid nodes of 01 12 02 03 13 23 / 01 12 02).
template <size_t N>
V quadratic_map(const std::array<V, N>& x, const std::array<double, 3>& r) {
  const bool tet = N == 10;
  const double l[4] = {1 - r[0] - r[1] - (tet ? r[2] : 0), r[0], r[1], tet ? r[2] : 0};
  static const int te[6][2] = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {1, 3}, {2, 3}};
  const int nc = tet ? 4 : 3, ne = tet ? 6 : 3;
  V p{0, 0, 0};
  for (int i = 0; i < nc; ++i)
    for (int c = 0; c < 3; ++c) p[c] += l[i] * (2 * l[i] - 1) * x[size_t(i)][c];
  for (int e = 0; e < ne; ++e)
    for (int c = 0; c < 3; ++c) p[c] += 4 * l[te[e][0]] * l[te[e][1]] * x[size_t(nc + e)][c];
  return p;
}

template <size_t N>
V derivative(const std::array<V, N>& x, std::array<double, 3> r, int k) {
  const double d = 1e-3;  // central differences are exact for a quadratic
  std::array<double, 3> a = r, b = r;
  a[size_t(k)] += d;
  b[size_t(k)] -= d;
  const V pa = quadratic_map(x, a), pb = quadratic_map(x, b);
  return {(pa[0] - pb[0]) / (2 * d), (pa[1] - pb[1]) / (2 * d), (pa[2] - pb[2]) / (2 * d)};
}

// Reference points: the lattice of step 1/6 and, for tets, the Keast
// degree-4 points.
std::vector<std::array<double, 3>> test_points(bool tet) {
  std::vector<std::array<double, 3>> p;
  const int n = 6;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      for (int k = 0; i + j + k <= n; ++k) {
        if (!tet && k > 0) break;
        p.push_back({double(i) / n, double(j) / n, double(k) / n});
      }
  if (tet) {
    const double a = 0.0714285714285714, b = 0.785714285714286, c = 0.399403576166799, d = 0.100596423833201;
    for (const auto& q : std::vector<std::array<double, 3>>{
             {0.25, 0.25, 0.25}, {a, a, a}, {b, a, a}, {a, b, a}, {a, a, b}, {c, c, d}, {c, d, c}, {d, c, c},
             {c, d, d}, {d, c, d}, {d, d, c}})
      p.push_back(q);
  }
  return p;
}

struct JacobianCheck {
  long long tets = 0, triangles = 0, curved_tets = 0;
  double min_tet = 1e300, min_triangle = 1e300;  // det J / straight det
};

JacobianCheck check_jacobians(const mg::Mesh& m, const mg::SecondOrder& so) {
  JacobianCheck c;
  static const auto tet_pts = test_points(true), tri_pts = test_points(false);
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    const auto x = mg::tet_nodes(m, so, t);
    const double det0 = dot(cross(x[1] - x[0], x[2] - x[0]), x[3] - x[0]);
    bool straight = true;
    for (int e = 0; e < 6; ++e) straight &= x[size_t(4 + e)] == mg::straight_midpoint(m, so, so.tet[size_t(t)][size_t(e)] - m.num_points());
    c.curved_tets += !straight;
    for (const auto& r : tet_pts) {
      const double det = dot(cross(derivative(x, r, 0), derivative(x, r, 1)), derivative(x, r, 2));
      c.min_tet = std::min(c.min_tet, det / det0);
    }
    ++c.tets;
  }
  for (mg::Index t = 0; t < m.num_triangles(); ++t) {
    const auto x = mg::triangle_nodes(m, so, t);
    const V n0 = cross(x[1] - x[0], x[2] - x[0]);
    for (const auto& r : tri_pts) {
      const V n = cross(derivative(x, r, 0), derivative(x, r, 1));
      c.min_triangle = std::min(c.min_triangle, m.dim() == 2 ? n[2] / n0[2] : dot(n, n0) / dot(n0, n0));
    }
    ++c.triangles;
  }
  return c;
}

// |f| / |grad f| of every surface of g at x.
std::vector<double> distances(const mg::csg::Geometry& g, const V& p) {
  std::vector<double> d;
  const mg::csg::Vec3 x(p[0], p[1], p[2]);
  for (int s = 0; s < g.num_surfaces(); ++s)
    d.push_back(std::abs(g.surface(s).value(x)) / g.surface(s).gradient(x).norm());
  return d;
}

struct OnGeometry {
  long long off = 0;     // mid nodes on no surface through their element's corners
  long long curved = 0;  // mid nodes whose straight midpoint is off every such surface
};

// (b): a triangle's mid node must lie on some surface through all three
// corners; a segment's on two surfaces through both ends.
OnGeometry check_on_geometry(const mg::csg::Geometry& g, const mg::Mesh& m, const mg::SecondOrder& so) {
  const auto bb = m.bounding_box();
  const double diag = std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
  const double tol = 1e-10 * diag;
  OnGeometry r;
  std::vector<std::vector<double>> at(size_t(m.num_points()));
  for (mg::Index i = 0; i < m.num_points(); ++i) at[size_t(i)] = distances(g, m.point(i));
  auto through = [&](const mg::Index* v, int n, int s) {
    for (int k = 0; k < n; ++k)
      if (!(at[size_t(v[k])][size_t(s)] <= tol)) return false;
    return true;
  };
  auto examine = [&](const mg::Index* v, int n, mg::Index id, int need) {
    const std::vector<double> d = distances(g, mg::node_position(m, so, id));
    const std::vector<double> ds = distances(g, mg::straight_midpoint(m, so, id - m.num_points()));
    int on = 0, candidates = 0;
    bool bent = true;
    for (int s = 0; s < g.num_surfaces(); ++s)
      if (through(v, n, s)) {
        ++candidates;
        on += d[size_t(s)] <= tol;
        bent = bent && ds[size_t(s)] > 1e-6 * diag;
      }
    r.off += on < need;
    r.curved += candidates > 0 && bent;
  };
  for (mg::Index t = 0; t < m.num_triangles(); ++t)
    for (mg::Index id : so.triangle[size_t(t)]) examine(m.triangle(t).v.data(), 3, id, 1);
  for (mg::Index i = 0; i < m.num_segments(); ++i) examine(m.segment(i).v.data(), 2, so.segment[size_t(i)], 2);
  return r;
}

struct Example {
  const char* name;
  double h;
};

// The shipped examples at their listed h (README table, quality_bars_test).
void expect_valid_curved(const Example& e) {
  const std::string base = tmp(std::string(e.name) + "_o2").string();
  char h[32];
  std::snprintf(h, sizeof h, "%g", e.h);
  const Result r = mesher(kSrc + "examples/csg/" + e.name + ".geo -h " + h + " --order 2 -o " + base + ".msh --report " +
                          base + ".json");
  ASSERT_EQ(r.status, 0) << e.name << ": " << r.err;
  EXPECT_NE(r.err.find("pulled back to keep the Jacobian positive: "), std::string::npos) << r.err;
  const std::string rep = slurp(base + ".json");
  mg::SecondOrder so;
  const mg::Mesh m = mg::io::read_mesh(base + ".msh", &so);
  ASSERT_EQ(so.tet.size(), size_t(m.num_tets()));
  ASSERT_EQ(so.triangle.size(), size_t(m.num_triangles()));
  EXPECT_EQ(m.num_points() + so.num_nodes(), json_value(rep, "points") + json_value(rep, "mid_nodes"));

  const JacobianCheck jc = check_jacobians(m, so);
  std::printf("  %s h %g: %lld tets (%lld curved), %lld triangles; min det J / straight det: tets %.4f, "
              "triangles %.4f; corrected %g tets %g triangles (straightened %g, %g)\n",
              e.name, e.h, jc.tets, jc.curved_tets, jc.triangles, jc.min_tet, jc.min_triangle,
              json_value(rep, "corrected_tets"), json_value(rep, "corrected_triangles"),
              json_value(rep, "straightened_tets"), json_value(rep, "straightened_triangles"));
  EXPECT_GT(jc.min_tet, 0.0) << e.name;
  EXPECT_GT(jc.min_triangle, 0.0) << e.name;
  EXPECT_GT(json_value(rep, "min_jacobian_ratio"), 0.0) << e.name;

  const mg::csg::Geometry g = mg::csg::parse_file(kSrc + "examples/csg/" + e.name + ".geo");
  const OnGeometry og = check_on_geometry(g, m, so);
  const double pulled = json_value(rep, "pulled_back_nodes");
  ASSERT_GE(pulled, 0.0);
  EXPECT_LE(double(og.off), pulled) << e.name << ": mid nodes off their surfaces";
  EXPECT_EQ(json_value(rep, "projection_failures"), 0.0) << e.name;
  if (std::string(e.name) != "cube") {
    EXPECT_GT(jc.curved_tets, 0) << e.name;
    EXPECT_GT(og.curved, 0) << e.name << ": no mid node was off its chord";
  }
}

TEST(SecondOrder, CubeIsStraight) { expect_valid_curved({"cube", 2}); }
TEST(SecondOrder, CylinderPlanes) { expect_valid_curved({"cylinder_planes", 1}); }
TEST(SecondOrder, Cone) { expect_valid_curved({"cone", 2}); }
TEST(SecondOrder, TorusCut) { expect_valid_curved({"torus_cut", 1}); }
TEST(SecondOrder, TwoCylinders) { expect_valid_curved({"two_cylinders", 2}); }
TEST(SecondOrder, P1CylSphere) { expect_valid_curved({"p1_cylsphere", 25}); }
TEST(SecondOrder, P2Tool) { expect_valid_curved({"p2_tool", 20}); }
TEST(SecondOrder, EllipticCylinder) { expect_valid_curved({"elliptic_cylinder", 1}); }
TEST(SecondOrder, BallInBlock) { expect_valid_curved({"ball_in_block", 2}); }
TEST(SecondOrder, P3CubeSpheres) { expect_valid_curved({"p3_cubespheres", 8}); }
TEST(SecondOrder, NamedBlock) { expect_valid_curved({"named_block", 2.5}); }
TEST(SecondOrderSlow, Torus) { expect_valid_curved({"torus", 1}); }
TEST(SecondOrderSlow, Ellipsoid) { expect_valid_curved({"ellipsoid", 2}); }

TEST(SecondOrder, EveryShippedExampleIsTested) {
  // The list above must follow examples/csg (13 files).
  int n = 0;
  for (const auto& f : fs::directory_iterator(kSrc + "examples/csg")) n += f.path().extension() == ".geo";
  EXPECT_EQ(n, 13);
}

// (d) the ball of radius 5 at h 2: the curved volume, integrated here from
// the written file (det J is cubic: the 5-point degree-3 rule is exact).
double curved_volume(const mg::Mesh& m, const mg::SecondOrder& so) {
  double v = 0;
  const double w[5] = {-0.8, 0.45, 0.45, 0.45, 0.45};
  const std::array<double, 3> pts[5] = {
      {0.25, 0.25, 0.25}, {1.0 / 6, 1.0 / 6, 1.0 / 6}, {0.5, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 0.5, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 0.5}};
  for (mg::Index t = 0; t < m.num_tets(); ++t) {
    const auto x = mg::tet_nodes(m, so, t);
    for (int q = 0; q < 5; ++q)
      v += w[q] / 6 * dot(cross(derivative(x, pts[q], 0), derivative(x, pts[q], 1)), derivative(x, pts[q], 2));
  }
  return v;
}

fs::path ball_geo() {
  const fs::path p = tmp("ball.geo");
  std::ofstream(p) << "algebraic3d\nsolid s = sphere (0, 0, 0; 5);\ntlo s;\n";
  return p;
}

TEST(SecondOrder, BallVolumeErrorFallsByTwoOrdersOfMagnitude) {
  const double exact = 4.0 / 3 * M_PI * 125;
  const fs::path o1 = tmp("ball1.msh"), o2 = tmp("ball2.msh");
  ASSERT_EQ(mesher(ball_geo().string() + " -h 2 -q -o " + o1.string()).status, 0);
  ASSERT_EQ(mesher(ball_geo().string() + " -h 2 -q --order 2 -o " + o2.string()).status, 0);
  const mg::Mesh m1 = mg::io::read_mesh(o1.string());
  double v1 = 0;
  for (const mg::Tet& t : m1.tets()) v1 += mg::tet_volume(m1.point(t.v[0]), m1.point(t.v[1]), m1.point(t.v[2]), m1.point(t.v[3]));
  mg::SecondOrder so;
  const mg::Mesh m2 = mg::io::read_mesh(o2.string(), &so);
  EXPECT_EQ(m2.num_tets(), m1.num_tets());  // the same mesh, curved
  const double v2 = curved_volume(m2, so);
  const double e1 = std::abs(v1 - exact) / exact, e2 = std::abs(v2 - exact) / exact;
  std::printf("  ball R 5 h 2: %d tets; volume %.6f (order 1, error %.3e), %.6f (order 2, error %.3e), exact %.6f\n",
              m1.num_tets(), v1, e1, v2, e2, exact);
  EXPECT_LT(e2, e1 / 100);  // measured: 2.52e-2 against 7.98e-5 (316x)
}

// A plane geometry with a circular hole: mid nodes of the hole's segments
// on the circle, the area far closer to the exact one.
TEST(SecondOrder, PlaneMeshMidNodesLieOnTheCurves) {
  const fs::path f = tmp("hole2.msh"), rep = tmp("hole2.json");
  Result r = mesher(kSrc + "examples/in2d/square_hole.in2d --order 2 -o " + f.string() + " --report " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("curved area"), std::string::npos) << r.err;
  mg::SecondOrder so;
  const mg::Mesh m = mg::io::read_mesh(f.string(), &so);
  ASSERT_EQ(m.dim(), 2);
  ASSERT_EQ(so.segment.size(), size_t(m.num_segments()));
  const JacobianCheck jc = check_jacobians(m, so);
  EXPECT_GT(jc.min_triangle, 0.0);
  // The hole is the circle of radius 0.25 around (0.5, 0.5): every curved
  // segment's mid node lies on it, halfway between the segment's ends.
  long long on_circle = 0;
  for (mg::Index i = 0; i < m.num_segments(); ++i) {
    const V a = m.point(m.segment(i).v[0]), b = m.point(m.segment(i).v[1]);
    const V x = mg::node_position(m, so, so.segment[size_t(i)]);
    const V s = mg::straight_midpoint(m, so, so.segment[size_t(i)] - m.num_points());
    if (x == s) continue;  // a straight segment
    const double da = std::hypot(x[0] - a[0], x[1] - a[1]), db = std::hypot(x[0] - b[0], x[1] - b[1]);
    EXPECT_NEAR(da, db, 1e-9 * da);
    EXPECT_NEAR(std::hypot(x[0] - 0.5, x[1] - 0.5), 0.25, 1e-12) << "segment " << i;
    EXPECT_GT(0.25 - std::hypot(s[0] - 0.5, s[1] - 0.5), 1e-5) << "the chord's midpoint is inside the circle";
    ++on_circle;
  }
  const std::string json = slurp(rep.string());
  EXPECT_EQ(double(on_circle), json_value(json, "on_surface"));
  EXPECT_GT(on_circle, 8);
  // The area: 1 - pi / 16 (measured: +6.2e-3 straight, +1.2e-5 curved).
  const double exact = 1 - M_PI / 16;
  const double e1 = std::abs(json_value(json, "triangle_area") - exact) / exact;
  const double e2 = std::abs(json_value(json, "curved_measure") - exact) / exact;
  std::printf("  square_hole: area error order 1 %.3e, order 2 %.3e\n", e1, e2);
  EXPECT_GT(e1, 1e-3);
  EXPECT_LT(e2, e1 / 100);
}

// (c) -------------------------------------------------------------- peers

// Per file: "RESULT nodes tets triangles lines worst" with worst the largest
// distance of a mid node from its edge's midpoint over the edge's length,
// in the tool's own node order.
const char* kPeerScript = R"PY(
import sys
import numpy as np
tool = sys.argv[1]
# mid-node pairs per element kind, in each tool's order
VTK = {'tet': [(0,1),(1,2),(0,2),(0,3),(1,3),(2,3)], 'tri': [(0,1),(1,2),(0,2)], 'line': [(0,1)]}
GMSH = {'tet': [(0,1),(1,2),(0,2),(0,3),(2,3),(1,3)], 'tri': [(0,1),(1,2),(0,2)], 'line': [(0,1)]}
NETGEN = {'tet': [(0,1),(0,2),(0,3),(1,2),(1,3),(2,3)], 'tri': [(1,2),(0,2),(0,1)], 'line': [(0,1)]}
def worst(P, cells, pairs):
  if len(cells) == 0: return 0.0
  C = np.asarray(cells); n = C.shape[1] - len(pairs); w = 0.0
  for k, (a, b) in enumerate(pairs):
    A, B, M = P[C[:, a]], P[C[:, b]], P[C[:, n + k]]
    w = max(w, float((np.linalg.norm(M - (A + B) / 2, axis=1) / np.linalg.norm(B - A, axis=1)).max()))
  return w
for path in sys.argv[2:]:
  try:
    if tool == 'meshio':
      import meshio
      m = meshio.read(path); P = np.asarray(m.points, float)
      cells = {k: np.concatenate([c.data for c in m.cells if c.type == t]) if any(c.type == t for c in m.cells) else []
               for k, t in (('tet', 'tetra10'), ('tri', 'triangle6'), ('line', 'line3'))}
      order = VTK
    elif tool == 'netgen':
      from netgen.meshing import Mesh
      m = Mesh(); m.Load(path)
      P = np.array([list(p.p) + [0.0] * (3 - len(list(p.p))) for p in m.Points()])
      cells = {'tet': [[v.nr - 1 for v in e.points] for e in m.Elements3D()],
               'tri': [[v.nr - 1 for v in e.points] for e in m.Elements2D()], 'line': []}
      for k in ('tet', 'tri'):
        if any(len(c) != (10 if k == 'tet' else 6) for c in cells[k]): raise ValueError('not second order: ' + k)
      nlines = len(m.Elements1D())
      order = NETGEN
    else:
      import gmsh
      gmsh.initialize(); gmsh.option.setNumber('General.Terminal', 0)
      gmsh.open(path)
      tags, xyz, _ = gmsh.model.mesh.getNodes()
      index = {int(t): i for i, t in enumerate(tags)}
      P = np.asarray(xyz).reshape(-1, 3)
      cells = {'tet': [], 'tri': [], 'line': []}
      for typ, _, nodes in zip(*gmsh.model.mesh.getElements()):
        k = {11: 'tet', 9: 'tri', 8: 'line'}.get(int(typ))
        if k is None: raise ValueError('element type %d' % typ)
        nn = {11: 10, 9: 6, 8: 3}[int(typ)]
        cells[k] += [[index[int(t)] for t in nodes[i:i + nn]] for i in range(0, len(nodes), nn)]
      gmsh.finalize()
      order = GMSH
    w = max(worst(P, cells[k], order[k]) for k in ('tet', 'tri', 'line'))
    lines = nlines if tool == 'netgen' else len(cells['line'])
    print('RESULT', len(P), len(cells['tet']), len(cells['tri']), lines, repr(w), flush=True)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True)
)PY";

struct PeerResult {
  bool ok = false;
  long long nodes = -1, tets = -1, triangles = -1, lines = -1;
  double worst = 1e300;
  std::string error;
};

std::vector<PeerResult> load_with(peer::Tool t, const std::vector<std::string>& files) {
  const fs::path py = tmp("second_order_peer.py");
  { std::ofstream(py) << kPeerScript; }
  std::string cmd = "/usr/bin/python3 " + py.string() + " " + peer::name(t);
  for (const std::string& f : files) cmd += " '" + f + "'";
  const std::string log = peer::run_command(cmd + " 2>&1");
  std::vector<PeerResult> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    PeerResult p;
    if (line.rfind("RESULT ", 0) == 0) {
      std::istringstream r(line.substr(7));
      r >> p.nodes >> p.tets >> p.triangles >> p.lines >> p.worst;
      p.ok = static_cast<bool>(r);
    } else if (line.rfind("FAILED ", 0) == 0) {
      p.error = line.substr(7);
    } else {
      continue;
    }
    out.push_back(p);
  }
  if (out.size() != files.size()) ADD_FAILURE() << peer::name(t) << " printed: " << log;
  return out;
}

struct Expected {
  long long nodes, tets, triangles, lines;
};

void expect_peers_read(const std::string& input, const std::string& args, const std::string& stem, int dim) {
  const std::string base = tmp(stem).string();
  const std::vector<std::string> files = {base + ".msh", base + ".22.msh", base + ".vtu", base + ".vol", base + ".mesh"};
  Result r = mesher(input + " " + args + " -q --order 2 -o " + files[0] + " -o " + files[2] + " -o " + files[3] +
                    " -o " + files[4] + " --report " + base + ".json");
  ASSERT_EQ(r.status, 0) << r.err;
  r = mesher(input + " " + args + " -q --order 2 --msh-version 2.2 -o " + files[1]);
  ASSERT_EQ(r.status, 0) << r.err;
  mg::SecondOrder so;
  const mg::Mesh m = mg::io::read_mesh(files[0], &so);
  const Expected want{m.num_points() + so.num_nodes(), dim == 3 ? m.num_tets() : 0, m.num_triangles(),
                      m.num_segments()};
  ASSERT_GT(so.num_nodes(), 0);
  {
    const Result c = mesher("--check " + files[0]);
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.out.find("second order: " + std::to_string(so.num_nodes()) + " mid nodes"), std::string::npos) << c.out;
  }
  for (const std::string& other : {files[3], files[4]}) {
    // Our own readers of the .vol and the .mesh give the same curved
    // elements, and --check passes them.
    SCOPED_TRACE(other);
    mg::SecondOrder sv;
    const mg::Mesh mv = mg::io::read_mesh(other, &sv);
    ASSERT_EQ(mv.num_points(), m.num_points());
    ASSERT_EQ(sv.num_nodes(), so.num_nodes());
    ASSERT_EQ(mv.num_tets(), m.num_tets());
    ASSERT_EQ(mv.num_triangles(), m.num_triangles());
    ASSERT_EQ(sv.segment.size(), so.segment.size());
    for (mg::Index t = 0; t < m.num_tets(); ++t) ASSERT_EQ(mg::tet_nodes(mv, sv, t), mg::tet_nodes(m, so, t)) << t;
    // (.msh groups the triangles by face: compare them as sets)
    std::vector<std::array<mg::Vec3, 6>> a, b;
    for (mg::Index t = 0; t < m.num_triangles(); ++t) {
      a.push_back(mg::triangle_nodes(mv, sv, t));
      b.push_back(mg::triangle_nodes(m, so, t));
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
    const Result c = mesher("--check " + other);
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.out.find("second order: " + std::to_string(so.num_nodes()) + " mid nodes"), std::string::npos) << c.out;
  }
  for (const peer::Tool t : {peer::Tool::Gmsh, peer::Tool::Meshio, peer::Tool::Netgen}) {
    std::string why;
    // (Gmsh is driven through its Python module here: python3-gmsh)
    const bool gmsh_py = t != peer::Tool::Gmsh ||
                         std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") == 0;
    if (!gmsh_py) why = "python3-gmsh not installed (apt-get install python3-gmsh)";
    if (!gmsh_py || !peer::available(t, why)) {
      std::printf("  skipped %s: %s\n", peer::name(t), why.c_str());
      continue;
    }
    std::vector<std::string> mine;
    for (const std::string& f : files) {
      const bool reads = t == peer::Tool::Gmsh    ? peer::ends_with(f, ".msh") || peer::ends_with(f, ".mesh")
                         : t == peer::Tool::Netgen ? peer::ends_with(f, ".vol")
                                                   : peer::ends_with(f, ".msh") || peer::ends_with(f, ".vtu");
      if (reads) mine.push_back(f);
    }
    const std::vector<PeerResult> got = load_with(t, mine);
    for (size_t i = 0; i < got.size() && i < mine.size(); ++i) {
      const PeerResult& p = got[i];
      SCOPED_TRACE(std::string(peer::name(t)) + " " + mine[i]);
      ASSERT_TRUE(p.ok) << p.error;
      std::printf("  %s %s: %lld nodes, %lld tets, %lld triangles, %lld lines; worst mid-node offset %.4f of the edge\n",
                  peer::name(t), fs::path(mine[i]).filename().c_str(), p.nodes, p.tets, p.triangles, p.lines, p.worst);
      EXPECT_EQ(p.nodes, want.nodes);
      EXPECT_EQ(p.tets, want.tets);
      EXPECT_EQ(p.triangles, want.triangles);
      // The .vtu of a 3D mesh has no segments (as at order 1).
      if (!(peer::ends_with(mine[i], ".vtu") && dim == 3)) { EXPECT_EQ(p.lines, want.lines); }
      EXPECT_LT(p.worst, 0.2) << "a mid node far from its edge: the node order is wrong";
    }
  }
}

TEST(SecondOrder, PeersReadTheCsgFiles) {
  expect_peers_read(kSrc + "examples/csg/p1_cylsphere.geo", "-h 25", "p1_o2", 3);
}

TEST(SecondOrder, PeersReadThePlaneFiles) {
  expect_peers_read(kSrc + "examples/in2d/square_hole.in2d", "", "hole_o2", 2);
}

TEST(SecondOrder, PeersReadTheSurfaceStage) {
  expect_peers_read(kSrc + "examples/csg/p1_cylsphere.geo", "-h 25 --stage surface", "p1s_o2", 3);
}

// -------------------------------------------------------------- options

TEST(SecondOrder, OptionIsListedAndChecked) {
  Result r = mesher("--help");
  EXPECT_TRUE(std::regex_search(r.out, std::regex("--order N +[^\n]*(\n {20,}[^\n]*)*\\[1\\]"))) << r.out;
  r = mesher("x.geo --order 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("option '--order' needs an integer from 1 to 2, not '3'"), std::string::npos) << r.err;
  r = mesher(kSrc + "examples/csg/cube.geo -h 2 --order 2 --stage edges -o " + tmp("e.vtu").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--order 2 needs the surface or volume stage"), std::string::npos) << r.err;
}

TEST(SecondOrder, OrderOneIsTheDefaultAndUnchanged) {
  const std::string in = kSrc + "examples/csg/p3_cubespheres.geo -h 8 -q";
  const fs::path a = tmp("p3_default.msh"), b = tmp("p3_order1.msh"), c = tmp("p3_order2.msh");
  ASSERT_EQ(mesher(in + " -o " + a.string()).status, 0);
  ASSERT_EQ(mesher(in + " --order 1 -o " + b.string()).status, 0);
  ASSERT_EQ(mesher(in + " --order=2 -o " + c.string()).status, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
  // The same linear mesh under the curved one.
  const mg::Mesh ma = mg::io::read_mesh(a.string()), mc = mg::io::read_mesh(c.string());
  ASSERT_EQ(ma.num_points(), mc.num_points());
  ASSERT_EQ(ma.num_tets(), mc.num_tets());
  for (mg::Index i = 0; i < ma.num_points(); ++i) ASSERT_EQ(ma.point(i), mc.point(i)) << i;
}

}  // namespace

namespace {

// `mesher --check` of a second-order .msh tests the curved elements too: a
// mid node pushed through its tet makes the file invalid.
TEST(SecondOrder, CheckFindsAFoldedCurvedElement) {
  const mg::Mesh m = mg::samples::cube6();
  mg::SecondOrder so = mg::make_second_order(m);
  mg::io::WriteOptions wo;
  wo.second_order = &so;
  const fs::path good = tmp("cube_o2.msh"), bad = tmp("cube_o2_folded.msh");
  mg::io::write_mesh(m, good.string(), wo);
  Result r = mesher("--check " + good.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("second order: " + std::to_string(so.num_nodes()) + " mid nodes, min Jacobian ratio 1.0000"),
            std::string::npos)
      << r.out;
  // Move the first tet's first mid node to its opposite corner's far side.
  const auto x = mg::tet_nodes(m, so, 0);
  mg::Vec3& p = so.nodes[size_t(so.tet[0][0] - m.num_points())];
  for (int c = 0; c < 3; ++c) p[c] = x[2][c] + 2 * (x[2][c] - p[c]);
  mg::io::write_mesh(m, bad.string(), wo);
  r = mesher("--check " + bad.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("invalid mesh: a curved element has a Jacobian determinant ratio"), std::string::npos) << r.err;
}

}  // namespace
