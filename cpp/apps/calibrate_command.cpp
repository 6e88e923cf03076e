// `terraclean calibrate IMAGE -o cam.json`: the camera calibration from the
// scene, either floor markers at known places or the territory's outline and
// its known size.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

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
  std::string image;
  std::string output;
  std::vector<std::string> markers;  // "ID:X,Y"
  std::string territory;             // "circle:R" or "square:S"
  std::string scenario;              // a scenario whose territory is seen
  std::string lens;                  // a calibration file whose camera_matrix and distortion to use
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

std::optional<vision::Lens> load_lens(const std::string& path) {
  if (path.empty()) return std::nullopt;
  const vision::Calibration file = vision::load_calibration(path);
  if (!file.intrinsics()) {
    throw std::invalid_argument(path + ": --lens needs a calibration with a camera_matrix");
  }
  return vision::Lens{*file.intrinsics(), file.distortion().value_or(vision::Distortion{})};
}

geometry::ConvexRegion territory_of(const CalibrateArguments& args) {
  if (!args.scenario.empty()) {
    return scenario::load_scenario(args.scenario).territory;
  }
  scenario::GeneratorOptions spec;
  scenario::parse_territory_spec(args.territory, spec);
  return scenario::territory_of(spec);
}

int run_calibrate(const CalibrateArguments& args) {
  const int ways = (args.markers.empty() ? 0 : 1) + (args.territory.empty() ? 0 : 1) + (args.scenario.empty() ? 0 : 1);
  if (ways != 1) {
    throw std::invalid_argument("give exactly one of --marker (4 or more), --territory or --scenario");
  }
  const cv::Mat frame = cv::imread(args.image, cv::IMREAD_COLOR);
  if (frame.empty()) {
    throw std::invalid_argument("cannot read image " + args.image + " (a PNG, JPEG or other format OpenCV reads)");
  }
  const std::optional<vision::Lens> lens = load_lens(args.lens);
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
      "calibrate", "Write a camera calibration from an image of floor markers or of the territory's line");
  auto args = std::make_shared<CalibrateArguments>();
  command->add_option("IMAGE", args->image, "Camera image of the scene")->required();
  command->add_option("-o,--output", args->output, "Calibration file to write (terraclean-camera JSON)")->required();
  command->add_option("--marker", args->markers,
                      "A floor marker ID:X,Y (DICT_4X4_50 id and centre in metres); give 4 or more");
  command->add_option("--territory", args->territory,
                      "The territory's true size, circle:RADIUS or square:SIDE [m], centred on the origin");
  command->add_option("--scenario", args->scenario, "A scenario whose territory is the one seen");
  command->add_option("--lens", args->lens, "A calibration file whose camera_matrix and distortion to undistort with");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  command->callback([args, &status] { status = run_reporting_errors([&] { return run_calibrate(*args); }); });
}

}  // namespace terraclean::apps
