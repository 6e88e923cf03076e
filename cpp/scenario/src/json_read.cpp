// Reading the scenario format, with every problem reported at its JSON path.

#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "number_text.hpp"
#include "terraclean/geometry/polygon.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/json_text.hpp"
#include "validation_rules.hpp"

namespace terraclean::scenario {
namespace {

using Json = nlohmann::ordered_json;
using geometry::Vec2;
using detail::json_text;

/// Walks the document, filling a Scenario and collecting problems.
class Reader {
 public:
  std::vector<Problem> problems;
  detail::ReadParts parts{.territory = false, .robot = true, .objects = {}};

  void fail(std::string path, std::string rule, std::string value) {
    if (path.starts_with("/robot")) {
      parts.robot = false;
    } else if (path.starts_with("/objects/")) {
      const std::size_t index = std::stoul(path.substr(9));
      parts.objects.resize(std::max(parts.objects.size(), index + 1), true);
      parts.objects[index] = false;
    }
    problems.push_back({std::move(path), std::move(rule), std::move(value)});
  }

  /// Reports every key of `object` not in `known`.
  void only_keys(const Json& object, const std::string& path, std::initializer_list<std::string_view> known) {
    for (const auto& [key, value] : object.items()) {
      bool found = false;
      for (const std::string_view name : known) {
        found = found || key == name;
      }
      if (!found) {
        fail(path + "/" + pointer_key(key), "unknown key", json_text(value));
      }
    }
  }

  /// The member `key` of `object`, or nullptr; a problem if required and missing.
  const Json* member(const Json& object, const std::string& path, std::string_view key, bool required) {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) {
        fail(path + "/" + std::string(key), "is required", "nothing");
      }
      return nullptr;
    }
    return &*it;
  }

  /// Checks `value` is an object; reports otherwise.
  bool is_object(const Json& value, const std::string& path) {
    if (value.is_object()) {
      return true;
    }
    fail(path, "must be an object", json_text(value));
    return false;
  }

  void number(const Json& object, const std::string& path, std::string_view key, double& out,
              bool required = false) {
    const Json* value = member(object, path, key, required);
    if (value == nullptr) {
      return;
    }
    if (!value->is_number()) {
      fail(path + "/" + std::string(key), "must be a number", json_text(*value));
      return;
    }
    out = value->get<double>();
  }

  /// An array of exactly `count` numbers.
  std::optional<std::vector<double>> numbers(const Json& value, const std::string& path, std::size_t count,
                                             std::string_view shape) {
    bool ok = value.is_array() && value.size() == count;
    for (std::size_t i = 0; ok && i < count; ++i) {
      ok = value[i].is_number();
    }
    if (!ok) {
      fail(path, "must be " + std::string(shape), json_text(value));
      return std::nullopt;
    }
    std::vector<double> result;
    for (const Json& item : value) {
      result.push_back(item.get<double>());
    }
    return result;
  }

  void point(const Json& object, const std::string& path, std::string_view key, Vec2& out, bool required) {
    const Json* value = member(object, path, key, required);
    if (value == nullptr) {
      return;
    }
    if (auto xy = numbers(*value, path + "/" + std::string(key), 2, "[x, y] in metres")) {
      out = {(*xy)[0], (*xy)[1]};
    }
  }

  void text(const Json& object, const std::string& path, std::string_view key, std::string& out) {
    const Json* value = member(object, path, key, false);
    if (value == nullptr) {
      return;
    }
    if (!value->is_string()) {
      fail(path + "/" + std::string(key), "must be a string", json_text(*value));
      return;
    }
    out = value->get<std::string>();
  }

  void header(const Json& document) {
    if (const Json* format = member(document, "", "format", false)) {
      if (!format->is_string() || format->get<std::string>() != kScenarioFormat) {
        fail("/format", "must be \"" + std::string(kScenarioFormat) + "\"", json_text(*format));
      }
    }
    if (const Json* version = member(document, "", "version", false)) {
      if (!version->is_number() || version->get<double>() != kScenarioVersion) {
        fail("/version", "must be " + std::to_string(kScenarioVersion), json_text(*version));
      }
    }
  }

  void territory(const Json& document, Scenario& scenario) {
    const Json* value = member(document, "", "territory", true);
    if (value == nullptr || !is_object(*value, "/territory")) {
      return;
    }
    only_keys(*value, "/territory", {"circle", "polygon"});
    const bool has_circle = value->contains("circle");
    const bool has_polygon = value->contains("polygon");
    if (has_circle == has_polygon) {
      fail("/territory", "must have exactly one of \"circle\" or \"polygon\"", json_text(*value));
      return;
    }
    if (has_circle) {
      circle_territory(value->at("circle"), scenario);
    } else {
      polygon_territory(value->at("polygon"), scenario);
    }
  }

  void circle_territory(const Json& circle, Scenario& scenario) {
    const std::string path = "/territory/circle";
    if (!is_object(circle, path)) {
      return;
    }
    only_keys(circle, path, {"center", "radius"});
    Vec2 center{0.0, 0.0};
    double radius = std::nan("");
    const std::size_t before = problems.size();
    point(circle, path, "center", center, true);
    number(circle, path, "radius", radius, true);
    if (problems.size() != before) {
      return;
    }
    if (!center.allFinite()) {
      fail(path + "/center", "must have finite coordinates", detail::point_text(center));
    } else if (!std::isfinite(radius) || radius <= 0.0) {
      fail(path + "/radius", std::isfinite(radius) ? "must be > 0" : "must be a finite number",
           detail::number_text(radius));
    } else {
      scenario.territory = geometry::ConvexRegion::circle(center, radius);
      parts.territory = true;
    }
  }

  void polygon_territory(const Json& polygon, Scenario& scenario) {
    const std::string path = "/territory/polygon";
    if (!polygon.is_array()) {
      fail(path, "must be an array of [x, y] vertices", json_text(polygon));
      return;
    }
    std::vector<Vec2> vertices;
    bool ok = true;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (auto xy = numbers(polygon[i], path + "/" + std::to_string(i), 2, "[x, y] in metres")) {
        vertices.emplace_back((*xy)[0], (*xy)[1]);
      } else {
        ok = false;
      }
    }
    if (!ok) {
      return;
    }
    const geometry::PolygonDefect defect = geometry::check_convex_polygon(vertices);
    if (defect != geometry::PolygonDefect::none) {
      fail(path, std::string(geometry::describe(defect)), json_text(polygon));
      return;
    }
    scenario.territory = geometry::ConvexRegion::polygon(std::move(vertices));
    parts.territory = true;
  }

  void robot(const Json& document, Robot& robot) {
    const std::string path = "/robot";
    const Json* value = member(document, "", "robot", true);
    if (value == nullptr || !is_object(*value, path)) {
      return;
    }
    only_keys(*value, path,
              {"pose", "maneuver_radius", "footprint", "max_speed", "max_angular_speed", "max_acceleration",
               "wheel_base", "mass", "marker_size", "marker_height"});
    if (const Json* pose = member(*value, path, "pose", true)) {
      if (auto xyh = numbers(*pose, path + "/pose", 3, "[x, y, heading] in metres and radians")) {
        robot.pose = {{(*xyh)[0], (*xyh)[1]}, (*xyh)[2]};
      }
    }
    number(*value, path, "maneuver_radius", robot.maneuver_radius, true);
    if (const Json* footprint = member(*value, path, "footprint", false)) {
      if (is_object(*footprint, path + "/footprint")) {
        only_keys(*footprint, path + "/footprint", {"length", "width"});
        number(*footprint, path + "/footprint", "length", robot.footprint.length);
        number(*footprint, path + "/footprint", "width", robot.footprint.width);
      }
    }
    number(*value, path, "max_speed", robot.max_speed);
    number(*value, path, "max_angular_speed", robot.max_angular_speed);
    number(*value, path, "max_acceleration", robot.max_acceleration);
    number(*value, path, "wheel_base", robot.wheel_base);
    number(*value, path, "mass", robot.mass);
    number(*value, path, "marker_size", robot.marker_size);
    number(*value, path, "marker_height", robot.marker_height);
  }

  void objects(const Json& document, std::vector<Object>& objects) {
    const Json* value = member(document, "", "objects", true);
    if (value == nullptr) {
      return;
    }
    if (!value->is_array()) {
      fail("/objects", "must be an array of objects", json_text(*value));
      return;
    }
    for (std::size_t i = 0; i < value->size(); ++i) {
      objects.push_back(object((*value)[i], "/objects/" + std::to_string(i), i));
    }
  }

  Object object(const Json& value, const std::string& path, std::size_t index) {
    Object object;
    object.id = "o" + std::to_string(index + 1);
    if (!is_object(value, path)) {
      return object;
    }
    only_keys(value, path, {"id", "position", "radius", "shape", "size", "angle", "mass"});
    text(value, path, "id", object.id);
    point(value, path, "position", object.position, true);
    number(value, path, "radius", object.radius, true);
    number(value, path, "mass", object.mass);
    std::string shape = "circle";
    text(value, path, "shape", shape);
    if (shape == "box") {
      object.shape = ObjectShape::box;
      // Default: the largest square inside the circumscribed circle.
      const double side = object.radius * std::sqrt(2.0);
      object.size = {side, side};
      point(value, path, "size", object.size, false);
      number(value, path, "angle", object.angle);
    } else if (shape == "circle") {
      for (const std::string_view key : {"size", "angle"}) {
        if (const Json* extra = member(value, path, key, false)) {
          fail(path + "/" + std::string(key), "applies to boxes only (shape is \"circle\")", json_text(*extra));
        }
      }
    } else {
      fail(path + "/shape", "must be \"circle\" or \"box\"", json_text(value["shape"]));
    }
    return object;
  }

  void physics(const Json& document, Physics& physics) {
    const Json* value = member(document, "", "physics", false);
    if (value == nullptr || !is_object(*value, "/physics")) {
      return;
    }
    only_keys(*value, "/physics", {"floor_friction", "object_friction", "time_step"});
    number(*value, "/physics", "floor_friction", physics.floor_friction);
    number(*value, "/physics", "object_friction", physics.object_friction);
    number(*value, "/physics", "time_step", physics.time_step);
  }
};

}  // namespace

Scenario scenario_from_json(const Json& document, const std::string& source) {
  Reader reader;
  Scenario scenario;
  if (!document.is_object()) {
    throw ScenarioError(source, {{"", "a scenario must be a JSON object", json_text(document)}});
  }
  reader.only_keys(document, "",
                   {"format", "version", "name", "territory", "line_width", "robot", "objects", "physics",
                    "time_limit"});
  reader.header(document);
  reader.text(document, "", "name", scenario.name);
  reader.territory(document, scenario);
  reader.number(document, "", "line_width", scenario.line_width);
  reader.robot(document, scenario.robot);
  reader.objects(document, scenario.objects);
  reader.physics(document, scenario.physics);
  reader.number(document, "", "time_limit", scenario.time_limit);

  std::vector<Problem> problems = std::move(reader.problems);
  reader.parts.objects.resize(scenario.objects.size(), true);
  detail::check_scenario(scenario, reader.parts, problems);
  if (!problems.empty()) {
    throw ScenarioError(source, std::move(problems));
  }
  return scenario;
}

Scenario parse_scenario(std::string_view text, const std::string& source) {
  return scenario_from_json(parse_json_text(text, source), source);
}

}  // namespace terraclean::scenario
