// Writing the detections format `terraclean-detections` version 1
// (docs/formats.md, "Detections").

#include "terraclean/vision/detections_json.hpp"

#include <cmath>
#include <stdexcept>

namespace terraclean::vision {
namespace {

using Json = nlohmann::ordered_json;

/// JSON has no NaN or infinities (nlohmann would write null): such a value is
/// a bug upstream, reported naming the field.
double finite(double value, const std::string& path) {
  if (!std::isfinite(value)) {
    throw std::domain_error("detections_to_json: " + path + ": must be a finite number, got " +
                            (std::isnan(value) ? std::string("NaN") : value > 0 ? "Infinity" : "-Infinity"));
  }
  return value;
}

Json point_json(const Vec2& p, const std::string& path) {
  return Json::array({finite(p.x(), path + "/0"), finite(p.y(), path + "/1")});
}

Json territory_json(const geometry::ConvexRegion& territory) {
  if (territory.is_circle()) {
    return {{"circle",
             {{"center", point_json(territory.center(), "/territory/circle/center")},
              {"radius", finite(territory.radius(), "/territory/circle/radius")}}}};
  }
  Json vertices = Json::array();
  for (std::size_t i = 0; i < territory.vertices().size(); ++i) {
    vertices.push_back(point_json(territory.vertices()[i], "/territory/polygon/" + std::to_string(i)));
  }
  return {{"polygon", std::move(vertices)}};
}

}  // namespace

nlohmann::ordered_json detections_to_json(const Detections& detections) {
  Json document;
  document["format"] = kDetectionsFormat;
  document["version"] = kDetectionsVersion;
  document["territory"] = detections.territory ? territory_json(*detections.territory) : Json(nullptr);
  Json objects = Json::array();
  for (std::size_t i = 0; i < detections.objects.size(); ++i) {
    const TrackedObject& object = detections.objects[i];
    const std::string path = "/objects/" + std::to_string(i);
    objects.push_back({{"id", object.id},
                       {"position", point_json(object.position, path + "/position")},
                       {"radius", finite(object.radius, path + "/radius")},
                       {"inside", object.inside}});
  }
  document["objects"] = std::move(objects);
  if (detections.robot) {
    const TrackedRobot& robot = *detections.robot;
    document["robot"] = {{"pose", Json::array({finite(robot.pose.position.x(), "/robot/pose/0"),
                                               finite(robot.pose.position.y(), "/robot/pose/1"),
                                               finite(robot.pose.heading, "/robot/pose/2")})},
                         {"stale", robot.stale},
                         {"age", robot.age}};
  } else {
    document["robot"] = nullptr;
  }
  document["robot_lost"] = detections.robot_lost;
  return document;
}

std::string dump_detections_line(const Detections& detections) { return detections_to_json(detections).dump(); }

}  // namespace terraclean::vision
