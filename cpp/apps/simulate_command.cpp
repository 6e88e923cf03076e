// `terraclean simulate FILE`: a physics run with the closed-loop executive.
// With --realtime --ui PORT, the operator console (docs/console.md) shows it
// live: Pause holds the simulation, STOP ends the run (exit status 1).

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <opencv2/videoio.hpp>
#include <thread>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "operator_console.hpp"
#include "terraclean/behavior/policy.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/console/snapshot_of.hpp"
#include "terraclean/render/run_picture.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/detection_overlay.hpp"

namespace terraclean::apps {

namespace {

using geometry::Vec2;

struct SimulateArguments {
  std::string scenario;
  std::string policy = "primitive";
  std::uint64_t seed = 0;
  bool json = false;
  std::string output;
  std::string image;
  std::string video;
  std::string perception = "truth";
  double camera_tilt = 0.0;   // [deg]
  double camera_noise = 1.0;  // 0: clean, 1: moderate
  double camera_fps = 30.0;   // frames per simulated second
  int camera_latency = 1;     // frames
  int camera_jpeg = 0;        // JPEG quality; 0: none (80 is an MJPEG stream's)
  std::string camera_video;
  bool draw_detections = false;
  bool realtime = false;
  bool quiet = false;
  ConsoleArguments console;
  bool ui_bind_given = false;
};

/// Video frames every 1/fps of simulated time, into an MP4 via OpenCV.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, const scenario::Scenario& scenario) : scenario_(scenario) {
    options_.width_px = 640;
    options_.labels = false;
    const cv::Mat first = first_frame();
    writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kFramesPerSecond, first.size());
    if (!writer_.isOpened()) {
      throw std::invalid_argument("cannot write video " + path + " (OpenCV has no MP4 encoder here?)");
    }
    writer_.write(first);
  }

  void observe(const sim::Simulator& simulator) {
    trajectory_.push_back(simulator.robot().pose.position);
    if (simulator.time() + 1e-9 < next_frame_) {
      return;
    }
    next_frame_ += 1.0 / kFramesPerSecond;
    writer_.write(render::render_simulator(simulator, trajectory_, options_));
  }

 private:
  static constexpr double kFramesPerSecond = 25.0;

  /// The scenario as its file gives it: the video's first frame.
  cv::Mat first_frame() {
    std::vector<Vec2> positions;
    std::vector<double> angles;
    for (const auto& object : scenario_.objects) {
      positions.push_back(object.position);
      angles.push_back(object.angle);
    }
    return render::render_state(scenario_, positions, angles, scenario_.robot.pose, trajectory_, 0.0, options_);
  }

  const scenario::Scenario& scenario_;
  render::TopDownOptions options_;
  cv::VideoWriter writer_;
  std::vector<Vec2> trajectory_;
  double next_frame_ = 1.0 / kFramesPerSecond;
};

/// The synthetic camera's frames, as the detector saw them or with the
/// detections drawn on them, 25 per simulated second, into an MP4.
class CameraRecorder {
 public:
  CameraRecorder(const std::string& path, const vision::PinholeCamera& camera, bool draw)
      : path_(path), calibration_(vision::Calibration::of(camera)), draw_(draw) {}

  void observe(const vision::Frame& frame, const vision::Detections& detections) {
    if (frame.time + 1e-9 < next_frame_) {
      return;
    }
    next_frame_ += 1.0 / kFramesPerSecond;
    cv::Mat picture = frame.image;
    if (draw_) {
      picture = frame.image.clone();
      vision::draw_detections(picture, detections, calibration_);
    }
    if (!writer_.isOpened()) {
      writer_.open(path_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), kFramesPerSecond, picture.size());
      if (!writer_.isOpened()) {
        throw std::invalid_argument("cannot write video " + path_ + " (OpenCV has no MP4 encoder here?)");
      }
    }
    writer_.write(picture);
  }

 private:
  static constexpr double kFramesPerSecond = 25.0;
  std::string path_;
  vision::Calibration calibration_;
  bool draw_;
  cv::VideoWriter writer_;
  double next_frame_ = 0.0;
};

int run_simulate(const SimulateArguments& args) {
  sim_loop::SimulateOptions options;
  try {
    options.executive = behavior::policy_config(args.policy);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("--policy: ") + error.what());
  }
  options.policy = args.policy;
  const scenario::Scenario loaded = scenario::load_scenario(args.scenario);
  options.seed = args.seed;
  if (const auto kind = sim_loop::perception_kind_from_string(args.perception)) {
    options.perception = *kind;
  } else {
    throw std::invalid_argument("--perception must be truth or vision, got " + args.perception);
  }
  if (!(std::abs(args.camera_tilt) <= 60.0)) {
    throw std::invalid_argument("--camera-tilt must be within [-60, 60] degrees, got " + std::to_string(args.camera_tilt));
  }
  if (!(args.camera_noise >= 0.0 && args.camera_noise <= 20.0)) {
    throw std::invalid_argument("--camera-noise must be within [0, 20], got " + std::to_string(args.camera_noise));
  }
  if (!(args.camera_fps > 0.0 && args.camera_fps <= 1000.0)) {
    throw std::invalid_argument("--camera-fps must be within (0, 1000] frames per second, got " +
                                std::to_string(args.camera_fps));
  }
  if (args.camera_latency < 0 || args.camera_latency > 30) {
    throw std::invalid_argument("--camera-latency must be 0 to 30 frames, got " + std::to_string(args.camera_latency));
  }
  if (args.camera_jpeg < 0 || args.camera_jpeg > 100) {
    throw std::invalid_argument("--camera-jpeg must be a quality of 1 to 100, or 0 for none, got " +
                                std::to_string(args.camera_jpeg));
  }
  options.camera.tilt = args.camera_tilt * std::numbers::pi / 180.0;
  options.camera.noise = vision::CameraNoise::scaled(args.camera_noise);
  options.camera.frame_rate = args.camera_fps;
  options.camera.latency = args.camera_latency;
  options.camera.jpeg_quality = args.camera_jpeg;
  if (args.draw_detections && args.camera_video.empty()) {
    throw std::invalid_argument("--draw-detections needs --camera-video");
  }
  if (!args.camera_video.empty() && options.perception != sim_loop::PerceptionKind::vision) {
    throw std::invalid_argument("--camera-video needs --perception vision");
  }
  std::unique_ptr<CameraRecorder> camera_video;
  if (!args.camera_video.empty()) {
    camera_video = std::make_unique<CameraRecorder>(args.camera_video, sim_loop::framing_camera(loaded, options.camera),
                                                    args.draw_detections);
    options.frame_observer = [&](const vision::Frame& frame, const vision::Detections& detections) {
      camera_video->observe(frame, detections);
    };
  }
  validate_console_options(args.console, args.ui_bind_given);
  if (args.console.enabled() && !args.realtime) {
    throw std::invalid_argument("--ui needs --realtime");
  }
  std::unique_ptr<VideoRecorder> video;
  if (!args.video.empty()) {
    video = std::make_unique<VideoRecorder>(args.video, loaded);
  }
  const auto began = std::chrono::steady_clock::now();
  auto realtime_origin = began;  // wall time of simulated time 0, moved on by every pause
  std::unique_ptr<OperatorConsole> console;
  if (args.console.enabled()) {
    std::optional<vision::Calibration> calibration;
    if (options.perception == sim_loop::PerceptionKind::vision) {
      calibration = vision::Calibration::of(sim_loop::framing_camera(loaded, options.camera));
    }
    console = open_operator_console(args.console, loaded, std::move(calibration), began);
    std::cout << "simulate: console " << console->url() << '\n' << std::flush;
  }
  const behavior::Executive* running = nullptr;
  std::optional<vision::Detections> last_detections;
  console::Snapshot last_snapshot;
  std::optional<std::string> stopped_by;
  if (console) {
    options.frame_observer = [&, record = options.frame_observer](const vision::Frame& frame,
                                                                   const vision::Detections& detections) {
      if (record) record(frame, detections);
      last_detections = detections;
      console->offer_frame(frame, detections, running != nullptr ? running->current_push() : nullptr,
                           &last_snapshot, loaded.robot.maneuver_radius);
    };
    options.executive_observer = [&](const behavior::Executive& executive, const sim::Simulator& simulator) {
      running = &executive;
      const auto publish = [&](console::RunMode mode) {
        last_snapshot = console::snapshot_of(executive, sim_loop::SimPerception(simulator).observe());
        if (last_detections) console::mark_detections(last_snapshot, *last_detections);
        last_snapshot.mode = mode;
        console->publish(last_snapshot, std::chrono::steady_clock::now());
      };
      bool paused = false;
      std::chrono::steady_clock::time_point paused_at;
      for (;;) {
        while (const std::optional<console::OperatorCommand> command = console->take_command()) {
          if (!args.quiet) {
            std::cout << "simulate: " << console::to_string(command->action) << " from " << command->client << '\n';
          }
          if (command->action == console::OperatorAction::stop) stopped_by = command->client;
          if (command->action == console::OperatorAction::pause && !paused) {
            paused = true;
            paused_at = std::chrono::steady_clock::now();
          }
          if (command->action == console::OperatorAction::resume && paused) {
            paused = false;
            realtime_origin += std::chrono::steady_clock::now() - paused_at;
          }
        }
        if (stopped_by) {
          if (paused) realtime_origin += std::chrono::steady_clock::now() - paused_at;
          return;  // the run's progress callback ends it
        }
        publish(paused ? console::RunMode::paused : console::RunMode::running);
        if (!paused) return;
        // Paused: the simulation holds, so the robot and everything else stand still.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    };
  }
  const bool terminal = !args.quiet && isatty(STDERR_FILENO) != 0;
  auto last_report = began;
  options.observer = [&](const sim::Simulator& simulator) {
    if (video) {
      video->observe(simulator);
    }
    if (args.realtime) {
      std::this_thread::sleep_until(realtime_origin + std::chrono::duration<double>(simulator.time()));
    }
  };
  options.progress = [&](double time) {
    const auto now = std::chrono::steady_clock::now();
    if (terminal && now - last_report > std::chrono::milliseconds(250)) {
      last_report = now;
      std::fprintf(stderr, "\rsimulated %6.1f s of at most %.0f s", time, loaded.time_limit);
    }
    return !stopped_by;
  };
  behavior::RunResult run = sim_loop::simulate(loaded, options);
  if (stopped_by) {
    run.reason = "STOP from " + *stopped_by;
  }
  if (console) {
    console::Snapshot snapshot = last_snapshot;
    console::mark_run_end(snapshot, run, loaded);
    if (stopped_by) {
      snapshot.mode = console::RunMode::stopped;
      snapshot.outcome = "stopped_by_operator";
      snapshot.reason = "STOP from " + *stopped_by;
      snapshot.stop_acknowledged = true;  // the simulated robot stops with the simulation
    }
    console->publish(std::move(snapshot), std::chrono::steady_clock::now());
    console->flush(std::chrono::milliseconds(500));
  }
  if (terminal) {
    std::fprintf(stderr, "\r%60s\r", "");
  }
  const std::string text = behavior::dump_run(run);
  if (!args.output.empty()) {
    scenario::write_file_atomically(args.output, text);
  }
  if (!args.image.empty()) {
    render::save_png(render::render_run(loaded, run), args.image);
  }
  if (args.json && args.output.empty()) {
    std::cout << text;
  } else if (!args.quiet) {
    std::cout << loaded.name << ": " << behavior::summarize(run);
    for (const auto* written : {&args.output, &args.image, &args.video, &args.camera_video}) {
      if (!written->empty()) {
        std::cout << "wrote " << *written << '\n';
      }
    }
  }
  if (stopped_by) {
    std::cerr << "terraclean simulate: stopped_by_operator: STOP from " << *stopped_by << '\n';
    return kTaskFailed;
  }
  return run.outcome == behavior::RunOutcome::cleared ? kSuccess : kTaskFailed;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "simulate", "Run the closed-loop executive in the physics simulator; exit 1 unless the territory is cleared");
  auto args = std::make_shared<SimulateArguments>();
  command->add_option("FILE", args->scenario, "Scenario file or built-in example name")->required();
  command
      ->add_option("--policy", args->policy,
                   "Behaviour: primitive (the paper's model), extended (beyond it: group and relocation pushes "
                   "chosen by time), cost, minimal (Algorithm 2's search), naive (no checks)")
      ->capture_default_str();
  command->add_option("--seed", args->seed, "Seed of the simulator's noise")->capture_default_str();
  command->add_flag("--json", args->json, "Print the run as JSON (terraclean-run) instead of a summary");
  command->add_option("-o,--output", args->output, "Write the run JSON to this file");
  command->add_option("--image", args->image, "Draw the final state and the robot's trajectory into this PNG");
  command->add_option("--video", args->video, "Record the run as an MP4 video (25 frames per simulated second)");
  command->add_option("--perception", args->perception,
                      "What the executive sees: truth (the simulator's state) or vision (the synthetic camera's "
                      "frames, through the detector)")
      ->capture_default_str();
  command->add_option("--camera-tilt", args->camera_tilt, "With vision: the camera's tilt from vertical [deg]")
      ->capture_default_str();
  command->add_option("--camera-noise", args->camera_noise,
                      "With vision: image noise, 0 (clean) to 1 (moderate) and beyond")
      ->capture_default_str();
  command->add_option("--camera-fps", args->camera_fps, "With vision: frames the camera takes per simulated second")
      ->capture_default_str();
  command->add_option("--camera-latency", args->camera_latency,
                      "With vision: frame periods from taking a frame to the executive seeing it")
      ->capture_default_str();
  command->add_option("--camera-jpeg", args->camera_jpeg,
                      "With vision: JPEG quality each frame goes through, as from an MJPEG stream, e.g. 80 (0: none)")
      ->capture_default_str();
  command->add_option("--camera-video", args->camera_video,
                      "With vision: record the camera's frames as an MP4 (25 frames per simulated second), which "
                      "terraclean detect --camera can read back");
  command->add_flag("--draw-detections", args->draw_detections,
                    "Draw what the detector found onto the --camera-video frames");
  command->add_flag("--realtime", args->realtime, "Run no faster than real time");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors (and, with --ui, the console's URL)");
  add_console_options(*command, args->console);
  command->callback([args, command, &status] {
    args->ui_bind_given = command->count("--ui-bind") > 0;
    status = run_reporting_errors([&] { return run_simulate(*args); });
  });
}

}  // namespace terraclean::apps
