#include "edges/edge_output.h"

#include <iomanip>

namespace mg::edges {

std::vector<int> vertex_kinds(const csg::SpecialPoints& sp) {
  std::vector<int> k(sp.vertices.size(), 0);
  auto rank = [](csg::SpecialPoint::Kind kind) {
    switch (kind) {
      case csg::SpecialPoint::Kind::Cross: return 1;
      case csg::SpecialPoint::Kind::Degenerate: return 2;
      case csg::SpecialPoint::Kind::Extremal: return 3;
      case csg::SpecialPoint::Kind::Apex: return 4;
    }
    return 0;
  };
  for (const auto& p : sp.points) {
    const int r = rank(p.kind);
    int& cur = k[static_cast<size_t>(p.vertex)];
    if (cur == 0 || r < cur) cur = r;
  }
  return k;
}

namespace {

// Point indices of each edge's points: its vertices, then new inner points.
struct Layout {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> ids;  // per edge
};

Layout layout(const std::vector<Vec3>& vertices, const std::vector<Edge>& edges) {
  Layout l;
  l.points = vertices;
  for (const Edge& e : edges) {
    std::vector<int> ids;
    ids.push_back(e.start);
    for (size_t i = 1; i + 1 < e.points.size(); ++i) {
      ids.push_back(static_cast<int>(l.points.size()));
      l.points.push_back(e.points[i]);
    }
    ids.push_back(e.end);
    l.ids.push_back(std::move(ids));
  }
  return l;
}

}  // namespace

void write_edges_vtu(std::ostream& os, const csg::SpecialPoints& sp, const std::vector<Edge>& edges) {
  const Layout l = layout(sp.vertices, edges);
  const std::vector<int> kinds = vertex_kinds(sp);
  size_t nseg = 0;
  for (const auto& ids : l.ids) nseg += ids.size() - 1;
  const size_t nv = sp.vertices.size(), ncell = nv + nseg;
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << l.points.size() << "\" NumberOfCells=\""
     << ncell << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : l.points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  os << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t v = 0; v < nv; ++v) os << v << "\n";
  for (const auto& ids : l.ids)
    for (size_t i = 0; i + 1 < ids.size(); ++i) os << ids[i] << " " << ids[i + 1] << "\n";
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  size_t off = 0;
  for (size_t v = 0; v < nv; ++v) os << ++off << "\n";
  for (size_t s = 0; s < nseg; ++s) os << (off += 2) << "\n";
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  // VTK_VERTEX = 1, VTK_LINE = 3.
  for (size_t v = 0; v < nv; ++v) os << "1\n";
  for (size_t s = 0; s < nseg; ++s) os << "3\n";
  os << "</DataArray>\n</Cells>\n<CellData Scalars=\"edge\">\n"
     << "<DataArray type=\"Int32\" Name=\"edge\" format=\"ascii\">\n";
  for (size_t v = 0; v < nv; ++v) os << "0\n";
  for (size_t e = 0; e < l.ids.size(); ++e)
    for (size_t i = 0; i + 1 < l.ids[e].size(); ++i) os << e + 1 << "\n";
  os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"point_kind\" format=\"ascii\">\n";
  for (size_t v = 0; v < nv; ++v) os << kinds[v] << "\n";
  for (size_t s = 0; s < nseg; ++s) os << "0\n";
  os << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

Mesh edges_to_mesh(const EdgeSet& es, const std::vector<int>& surface_bc) {
  const Layout l = layout(es.vertices, es.edges);
  Mesh m(3);
  for (const Vec3& p : l.points) m.add_point({p[0], p[1], p[2]});
  for (size_t e = 0; e < l.ids.size(); ++e) {
    const Edge& edge = es.edges[e];
    Index fd[2] = {-1, -1};
    for (size_t k = 0; k < 2 && k < edge.faces.size(); ++k) {
      const EdgeFace& f = edge.faces[k];
      FaceDescriptor d;
      d.surface = f.surface;
      const size_t si = static_cast<size_t>(f.surface);
      d.bc = si < surface_bc.size() && surface_bc[si] >= 0 ? surface_bc[si] : 0;
      d.domain_in = f.domain_in;
      d.domain_out = f.domain_out;
      fd[k] = m.find_or_add_face_descriptor(d);
    }
    for (size_t i = 0; i + 1 < l.ids[e].size(); ++i) {
      Segment s;
      s.v = {l.ids[e][i], l.ids[e][i + 1]};
      s.index = static_cast<int>(e) + 1;
      s.left = fd[0];
      s.right = fd[1];
      m.add_segment(s);
    }
  }
  return m;
}

}  // namespace mg::edges
