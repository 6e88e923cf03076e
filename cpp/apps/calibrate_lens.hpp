#pragma once
// `terraclean calibrate --chessboard COLSxROWS --square M IMAGES... -o lens.json`
// (or `--camera SRC --frames N`): the lens-only calibration from views of a
// chessboard, which `terraclean calibrate IMAGE --lens lens.json ...` then
// completes with the floor.

#include <cstddef>
#include <string>
#include <vector>

#include "terraclean/vision/chessboard.hpp"

namespace terraclean::apps {

struct LensCalibrateArguments {
  std::vector<std::string> images;  ///< Chessboard images, or none with `camera`.
  std::string camera;               ///< A device index, video file or stream URL.
  std::size_t frames = 15;          ///< With `camera`: distinct board views to collect.
  std::string chessboard;           ///< "COLSxROWS" inner corners.
  double square = 0.0;              ///< [m]
  bool k3 = false;
  std::string output;
  bool quiet = false;
};

/// "COLSxROWS" and the square side [m] as a board; std::invalid_argument
/// naming --chessboard or --square and the value otherwise.
vision::Chessboard parse_chessboard(const std::string& text, double square);

/// Runs the lens calibration: kSuccess, kTaskFailed when too few views show
/// the board (naming the images without one), they fix no lens, or the
/// camera gives no frame; throws for bad input (exit 2).
int run_lens_calibration(const LensCalibrateArguments& args);

}  // namespace terraclean::apps
