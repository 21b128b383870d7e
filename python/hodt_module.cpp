// SPDX-License-Identifier: GPL-3.0-or-later
// The compiled part of `import hodt` (hodt._hodt): numpy arrays in and out of the library's one
// entry point (hodt::triangulate), its measure registry, the readers, OrderK and the regions.
// The Python package (python/hodt/__init__.py) wraps it: the result class, the exceptions,
// to_meshio. The solvers run without the GIL; every call back into Python (progress, a user
// measure) takes it, checks for Ctrl-C and, on an exception, cancels the run through the
// library's progress callback; the exception is raised once the library has returned.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hodt/domain.hpp"
#include "hodt/error.hpp"
#include "hodt/io.hpp"
#include "hodt/measure.hpp"
#include "hodt/nondecomposable.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "hodt/triangulate.hpp"
#include "hodt/triangulation.hpp"

namespace py = pybind11;

namespace {

using F64Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using I64Array = py::array_t<long long, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The error classes live in Python (hodt/_errors.py) so that they carry attributes.
[[noreturn]] void raise_input_error(const std::string& message, const std::string& file,
                                    long line) {
  py::object cls = py::module_::import("hodt._errors").attr("InputError");
  py::object f = file.empty() ? py::object(py::none()) : py::object(py::str(file));
  py::object l = line > 0 ? py::object(py::int_(line)) : py::object(py::none());
  py::object e = cls(message, f, l);
  PyErr_SetObject(cls.ptr(), e.ptr());
  throw py::error_already_set();
}

// Points as (n, 2) or (n, 3) float64 (other dtypes, float32 and non-contiguous arrays are
// converted); the third column is z.
struct Coords {
  std::vector<hodt::Point2> xy;
  std::vector<double> z;
};

Coords read_coords(const py::object& obj, const char* what, bool allow_z = true) {
  F64Array a;
  try {
    a = F64Array::ensure(obj);
  } catch (const py::error_already_set&) {
    throw;
  }
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an array of numbers");
  }
  if (a.ndim() != 2 || (a.shape(1) != 2 && !(allow_z && a.shape(1) == 3)))
    throw py::value_error(std::string(what) + ": expected shape (n, 2)" +
                          (allow_z ? " or (n, 3)" : "") + ", got " + shape_text(a));
  const auto n = static_cast<std::size_t>(a.shape(0));
  const std::size_t w = static_cast<std::size_t>(a.shape(1));
  const double* d = a.data();
  Coords c;
  c.xy.resize(n);
  if (w == 3) c.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    c.xy[i] = {d[i * w], d[i * w + 1]};
    if (w == 3) c.z[i] = d[i * w + 2];
  }
  return c;
}

std::vector<double> read_z(const py::object& obj, std::size_t n) {
  F64Array a = F64Array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error("z: expected an array of numbers");
  }
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw py::value_error("z: expected shape (" + std::to_string(n) + ",), got " + shape_text(a));
  return {a.data(), a.data() + n};
}

template <std::size_t W>
std::vector<std::array<int, W>> read_indices(const py::object& obj, const char* what) {
  I64Array a = I64Array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an array of integers");
  }
  if (a.ndim() != 2 || a.shape(1) != static_cast<py::ssize_t>(W))
    throw py::value_error(std::string(what) + ": expected shape (m, " + std::to_string(W) +
                          "), got " + shape_text(a));
  std::vector<std::array<int, W>> out(static_cast<std::size_t>(a.shape(0)));
  const long long* d = a.data();
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = 0; j < W; ++j) {
      const long long v = d[i * W + j];
      if (v < 0 || v > std::numeric_limits<int>::max())
        throw py::value_error(std::string(what) + "[" + std::to_string(i) + "]: index " +
                              std::to_string(v) + " out of range");
      out[i][j] = static_cast<int>(v);
    }
  return out;
}

// A vector moved into a numpy array without a copy: the array owns it through a capsule.
template <typename T, std::size_t W>
py::array_t<T> owned_array(std::vector<std::array<T, W>>&& v) {
  auto* heap = new std::vector<std::array<T, W>>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<std::array<T, W>>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(heap->size()), static_cast<py::ssize_t>(W)},
                        heap->empty() ? nullptr : heap->front().data(), owner);
}
template <typename T>
py::array_t<T> owned_array(std::vector<T>&& v) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(heap->size())}, heap->data(), owner);
}

py::array_t<int> pairs_array(const std::vector<std::array<int, 2>>& v) {
  py::array_t<int> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = v[i][0];
    m(static_cast<py::ssize_t>(i), 1) = v[i][1];
  }
  return a;
}

py::array_t<double> points_array(const hodt::Domain& d) {
  const std::size_t n = d.size(), w = d.has_z() ? 3 : 2;
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(w)});
  double* p = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    p[i * w] = d.points()[i].x;
    p[i * w + 1] = d.points()[i].y;
    if (w == 3) p[i * w + 2] = d.z()[i];
  }
  return a;
}

hodt::Domain domain_from(const py::object& vertices, const py::object& segments,
                         const py::object& holes, const py::object& z) {
  Coords c = read_coords(vertices, "vertices");
  if (!z.is_none()) {
    if (!c.z.empty()) throw py::value_error("z given twice: vertices has 3 columns and z is set");
    c.z = read_z(z, c.xy.size());
  }
  std::vector<hodt::Point2> hole_points;
  if (!holes.is_none()) hole_points = read_coords(holes, "holes", false).xy;
  if (segments.is_none()) {
    if (!hole_points.empty()) throw py::value_error("holes: a point set (no segments) has none");
    py::gil_scoped_release nogil;  // the validation sorts the points
    return hodt::Domain::point_set(std::move(c.xy), std::move(c.z));
  }
  std::vector<std::pair<int, int>> seg;
  for (const auto& s : read_indices<2>(segments, "segments")) seg.emplace_back(s[0], s[1]);
  py::gil_scoped_release nogil;
  return hodt::Domain::from_segments(std::move(c.xy), std::move(c.z), std::move(seg),
                                     std::move(hole_points));
}

// ---- calls back into Python from a run without the GIL ----

// The first Python exception of a run (a callback's, or KeyboardInterrupt), kept until the
// library returns. Every callback after it answers "cancel" without calling Python.
struct Guard {
  std::mutex mutex;
  std::atomic<bool> failed{false};
  std::optional<py::error_already_set> error;  // touched with the GIL held only

  // With the GIL held. False when the run must stop.
  bool check_signals() {
    if (failed.load()) return false;
    if (PyErr_CheckSignals() != 0) {
      store(py::error_already_set());
      return false;
    }
    return true;
  }
  void store(py::error_already_set&& e) {
    if (!error) error.emplace(std::move(e));
    failed.store(true);
  }
};

hodt::ProgressCallback progress_callback(Guard& guard, const py::object& progress) {
  // By pointer: the library copies the callback without the GIL (a py::object copy would
  // touch the reference count); the object outlives the run (triangulate_py's argument).
  const py::object* fn = &progress;
  return [&guard, fn](std::string_view stage, std::size_t done, std::size_t total) {
    if (guard.failed.load()) return false;
    py::gil_scoped_acquire gil;
    if (!guard.check_signals()) return false;
    if (fn->is_none()) return true;
    try {
      py::object r = (*fn)(py::str(stage.data(), stage.size()), done, total);
      if (!r.is_none() && !r.cast<bool>()) return false;  // an explicit False cancels
    } catch (py::error_already_set& e) {
      guard.store(std::move(e));
      return false;
    }
    return true;
  };
}

hodt::Combine combine_of(const std::string& s) {
  if (s == "sum") return hodt::Combine::Sum;
  if (s == "max") return hodt::Combine::Max;
  if (s == "min") return hodt::Combine::Min;
  throw py::value_error("combine: expected 'sum', 'max' or 'min', got '" + s + "'");
}
hodt::Sense sense_of(const std::string& s) {
  if (s == "min" || s == "minimize") return hodt::Sense::Minimize;
  if (s == "max" || s == "maximize") return hodt::Sense::Maximize;
  throw py::value_error("sense: expected 'min' or 'max', got '" + s + "'");
}

// Thrown out of the library by a user measure's cost after a Python exception (kept in the
// Guard): the solvers carry exceptions out (oneTBB's loops included), and a value made up
// instead would reach the result's self-check.
struct PythonCallbackError {};

// A Python cost called with the GIL (taken per call); an exception stops the run.
template <typename View>
std::function<double(const View&)> python_cost(Guard& guard, const py::object& cost) {
  const py::object* fn = &cost;  // by pointer, as in progress_callback
  return [&guard, fn](const View& v) -> double {
    if (guard.failed.load()) throw PythonCallbackError{};
    py::gil_scoped_acquire gil;
    if (!guard.check_signals()) throw PythonCallbackError{};
    try {
      return (*fn)(v).template cast<double>();
    } catch (py::error_already_set& e) {
      guard.store(std::move(e));
    } catch (const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError, "the measure's cost must return a number");
      guard.store(py::error_already_set());
    }
    throw PythonCallbackError{};
  };
}

py::dict result_dict(hodt::TriangulateResult&& r) {
  py::dict d;
  d["status"] = static_cast<int>(r.status);
  d["measure"] = r.measure;
  d["k"] = r.k;
  d["value"] = r.value;
  d["optimal"] = r.optimal;
  d["bound"] = r.bound ? py::object(py::float_(*r.bound)) : py::object(py::none());
  d["bound_is_upper"] = r.bound_is_upper;
  d["lowest_order"] =
      r.lowest_order ? py::object(py::int_(*r.lowest_order)) : py::object(py::none());
  d["culprit_boundary"] = r.culprit_boundary;
  d["culprit_components"] = r.culprit_components;
  d["max_order"] = r.triangulation.max_order;
  d["triangles"] = owned_array(std::move(r.triangulation.triangles));
  d["orders"] = owned_array(std::move(r.triangulation.orders));
  return d;
}

// triangulate(domain, k, measure, threads, progress, max_components, find_lowest_order):
// measure is a name, or (kind, name, combine, sense, needs_z, needs_order, no_edge_value, cost)
// with kind "triangle" or "pair".
py::dict triangulate_py(const hodt::Domain& domain, int k, const py::object& measure,
                        unsigned threads, const py::object& progress, std::size_t max_components,
                        bool find_lowest_order) {
  Guard guard;
  hodt::TriangulateOptions opt;
  opt.threads = threads;
  opt.max_components = max_components;
  opt.find_lowest_order = find_lowest_order;
  opt.progress = progress_callback(guard, progress);
  hodt::TriangulateResult r;
  if (py::isinstance<py::str>(measure)) {
    const std::string name = measure.cast<std::string>();
    py::gil_scoped_release nogil;
    r = hodt::triangulate(domain, k, name, opt);
  } else {
    auto t = measure.cast<py::tuple>();
    const std::string kind = t[0].cast<std::string>();
    if (kind == "triangle") {
      hodt::Measure m;
      m.name = t[1].cast<std::string>();
      m.combine = combine_of(t[2].cast<std::string>());
      m.sense = sense_of(t[3].cast<std::string>());
      m.needs_z = t[4].cast<bool>();
      m.needs_order = t[5].cast<bool>();
      const py::object cost = t[7];
      m.cost = python_cost<hodt::TriangleView>(guard, cost);
      py::gil_scoped_release nogil;
      try {
        r = hodt::triangulate(domain, k, m, opt);
      } catch (const PythonCallbackError&) {
      }
    } else {
      hodt::PairMeasure m;
      m.name = t[1].cast<std::string>();
      m.combine = combine_of(t[2].cast<std::string>());
      m.sense = sense_of(t[3].cast<std::string>());
      m.needs_z = t[4].cast<bool>();
      m.no_edge_value = t[6].cast<double>();
      const py::object cost = t[7];
      m.cost = python_cost<hodt::QuadView>(guard, cost);
      py::gil_scoped_release nogil;
      try {
        r = hodt::triangulate(domain, k, m, opt);
      } catch (const PythonCallbackError&) {
      }
    }
  }
  if (guard.error) {
    py::error_already_set e = std::move(*guard.error);
    guard.error.reset();
    throw e;
  }
  return result_dict(std::move(r));
}

py::tuple point_tuple(const hodt::Point2& p) {
  return py::make_tuple(p.x, p.y);
}

}  // namespace

PYBIND11_MODULE(_hodt, m) {
  m.doc() = "The compiled part of hodt (use the package `hodt`).";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hodt::InputError& e) {
      try {
        raise_input_error(e.what(), e.file(), e.line());
      } catch (py::error_already_set& err) {
        err.restore();
      }
    }
  });

  py::class_<hodt::Domain>(m, "Domain", R"doc(
A validated input domain: points (x, y, optional z), an outer boundary, interior segments and
hole points, as `hodt triangulate` reads them from a file.

Domain(vertices, segments=None, holes=None, z=None)
    vertices: (n, 2) or (n, 3) array-like of numbers (converted to float64; the third column
        is z); segments: None (a point set: the domain is the convex hull) or (m, 2) integer
        pairs of vertex indices forming one closed outer cycle plus interior segments (as a
        .poly file); holes: (h, 2) hole points; z: (n,) elevations.
    Raises hodt.InputError (a ValueError) naming the offending indices: fewer than 3 points,
    NaN or infinite coordinates, duplicate points, all points collinear, crossing segments...
Domain.polygon(vertices, z=None): a simple polygon given by its vertices in order.)doc")
      .def(py::init(&domain_from), py::arg("vertices"), py::arg("segments") = py::none(),
           py::arg("holes") = py::none(), py::arg("z") = py::none())
      .def_static(
          "polygon",
          [](const py::object& vertices, const py::object& z) {
            Coords c = read_coords(vertices, "vertices");
            if (!z.is_none()) c.z = read_z(z, c.xy.size());
            return hodt::Domain::polygon(std::move(c.xy), std::move(c.z));
          },
          py::arg("vertices"), py::arg("z") = py::none(),
          "A simple polygon from its (n, 2) or (n, 3) vertices in order (either orientation).")
      .def("__len__", &hodt::Domain::size)
      .def_property_readonly("points", &points_array,
                             "(n, 2) float64, or (n, 3) with z: the vertices in input order")
      .def_property_readonly("has_z", &hodt::Domain::has_z)
      .def_property_readonly("is_point_set", &hodt::Domain::is_point_set)
      .def_property_readonly("is_simple_polygon", &hodt::Domain::is_simple_polygon)
      .def_property_readonly(
          "boundary",
          [](const hodt::Domain& d) { return owned_array(std::vector<int>(d.boundary())); },
          "(b,) int32: the outer boundary cycle, counter-clockwise (empty for a point set)")
      .def_property_readonly(
          "segments",
          [](const hodt::Domain& d) {
            std::vector<std::array<int, 2>> s;
            for (const auto& [a, b] : d.segments()) s.push_back({a, b});
            return pairs_array(s);
          },
          "(s, 2) int32: the interior segments")
      .def_property_readonly(
          "holes",
          [](const hodt::Domain& d) {
            py::array_t<double> a({static_cast<py::ssize_t>(d.holes().size()), py::ssize_t{2}});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < d.holes().size(); ++i) {
              w(static_cast<py::ssize_t>(i), 0) = d.holes()[i].x;
              w(static_cast<py::ssize_t>(i), 1) = d.holes()[i].y;
            }
            return a;
          },
          "(h, 2) float64: the hole points")
      .def("__repr__", [](const hodt::Domain& d) {
        return "hodt.Domain(" + std::to_string(d.size()) + " points" +
               (d.has_z() ? " with z" : "") +
               (d.is_point_set() ? ", a point set"
                                 : ", boundary of " + std::to_string(d.boundary().size())) +
               ")";
      });

  m.def(
      "read",
      [](const std::string& path, const std::string& format) {
        py::gil_scoped_release nogil;
        return hodt::read_domain(path, format);
      },
      py::arg("path"), py::arg("format") = "", R"doc(
read(path, format="") -> hodt.Domain

Reads a domain from a file in any format the command line reads, chosen by the extension
(.poly, .node, .xyz, .txt, .csv) or by `format`. Raises hodt.InputError with .file and .line.)doc");

  m.def(
      "_point_set",
      [](const py::object& points) {
        Coords c = read_coords(points, "points");
        py::gil_scoped_release nogil;
        return hodt::Domain::point_set(std::move(c.xy), std::move(c.z));
      },
      py::arg("points"));

  m.def("_triangulate", &triangulate_py, py::arg("domain"), py::arg("k"), py::arg("measure"),
        py::arg("threads"), py::arg("progress"), py::arg("max_components"),
        py::arg("find_lowest_order"));

  m.def("_points_array", &points_array);

  m.def(
      "measures",
      [] {
        std::vector<std::string> names;
        for (const auto& mi : hodt::measures()) names.push_back(mi.name);
        return names;
      },
      "measures() -> list of str: the names of the built-in measures, in the contract's order.");

  m.def(
      "_measure_info",
      [](const std::string& name) {
        const hodt::MeasureInfo& mi = hodt::measure_info(name);
        py::dict d;
        d["name"] = mi.name;
        d["sense"] = mi.sense == hodt::Sense::Minimize ? "min" : "max";
        d["needs_z"] = mi.needs_z;
        d["integral"] = mi.integral;
        d["description"] = mi.description;
        return d;
      },
      py::arg("name"));

  m.def(
      "order",
      [](const py::object& points, const py::object& triangles) {
        Coords c = read_coords(points, "points");
        auto tris = read_indices<3>(triangles, "triangles");
        for (std::size_t i = 0; i < tris.size(); ++i)
          for (int v : tris[i])
            if (static_cast<std::size_t>(v) >= c.xy.size())
              throw py::value_error("triangles[" + std::to_string(i) + "]: index " +
                                    std::to_string(v) + " out of range for " +
                                    std::to_string(c.xy.size()) + " points");
        std::vector<int> o;
        {
          py::gil_scoped_release nogil;
          o = hodt::triangle_orders(c.xy, tris);
        }
        return owned_array(std::move(o));
      },
      py::arg("points"), py::arg("triangles"), R"doc(
order(points, triangles) -> (m,) int32

The order of each triangle: the number of points strictly inside its circumcircle (a point on
the circle is not inside). points: (n, 2) or (n, 3) array-like; triangles: (m, 3) integer
indices into points.)doc");

  py::class_<hodt::TriangleView>(m, "TriangleView", R"doc(
A triangle as a user measure sees it: corners a, b, c (input indices, counter-clockwise),
p(i) -> (x, y) of corner i (0, 1, 2), z(i) its elevation, order (-1 unless the measure sets
needs_order), boundary_edge (3 bools: edge i joins corner i and corner (i + 1) % 3).)doc")
      .def_readonly("a", &hodt::TriangleView::a)
      .def_readonly("b", &hodt::TriangleView::b)
      .def_readonly("c", &hodt::TriangleView::c)
      .def_readonly("order", &hodt::TriangleView::order)
      .def_property_readonly(
          "corners", [](const hodt::TriangleView& t) { return py::make_tuple(t.a, t.b, t.c); })
      .def_property_readonly("boundary_edge",
                             [](const hodt::TriangleView& t) {
                               return py::make_tuple(t.boundary_edge[0], t.boundary_edge[1],
                                                     t.boundary_edge[2]);
                             })
      .def("p",
           [](const hodt::TriangleView& t, int i) {
             if (i < 0 || i > 2) throw py::index_error("corner 0, 1 or 2");
             return point_tuple(t.p(i));
           })
      .def("z", [](const hodt::TriangleView& t, int i) {
        if (i < 0 || i > 2) throw py::index_error("corner 0, 1 or 2");
        if (t.z->empty()) throw py::value_error("the domain has no z");
        return (*t.z)[static_cast<std::size_t>(i == 0 ? t.a : i == 1 ? t.b : t.c)];
      });

  py::class_<hodt::QuadView>(m, "QuadView", R"doc(
Two triangles sharing the interior edge a-b, as a user pair measure sees them: (a, b, c) and
(b, a, d), both counter-clockwise; p(v) -> (x, y) and z(v) of input index v.)doc")
      .def_readonly("a", &hodt::QuadView::a)
      .def_readonly("b", &hodt::QuadView::b)
      .def_readonly("c", &hodt::QuadView::c)
      .def_readonly("d", &hodt::QuadView::d)
      .def("p",
           [](const hodt::QuadView& q, int v) {
             if (v < 0 || static_cast<std::size_t>(v) >= q.points->size())
               throw py::index_error("vertex index out of range");
             return point_tuple(q.p(v));
           })
      .def("z", [](const hodt::QuadView& q, int v) {
        if (q.z->empty()) throw py::value_error("the domain has no z");
        if (v < 0 || static_cast<std::size_t>(v) >= q.z->size())
          throw py::index_error("vertex index out of range");
        return q.height(v);
      });

  // OrderK with the regions of its fixed edges (built on first use).
  struct PyOrderK {
    hodt::OrderK ok;
    std::unique_ptr<hodt::FixedEdgePartition> partition;
    std::mutex mutex;
    int requested;  // max_k as given (ok.max_k() is clamped to n - 3)
    PyOrderK(hodt::OrderK&& o, int max_k) : ok(std::move(o)), requested(max_k) {}
    // A query's k: up to max_k as given; beyond n - 3 every order is n - 3's (as the CLI).
    int query_k(int k) const {
      if (k < 0 || k > requested)
        throw py::value_error("k = " + std::to_string(k) +
                              ": expected 0 <= k <= max_k = " + std::to_string(requested));
      return std::min(k, ok.max_k());
    }
  };
  py::class_<PyOrderK>(m, "OrderK", R"doc(
OrderK(points, max_k=5, threads=0): the useful order-<=max_k edges and triangles of a point set
(`hodt edges`, `hodt triangles`). points: (n, 2) or (n, 3) array-like (z ignored), validated
like a Domain (hodt.InputError). The build runs without the GIL; threads=0 uses every core.
Queries take k with 0 <= k <= max_k (beyond n - 3, every k gives n - 3's answer).)doc")
      .def(py::init([](const py::object& points, int max_k, unsigned threads) {
             if (max_k < 0) throw py::value_error("max_k must be >= 0");
             Coords c = read_coords(points, "points");
             // The Domain's validation: finite, distinct, not all collinear.
             py::gil_scoped_release nogil;
             hodt::Domain d = hodt::Domain::point_set(std::move(c.xy));
             return std::make_unique<PyOrderK>(hodt::OrderK(d.points(), max_k, threads), max_k);
           }),
           py::arg("points"), py::arg("max_k") = 5, py::arg("threads") = 0)
      .def_property_readonly("max_k", [](const PyOrderK& o) { return o.requested; })
      .def("__len__", [](const PyOrderK& o) { return o.ok.size(); })
      .def(
          "useful_edges",
          [](const PyOrderK& o, int k) {
            k = o.query_k(k);
            return pairs_array(o.ok.useful_edges(k));
          },
          py::arg("k"), "useful_edges(k) -> (e, 2) int32: the useful order-k edges, a < b, sorted")
      .def(
          "fixed_edges",
          [](const PyOrderK& o, int k) {
            k = o.query_k(k);
            return pairs_array(o.ok.fixed_edges(k));
          },
          py::arg("k"),
          "fixed_edges(k) -> (e, 2) int32: the fixed order-k edges (useful edges no other useful "
          "edge crosses; in every order-k triangulation), a < b, sorted")
      .def(
          "triangles",
          [](const PyOrderK& o, int k) {
            k = o.query_k(k);
            auto t = o.ok.useful_triangles(k);
            py::array_t<int> tris({static_cast<py::ssize_t>(t.size()), py::ssize_t{3}});
            py::array_t<int> orders(static_cast<py::ssize_t>(t.size()));
            auto w = tris.mutable_unchecked<2>();
            auto wo = orders.mutable_unchecked<1>();
            for (std::size_t i = 0; i < t.size(); ++i) {
              const auto j = static_cast<py::ssize_t>(i);
              w(j, 0) = t[i].a, w(j, 1) = t[i].b, w(j, 2) = t[i].c, wo(j) = t[i].order;
            }
            return py::make_tuple(tris, orders);
          },
          py::arg("k"),
          "triangles(k) -> ((t, 3) int32, (t,) int32): the useful order-k triangles (empty, "
          "order <= k, three useful edges), a < b < c, sorted, and their orders (`hodt "
          "triangles`)")
      .def(
          "regions",
          [](PyOrderK& o, int k) {
            k = o.query_k(k);
            std::vector<hodt::Region> regions;
            {
              py::gil_scoped_release nogil;
              std::lock_guard<std::mutex> lock(o.mutex);
              if (!o.partition) o.partition = std::make_unique<hodt::FixedEdgePartition>(o.ok);
              // (the partition's max_k is ok's: k was clamped to it)
              regions = o.partition->regions(k);
            }
            py::list out;
            for (auto& r : regions) {
              py::dict d;
              d["boundary"] = owned_array(std::move(r.boundary));
              d["size"] = r.size;
              py::list comps;
              for (auto& c : r.components) {
                py::dict dc;
                dc["vertices"] = owned_array(std::move(c.vertices));
                dc["edges"] = pairs_array(c.edges);
                comps.append(dc);
              }
              d["components"] = comps;
              out.append(d);
            }
            return out;
          },
          py::arg("k"), R"doc(
regions(k) -> list of dict: the faces of the fixed order-k edges inside the convex hull (`hodt
analyze --regions`), each {"boundary": (b,) int32 counter-clockwise walk, "size": Delaunay
triangles inside, "components": [{"vertices": (v,) int32, "edges": (e, 2) int32}, ...]}.)doc");
}
