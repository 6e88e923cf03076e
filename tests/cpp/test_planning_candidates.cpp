// Planner::examine: single candidates of the rotating search, as the macro
// actions of the environment use them. Every push it returns is checked by
// the independent checker, as a one-push plan.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planning_fixtures.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;
using test::make_scenario;

/// The one-push plan of `push` on `scenario`: as if planning had stopped
/// after it, with the other objects not examined.
Plan one_push_plan(const scenario::Scenario& scenario, const Push& push) {
  Plan plan;
  plan.pushes.push_back(push);
  for (const auto& object : scenario.objects) {
    if (object.id != push.object) {
      plan.remaining.push_back({object.id, FailureReason::not_examined});
    }
  }
  plan.outcome = plan.remaining.empty() ? Outcome::cleared : Outcome::cancelled;
  return plan;
}

std::vector<Candidate> every_candidate(std::size_t objects, std::size_t bins) {
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < objects; ++i) {
    for (std::size_t j = 0; j < bins; ++j) {
      candidates.push_back({i, 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(bins)});
    }
  }
  return candidates;
}

TEST(PlannerExamine, EveryPushFoundMeetsConditions1To3) {
  for (const char* name : {"kegelring", "fig7", "fig9", "fig12"}) {
    const auto scenario = scenario::load_scenario(name);
    Planner planner;
    const auto candidates = every_candidate(scenario.objects.size(), 72);
    const auto results = planner.examine(World{scenario.territory, scenario.objects}, scenario.robot, candidates);
    ASSERT_EQ(results.size(), candidates.size());
    std::size_t pushes = 0;
    for (std::size_t k = 0; k < results.size(); ++k) {
      if (results[k].push) {
        ++pushes;
        EXPECT_EQ(results[k].push->object, scenario.objects[candidates[k].object_index].id);
        // The rotation is reported in [-pi, pi].
        EXPECT_NEAR(std::remainder(results[k].push->rotation - candidates[k].rotation, 2.0 * std::numbers::pi), 0.0,
                    1e-12);
        EXPECT_LE(std::abs(results[k].push->rotation), std::numbers::pi);
        EXPECT_EQ(test::plan_violations(scenario, one_push_plan(scenario, *results[k].push)), "")
            << name << " candidate " << k;
      }
    }
    EXPECT_GT(pushes, 0u) << name;
  }
}

TEST(PlannerExamine, AgreesWithTheRotatingSearch) {
  // The push next_push() chooses is the candidate examine() gives for the
  // same object and rotation; the nearer objects' rotations all fail.
  const auto scenario = scenario::load_scenario("fig7");
  Planner planner;
  const World world{scenario.territory, scenario.objects};
  const Decision decision = planner.next_push(world, scenario.robot);
  ASSERT_TRUE(decision.push);
  const auto results = planner.examine(world, scenario.robot,
                                       std::vector<Candidate>{{decision.object_index, decision.push->rotation}});
  ASSERT_TRUE(results[0].push);
  EXPECT_EQ(results[0].push->path, decision.push->path);
  EXPECT_EQ(results[0].push->start, decision.push->start);
  EXPECT_EQ(results[0].push->object_final, decision.push->object_final);
}

TEST(PlannerExamine, ReportsTheConditionThatFailed) {
  // Fig. 9's crowded cans: their start places are blocked; T_min of a can
  // behind another is not clear.
  const auto scenario = scenario::load_scenario("fig9");
  Planner planner;
  const auto candidates = every_candidate(scenario.objects.size(), 1);
  const auto results = planner.examine(World{scenario.territory, scenario.objects}, scenario.robot, candidates);
  bool blocked = false;
  for (const auto& result : results) {
    if (!result.push) {
      blocked = blocked || result.failure == FailureReason::start_blocked ||
                result.failure == FailureReason::no_clear_corridor;
    }
  }
  EXPECT_TRUE(blocked);
}

TEST(PlannerExamine, ObjectAlreadyOutsideHasNoPush) {
  const auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {{"out", 0.49, 0.0}, {"in", -0.3, 0.0}});
  // Scenario validation keeps centres inside: move the object out after.
  auto moved = scenario;
  moved.objects[0].position = {0.7, 0.0};
  Planner planner;
  const auto results = planner.examine(World{moved.territory, moved.objects}, moved.robot,
                                       std::vector<Candidate>{{0, 0.0}, {1, 0.0}});
  EXPECT_FALSE(results[0].push);
  EXPECT_EQ(results[0].failure, FailureReason::no_clear_corridor);
  EXPECT_TRUE(results[1].push);
}

TEST(PlannerExamine, ObjectIndexOutOfRangeThrows) {
  const auto scenario = scenario::load_scenario("kegelring");
  Planner planner;
  EXPECT_THROW(planner.examine(World{scenario.territory, scenario.objects}, scenario.robot,
                               std::vector<Candidate>{{scenario.objects.size(), 0.0}}),
               std::out_of_range);
}

}  // namespace
}  // namespace terraclean::planning
