#pragma once
/// A top-down Box2D world of one scenario: objects sliding on a floor with
/// friction, and a differential-drive robot with a flat front bumper that
/// pushes them (docs/architecture.md, "Layers": cpp/sim). Knows nothing of the
/// planner or the controller.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "terraclean/geometry/types.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::sim {

using geometry::Vec2;

/// Wheel speed commands [m/s], positive forwards.
struct WheelCommand {
  double left = 0.0;
  double right = 0.0;
};

/// Simulator settings beyond the scenario's physics.
struct SimOptions {
  std::uint64_t seed = 0;             ///< Seeds the odometry noise.
  double odometry_noise = 0.0;        ///< Std. dev. of each measured wheel speed, relative to it (0: exact odometry).
  int velocity_iterations = 8;        ///< Box2D solver iterations per step.
  int position_iterations = 3;
};

/// Ground truth of one object.
struct ObjectState {
  std::string id;
  Vec2 position{0.0, 0.0};  ///< Centre [m].
  double angle = 0.0;       ///< [rad].
  Vec2 velocity{0.0, 0.0};  ///< [m/s].
  bool removed = false;     ///< Fully outside the territory (its circle; a box's own shape) at some step.
  double removed_at = 0.0;  ///< Simulated time of removal [s]; 0 while not removed.
};

/// Ground truth of the robot.
struct RobotState {
  scenario::Pose pose;          ///< Position [m] and heading [rad] (not wrapped to (-pi, pi]).
  double linear_speed = 0.0;    ///< Forward speed [m/s] of the body after the last step (contacts may slow it).
  double angular_speed = 0.0;   ///< [rad/s], CCW positive.
  WheelCommand wheels;          ///< Wheel speeds the motors reached [m/s].
};

/// One simulated scenario. Steps are of the scenario's physics.time_step;
/// the same scenario, options and command sequence give bit-identical states.
class Simulator {
 public:
  explicit Simulator(const scenario::Scenario& scenario, const SimOptions& options = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// Advances one time step with `command` given to the motors, which
  /// approach it within the robot's speed and acceleration limits.
  void step(const WheelCommand& command);

  double time() const;             ///< Simulated time [s].
  double time_step() const;        ///< [s].
  const scenario::Scenario& scenario() const;

  RobotState robot() const;
  /// The pose integrated from the measured (noisy) wheel speeds [m, rad].
  scenario::Pose odometry() const;
  const std::vector<ObjectState>& objects() const;
  std::size_t removed_count() const;

  /// True while the robot's body (its footprint) lies fully outside the territory.
  bool robot_outside() const;
  /// Total time the body has spent fully outside [s].
  double time_outside() const;
  /// Longest unbroken stretch fully outside [s] (a Kegelring attempt fails past 5 s).
  double longest_time_outside() const;
  /// Robot-object contacts begun so far.
  std::size_t collisions() const;

  /// Every state variable (bodies' positions, angles, velocities, motor
  /// speeds, odometry, time) in a fixed order, for determinism tests.
  std::vector<double> state_vector() const;

 private:
  class World;
  std::unique_ptr<World> world_;
};

}  // namespace terraclean::sim
