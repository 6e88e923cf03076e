#include "terraclean/behavior/policy.hpp"

#include <stdexcept>

namespace terraclean::behavior {

namespace {

/// Contact pushes the extended policy may make in a run: enough to break up
/// a few locked clusters or rings, not enough to turn it into naive.
constexpr std::size_t kExtendedContactPushes = 12;
/// Pushes the ordered policy looks ahead on the kinematic model.
constexpr std::size_t kOrderedLookahead = 3;

}  // namespace

const std::vector<std::string>& policy_names() {
  static const std::vector<std::string> names{"primitive", "extended", "ordered", "cost", "minimal", "naive"};
  return names;
}

ExecutiveConfig policy_config(std::string_view name, ExecutiveConfig base) {
  base.strategy = Strategy::planned;
  planning::PlannerConfig& planner = base.planner;
  if (name == "primitive") {
    planner.algorithm = planning::Algorithm::primitive;
    planner.order = planning::ObjectOrder::nearest;
  } else if (name == "extended") {
    planner.algorithm = planning::Algorithm::extended;
    base.contact_pushes = kExtendedContactPushes;
  } else if (name == "ordered") {
    planner.algorithm = planning::Algorithm::extended;
    planner.extended.lookahead = kOrderedLookahead;
    base.contact_pushes = kExtendedContactPushes;
  } else if (name == "cost") {
    planner.algorithm = planning::Algorithm::primitive;
    planner.order = planning::ObjectOrder::cost;
  } else if (name == "minimal") {
    planner.algorithm = planning::Algorithm::minimal;
    planner.order = planning::ObjectOrder::nearest;
    planner.check_preconditions = false;  // a policy runs Algorithm 2's search on any layout
  } else if (name == "naive") {
    base.strategy = Strategy::naive;
  } else {
    std::string known;
    for (const std::string& policy : policy_names()) {
      known += (known.empty() ? "" : ", ") + policy;
    }
    throw std::invalid_argument("unknown policy \"" + std::string(name) + "\"; known: " + known);
  }
  return base;
}

}  // namespace terraclean::behavior
