// `terraclean control --camera SRC --calib FILE --robot URL --scenario FILE`:
// the control PC's program for the real robot. Camera frames go through the
// detector and tracker (VisionPerception) into the executive, whose wheel
// speeds go over the radio link (LinkRobotDriver) at a fixed rate.
//
// It stops the robot (STOP, and the robot's watchdog behind it) and exits
// 1 on Ctrl-C, when the camera delivers no frame, when the robot's marker
// is lost for 3 frames after it was seen, and when no telemetry came for
// the link timeout; it exits 0 once the territory is cleared.
//
// The log (--log FILE) is JSON lines, opened at start and flushed line by
// line, so a run that is killed keeps everything up to the kill:
//   {"type": "start", ...}                                  the settings
//   {"type": "frame", "time", "mono", "index", "detections"} every frame
//   {"type": "command", "time", "mono", "seq", "left", "right"} every WHEEL_SPEED
//   {"type": "end", "outcome", "reason", "loop", "link", ...} how it ended
// With --ui, each operator action is logged too, with who sent it:
//   {"type": "operator", "action", "client"}              pause, resume, stop
// `time` is seconds since the program started, `mono` the machine's
// monotonic clock [s] (CLOCK_MONOTONIC, the clock robot-sim's command log uses).
//
// With --ui PORT, the operator console (docs/console.md) serves the live view
// and Pause, Resume and STOP; STOP ends the run with outcome
// stopped_by_operator and exit status 1.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "operator_console.hpp"
#include "stop_signal.hpp"
#include "terraclean/behavior/executive.hpp"
#include "terraclean/perception/vision_perception.hpp"
#include "terraclean/console/snapshot_of.hpp"
#include "terraclean/link/counters_json.hpp"
#include "terraclean/link/frame_grabber.hpp"
#include "terraclean/link/link_robot_driver.hpp"
#include "terraclean/link/link_url.hpp"
#include "terraclean/link/robot_connection.hpp"
#include "terraclean/link/signing_key_file.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/detections_json.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace terraclean::apps {

namespace {

using Clock = std::chrono::steady_clock;

struct ControlArguments {
  std::string camera;
  std::string calibration;
  std::string robot;
  std::string scenario;
  std::string key;
  std::string log;
  double rate = 30.0;            // [Hz]
  double link_timeout = 0.5;     // [s]
  double camera_timeout = 1.0;   // [s]
  double robot_timeout = 5.0;    // [s] for the first telemetry, and the first sighting of the marker
  int lost_frames = 3;
  double marker_height = 0.0;    // [m]
  bool quiet = false;
  ConsoleArguments console;
  bool ui_bind_given = false;
};

double monotonic_seconds(Clock::time_point time) {
  return std::chrono::duration<double>(time.time_since_epoch()).count();
}

/// The JSON-lines log, flushed after every line.
class RunLog {
 public:
  explicit RunLog(const std::string& path, Clock::time_point began) : began_(began) {
    if (path.empty()) {
      return;
    }
    file_.open(path, std::ios::trunc);
    if (!file_) {
      throw std::invalid_argument("--log: cannot write " + path);
    }
  }
  bool enabled() const { return file_.is_open(); }
  /// Writes `record` with "type" first, then "time" and "mono" of `when`.
  void write(const char* type, Clock::time_point when, const nlohmann::ordered_json& fields) {
    if (!file_.is_open()) {
      return;
    }
    nlohmann::ordered_json line = {{"type", type},
                                   {"time", std::chrono::duration<double>(when - began_).count()},
                                   {"mono", monotonic_seconds(when)}};
    for (const auto& [key, value] : fields.items()) {
      line[key] = value;
    }
    file_ << line.dump() << '\n' << std::flush;
  }

 private:
  Clock::time_point began_;
  std::ofstream file_;
};

/// Periods of the control loop [s].
struct LoopTimes {
  std::vector<double> periods;
  std::optional<Clock::time_point> last;
  void mark(Clock::time_point now) {
    if (last) {
      periods.push_back(std::chrono::duration<double>(now - *last).count());
    }
    last = now;
  }
  nlohmann::ordered_json to_json(double period) const {
    std::vector<double> sorted = periods;
    std::sort(sorted.begin(), sorted.end());
    const auto quantile = [&](double q) {
      return sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
    };
    std::size_t late = 0;
    for (double value : sorted) late += value > 1.5 * period ? 1 : 0;
    double total = 0.0;
    for (double value : sorted) total += value;
    return {{"iterations", sorted.size() + (last ? 1 : 0)},
            {"target_period", period},
            {"mean_period", sorted.empty() ? 0.0 : total / static_cast<double>(sorted.size())},
            {"median_period", quantile(0.5)},
            {"p99_period", quantile(0.99)},
            {"max_period", sorted.empty() ? 0.0 : sorted.back()},
            {"late", late}};
  }
};

void validate(const ControlArguments& args) {
  if (!(args.rate >= 1.0 && args.rate <= 200.0)) {
    throw std::invalid_argument("--rate must be within [1, 200] Hz, got " + std::to_string(args.rate));
  }
  if (!(args.link_timeout >= 0.05 && args.link_timeout <= 10.0)) {
    throw std::invalid_argument("--link-timeout must be within [0.05, 10] s, got " + std::to_string(args.link_timeout));
  }
  if (!(args.camera_timeout >= 0.05 && args.camera_timeout <= 30.0)) {
    throw std::invalid_argument("--camera-timeout must be within [0.05, 30] s, got " +
                                std::to_string(args.camera_timeout));
  }
  if (!(args.robot_timeout >= 0.1 && args.robot_timeout <= 120.0)) {
    throw std::invalid_argument("--robot-timeout must be within [0.1, 120] s, got " +
                                std::to_string(args.robot_timeout));
  }
  if (args.lost_frames < 1) {
    throw std::invalid_argument("--lost-frames must be >= 1, got " + std::to_string(args.lost_frames));
  }
  if (!(args.marker_height >= 0.0 && args.marker_height < 1.0)) {
    throw std::invalid_argument("--marker-height must be within [0, 1) m, got " + std::to_string(args.marker_height));
  }
  validate_console_options(args.console, args.ui_bind_given);
  try {
    link::parse_link_url(args.robot);
  } catch (const link::LinkError& error) {
    throw std::invalid_argument(std::string("--robot: ") + error.what());
  }
}

int run_control(const ControlArguments& args) {
  validate(args);
  const Clock::time_point began = Clock::now();
  const scenario::Scenario loaded = scenario::load_scenario(args.scenario);
  vision::Calibration calibration = vision::load_calibration(args.calibration);
  if (args.marker_height > 0.0 && !calibration.camera_position()) {
    throw std::invalid_argument(args.calibration + ": --marker-height needs a calibration with a camera_matrix");
  }
  link::ConnectionConfig connection_config;
  if (!args.key.empty()) {
    try {
      connection_config.signing_key = link::load_signing_key(args.key);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(std::string("--key: ") + error.what());
    }
  }
  RunLog log(args.log, began);
  const auto say = [&](const std::string& text) {
    if (!args.quiet) std::cout << "control: " << text << '\n' << std::flush;
  };

  std::unique_ptr<link::Link> transport;
  try {
    transport = link::make_link(args.robot);
  } catch (const link::LinkError& error) {
    throw std::invalid_argument(std::string("--robot: ") + error.what());
  }
  link::RobotConnection connection(std::move(transport), connection_config);
  link::LinkDriverConfig driver_config;
  driver_config.period = 1.0 / args.rate;
  driver_config.link_timeout = args.link_timeout;
  link::LinkRobotDriver driver(connection, driver_config);
  driver.set_command_observer([&](const link::SentCommand& sent) {
    log.write("command", sent.sent, {{"seq", sent.sequence}, {"left", sent.left}, {"right", sent.right}});
  });
  install_stop_signals();

  log.write("start", Clock::now(),
            {{"scenario", loaded.name}, {"camera", args.camera}, {"robot", args.robot}, {"rate", args.rate},
             {"link_timeout", args.link_timeout}, {"signed", connection_config.signing_key.has_value()}});
  LoopTimes loop;
  std::unique_ptr<OperatorConsole> console =
      open_operator_console(args.console, loaded, std::optional<vision::Calibration>(calibration), began);
  if (console) {
    // Printed even with --quiet: the token in it is the only way to control the run from the page.
    std::cout << "control: console " << console->url() << '\n' << std::flush;
  }
  const behavior::Executive* running = nullptr;  // once the executive runs, for the console
  std::optional<vision::Detections> last_detections;
  console::Snapshot last_snapshot;
  const auto snapshot_now = [&](const behavior::WorldView& view) {
    console::Snapshot snapshot = console::snapshot_of(*running, view);
    if (last_detections) console::mark_detections(snapshot, *last_detections);
    snapshot.link = console::link_status_of(driver);
    return snapshot;
  };
  const auto finish = [&](int status, const std::string& outcome, const std::string& reason,
                          const behavior::RunResult* run) {
    bool acknowledged = false;
    try {
      acknowledged = driver.stop(firmware::StopReason::kShutdown);
    } catch (const link::LinkError& error) {
      std::cerr << "terraclean control: cannot send STOP: " << error.what() << '\n';
    }
    const link::LinkHealth& health = driver.health();
    nlohmann::ordered_json fields = {
        {"outcome", outcome},
        {"reason", reason},
        {"stop_acknowledged", acknowledged},
        {"loop", loop.to_json(driver.period())},
        {"link",
         {{"commands_sent", health.commands_sent},
          {"stops_sent", health.stops_sent},
          {"telemetry_received", health.telemetry_received},
          {"overruns", health.overruns},
          {"counters", link::counters_json(driver.counters())}}}};
    if (run != nullptr) {
      fields["pushes"] = {{"attempted", run->pushes_attempted}, {"succeeded", run->pushes_succeeded}};
      fields["replans"] = run->replans;
      fields["run_time"] = run->sim_time;
    }
    log.write("end", Clock::now(), fields);
    if (console && running != nullptr) {
      console::Snapshot snapshot = last_snapshot;
      snapshot.link = console::link_status_of(driver);
      snapshot.mode = outcome == "stopped_by_operator" ? console::RunMode::stopped : console::RunMode::ended;
      snapshot.outcome = outcome;
      snapshot.reason = reason;
      snapshot.push.reset();
      snapshot.stop_acknowledged = acknowledged;
      console->publish(std::move(snapshot), Clock::now());
      console->flush(std::chrono::milliseconds(500));
    }
    const auto summary = loop.to_json(driver.period());
    say(outcome + (reason.empty() ? "" : ": " + reason) + "; loop median period " +
        std::to_string(summary["median_period"].get<double>() * 1000.0) + " ms, p99 " +
        std::to_string(summary["p99_period"].get<double>() * 1000.0) + " ms; " +
        std::to_string(health.commands_sent) + " commands, " + std::to_string(health.telemetry_received) +
        " telemetry" + (acknowledged ? "; robot stopped" : "; STOP not acknowledged (the watchdog stops it)"));
    if (status != kSuccess) {
      std::cerr << "terraclean control: " << outcome << (reason.empty() ? "" : ": " + reason) << '\n';
    }
    return status;
  };

  try {
    auto camera = std::make_unique<link::FrameGrabber>(
        std::make_unique<vision::CaptureSource>(args.camera),
        std::chrono::milliseconds(static_cast<long>(std::lround(args.camera_timeout * 1000.0))));
    say("camera " + args.camera + " open");
    perception::VisionPerception perception(
        loaded, *camera, std::move(calibration), [&](const vision::Frame& frame, const vision::Detections& seen) {
          log.write("frame", Clock::now(),
                    {{"index", frame.index}, {"frame_time", frame.time}, {"detections", vision::detections_to_json(seen)}});
          if (console) {
            last_detections = seen;
            console->offer_frame(frame, seen, running != nullptr ? running->current_push() : nullptr,
                                 &last_snapshot, loaded.robot.maneuver_radius);
          }
        },
        args.marker_height);

    // Wait for the robot's first telemetry in short slices, so that Ctrl-C
    // is heard at once.
    const Clock::time_point hello_deadline =
        Clock::now() + std::chrono::milliseconds(std::lround(args.robot_timeout * 1000.0));
    while (!driver.wait_for_robot(std::chrono::milliseconds(100))) {
      if (stop_requested()) return finish(kTaskFailed, "interrupted", "stopped by a signal", nullptr);
      if (Clock::now() >= hello_deadline) {
        return finish(kTaskFailed, "link_lost",
                      "no telemetry from " + args.robot + " within " + std::to_string(args.robot_timeout) + " s",
                      nullptr);
      }
    }
    say("robot " + args.robot + " answers");

    // Wait for the robot's marker before the executive starts.
    const Clock::time_point sighting_deadline =
        Clock::now() + std::chrono::milliseconds(std::lround(args.robot_timeout * 1000.0));
    behavior::WorldView view = perception.observe();
    while (view.robot_lost) {
      driver.poll();
      if (stop_requested()) return finish(kTaskFailed, "interrupted", "stopped by a signal", nullptr);
      if (perception.camera_lost()) return finish(kTaskFailed, "camera_lost", "no frame from " + args.camera, nullptr);
      if (driver.link_lost()) return finish(kTaskFailed, "link_lost", "no telemetry for " + std::to_string(driver.since_telemetry()) + " s", nullptr);
      if (Clock::now() > sighting_deadline) {
        return finish(kTaskFailed, "robot_lost", "the robot's marker was not seen within " +
                                                     std::to_string(args.robot_timeout) + " s", nullptr);
      }
      view = perception.observe();
    }
    say("robot seen; running");

    behavior::Executive executive(loaded);
    executive.begin(view);
    running = &executive;
    // The push under way goes into the log as it starts ("push", with the
    // push as a plan file writes it) and as it ends ("push_end"), so that a
    // report of the log shows the pushes.
    std::optional<planning::Push> logged_push;
    const auto log_push_changes = [&] {
      const planning::Push* push = executive.current_push();
      const bool same = push != nullptr && logged_push && planning::same_push(*push, *logged_push);
      if (same || (push == nullptr && !logged_push)) return;
      const behavior::RunResult& counts = executive.result();
      const nlohmann::ordered_json tally = {{"attempted", counts.pushes_attempted},
                                            {"succeeded", counts.pushes_succeeded}};
      if (logged_push) {
        log.write("push_end", Clock::now(), {{"object", logged_push->object}, {"pushes", tally}});
      }
      if (push != nullptr) {
        log.write("push", Clock::now(), {{"push", planning::push_to_json(*push)}, {"pushes", tally}});
        logged_push = *push;
      } else {
        logged_push.reset();
      }
    };
    int lost_in_a_row = 0;
    bool paused = false;
    for (;;) {
      const Clock::time_point period_began = Clock::now();
      loop.mark(period_began);
      if (stop_requested()) {
        return finish(kTaskFailed, "interrupted", "stopped by a signal", &executive.result());
      }
      std::optional<std::string> stopped_by;
      while (console && !stopped_by) {
        const std::optional<console::OperatorCommand> command = console->take_command();
        if (!command) break;
        log.write("operator", Clock::now(), {{"action", console::to_string(command->action)}, {"client", command->client}});
        say(std::string(console::to_string(command->action)) + " from " + command->client);
        if (command->action == console::OperatorAction::stop) stopped_by = command->client;
        if (command->action == console::OperatorAction::pause) paused = true;
        if (command->action == console::OperatorAction::resume) paused = false;
      }
      if (stopped_by) {
        return finish(kTaskFailed, "stopped_by_operator", "STOP from " + *stopped_by, &executive.result());
      }
      // Paused: the executive waits, the robot holds still and the link stays fed.
      const std::optional<control::WheelSpeeds> wheels =
          paused ? std::optional<control::WheelSpeeds>(control::WheelSpeeds{0.0, 0.0}) : executive.tick(view);
      log_push_changes();
      if (console) {
        last_snapshot = snapshot_now(view);
        last_snapshot.mode = paused ? console::RunMode::paused : console::RunMode::running;
        console->publish(last_snapshot, period_began);
      }
      if (!wheels) {
        const behavior::RunResult& run = executive.result();
        const bool cleared = run.outcome == behavior::RunOutcome::cleared;
        return finish(cleared ? kSuccess : kTaskFailed, std::string(behavior::to_string(run.outcome)), run.reason,
                      &run);
      }
      driver.drive(*wheels);
      if (driver.link_lost()) {
        return finish(kTaskFailed, "link_lost",
                      "no telemetry for " + std::to_string(driver.since_telemetry()) + " s", &executive.result());
      }
      // A camera that is late by a few periods: hold the robot still, and
      // keep the link and its telemetry going, until a frame comes or the
      // camera timeout passes.
      const Clock::time_point waiting_since = Clock::now();
      const auto period = std::chrono::duration_cast<std::chrono::milliseconds>(
          std::chrono::duration<double>(driver_config.period));
      if (!camera->wait_for_frame(3 * period)) {
        while (!camera->wait_for_frame(std::chrono::milliseconds(1))) {
          if (stop_requested()) {
            return finish(kTaskFailed, "interrupted", "stopped by a signal", &executive.result());
          }
          if (Clock::now() - waiting_since >= std::chrono::duration<double>(args.camera_timeout)) {
            return finish(kTaskFailed, "camera_lost", "no frame from " + args.camera + " for " +
                                                          std::to_string(args.camera_timeout) + " s",
                          &executive.result());
          }
          driver.drive({0.0, 0.0});
          if (driver.link_lost()) {
            return finish(kTaskFailed, "link_lost",
                          "no telemetry for " + std::to_string(driver.since_telemetry()) + " s",
                          &executive.result());
          }
        }
      }
      view = perception.observe();
      if (perception.camera_lost()) {
        return finish(kTaskFailed, "camera_lost", "no frame from " + args.camera + " for " +
                                                      std::to_string(args.camera_timeout) + " s",
                      &executive.result());
      }
      lost_in_a_row = view.robot_lost ? lost_in_a_row + 1 : 0;
      if (lost_in_a_row >= args.lost_frames) {
        return finish(kTaskFailed, "robot_lost",
                      "the robot's marker was lost for " + std::to_string(lost_in_a_row) + " frames",
                      &executive.result());
      }
    }
  } catch (const link::LinkError& error) {
    return finish(kTaskFailed, "link_error", error.what(), nullptr);
  }
}

}  // namespace

void add_control_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "control",
      "Drive the robot over its link from an overhead camera: detect, plan, push; exit 0 once the territory is clear");
  auto args = std::make_shared<ControlArguments>();
  command->add_option("--camera", args->camera, "Camera: a device index, a video file or a stream URL")->required();
  command->add_option("--calib", args->calibration, "Camera calibration (terraclean-camera JSON)")->required();
  command->add_option("--robot", args->robot, "Robot link: udp://HOST:PORT or serial:/dev/ttyX[?baud=N]")->required();
  command->add_option("--scenario", args->scenario, "Scenario giving the territory and the robot's shape")->required();
  command->add_option("--key", args->key, "Signing key file (64 hex digits): sign commands, require signed replies");
  command->add_option("--log", args->log, "Write every frame's detections and every command as JSON lines");
  command->add_option("--rate", args->rate, "Control rate [Hz]: one command per period")->capture_default_str();
  command->add_option("--link-timeout", args->link_timeout, "Stop when no telemetry came for this long [s]")
      ->capture_default_str();
  command->add_option("--camera-timeout", args->camera_timeout, "Stop when no frame came for this long [s]")
      ->capture_default_str();
  command->add_option("--robot-timeout", args->robot_timeout,
                      "Wait this long for the robot's first telemetry, and again for its marker [s]")
      ->capture_default_str();
  command->add_option("--marker-height", args->marker_height,
                      "How far above the floor the robot's marker is [m] (needs a calibration with a camera_matrix)")
      ->capture_default_str();
  command->add_option("--lost-frames", args->lost_frames, "Stop when the marker is lost for this many frames")
      ->capture_default_str();
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors (and, with --ui, the console's URL)");
  add_console_options(*command, args->console);
  command->callback([args, command, &status] {
    args->ui_bind_given = command->count("--ui-bind") > 0;
    status = run_reporting_errors([&] { return run_control(*args); });
  });
}

}  // namespace terraclean::apps
