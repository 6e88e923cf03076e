// `terraclean detect IMAGE|--camera SRC --calib FILE [--json]`: the territory,
// the objects and the robot's pose seen by the overhead camera, in floor
// coordinates (docs/formats.md, "Detections").

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/vision/detection_overlay.hpp"
#include "terraclean/vision/detections_json.hpp"
#include "terraclean/vision/detector.hpp"
#include "terraclean/vision/frame_source.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::apps {

namespace {

struct DetectArguments {
  std::string image;
  std::string camera;
  std::string calibration;
  std::string scenario;  // the robot's shape; defaults otherwise
  bool json = false;
  std::string output;
  std::string overlay;
  std::size_t frames = 0;  // 0: until the stream ends
  double marker_height = 0.0;  // [m]
  bool quiet = false;
};

/// One line of text about one frame's detections.
std::string summarize(const vision::Detections& seen) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  if (!seen.territory) {
    text << "territory: not found";
  } else if (seen.territory->is_circle()) {
    text << "territory: circle of radius " << seen.territory->radius() << " m at (" << seen.territory->center().x()
         << ", " << seen.territory->center().y() << ")";
  } else {
    text << "territory: polygon of " << seen.territory->vertices().size() << " vertices";
  }
  std::size_t inside = 0;
  for (const auto& object : seen.objects) inside += object.inside ? 1 : 0;
  text << "; " << seen.objects.size() << " objects (" << inside << " inside)";
  if (!seen.robot) {
    text << "; robot: not seen";
  } else {
    const auto& pose = seen.robot->pose;
    text << "; robot at (" << pose.position.x() << ", " << pose.position.y() << ") heading ";
    text.precision(1);
    text << pose.heading * 180.0 / std::numbers::pi << " deg";
    if (seen.robot->stale) text << " (stale, " << seen.robot->age << " frames)";
    if (seen.robot_lost) text << ", lost";
  }
  return text.str();
}

std::string line_of(const vision::Detections& seen) { return vision::detections_to_json(seen).dump() + "\n"; }

int run_detect(const DetectArguments& args) {
  if (args.image.empty() == args.camera.empty()) {
    throw std::invalid_argument("give either an IMAGE or --camera SRC, not both or neither");
  }
  const vision::Calibration calibration = vision::load_calibration(args.calibration);
  const scenario::Scenario seen_scenario =
      args.scenario.empty() ? scenario::Scenario{} : scenario::load_scenario(args.scenario);
  const scenario::Robot& robot = seen_scenario.robot;
  if (!(args.marker_height >= 0.0 && args.marker_height < 1.0)) {
    throw std::invalid_argument("--marker-height must be within [0, 1) m, got " + std::to_string(args.marker_height));
  }
  vision::Detector detector(calibration,
                            perception::detector_config(robot, seen_scenario.line_width, args.marker_height));
  vision::Tracker tracker(perception::tracker_config(robot));

  if (!args.image.empty()) {
    cv::Mat frame = cv::imread(args.image, cv::IMREAD_COLOR);
    if (frame.empty()) {
      throw std::invalid_argument("cannot read image " + args.image + " (a PNG, JPEG or other format OpenCV reads)");
    }
    const vision::Detections& seen = tracker.update(detector.detect(frame));
    const std::string text = args.json ? scenario::layout_json(vision::detections_to_json(seen)) : summarize(seen) + "\n";
    if (!args.overlay.empty()) {
      vision::draw_detections(frame, seen, calibration);
      render::save_png(frame, args.overlay);
    }
    if (!args.output.empty()) {
      scenario::write_file_atomically(args.output, text);
    } else if (!args.quiet || args.json) {
      std::cout << text;
    }
    return seen.territory ? kSuccess : kTaskFailed;
  }

  // A camera: one JSON object (or summary line) per frame.
  vision::CaptureSource camera(args.camera);
  std::string collected;
  std::size_t count = 0;
  while (args.frames == 0 || count < args.frames) {
    const std::optional<vision::Frame> frame = camera.next();
    if (!frame) break;
    const vision::Detections& seen = tracker.update(detector.detect(frame->image));
    const std::string text = args.json ? line_of(seen) : summarize(seen) + "\n";
    if (!args.output.empty()) {
      collected += text;
    } else if (!args.quiet || args.json) {
      std::cout << text << std::flush;
    }
    ++count;
  }
  if (!args.output.empty()) {
    scenario::write_file_atomically(args.output, collected);
  }
  if (count == 0) {
    std::cerr << "terraclean detect: no frame could be read from " << args.camera << '\n';
    return kTaskFailed;
  }
  return kSuccess;
}

}  // namespace

void add_detect_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "detect", "Find the territory, the objects and the robot in a camera image or stream, in floor coordinates");
  auto args = std::make_shared<DetectArguments>();
  command->add_option("IMAGE", args->image, "Camera image (PNG, JPEG, ...)");
  command->add_option("--camera", args->camera,
                      "Camera instead of an image: a device index, a video file or a stream URL; one result per frame");
  command->add_option("--calib", args->calibration, "Camera calibration (terraclean-camera JSON)")->required();
  command->add_option("--scenario", args->scenario, "Scenario whose robot (marker size, footprint) is seen");
  command->add_flag("--json", args->json, "Print terraclean-detections JSON (one object per line with --camera)");
  command->add_option("-o,--output", args->output, "Write the result to this file instead");
  command->add_option("--overlay", args->overlay, "Draw the detections onto the image and write it as this PNG");
  command->add_option("--marker-height", args->marker_height,
                      "How far above the floor the robot's marker is [m] (needs a calibration with a camera_matrix)");
  command->add_option("--frames", args->frames, "With --camera, stop after this many frames (0: at the end)");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors (and JSON, if asked)");
  command->callback([args, &status] { status = run_reporting_errors([&] { return run_detect(*args); }); });
}

}  // namespace terraclean::apps
