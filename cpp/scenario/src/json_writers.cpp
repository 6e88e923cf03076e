#include "terraclean/scenario/json_writers.hpp"

#include <cmath>
#include <stdexcept>

namespace terraclean::scenario {

double finite_number(double value, std::string_view writer, const std::string& path) {
  if (!std::isfinite(value)) {
    throw std::domain_error(std::string(writer) + ": " + path + ": must be a finite number, got " +
                            (std::isnan(value) ? std::string("NaN") : value > 0 ? "Infinity" : "-Infinity"));
  }
  return value;
}

nlohmann::ordered_json point_json(const geometry::Vec2& p, std::string_view writer, const std::string& path) {
  return nlohmann::ordered_json::array({finite_number(p.x(), writer, path + "/0"), finite_number(p.y(), writer, path + "/1")});
}

nlohmann::ordered_json territory_json(const geometry::ConvexRegion& territory, std::string_view writer,
                                      const std::string& path) {
  if (territory.is_circle()) {
    return {{"circle",
             {{"center", point_json(territory.center(), writer, path + "/circle/center")},
              {"radius", finite_number(territory.radius(), writer, path + "/circle/radius")}}}};
  }
  nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < territory.vertices().size(); ++i) {
    vertices.push_back(point_json(territory.vertices()[i], writer, path + "/polygon/" + std::to_string(i)));
  }
  return {{"polygon", std::move(vertices)}};
}

}  // namespace terraclean::scenario
