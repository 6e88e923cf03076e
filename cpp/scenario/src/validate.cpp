#include "terraclean/scenario/validate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "number_text.hpp"
#include "validation_rules.hpp"

namespace terraclean::scenario {

namespace detail {
namespace {

using geometry::Vec2;

class Checker {
 public:
  explicit Checker(std::vector<Problem>& problems) : problems_(problems) {}

  void fail(std::string path, std::string rule, std::string value) {
    problems_.push_back({std::move(path), std::move(rule), std::move(value)});
  }

  /// False (and a problem) if not finite.
  bool finite(const std::string& path, double value) {
    if (std::isfinite(value)) {
      return true;
    }
    fail(path, "must be a finite number", number_text(value));
    return false;
  }
  bool finite(const std::string& path, const Vec2& value) {
    if (value.allFinite()) {
      return true;
    }
    fail(path, "must have finite coordinates", point_text(value));
    return false;
  }
  bool positive(const std::string& path, double value) {
    if (!finite(path, value)) {
      return false;
    }
    if (value > 0.0) {
      return true;
    }
    fail(path, "must be > 0", number_text(value));
    return false;
  }
  bool non_negative(const std::string& path, double value) {
    if (!finite(path, value)) {
      return false;
    }
    if (value >= 0.0) {
      return true;
    }
    fail(path, "must be >= 0", number_text(value));
    return false;
  }

 private:
  std::vector<Problem>& problems_;
};

std::string object_path(std::size_t index) { return "/objects/" + std::to_string(index); }

std::string object_name(const Scenario& scenario, std::size_t index) {
  return object_path(index) + " (" + json_text(nlohmann::ordered_json(scenario.objects[index].id)) + ")";
}

/// True if the two objects' bodies (real shapes) share interior points.
bool bodies_overlap(const Object& a, const Object& b) {
  const double centre_distance = (a.position - b.position).norm();
  if (centre_distance >= a.radius + b.radius) {
    return false;  // circumscribed circles apart: bodies apart too
  }
  const bool a_box = a.shape == ObjectShape::box;
  const bool b_box = b.shape == ObjectShape::box;
  if (a_box && b_box) {
    return a.box().intersects(b.box());
  }
  if (a_box) {
    return a.box().intersects(b.disc());
  }
  if (b_box) {
    return b.box().intersects(a.disc());
  }
  return true;
}

bool robot_overlaps(const Robot& robot, const Object& object) {
  const geometry::OrientedRect body = robot.body();
  if (object.shape == ObjectShape::box) {
    return body.intersects(object.box());
  }
  return body.intersects(object.disc());
}

/// Which bodies are well-formed enough for the relation rules.
struct Soundness {
  bool robot = true;
  std::vector<bool> objects;
};

/// Value rules: every number finite, every size positive, ids unique.
Soundness check_values(const Scenario& scenario, const ReadParts& read, Checker& check) {
  Soundness sound;
  check.positive("/line_width", scenario.line_width);
  check.positive("/time_limit", scenario.time_limit);

  const Physics& physics = scenario.physics;
  check.non_negative("/physics/floor_friction", physics.floor_friction);
  check.non_negative("/physics/object_friction", physics.object_friction);
  check.positive("/physics/time_step", physics.time_step);

  const Robot& robot = scenario.robot;
  bool robot_sound = check.finite("/robot/pose", robot.pose.position) &&
                     check.finite("/robot/pose", robot.pose.heading);
  robot_sound &= check.positive("/robot/maneuver_radius", robot.maneuver_radius);
  robot_sound &= check.positive("/robot/footprint/length", robot.footprint.length);
  robot_sound &= check.positive("/robot/footprint/width", robot.footprint.width);
  check.positive("/robot/max_speed", robot.max_speed);
  check.positive("/robot/max_angular_speed", robot.max_angular_speed);
  check.positive("/robot/max_acceleration", robot.max_acceleration);
  check.positive("/robot/wheel_base", robot.wheel_base);
  check.positive("/robot/mass", robot.mass);
  const bool marker_sound = check.positive("/robot/marker_size", robot.marker_size);
  // How far below the camera it must stay depends on the camera: the
  // synthetic camera checks that (sim_loop::simulate, CameraRenderer).
  check.non_negative("/robot/marker_height", robot.marker_height);
  if (robot_sound && read.robot) {
    const double circumradius = robot.circumradius();
    if (circumradius > robot.maneuver_radius) {
      check.fail("/robot/footprint",
                 "circumscribed radius must be <= maneuver_radius " + number_text(robot.maneuver_radius),
                 number_text(circumradius));
    }
    const double smaller_side = std::min(robot.footprint.length, robot.footprint.width);
    if (marker_sound && robot.marker_size > smaller_side) {
      check.fail("/robot/marker_size", "must fit on the footprint (<= " + number_text(smaller_side) + ")",
                 number_text(robot.marker_size));
    }
  }
  sound.robot = robot_sound && read.robot;

  std::map<std::string, std::size_t> first_with_id;
  for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
    const Object& object = scenario.objects[i];
    const std::string path = object_path(i);
    if (object.id.empty()) {
      check.fail(path + "/id", "must not be empty", "\"\"");
    } else if (auto [it, inserted] = first_with_id.emplace(object.id, i); !inserted) {
      check.fail(path + "/id", "must be unique (also at " + object_path(it->second) + "/id)",
                 json_text(nlohmann::ordered_json(object.id)));
    }
    bool object_sound = check.finite(path + "/position", object.position);
    object_sound &= check.positive(path + "/radius", object.radius);
    object_sound &= check.positive(path + "/mass", object.mass);
    if (object.shape == ObjectShape::box) {
      object_sound &= check.positive(path + "/size/0", object.size.x());
      object_sound &= check.positive(path + "/size/1", object.size.y());
      object_sound &= check.finite(path + "/angle", object.angle);
      if (object_sound) {
        const double half_diagonal = 0.5 * object.size.norm();
        // Relative slack of 1e-12 for rounding: radius * sqrt(2) squares back
        // to a hair over the radius.
        if (object.radius < half_diagonal * (1.0 - 1e-12)) {
          check.fail(path + "/radius", "must be >= half the box diagonal " + number_text(half_diagonal),
                     number_text(object.radius));
          object_sound = false;
        }
      }
    }
    sound.objects.push_back(object_sound && (read.objects.empty() || read.objects[i]));
  }
  return sound;
}

/// Relation rules: objects and robot inside the territory, no overlaps.
/// Bodies that are not sound are left out.
void check_relations(const Scenario& scenario, const Soundness& sound, Checker& check) {
  const geometry::ConvexRegion& territory = scenario.territory;
  for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
    if (!sound.objects[i]) {
      continue;
    }
    const Object& object = scenario.objects[i];
    const double outside = territory.signed_distance(object.position);
    if (outside > 0.0) {
      check.fail(object_path(i) + "/position", "centre must lie inside the territory",
                 point_text(object.position) + " (" + metres_text(outside) + " outside)");
    }
  }

  const Robot& robot = scenario.robot;
  if (sound.robot) {
    double worst_corner = 0.0;
    for (const Vec2& corner : robot.body().corners()) {
      worst_corner = std::max(worst_corner, territory.signed_distance(corner));
    }
    if (worst_corner > 0.0) {
      check.fail("/robot/pose", "the robot's body must lie inside the territory",
                 "a corner " + metres_text(worst_corner) + " outside");
    }
  }
  for (std::size_t i = 0; i < scenario.objects.size(); ++i) {
    if (sound.robot && sound.objects[i] && robot_overlaps(robot, scenario.objects[i])) {
      const double distance = (robot.pose.position - scenario.objects[i].position).norm();
      check.fail("/robot/pose", "the robot's body must not overlap " + object_name(scenario, i),
                 "centres " + metres_text(distance) + " apart");
    }
  }

  // Sweep and prune along x over the circumscribed circles, then exact shapes.
  const std::vector<Object>& objects = scenario.objects;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (sound.objects[i]) {
      order.push_back(i);
    }
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double left_a = objects[a].position.x() - objects[a].radius;
    const double left_b = objects[b].position.x() - objects[b].radius;
    return left_a < left_b || (left_a == left_b && a < b);
  });
  std::vector<std::pair<std::size_t, std::size_t>> overlapping;  // (later, earlier) in file order
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Object& a = objects[order[k]];
    const double right_a = a.position.x() + a.radius;
    for (std::size_t m = k + 1; m < order.size(); ++m) {
      const Object& b = objects[order[m]];
      if (b.position.x() - b.radius >= right_a) {
        break;
      }
      if (bodies_overlap(a, b)) {
        overlapping.emplace_back(std::max(order[k], order[m]), std::min(order[k], order[m]));
      }
    }
  }
  std::sort(overlapping.begin(), overlapping.end());
  for (const auto& [later, earlier] : overlapping) {
    const double distance = (objects[later].position - objects[earlier].position).norm();
    check.fail(object_path(later), "must not overlap " + object_name(scenario, earlier),
               "centres " + metres_text(distance) + " apart");
  }
}

}  // namespace

void check_scenario(const Scenario& scenario, const ReadParts& read, std::vector<Problem>& problems) {
  Checker check(problems);
  const Soundness sound = check_values(scenario, read, check);
  if (read.territory) {
    check_relations(scenario, sound, check);
  }
}

}  // namespace detail

std::vector<Problem> validate(const Scenario& scenario) {
  std::vector<Problem> problems;
  detail::check_scenario(scenario, {}, problems);
  return problems;
}

void require_valid(const Scenario& scenario, const std::string& source) {
  std::vector<Problem> problems = validate(scenario);
  if (!problems.empty()) {
    throw ScenarioError(source, std::move(problems));
  }
}

}  // namespace terraclean::scenario
