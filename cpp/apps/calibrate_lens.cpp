// The lens part of `terraclean calibrate` (calibrate_lens.hpp): chessboard
// views from image files or a camera, OpenCV's calibration, a report of how
// well it fits, and the lens-only file.

#include "calibrate_lens.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "exit_codes.hpp"
#include "stop_signal.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/frame_source.hpp"
#include "terraclean/vision/lens_calibration.hpp"

namespace terraclean::apps {

namespace {

/// A camera's views are kept only if the board's corners moved by this
/// fraction of the image diagonal, on average, from every view kept before.
constexpr double kDistinctMotion = 0.02;

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

/// The views, where each came from (a file name or a frame number), and the image size.
struct Collected {
  std::vector<std::optional<vision::BoardView>> views;
  std::vector<std::string> names;
  vision::ImageSize image{0, 0};
  std::size_t frames_read = 0;  ///< From a camera.
};

Collected views_from_files(const std::vector<std::string>& paths, const vision::Chessboard& board) {
  Collected collected;
  for (const std::string& path : paths) {
    const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (image.empty()) {
      throw std::invalid_argument("cannot read image " + path + " (a PNG, JPEG or other format OpenCV reads)");
    }
    if (collected.names.empty()) {
      collected.image = {image.cols, image.rows};
    } else if (image.cols != collected.image.width || image.rows != collected.image.height) {
      throw std::invalid_argument(path + " is " + size_text(image.cols, image.rows) + " but " +
                                  collected.names.front() + " is " +
                                  size_text(collected.image.width, collected.image.height) +
                                  ": the views of one lens calibration must all be one size");
    }
    collected.views.push_back(vision::chessboard_view(image, board));
    collected.names.push_back(path);
  }
  return collected;
}

/// Mean distance between the corners of two views of the board [px], in
/// whichever of the two orders the corner finder may give them.
double corner_motion(const std::vector<geometry::Vec2>& a, const std::vector<geometry::Vec2>& b) {
  double direct = 0.0;
  double reversed = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    direct += (a[i] - b[i]).norm();
    reversed += (a[i] - b[b.size() - 1 - i]).norm();
  }
  return std::min(direct, reversed) / static_cast<double>(a.size());
}

Collected views_from_camera(const LensCalibrateArguments& args, const vision::Chessboard& board) {
  vision::CaptureSource source(args.camera);
  install_stop_signals();  // Ctrl-C ends the collection; the views so far are calibrated.
  Collected collected;
  while (collected.views.size() < args.frames && !stop_requested()) {
    const std::optional<vision::Frame> frame = source.next();
    if (!frame) break;
    const cv::Mat& image = frame->image;
    if (++collected.frames_read == 1) {
      collected.image = {image.cols, image.rows};
    } else if (image.cols != collected.image.width || image.rows != collected.image.height) {
      throw std::invalid_argument("frame " + std::to_string(frame->index) + " of " + args.camera + " is " +
                                  size_text(image.cols, image.rows) + ", the first was " +
                                  size_text(collected.image.width, collected.image.height));
    }
    std::optional<vision::BoardView> view = vision::chessboard_view(image, board);
    if (!view) continue;
    const double needed = kDistinctMotion * std::hypot(image.cols, image.rows);
    bool distinct = true;
    for (const auto& kept : collected.views) {
      distinct = distinct && corner_motion(view->pixels, kept->pixels) >= needed;
    }
    if (!distinct) continue;
    collected.views.push_back(std::move(view));
    collected.names.push_back("frame " + std::to_string(frame->index));
    if (!args.quiet) {
      std::fprintf(stderr, "view %zu of %zu: frame %llu\n", collected.views.size(), args.frames,
                   static_cast<unsigned long long>(frame->index));
    }
  }
  return collected;
}

void print_report(const vision::LensCalibration& found, const Collected& collected, const vision::Chessboard& board,
                  const std::string& output) {
  const vision::Intrinsics& k = found.lens.intrinsics;
  const vision::Intrinsics& s = found.spread;
  const vision::Distortion& d = found.lens.distortion;
  std::printf("lens of a %s camera from %zu of %zu views of a %dx%d chessboard (%.1f mm squares)\n",
              size_text(found.image.width, found.image.height).c_str(), found.views_used(), found.view_errors.size(),
              board.columns, board.rows, 1000.0 * board.square);
  std::printf("  fx %.2f +- %.2f px, fy %.2f +- %.2f px, cx %.2f +- %.2f px, cy %.2f +- %.2f px\n", k.fx, s.fx, k.fy,
              s.fy, k.cx, s.cx, k.cy, s.cy);
  std::printf("  distortion k1 %.5f, k2 %.5f, p1 %.5f, p2 %.5f, k3 %.5f\n", d.k1, d.k2, d.p1, d.p2, d.k3);
  std::printf("  RMS reprojection error %.3f px\n", found.rms);
  for (std::size_t n = 0; n < found.view_errors.size(); ++n) {
    if (found.view_errors[n]) {
      std::printf("  %s: %.3f px\n", collected.names[n].c_str(), *found.view_errors[n]);
    } else {
      std::printf("  %s: no board found\n", collected.names[n].c_str());
    }
  }
  std::printf("wrote %s (lens only: complete it with terraclean calibrate IMAGE --lens %s and --marker, --territory "
              "or --scenario)\n",
              output.c_str(), output.c_str());
}

}  // namespace

vision::Chessboard parse_chessboard(const std::string& text, double square) {
  vision::Chessboard board;
  const std::size_t x = text.find_first_of("xX");
  const auto whole_number = [](const std::string& digits) {
    return !digits.empty() && digits.size() <= 6 && digits.find_first_not_of("0123456789") == std::string::npos;
  };
  if (x == std::string::npos || !whole_number(text.substr(0, x)) || !whole_number(text.substr(x + 1))) {
    throw std::invalid_argument("--chessboard must be COLSxROWS, the inner corners along a row and down a column "
                                "(e.g. 9x6), got '" + text + "'");
  }
  board.columns = std::stoi(text.substr(0, x));
  board.rows = std::stoi(text.substr(x + 1));
  if (!(std::isfinite(square) && square > 0.0)) {
    throw std::invalid_argument("--square must be the side of a square in metres, > 0, got " + number_text(square));
  }
  board.square = square;
  try {
    board.validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("--chessboard '" + text + "': " + error.what());
  }
  return board;
}

int run_lens_calibration(const LensCalibrateArguments& args) {
  const vision::Chessboard board = parse_chessboard(args.chessboard, args.square);
  if (args.images.empty() == args.camera.empty()) {
    throw std::invalid_argument("--chessboard takes the board's IMAGES or --camera SRC, not both or neither");
  }
  if (args.frames < vision::kMinLensViews || args.frames > 1000) {
    throw std::invalid_argument("--frames must be " + std::to_string(vision::kMinLensViews) + " to 1000 views, got " +
                                std::to_string(args.frames));
  }
  const Collected collected = args.camera.empty() ? views_from_files(args.images, board)
                                                  : views_from_camera(args, board);
  if (!args.camera.empty() && collected.frames_read == 0) {
    std::cerr << "terraclean: no frame could be read from " << args.camera << '\n';
    return kTaskFailed;
  }
  vision::LensCalibrationOptions options;
  options.k3 = args.k3;
  vision::LensCalibration found;
  try {
    found = vision::calibrate_lens(collected.views, collected.image, options);
  } catch (const vision::TooFewBoardViews& error) {
    std::string missing;
    for (const std::size_t n : error.boardless()) missing += (missing.empty() ? "" : ", ") + collected.names[n];
    std::cerr << "terraclean: " << error.what();
    if (!missing.empty()) {
      std::cerr << "; no " << board.columns << "x" << board.rows << " chessboard found in " << missing;
    } else if (!args.camera.empty()) {
      std::cerr << " distinct views in " << args.camera;
    }
    std::cerr << '\n';
    return kTaskFailed;
  } catch (const vision::CalibrationError& error) {
    std::cerr << "terraclean: " << error.what() << '\n';
    return kTaskFailed;
  }
  vision::save_lens_file({found.image, found.lens}, args.output);
  if (!args.quiet) {
    print_report(found, collected, board, args.output);
  }
  return kSuccess;
}

}  // namespace terraclean::apps
