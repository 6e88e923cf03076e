#pragma once
/// The differential-drive motor model and the odometry integrator of the
/// simulated robot (private to cpp/sim).

#include "terraclean/scenario/rng.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::sim::detail {

/// The command the motors aim at: each wheel clamped to +-max_speed, then
/// both scaled down together (keeping the curvature) if the implied turn
/// rate (right - left) / wheel_base exceeds max_angular_speed.
WheelCommand limit_command(const scenario::Robot& robot, const WheelCommand& command);

/// Moves each motor's speed toward `target` by at most max_acceleration * dt.
/// Each wheel is limited on its own, so while both ramp, the turn rate can
/// transiently differ from the target's (never the speeds' bounds).
WheelCommand accelerate(const scenario::Robot& robot, const WheelCommand& current,
                        const WheelCommand& target, double dt);

/// Forward speed v = (l + r) / 2 [m/s] and turn rate w = (r - l) / wheel_base [rad/s].
struct Twist {
  double linear = 0.0;
  double angular = 0.0;
};
Twist twist(const scenario::Robot& robot, const WheelCommand& wheels);

/// One standard normal deviate by Box-Muller from two uniforms of `rng`
/// (the pair's cosine branch only, so each call draws exactly two uniforms).
double standard_normal(scenario::Rng& rng);

/// Advances `pose` by the unicycle model over `dt` with the same explicit
/// scheme Box2D uses for the body (position along the heading at the start
/// of the step, then the heading), so exact odometry tracks the body to
/// float rounding on a contact-free run.
void integrate_unicycle(scenario::Pose& pose, const Twist& twist, double dt);

}  // namespace terraclean::sim::detail
