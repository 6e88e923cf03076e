// Writing the scenario format: every field, in the documented order.

#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/scenario/json_writers.hpp"

namespace terraclean::scenario {
namespace {

using Json = nlohmann::ordered_json;

Json point(const Vec2& p) { return Json::array({p.x(), p.y()}); }

Json robot_json(const Robot& robot) {
  Json json = {{"pose", Json::array({robot.pose.position.x(), robot.pose.position.y(), robot.pose.heading})},
          {"maneuver_radius", robot.maneuver_radius},
          {"footprint", {{"length", robot.footprint.length}, {"width", robot.footprint.width}}},
          {"max_speed", robot.max_speed},
          {"max_angular_speed", robot.max_angular_speed},
          {"max_acceleration", robot.max_acceleration},
          {"wheel_base", robot.wheel_base},
          {"mass", robot.mass},
          {"marker_size", robot.marker_size}};
  // Written only when set, so that files from before it existed, and the
  // scenarios they give, keep their bytes.
  if (robot.marker_height != 0.0) {
    json["marker_height"] = robot.marker_height;
  }
  return json;
}

Json object_json(const Object& object) {
  Json json = {{"id", object.id}, {"position", point(object.position)}, {"radius", object.radius}};
  if (object.shape == ObjectShape::box) {
    json["shape"] = "box";
    json["size"] = point(object.size);
    json["angle"] = object.angle;
  } else {
    json["shape"] = "circle";
  }
  json["mass"] = object.mass;
  return json;
}

}  // namespace

Json scenario_to_json(const Scenario& scenario) {
  Json objects = Json::array();
  for (const Object& object : scenario.objects) {
    objects.push_back(object_json(object));
  }
  return {{"format", kScenarioFormat},
          {"version", kScenarioVersion},
          {"name", scenario.name},
          {"territory", territory_json(scenario.territory, "scenario_to_json", "/territory")},
          {"line_width", scenario.line_width},
          {"robot", robot_json(scenario.robot)},
          {"objects", objects},
          {"physics",
           {{"floor_friction", scenario.physics.floor_friction},
            {"object_friction", scenario.physics.object_friction},
            {"time_step", scenario.physics.time_step}}},
          {"time_limit", scenario.time_limit}};
}

std::string dump_scenario(const Scenario& scenario) { return layout_json(scenario_to_json(scenario)); }

}  // namespace terraclean::scenario
