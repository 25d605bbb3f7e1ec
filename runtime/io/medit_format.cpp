#include "io/medit_format.h"

#include <map>
#include <sstream>

#include "io/infer_domains.h"
#include "io/io_error.h"
#include "io/text_out.h"

namespace mg::io {

void write_medit(const Mesh& m, std::ostream& os, const SecondOrder* so) {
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
  const Index num_nodes = m.num_points() + (so ? so->num_nodes() : 0);
  o << "Vertices\n" << num_nodes << '\n';
  for (Index i = 0; i < num_nodes; ++i) {
    const Vec3& p = so ? node_position(m, *so, i) : m.point(i);
    o << p[0] << ' ' << p[1];
    if (!two_d) o << ' ' << p[2];
    o << " 0\n";
  }
  const char* p2 = so ? "P2" : "";
  if (m.num_segments() > 0) {
    o << "\nEdges" << p2 << '\n' << m.num_segments() << '\n';
    for (Index i = 0; i < m.num_segments(); ++i) {
      const Segment& s = m.segment(i);
      o << s.v[0] + 1 << ' ' << s.v[1] + 1 << ' ';
      if (so) o << so->segment[size_t(i)] + 1 << ' ';
      o << s.index << '\n';
    }
  }
  if (m.num_triangles() > 0) {
    o << "\nTriangles" << p2 << '\n' << m.num_triangles() << '\n';
    for (Index i = 0; i < m.num_triangles(); ++i) {
      const Triangle& t = m.triangle(i);
      int ref = two_d ? t.domain : (t.face >= 0 ? m.face_descriptor(t.face).bc : 0);
      o << t.v[0] + 1 << ' ' << t.v[1] + 1 << ' ' << t.v[2] + 1 << ' ';
      if (so)
        for (Index id : so->triangle[size_t(i)]) o << id + 1 << ' ';
      o << ref << '\n';
    }
  }
  if (!two_d && m.num_tets() > 0) {
    o << "\nTetrahedra" << p2 << '\n' << m.num_tets() << '\n';
    for (Index i = 0; i < m.num_tets(); ++i) {
      const Tet& t = m.tet(i);
      o << t.v[0] + 1 << ' ' << t.v[1] + 1 << ' ' << t.v[2] + 1 << ' ' << t.v[3] + 1 << ' ';
      if (so)
        for (Index id : so->tet[size_t(i)]) o << id + 1 << ' ';
      o << t.domain << '\n';
    }
  }
  // A prism layer (identify closesurfaces): in our (Gmsh's) vertex order.
  if (!two_d && m.num_quads() > 0) {
    if (so) throw IoError("second-order prisms and quads are not supported (split the prisms: --prisms split)");
    o << "\nQuadrilaterals\n" << m.num_quads() << '\n';
    for (const Quad& q : m.quads())
      o << q.v[0] + 1 << ' ' << q.v[1] + 1 << ' ' << q.v[2] + 1 << ' ' << q.v[3] + 1 << ' '
        << (q.face >= 0 ? m.face_descriptor(q.face).bc : 0) << '\n';
  }
  if (!two_d && m.num_prisms() > 0) {
    if (so) throw IoError("second-order prisms and quads are not supported (split the prisms: --prisms split)");
    o << "\nPrisms\n" << m.num_prisms() << '\n';
    for (const Prism& p : m.prisms()) {
      for (Index v : p.v) o << v + 1 << ' ';
      o << p.domain << '\n';
    }
  }
  o << "\nEnd\n";
}

namespace {

// A file of P2 elements, read with every vertex as a point: the corners
// become the mesh's points (in file order), the other vertices the mid
// nodes of *so (ids num_corners + k). mids: per element its mid vertices in
// our order (mesh/high_order.h), 0-based file indices.
Mesh split_p2(const Mesh& m, const std::vector<std::array<Index, 6>>& tet_mid,
              const std::vector<std::array<Index, 3>>& tri_mid, const std::vector<Index>& seg_mid, SecondOrder* so,
              TextReader& in) {
  const Index np = m.num_points();
  std::vector<char> corner(static_cast<size_t>(np), 0);
  for (const Tet& t : m.tets())
    for (Index v : t.v) corner[size_t(v)] = 1;
  for (const Triangle& t : m.triangles())
    for (Index v : t.v) corner[size_t(v)] = 1;
  for (const Segment& s : m.segments())
    for (Index v : s.v) corner[size_t(v)] = 1;
  std::vector<Index> id(static_cast<size_t>(np));
  Index nc = 0;
  for (Index i = 0; i < np; ++i)
    if (corner[size_t(i)]) id[size_t(i)] = nc++;
  Index next = nc;
  for (Index i = 0; i < np; ++i)
    if (!corner[size_t(i)]) id[size_t(i)] = next++;
  SecondOrder q2;
  q2.nodes.resize(size_t(np - nc));
  q2.ends.assign(q2.nodes.size(), {-1, -1});
  Mesh q(m.dim());
  for (Index i = 0; i < np; ++i)
    if (corner[size_t(i)]) q.add_point(m.point(i));
    else q2.nodes[size_t(id[size_t(i)] - nc)] = m.point(i);
  for (Index f = 0; f < m.num_face_descriptors(); ++f) q.add_face_descriptor(m.face_descriptor(f));
  auto mid = [&](Index v, Index a, Index b) {
    if (corner[size_t(v)]) in.fail("a P2 mid-edge vertex " + std::to_string(v + 1) + " that is also an element corner");
    q2.ends[size_t(id[size_t(v)] - nc)] = {a, b};
    return id[size_t(v)];
  };
  for (Index i = 0; i < m.num_tets(); ++i) {
    Tet t = m.tet(i);
    for (Index& v : t.v) v = id[size_t(v)];
    std::array<Index, 6> e{};
    for (int k = 0; k < 6; ++k)
      e[size_t(k)] = mid(tet_mid[size_t(i)][size_t(k)], t.v[size_t(kTetEdges[k][0])], t.v[size_t(kTetEdges[k][1])]);
    q.add_tet(t);
    q2.tet.push_back(e);
  }
  for (Index i = 0; i < m.num_triangles(); ++i) {
    Triangle t = m.triangle(i);
    for (Index& v : t.v) v = id[size_t(v)];
    std::array<Index, 3> e{};
    for (int k = 0; k < 3; ++k)
      e[size_t(k)] = mid(tri_mid[size_t(i)][size_t(k)], t.v[size_t(kTriangleEdges[k][0])],
                         t.v[size_t(kTriangleEdges[k][1])]);
    q.add_triangle(t);
    q2.triangle.push_back(e);
  }
  for (Index i = 0; i < m.num_segments(); ++i) {
    Segment s = m.segment(i);
    for (Index& v : s.v) v = id[size_t(v)];
    q2.segment.push_back(mid(seg_mid[size_t(i)], s.v[0], s.v[1]));
    q.add_segment(s);
  }
  if (so) *so = std::move(q2);
  return q;
}

}  // namespace

Mesh read_medit(TextReader& in, SecondOrder* so) {
  in.set_comment('#');
  in.keep_comments();
  in.expect("MeshVersionFormatted");
  long long ver = in.integer("format version");
  if (ver < 1 || ver > 2) in.fail("unsupported MeshVersionFormatted " + std::to_string(ver) + " (1 and 2 are read)");
  Mesh m(3);
  int dim = 3;
  bool seen_dim = false;
  std::map<int, Index> fd_of_ref;
  std::map<int, Index> quad_fd_of_ref;
  // P2 keywords (EdgesP2, TrianglesP2, TetrahedraP2): the mid vertices per
  // element, in our order, which is libMeshb's and the one Gmsh reads.
  bool p2 = false, p1 = false;
  std::vector<std::array<Index, 6>> tet_mid;
  std::vector<std::array<Index, 3>> tri_mid;
  std::vector<Index> seg_mid;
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
    } else if (kw == "Edges" || kw == "EdgesP2") {
      const bool q = kw == "EdgesP2";
      (q ? p2 : p1) = true;
      long long n = in.count("number of edges");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in);
        if (q) seg_mid.push_back(vertex(in));
        int ref = int(in.integer("edge reference"));
        m.add_segment({{a, b}, ref, dim == 3 ? -1 : 0, dim == 3 ? -1 : 0});
      }
    } else if (kw == "Triangles" || kw == "TrianglesP2") {
      const bool q = kw == "TrianglesP2";
      (q ? p2 : p1) = true;
      long long n = in.count("number of triangles");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in), c = vertex(in);
        if (q) tri_mid.push_back({vertex(in), vertex(in), vertex(in)});
        int ref = int(in.integer("triangle reference"));
        if (dim == 2) {
          m.add_triangle({{a, b, c}, -1, ref});
        } else {
          auto f = fd_of_ref.find(ref);
          if (f == fd_of_ref.end()) f = fd_of_ref.emplace(ref, m.add_face_descriptor({std::max(ref - 1, 0), ref, 0, 0})).first;
          m.add_triangle({{a, b, c}, f->second, 0});
        }
      }
    } else if (kw == "Tetrahedra" || kw == "TetrahedraP2") {
      const bool q = kw == "TetrahedraP2";
      (q ? p2 : p1) = true;
      if (dim != 3) in.fail("'" + std::string(kw) + "' in a 2D mesh");
      long long n = in.count("number of tetrahedra");
      for (long long i = 0; i < n; ++i) {
        Index a = vertex(in), b = vertex(in), c = vertex(in), d = vertex(in);
        if (q) {
          std::array<Index, 6> e{};
          for (Index& k : e) k = vertex(in);
          tet_mid.push_back(e);
        }
        int ref = int(in.integer("tetrahedron reference"));
        m.add_tet({{a, b, c, d}, ref});
      }
    } else if (kw == "Quadrilaterals" || kw == "Prisms") {
      // A prism layer (identify closesurfaces), in our vertex order; each
      // quad reference its own descriptor (its sides from the prisms).
      if (dim != 3) in.fail("'" + std::string(kw) + "' in a 2D mesh");
      p1 = true;
      const bool quad = kw == "Quadrilaterals";
      long long n = in.count(quad ? "number of quadrilaterals" : "number of prisms");
      for (long long i = 0; i < n; ++i) {
        std::array<Index, 6> v{};
        for (int k = 0; k < (quad ? 4 : 6); ++k) v[size_t(k)] = vertex(in);
        int ref = int(in.integer(quad ? "quadrilateral reference" : "prism reference"));
        if (quad) {
          auto f = quad_fd_of_ref.find(ref);
          if (f == quad_fd_of_ref.end())
            f = quad_fd_of_ref.emplace(ref, m.add_face_descriptor({std::max(ref - 1, 0), ref, 0, 0})).first;
          m.add_quad({{v[0], v[1], v[2], v[3]}, f->second});
        } else {
          m.add_prism({v, ref});
        }
      }
    } else if (kw == "Corners" || kw == "RequiredVertices" || kw == "Ridges" || kw == "RequiredEdges") {
      long long n = in.count("number of entries");
      for (long long i = 0; i < n; ++i) in.integer("index");
    } else {
      in.fail("unsupported Medit keyword '" + std::string(kw) + "'");
    }
  }
  if (p2) {
    if (p1) in.fail("P1 and P2 elements in one file");
    m = split_p2(m, tet_mid, tri_mid, seg_mid, so, in);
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
