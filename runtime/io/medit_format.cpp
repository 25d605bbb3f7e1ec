#include "io/medit_format.h"

#include <map>
#include <sstream>

#include "io/infer_domains.h"
#include "io/text_out.h"

namespace mg::io {

void write_medit(const Mesh& m, std::ostream& os) {
  TextOut o(os);
  const bool two_d = m.dim() == 2;
  o << "MeshVersionFormatted 2\n\nDimension " << m.dim() << "\n\n";
  // Medit has numbers only (tets: domain, triangles: bc; in 2D triangles:
  // domain, edges: bc): the names go into comments, "# name DIM REF NAME"
  // with DIM as in Gmsh's physical names. Gmsh and meshio skip comments;
  // our reader reads them back.
  if (!m.domain_names.empty() || !m.bc_names.empty()) {
    o << "# names of the references: name dimension reference name\n";
    auto one_line = [](std::string s) {
      for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
      return s;
    };
    for (const auto& [k, name] : m.domain_names) o << "# name " << m.dim() << ' ' << k << ' ' << one_line(name) << '\n';
    for (const auto& [k, name] : m.bc_names) o << "# name " << m.dim() - 1 << ' ' << k << ' ' << one_line(name) << '\n';
    o << '\n';
  }
  o << "Vertices\n" << m.num_points() << '\n';
  for (const Vec3& p : m.points()) {
    o << p[0] << ' ' << p[1];
    if (!two_d) o << ' ' << p[2];
    o << " 0\n";
  }
  if (m.num_segments() > 0) {
    o << "\nEdges\n" << m.num_segments() << '\n';
    for (const Segment& s : m.segments()) o << s.v[0] + 1 << ' ' << s.v[1] + 1 << ' ' << s.index << '\n';
  }
  if (m.num_triangles() > 0) {
    o << "\nTriangles\n" << m.num_triangles() << '\n';
    for (const Triangle& t : m.triangles()) {
      int ref = two_d ? t.domain : (t.face >= 0 ? m.face_descriptor(t.face).bc : 0);
      o << t.v[0] + 1 << ' ' << t.v[1] + 1 << ' ' << t.v[2] + 1 << ' ' << ref << '\n';
    }
  }
  if (!two_d && m.num_tets() > 0) {
    o << "\nTetrahedra\n" << m.num_tets() << '\n';
    for (const Tet& t : m.tets())
      o << t.v[0] + 1 << ' ' << t.v[1] + 1 << ' ' << t.v[2] + 1 << ' ' << t.v[3] + 1 << ' ' << t.domain << '\n';
  }
  o << "\nEnd\n";
}

Mesh read_medit(TextReader& in) {
  in.set_comment('#');
  in.keep_comments();
  in.expect("MeshVersionFormatted");
  long long ver = in.integer("format version");
  if (ver < 1 || ver > 2) in.fail("unsupported MeshVersionFormatted " + std::to_string(ver) + " (1 and 2 are read)");
  Mesh m(3);
  int dim = 3;
  bool seen_dim = false;
  std::map<int, Index> fd_of_ref;
  auto vertex = [&](TextReader& r) {
    long long v = r.integer("vertex number");
    if (v < 1 || v > m.num_points())
      r.fail("vertex number " + std::to_string(v) + " out of range 1.." + std::to_string(m.num_points()));
    return Index(v - 1);
  };
  while (true) {
    std::string_view kw = in.next();
    if (kw.empty() || kw == "End") break;
    if (kw == "Dimension") {
      dim = int(in.integer("dimension"));
      if (dim != 2 && dim != 3) in.fail("Dimension must be 2 or 3, found " + std::to_string(dim));
      m.set_dim(dim);
      seen_dim = true;
    } else if (kw == "Vertices") {
      if (!seen_dim) in.fail("'Vertices' before 'Dimension'");
      long long n = in.count("number of vertices");
      for (long long i = 0; i < n; ++i) {
        Vec3 p{0, 0, 0};
        for (int k = 0; k < dim; ++k) p[size_t(k)] = in.real("coordinate");
        in.integer("vertex reference");
        m.add_point(p);
      }
    } else if (kw == "Edges") {
      long long n = in.count("number of edges");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in);
        int ref = int(in.integer("edge reference"));
        m.add_segment({{a, b}, ref, dim == 3 ? -1 : 0, dim == 3 ? -1 : 0});
      }
    } else if (kw == "Triangles") {
      long long n = in.count("number of triangles");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in), c = vertex(in);
        int ref = int(in.integer("triangle reference"));
        if (dim == 2) {
          m.add_triangle({{a, b, c}, -1, ref});
        } else {
          auto f = fd_of_ref.find(ref);
          if (f == fd_of_ref.end()) f = fd_of_ref.emplace(ref, m.add_face_descriptor({std::max(ref - 1, 0), ref, 0, 0})).first;
          m.add_triangle({{a, b, c}, f->second, 0});
        }
      }
    } else if (kw == "Tetrahedra") {
      if (dim != 3) in.fail("'Tetrahedra' in a 2D mesh");
      long long n = in.count("number of tetrahedra");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in), c = vertex(in), d = vertex(in);
        int ref = int(in.integer("tetrahedron reference"));
        m.add_tet({{a, b, c, d}, ref});
      }
    } else if (kw == "Corners" || kw == "RequiredVertices" || kw == "Ridges" || kw == "RequiredEdges") {
      long long n = in.count("number of entries");
      for (long long i = 0; i < n; ++i) in.integer("index");
    } else {
      in.fail("unsupported Medit keyword '" + std::string(kw) + "'");
    }
  }
  if (dim == 3) infer_face_domains(m);
  else infer_segment_domains(m);
  for (const std::string& c : in.comments()) {  // " name DIM REF NAME" (see the writer)
    std::istringstream line(c);
    std::string word, name;
    int d = 0, ref = 0;
    if (!(line >> word >> d >> ref) || word != "name" || !std::getline(line >> std::ws, name)) continue;
    if (d == dim) m.domain_names[ref] = name;
    else if (d == dim - 1) m.bc_names[ref] = name;
  }
  return m;
}

}  // namespace mg::io
