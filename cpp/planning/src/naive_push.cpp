#include "terraclean/planning/naive_push.hpp"

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"

namespace terraclean::planning {

Decision naive_push(const World& world, const scenario::Robot& robot) {
  Decision decision;
  const Vec2 at = robot.pose.position;
  double nearest = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const Disc disc = world.objects[i].disc();
    if (world.territory.disc_outside(disc)) {
      continue;
    }
    const double distance = (disc.center - at).squaredNorm();
    if (!found || distance < nearest) {
      nearest = distance;
      decision.object_index = i;
      found = true;
    }
  }
  if (!found) {
    return decision;
  }
  const scenario::Object& object = world.objects[decision.object_index];
  const Disc disc = object.disc();
  const double heading = minimal_corridor_heading(world.territory, disc.center);
  const Vec2 u = geometry::unit_vector(heading);
  Push push;
  push.object = object.id;
  push.direction = heading;
  push.start = start_place(disc, u, robot.maneuver_radius);
  push.path = {at, push.start};
  const auto corridor = corridor_along(world.territory, disc, heading, robot.maneuver_radius);
  push.corridor_width = corridor_width(disc.radius, robot.maneuver_radius);
  push.corridor_length = corridor ? corridor->length : 0.0;
  const PushingRobot pusher{robot.circumradius(), 0.5 * robot.footprint.length};
  if (const auto pushed = kinematic_push(world.territory, disc, u, push.start, pusher)) {
    push.object_final = pushed->object_final;
    push.robot_final = pushed->robot_final;
  } else {
    push.object_final = disc.center + exit_distance(world.territory, disc, u) * u;
    push.robot_final = push.start;
  }
  ++decision.candidates;
  decision.push = std::move(push);
  return decision;
}

}  // namespace terraclean::planning
