#include "terraclean/planning/naive_push.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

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
  const Disc disc = world.objects[decision.object_index].disc();
  Push push = contact_push(world, robot, decision.object_index, minimal_corridor_heading(world.territory, disc.center));
  ++decision.candidates;
  decision.push = std::move(push);
  return decision;
}

Push contact_push(const World& world, const scenario::Robot& robot, std::size_t index, double heading) {
  if (index >= world.objects.size()) {
    throw std::out_of_range("contact push of object index " + std::to_string(index) + " outside the world's " +
                            std::to_string(world.objects.size()) + " objects");
  }
  const scenario::Object& object = world.objects[index];
  const Disc disc = object.disc();
  const Vec2 u = geometry::unit_vector(heading);
  Push push;
  push.object = object.id;
  push.direction = std::remainder(heading, 2.0 * std::numbers::pi);
  push.rotation = std::remainder(heading - minimal_corridor_heading(world.territory, disc.center), 2.0 * std::numbers::pi);
  push.start = start_place(disc, u, robot.maneuver_radius);
  push.path = {robot.pose.position, push.start};
  const auto corridor = corridor_along(world.territory, disc, heading, robot.maneuver_radius);
  push.corridor_width = corridor_width(disc.radius, robot.maneuver_radius);
  push.corridor_length = corridor ? corridor->length : 0.0;
  const PushingRobot pusher{robot.circumradius(), 0.5 * robot.footprint.length, 0.5 * robot.footprint.width};
  if (const auto pushed = kinematic_push(world.territory, disc, u, push.start, pusher)) {
    push.object_final = pushed->object_final;
    push.robot_final = pushed->robot_final;
  } else {
    push.object_final = disc.center + exit_distance(world.territory, disc, u) * u;
    push.robot_final = push.start;
  }
  return push;
}

}  // namespace terraclean::planning
