// Lens calibration in Python: synthetic chessboard views through a Camera,
// their poses, and the calibration from board images (NumPy RGB arrays).
// Board poses are OpenCV's (rvec, tvec): a Rodrigues rotation vector and a
// translation [m] taking board points into the camera frame.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/chessboard.hpp"
#include "terraclean/vision/chessboard_renderer.hpp"
#include "terraclean/vision/lens_calibration.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

using Vector = std::array<double, 3>;
using PoseVectors = std::pair<Vector, Vector>;  ///< (rvec, tvec)

vision::Chessboard chessboard_of(const std::pair<int, int>& board, double square) {
  const vision::Chessboard chessboard{board.first, board.second, square};
  try {
    chessboard.validate();
  } catch (const std::invalid_argument& error) {
    throw py::value_error(error.what());
  }
  return chessboard;
}

vision::BoardPose pose_of(const PoseVectors& pose) {
  const Eigen::Vector3d rvec(pose.first[0], pose.first[1], pose.first[2]);
  vision::BoardPose board_pose;
  const double angle = rvec.norm();
  board_pose.rotation =
      angle > 0.0 ? Eigen::AngleAxisd(angle, rvec / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  board_pose.translation = {pose.second[0], pose.second[1], pose.second[2]};
  return board_pose;
}

PoseVectors vectors_of(const vision::BoardPose& pose) {
  const Eigen::AngleAxisd turn(pose.rotation);
  const Eigen::Vector3d rvec = turn.angle() * turn.axis();
  return {{rvec.x(), rvec.y(), rvec.z()}, {pose.translation.x(), pose.translation.y(), pose.translation.z()}};
}

py::array_t<double> matrix_array(const Eigen::Matrix3d& m) {
  py::array_t<double> array({static_cast<py::ssize_t>(3), static_cast<py::ssize_t>(3)});
  auto view = array.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < 3; ++r) {
    for (py::ssize_t c = 0; c < 3; ++c) view(r, c) = m(r, c);
  }
  return array;
}

py::tuple distortion_tuple(const vision::Distortion& d) { return py::make_tuple(d.k1, d.k2, d.p1, d.p2, d.k3); }

}  // namespace

void bind_lens_calibration(py::module_& m) {
  py::class_<vision::LensCalibration>(m, "LensCalibration",
                                      "A lens calibration from chessboard views: camera matrix, distortion, and how "
                                      "well they fit. save() writes the lens-only terraclean-camera file that "
                                      "`terraclean calibrate IMAGE --lens FILE` completes with the floor.")
      .def_property_readonly("camera_matrix",
                             [](const vision::LensCalibration& c) { return matrix_array(c.lens.intrinsics.matrix()); },
                             "[[fx, 0, cx], [0, fy, cy], [0, 0, 1]] [px], a 3x3 NumPy array.")
      .def_property_readonly("distortion",
                             [](const vision::LensCalibration& c) { return distortion_tuple(c.lens.distortion); },
                             "OpenCV's (k1, k2, p1, p2, k3).")
      .def_property_readonly("spread",
                             [](const vision::LensCalibration& c) {
                               return py::make_tuple(c.spread.fx, c.spread.fy, c.spread.cx, c.spread.cy);
                             },
                             "Standard deviations of (fx, fy, cx, cy) as the fit estimates them [px].")
      .def_readonly("rms", &vision::LensCalibration::rms, "RMS reprojection error over every corner used [px].")
      .def_readonly("view_errors", &vision::LensCalibration::view_errors,
                    "Per image, its RMS reprojection error [px], or None where no board was found.")
      .def_readonly("boardless", &vision::LensCalibration::boardless, "Indices of the images with no board found.")
      .def_property_readonly("image_size",
                             [](const vision::LensCalibration& c) { return py::make_tuple(c.image.width, c.image.height); })
      .def(
          "save",
          [](const vision::LensCalibration& c, const py::object& path) {
            vision::save_lens_file({c.image, c.lens}, fspath(path));
          },
          "path"_a, "Write the lens-only calibration file atomically.")
      .def("__repr__", [](const vision::LensCalibration& c) {
        return "<LensCalibration " + std::to_string(c.image.width) + "x" + std::to_string(c.image.height) + " from " +
               std::to_string(c.views_used()) + " views, rms " + std::to_string(c.rms) + " px>";
      });

  m.def(
      "render_chessboard",
      [](const vision::PinholeCamera& camera, const std::pair<int, int>& board, double square,
         const PoseVectors& pose, double noise, std::uint64_t seed, std::uint64_t frame) {
        const vision::Chessboard chessboard = chessboard_of(board, square);
        if (!(noise >= 0.0 && noise <= 20.0)) {
          throw py::value_error("noise must be within [0, 20] (0 clean, 1 moderate), got " + std::to_string(noise));
        }
        const vision::CameraNoise options = vision::CameraNoise::scaled(noise, seed);
        const vision::BoardPose board_pose = pose_of(pose);
        return rgb_of(without_gil(
            [&] { return vision::render_chessboard(camera, chessboard, board_pose, options, frame); }));
      },
      "camera"_a, py::kw_only(), "board"_a = std::pair<int, int>{9, 6}, "square"_a = 0.025, "pose"_a, "noise"_a = 0.0,
      "seed"_a = 0, "frame"_a = 0,
      "What `camera` (its intrinsics and distortion) sees of a chessboard of board=(columns, rows) inner corners "
      "and `square` [m] at pose=(rvec, tvec): an (H, W, 3) uint8 RGB array. noise is 0 (clean, the default) to 1 "
      "(moderate) and beyond, seeded by seed and frame.");

  m.def(
      "board_poses",
      [](const vision::PinholeCamera& camera, const std::pair<int, int>& board, double square, int count,
         std::uint64_t seed) {
        const vision::Chessboard chessboard = chessboard_of(board, square);
        std::vector<PoseVectors> poses;
        try {
          for (const vision::BoardPose& pose : vision::board_poses(camera, chessboard, count, seed)) {
            poses.push_back(vectors_of(pose));
          }
        } catch (const std::invalid_argument& error) {
          throw py::value_error(error.what());
        }
        return poses;
      },
      "camera"_a, py::kw_only(), "board"_a = std::pair<int, int>{9, 6}, "square"_a = 0.025, "count"_a = 15,
      "seed"_a = 0,
      "`count` varied poses (rvec, tvec) of the board in front of `camera`, the same for the same seed: tilted "
      "10-40 degrees, spanning 45-80 % of the image, the whole board in view.");

  m.def(
      "calibrate_lens",
      [](const std::vector<py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>>& images,
         const std::pair<int, int>& board, double square, bool k3) {
        const vision::Chessboard chessboard = chessboard_of(board, square);
        std::vector<cv::Mat> frames;
        frames.reserve(images.size());
        for (const auto& image : images) frames.push_back(bgr_of(image));
        vision::LensCalibrationOptions options;
        options.k3 = k3;
        return without_gil([&] {
          try {
            return vision::calibrate_lens(frames, chessboard, options);
          } catch (const vision::TooFewBoardViews& error) {
            std::string where;
            for (const std::size_t n : error.boardless()) where += (where.empty() ? "" : ", ") + std::to_string(n);
            throw vision::CalibrationError(std::string(error.what()) +
                                           (where.empty() ? "" : "; no board found in images " + where));
          }
        });
      },
      "images"_a, py::kw_only(), "board"_a = std::pair<int, int>{9, 6}, "square"_a = 0.025, "k3"_a = false,
      "The lens from (H, W, 3) uint8 RGB images of a chessboard of board=(columns, rows) inner corners and "
      "`square` [m], all one size; 3 or more must show the board (CalibrationError naming the images, from 0, "
      "that do not). k3 also fits the sixth-order radial term.");
}

}  // namespace terraclean::bindings
