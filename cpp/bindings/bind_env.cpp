// The C++ environment for terraclean.envs: reset and step with the GIL
// released, observations as float32 arrays, and the layout the Python
// spaces are built from.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "terraclean/env/env.hpp"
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

py::array_t<std::uint8_t> rgb_frame(const env::Env& e, int width_px) {
  const auto& states = e.simulator().objects();
  std::vector<geometry::Vec2> positions;
  std::vector<double> angles;
  for (const auto& state : states) {
    positions.push_back(state.position);
    angles.push_back(state.angle);
  }
  render::TopDownOptions options = picture_options(width_px, false);
  options.title = false;
  options.scale_bar = false;
  const cv::Mat bgr =
      render::render_state(e.scenario(), positions, angles, e.simulator().robot().pose, {}, e.simulator().time(), options);
  py::array_t<std::uint8_t> rgb({bgr.rows, bgr.cols, 3});
  cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, rgb.mutable_data());
  cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<env::Env>(m, "Env", "The C++ environment behind terraclean.envs (velocity action mode).")
      .def(py::init([](const std::vector<scenario::Scenario>& scenarios, double control_period, std::size_t slots) {
             env::EnvConfig config;
             config.control_period = control_period;
             config.object_slots = slots;
             return env::Env({scenarios, std::nullopt}, config);
           }),
           "scenarios"_a, "control_period"_a = 0.1, "object_slots"_a = 16)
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
          [](env::Env& e, const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
            if (action.ndim() != 1 || action.shape(0) != 2) {
              throw py::value_error("action must have shape (2,) (left and right wheel speeds in [-1, 1]), got " +
                                    std::to_string(action.ndim()) + " dimensions of " +
                                    std::to_string(action.size()) + " values");
            }
            const double left = action.at(0);
            const double right = action.at(1);
            if (!std::isfinite(left) || !std::isfinite(right)) {
              throw py::value_error("action must be finite, got [" + std::to_string(left) + ", " +
                                    std::to_string(right) + "]");
            }
            env::StepResult result;
            {
              py::gil_scoped_release release;
              result = e.step(left, right);
            }
            return py::make_tuple(to_array(result.observation), result.reward, result.terminated, result.truncated,
                                  result.removed, result.sim_time);
          },
          "action"_a)
      .def("render", &rgb_frame, "width"_a = 480, "The current state as an (H, W, 3) uint8 RGB array.");

  m.def(
      "encode_png",
      [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb) {
        if (rgb.ndim() != 3 || rgb.shape(2) != 3) {
          throw py::value_error("image must be an (H, W, 3) uint8 RGB array");
        }
        const cv::Mat view(static_cast<int>(rgb.shape(0)), static_cast<int>(rgb.shape(1)), CV_8UC3,
                           const_cast<std::uint8_t*>(rgb.data()));
        cv::Mat bgr;
        cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
        return png_bytes(bgr);
      },
      "rgb"_a, "PNG bytes of an (H, W, 3) uint8 RGB array.");
}

}  // namespace terraclean::bindings
