// Scenarios in Python: terraclean.Scenario, terraclean.generate and the
// built-in examples. Rule violations raise terraclean.ScenarioError, which
// carries every problem with its JSON path.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <numbers>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "json_convert.hpp"
#include "terraclean/scenario/examples.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/scenario/summary.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;
using scenario::Object;
using scenario::Robot;
using scenario::Scenario;

namespace {

/// Raises terraclean.ScenarioError(message, source, problems).
void raise_scenario_error(const scenario::ScenarioError& error) {
  const py::module_ errors = py::module_::import("terraclean._errors");
  py::list problems;
  for (const scenario::Problem& problem : error.problems()) {
    problems.append(errors.attr("Problem")(problem.path, problem.rule, problem.value));
  }
  const py::object exception = errors.attr("ScenarioError")(error.what(), error.source(), problems);
  PyErr_SetObject(errors.attr("ScenarioError").ptr(), exception.ptr());
}

std::string describe(const Scenario& s) {
  return "<Scenario '" + s.name + "': " + (s.territory.is_circle() ? "circle" : "polygon") + " territory, " +
         std::to_string(s.objects.size()) + " objects>";
}

/// Sets one of terraclean.generate's keyword arguments.
void set_generator_option(scenario::GeneratorOptions& options, const std::string& key, const py::handle& value) {
  if (key == "seed") {
    options.seed = value.cast<std::uint64_t>();
  } else if (key == "objects") {
    options.objects = value.cast<int>();
  } else if (key == "territory") {
    scenario::parse_territory_spec(value.cast<std::string>(), options);
  } else if (key == "min_gap") {
    options.min_gap = value.cast<double>();
  } else if (key == "radius") {
    if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
      const auto range = value.cast<std::pair<double, double>>();
      options.radius_min = range.first;
      options.radius_max = range.second;
    } else {
      options.radius_min = options.radius_max = value.cast<double>();
    }
  } else if (key == "boundary_gap") {
    options.boundary_gap = value.cast<double>();
  } else if (key == "robot_gap") {
    options.robot_gap = value.cast<double>();
  } else if (key == "maneuver_radius") {
    options.robot.maneuver_radius = value.cast<double>();
  } else if (key == "layout") {
    options.layout = scenario::parse_layout(value.cast<std::string>());
  } else if (key == "ring_gap") {
    options.ring_gap = value.is_none() ? std::nullopt : std::optional<double>(value.cast<double>());
  } else if (key == "ring_radius") {
    options.ring_radius = value.is_none() ? std::nullopt : std::optional<double>(value.cast<double>());
  } else if (key == "inside") {
    options.inside = value.cast<int>();
  } else if (key == "robot_side") {
    options.robot_side = scenario::parse_robot_side(value.cast<std::string>());
  } else if (key == "jitter") {
    options.jitter = value.cast<double>();
  } else if (key == "clusters") {
    options.clusters = value.cast<int>();
  } else if (key == "cluster_size") {
    options.cluster_size = value.cast<int>();
  } else if (key == "gap_fraction") {
    options.gap_fraction = value.cast<double>();
  } else if (key == "against_line") {
    if (!py::isinstance<py::bool_>(value)) {
      throw py::cast_error("against_line must be a bool");
    }
    options.against_line = value.cast<bool>();
  } else if (key == "max_attempts") {
    options.max_attempts = value.cast<int>();
  } else if (key == "name") {
    options.name = value.is_none() ? "" : value.cast<std::string>();
  } else if (key == "time_limit") {
    options.time_limit = value.cast<double>();
  } else {
    throw py::type_error("generate() got an unexpected keyword argument '" + key + "'");
  }
}

}  // namespace

scenario::GeneratorOptions generator_options(const py::dict& kwargs) {
  scenario::GeneratorOptions options;
  for (const auto& [key_handle, value] : kwargs) {
    const std::string key = key_handle.cast<std::string>();
    try {
      set_generator_option(options, key, value);
    } catch (const py::cast_error&) {
      throw py::type_error("generate(): " + key + " has the wrong type or is out of range, got " +
                           py::repr(value).cast<std::string>());
    }
  }
  return options;
}

void bind_scenario(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) {
        std::rethrow_exception(pointer);
      }
    } catch (const scenario::ScenarioError& error) {
      raise_scenario_error(error);
    }
  });
  py::register_exception<scenario::GeneratorError>(m, "GeneratorError", PyExc_ValueError);
  py::register_exception<scenario::FileError>(m, "FileError", PyExc_OSError);

  py::class_<geometry::ConvexRegion>(m, "Territory", "The territory A: a disc or a convex polygon [m].")
      .def_property_readonly("is_circle", &geometry::ConvexRegion::is_circle)
      .def_property_readonly("center", [](const geometry::ConvexRegion& r) { return xy(r.center()); },
                             "Circle centre, or the polygon's vertex centroid [m].")
      .def_property_readonly("radius", &geometry::ConvexRegion::radius, "Circle radius [m]; 0 for a polygon.")
      .def_property_readonly("vertices",
                             [](const geometry::ConvexRegion& r) {
                               py::list vertices;
                               for (const auto& v : r.vertices()) {
                                 vertices.append(xy(v));
                               }
                               return vertices;
                             },
                             "Polygon vertices, counter-clockwise [m]; empty for a circle.")
      .def_property_readonly("area", &geometry::ConvexRegion::area, "[m^2]")
      .def("contains", [](const geometry::ConvexRegion& r, double x, double y) { return r.contains({x, y}); },
           "x"_a, "y"_a)
      .def("signed_distance",
           [](const geometry::ConvexRegion& r, double x, double y) { return r.signed_distance({x, y}); }, "x"_a,
           "y"_a, "Distance to the boundary [m]: negative inside, positive outside.");

  py::class_<Robot>(m, "Robot", "The differential-drive robot (read-only; edit via to_dict/from_dict).")
      .def_property_readonly("pose",
                             [](const Robot& r) {
                               return py::make_tuple(r.pose.position.x(), r.pose.position.y(), r.pose.heading);
                             },
                             "(x [m], y [m], heading [rad])")
      .def_readonly("maneuver_radius", &Robot::maneuver_radius, "R_MR [m]")
      .def_property_readonly("footprint",
                             [](const Robot& r) { return py::make_tuple(r.footprint.length, r.footprint.width); },
                             "(length, width) [m]")
      .def_property_readonly("circumradius", &Robot::circumradius, "[m]")
      .def_readonly("max_speed", &Robot::max_speed, "[m/s]")
      .def_readonly("max_angular_speed", &Robot::max_angular_speed, "[rad/s]")
      .def_readonly("max_acceleration", &Robot::max_acceleration, "[m/s^2]")
      .def_readonly("wheel_base", &Robot::wheel_base, "[m]")
      .def_readonly("mass", &Robot::mass, "[kg]")
      .def_readonly("marker_size", &Robot::marker_size, "[m]")
      .def_readonly("marker_height", &Robot::marker_height,
                    "Height of the marker above the floor, the robot's top [m]; 0: on the floor.");

  py::class_<Object>(m, "Object", "An object to push out (read-only).")
      .def_readonly("id", &Object::id)
      .def_property_readonly("position", [](const Object& o) { return xy(o.position); }, "[m]")
      .def_readonly("radius", &Object::radius, "Circumscribed radius [m].")
      .def_property_readonly("shape",
                             [](const Object& o) { return o.shape == scenario::ObjectShape::box ? "box" : "circle"; })
      .def_property_readonly("size", [](const Object& o) { return xy(o.size); }, "Box (width, height) [m].")
      .def_readonly("angle", &Object::angle, "Box orientation [rad].")
      .def_readonly("mass", &Object::mass, "[kg]")
      .def("__repr__", [](const Object& o) {
        return "<Object '" + o.id + "' at (" + std::to_string(o.position.x()) + ", " +
               std::to_string(o.position.y()) + "), r=" + std::to_string(o.radius) + ">";
      });

  py::class_<Scenario>(m, "Scenario",
                       "A cleaning task: territory, robot and objects. Immutable and always valid: build one with "
                       "load(), from_dict(), from_json() or generate().")
      .def_static(
          "load", [](const py::object& path) { return scenario::load_scenario(fspath(path)); }, "path_or_example"_a,
          "Load a scenario file, or a built-in example by name (see examples()).")
      .def_static(
          "from_dict",
          [](const py::handle& data, const std::string& source) {
            return scenario::scenario_from_json(to_json(data), source);
          },
          "data"_a, "source"_a = "<dict>", "Build from a dict in the scenario file format; raises ScenarioError.")
      .def_static(
          "from_json", [](const std::string& text, const std::string& source) {
            return scenario::parse_scenario(text, source);
          },
          "text"_a, "source"_a = "<string>")
      .def("to_dict", [](const Scenario& s) { return to_python(scenario::scenario_to_json(s)); },
           "Every field, as the file format has it.")
      .def("to_json", &scenario::dump_scenario, "The canonical file text (same bytes on every machine).")
      .def(
          "save", [](const Scenario& s, const py::object& path) { scenario::save_scenario(s, fspath(path)); },
          "path"_a, "Write the file atomically.")
      .def("summary", &scenario::summarize)
      .def_property_readonly("smallest_gap", &scenario::smallest_object_gap,
                             "Smallest edge-to-edge gap between objects [m] (inf with fewer than two).")
      .def_readonly("name", &Scenario::name)
      .def_readonly("territory", &Scenario::territory)
      .def_readonly("line_width", &Scenario::line_width, "[m]")
      .def_readonly("robot", &Scenario::robot)
      .def_readonly("objects", &Scenario::objects)
      .def_readonly("time_limit", &Scenario::time_limit, "[s]")
      .def_property_readonly("time_step", [](const Scenario& s) { return s.physics.time_step; }, "[s]")
      .def_property_readonly("floor_friction", [](const Scenario& s) { return s.physics.floor_friction; })
      .def_property_readonly("object_friction", [](const Scenario& s) { return s.physics.object_friction; })
      .def("__repr__", &describe)
      .def("__eq__",
           [](const Scenario& a, const py::object& b) {
             return py::isinstance<Scenario>(b) &&
                    scenario::dump_scenario(a) == scenario::dump_scenario(b.cast<const Scenario&>());
           })
      .def("__hash__", [](const Scenario& s) { return py::hash(py::str(scenario::dump_scenario(s))); })
      .def(py::pickle([](const Scenario& s) { return scenario::dump_scenario(s); },
                      [](const std::string& text) { return scenario::parse_scenario(text, "<pickle>"); }));

  m.def(
      "generate", [](const py::kwargs& kwargs) { return scenario::generate(generator_options(kwargs)); },
      "Random valid scenario (see terraclean.generate).");
  m.def(
      "examples",
      [] {
        py::list list;
        for (const scenario::Example& example : scenario::examples()) {
          list.append(py::make_tuple(std::string(example.name), std::string(example.description)));
        }
        return list;
      },
      "(name, description) of every built-in example.");
  m.def(
      "example_json",
      [](const std::string& name) {
        const scenario::Example* example = scenario::find_example(name);
        if (example == nullptr) {
          throw py::key_error("no built-in example named '" + name + "'");
        }
        return std::string(example->json);
      },
      "name"_a);
  m.attr("DEFAULT_RING_GAP") = scenario::kDefaultRingGap;
  m.attr("DEFAULT_MANEUVER_RADIUS") = scenario::Robot{}.maneuver_radius;  // R_MR [m], the C++ default
  m.attr("SCENARIO_FORMAT") = std::string(scenario::kScenarioFormat);
  m.attr("SCENARIO_VERSION") = scenario::kScenarioVersion;
}

}  // namespace terraclean::bindings
