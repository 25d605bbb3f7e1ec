#include "mesh_object.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cstddef>
#include <vector>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "io/write_mesh.h"
#include "mesh/element_quality.h"

namespace py = pybind11;

namespace mg::pymod {
namespace {

// A read-only view of n records of `stride` bytes, `cols` int32 or double
// fields each starting at byte `offset` of the record (cols 0: a 1-D array)
// of storage that `owner_ptr` keeps alive (the mesh or its second order).
template <class T>
py::array view(std::shared_ptr<const void> owner_ptr, const void* base, std::size_t n, std::size_t stride,
               std::size_t offset, std::size_t cols) {
  // The capsule owns a copy of the shared pointer: the array outlives the
  // Python Mesh object if it must.
  auto* keep = new std::shared_ptr<const void>(std::move(owner_ptr));
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  static const T empty{};
  const char* data = n ? static_cast<const char*>(base) + offset : reinterpret_cast<const char*>(&empty);
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)}, strides{static_cast<py::ssize_t>(stride)};
  if (cols) {
    shape.push_back(static_cast<py::ssize_t>(cols));
    strides.push_back(sizeof(T));
  }
  py::array a(py::dtype::of<T>(), shape, strides, data, owner);
  // numpy would otherwise let the caller write into the checked mesh.
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// A new array of one int per surface triangle, from its face descriptor.
template <class F>
py::array_t<int> per_triangle(const Mesh& m, F field) {
  py::array_t<int> out(m.num_triangles());
  auto w = out.mutable_unchecked<1>();
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Index f = m.triangle(i).face;
    w(i) = f >= 0 && f < m.num_face_descriptors() ? field(m.face_descriptor(f)) : -1;
  }
  return out;
}

template <class F>
py::array_t<double> per_tet(const Mesh& m, F f) {
  py::array_t<double> out(m.num_tets());
  auto w = out.mutable_unchecked<1>();
  for (Index i = 0; i < m.num_tets(); ++i) {
    const Tet& t = m.tet(i);
    w(i) = f(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  }
  return out;
}

template <class F>
py::array_t<double> per_triangle_d(const Mesh& m, F f) {
  py::array_t<double> out(m.num_triangles());
  auto w = out.mutable_unchecked<1>();
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    w(i) = f(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]));
  }
  return out;
}

py::dict histogram(const check::Histogram& h) {
  py::dict d;
  d["lo"] = h.lo;
  d["hi"] = h.hi;
  d["count"] = std::vector<long long>(h.count.begin(), h.count.end());
  return d;
}

}  // namespace

void bind_mesh(py::module_& m) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points must be packed doubles");
  static_assert(sizeof(Tet) == 5 * sizeof(Index) && offsetof(Tet, domain) == 4 * sizeof(Index));
  static_assert(sizeof(Triangle) == 5 * sizeof(Index) && offsetof(Triangle, face) == 3 * sizeof(Index) &&
                offsetof(Triangle, domain) == 4 * sizeof(Index));
  static_assert(sizeof(Segment) == 5 * sizeof(Index) && offsetof(Segment, index) == 2 * sizeof(Index));
  static_assert(sizeof(int) == sizeof(Index));  // the index arrays are int32 views
  static_assert(sizeof(std::array<Index, 6>) == 6 * sizeof(Index) && sizeof(std::array<Index, 2>) == 2 * sizeof(Index));

  py::class_<MeshObject, std::shared_ptr<MeshObject>>(m, "_Mesh")
      .def_property_readonly("dim", [](const MeshObject& o) { return o.mesh->dim(); })
      // Names of domains and bcs where the input gives them (empty otherwise).
      .def_property_readonly("domain_names", [](const MeshObject& o) { return o.mesh->domain_names; })
      .def_property_readonly("bc_names", [](const MeshObject& o) { return o.mesh->bc_names; })
      .def_property_readonly("report_json", [](const MeshObject& o) { return o.report_json; })
      .def_property_readonly("name", [](const MeshObject& o) { return o.name; })
      .def_property_readonly("points",
                             [](const MeshObject& o) {
                               const auto& p = o.mesh->points();
                               return view<double>(o.mesh, p.data(), p.size(), sizeof(Vec3), 0, 3);
                             })
      .def_property_readonly("tets",
                             [](const MeshObject& o) {
                               const auto& t = o.mesh->tets();
                               return view<Index>(o.mesh, t.data(), t.size(), sizeof(Tet), 0, 4);
                             })
      .def_property_readonly("tet_domains",
                             [](const MeshObject& o) {
                               const auto& t = o.mesh->tets();
                               return view<int>(o.mesh, t.data(), t.size(), sizeof(Tet), offsetof(Tet, domain), 0);
                             })
      .def_property_readonly("triangles",
                             [](const MeshObject& o) {
                               const auto& t = o.mesh->triangles();
                               return view<Index>(o.mesh, t.data(), t.size(), sizeof(Triangle), 0, 3);
                             })
      .def_property_readonly("triangle_faces",
                             [](const MeshObject& o) {
                               const auto& t = o.mesh->triangles();
                               return view<Index>(o.mesh, t.data(), t.size(), sizeof(Triangle), offsetof(Triangle, face), 0);
                             })
      .def_property_readonly("triangle_domains_2d",
                             [](const MeshObject& o) {
                               const auto& t = o.mesh->triangles();
                               return view<int>(o.mesh, t.data(), t.size(), sizeof(Triangle), offsetof(Triangle, domain), 0);
                             })
      .def_property_readonly("segments",
                             [](const MeshObject& o) {
                               const auto& s = o.mesh->segments();
                               return view<Index>(o.mesh, s.data(), s.size(), sizeof(Segment), 0, 2);
                             })
      .def_property_readonly("segment_index",
                             [](const MeshObject& o) {
                               const auto& s = o.mesh->segments();
                               return view<int>(o.mesh, s.data(), s.size(), sizeof(Segment), offsetof(Segment, index), 0);
                             })
      .def_property_readonly("segment_left",
                             [](const MeshObject& o) {
                               const auto& s = o.mesh->segments();
                               return view<int>(o.mesh, s.data(), s.size(), sizeof(Segment), offsetof(Segment, left), 0);
                             })
      .def_property_readonly("segment_right",
                             [](const MeshObject& o) {
                               const auto& s = o.mesh->segments();
                               return view<int>(o.mesh, s.data(), s.size(), sizeof(Segment), offsetof(Segment, right), 0);
                             })
      // Second order (mesh/high_order.h): node id num_points + k is mid
      // node k; per tet the ids of its edges' nodes in the order 01 12 02
      // 03 13 23 (VTK's), per triangle 01 12 02, per segment one.
      .def_property_readonly("order", [](const MeshObject& o) { return o.so ? 2 : 1; })
      .def_property_readonly("mid_nodes",
                             [](const MeshObject& o) {
                               static const std::vector<Vec3> none;
                               const auto& p = o.so ? o.so->nodes : none;
                               return view<double>(o.so, p.data(), p.size(), sizeof(Vec3), 0, 3);
                             })
      .def_property_readonly("mid_node_ends",
                             [](const MeshObject& o) {
                               static const std::vector<std::array<Index, 2>> none;
                               const auto& e = o.so ? o.so->ends : none;
                               return view<Index>(o.so, e.data(), e.size(), sizeof(e[0]), 0, 2);
                             })
      .def_property_readonly("tet_edge_nodes",
                             [](const MeshObject& o) {
                               static const std::vector<std::array<Index, 6>> none;
                               const auto& t = o.so ? o.so->tet : none;
                               return view<Index>(o.so, t.data(), t.size(), sizeof(t[0]), 0, 6);
                             })
      .def_property_readonly("triangle_edge_nodes",
                             [](const MeshObject& o) {
                               static const std::vector<std::array<Index, 3>> none;
                               const auto& t = o.so ? o.so->triangle : none;
                               return view<Index>(o.so, t.data(), t.size(), sizeof(t[0]), 0, 3);
                             })
      .def_property_readonly("segment_mid_nodes",
                             [](const MeshObject& o) {
                               static const std::vector<Index> none;
                               const auto& s = o.so ? o.so->segment : none;
                               return view<Index>(o.so, s.data(), s.size(), sizeof(Index), 0, 0);
                             })
      .def_property_readonly("faces",
                             [](const MeshObject& o) {
                               // Per face descriptor: surface, bc, domain_in, domain_out.
                               std::vector<FaceDescriptor> f;
                               for (Index i = 0; i < o.mesh->num_face_descriptors(); ++i)
                                 f.push_back(o.mesh->face_descriptor(i));
                               py::array_t<int> a({static_cast<py::ssize_t>(f.size()), py::ssize_t(4)});
                               auto w = a.mutable_unchecked<2>();
                               for (size_t i = 0; i < f.size(); ++i)
                                 w(i, 0) = f[i].surface, w(i, 1) = f[i].bc, w(i, 2) = f[i].domain_in,
                                       w(i, 3) = f[i].domain_out;
                               return a;
                             })
      .def_property_readonly("triangle_bcs",
                             [](const MeshObject& o) {
                               return per_triangle(*o.mesh, [](const FaceDescriptor& f) { return f.bc; });
                             })
      .def_property_readonly("triangle_surfaces",
                             [](const MeshObject& o) {
                               return per_triangle(*o.mesh, [](const FaceDescriptor& f) { return f.surface; });
                             })
      .def_property_readonly("triangle_domains_in",
                             [](const MeshObject& o) {
                               return per_triangle(*o.mesh, [](const FaceDescriptor& f) { return f.domain_in; });
                             })
      .def_property_readonly("triangle_domains_out",
                             [](const MeshObject& o) {
                               return per_triangle(*o.mesh, [](const FaceDescriptor& f) { return f.domain_out; })
                                   ;
                             })
      .def("tet_min_dihedral",
           [](const MeshObject& o) {
             return per_tet(*o.mesh, [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
               const auto ang = tet_dihedral_angles(a, b, c, d);
               double lo = ang[0];
               for (double x : ang) lo = std::min(lo, x);
               return lo;
             });
           })
      .def("tet_radius_ratio",
           [](const MeshObject& o) {
             return per_tet(*o.mesh, [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
               return tet_radius_ratio(a, b, c, d);
             });
           })
      .def("tet_volumes",
           [](const MeshObject& o) {
             return per_tet(*o.mesh, [](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
               return tet_volume(a, b, c, d);
             });
           })
      .def("triangle_min_angle",
           [](const MeshObject& o) {
             return per_triangle_d(*o.mesh, [](const Vec3& a, const Vec3& b, const Vec3& c) {
               const auto ang = triangle_angles(a, b, c);
               return std::min(ang[0], std::min(ang[1], ang[2]));
             });
           })
      .def("triangle_quality",
           [](const MeshObject& o) {
             return per_triangle_d(*o.mesh,
                                   [](const Vec3& a, const Vec3& b, const Vec3& c) { return triangle_quality(a, b, c); });
           })
      .def("quality",
           [](const MeshObject& o) {
             // The summary's figures (check/quality.h), by the same code.
             py::dict d;
             if (o.mesh->num_tets() > 0) {
               const check::TetQuality q = check::tet_mesh_quality(*o.mesh);
               d["tets"] = q.tets, d["volume"] = q.volume, d["min_volume"] = q.min_volume;
               d["min_dihedral"] = q.min_dihedral, d["max_dihedral"] = q.max_dihedral;
               d["radius_ratio_min"] = q.radius_ratio_min, d["radius_ratio_mean"] = q.radius_ratio_mean;
               d["pct_min_dihedral_below_20"] = q.pct_min_dihedral_below_20;
               d["min_dihedral_histogram"] = histogram(q.min_dihedral_hist);
             } else {
               const check::TriangleQuality q = check::triangle_mesh_quality(*o.mesh);
               d["triangles"] = q.triangles, d["area"] = q.area;
               d["min_angle"] = q.min_angle, d["max_angle"] = q.max_angle;
               d["quality_min"] = q.quality_min, d["quality_mean"] = q.quality_mean;
               d["pct_min_angle_below_20"] = q.pct_min_angle_below_20;
               d["min_angle_histogram"] = histogram(q.min_angle_hist);
             }
             return d;
           })
      .def("summary",
           [](const MeshObject& o) { return app::to_text(app::summarize(*o.mesh, o.times), o.name); })
      .def("check",
           [](const MeshObject& o) {
             const check::Report r = check::check_mesh(*o.mesh);
             return py::make_tuple(r.ok, r.to_string());
           })
      .def(
          "write",
          [](const MeshObject& o, const std::string& path, int msh_version) {
            io::WriteOptions wo;
            wo.msh_version = msh_version == 22 ? io::MshVersion::V22 : io::MshVersion::V41;
            py::gil_scoped_release unlocked;  // a large mesh takes a while
            io::write_mesh(*o.mesh, path, wo);
          },
          py::arg("path"), py::arg("msh_version") = 41);
}

}  // namespace mg::pymod
