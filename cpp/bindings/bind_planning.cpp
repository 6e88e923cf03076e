// Planning in Python: terraclean.plan() and the Plan it returns, which keeps
// its scenario so that it can draw itself.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <numbers>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "json_convert.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/planning/plan_summary.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/render/plan_overlay.hpp"
#include "terraclean/scenario/file_io.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;
using planning::Plan;
using planning::Push;
using planning::Remaining;

namespace {

/// A plan together with the scenario it was made for.
struct PlannedScenario {
  scenario::Scenario scenario;
  Plan plan;
};

py::array_t<double> points(const std::vector<geometry::Vec2>& path) {
  py::array_t<double> array({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(2)});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    view(static_cast<py::ssize_t>(i), 0) = path[i].x();
    view(static_cast<py::ssize_t>(i), 1) = path[i].y();
  }
  return array;
}

py::bytes plan_png(const PlannedScenario& planned, int width_px) {
  const auto options = picture_options(width_px);
  return png_bytes(without_gil([&] { return render::render_plan(planned.scenario, planned.plan, options); }));
}

/// The algorithm named by `value`: 1, 2, 3 (the paper's) or "extended"
/// (also 4, and the file names "single_object", "minimal", "primitive").
planning::Algorithm algorithm_of(const py::object& value) {
  if (py::isinstance<py::str>(value)) {
    const std::string name = value.cast<std::string>();
    if (const auto algorithm = planning::algorithm_from_string(name)) {
      return *algorithm;
    }
    throw py::value_error("algorithm must be 1, 2, 3 or 'extended', got '" + name + "'");
  }
  if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) {
    const long number = value.cast<long>();
    if (number >= 1 && number <= 4) {
      return static_cast<planning::Algorithm>(number);
    }
  }
  throw py::value_error("algorithm must be 1, 2, 3 or 'extended', got " + py::repr(value).cast<std::string>());
}

planning::PlannerConfig config_for(const py::object& algorithm, double angle_step_deg,
                                   const std::optional<double>& grid, bool group_pushes) {
  if (!(angle_step_deg > 0.0 && angle_step_deg <= 180.0)) {
    throw py::value_error("angle_step_deg must be in (0, 180], got " + std::to_string(angle_step_deg));
  }
  if (grid && !(*grid > 0.0 && std::isfinite(*grid))) {
    throw py::value_error("grid must be a cell size in metres > 0, or None for the default, got " +
                          std::to_string(*grid));
  }
  planning::PlannerConfig config;
  config.algorithm = algorithm_of(algorithm);
  if (!group_pushes && config.algorithm != planning::Algorithm::extended) {
    throw py::value_error("group_pushes=False applies to algorithm='extended' only");
  }
  config.angle_step = angle_step_deg * std::numbers::pi / 180.0;
  config.grid_resolution = grid.value_or(0.0);
  config.extended.group_pushes = group_pushes;
  return config;
}

/// Raises terraclean.PreconditionError(message, precondition).
void raise_precondition_error(const planning::PreconditionError& error) {
  const py::object type = py::module_::import("terraclean._errors").attr("PreconditionError");
  const py::object exception = type(error.what(), error.precondition());
  PyErr_SetObject(type.ptr(), exception.ptr());
}

}  // namespace

void bind_planning(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) {
        std::rethrow_exception(pointer);
      }
    } catch (const planning::PreconditionError& error) {
      raise_precondition_error(error);
    }
  });

  py::class_<Push>(m, "Push", "One push along a clear corridor (read-only). Lengths in metres, angles in radians.")
      .def_readonly("object", &Push::object, "Object id.")
      .def_property_readonly(
          "kind", [](const Push& p) { return std::string(planning::to_string(p.kind)); },
          "'out' (the paper's push), 'group' (out, carrying `carried` ahead of it) or 'relocate' (moved "
          "`distance` and left on the territory).")
      .def_readonly("carried", &Push::carried, "Group pushes: ids of the objects carried out with this one.")
      .def_readonly("distance", &Push::distance, "Relocations: how far the object's centre moves [m]; else 0.")
      .def_readonly("direction", &Push::direction, "Push heading in the world frame [rad].")
      .def_readonly("rotation", &Push::rotation, "Signed angle from the minimal corridor [rad].")
      .def_property_readonly("start", [](const Push& p) { return xy(p.start); }, "Start place S [m].")
      .def_readonly("corridor_length", &Push::corridor_length,
                    "From the object's centre to the boundary; a relocation's distance [m].")
      .def_readonly("corridor_width", &Push::corridor_width, "max(2 r, 2 R_MR) [m].")
      .def_property_readonly("path", [](const Push& p) { return points(p.path); },
                             "Robot path to the start place, an (N, 2) array [m].")
      .def_property_readonly("object_final", [](const Push& p) { return xy(p.object_final); })
      .def_property_readonly("robot_final", [](const Push& p) { return xy(p.robot_final); })
      .def_property_readonly("path_length", [](const Push& p) { return planning::path_length(p.path); }, "[m]")
      .def("__repr__", [](const Push& p) {
        return "<Push " + p.object + " (" + std::string(planning::to_string(p.kind)) + "): heading " +
               std::to_string(p.direction * 180.0 / std::numbers::pi) +
               " deg, rotation " + std::to_string(p.rotation * 180.0 / std::numbers::pi) + " deg>";
      });

  py::class_<Remaining>(m, "Remaining", "An object left on the territory, and why (read-only).")
      .def_readonly("object", &Remaining::object)
      .def_property_readonly("reason", [](const Remaining& r) { return std::string(planning::to_string(r.reason)); },
                             "no_clear_corridor, start_outside, start_blocked or no_path.")
      .def("__repr__", [](const Remaining& r) {
        return "<Remaining " + r.object + ": " + std::string(planning::to_string(r.reason)) + ">";
      });

  py::class_<PlannedScenario>(m, "Plan",
                              "The pushes that clear a scenario under the kinematic push model, and the objects that "
                              "could not be pushed. Made by terraclean.plan().")
      .def_property_readonly("outcome",
                             [](const PlannedScenario& p) { return std::string(planning::to_string(p.plan.outcome)); },
                             "'cleared' or 'impossible'.")
      .def_property_readonly(
          "algorithm", [](const PlannedScenario& p) { return static_cast<int>(p.plan.algorithm); },
          "1, 2 or 3 (the paper's algorithms), or 4 (extended).")
      .def_property_readonly("pushes", [](const PlannedScenario& p) { return p.plan.pushes; })
      .def_property_readonly("remaining", [](const PlannedScenario& p) { return p.plan.remaining; })
      .def_property_readonly("scenario", [](const PlannedScenario& p) { return p.scenario; })
      .def_property_readonly(
          "stats", [](const PlannedScenario& p) { return to_python(planning::plan_to_json(p.plan)["stats"]); },
          "planning_ms, astar_expansions, decisions, candidates, relocations, search_nodes, and bound (the "
          "relocation search's bound that ran out, or None).")
      .def("to_dict", [](const PlannedScenario& p) { return to_python(planning::plan_to_json(p.plan)); },
           "The plan as the terraclean-plan JSON document.")
      .def("to_json", [](const PlannedScenario& p) { return planning::dump_plan(p.plan); }, "The plan file text.")
      .def(
          "save", [](const PlannedScenario& p, const py::object& path) { planning::save_plan(p.plan, fspath(path)); },
          "path"_a, "Write the plan file (atomically).")
      .def(
          "render",
          [](const PlannedScenario& p, const py::object& path, int width_px) {
            const auto options = picture_options(width_px);
            const std::string file = fspath(path);
            without_gil([&] {
              render::save_png(render::render_plan(p.scenario, p.plan, options), file);
            });
          },
          "path"_a, "width"_a = 800,
          "Draw the plan over the scenario into a PNG: corridors, start places with F_MR, paths, pushes, and the "
          "objects left with their reasons.")
      .def("png", &plan_png, "width"_a = 800, "The plan picture as PNG bytes.")
      .def("_repr_png_", [](const PlannedScenario& p) { return plan_png(p, 480); })
      .def("summary", [](const PlannedScenario& p) { return p.scenario.name + ": " + planning::summarize(p.plan); })
      .def("__repr__", [](const PlannedScenario& p) {
        return "<Plan '" + p.scenario.name + "': " + std::string(planning::to_string(p.plan.outcome)) + ", " +
               std::to_string(p.plan.pushes.size()) + " pushes, " + std::to_string(p.plan.remaining.size()) +
               " remaining>";
      });

  m.def(
      "plan",
      [](const scenario::Scenario& s, const py::object& algorithm, double angle_step_deg,
         const std::optional<double>& grid, bool group_pushes) {
        planning::Planner planner(config_for(algorithm, angle_step_deg, grid, group_pushes));
        PlannedScenario planned{s, {}};
        {
          py::gil_scoped_release release;
          planned.plan = planner.plan_all(planned.scenario);
        }
        return planned;
      },
      "scenario"_a, py::kw_only(), "algorithm"_a = 3, "angle_step_deg"_a = 5.0, "grid"_a = py::none(),
      "group_pushes"_a = true,
      "Plan the pushes that clear `scenario` with A* paths and the kinematic push model: the paper's Algorithm "
      "3 (or 1, 2), or algorithm='extended', beyond the paper: out, group and relocation pushes chosen by "
      "estimated time, every one meeting the paper's conditions (group_pushes=False leaves out group pushes). "
      "`grid` is the A* cell size in metres (None: 1 cm, or the territory's size / 200 if finer). Raises "
      "terraclean.PreconditionError when Algorithm 1 or 2 does not apply.");
}

}  // namespace terraclean::bindings
