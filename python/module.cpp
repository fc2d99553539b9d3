// The Python module silimp._silimp over the public API (docs/python.md).
// Arrays leave as numpy views of the library's own vectors (no copy), mesh
// arrays come in as views of numpy's buffers, long work runs without the
// GIL, and api::Error becomes silimp.Error with the same message and status.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <silimp/silimp.hpp>

#include <memory>
#include <utility>

namespace py = pybind11;
namespace api = silimp::api;

namespace {

// A numpy array over a vector the array then owns.
template <class T, class Element = T>
py::array_t<Element> adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<Element>(shape, reinterpret_cast<const Element*>(owned->data()), free);
}

py::array_t<double> points(std::vector<api::Vec3>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return adopt<api::Vec3, double>(std::move(v), {n, 3});
}
py::array_t<double> points(std::vector<api::Vec2>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return adopt<api::Vec2, double>(std::move(v), {n, 2});
}
py::array_t<double> vec(const api::Vec3& v) { return py::array_t<double>(3, v.data()); }

std::optional<api::Vec3> vec3(const py::object& o, const char* name) {
  if (o.is_none()) return std::nullopt;
  const auto a = o.cast<std::vector<double>>();
  if (a.size() != 3) throw api::Error(std::string("camera.") + name + ": expected three numbers", 2);
  return api::Vec3{a[0], a[1], a[2]};
}

py::object optional(const std::optional<api::Vec3>& v) { return v ? py::object(vec(*v)) : py::none(); }

py::bytes bytes(const std::string& s) { return py::bytes(s); }

// A line's or a stroke's entry: its kind, where it lies, and its points.
py::dict placed(const std::string& kind, int object, int face) {
  py::dict e;
  e["kind"] = kind;
  e["object"] = object;
  e["face"] = face;
  return e;
}

}  // namespace

PYBIND11_MODULE(_silimp, m) {
  m.doc() = "silimp: line-art drawings of CAD surfaces and meshes guided by silhouette importance";
  m.attr("__version__") = api::version();

  static py::exception<api::Error> error(m, "Error");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const api::Error& e) {
      py::object instance = py::reinterpret_borrow<py::object>(error.ptr())(e.what());
      instance.attr("status") = e.status();
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
  m.def("program", &api::program, "The silimp program installed or built with this module");

  py::class_<api::Camera>(m, "Camera", "A view; unset fields are framed automatically")
      .def(py::init([](const py::object& direction, const py::object& eye, const py::object& target,
                       const py::object& up, const std::string& projection, double fov, double margin, int width,
                       int height) {
             api::Camera c;
             if (projection == "perspective")
               c.projection = api::Camera::Projection::Perspective;
             else if (projection != "orthographic")
               throw api::Error("camera.projection: expected \"orthographic\" or \"perspective\"", 2);
             c.direction = vec3(direction, "direction");
             c.eye = vec3(eye, "eye");
             c.target = vec3(target, "target");
             c.up = vec3(up, "up");
             c.fov = fov;
             c.margin = margin;
             c.width = width;
             c.height = height;
             return c;
           }),
           py::kw_only(), py::arg("direction") = py::none(), py::arg("eye") = py::none(),
           py::arg("target") = py::none(), py::arg("up") = py::none(), py::arg("projection") = "orthographic",
           py::arg("fov") = 35.0, py::arg("margin") = 0.05, py::arg("width") = 1024, py::arg("height") = 1024)
      .def_property(
          "direction", [](const api::Camera& c) { return optional(c.direction); },
          [](api::Camera& c, const py::object& v) { c.direction = vec3(v, "direction"); })
      .def_property(
          "eye", [](const api::Camera& c) { return optional(c.eye); },
          [](api::Camera& c, const py::object& v) { c.eye = vec3(v, "eye"); })
      .def_property(
          "target", [](const api::Camera& c) { return optional(c.target); },
          [](api::Camera& c, const py::object& v) { c.target = vec3(v, "target"); })
      .def_property(
          "up", [](const api::Camera& c) { return optional(c.up); },
          [](api::Camera& c, const py::object& v) { c.up = vec3(v, "up"); })
      .def_property_readonly("projection",
                             [](const api::Camera& c) {
                               return c.projection == api::Camera::Projection::Perspective ? "perspective"
                                                                                           : "orthographic";
                             })
      .def_readwrite("fov", &api::Camera::fov)
      .def_readwrite("margin", &api::Camera::margin)
      .def_readwrite("width", &api::Camera::width)
      .def_readwrite("height", &api::Camera::height);

  py::class_<api::ObjectInfo>(m, "ObjectInfo")
      .def_readonly("name", &api::ObjectInfo::name)
      .def_readonly("source", &api::ObjectInfo::source)
      .def_readonly("faces", &api::ObjectInfo::faces)
      .def_readonly("triangles", &api::ObjectInfo::triangles)
      .def_readonly("transparent", &api::ObjectInfo::transparent)
      .def_readonly("warnings", &api::ObjectInfo::warnings);

  py::class_<api::Scene>(m, "Scene", "A loaded scene (cheap to copy; copies share the geometry)")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release free;
            return api::Scene::load(path);
          },
          py::arg("path"), "Any file `silimp render` reads")
      .def_static("from_json", &api::Scene::fromJson, py::arg("text"), py::arg("path") = "scene.json")
      .def_static(
          "from_mesh",
          [](py::array_t<double, py::array::c_style | py::array::forcecast> v,
             py::array_t<std::int32_t, py::array::c_style | py::array::forcecast> f, const std::string& name) {
            if (v.ndim() != 2 || v.shape(1) != 3 || f.ndim() != 2 || f.shape(1) != 3)
              throw api::Error(name + ": expected vertices of shape (n, 3) and triangles of shape (m, 3)", 2);
            return api::Scene::fromMesh({v.data(), static_cast<std::size_t>(v.size())},
                                        {f.data(), static_cast<std::size_t>(f.size())}, name);
          },
          py::arg("vertices"), py::arg("triangles"), py::arg("name") = "mesh")
      .def("__copy__", [](const api::Scene& s) { return s; })
      .def_property_readonly("path", &api::Scene::path)
      .def_property_readonly("unit", &api::Scene::unit)
      .def_property_readonly("objects", &api::Scene::objects)
      .def_property_readonly("face_count", &api::Scene::faceCount)
      .def_property_readonly("bounds",
                             [](const api::Scene& s) {
                               const auto b = s.bounds();
                               return points(std::vector<api::Vec3>{b[0], b[1]});
                             })
      .def("camera", &api::Scene::camera, "The scene's own camera and picture size")
      .def("set_style", &api::Scene::setStyle, py::arg("json"),
           "The keys of a scene JSON \"style\" object, as JSON text")
      .def("set_light", &api::Scene::setLight, py::arg("direction"), py::arg("intensity") = 1.0);

  py::class_<api::Drawing>(m, "Drawing")
      .def_property_readonly("width", &api::Drawing::width)
      .def_property_readonly("height", &api::Drawing::height)
      .def("svg", &api::Drawing::svg)
      .def("pdf", [](const api::Drawing& d) { return bytes(d.pdf()); })
      .def("png", [](const api::Drawing& d) { return bytes(d.png()); })
      .def("_repr_svg_", &api::Drawing::svg)
      .def("save", &api::Drawing::save, py::arg("path"), py::call_guard<py::gil_scoped_release>())
      .def("lines",
           [](const api::Drawing& d) {
             py::list out;
             for (api::Line& l : d.lines()) {
               py::dict e = placed(l.kind, l.object, l.face);
               e["points"] = points(std::move(l.points));
               e["points3d"] = points(std::move(l.points3d));
               out.append(e);
             }
             return out;
           })
      .def("lines_json", &api::Drawing::linesJson)
      .def_property_readonly("stats", [](const api::Drawing& d) {
        const api::RenderStats& s = d.stats();
        py::dict r;
        r["strokes"] = s.strokes;
        r["visible_pieces"] = s.visiblePieces;
        r["isocline_seeds"] = s.isoclineSeeds;
        r["orthocline_seeds"] = s.orthoclineSeeds;
        r["strokes_cut"] = s.strokesCut;
        r["milliseconds"] = s.milliseconds;
        return r;
      });

  py::class_<api::Renderer>(m, "Renderer", "A prepared scene: view-independent work done once")
      .def(py::init([](const api::Scene& scene, int threads, int scale) {
             py::gil_scoped_release free;
             return std::make_unique<api::Renderer>(scene, api::RenderSettings{threads, scale});
           }),
           py::arg("scene"), py::kw_only(), py::arg("threads") = 0, py::arg("scale") = 2)
      .def(
          "render",
          [](const api::Renderer& r, const std::optional<api::Camera>& camera) {
            py::gil_scoped_release free;
            return camera ? r.render(*camera) : r.render();
          },
          py::arg("camera") = py::none())
      .def(
          "render_to",
          [](const api::Renderer& r, const api::Camera& camera, const std::string& path) {
            py::gil_scoped_release free;
            r.render(camera, path);
          },
          py::arg("camera"), py::arg("path"))
      .def("importance_maps",
           [](const api::Renderer& r) {
             py::list out;
             for (api::ImportanceMap& m : r.importanceMaps()) {
               py::dict e;
               e["object"] = m.object;
               e["face"] = m.face;
               e["domain"] = py::make_tuple(m.u0, m.u1, m.v0, m.v1);
               e["values"] = adopt(std::move(m.values), {m.height, m.width});
               e["raw"] = adopt(std::move(m.raw), {m.height, m.width});
               out.append(e);
             }
             return out;
           })
      .def("importance", &api::Renderer::importance, py::arg("object"), py::arg("face"), py::arg("u"), py::arg("v"))
      .def("mesh_importance",
           [](const api::Renderer& r, int object) {
             std::vector<float> v = r.meshImportance(object);
             const auto n = static_cast<py::ssize_t>(v.size());
             return adopt(std::move(v), {n});
           })
      .def("strokes", [](const api::Renderer& r) {
        py::list out;
        for (api::Stroke& s : r.strokes()) {
          py::dict e = placed(s.kind, s.object, s.face);
          e["points"] = points(std::move(s.points));
          e["uv"] = points(std::move(s.uv));
          out.append(e);
        }
        return out;
      });

  m.def("face_domain", &api::faceDomain, py::arg("scene"), py::arg("object"), py::arg("face"));
  m.def(
      "probe",
      [](const api::Scene& scene, int object, int face, double u, double v) {
        const api::SurfaceSample s = api::probe(scene, object, face, u, v);
        py::dict r;
        r["p"] = vec(s.p);
        r["su"] = vec(s.su);
        r["sv"] = vec(s.sv);
        r["suu"] = vec(s.suu);
        r["suv"] = vec(s.suv);
        r["svv"] = vec(s.svv);
        r["n"] = vec(s.n);
        r["nu"] = vec(s.nu);
        r["nv"] = vec(s.nv);
        r["k1"] = s.k1;
        r["k2"] = s.k2;
        r["degenerate"] = s.degenerate;
        return r;
      },
      py::arg("scene"), py::arg("object"), py::arg("face"), py::arg("u"), py::arg("v"));
  m.def("builtin_surfaces", &api::builtinSurfaces);
  m.def(
      "compare",
      [](const std::string& surface, const std::vector<int>& levels, int monteCarlo, std::uint64_t seed) {
        std::vector<api::CompareLevel> result;
        {
          py::gil_scoped_release free;
          result = api::compare(surface, levels, monteCarlo, seed);
        }
        py::list out;
        for (const api::CompareLevel& l : result) {
          py::dict e;
          e["n"] = l.n;
          e["triangles"] = l.triangles;
          e["mean_error"] = l.meanError;
          e["max_error"] = l.maxError;
          e["order"] = l.order ? py::object(py::float_(*l.order)) : py::none();
          e["edge_max_z"] = l.edgeMaxZ ? py::object(py::float_(*l.edgeMaxZ)) : py::none();
          e["edge_mean_z"] = l.edgeMeanZ ? py::object(py::float_(*l.edgeMeanZ)) : py::none();
          out.append(e);
        }
        return out;
      },
      py::arg("surface"), py::arg("levels") = std::vector<int>{8, 16, 32, 64}, py::arg("monte_carlo") = 0,
      py::arg("seed") = 1);
}
