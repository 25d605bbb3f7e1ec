// The Python module's native half, mesher._mesher (issue 21): geometry from
// a file or text, generate() running the program's own pipelines
// (app/csg_pipeline.h, app/plane_pipeline.h) with the command line's
// options, and the mesh (mesh_object.h). The Python half (python/mesher/)
// gives it keyword arguments, the CSG builder and meshio.
//
// The GIL is released while meshing; the progress hook takes it back to
// call the user's callback and PyErr_CheckSignals, and an exception from
// either (KeyboardInterrupt on Ctrl-C) cancels the run
// (app/run_control.h) and is raised once the pipeline has stopped.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "app/csg_pipeline.h"
#include "app/input_kind.h"
#include "app/options.h"
#include "app/plane_pipeline.h"
#include "app/report.h"
#include "app/run_control.h"
#include "csg/parse.h"
#include "geom2d/in2d_reader.h"
#include "geom2d/input_error.h"
#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "mesh_object.h"

namespace py = pybind11;

namespace mg::pymod {
namespace {

struct GeometryObject {
  app::InputKind kind = app::InputKind::Unknown;
  std::string name;  // the file, or the name given to a text, in every message
  std::shared_ptr<const csg::Geometry> csg;
  std::shared_ptr<const geom2d::Geometry2D> plane;
};

// The Python exception types, created at import (subclasses of ValueError
// and RuntimeError so that callers who know none of ours still catch them).
PyObject* geometry_error = nullptr;  // bad geometry: file, line, col, message
PyObject* option_error = nullptr;    // bad option: the command line's message
PyObject* meshing_error = nullptr;   // a stage failed (exit status 1)

GeometryObject from_text(const std::string& text, const std::string& name, app::InputKind kind) {
  GeometryObject g;
  g.kind = kind == app::InputKind::Unknown ? app::input_kind_of_text(text, name) : kind;
  g.name = name;
  if (g.kind == app::InputKind::Csg)
    g.csg = std::make_shared<const csg::Geometry>(csg::parse_string(text, name));
  else if (g.kind == app::InputKind::Plane)
    g.plane = std::make_shared<const geom2d::Geometry2D>(geom2d::parse_in2d(text, name));
  else
    throw csg::ParseError(name + ":1:1: error: not a CSG (.geo) or 2D (.in2d) geometry");
  return g;
}

GeometryObject from_file(const std::string& path) {
  GeometryObject g;
  g.kind = app::input_kind(path);
  g.name = path;
  if (g.kind == app::InputKind::Csg)
    g.csg = std::make_shared<const csg::Geometry>(csg::parse_file(path));
  else if (g.kind == app::InputKind::Plane)
    g.plane = std::make_shared<const geom2d::Geometry2D>(geom2d::read_in2d(path));
  else
    throw csg::ParseError(path + ":1:1: error: not a CSG (.geo) or 2D (.in2d) geometry");
  return g;
}

app::InputKind kind_of(const std::string& k) {
  if (k == "csg" || k == "geo") return app::InputKind::Csg;
  if (k == "plane" || k == "in2d") return app::InputKind::Plane;
  if (k.empty()) return app::InputKind::Unknown;
  throw std::invalid_argument("kind must be 'csg' or 'plane', not '" + k + "'");
}

// The command line's options from "--name=value" strings, checked by the
// program's own parser (its messages, its defaults).
app::Options parse_args(const std::string& input, const std::vector<std::string>& args) {
  std::vector<const char*> argv{"mesher", "GEOMETRY"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app::Options o = app::parse_options(static_cast<int>(argv.size()), argv.data());
  o.input = input;
  // As the program does before any work: known formats, creatable files.
  for (const std::string& f : o.outputs)
    if (io::format_of(f) == io::MeshFormat::Unknown)
      throw app::UsageError("output '" + f + "': unknown format; use one of " + io::known_extensions());
  if (o.stage == app::Stage::Points || o.stage == app::Stage::Edges)
    for (const std::string& f : o.outputs)
      if (io::format_of(f) != io::MeshFormat::Vtu)
        throw app::UsageError("output '" + f + "': the points and edges stages write only .vtu files");
  for (const std::string& f : o.outputs) io::AtomicFile probe(f);
  if (!o.report.empty()) io::AtomicFile probe(o.report);
  return o;
}

// Runs the pipeline; returns (exit status, mesh or None, report JSON).
py::tuple generate(const GeometryObject& g, const std::vector<std::string>& args, py::object callback) {
  app::Options o = parse_args(g.name, args);
  app::RunControl ctl;
  ctl.hook = [&callback](const app::ProgressEvent& e) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none()) callback(e.stage, e.unit, e.count, e.seconds, e.finished);
  };
  o.control = &ctl;
  auto mesh = std::make_shared<Mesh>(g.kind == app::InputKind::Plane ? 2 : 3);
  auto so = std::make_shared<SecondOrder>();
  app::Report rep;
  int rc = 1;
  bool keep = false;
  {
    py::gil_scoped_release unlocked;
    try {
      if (g.kind == app::InputKind::Csg) {
        rc = app::run_csg(o, g.csg.get(), rep, mesh.get(), so.get());
        keep = rc == 0 && (o.stage == app::Stage::Volume || o.stage == app::Stage::Surface);
      } else {
        rc = app::run_plane(o, g.plane.get(), rep, mesh.get(), so.get());
        keep = rc == 0;
      }
      if (!o.report.empty()) rep.write(o.report);
    } catch (const app::Cancelled&) {
      // Raised below, with the GIL: the hook's exception.
    } catch (const csg::ParseError& e) {
      // As the program: the report says what was wrong, then exit status 2.
      rep.set("ok", false);
      rep.set("error", e.what());
      if (!o.report.empty()) rep.write(o.report);
      throw;
    }
  }
  if (ctl.cancelled()) {
    if (ctl.error) std::rethrow_exception(ctl.error);
    throw std::runtime_error("cancelled");
  }
  py::object m = py::none();
  if (keep) {
    auto mo = std::make_shared<MeshObject>();
    mo->mesh = mesh;
    if (o.order == 2) mo->so = so;
    mo->report_json = rep.to_json();
    mo->name = g.name;
    m = py::cast(mo);
  }
  return py::make_tuple(rc, m, rep.to_json());
}

void raise_located(PyObject* type, const std::string& what) {
  // "file:line:col: error: message" -> the exception's attributes.
  py::object e = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", what.c_str()));
  if (!e) return;  // the call's own error stays set
  py::object file = py::none(), line = py::none(), col = py::none();
  std::string message = what;
  const size_t tag = what.find(": error: ");
  if (tag != std::string::npos) {
    const std::string head = what.substr(0, tag);
    const size_t c2 = head.rfind(':');
    const size_t c1 = c2 == std::string::npos || c2 == 0 ? std::string::npos : head.rfind(':', c2 - 1);
    try {
      if (c1 != std::string::npos) {
        line = py::int_(std::stoi(head.substr(c1 + 1, c2 - c1 - 1)));
        col = py::int_(std::stoi(head.substr(c2 + 1)));
        file = py::str(head.substr(0, c1));
        message = what.substr(tag + 9);
      }
    } catch (const std::exception&) {
      line = col = py::none();
    }
  }
  e.attr("file") = file;
  e.attr("line") = line;
  e.attr("col") = col;
  e.attr("message") = py::str(message);
  PyErr_SetObject(type, e.ptr());
}

}  // namespace
}  // namespace mg::pymod

PYBIND11_MODULE(_mesher, m) {
  using namespace mg;
  using namespace mg::pymod;
  m.doc() = "Native half of the mesher module (see mesher.__doc__).";
  geometry_error = PyErr_NewException("mesher.GeometryError", PyExc_ValueError, nullptr);
  option_error = PyErr_NewException("mesher.OptionError", PyExc_ValueError, nullptr);
  meshing_error = PyErr_NewException("mesher.MeshingError", PyExc_RuntimeError, nullptr);
  m.attr("GeometryError") = py::handle(geometry_error);
  m.attr("OptionError") = py::handle(option_error);
  m.attr("MeshingError") = py::handle(meshing_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const csg::ParseError& e) {
      raise_located(geometry_error, e.what());
    } catch (const geom2d::InputError& e) {
      raise_located(geometry_error, e.what());
    } catch (const io::ParseError& e) {
      raise_located(geometry_error, e.what());
    } catch (const app::UsageError& e) {
      PyErr_SetString(option_error, e.what());
    } catch (const io::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  bind_mesh(m);
  py::class_<GeometryObject>(m, "_Geometry")
      .def_property_readonly("kind",
                             [](const GeometryObject& g) { return g.kind == app::InputKind::Csg ? "csg" : "plane"; })
      .def_property_readonly("name", [](const GeometryObject& g) { return g.name; })
      .def_property_readonly("num_tlos",
                             [](const GeometryObject& g) { return g.csg ? g.csg->tlos.size() : size_t(0); })
      .def_property_readonly("num_surfaces", [](const GeometryObject& g) { return g.csg ? g.csg->num_surfaces() : 0; });
  m.def("_load", &from_file, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def(
      "_parse",
      [](const std::string& text, const std::string& name, const std::string& kind) {
        const app::InputKind k = kind_of(kind);
        py::gil_scoped_release unlocked;
        return from_text(text, name, k);
      },
      py::arg("text"), py::arg("name"), py::arg("kind") = "");
  m.def("_generate", &generate, py::arg("geometry"), py::arg("args"), py::arg("callback"));
  m.def("_read", [](const std::string& path) {
    auto mo = std::make_shared<MeshObject>();
    {
      py::gil_scoped_release unlocked;
      auto so = std::make_shared<SecondOrder>();
      mo->mesh = std::make_shared<const Mesh>(io::read_mesh(path, so.get()));
      if (!so->empty()) mo->so = so;  // a second-order file
    }
    mo->report_json = "{}";
    mo->name = path;
    return mo;
  });
  m.def("_help_text", [] { return std::string(app::help_text()); });
  m.def("_defaults", [] {
    // The command line's defaults, for the Python signature's test.
    const app::Options o;
    py::dict d;
    d["maxh"] = o.maxh, d["grading"] = o.grading, d["curvature_safety"] = o.curvature_safety;
    d["chordal_error"] = o.chordal_error, d["torus_factor"] = o.torus_factor;
    d["curvature_scope"] = o.surface_curvature ? "surface" : "point";
    d["segments_per_edge"] = o.segments_per_edge;
    d["fineness"] = py::none(), d["meshsize_file"] = py::none();
    d["optimize_steps"] = o.optimize_steps;
    d["stage"] = o.stage == app::Stage::Volume ? "volume" : "?";
    d["threads"] = o.threads, d["regions"] = o.regions, d["core"] = o.core, d["core_repairs"] = o.core_repairs, d["prisms"] = o.prisms, d["max_front_steps"] = o.max_front_steps;
    d["max_elements"] = o.max_elements, d["force"] = o.force;
    d["msh_version"] = o.msh_version == 22 ? "2.2" : "4.1";
    d["order"] = o.order;
    d["interpret"] = o.interpret, d["quiet"] = o.quiet, d["verbose"] = o.verbose;
    return d;
  });
  m.attr("__version__") = MESHER_VERSION;
}
