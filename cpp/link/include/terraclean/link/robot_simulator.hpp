#pragma once
/// A simulated robot that runs the real firmware: the robot side of the
/// link (firmware::RobotCore) drives the Box2D robot of a sim::Simulator.
/// Bytes from the link go into the RobotCore; each physics step ticks it
/// with the simulated time [ms] and encoder counts integrated from the
/// wheel speeds the simulated motors reached; its output wheel speeds drive
/// the next step; what it queues (telemetry, acknowledgements) goes back.
///
/// It keeps a record for tests and reports: every WHEEL_SPEED the robot
/// accepted (arrival and application times), and every watchdog stop with
/// the last valid command before it. Stepping is explicit, so the same loop
/// runs in real time (`terraclean robot-sim`) or as fast as a test likes.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "terraclean/firmware/frame_decoder.hpp"
#include "terraclean/firmware/robot_core.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::link {

/// The firmware configuration of `robot`: its wheel base, speed and
/// acceleration limits; the other fields keep their defaults.
firmware::RobotConfig robot_config_for(const scenario::Robot& robot);

struct RobotSimulatorOptions {
  /// The firmware's configuration; by default robot_config_for(scenario.robot).
  std::optional<firmware::RobotConfig> robot;
  /// With a key the robot requires signed frames and signs its own.
  std::optional<firmware::SigningKey> signing_key;
  /// Link id in the robot's signatures.
  std::uint8_t link_id = 1;
  sim::SimOptions sim;
  /// The battery voltage the telemetry reports [mV].
  std::uint16_t battery_mv = 7400;
};

/// A WHEEL_SPEED the robot accepted.
struct CommandRecord {
  std::uint8_t sequence = 0;
  float left = 0.0f;   ///< [m/s]
  float right = 0.0f;  ///< [m/s]
  double stamp = 0.0;  ///< Simulated time of the robot's tick before it arrived: the watchdog's stamp [s].
  std::chrono::steady_clock::time_point received;  ///< When its bytes were handed in.
  std::chrono::steady_clock::time_point applied;   ///< When the tick that drove it ran.
};

/// The watchdog stopping the wheels.
struct WatchdogStop {
  double last_command = 0.0;  ///< Stamp of the last valid WHEEL_SPEED before it [s], simulated; -1 if none.
  double fired = 0.0;         ///< Simulated time of the tick that zeroed the target [s].
  double wheels_zero = -1.0;  ///< Simulated time the output reached zero after the ramp-down [s]; -1 not yet.
};

class RobotSimulator {
 public:
  using CommandObserver = std::function<void(const CommandRecord& command)>;

  /// Throws std::invalid_argument if the firmware configuration is not valid.
  explicit RobotSimulator(const scenario::Scenario& scenario, const RobotSimulatorOptions& options = {});

  /// Bytes received from the link, in order (for UDP: one datagram).
  void receive(std::span<const std::uint8_t> bytes);
  /// One physics step of the scenario's time step: ticks the RobotCore at
  /// the current simulated time, then steps the simulator with its output.
  void step();
  /// Takes the next frame the robot queued into `out`; its size, or 0.
  std::size_t next_frame(std::uint8_t* out, std::size_t capacity);

  const sim::Simulator& simulator() const { return simulator_; }
  const firmware::RobotCore& core() const { return core_; }
  double time() const { return simulator_.time(); }
  /// The current tick's robot time [ms].
  std::uint32_t now_ms() const;
  /// Encoder counts the robot reads now.
  const firmware::RobotSensors& sensors() const { return sensors_; }

  /// Valid WHEEL_SPEED commands received; STOPs; HEARTBEATs; PARAM_SETs.
  std::uint64_t wheel_commands() const { return wheel_commands_; }
  std::uint64_t stop_commands() const { return stop_commands_; }
  std::uint64_t heartbeats() const { return heartbeats_; }
  std::uint64_t parameter_sets() const { return parameter_sets_; }
  std::uint64_t telemetry_sent() const { return telemetry_sent_; }
  const std::vector<WatchdogStop>& watchdog_stops() const { return watchdog_stops_; }
  /// The last accepted WHEEL_SPEED, if any.
  const std::optional<CommandRecord>& last_command() const { return last_command_; }

  /// Called once per accepted WHEEL_SPEED, at the tick that applied it.
  void set_command_observer(CommandObserver observer) { observer_ = std::move(observer); }

 private:
  void note_frame(const firmware::Frame& frame, std::chrono::steady_clock::time_point received);

  sim::Simulator simulator_;
  firmware::RobotConfig config_;
  firmware::RobotCore core_;
  /// Decodes the same bytes as the core, to keep the record.
  firmware::FrameDecoder monitor_;
  firmware::RobotSensors sensors_;
  double left_travel_ = 0.0;   ///< [m]
  double right_travel_ = 0.0;  ///< [m]
  double last_tick_time_ = 0.0;
  bool ticked_ = false;

  std::vector<CommandRecord> pending_;  ///< Arrived since the last tick.
  std::optional<CommandRecord> last_command_;
  CommandObserver observer_;
  bool watchdog_was_on_ = false;
  std::vector<WatchdogStop> watchdog_stops_;
  std::uint64_t wheel_commands_ = 0;
  std::uint64_t stop_commands_ = 0;
  std::uint64_t heartbeats_ = 0;
  std::uint64_t parameter_sets_ = 0;
  std::uint64_t telemetry_sent_ = 0;
};

}  // namespace terraclean::link
