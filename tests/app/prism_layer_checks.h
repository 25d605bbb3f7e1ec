// Shared by the identify closesurfaces tests (closesurfaces_round_test.cpp,
// closesurfaces_offset_test.cpp): points as arrays, the linear wedge's
// exact volume, and running the mesher on a .geo with the written mesh
// read back and checked by `mesher --check`.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "io/read_mesh.h"
#include "mesh/mesh.h"
#include "run_mesher.h"

namespace layer_checks {

using namespace mesher_test;

const std::string kLang = std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/";

using P3 = std::array<double, 3>;

inline P3 pt(const mg::Mesh& m, mg::Index i) { return {m.point(i)[0], m.point(i)[1], m.point(i)[2]}; }
inline P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double det3(const P3& u, const P3& v, const P3& w) {
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}
inline double dist(const P3& a, const P3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }


inline double tet_volume(const mg::Mesh& m, const std::array<mg::Index, 4>& t) {
  const P3 a = pt(m, t[0]);
  return det3(sub(pt(m, t[1]), a), sub(pt(m, t[2]), a), sub(pt(m, t[3]), a)) / 6;
}

// The volume of the linear wedge x = (1 - z) sum l_i p_i + z sum l_i p_{i+3}
// (its sides bilinear, whatever split a reader takes): det J is linear in
// the triangle's coordinates and quadratic in z, so the centroid times the
// 2-point Gauss rule in z is exact.
inline double wedge_volume(const std::array<P3, 6>& p) {
  double v = 0;
  for (const double z : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}) {
    P3 a, b, c;
    for (int k = 0; k < 3; ++k) {
      a[size_t(k)] = (1 - z) * (p[1][size_t(k)] - p[0][size_t(k)]) + z * (p[4][size_t(k)] - p[3][size_t(k)]);
      b[size_t(k)] = (1 - z) * (p[2][size_t(k)] - p[0][size_t(k)]) + z * (p[5][size_t(k)] - p[3][size_t(k)]);
      c[size_t(k)] = 0;
      for (int i = 0; i < 3; ++i) c[size_t(k)] += (p[size_t(i + 3)][size_t(k)] - p[size_t(i)][size_t(k)]) / 3;
    }
    v += det3(a, b, c) / 4;
  }
  return v;
}

inline double wedge_volume(const mg::Mesh& m, const mg::Prism& pr) {
  std::array<P3, 6> p;
  for (int k = 0; k < 6; ++k) p[size_t(k)] = pt(m, pr.v[size_t(k)]);
  return wedge_volume(p);
}

struct Meshed {
  int status = -1;
  std::string err;
  mg::Mesh mesh;
};

inline Meshed run(const std::string& geo, const std::string& h, const std::string& extra, const std::string& name) {
  const fs::path vol = tmp(name + ".vol");
  const Result r = mesher(geo + " -h " + h + " -q -o " + vol.string() + " " + extra);
  Meshed out;
  out.status = r.status;
  out.err = r.err;
  if (r.status != 0) return out;
  out.mesh = mg::io::read_mesh(vol.string());
  const Result c = mesher("--check " + vol.string());
  EXPECT_EQ(c.status, 0) << "mesher --check " << vol << ":\n" << c.out << c.err;
  return out;
}

inline fs::path write_geo(const std::string& name, const std::string& text) {
  const fs::path p = tmp(name + ".geo");
  std::ofstream(p) << text;
  return p;
}

// The example with -reflevels=N (replacing the file's flag, if any).
inline fs::path with_reflevels(const std::string& example, int n) {
  std::ifstream in(kLang + example + ".geo");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(ss.str(), std::regex(" -reflevels=[0-9]"), "");
  text = std::regex_replace(text, std::regex("(identify closesurfaces inner outer)"),
                            "$1 -reflevels=" + std::to_string(n));
  return write_geo(example + "_ref" + std::to_string(n), text);
}


}  // namespace layer_checks
