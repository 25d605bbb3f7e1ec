#include "io/vtu_format.h"

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "io/io_error.h"
#include "io/text_out.h"
#include "mesh/element_quality.h"

namespace mg::io {
namespace {

constexpr std::uint8_t kLine = 3, kTriangle = 5, kQuad = 9, kTetra = 10, kWedge = 13;
constexpr std::uint8_t kQuadraticEdge = 21, kQuadraticTriangle = 22, kQuadraticTetra = 24;

struct Cells {
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  std::vector<std::int32_t> domain, bc, surface;
  std::vector<double> quality;
  // mid: the element's mid nodes (nmid of them) after its n corners.
  void add(std::uint8_t type, const Index* v, int n, int dom, int b, double q, const Index* mid = nullptr,
           int nmid = 0, int surf = 0) {
    for (int k = 0; k < n; ++k) connectivity.push_back(v[k]);
    for (int k = 0; k < nmid; ++k) connectivity.push_back(mid[k]);
    offsets.push_back(std::int64_t(connectivity.size()));
    types.push_back(type);
    domain.push_back(dom);
    bc.push_back(b);
    surface.push_back(surf);
    quality.push_back(q);
  }
};

Cells collect(const Mesh& m, const SecondOrder* so) {
  if (so && (m.num_prisms() > 0 || m.num_quads() > 0))
    throw IoError("second-order prisms and quads are not supported (split the prisms: --prisms split)");
  Cells c;
  const std::uint8_t tet = so ? kQuadraticTetra : kTetra, tri = so ? kQuadraticTriangle : kTriangle,
                     line = so ? kQuadraticEdge : kLine;
  const int ntet = so ? 6 : 0, ntri = so ? 3 : 0, nline = so ? 1 : 0;
  auto tet_mid = [&](Index i) { return so ? so->tet[size_t(i)].data() : nullptr; };
  auto tri_mid = [&](Index i) { return so ? so->triangle[size_t(i)].data() : nullptr; };
  if (m.dim() == 3) {
    for (Index i = 0; i < m.num_tets(); ++i)
      c.add(tet, m.tet(i).v.data(), 4, m.tet(i).domain, 0, tet_quality(m, i), tet_mid(i), ntet);
    for (Index i = 0; i < m.num_triangles(); ++i) {
      const Triangle& t = m.triangle(i);
      FaceDescriptor fd = t.face >= 0 ? m.face_descriptor(t.face) : FaceDescriptor{};
      c.add(tri, t.v.data(), 3, fd.domain_in, fd.bc, triangle_quality(m, i), tri_mid(i), ntri, fd.surface + 1);
    }
    // A prism layer (identify closesurfaces). VTK's wedge has its first
    // triangle's normal away from the second (the VTK manual; Gmsh writes
    // its prisms to VTK as 0 2 1 3 5 4): ours turned. Quality: the
    // prism's (mesh/element_quality.h).
    for (Index i = 0; i < m.num_prisms(); ++i) {
      const Prism& p = m.prism(i);
      const Index v[6] = {p.v[0], p.v[2], p.v[1], p.v[3], p.v[5], p.v[4]};
      c.add(kWedge, v, 6, p.domain, 0, prism_quality(m, i));
    }
    for (const Quad& q : m.quads()) {
      FaceDescriptor fd = q.face >= 0 ? m.face_descriptor(q.face) : FaceDescriptor{};
      c.add(kQuad, q.v.data(), 4, fd.domain_in, fd.bc, 1.0, nullptr, 0, fd.surface + 1);
    }
  } else {
    for (Index i = 0; i < m.num_triangles(); ++i)
      c.add(tri, m.triangle(i).v.data(), 3, m.triangle(i).domain, 0, triangle_quality(m, i), tri_mid(i), ntri);
    for (Index i = 0; i < m.num_segments(); ++i) {
      const Segment& s = m.segment(i);
      c.add(line, s.v.data(), 2, s.left, s.index, 1.0, so ? &so->segment[size_t(i)] : nullptr, nline);
    }
  }
  return c;
}

// Binary appended data: each array is a UInt64 byte count and the raw bytes.
class Appended {
 public:
  template <class T>
  std::size_t add(const std::vector<T>& a) {
    std::size_t offset = data_.size();
    std::uint64_t bytes = a.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    append(a.data(), bytes);
    return offset;
  }
  const std::string& data() const { return data_; }

 private:
  void append(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

template <class T>
void ascii_array(TextOut& o, const std::vector<T>& a, int per_line) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if constexpr (sizeof(T) == 1) o << int(a[i]);
    else o << a[i];
    o << ((i + 1) % std::size_t(per_line) == 0 || i + 1 == a.size() ? '\n' : ' ');
  }
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

// The names as field data: one Int32 array per name holding (number,
// dimension) pairs -- meshio's field_data convention (as it reads Gmsh's
// physical names), so meshio and ParaView show them; a name used by several
// numbers holds several pairs.
void write_names(const Mesh& m, TextOut& o) {
  std::map<std::string, std::vector<int>> pairs;
  for (const auto& [k, name] : m.domain_names) pairs[name].insert(pairs[name].end(), {k, m.dim()});
  for (const auto& [k, name] : m.bc_names) pairs[name].insert(pairs[name].end(), {k, m.dim() - 1});
  if (pairs.empty()) return;
  o << "<FieldData>\n";
  for (const auto& [name, v] : pairs) {
    o << "<DataArray type=\"Int32\" Name=\"" << xml_escaped(name) << "\" NumberOfTuples=\""
      << static_cast<long long>(v.size()) << "\" format=\"ascii\">\n";
    ascii_array(o, v, 24);
    o << "</DataArray>\n";
  }
  o << "</FieldData>\n";
}

}  // namespace

void write_vtu(const Mesh& m, std::ostream& os, bool binary, const SecondOrder* so) {
  Cells c = collect(m, so);
  std::vector<double> xyz;
  const Index num_nodes = m.num_points() + (so ? so->num_nodes() : 0);
  xyz.reserve(3 * std::size_t(num_nodes));
  for (const Vec3& p : m.points()) xyz.insert(xyz.end(), p.begin(), p.end());
  if (so)
    for (const Vec3& p : so->nodes) xyz.insert(xyz.end(), p.begin(), p.end());

  TextOut o(os);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  write_names(m, o);
  o << "<Piece NumberOfPoints=\"" << num_nodes << "\" NumberOfCells=\""
    << static_cast<long long>(c.types.size()) << "\">\n";
  struct Arr { const char* type; const char* name; int comps; };
  Appended app;
  auto open = [&](Arr a, std::size_t offset) {
    o << "<DataArray type=\"" << a.type << "\"";
    if (a.name[0]) o << " Name=\"" << a.name << "\"";
    if (a.comps > 1) o << " NumberOfComponents=\"" << a.comps << "\"";
    if (binary) o << " format=\"appended\" offset=\"" << static_cast<unsigned long long>(offset) << "\"/>\n";
    else o << " format=\"ascii\">\n";
  };
  auto array = [&](Arr a, const auto& v, int per_line) {
    std::size_t off = binary ? app.add(v) : 0;
    open(a, off);
    if (!binary) {
      ascii_array(o, v, per_line);
      o << "</DataArray>\n";
    }
  };
  o << "<Points>\n";
  array({"Float64", "Points", 3}, xyz, 3);
  o << "</Points>\n<Cells>\n";
  array({"Int64", "connectivity", 1}, c.connectivity, 12);
  array({"Int64", "offsets", 1}, c.offsets, 12);
  array({"UInt8", "types", 1}, c.types, 24);
  o << "</Cells>\n<CellData Scalars=\"quality\">\n";
  array({"Int32", "domain", 1}, c.domain, 24);
  array({"Int32", "bc", 1}, c.bc, 24);
  if (m.dim() == 3) array({"Int32", "surface", 1}, c.surface, 24);  // 1-based, 0: a tet
  array({"Float64", "quality", 1}, c.quality, 6);
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  if (binary) {
    o << "<AppendedData encoding=\"raw\">\n_";
    o << std::string_view(app.data());
    o << "\n</AppendedData>\n";
  }
  o << "</VTKFile>\n";
}

}  // namespace mg::io
