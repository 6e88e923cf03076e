// `terraclean calibrate IMAGE -o cam.json`: the camera calibration from the
// scene, either floor markers at known places or the territory's outline and
// its known size; or, with --chessboard, the lens calibration from views of
// a chessboard (calibrate_lens.hpp) that the floor calibration completes.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "calibrate_lens.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/scene_calibration.hpp"

namespace terraclean::apps {

namespace {

using geometry::Vec2;

struct CalibrateArguments {
  std::vector<std::string> images;   // one for the floor; the chessboard views for the lens
  std::string output;
  std::vector<std::string> markers;  // "ID:X,Y"
  std::string territory;             // "circle:R" or "square:S"
  std::string scenario;              // a scenario whose territory is seen
  std::string lens;                  // a calibration file whose camera_matrix and distortion to use
  std::string chessboard;            // "COLSxROWS": calibrate the lens instead
  double square = 0.0;               // [m]
  bool square_given = false;
  std::string camera;                // chessboard views from a camera
  std::size_t frames = 15;
  bool frames_given = false;
  bool k3 = false;
  bool quiet = false;
};

/// "ID:X,Y" -> a placement; std::invalid_argument naming the text otherwise.
vision::MarkerPlacement parse_marker(const std::string& text) {
  vision::MarkerPlacement marker;
  const std::size_t colon = text.find(':');
  const std::size_t comma = text.find(',', colon == std::string::npos ? 0 : colon);
  try {
    if (colon == std::string::npos || comma == std::string::npos) throw std::invalid_argument("form");
    std::size_t used = 0;
    marker.id = std::stoi(text.substr(0, colon), &used);
    if (used != colon || marker.id < 0 || marker.id >= 50) throw std::invalid_argument("id");
    const std::string x = text.substr(colon + 1, comma - colon - 1);
    const std::string y = text.substr(comma + 1);
    marker.center = {std::stod(x, &used), 0.0};
    if (used != x.size()) throw std::invalid_argument("x");
    marker.center.y() = std::stod(y, &used);
    if (used != y.size() || !std::isfinite(marker.center.x()) || !std::isfinite(marker.center.y())) {
      throw std::invalid_argument("y");
    }
  } catch (const std::logic_error&) {
    throw std::invalid_argument("--marker must be ID:X,Y with a DICT_4X4_50 id (0-49) and its floor centre in metres, got '" +
                                text + "'");
  }
  return marker;
}

/// The lens of `path`, lens-only or whole, for images of `size`.
std::optional<vision::Lens> load_lens(const std::string& path, const cv::Mat& frame) {
  if (path.empty()) return std::nullopt;
  const vision::LensFile file = vision::load_lens_file(path);
  if (file.image.width != frame.cols || file.image.height != frame.rows) {
    throw std::invalid_argument("--lens " + path + " is for " + std::to_string(file.image.width) + "x" +
                                std::to_string(file.image.height) + " images, the image is " +
                                std::to_string(frame.cols) + "x" + std::to_string(frame.rows));
  }
  return file.lens;
}

geometry::ConvexRegion territory_of(const CalibrateArguments& args) {
  if (!args.scenario.empty()) {
    return scenario::load_scenario(args.scenario).territory;
  }
  scenario::GeneratorOptions spec;
  scenario::parse_territory_spec(args.territory, spec);
  return scenario::territory_of(spec);
}

int run_lens(const CalibrateArguments& args) {
  if (!args.markers.empty() || !args.territory.empty() || !args.scenario.empty() || !args.lens.empty()) {
    throw std::invalid_argument("--chessboard calibrates the lens, --marker, --territory, --scenario and --lens the "
                                "floor: first the lens, then the floor with --lens");
  }
  if (!args.square_given) {
    throw std::invalid_argument("--chessboard needs --square, the side of a square in metres");
  }
  if (args.frames_given && args.camera.empty()) {
    throw std::invalid_argument("--frames counts the views from --camera");
  }
  LensCalibrateArguments lens;
  lens.images = args.images;
  lens.camera = args.camera;
  lens.frames = args.frames;
  lens.chessboard = args.chessboard;
  lens.square = args.square;
  lens.k3 = args.k3;
  lens.output = args.output;
  lens.quiet = args.quiet;
  return run_lens_calibration(lens);
}

int run_calibrate(const CalibrateArguments& args) {
  if (!args.chessboard.empty()) {
    return run_lens(args);
  }
  if (args.square_given || !args.camera.empty() || args.frames_given || args.k3) {
    throw std::invalid_argument("--square, --camera, --frames and --k3 are for the lens calibration, with --chessboard");
  }
  const int ways = (args.markers.empty() ? 0 : 1) + (args.territory.empty() ? 0 : 1) + (args.scenario.empty() ? 0 : 1);
  if (ways != 1) {
    throw std::invalid_argument("give exactly one of --marker (4 or more), --territory or --scenario, or "
                                "--chessboard for the lens");
  }
  if (args.images.size() != 1) {
    throw std::invalid_argument("the floor calibration takes one IMAGE, got " + std::to_string(args.images.size()));
  }
  const std::string& image = args.images.front();
  const cv::Mat frame = cv::imread(image, cv::IMREAD_COLOR);
  if (frame.empty()) {
    throw std::invalid_argument("cannot read image " + image + " (a PNG, JPEG or other format OpenCV reads)");
  }
  const std::optional<vision::Lens> lens = load_lens(args.lens, frame);
  vision::Calibration calibration = [&] {
    if (!args.markers.empty()) {
      std::vector<vision::MarkerPlacement> markers;
      for (const std::string& text : args.markers) markers.push_back(parse_marker(text));
      return vision::calibrate_from_markers(frame, markers, lens);
    }
    return vision::calibrate_from_territory(frame, territory_of(args), lens);
  }();
  vision::save_calibration(calibration, args.output);
  if (!args.quiet) {
    const vision::ImageSize size = calibration.image();
    const Vec2 centre = calibration.to_floor({0.5 * (size.width - 1), 0.5 * (size.height - 1)});
    std::printf("image centre sees floor (%.3f, %.3f) m at %.2f mm per pixel\nwrote %s\n", centre.x(), centre.y(),
                1000.0 * calibration.metres_per_pixel(centre), args.output.c_str());
  }
  return kSuccess;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "calibrate",
      "Write a camera calibration from an image of floor markers or of the territory's line, or the lens's from "
      "views of a chessboard");
  auto args = std::make_shared<CalibrateArguments>();
  command->add_option("IMAGES", args->images,
                      "Camera image of the scene; with --chessboard, the images of the board (15 or so)");
  command->add_option("-o,--output", args->output, "Calibration file to write (terraclean-camera JSON)")->required();
  command->add_option("--marker", args->markers,
                      "A floor marker ID:X,Y (DICT_4X4_50 id and centre in metres); give 4 or more");
  command->add_option("--territory", args->territory,
                      "The territory's true size, circle:RADIUS or square:SIDE [m], centred on the origin");
  command->add_option("--scenario", args->scenario, "A scenario whose territory is the one seen");
  command->add_option("--lens", args->lens,
                      "A calibration file (lens-only or whole) whose camera_matrix and distortion to undistort with");
  command->add_option("--chessboard", args->chessboard,
                      "Calibrate the lens from a chessboard of COLSxROWS inner corners (e.g. 9x6); writes a lens-only "
                      "file for --lens");
  auto* square = command->add_option("--square", args->square, "With --chessboard: the side of a square [m]");
  command->add_option("--camera", args->camera,
                      "With --chessboard: take the views from a device index, video file or stream URL");
  auto* frames = command->add_option("--frames", args->frames,
                                     "With --camera: how many distinct views of the board to collect (default 15)");
  command->add_flag("--k3", args->k3, "With --chessboard: fit the radial term k3 too (wide-angle lenses)");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  command->callback([args, square, frames, &status] {
    args->square_given = square->count() > 0;
    args->frames_given = frames->count() > 0;
    status = run_reporting_errors([&] { return run_calibrate(*args); });
  });
}

}  // namespace terraclean::apps
