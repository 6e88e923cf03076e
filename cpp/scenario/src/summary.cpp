#include "terraclean/scenario/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

namespace terraclean::scenario {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

}  // namespace

double smallest_object_gap(const Scenario& scenario) {
  // Sweep along x: once the x distance alone exceeds the best gap found, no
  // later object can do better.
  std::vector<const Object*> objects;
  double largest_radius = 0.0;
  for (const Object& object : scenario.objects) {
    objects.push_back(&object);
    largest_radius = std::max(largest_radius, object.radius);
  }
  std::sort(objects.begin(), objects.end(),
            [](const Object* a, const Object* b) { return a->position.x() < b->position.x(); });
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = i + 1; j < objects.size(); ++j) {
      const double dx = objects[j]->position.x() - objects[i]->position.x();
      if (dx - objects[i]->radius - largest_radius >= gap) {
        break;
      }
      const double distance = (objects[i]->position - objects[j]->position).norm();
      gap = std::min(gap, distance - objects[i]->radius - objects[j]->radius);
    }
  }
  return gap;
}

std::string summarize(const Scenario& scenario) {
  const geometry::ConvexRegion& territory = scenario.territory;
  std::string text = scenario.name + "\n  territory: ";
  if (territory.is_circle()) {
    text += format("circle of radius %.3g m", territory.radius());
  } else {
    text += std::to_string(territory.vertices().size()) + "-gon";
  }
  text += format(", area %.3g m^2, boundary line %.3g m wide\n", territory.area(), scenario.line_width);

  std::size_t boxes = 0;
  for (const Object& object : scenario.objects) {
    boxes += object.shape == ObjectShape::box ? 1 : 0;
  }
  text += "  objects: " + std::to_string(scenario.objects.size()) + " (" +
          std::to_string(scenario.objects.size() - boxes) + " circles, " + std::to_string(boxes) + " boxes)\n";

  const Robot& robot = scenario.robot;
  text += format("  robot: at (%.3g, %.3g) m", robot.pose.position.x(), robot.pose.position.y());
  text += format(" heading %.1f deg, manoeuvre radius R_MR %.3g m\n", robot.pose.heading * 180.0 / std::numbers::pi,
                 robot.maneuver_radius);

  const double gap = smallest_object_gap(scenario);
  if (std::isfinite(gap)) {
    const double needed = 2.0 * robot.maneuver_radius;
    text += format("  smallest gap between objects: %.3g m (2 R_MR = %.3g m: ", gap, needed);
    text += gap >= needed ? "the paper's guarantee holds)\n" : "no guarantee)\n";
  }
  return text;
}

}  // namespace terraclean::scenario
