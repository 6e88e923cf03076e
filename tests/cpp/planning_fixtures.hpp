#pragma once
// Planning with every plan checked by the independent checker
// (support/plan_checker.hpp).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario_fixtures.hpp"
#include "support/plan_checker.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::test {

/// The independent checker's verdict on `plan`, one message per line.
inline std::string plan_violations(const scenario::Scenario& scenario, const planning::Plan& plan) {
  std::string text;
  for (const std::string& problem : check_plan(scenario::scenario_to_json(scenario), planning::plan_to_json(plan))) {
    text += problem + "\n";
  }
  return text;
}

/// Plans `scenario` and checks the plan independently (a failed check fails
/// the calling test).
inline planning::Plan checked_plan(const scenario::Scenario& scenario, const planning::PlannerConfig& config = {}) {
  planning::Planner planner(config);
  planning::Plan plan = planner.plan_all(scenario);
  EXPECT_EQ(plan_violations(scenario, plan), "") << "scenario " << scenario.name;
  return plan;
}

inline const planning::Push* find_push(const planning::Plan& plan, const std::string& object) {
  for (const auto& push : plan.pushes) {
    if (push.object == object) {
      return &push;
    }
  }
  return nullptr;
}

}  // namespace terraclean::test
