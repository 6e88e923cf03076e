#pragma once
/// The executive's RobotDriver over the radio link to a real robot (or to
/// `terraclean robot-sim`): each control period it sends one WHEEL_SPEED,
/// then reads telemetry until the next period begins on a steady clock, so
/// commands leave at a fixed rate. It keeps the link's health (time since
/// the last telemetry, message counts) and stops the robot when destroyed.
///
/// The robot's own watchdog (docs/protocol.md, "Watchdog") is the last line
/// of defence: commands hold for at most its timeout, so a PC that dies
/// leaves the robot standing within timeout + one robot control period.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>

#include "terraclean/behavior/robot_driver.hpp"
#include "terraclean/firmware/messages.hpp"
#include "terraclean/link/robot_connection.hpp"

namespace terraclean::link {

struct LinkDriverConfig {
  /// Control period: one command per period [s]. 1/30 s suits a 30 fps camera.
  double period = 1.0 / 30.0;
  /// No telemetry for this long and the link counts as lost [s]. The robot
  /// sends telemetry every 50 ms by default.
  double link_timeout = 0.5;
  /// `duration_ms` of each WHEEL_SPEED [ms]; 0 holds it until the robot's watchdog.
  std::uint16_t command_duration_ms = 0;
  /// A HEARTBEAT is sent this often while driving [s]; 0 sends none.
  double heartbeat_period = 1.0;
};

/// One WHEEL_SPEED as sent.
struct SentCommand {
  std::chrono::steady_clock::time_point sent;  ///< Just before it was handed to the link.
  std::uint8_t sequence = 0;
  float left = 0.0f;   ///< [m/s]
  float right = 0.0f;  ///< [m/s]
};

/// What the driver knows of the link.
struct LinkHealth {
  std::uint64_t commands_sent = 0;       ///< WHEEL_SPEED frames.
  std::uint64_t stops_sent = 0;          ///< STOP frames, repetitions included.
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t telemetry_received = 0;
  std::uint64_t acknowledgements = 0;
  std::uint64_t commands_rejected = 0;   ///< WHEEL_SPEEDs the robot acknowledged as rejected.
  std::uint64_t overruns = 0;            ///< drive() called a whole period late: the schedule started afresh.
  std::optional<firmware::Telemetry> last_telemetry;
};

class LinkRobotDriver final : public behavior::RobotDriver {
 public:
  using Clock = std::chrono::steady_clock;
  using CommandObserver = std::function<void(const SentCommand& command)>;

  /// `connection` must outlive the driver. Throws std::invalid_argument for
  /// a period or timeout that is not positive and finite.
  explicit LinkRobotDriver(RobotConnection& connection, const LinkDriverConfig& config = {});
  /// Stops the robot (StopReason::kShutdown) unless stop() was called since
  /// the last command. Never throws.
  ~LinkRobotDriver() override;
  LinkRobotDriver(const LinkRobotDriver&) = delete;
  LinkRobotDriver& operator=(const LinkRobotDriver&) = delete;

  /// Sends `wheels` [m/s] and returns when the next control period begins,
  /// having read whatever the robot sent meanwhile. Periods follow a fixed
  /// schedule on the steady clock, so the caller's work between two drives
  /// does not stretch them, as long as it takes less than one period.
  /// Throws LinkError.
  void drive(const control::WheelSpeeds& wheels) override;
  /// [s]
  double period() const override { return config_.period; }

  /// Sends HEARTBEATs (which do not move the robot) every 100 ms until the
  /// first telemetry arrives or `timeout` [ms] passes; true when it came.
  /// A robot on UDP answers only once it has heard from the PC.
  bool wait_for_robot(std::chrono::milliseconds timeout);

  /// Sends STOP and waits up to 50 ms for its acknowledgement, up to
  /// `attempts` times (a radio link loses frames). True when acknowledged.
  /// The robot ramps its wheels to zero within its acceleration limit.
  bool stop(firmware::StopReason reason = firmware::StopReason::kRequested, int attempts = 5);

  /// Reads what has arrived, without waiting.
  void poll();

  /// Time since the last telemetry, or since the driver was made if none came [s].
  double since_telemetry() const;
  /// No telemetry for longer than the configured link timeout.
  bool link_lost() const { return since_telemetry() > config_.link_timeout; }

  const LinkHealth& health() const { return health_; }
  /// The PC end's receive counters (frames from the robot).
  const firmware::LinkCounters& counters() const { return connection_.counters(); }
  const LinkDriverConfig& config() const { return config_; }

  /// Called with every WHEEL_SPEED sent, e.g. to log it.
  void set_command_observer(CommandObserver observer) { observer_ = std::move(observer); }

 private:
  /// Takes messages until `deadline`; returns early once `until` is true.
  void receive_until(Clock::time_point deadline, const std::function<bool()>& until = {});
  void take(const ReceivedMessage& received);

  RobotConnection& connection_;
  LinkDriverConfig config_;
  LinkHealth health_;
  CommandObserver observer_;
  Clock::time_point created_;
  Clock::time_point last_telemetry_;
  bool telemetry_seen_ = false;
  bool period_started_ = false;
  Clock::time_point period_end_;
  Clock::time_point last_heartbeat_;
  bool stopped_ = true;  ///< No command since the last stop: nothing to stop at destruction.
  std::optional<std::uint8_t> awaited_stop_;
  bool stop_acknowledged_ = false;
};

}  // namespace terraclean::link
