// Entities and physical groups we write (Gmsh numbers physical groups per
// dimension, so domain 1 and bc 1 do not clash):
//   3D: volume k   = domain k, physical group k (the domain's name);
//       surface f+1 = face descriptor f, physical group = its bc number
//                    (read back as a descriptor on surface f: Gmsh has no
//                    place for the CSG surface number, so a round trip keeps
//                    the descriptors, their bc numbers and sides);
//       curve e+1  = the segments with edge number e (0-based), physical
//                    group e+1 ("edge<e+1>"): meshio needs a physical tag on
//                    every entity once any has one.
//   2D: surface k  = domain k, physical group k;
//       curve b    = the segments with bc number b, physical group b.
// All nodes are put in one block on the first entity of the top dimension.
// 4.1: identify periodic as $Periodic after $Elements (write_periodic); not
// in 2.2, whose $Periodic Gmsh 4.8 reads without linking the faces.
// Gmsh orders tets and triangles as we do (positive volume, right-hand normal).
#include "io/msh_format.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "io/infer_domains.h"
#include "io/io_error.h"
#include "io/text_out.h"

namespace mg::io {
namespace {

struct Entity {
  int tag = 0;
  int physical = 0;                // 0: none
  std::vector<Index> elements;     // indices into tets / triangles / segments
  std::vector<Index> mixed;        // indices into prisms / quads (identify closesurfaces)
  std::vector<int> bounding;       // 4.1 bounding entities (signed tags)
};

struct Layout {
  int top = 3;
  std::map<int, Entity> curves, surfaces, volumes;
};

Layout make_layout(const Mesh& m) {
  Layout L;
  L.top = m.dim();
  if (m.dim() == 3) {
    for (Index i = 0; i < m.num_tets(); ++i) {
      Entity& e = L.volumes[m.tet(i).domain];
      e.tag = e.physical = m.tet(i).domain;
      e.elements.push_back(i);
    }
    for (Index i = 0; i < m.num_triangles(); ++i) {
      Index f = m.triangle(i).face;
      Entity& e = L.surfaces[f + 1];
      e.tag = f + 1;
      e.physical = f >= 0 ? m.face_descriptor(f).bc : 0;
      e.elements.push_back(i);
    }
    // A prism layer: prisms (type 6) and quads (type 3) in blocks of their own.
    for (Index i = 0; i < m.num_prisms(); ++i) {
      Entity& e = L.volumes[m.prism(i).domain];
      e.tag = e.physical = m.prism(i).domain;
      e.mixed.push_back(i);
    }
    for (Index i = 0; i < m.num_quads(); ++i) {
      Index f = m.quad(i).face;
      Entity& e = L.surfaces[f + 1];
      e.tag = f + 1;
      e.physical = f >= 0 ? m.face_descriptor(f).bc : 0;
      e.mixed.push_back(i);
    }
    // Domains without tets too (a surface mesh): their volume entities carry
    // the sides of each face in the signed bounding-surface lists.
    for (Index f = 0; f < m.num_face_descriptors(); ++f)
      for (int d : {m.face_descriptor(f).domain_in, m.face_descriptor(f).domain_out})
        if (d > 0) L.volumes[d].tag = L.volumes[d].physical = d;
    for (auto& [tag, s] : L.surfaces) {
      if (tag <= 0) continue;
      const FaceDescriptor& fd = m.face_descriptor(tag - 1);
      if (fd.domain_in == fd.domain_out) continue;  // a sheet: embedded, bounding nothing
      if (L.volumes.count(fd.domain_in)) L.volumes[fd.domain_in].bounding.push_back(tag);
      if (L.volumes.count(fd.domain_out)) L.volumes[fd.domain_out].bounding.push_back(-tag);
    }
    for (Index i = 0; i < m.num_segments(); ++i) {
      Entity& e = L.curves[m.segment(i).index];
      e.tag = e.physical = m.segment(i).index + 1;
      e.elements.push_back(i);
    }
  } else {
    for (Index i = 0; i < m.num_triangles(); ++i) {
      Entity& e = L.surfaces[m.triangle(i).domain];
      e.tag = e.physical = m.triangle(i).domain;
      e.elements.push_back(i);
    }
    for (Index i = 0; i < m.num_segments(); ++i) {
      Entity& e = L.curves[m.segment(i).index];
      e.tag = e.physical = m.segment(i).index;
      e.elements.push_back(i);
    }
  }
  return L;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? '\'' : c;
  return q + "\"";
}

// (dim, physical tag) -> name, for every physical group in use.
std::map<std::pair<int, int>, std::string> physical_names(const Mesh& m, const Layout& L) {
  std::map<std::pair<int, int>, std::string> out;
  auto add = [&](int dim, int tag, const std::map<int, std::string>& names, const char* prefix) {
    if (tag <= 0) return;
    auto it = names.find(tag);
    out[{dim, tag}] = it != names.end() ? it->second : prefix + std::to_string(tag);
  };
  const std::map<int, Entity>& domains = L.top == 3 ? L.volumes : L.surfaces;
  for (const auto& [t, e] : domains) add(L.top, e.physical, m.domain_names, "domain");
  if (m.dim() == 3) {
    for (const auto& [t, e] : L.surfaces) add(2, e.physical, m.bc_names, "bc");
    for (const auto& [t, e] : L.curves) add(1, e.physical, {}, "edge");
  } else
    for (const auto& [t, e] : L.curves) add(1, e.physical, m.bc_names, "bc");
  return out;
}

template <class GetVerts, class Position, class GetMixed>
void bbox_of(const Entity& e, GetVerts verts, Position position, TextOut& o, GetMixed mixed_verts) {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool first = true;
  std::vector<Index> all;
  for (Index i : e.elements)
    for (Index v : verts(i)) all.push_back(v);
  for (Index i : e.mixed)
    for (Index v : mixed_verts(i)) all.push_back(v);
  for (Index v : all) {
      const Vec3& p = position(v);
      for (int k = 0; k < 3; ++k) {
        lo[k] = first ? p[k] : std::min(lo[k], p[k]);
        hi[k] = first ? p[k] : std::max(hi[k], p[k]);
      }
      first = false;
    }
  o << lo[0] << ' ' << lo[1] << ' ' << lo[2] << ' ' << hi[0] << ' ' << hi[1] << ' ' << hi[2];
}

// identify periodic (Mesh::identifications) as Gmsh's $Periodic section:
// per identification and face whose triangles are images of another face's
// (slave = the image, surface entity fd + 1; master = the source), the
// affine map master -> slave (row-major 4x4) and every identified node pair
// "slave master".
void write_periodic(const Mesh& m, TextOut& o) {
  if (m.identifications.empty() || m.dim() != 3) return;
  struct Link {
    int slave, master, number;
  };
  std::vector<Link> links;
  std::map<std::array<Index, 3>, Index> face_of;  // sorted corners -> face descriptor
  for (const Triangle& t : m.triangles()) {
    std::array<Index, 3> k = t.v;
    std::sort(k.begin(), k.end());
    face_of.emplace(k, t.face);
  }
  std::map<int, std::unordered_map<Index, Index>> image;  // number -> (a -> b)
  // Periodic ones only (type 2): close edges (4) pair points, not faces.
  for (const Mesh::Identification& id : m.identifications) {
    const size_t k = static_cast<size_t>(id.number - 1);
    if (k < m.identification_types.size() && m.identification_types[k] != 2) continue;
    image[id.number][id.a] = id.b;
  }
  for (const auto& [number, map] : image) {
    std::set<std::pair<int, int>> seen;
    for (const Triangle& t : m.triangles()) {
      std::array<Index, 3> k{};
      bool all = true;
      for (int j = 0; j < 3 && all; ++j) {
        auto it = map.find(t.v[j]);
        all = it != map.end();
        if (all) k[j] = it->second;
      }
      if (!all) continue;
      std::sort(k.begin(), k.end());
      auto f = face_of.find(k);
      if (f != face_of.end() && f->second != t.face && seen.insert({f->second, t.face}).second)
        links.push_back({f->second, t.face, number});
    }
  }
  if (links.empty()) return;
  o << "$Periodic\n" << static_cast<long long>(links.size()) << '\n';
  for (const Link& l : links) {
    o << "2 " << l.slave + 1 << ' ' << l.master + 1 << '\n';
    const size_t k = static_cast<size_t>(l.number - 1);
    if (k < m.identification_maps.size()) {
      o << 16;
      for (double v : m.identification_maps[k]) o << ' ' << v;
      o << '\n';
    } else {
      o << "0\n";
    }
    const std::unordered_map<Index, Index>& map = image[l.number];
    std::vector<std::pair<Index, Index>> pairs(map.begin(), map.end());
    std::sort(pairs.begin(), pairs.end());
    o << static_cast<long long>(pairs.size()) << '\n';
    for (const auto& [a, b] : pairs) o << b + 1 << ' ' << a + 1 << '\n';
  }
  o << "$EndPeriodic\n";
}

void write_entity_line(TextOut& o, const Entity& e) {
  o << ' ' << (e.physical > 0 ? 1 : 0);
  if (e.physical > 0) o << ' ' << e.physical;
}

}  // namespace

void write_msh(const Mesh& m, std::ostream& os, MshVersion version, const SecondOrder* so) {
  TextOut o(os);
  Layout L = make_layout(m);
  // Second order: the corners, then the mid nodes in Gmsh's order (line 3:
  // the middle; triangle 6: 01 12 20; tetrahedron 10: 01 12 20 03 23 13, the
  // last two swapped against ours).
  auto tri_verts = [&](Index i) {
    std::vector<Index> v(m.triangle(i).v.begin(), m.triangle(i).v.end());
    if (so) v.insert(v.end(), so->triangle[size_t(i)].begin(), so->triangle[size_t(i)].end());
    return v;
  };
  auto tet_verts = [&](Index i) {
    std::vector<Index> v(m.tet(i).v.begin(), m.tet(i).v.end());
    if (so) {
      const auto& e = so->tet[size_t(i)];
      v.insert(v.end(), {e[0], e[1], e[2], e[3], e[5], e[4]});
    }
    return v;
  };
  if (so && (m.num_prisms() > 0 || m.num_quads() > 0))
    throw IoError("second-order prisms and quads are not supported (split the prisms: --prisms split)");
  auto prism_verts = [&](Index i) { return std::vector<Index>(m.prism(i).v.begin(), m.prism(i).v.end()); };
  auto quad_verts = [&](Index i) { return std::vector<Index>(m.quad(i).v.begin(), m.quad(i).v.end()); };
  auto no_verts = [](Index) { return std::vector<Index>(); };
  auto seg_verts = [&](Index i) {
    std::vector<Index> v(m.segment(i).v.begin(), m.segment(i).v.end());
    if (so) v.push_back(so->segment[size_t(i)]);
    return v;
  };
  const int line_type = so ? 8 : 1, tri_type = so ? 9 : 2, tet_type = so ? 11 : 4;
  auto position = [&](Index id) -> const Vec3& { return so ? node_position(m, *so, id) : m.point(id); };
  const Index num_nodes = m.num_points() + (so ? so->num_nodes() : 0);

  o << "$MeshFormat\n" << (version == MshVersion::V41 ? "4.1" : "2.2") << " 0 8\n$EndMeshFormat\n";
  auto names = physical_names(m, L);
  if (!names.empty()) {
    o << "$PhysicalNames\n" << static_cast<long long>(names.size()) << '\n';
    for (const auto& [k, name] : names) o << k.first << ' ' << k.second << ' ' << quoted(name) << '\n';
    o << "$EndPhysicalNames\n";
  }
  const long long nelem = (m.dim() == 3 ? m.num_tets() + m.num_prisms() + m.num_quads() : 0) + m.num_triangles() +
                          m.num_segments();

  if (version == MshVersion::V22) {
    o << "$Nodes\n" << num_nodes << '\n';
    for (Index i = 0; i < num_nodes; ++i) {
      const Vec3& p = position(i);
      o << i + 1 << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
    o << "$EndNodes\n$Elements\n" << nelem << '\n';
    long long id = 1;
    auto block = [&](const std::map<int, Entity>& ents, int type, auto verts) {
      for (const auto& [t, e] : ents)
        for (Index i : e.elements) {
          o << id++ << ' ' << type << " 2 " << e.physical << ' ' << std::max(e.tag, 0);
          for (Index v : verts(i)) o << ' ' << v + 1;
          o << '\n';
        }
    };
    auto mixed_block = [&](const std::map<int, Entity>& ents, int type, auto verts) {
      for (const auto& [t, e] : ents)
        for (Index i : e.mixed) {
          o << id++ << ' ' << type << " 2 " << e.physical << ' ' << std::max(e.tag, 0);
          for (Index v : verts(i)) o << ' ' << v + 1;
          o << '\n';
        }
    };
    block(L.curves, line_type, seg_verts);
    block(L.surfaces, tri_type, tri_verts);
    if (m.dim() == 3) {
      mixed_block(L.surfaces, 3, quad_verts);
      block(L.volumes, tet_type, tet_verts);
      mixed_block(L.volumes, 6, prism_verts);
    }
    o << "$EndElements\n";
    return;
  }

  // 4.1: entities, then nodes and elements in blocks per entity.
  o << "$Entities\n0 " << static_cast<long long>(L.curves.size()) << ' '
    << static_cast<long long>(L.surfaces.size()) << ' '
    << (m.dim() == 3 ? static_cast<long long>(L.volumes.size()) : 0LL) << '\n';
  for (const auto& [t, e] : L.curves) {
    o << e.tag << ' ';
    bbox_of(e, seg_verts, position, o, no_verts);
    write_entity_line(o, e);
    o << " 0\n";
  }
  for (const auto& [t, e] : L.surfaces) {
    o << e.tag << ' ';
    bbox_of(e, tri_verts, position, o, quad_verts);
    write_entity_line(o, e);
    o << " 0\n";
  }
  if (m.dim() == 3)
    for (const auto& [t, e] : L.volumes) {
      o << e.tag << ' ';
      bbox_of(e, tet_verts, position, o, prism_verts);
      write_entity_line(o, e);
      o << ' ' << static_cast<long long>(e.bounding.size());
      for (int b : e.bounding) o << ' ' << b;
      o << '\n';
    }
  o << "$EndEntities\n";

  // The nodes' entity: the first one of the highest dimension there is.
  int ndim = 0, ntag = 0;
  if (m.dim() == 3 && !L.volumes.empty()) { ndim = 3; ntag = L.volumes.begin()->second.tag; }
  else if (!L.surfaces.empty()) { ndim = 2; ntag = L.surfaces.begin()->second.tag; }
  else if (!L.curves.empty()) { ndim = 1; ntag = L.curves.begin()->second.tag; }
  const Index np = num_nodes;
  o << "$Nodes\n" << (np > 0 ? 1 : 0) << ' ' << np << ' ' << (np > 0 ? 1 : 0) << ' ' << np << '\n';
  if (np > 0) {
    o << ndim << ' ' << ntag << " 0 " << np << '\n';
    for (Index i = 0; i < np; ++i) o << i + 1 << '\n';
    for (Index i = 0; i < np; ++i) {
      const Vec3& p = position(i);
      o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    }
  }
  o << "$EndNodes\n";
  long long nblocks = static_cast<long long>(L.curves.size());
  for (const auto& [t, e] : L.surfaces) nblocks += (e.elements.empty() ? 0 : 1) + (e.mixed.empty() ? 0 : 1);
  if (m.dim() == 3)
    for (const auto& [t, e] : L.volumes) nblocks += (e.elements.empty() ? 0 : 1) + (e.mixed.empty() ? 0 : 1);
  o << "$Elements\n" << nblocks << ' ' << nelem << ' ' << (nelem > 0 ? 1 : 0) << ' ' << nelem << '\n';
  long long id = 1;
  auto block = [&](const std::map<int, Entity>& ents, int dim, int type, auto verts) {
    for (const auto& [t, e] : ents) {
      if (e.elements.empty()) continue;
      o << dim << ' ' << e.tag << ' ' << type << ' ' << static_cast<long long>(e.elements.size()) << '\n';
      for (Index i : e.elements) {
        o << id++;
        for (Index v : verts(i)) o << ' ' << v + 1;
        o << '\n';
      }
    }
  };
  auto mixed_block = [&](const std::map<int, Entity>& ents, int dim, int type, auto verts) {
    for (const auto& [t, e] : ents) {
      if (e.mixed.empty()) continue;
      o << dim << ' ' << e.tag << ' ' << type << ' ' << static_cast<long long>(e.mixed.size()) << '\n';
      for (Index i : e.mixed) {
        o << id++;
        for (Index v : verts(i)) o << ' ' << v + 1;
        o << '\n';
      }
    }
  };
  block(L.curves, 1, line_type, seg_verts);
  block(L.surfaces, 2, tri_type, tri_verts);
  if (m.dim() == 3) {
    mixed_block(L.surfaces, 2, 3, quad_verts);  // Gmsh's quad (3) and prism (6): our node orders
    block(L.volumes, 3, tet_type, tet_verts);
    mixed_block(L.volumes, 3, 6, prism_verts);
  }
  o << "$EndElements\n";
  write_periodic(m, o);
}

// ---------------------------------------------------------------- reading

namespace {

struct RawElem {
  int type;        // 1, 2, 4 or 15; second-order types are read as their linear ones
  bool quadratic = false;
  int dim_entity;  // 4.1: entity dimension
  int entity;      // elementary tag
  int physical;    // 0 if none
  std::vector<long long> nodes;
};

// Second-order elements (8, 9, 11) as their linear type, marked quadratic.
void linearize(RawElem& e) {
  const int lin = e.type == 8 ? 1 : e.type == 9 ? 2 : e.type == 11 ? 4 : e.type;
  e.quadratic = lin != e.type;
  e.type = lin;
}

int nodes_of_type(int type) {
  switch (type) {
    case 1: return 2;
    case 2: return 3;
    case 3: return 4;  // quad (a prism layer's side)
    case 4: return 4;
    case 6: return 6;  // prism
    case 8: return 3;
    case 9: return 6;
    case 11: return 10;
    case 15: return 1;
    default: return -1;
  }
}

void skip_section(TextReader& in, std::string_view name) {
  std::string end = "$End" + std::string(name.substr(1));
  while (true) {
    std::string_view t = in.next();
    if (t.empty()) in.fail("missing '" + end + "'");
    if (t == end) return;
  }
}

}  // namespace

Mesh read_msh(TextReader& in, SecondOrder* so) {
  in.expect("$MeshFormat");
  std::string_view ver = in.next();
  bool v4 = false;
  if (ver == "4.1") v4 = true;
  else if (ver == "2.2" || ver == "2.1" || ver == "2")
    v4 = false;
  else
    in.fail("unsupported Gmsh format version '" + std::string(ver) + "' (4.1 and 2.2 are read)");
  long long filetype = in.integer("file type");
  if (filetype != 0) in.fail("binary .msh files are not supported, write ASCII");
  in.integer("data size");
  in.expect("$EndMeshFormat");

  std::map<std::pair<int, int>, int> entity_physical;  // (dim, tag) -> first physical tag
  std::vector<std::pair<int, long long>> volume_bounds;  // (volume, signed surface tag)
  std::map<std::pair<int, int>, std::string> names;
  std::unordered_map<long long, Index> node_index;
  std::vector<Vec3> pts;
  std::vector<RawElem> elems;
  std::vector<std::array<int, 2>> elem_pos;

  while (true) {
    std::string_view sec = in.next();
    if (sec.empty()) break;
    if (sec == "$PhysicalNames") {
      long long n = in.count("number of physical names");
      for (long long i = 0; i < n; ++i) {
        int dim = int(in.integer("dimension"));
        int tag = int(in.integer("physical tag"));
        std::string name = in.rest_of_line();
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
        names[{dim, tag}] = name;
      }
      in.expect("$EndPhysicalNames");
    } else if (sec == "$Entities" && v4) {
      long long count[4];
      for (auto& c : count) c = in.count("number of entities");
      for (int dim = 0; dim < 4; ++dim)
        for (long long i = 0; i < count[dim]; ++i) {
          int tag = int(in.integer("entity tag"));
          for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.real("bounding box");
          long long nph = in.count("number of physical tags");
          for (long long k = 0; k < nph; ++k) {
            int ph = int(in.integer("physical tag"));
            if (k == 0) entity_physical[{dim, tag}] = ph;
          }
          if (dim > 0) {
            long long nb = in.count("number of bounding entities");
            for (long long k = 0; k < nb; ++k) {
              long long b = in.integer("bounding entity");
              if (dim == 3) volume_bounds.push_back({tag, b});
            }
          }
        }
      in.expect("$EndEntities");
    } else if (sec == "$Nodes") {
      if (v4) {
        long long nblocks = in.count("number of node blocks");
        long long nn = in.count("number of nodes");
        in.integer("min node tag");
        in.integer("max node tag");
        // The count is the file's claim: reserve no more than a modest
        // amount up front (a hostile count would exhaust memory).
        pts.reserve(size_t(std::min(nn, 1LL << 20)));
        for (long long b = 0; b < nblocks; ++b) {
          int edim = int(in.integer("entity dimension"));
          in.integer("entity tag");
          long long param = in.integer("parametric flag");
          long long n = in.count("number of nodes in block");
          std::vector<long long> tags;  // grown as read, not sized by the claimed n
          for (long long i = 0; i < n; ++i) tags.push_back(in.integer("node tag"));
          for (long long t : tags) {
            Vec3 p;
            for (double& x : p) x = in.real("coordinate");
            if (param)
              for (int k = 0; k < edim; ++k) in.real("parametric coordinate");
            if (!node_index.emplace(t, Index(pts.size())).second) in.fail("duplicate node tag " + std::to_string(t));
            pts.push_back(p);
          }
        }
      } else {
        long long n = in.count("number of nodes");
        for (long long i = 0; i < n; ++i) {
          long long t = in.integer("node tag");
          Vec3 p;
          for (double& x : p) x = in.real("coordinate");
          if (!node_index.emplace(t, Index(pts.size())).second) in.fail("duplicate node tag " + std::to_string(t));
          pts.push_back(p);
        }
      }
      in.expect("$EndNodes");
    } else if (sec == "$Elements") {
      if (v4) {
        long long nblocks = in.count("number of element blocks");
        in.count("number of elements");
        in.integer("min element tag");
        in.integer("max element tag");
        for (long long b = 0; b < nblocks; ++b) {
          int edim = int(in.integer("entity dimension"));
          int etag = int(in.integer("entity tag"));
          int type = int(in.integer("element type"));
          int nv = nodes_of_type(type);
          if (nv < 0) in.fail("unsupported element type " + std::to_string(type) + " (lines, triangles, quads, tetrahedra and prisms are read)");
          long long n = in.count("number of elements in block");
          auto ph = entity_physical.find({edim, etag});
          for (long long i = 0; i < n; ++i) {
            in.integer("element tag");
            RawElem e{type, false, edim, etag, ph == entity_physical.end() ? 0 : ph->second, {}};
            elem_pos.push_back({in.line(), in.col()});
            for (int k = 0; k < nv; ++k) e.nodes.push_back(in.integer("node tag"));
            linearize(e);
            elems.push_back(std::move(e));
          }
        }
      } else {
        long long n = in.count("number of elements");
        for (long long i = 0; i < n; ++i) {
          in.integer("element tag");
          elem_pos.push_back({in.line(), in.col()});
          int type = int(in.integer("element type"));
          int nv = nodes_of_type(type);
          if (nv < 0) in.fail("unsupported element type " + std::to_string(type) + " (lines, triangles, quads, tetrahedra and prisms are read)");
          long long ntags = in.count("number of tags");
          std::vector<long long> tags;  // grown as read, not sized by the claimed count
          for (long long i = 0; i < ntags; ++i) tags.push_back(in.integer("tag"));
          RawElem e{type, false, 0, ntags > 1 ? int(tags[1]) : 0, ntags > 0 ? int(tags[0]) : 0, {}};
          for (int k = 0; k < nv; ++k) e.nodes.push_back(in.integer("node tag"));
          linearize(e);
          e.dim_entity = e.type == 4 || e.type == 6 ? 3 : e.type == 2 || e.type == 3 ? 2 : e.type == 1 ? 1 : 0;
          elems.push_back(std::move(e));
        }
      }
      in.expect("$EndElements");
    } else if (sec.size() > 1 && sec[0] == '$') {
      skip_section(in, sec);  // $Comments, $NodeData, ... are not mesh
    } else {
      in.fail("expected a section such as '$Nodes', found '" + std::string(sec) + "'");
    }
  }

  bool has_tets = false, flat = true;
  for (const RawElem& e : elems) has_tets |= e.type == 4 || e.type == 6;
  for (const Vec3& p : pts) flat &= p[2] == 0;
  // Second order: the corners become the mesh's points (in file order), the
  // other nodes the mid nodes; new_index maps a file node to its id (mid
  // nodes num_corners + k, as in SecondOrder).
  bool quadratic = false;
  for (const RawElem& e : elems) quadratic |= e.quadratic;
  std::vector<Index> new_index(pts.size());
  std::iota(new_index.begin(), new_index.end(), 0);
  Index num_corners = Index(pts.size());
  if (quadratic) {
    std::vector<char> corner(pts.size(), 0);
    for (size_t i = 0; i < elems.size(); ++i) {
      const RawElem& e = elems[i];
      const size_t nc = e.type == 4 ? 4 : e.type == 2 ? 3 : e.type == 1 ? 2 : 1;
      for (size_t k = 0; k < nc && k < e.nodes.size(); ++k) {
        auto it = node_index.find(e.nodes[k]);
        if (it != node_index.end()) corner[size_t(it->second)] = 1;
      }
    }
    num_corners = 0;
    for (size_t i = 0; i < pts.size(); ++i)
      if (corner[i]) new_index[i] = num_corners++;
    Index mid = num_corners;
    for (size_t i = 0; i < pts.size(); ++i)
      if (!corner[i]) new_index[i] = mid++;
    if (so) {
      *so = SecondOrder{};
      so->nodes.resize(size_t(mid - num_corners));
      so->ends.resize(so->nodes.size(), {-1, -1});
      for (size_t i = 0; i < pts.size(); ++i)
        if (!corner[i]) so->nodes[size_t(new_index[i] - num_corners)] = pts[i];
    }
  }
  Mesh m(has_tets || !flat ? 3 : 2);
  for (size_t i = 0; i < pts.size(); ++i)
    if (new_index[i] < num_corners) m.add_point(pts[i]);
  const int top = m.dim();
  for (const auto& [k, name] : names) {
    if (k.first == top) m.domain_names[k.second] = name;
    if (k.first == top - 1) m.bc_names[k.second] = name;
  }
  std::map<int, Index> fd_of_entity;
  for (size_t i = 0; i < elems.size(); ++i) {
    const RawElem& e = elems[i];
    std::vector<Index> v;
    for (long long t : e.nodes) {
      auto it = node_index.find(t);
      if (it == node_index.end()) in.fail_at(elem_pos[i][0], elem_pos[i][1], "element refers to undefined node " + std::to_string(t));
      v.push_back(new_index[size_t(it->second)]);
    }
    if (quadratic) {
      // Every element of a second-order file must be of second order (a
      // linear one would be missing its mid nodes), and a mid node must not
      // be a corner.
      const size_t nc = e.type == 4 ? 4 : e.type == 2 ? 3 : e.type == 1 ? 2 : 1;
      if (e.type != 15 && !e.quadratic)
        in.fail_at(elem_pos[i][0], elem_pos[i][1], "a linear element in a file of second-order elements");
      for (size_t k = nc; k < v.size(); ++k)
        if (v[k] < num_corners)
          in.fail_at(elem_pos[i][0], elem_pos[i][1], "a mid-edge node that is also an element corner");
      if (so && e.type != 15) {
        auto record = [&](Index id, Index a, Index b) { so->ends[size_t(id - num_corners)] = {a, b}; };
        if (e.type == 4) {
          // Gmsh's 01 12 20 03 23 13 -> ours 01 12 02 03 13 23.
          const std::array<Index, 6> ours = {v[4], v[5], v[6], v[7], v[9], v[8]};
          for (int k = 0; k < 6; ++k) record(ours[size_t(k)], v[size_t(kTetEdges[k][0])], v[size_t(kTetEdges[k][1])]);
          so->tet.push_back(ours);
        } else if (e.type == 2) {
          const std::array<Index, 3> ours = {v[3], v[4], v[5]};
          for (int k = 0; k < 3; ++k)
            record(ours[size_t(k)], v[size_t(kTriangleEdges[k][0])], v[size_t(kTriangleEdges[k][1])]);
          so->triangle.push_back(ours);
        } else if (e.type == 1) {
          record(v[2], v[0], v[1]);
          so->segment.push_back(v[2]);
        }
      }
      if (e.type == 15) continue;
    }
    int num = e.physical > 0 ? e.physical : e.entity;  // physical group if any
    if (e.type == 4) {
      m.add_tet({{v[0], v[1], v[2], v[3]}, num});
    } else if (e.type == 6) {  // Gmsh's prism is ours
      m.add_prism({{v[0], v[1], v[2], v[3], v[4], v[5]}, num});
    } else if (e.type == 3) {
      if (top != 3) in.fail_at(elem_pos[i][0], elem_pos[i][1], "quads are read in 3D meshes only");
      auto f = fd_of_entity.find(e.entity);
      if (f == fd_of_entity.end())
        f = fd_of_entity.emplace(e.entity, m.add_face_descriptor({std::max(e.entity - 1, 0), num, 0, 0})).first;
      m.add_quad({{v[0], v[1], v[2], v[3]}, f->second});
    } else if (e.type == 2) {
      if (top == 3) {
        auto f = fd_of_entity.find(e.entity);
        if (f == fd_of_entity.end())
          f = fd_of_entity.emplace(e.entity, m.add_face_descriptor({std::max(e.entity - 1, 0), num, 0, 0})).first;
        m.add_triangle({{v[0], v[1], v[2]}, f->second, 0});
      } else {
        m.add_triangle({{v[0], v[1], v[2]}, -1, num});
      }
    } else if (e.type == 1) {
      // 3D: curve tags and physicals are edge numbers + 1 (see the top).
      m.add_segment({{v[0], v[1]}, top == 3 ? num - 1 : num, top == 3 ? -1 : 0, top == 3 ? -1 : 0});
    }
  }
  if (top == 3) {
    // The sides from the volumes' signed bounding surfaces (+: the volume
    // is inside, i.e. domain_in), then from the tets where there are any.
    for (const auto& [vol, b] : volume_bounds) {
      auto f = fd_of_entity.find(int(b < 0 ? -b : b));
      if (f == fd_of_entity.end()) continue;
      auto ph = entity_physical.find({3, vol});
      int d = ph == entity_physical.end() ? vol : ph->second;
      (b > 0 ? m.face_descriptor(f->second).domain_in : m.face_descriptor(f->second).domain_out) = d;
    }
    infer_face_domains(m);
  } else {
    infer_segment_domains(m);
  }
  return m;
}

}  // namespace mg::io
