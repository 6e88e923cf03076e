// The overhead camera in Python: the pinhole model and its calibration, the
// synthetic camera's frames, and the detector, on NumPy RGB arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "json_convert.hpp"
#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detections_json.hpp"
#include "terraclean/vision/detector.hpp"
#include "terraclean/vision/lens_calibration.hpp"
#include "terraclean/vision/scene_calibration.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;
using vision::Calibration;
using vision::PinholeCamera;

namespace {

vision::Distortion distortion_of(const std::optional<std::vector<double>>& coefficients) {
  vision::Distortion d;
  if (!coefficients) return d;
  if (coefficients->size() != 4 && coefficients->size() != 5) {
    throw py::value_error("distortion must be (k1, k2, p1, p2) or (k1, k2, p1, p2, k3), got " +
                          std::to_string(coefficients->size()) + " numbers");
  }
  const auto& c = *coefficients;
  d = {c[0], c[1], c[2], c[3], c.size() == 5 ? c[4] : 0.0};
  return d;
}

/// A point given from Python as any (x, y) pair.
using Pair = std::pair<double, double>;
geometry::Vec2 vec(const Pair& p) { return {p.first, p.second}; }

py::object pixel_or_none(const std::optional<geometry::Vec2>& p) { return p ? py::object(xy(*p)) : py::none(); }

vision::CameraNoise noise_of(double level, std::uint64_t seed) {
  if (!(level >= 0.0 && level <= 20.0)) {
    throw py::value_error("noise must be within [0, 20] (0 clean, 1 moderate), got " + std::to_string(level));
  }
  return vision::CameraNoise::scaled(level, seed);
}

/// The lens of a LensCalibration or of a Calibration with a camera matrix; nullopt for None.
std::optional<vision::Lens> lens_of(const py::object& lens) {
  if (lens.is_none()) return std::nullopt;
  if (py::isinstance<vision::LensCalibration>(lens)) return lens.cast<const vision::LensCalibration&>().lens;
  if (py::isinstance<Calibration>(lens)) {
    const auto& calibration = lens.cast<const Calibration&>();
    if (!calibration.intrinsics()) {
      throw py::value_error("lens: the calibration has no camera_matrix");
    }
    return vision::Lens{*calibration.intrinsics(), calibration.distortion().value_or(vision::Distortion{})};
  }
  throw py::type_error("lens must be a LensCalibration, a Calibration or None");
}

/// The image size a lens (as lens_of takes it) was calibrated at.
std::pair<int, int> lens_size_of(const py::object& lens) {
  const vision::ImageSize size = py::isinstance<vision::LensCalibration>(lens)
                                     ? lens.cast<const vision::LensCalibration&>().image
                                     : lens.cast<const Calibration&>().image();
  return {size.width, size.height};
}

}  // namespace

void bind_vision(py::module_& m) {
  py::register_exception<vision::CalibrationError>(m, "CalibrationError", PyExc_ValueError);

  py::class_<Calibration>(m, "Calibration",
                          "A camera calibration (terraclean-camera JSON): pixels to floor metres, through an "
                          "optional lens model.")
      .def_static("load", [](const py::object& path) { return vision::load_calibration(fspath(path)); }, "path"_a)
      .def_static("from_dict",
                  [](const py::dict& document) {
                    return vision::calibration_from_json(to_json(document), "<dict>");
                  },
                  "document"_a)
      .def("save", [](const Calibration& c, const py::object& path) { vision::save_calibration(c, fspath(path)); },
           "path"_a, "Write the file atomically.")
      .def("to_dict", [](const Calibration& c) { return to_python(vision::calibration_to_json(c)); })
      .def("to_floor", [](const Calibration& c, const Pair& pixel) { return xy(c.to_floor(vec(pixel))); },
           "pixel"_a, "The floor point (x, y) [m] seen at raw pixel (u, v).")
      .def("to_image", [](const Calibration& c, const Pair& floor) { return xy(c.to_image(vec(floor))); },
           "floor"_a, "The raw pixel (u, v) where floor point (x, y) [m] appears.")
      .def("metres_per_pixel", [](const Calibration& c, const Pair& floor) { return c.metres_per_pixel(vec(floor)); }, "floor"_a,
           "The side of one pixel on the floor near floor point (x, y) [m].")
      .def_property_readonly("image_size", [](const Calibration& c) { return py::make_tuple(c.image().width, c.image().height); })
      .def("__repr__", [](const Calibration& c) {
        return "<Calibration " + std::to_string(c.image().width) + "x" + std::to_string(c.image().height) +
               (c.distortion() ? " with lens model>" : ">");
      });

  py::class_<PinholeCamera>(m, "Camera", "A pinhole camera above the floor, with optional lens distortion.")
      .def_static(
          "overhead",
          [](const Pair& center, double view_height, double distance, double tilt, double tilt_azimuth,
             std::pair<int, int> image_size, const std::optional<std::vector<double>>& distortion) {
            vision::OverheadView view;
            view.center = vec(center);
            view.view_height = view_height;
            view.distance = distance;
            view.tilt = tilt;
            view.tilt_azimuth = tilt_azimuth;
            view.image = {image_size.first, image_size.second};
            view.distortion = distortion_of(distortion);
            try {
              return PinholeCamera::overhead(view);
            } catch (const std::invalid_argument& error) {
              throw py::value_error(error.what());
            }
          },
          py::kw_only(), "center"_a = Pair{0.0, 0.0}, "view_height"_a = 1.2, "distance"_a = 2.0,
          "tilt"_a = 0.0, "tilt_azimuth"_a = -1.5707963267948966, "image_size"_a = std::pair<int, int>{1280, 720},
          "distortion"_a = py::none(),
          "A camera `distance` m from `center`, tilted `tilt` rad from vertical, showing `view_height` m of "
          "floor across the image height.")
      .def_static(
          "framing",
          [](const scenario::Scenario& s, double tilt, const std::optional<std::vector<double>>& distortion) {
            sim_loop::SimCameraOptions options;
            options.tilt = tilt;
            options.distortion = distortion_of(distortion);
            return sim_loop::framing_camera(s, options);
          },
          "scenario"_a, py::kw_only(), "tilt"_a = 0.0, "distortion"_a = py::none(),
          "The camera `terraclean simulate --perception vision` uses: the whole territory and its line in view.")
      .def("project", [](const PinholeCamera& c, const Pair& floor) { return pixel_or_none(c.project(vec(floor))); },
           "floor"_a, "The pixel (u, v) of floor point (x, y) [m], or None behind the camera.")
      .def("floor_point", [](const PinholeCamera& c, const Pair& pixel) { return pixel_or_none(c.floor_point(vec(pixel))); },
           "pixel"_a, "The floor point (x, y) [m] seen at pixel (u, v), or None above the horizon.")
      .def("calibration", &Calibration::of, "Its exact calibration.")
      .def_property_readonly("image_size", [](const PinholeCamera& c) { return py::make_tuple(c.image().width, c.image().height); });

  m.def(
      "render_camera",
      [](const scenario::Scenario& s, const std::optional<PinholeCamera>& camera, double noise, std::uint64_t seed,
         std::uint64_t frame) {
        const PinholeCamera used = camera ? *camera : sim_loop::framing_camera(s);
        const vision::CameraNoise options = noise_of(noise, seed);
        const cv::Mat bgr = without_gil([&] {
          return vision::CameraRenderer(s, used, options).render(vision::initial_scene(s), frame);
        });
        return rgb_of(bgr);
      },
      "scenario"_a, py::kw_only(), "camera"_a = py::none(), "noise"_a = 1.0, "seed"_a = 0, "frame"_a = 0,
      "What the overhead camera sees of the scenario as its file gives it: an (H, W, 3) uint8 RGB array. "
      "noise is 0 (clean) to 1 (moderate) and beyond; the same seed and frame give the same pixels.");

  m.def(
      "detect",
      [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb, const Calibration& calibration,
         const std::optional<scenario::Scenario>& s, double marker_height) {
        const cv::Mat bgr = bgr_of(rgb);
        if (!(marker_height >= 0.0 && marker_height < 1.0)) {
          throw py::value_error("marker_height must be within [0, 1) m, got " + std::to_string(marker_height));
        }
        if (bgr.cols != calibration.image().width || bgr.rows != calibration.image().height) {
          throw py::value_error("image is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                " but the calibration is for " + std::to_string(calibration.image().width) + "x" +
                                std::to_string(calibration.image().height));
        }
        const scenario::Scenario seen = s ? *s : scenario::Scenario{};
        const scenario::Robot& robot = seen.robot;
        const auto json = without_gil([&] {
          vision::Detector detector(calibration, perception::detector_config(robot, seen.line_width, marker_height));
          vision::Tracker tracker(perception::tracker_config(robot));
          return vision::detections_to_json(tracker.update(detector.detect(bgr)));
        });
        return to_python(json);
      },
      "image"_a, "calibration"_a, py::kw_only(), "scenario"_a = py::none(), "marker_height"_a = 0.0,
      "Detect the territory, the objects and the robot in an (H, W, 3) uint8 RGB image: a terraclean-detections "
      "dict in floor metres. `scenario` gives the robot's marker size and body (defaults otherwise); "
      "`marker_height` [m] how far above the floor the marker is (needs a calibration with a camera matrix).");

  m.def(
      "calibrate_from_markers",
      [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& rgb,
         const std::map<int, Pair>& markers, const py::object& lens) {
        std::vector<vision::MarkerPlacement> placements;
        for (const auto& [id, center] : markers) placements.push_back({id, vec(center)});
        const cv::Mat bgr = bgr_of(rgb);
        const std::optional<vision::Lens> lens_model = lens_of(lens);
        if (lens_model && lens_size_of(lens) != std::pair<int, int>{bgr.cols, bgr.rows}) {
          throw py::value_error("the lens is for " + std::to_string(lens_size_of(lens).first) + "x" +
                                std::to_string(lens_size_of(lens).second) + " images, the image is " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
        }
        return without_gil([&] { return vision::calibrate_from_markers(bgr, placements, lens_model); });
      },
      "image"_a, "markers"_a, py::kw_only(), "lens"_a = py::none(),
      "The calibration from ArUco floor markers (DICT_4X4_50) seen in the image: markers maps id to its floor "
      "centre (x, y) [m]; 4 or more. `lens`, a LensCalibration (calibrate_lens) or a Calibration with a camera "
      "matrix, undistorts first.");
}

}  // namespace terraclean::bindings
