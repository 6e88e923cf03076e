#include "terraclean/planning/push_time.hpp"

#include <algorithm>
#include <cmath>

#include "terraclean/planning/corridor.hpp"

namespace terraclean::planning {

double turn_time(const PushTimeModel& model, double angle) {
  const double turn = std::abs(wrap_angle(angle));
  return turn <= model.turn_free ? 0.0 : turn / model.turn_rate + model.turn_settle;
}

double drive_time(const PushTimeModel& model, double heading, std::span<const Vec2> path, double final_heading) {
  double time = 0.0;
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 step = path[k] - path[k - 1];
    const double step_length = step.norm();
    if (step_length <= 1e-9) {
      continue;
    }
    const double step_heading = std::atan2(step.y(), step.x());
    time += turn_time(model, step_heading - heading);
    heading = step_heading;
    length += step_length;
  }
  if (length > 0.0) {
    time += length / model.drive_speed + model.arrive_time;
  }
  return time + turn_time(model, final_heading - heading);
}

double straight_drive_time(const PushTimeModel& model, double heading, const Vec2& from, const Vec2& to,
                           double final_heading) {
  const Vec2 line[2] = {from, to};
  return drive_time(model, heading, line, final_heading);
}

double push_time(const PushTimeModel& model, const Push& push, double object_radius, double nose) {
  const Vec2 u = geometry::unit_vector(push.direction);
  // The robot's centre goes from the start place to where its front face
  // leaves the object at object_final, then backs off.
  const double pushing_at = (push.object_final - push.start).dot(u) - object_radius - nose;
  double time = std::max(0.0, pushing_at) / model.push_speed + model.back_off_time;
  if (push.kind == PushKind::relocate) {
    time += model.relocate_stop;
  }
  return time;
}

}  // namespace terraclean::planning
