#include "motor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terraclean::sim::detail {

WheelCommand limit_command(const scenario::Robot& robot, const WheelCommand& command) {
  const double v_max = robot.max_speed;
  WheelCommand out{std::clamp(command.left, -v_max, v_max), std::clamp(command.right, -v_max, v_max)};
  const double turn = std::abs(out.right - out.left) / robot.wheel_base;
  if (turn > robot.max_angular_speed) {
    const double scale = robot.max_angular_speed / turn;
    out.left *= scale;
    out.right *= scale;
  }
  return out;
}

WheelCommand accelerate(const scenario::Robot& robot, const WheelCommand& current,
                        const WheelCommand& target, double dt) {
  const double dv = robot.max_acceleration * dt;
  return {current.left + std::clamp(target.left - current.left, -dv, dv),
          current.right + std::clamp(target.right - current.right, -dv, dv)};
}

Twist twist(const scenario::Robot& robot, const WheelCommand& wheels) {
  return {0.5 * (wheels.left + wheels.right), (wheels.right - wheels.left) / robot.wheel_base};
}

double standard_normal(scenario::Rng& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: log is finite.
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void integrate_unicycle(scenario::Pose& pose, const Twist& twist, double dt) {
  pose.position.x() += twist.linear * std::cos(pose.heading) * dt;
  pose.position.y() += twist.linear * std::sin(pose.heading) * dt;
  pose.heading += twist.angular * dt;
}

}  // namespace terraclean::sim::detail
