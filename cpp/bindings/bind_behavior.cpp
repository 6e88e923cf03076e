// Closed-loop runs in Python: terraclean.simulate() and the Run it returns.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "json_convert.hpp"
#include "terraclean/behavior/policy.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/render/run_picture.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;
using behavior::RunResult;

namespace {

/// A run together with the scenario it ran.
struct SimulatedRun {
  scenario::Scenario scenario;
  RunResult run;
};

py::bytes run_png(const SimulatedRun& r, int width_px) {
  const auto options = picture_options(width_px);
  return png_bytes(without_gil([&] { return render::render_run(r.scenario, r.run, options); }));
}

}  // namespace

void bind_behavior(py::module_& m) {
  py::class_<SimulatedRun>(m, "Run",
                           "A physics run of the closed-loop executive (terraclean-run), with the robot's "
                           "trajectory. Made by terraclean.simulate().")
      .def_property_readonly("outcome", [](const SimulatedRun& r) { return std::string(behavior::to_string(r.run.outcome)); },
                             "'cleared', 'impossible', 'timeout' or 'failed'.")
      .def_property_readonly("reason", [](const SimulatedRun& r) { return r.run.reason; },
                             "Why, for impossible and failed runs; '' otherwise.")
      .def_property_readonly("sim_time", [](const SimulatedRun& r) { return r.run.sim_time; }, "[s]")
      .def_property_readonly("wall_time", [](const SimulatedRun& r) { return r.run.wall_time; }, "[s]")
      .def_property_readonly("pushes_attempted", [](const SimulatedRun& r) { return r.run.pushes_attempted; })
      .def_property_readonly("pushes_succeeded", [](const SimulatedRun& r) { return r.run.pushes_succeeded; })
      .def_property_readonly(
          "pushes_unchecked", [](const SimulatedRun& r) { return r.run.pushes_unchecked; },
          "Contact pushes made where no push met the conditions (policy 'extended' only).")
      .def_property_readonly("replans", [](const SimulatedRun& r) { return r.run.replans; })
      .def_property_readonly("collisions", [](const SimulatedRun& r) { return r.run.collisions; })
      .def_property_readonly("scenario", [](const SimulatedRun& r) { return r.scenario; })
      .def_property_readonly("objects", [](const SimulatedRun& r) { return to_python(behavior::run_to_json(r.run)["objects"]); },
                             "One dict per object: id, final_position, removed, removed_at.")
      .def_property_readonly("robot", [](const SimulatedRun& r) { return to_python(behavior::run_to_json(r.run)["robot"]); },
                             "final_pose, path_length, time_outside.")
      .def_property_readonly(
          "times",
          [](const SimulatedRun& r) {
            py::array_t<double> times(static_cast<py::ssize_t>(r.run.trajectory.size()));
            auto view = times.mutable_unchecked<1>();
            for (std::size_t i = 0; i < r.run.trajectory.size(); ++i) {
              view(static_cast<py::ssize_t>(i)) = r.run.trajectory[i].time;
            }
            return times;
          },
          "Times of the trajectory samples, an (N,) array [s].")
      .def_property_readonly(
          "trajectory",
          [](const SimulatedRun& r) {
            py::array_t<double> poses({static_cast<py::ssize_t>(r.run.trajectory.size()), static_cast<py::ssize_t>(3)});
            auto view = poses.mutable_unchecked<2>();
            for (std::size_t i = 0; i < r.run.trajectory.size(); ++i) {
              const auto& pose = r.run.trajectory[i].pose;
              const auto row = static_cast<py::ssize_t>(i);
              view(row, 0) = pose.position.x();
              view(row, 1) = pose.position.y();
              view(row, 2) = pose.heading;
            }
            return poses;
          },
          "The robot's pose (x, y, heading) every step, an (N, 3) array [m, rad].")
      .def("to_dict", [](const SimulatedRun& r) { return to_python(behavior::run_to_json(r.run)); },
           "The run as the terraclean-run JSON document (without the trajectory).")
      .def("to_json", [](const SimulatedRun& r) { return behavior::dump_run(r.run); })
      .def(
          "render",
          [](const SimulatedRun& r, const py::object& path, int width_px) {
            const auto options = picture_options(width_px);
            const std::string file = fspath(path);
            without_gil([&] {
              render::save_png(render::render_run(r.scenario, r.run, options), file);
            });
          },
          "path"_a, "width"_a = 800, "Draw the final state and the robot's trajectory into a PNG.")
      .def("png", &run_png, "width"_a = 800)
      .def("_repr_png_", [](const SimulatedRun& r) { return run_png(r, 480); })
      .def("summary", [](const SimulatedRun& r) { return r.scenario.name + ": " + behavior::summarize(r.run); })
      .def("__repr__", [](const SimulatedRun& r) {
        return "<Run '" + r.scenario.name + "': " + std::string(behavior::to_string(r.run.outcome)) + " after " +
               std::to_string(r.run.sim_time) + " s>";
      });

  m.def(
      "simulate",
      [](const scenario::Scenario& s, const std::string& policy, std::uint64_t seed, double odometry_noise,
         const std::string& perception, double camera_tilt, double camera_noise, double camera_fps,
         int camera_latency, int camera_jpeg, bool group_pushes, std::optional<std::size_t> contact_pushes) {
        sim_loop::SimulateOptions options;
        try {
          options.executive = behavior::policy_config(policy);
        } catch (const std::invalid_argument& error) {
          throw py::value_error(std::string("policy: ") + error.what());
        }
        if ((!group_pushes || contact_pushes) && policy != "extended") {
          throw py::value_error("group_pushes and contact_pushes apply to policy='extended' only, got policy='" +
                                policy + "'");
        }
        options.executive.planner.extended.group_pushes = group_pushes;
        if (contact_pushes) {
          options.executive.contact_pushes = *contact_pushes;
        }
        options.policy = policy;
        if (!(odometry_noise >= 0.0 && odometry_noise < 1.0)) {
          throw py::value_error("odometry_noise must be in [0, 1), got " + std::to_string(odometry_noise));
        }
        options.seed = seed;
        options.odometry_noise = odometry_noise;
        if (const auto kind = sim_loop::perception_kind_from_string(perception)) {
          options.perception = *kind;
        } else {
          throw py::value_error("perception must be 'truth' or 'vision', got '" + perception + "'");
        }
        if (!(std::abs(camera_tilt) <= 1.05)) {
          throw py::value_error("camera_tilt must be within [-1.05, 1.05] rad, got " + std::to_string(camera_tilt));
        }
        if (!(camera_noise >= 0.0 && camera_noise <= 20.0)) {
          throw py::value_error("camera_noise must be within [0, 20], got " + std::to_string(camera_noise));
        }
        if (!(camera_fps > 0.0 && camera_fps <= 1000.0)) {
          throw py::value_error("camera_fps must be within (0, 1000] frames per second, got " +
                                std::to_string(camera_fps));
        }
        if (camera_latency < 0 || camera_latency > 30) {
          throw py::value_error("camera_latency must be 0 to 30 frames, got " + std::to_string(camera_latency));
        }
        if (camera_jpeg < 0 || camera_jpeg > 100) {
          throw py::value_error("camera_jpeg must be a quality of 1 to 100, or 0 for none, got " +
                                std::to_string(camera_jpeg));
        }
        options.camera.tilt = camera_tilt;
        options.camera.noise = vision::CameraNoise::scaled(camera_noise);
        options.camera.frame_rate = camera_fps;
        options.camera.latency = camera_latency;
        options.camera.jpeg_quality = camera_jpeg;
        SimulatedRun result{s, {}};
        {
          py::gil_scoped_release release;
          result.run = sim_loop::simulate(result.scenario, options);
        }
        return result;
      },
      "scenario"_a, py::kw_only(), "policy"_a = "primitive", "seed"_a = 0, "odometry_noise"_a = 0.0,
      "perception"_a = "truth", "camera_tilt"_a = 0.0, "camera_noise"_a = 1.0, "camera_fps"_a = 30.0,
      "camera_latency"_a = 1, "camera_jpeg"_a = 0, "group_pushes"_a = true,
      "contact_pushes"_a = py::none(),
      "Run the closed-loop executive (the paper's Algorithm 3, or another policy: extended, cost, minimal, naive, "
      "with C++ motion control) in the Box2D simulator until the territory is clear, nothing can be pushed, or "
      "the scenario's time limit passes. With "
      "perception='vision' the executive sees only what the detector finds in the synthetic overhead camera's "
      "frames (camera_tilt [rad] from vertical, camera_noise 0 clean to 1 moderate; the camera takes camera_fps "
      "frames a second, each seen camera_latency frames later, through JPEG of quality camera_jpeg, 0 for none; "
      "the robot's marker is at the scenario's robot.marker_height). For policy='extended', "
      "group_pushes=False leaves out group pushes, and contact_pushes caps the contact pushes it makes where no "
      "push meets the conditions (default 12; 0: stop as impossible there).");
}

}  // namespace terraclean::bindings
