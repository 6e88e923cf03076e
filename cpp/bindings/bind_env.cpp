// The C++ environment for terraclean.envs: reset and step with the GIL
// released, observations as float32 arrays, and the layout the Python
// spaces are built from.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "env_options.hpp"
#include "terraclean/behavior/policy.hpp"
#include "terraclean/env/env.hpp"
#include "terraclean/env/primitive_controller.hpp"
#include "terraclean/render/run_picture.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

py::array_t<float> to_array(const std::vector<float>& values) {
  py::array_t<float> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

cv::Mat render_bgr(const env::Env& e, render::TopDownOptions options) {
  options.title = false;
  options.scale_bar = false;
  return render::render_simulator(e.simulator(), {}, options);
}

py::array_t<std::uint8_t> image_array(env::Env& e) {
  py::array_t<std::uint8_t> image({e.config().image_height, e.config().image_width, 3});
  const std::span<std::uint8_t> pixels(image.mutable_data(), static_cast<std::size_t>(image.size()));
  {
    py::gil_scoped_release release;
    e.draw_image(pixels);
  }
  return image;
}

py::dict step_info(const env::StepResult& result) {
  py::dict info;
  info["removed"] = result.removed;
  info["sim_time"] = result.sim_time;
  info["path_length"] = result.path_length;
  return info;
}

py::tuple step_tuple(const env::StepResult& result, py::dict info) {
  return py::make_tuple(to_array(result.observation), result.reward, result.terminated, result.truncated, info);
}

/// A velocity action's left and right wheel speeds: an array of shape (2,),
/// read in place when it is float32 (the action space's dtype), converted
/// to float64 first otherwise. Raises ValueError for another shape, a value
/// that is not numeric, or a speed that is not finite.
std::array<double, 2> wheel_speeds(const py::handle& action) {
  const auto read = [&](const auto& array) -> std::array<double, 2> {
    if (!array || array.ndim() != 1 || array.shape(0) != 2) {
      throw py::value_error("action must have shape (2,) (left and right wheel speeds in [-1, 1]), got " +
                            py::repr(action).cast<std::string>());
    }
    const auto values = array.template unchecked<1>();
    const std::array<double, 2> speeds{static_cast<double>(values(0)), static_cast<double>(values(1))};
    if (!std::isfinite(speeds[0]) || !std::isfinite(speeds[1])) {
      throw py::value_error("action must be finite, got [" + std::to_string(speeds[0]) + ", " +
                            std::to_string(speeds[1]) + "]");
    }
    return speeds;
  };
  if (py::isinstance<py::array_t<float>>(action)) {
    return read(py::reinterpret_borrow<py::array_t<float>>(action));
  }
  return read(py::array_t<double, py::array::forcecast>::ensure(action));
}

/// A macro action from Python: an integer (a Python int or a NumPy integer
/// scalar or 0-d array) in [0, count).
std::size_t macro_action(const py::handle& action, std::size_t count) {
  // operator.index(): ints and NumPy integer scalars and 0-d arrays, but
  // not floats or strings.
  const py::object integer = py::reinterpret_steal<py::object>(PyNumber_Index(action.ptr()));
  if (!integer) {
    PyErr_Clear();
    throw py::value_error("macro action must be an integer in [0, " + std::to_string(count) + "), got " +
                          py::repr(action).cast<std::string>());
  }
  const long long value = integer.cast<long long>();
  if (value < 0 || static_cast<unsigned long long>(value) >= count) {
    throw py::value_error("macro action must be in [0, " + std::to_string(count) + "), got " + std::to_string(value));
  }
  return static_cast<std::size_t>(value);
}

/// The planner settings of a policy variant: `algorithm` 1-3 and `order`
/// "nearest" or "cost", without the precondition check (a policy runs
/// Algorithm 2's search on any layout).
planning::PlannerConfig variant(int algorithm, const std::string& order) {
  if (algorithm < 1 || algorithm > 3) {
    throw py::value_error("algorithm must be 1, 2 or 3, got " + std::to_string(algorithm));
  }
  if (order != "nearest" && order != "cost") {
    throw py::value_error("order must be 'nearest' or 'cost', got '" + order + "'");
  }
  planning::PlannerConfig config;
  config.algorithm = static_cast<planning::Algorithm>(algorithm);
  config.order = order == "cost" ? planning::ObjectOrder::cost : planning::ObjectOrder::nearest;
  config.check_preconditions = false;
  return config;
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<env::Env>(m, "Env", "The C++ environment behind terraclean.envs.")
      .def(py::init([](const std::vector<scenario::Scenario>& scenarios, const py::object& generator,
                       const py::kwargs& settings) {
             return env::Env(scenario_source(scenarios, generator), env_config(settings));
           }),
           "scenarios"_a, "generator"_a = py::none(),
           "Episodes from `scenarios`, or from terraclean.generate's arguments in the dict `generator`; "
           "settings as EnvConfig's fields (control_period, object_slots, action_mode, direction_bins, ...).")
      .def_property_readonly("action_mode",
                             [](const env::Env& e) {
                               return e.config().action_mode == env::ActionMode::macro ? "macro" : "velocity";
                             })
      .def_property_readonly("action_count", &env::Env::action_count)
      .def_property_readonly("macro_actions",
                             [](const env::Env& e) {
                               return e.config().macro_actions == env::MacroActions::extended ? "extended" : "out";
                             })
      .def_property_readonly("contact_pushes", [](const env::Env& e) { return e.config().executive.contact_pushes; })
      .def_property_readonly("direction_bins", [](const env::Env& e) { return e.config().direction_bins; })
      .def_property_readonly("object_slots", [](const env::Env& e) { return e.config().object_slots; })
      .def_property_readonly("control_period", [](const env::Env& e) { return e.config().control_period; })
      .def_property_readonly("image_shape", [](const env::Env& e) {
        return py::make_tuple(e.config().image_height, e.config().image_width, 3);
      })
      .def_property_readonly("observation_names", [](const env::Env& e) { return e.layout().names; })
      .def_property_readonly("observation_low", [](const env::Env& e) { return to_array(e.layout().low); })
      .def_property_readonly("observation_high", [](const env::Env& e) { return to_array(e.layout().high); })
      .def_property_readonly("scenario", [](const env::Env& e) { return e.scenario(); })
      .def(
          "reset",
          [](env::Env& e, std::uint64_t seed) {
            std::vector<float> observation;
            {
              py::gil_scoped_release release;
              observation = e.reset(seed);
            }
            return to_array(observation);
          },
          "seed"_a)
      .def(
          "step",
          [](env::Env& e, const py::handle& action, bool image) -> py::tuple {
            const auto [left, right] = wheel_speeds(action);
            env::StepResult result;
            {
              py::gil_scoped_release release;
              result = e.step(left, right);
            }
            if (image) {
              return py::make_tuple(image_array(e), result.reward, result.terminated, result.truncated,
                                    step_info(result));
            }
            return step_tuple(result, step_info(result));
          },
          "action"_a, "image"_a = false,
          "Velocity mode: (observation, reward, terminated, truncated, info); the observation is image() with "
          "image=True.")
      .def(
          "step_macro",
          [](env::Env& e, const py::handle& action) {
            const std::size_t index = macro_action(action, e.action_count());
            env::StepResult result;
            {
              py::gil_scoped_release release;
              result = e.step_macro(index);
            }
            py::dict info = step_info(result);
            info["macro_failure"] = env::to_string(result.macro_failure);
            info["truncation"] = result.truncation;
            info["pushes_attempted"] = result.pushes_attempted;
            info["pushes_succeeded"] = result.pushes_succeeded;
            info["contact_pushes"] = result.contact_pushes;
            info["planning_seconds"] = result.planning_seconds;
            info["physics_seconds"] = result.physics_seconds;
            return step_tuple(result, info);
          },
          "action"_a, "Macro mode: (observation, reward, terminated, truncated, info).")
      .def(
          "action_mask",
          [](env::Env& e) {
            std::vector<std::uint8_t> mask;
            {
              py::gil_scoped_release release;
              mask = e.action_mask();
            }
            py::array_t<bool> flags(static_cast<py::ssize_t>(mask.size()));
            std::transform(mask.begin(), mask.end(), flags.mutable_data(), [](std::uint8_t f) { return f != 0; });
            return flags;
          },
          "Macro mode: a bool per action, True where the push is possible now.")
      .def(
          "primitive_action",
          [](env::Env& e, int algorithm, const std::string& order) -> py::object {
            const planning::PlannerConfig search = variant(algorithm, order);
            const auto action = without_gil([&] { return e.primitive_action(search); });
            return action ? py::object(py::int_(*action)) : py::object(py::none());
          },
          "algorithm"_a = 3, "order"_a = "nearest",
          "Macro mode: the paper's model's choice now (or its variant: algorithm 2 searches T_min only; order "
          "'cost' takes the cheapest push), or None when nothing can be pushed.")
      .def(
          "policy_action",
          [](env::Env& e, const std::string& policy) -> py::object {
            planning::PlannerConfig search;
            try {
              search = behavior::policy_config(policy).planner;
            } catch (const std::invalid_argument& error) {
              throw py::value_error(std::string("policy: ") + error.what());
            }
            if (policy == "naive") {
              throw py::value_error("policy: naive has no planner; use terraclean.policies.NaiveNearest");
            }
            search.check_preconditions = false;
            const auto action = without_gil([&] { return e.primitive_action(search); });
            return action ? py::object(py::int_(*action)) : py::object(py::none());
          },
          "policy"_a,
          "Macro mode: the action of the executive's policy `policy` now (primitive, extended, ordered, cost, "
          "minimal), or None when it would push nothing.")
      .def(
          "present",
          [](const env::Env& e) {
            const std::vector<std::uint8_t> flags = e.present();
            py::array_t<bool> present(static_cast<py::ssize_t>(flags.size()));
            std::transform(flags.begin(), flags.end(), present.mutable_data(), [](std::uint8_t f) { return f != 0; });
            return present;
          },
          "One bool per object slot: True while its object is on the territory.")
      .def("image", &image_array, "The image observation: (image_height, image_width, 3) uint8, RGB.")
      .def(
          "render",
          [](const env::Env& e, int width) {
            const render::TopDownOptions options = picture_options(width, false);
            cv::Mat bgr;
            {
              py::gil_scoped_release release;
              bgr = render_bgr(e, options);
            }
            return rgb_of(bgr);
          },
          "width"_a = 480, "The current state as an (H, W, 3) uint8 RGB array.");

  py::class_<env::PrimitiveController>(m, "PrimitiveController",
                                       "The executive following the paper's model on a velocity-mode Env.")
      .def(py::init([](int algorithm, const std::string& order, const std::string& strategy,
                       const std::optional<std::string>& policy) {
             if (policy) {
               try {
                 return env::PrimitiveController(behavior::policy_config(*policy));
               } catch (const std::invalid_argument& error) {
                 throw py::value_error(std::string("policy: ") + error.what());
               }
             }
             if (strategy != "primitive" && strategy != "naive") {
               throw py::value_error("strategy must be 'primitive' or 'naive', got '" + strategy + "'");
             }
             behavior::ExecutiveConfig config;
             config.planner = variant(algorithm, order);
             config.strategy = strategy == "naive" ? behavior::Strategy::naive : behavior::Strategy::planned;
             return env::PrimitiveController(config);
           }),
           "algorithm"_a = 3, "order"_a = "nearest", "strategy"_a = "primitive", "policy"_a = py::none(),
           "strategy 'naive' is the NaiveNearest baseline (no planner checks). `policy` names one of the "
           "executive's policies instead (primitive, extended, ordered, cost, minimal, naive).")
      .def("reset", &env::PrimitiveController::reset, "env"_a, py::keep_alive<1, 2>(),
           "Start on env's current episode (after env.reset()).")
      .def(
          "act",
          [](env::PrimitiveController& c, const env::Env& e) {
            std::array<double, 2> action{};
            {
              py::gil_scoped_release release;
              action = c.act(e);
            }
            py::array_t<float> array(2);
            array.mutable_at(0) = static_cast<float>(action[0]);
            array.mutable_at(1) = static_cast<float>(action[1]);
            return array;
          },
          "env"_a, "Wheel speeds in [-1, 1] for env's current state (float32, shape (2,)).")
      .def_property_readonly("outcome",
                             [](const env::PrimitiveController& c) { return behavior::to_string(c.result().outcome); })
      .def_property_readonly("reason", [](const env::PrimitiveController& c) { return c.result().reason; })
      .def_property_readonly("pushes_attempted",
                             [](const env::PrimitiveController& c) { return c.result().pushes_attempted; })
      .def_property_readonly("pushes_succeeded",
                             [](const env::PrimitiveController& c) { return c.result().pushes_succeeded; });

  m.def(
      "encode_png",
      [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb) {
        return png_bytes(bgr_of(rgb));
      },
      "rgb"_a, "PNG bytes of an (H, W, 3) uint8 RGB array.");
}

}  // namespace terraclean::bindings
