// `terraclean robot-sim --scenario FILE --listen udp://HOST:PORT [--camera-stream PORT] ...`:
// a simulated robot for the real-robot programs. The firmware's RobotCore
// drives the Box2D robot in real time; its link is UDP; with
// --camera-stream the synthetic overhead camera is served as MJPEG over
// HTTP, as a network camera would serve it. `terraclean control` (or
// terraclean.RobotLink) drives it exactly as it would drive the robot.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "stop_signal.hpp"
#include "terraclean/sim_loop/sim_camera.hpp"
#include "terraclean/link/camera_streamer.hpp"
#include "terraclean/link/counters_json.hpp"
#include "terraclean/link/link_url.hpp"
#include "terraclean/link/mjpeg_server.hpp"
#include "terraclean/link/robot_simulator.hpp"
#include "terraclean/link/signing_key_file.hpp"
#include "terraclean/link/udp_link.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera_renderer.hpp"

namespace terraclean::apps {

namespace {

using Clock = std::chrono::steady_clock;

struct RobotSimArguments {
  std::string scenario;
  std::string listen;
  int camera_stream = -1;  // TCP port; -1: no camera, 0: any free port
  std::string calib_out;
  std::string key;
  double camera_fps = 30.0;
  double camera_noise = 1.0;
  double camera_tilt = 0.0;  // [deg]
  int jpeg_quality = 80;
  double duration = 0.0;     // [s] of simulated time; 0: until a signal
  int watchdog_ms = 200;
  std::uint64_t seed = 0;
  std::string report;
  std::string command_log;
  bool quiet = false;
};

/// Seconds on the steady clock (CLOCK_MONOTONIC: the same in every process
/// of the machine), as the command logs of robot-sim and control write them.
double monotonic_seconds(Clock::time_point time) {
  return std::chrono::duration<double>(time.time_since_epoch()).count();
}

/// The link counters robot-sim reports: control's, and the frames rejected.
nlohmann::ordered_json robot_sim_counters_json(const firmware::LinkCounters& counters) {
  nlohmann::ordered_json json = link::counters_json(counters);
  json["rejected"] = counters.rejected();
  return json;
}

struct LoopStats {
  std::uint64_t steps = 0;
  std::uint64_t resyncs = 0;  ///< Times the loop fell so far behind real time that it started afresh.
  double wall_time = 0.0;     ///< [s]
};

nlohmann::ordered_json report_json(const scenario::Scenario& scenario, const link::RobotSimulator& robot,
                                   const std::string& link_url, const LoopStats& loop, int watchdog_ms,
                                   const link::CameraStreamer* camera, double camera_fps) {
  const sim::Simulator& simulator = robot.simulator();
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const sim::ObjectState& state : simulator.objects()) {
    objects.push_back({{"id", state.id},
                       {"removed", state.removed},
                       {"removed_at", state.removed_at},
                       {"final_position", {state.position.x(), state.position.y()}}});
  }
  nlohmann::ordered_json stops = nlohmann::ordered_json::array();
  for (const link::WatchdogStop& stop : robot.watchdog_stops()) {
    stops.push_back({{"last_command", stop.last_command},
                     {"fired", stop.fired},
                     {"delay", stop.last_command >= 0.0 ? stop.fired - stop.last_command : -1.0},
                     {"wheels_zero", stop.wheels_zero}});
  }
  const scenario::Pose pose = simulator.robot().pose;
  const firmware::OdometryPose& odometry = robot.core().pose();
  nlohmann::ordered_json report = {
      {"format", "terraclean-robot-sim-report"},
      {"version", 1},
      {"scenario", scenario.name},
      {"outcome", simulator.removed_count() == simulator.objects().size() ? "cleared" : "not_cleared"},
      {"sim_time", simulator.time()},
      {"wall_time", loop.wall_time},
      {"steps", loop.steps},
      {"resyncs", loop.resyncs},
      {"objects", {{"total", simulator.objects().size()}, {"removed", simulator.removed_count()}, {"list", objects}}},
      {"robot",
       {{"final_pose", {pose.position.x(), pose.position.y(), pose.heading}},
        {"odometry", {odometry.x, odometry.y, odometry.theta}},
        {"collisions", simulator.collisions()},
        {"time_outside", simulator.time_outside()}}},
      {"link", {{"url", link_url}, {"counters", robot_sim_counters_json(robot.core().counters())}}},
      {"commands",
       {{"wheel_speed", robot.wheel_commands()},
        {"stop", robot.stop_commands()},
        {"heartbeat", robot.heartbeats()},
        {"param_set", robot.parameter_sets()},
        {"last_command", robot.last_command() ? nlohmann::ordered_json(robot.last_command()->stamp)
                                              : nlohmann::ordered_json(nullptr)}}},
      {"telemetry_sent", robot.telemetry_sent()},
      {"tx_dropped", robot.core().tx_dropped()},
      {"watchdog", {{"timeout_ms", watchdog_ms}, {"tick", simulator.time_step()}, {"stops", stops}}},
  };
  if (camera != nullptr) {
    const link::MjpegStats stats = camera->stats();
    report["camera"] = {{"url", camera->url()},
                        {"fps", camera_fps},
                        {"frames_rendered", camera->rendered()},
                        {"clients_served", stats.clients_served},
                        {"parts_sent", stats.parts_sent}};
  } else {
    report["camera"] = nullptr;
  }
  return report;
}

void print_summary(const nlohmann::ordered_json& report) {
  const auto& counters = report["link"]["counters"];
  std::cout << "robot-sim: " << report["scenario"].get<std::string>() << ": " << report["objects"]["removed"]
            << " of " << report["objects"]["total"] << " objects removed in " << report["sim_time"].get<double>()
            << " s simulated (" << report["wall_time"].get<double>() << " s wall)\n"
            << "robot-sim: link: " << counters["frames_ok"] << " frames ok, " << counters["bad_crc"] << " bad CRC, "
            << counters["bad_length"] << " bad length, " << counters["bad_flags"] << " bad flags, "
            << counters["unknown_message"] << " unknown, " << counters["bad_signature"] << " bad signature, "
            << counters["replayed"] << " replayed, " << counters["unsigned_refused"] << " unsigned, "
            << counters["sequence_lost"] << " lost in sequence\n"
            << "robot-sim: commands: " << report["commands"]["wheel_speed"] << " wheel speeds, "
            << report["commands"]["stop"] << " stops; watchdog stops: " << report["watchdog"]["stops"].size() << '\n';
}

link::LinkUrl listen_address(const std::string& url) {
  link::LinkUrl parsed;
  try {
    parsed = link::parse_link_url(url);
  } catch (const link::LinkError& error) {
    throw std::invalid_argument(std::string("--listen: ") + error.what());
  }
  if (parsed.kind == link::LinkUrl::Kind::kSerial) {
    throw std::invalid_argument("--listen must be udp://HOST:PORT (or udp-listen://HOST:PORT), got " + url);
  }
  return parsed;
}

void validate(const RobotSimArguments& args) {
  if (!(args.camera_fps > 0.0 && args.camera_fps <= 120.0)) {
    throw std::invalid_argument("--camera-fps must be within (0, 120], got " + std::to_string(args.camera_fps));
  }
  if (!(args.camera_noise >= 0.0 && args.camera_noise <= 20.0)) {
    throw std::invalid_argument("--camera-noise must be within [0, 20], got " + std::to_string(args.camera_noise));
  }
  if (!(std::abs(args.camera_tilt) <= 60.0)) {
    throw std::invalid_argument("--camera-tilt must be within [-60, 60] degrees, got " +
                                std::to_string(args.camera_tilt));
  }
  if (args.camera_stream < -1 || args.camera_stream > 65535) {
    throw std::invalid_argument("--camera-stream must be a TCP port 0..65535, got " +
                                std::to_string(args.camera_stream));
  }
  if (args.jpeg_quality < 1 || args.jpeg_quality > 100) {
    throw std::invalid_argument("--jpeg-quality must be 1..100, got " + std::to_string(args.jpeg_quality));
  }
  if (!(args.duration >= 0.0 && std::isfinite(args.duration))) {
    throw std::invalid_argument("--duration must be >= 0 s, got " + std::to_string(args.duration));
  }
  if (args.watchdog_ms < firmware::kMinWatchdogTimeoutMs || args.watchdog_ms > firmware::kMaxWatchdogTimeoutMs) {
    throw std::invalid_argument("--watchdog-ms must be within [20, 2000], got " + std::to_string(args.watchdog_ms));
  }
}

int run_robot_sim(const RobotSimArguments& args) {
  validate(args);
  const scenario::Scenario loaded = scenario::load_scenario(args.scenario);
  const link::LinkUrl address = listen_address(args.listen);

  link::RobotSimulatorOptions options;
  options.sim.seed = args.seed;
  firmware::RobotConfig config = link::robot_config_for(loaded.robot);
  config.watchdog_timeout_ms = static_cast<std::uint16_t>(args.watchdog_ms);
  options.robot = config;
  if (!args.key.empty()) {
    try {
      options.signing_key = link::load_signing_key(args.key);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(std::string("--key: ") + error.what());
    }
  }
  link::RobotSimulator robot(loaded, options);

  std::unique_ptr<link::UdpLink> udp;
  try {
    udp = link::UdpLink::listen(address.host, address.port);
  } catch (const link::LinkError& error) {
    throw std::invalid_argument(std::string("--listen: ") + error.what());
  }
  const std::string link_url = "udp://" + (address.host.empty() ? std::string("0.0.0.0") : address.host) + ":" +
                               std::to_string(udp->local_port());

  sim_loop::SimCameraOptions camera_options;
  camera_options.tilt = args.camera_tilt * std::numbers::pi / 180.0;
  const vision::PinholeCamera camera = sim_loop::framing_camera(loaded, camera_options);
  if (!args.calib_out.empty()) {
    vision::save_calibration(vision::Calibration::of(camera), args.calib_out);
  }
  std::unique_ptr<link::CameraStreamer> streamer;
  if (args.camera_stream >= 0) {
    link::MjpegServerConfig server;
    server.host = address.host.empty() ? std::string("0.0.0.0") : address.host;
    server.port = static_cast<std::uint16_t>(args.camera_stream);
    server.jpeg_quality = args.jpeg_quality;
    vision::CameraNoise noise = vision::CameraNoise::scaled(args.camera_noise, args.seed);
    try {
      streamer = std::make_unique<link::CameraStreamer>(loaded, camera, noise, server);
    } catch (const link::LinkError& error) {
      throw std::invalid_argument(std::string("--camera-stream: ") + error.what());
    }
    streamer->capture(sim_loop::scene_of(robot.simulator()));
  }

  std::ofstream command_log;
  if (!args.command_log.empty()) {
    command_log.open(args.command_log, std::ios::trunc);
    if (!command_log) {
      throw std::invalid_argument("--command-log: cannot write " + args.command_log);
    }
    robot.set_command_observer([&](const link::CommandRecord& record) {
      const nlohmann::ordered_json line = {{"seq", record.sequence},
                                           {"left", record.left},
                                           {"right", record.right},
                                           {"stamp", record.stamp},
                                           {"received", monotonic_seconds(record.received)},
                                           {"applied", monotonic_seconds(record.applied)}};
      command_log << line.dump() << '\n';
    });
  }

  install_stop_signals();
  std::cout << "robot-sim: " << loaded.name << ": robot link on " << link_url << '\n';
  if (streamer) {
    std::cout << "robot-sim: camera stream on " << streamer->url() << '\n';
  }
  if (!args.calib_out.empty()) {
    std::cout << "robot-sim: camera calibration in " << args.calib_out << '\n';
  }
  std::cout << std::flush;

  const double dt = robot.simulator().time_step();
  const auto step = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const auto began = Clock::now();
  Clock::time_point origin = began;  // when step 0 was due
  LoopStats loop;
  std::uint64_t since_origin = 0;
  double next_frame = 1.0 / args.camera_fps;
  std::vector<std::uint8_t> bytes(2048);
  std::uint8_t frame[firmware::kMaxFrameSize];
  while (!stop_requested() && !(args.duration > 0.0 && robot.time() + 1e-9 >= args.duration)) {
    const Clock::time_point deadline = origin + step * static_cast<long>(since_origin + 1);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      const std::size_t count = udp->receive(bytes, left.count() > 0 ? left : std::chrono::milliseconds(0));
      if (count > 0) {
        robot.receive(std::span<const std::uint8_t>(bytes.data(), count));
      } else if (Clock::now() >= deadline || stop_requested()) {
        break;
      }
    }
    robot.step();
    ++loop.steps;
    ++since_origin;
    while (const std::size_t size = robot.next_frame(frame, sizeof frame)) {
      if (udp->has_peer()) {
        udp->send(std::span<const std::uint8_t>(frame, size));
      }
    }
    if (streamer && robot.time() + 1e-9 >= next_frame) {
      next_frame += 1.0 / args.camera_fps;
      streamer->capture(sim_loop::scene_of(robot.simulator()));
    }
    if (Clock::now() - deadline > std::chrono::milliseconds(250)) {
      // Far behind real time (the machine is busy): carry on from now rather than race.
      ++loop.resyncs;
      origin = Clock::now();
      since_origin = 0;
    }
  }
  loop.wall_time = std::chrono::duration<double>(Clock::now() - began).count();

  const nlohmann::ordered_json report =
      report_json(loaded, robot, link_url, loop, args.watchdog_ms, streamer.get(), args.camera_fps);
  streamer.reset();
  if (!args.report.empty()) {
    scenario::write_file_atomically(args.report, scenario::layout_json(report));
  }
  if (!args.quiet) {
    print_summary(report);
  }
  return kSuccess;
}

}  // namespace

void add_robot_sim_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "robot-sim",
      "A simulated robot running the robot firmware in real time, on a UDP link, with an optional MJPEG camera");
  auto args = std::make_shared<RobotSimArguments>();
  command->add_option("--scenario", args->scenario, "Scenario file or built-in example name")->required();
  command->add_option("--listen", args->listen, "Where the robot's link listens: udp://HOST:PORT")->required();
  command->add_option("--camera-stream", args->camera_stream,
                      "Serve the overhead camera as MJPEG over HTTP on this TCP port (0: any free port)");
  command->add_option("--calib-out", args->calib_out, "Write the camera's exact calibration (terraclean-camera JSON)");
  command->add_option("--key", args->key, "Signing key file (64 hex digits): require signed frames, sign replies");
  command->add_option("--camera-fps", args->camera_fps, "Camera frames per simulated second")->capture_default_str();
  command->add_option("--camera-noise", args->camera_noise, "Image noise, 0 (clean) to 1 (moderate) and beyond")
      ->capture_default_str();
  command->add_option("--camera-tilt", args->camera_tilt, "The camera's tilt from vertical [deg]")
      ->capture_default_str();
  command->add_option("--jpeg-quality", args->jpeg_quality, "JPEG quality of the stream, 1..100")
      ->capture_default_str();
  command->add_option("--duration", args->duration, "Stop after this much simulated time [s] (0: at SIGINT/SIGTERM)")
      ->capture_default_str();
  command->add_option("--watchdog-ms", args->watchdog_ms, "The firmware's command watchdog timeout [ms]")
      ->capture_default_str();
  command->add_option("--seed", args->seed, "Seed of the camera noise")->capture_default_str();
  command->add_option("--report", args->report, "Write what happened as JSON (terraclean-robot-sim-report)");
  command->add_option("--command-log", args->command_log,
                      "Write every accepted WHEEL_SPEED (seq, speeds, received and applied times) as JSON lines");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors and the URLs served");
  command->callback([args, &status] { status = run_reporting_errors([&] { return run_robot_sim(*args); }); });
}

}  // namespace terraclean::apps
