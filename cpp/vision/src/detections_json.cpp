// Writing the detections format `terraclean-detections` version 1
// (docs/formats.md, "Detections").

#include "terraclean/vision/detections_json.hpp"

#include <string_view>

#include "terraclean/scenario/json_writers.hpp"

namespace terraclean::vision {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kWriter = "detections_to_json";

double finite(double value, const std::string& path) { return scenario::finite_number(value, kWriter, path); }

Json point_json(const Vec2& p, const std::string& path) { return scenario::point_json(p, kWriter, path); }

}  // namespace

nlohmann::ordered_json detections_to_json(const Detections& detections) {
  Json document;
  document["format"] = kDetectionsFormat;
  document["version"] = kDetectionsVersion;
  document["territory"] = detections.territory ? scenario::territory_json(*detections.territory, kWriter, "/territory") : Json(nullptr);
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
