#include "number_text.hpp"

#include <cmath>
#include <cstdio>

#include "short_text.hpp"

namespace terraclean::scenario::detail {

std::string number_text(double value) {
  if (std::isnan(value)) {
    return "NaN";
  }
  if (std::isinf(value)) {
    return value > 0 ? "Infinity" : "-Infinity";
  }
  if (value == std::trunc(value) && std::fabs(value) < 1e15) {
    return nlohmann::ordered_json(static_cast<long long>(value)).dump();  // -1, not -1.0
  }
  return nlohmann::ordered_json(value).dump();
}

std::string point_text(const geometry::Vec2& point) {
  return "[" + number_text(point.x()) + ", " + number_text(point.y()) + "]";
}

std::string metres_text(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g m", metres);
  return text;
}

std::string json_text(const nlohmann::ordered_json& value) {
  constexpr std::size_t kLimit = 60;
  return shortened(value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace), kLimit);
}

}  // namespace terraclean::scenario::detail
