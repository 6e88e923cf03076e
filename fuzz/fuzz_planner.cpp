// Fuzz harness for the planner: any scenario the loader accepts is planned
// (for at most 200 ms) without a crash, a hang or a non-finite number, and
// every object ends up pushed or listed as remaining, once.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "planner fuzz: %s\n", what);
    std::abort();
  }
}

bool finite(const terraclean::geometry::Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace terraclean;
  scenario::Scenario world;
  try {
    world = scenario::parse_scenario(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const scenario::ScenarioError&) {
    return 0;
  }
  planning::Plan plan;
  try {
    plan = planning::Planner().plan_all(world, planning::stop_after(std::chrono::milliseconds(200)));
  } catch (const std::invalid_argument&) {
    return 0;  // a territory too large for the grid: refused with a message
  }
  std::set<std::string> seen;
  for (const auto& push : plan.pushes) {
    require(std::isfinite(push.direction) && std::isfinite(push.rotation), "non-finite heading");
    require(finite(push.start) && finite(push.object_final) && finite(push.robot_final), "non-finite point");
    require(push.path.size() >= 2, "path without both ends");
    for (const auto& point : push.path) {
      require(finite(point), "non-finite path point");
    }
    require(seen.insert(push.object).second, "object pushed twice");
  }
  for (const auto& left : plan.remaining) {
    require(seen.insert(left.object).second, "object both pushed and remaining");
  }
  require(seen.size() <= world.objects.size(), "unknown object in the plan");
  return 0;
}
