#pragma once
/// What the control loop tells the console once per period: where the robot
/// and the objects are, the push under way, and the status panel's figures.
/// Plain data, copied into the console's latest-value slot; the console's
/// threads turn it into JSON (snapshot_json.hpp, docs/console.md).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "terraclean/planning/plan.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::console {

/// How sure the loop is of an object.
enum class ObjectState {
  seen,    ///< Where it is now (seen in this frame, or the simulator's truth).
  unseen,  ///< Missed in the last frames: kept where it was last seen (a ghost).
  hidden,  ///< Under the robot's body: predicted to move with it.
  gone,    ///< Off the territory.
};
const char* to_string(ObjectState state);

struct ObjectMark {
  std::string id;
  geometry::Vec2 position{0.0, 0.0};  ///< [m], world frame.
  double radius = 0.0;                ///< [m].
  ObjectState state = ObjectState::seen;
};

/// The radio link's health and the robot's telemetry (control only).
struct LinkStatus {
  std::uint64_t frames_ok = 0;           ///< Frames from the robot that decoded.
  std::uint64_t bad_crc = 0;             ///< Frames refused for their checksum.
  std::uint64_t sequence_lost = 0;       ///< Frames the sequence numbers say were lost.
  std::uint64_t commands_sent = 0;
  std::uint64_t telemetry_received = 0;
  std::uint64_t overruns = 0;            ///< Periods that began a whole period late.
  double since_telemetry = 0.0;          ///< [s]
  std::optional<double> battery;         ///< [V]
  std::optional<double> left_speed;      ///< Left wheel speed the robot commands now [m/s].
  std::optional<double> right_speed;     ///< [m/s]
};

/// Whether the loop is running, held by the operator, or over.
enum class RunMode { running, paused, stopped, ended };
const char* to_string(RunMode mode);

struct Snapshot {
  double elapsed = 0.0;   ///< Wall time since the program started [s].
  double run_time = 0.0;  ///< The executive's clock [s] (simulated time in simulate).
  scenario::Pose robot;   ///< [m, rad]
  bool robot_lost = false;   ///< The robot's pose is not known.
  bool robot_stale = false;  ///< The marker was not seen in the last frame: its last pose.
  std::vector<ObjectMark> objects;
  std::optional<planning::Push> push;  ///< The push under way.
  std::string state;                   ///< Executive::state(): "plan", "approach", "push", ...
  std::string reason;                  ///< Executive::last_reason().
  std::size_t objects_left = 0;
  std::size_t pushes_attempted = 0;
  std::size_t pushes_succeeded = 0;
  std::size_t replans = 0;
  double loop_period = 0.0;         ///< The last control period [s].
  double loop_period_median = 0.0;  ///< Median of the recent periods [s].
  std::optional<LinkStatus> link;
  RunMode mode = RunMode::running;
  std::string outcome;                  ///< With RunMode::stopped or ended: "cleared", "stopped_by_operator", ...
  std::optional<bool> stop_acknowledged;  ///< Once a STOP was sent: whether the robot acknowledged it.
};

}  // namespace terraclean::console
