#pragma once
// A small valid scenario as JSON, for tests to break one rule at a time, and
// scenarios built in code.

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>

#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::test {

inline nlohmann::ordered_json valid_scenario_json() {
  return nlohmann::ordered_json::parse(R"({
    "format": "terraclean-scenario", "version": 1, "name": "fixture",
    "territory": {"circle": {"center": [0, 0], "radius": 0.5}},
    "line_width": 0.05,
    "robot": {"pose": [0.0, 0.0, 0.0], "maneuver_radius": 0.11,
              "footprint": {"length": 0.15, "width": 0.13}},
    "objects": [
      {"id": "can1", "position": [0.25, 0.1], "radius": 0.035},
      {"id": "box1", "position": [-0.2, 0.2], "radius": 0.05, "shape": "box", "size": [0.07, 0.07], "angle": 0.4, "mass": 0.05}
    ],
    "physics": {"floor_friction": 0.35, "object_friction": 0.5, "time_step": 0.0166667},
    "time_limit": 120
  })");
}

struct PlacedObject {
  std::string id;
  double x;
  double y;
  double radius = 0.035;
};

/// A valid scenario: the territory, the robot at (x, y) with the default
/// Kegelring robot, and circular objects.
inline scenario::Scenario make_scenario(const geometry::ConvexRegion& territory, double robot_x, double robot_y,
                                        std::initializer_list<PlacedObject> objects) {
  scenario::Scenario built;
  built.name = "test";
  built.territory = territory;
  built.robot.pose.position = {robot_x, robot_y};
  for (const PlacedObject& placed : objects) {
    scenario::Object object;
    object.id = placed.id;
    object.position = {placed.x, placed.y};
    object.radius = placed.radius;
    built.objects.push_back(object);
  }
  scenario::require_valid(built, "test");
  return built;
}

/// Kegelring's robot inside a ring of 12 of its cans (centres 0.185 m from
/// the robot) with no room to turn behind any of them: no push and no
/// relocation meets the conditions.
inline scenario::Scenario boxed_in_ring() {
  scenario::Scenario layout = scenario::load_scenario("kegelring");
  layout.objects.clear();
  layout.robot.pose = {{0.0, 0.0}, 0.0};
  for (int k = 0; k < 12; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 12;
    scenario::Object can;
    can.id = "c" + std::to_string(k + 1);
    can.position = {0.185 * std::cos(angle), 0.185 * std::sin(angle)};
    can.radius = 0.035;
    layout.objects.push_back(can);
  }
  return layout;
}

}  // namespace terraclean::test
