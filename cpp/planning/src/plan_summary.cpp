#include "terraclean/planning/plan_summary.hpp"

#include <cstdio>
#include <numbers>
#include <sstream>

namespace terraclean::planning {

namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

std::string format(const char* pattern, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

}  // namespace

double path_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    length += (path[i + 1] - path[i]).norm();
  }
  return length;
}

std::string summarize(const Plan& plan) {
  std::ostringstream text;
  text << "outcome: " << to_string(plan.outcome) << " (algorithm " << static_cast<int>(plan.algorithm) << ", "
       << to_string(plan.algorithm) << "): " << plan.pushes.size() << " pushed, " << plan.remaining.size()
       << " remaining\n";
  double travelled = 0.0;
  for (std::size_t k = 0; k < plan.pushes.size(); ++k) {
    const Push& push = plan.pushes[k];
    const double length = path_length(push.path);
    travelled += length;
    text << format("  %3zu. %-12s heading %7.1f deg, rotation %+7.1f deg, path %.3f m in %zu segment%s", k + 1,
                   push.object.c_str(), degrees(push.direction), degrees(push.rotation), length,
                   push.path.size() - 1, push.path.size() == 2 ? "" : "s");
    if (push.kind == PushKind::relocate) {
      text << format(", relocated %.3f m", push.distance);
    } else if (push.kind == PushKind::group) {
      text << ", carrying";
      for (const std::string& id : push.carried) {
        text << ' ' << id;
      }
    }
    text << '\n';
  }
  for (const Remaining& left : plan.remaining) {
    text << format("       %-12s left: %s\n", left.object.c_str(), std::string(to_string(left.reason)).c_str());
  }
  text << format("robot travel to start places %.3f m; planning %.2f ms, %zu decisions, %zu corridors tried, %zu A* expansions\n",
                 travelled, plan.stats.planning_ms, plan.stats.decisions, plan.stats.candidates,
                 plan.stats.astar_expansions);
  if (plan.algorithm == Algorithm::extended) {
    text << format("relocations %zu, relocation search %zu states", plan.stats.relocations, plan.stats.search_nodes);
    if (plan.stats.bound) {
      text << "; the search's " << *plan.stats.bound << " bound ran out";
    }
    text << '\n';
  }
  return text.str();
}

}  // namespace terraclean::planning
