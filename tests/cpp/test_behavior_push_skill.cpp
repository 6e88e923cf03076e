// The push skill alone on the simulator, and the executive ticked from
// outside its own loop.

#include <gtest/gtest.h>

#include "scenario_fixtures.hpp"
#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::behavior {
namespace {

using sim_loop::SimPerception;
using sim_loop::simulate;

using geometry::ConvexRegion;

/// Runs `skill` on `simulator` until it ends; returns the steps taken.
int run_skill(PushSkill& skill, sim::Simulator& simulator) {
  SimPerception perception(simulator);
  int steps = 0;
  while (const auto wheels = skill.update(perception.observe())) {
    simulator.step({wheels->left, wheels->right});
    ++steps;
  }
  return steps;
}

planning::Push first_push(const scenario::Scenario& scenario) {
  planning::Planner planner;
  const auto decision = planner.next_push(planning::World{scenario.territory, scenario.objects}, scenario.robot);
  EXPECT_TRUE(decision.push);
  return *decision.push;
}

TEST(PushSkill, PushesThePlannedObjectOut) {
  const auto scenario = scenario::load_scenario("kegelring");
  sim::Simulator simulator(scenario);
  PushSkill skill(scenario.robot, {});
  const planning::Push push = first_push(scenario);
  skill.start(push, SimPerception(simulator).observe());
  EXPECT_EQ(skill.status(), SkillStatus::running);
  EXPECT_GT(run_skill(skill, simulator), 0);
  EXPECT_EQ(skill.status(), SkillStatus::succeeded);
  EXPECT_TRUE(skill.pushing());
  std::size_t removed = 0;
  for (const auto& object : simulator.objects()) {
    if (object.removed) {
      ++removed;
      EXPECT_EQ(object.id, push.object);
    }
  }
  EXPECT_EQ(removed, 1u);
  // Ended: no more wheel speeds.
  EXPECT_FALSE(skill.update(SimPerception(simulator).observe()));
}

TEST(PushSkill, EndsWhenAnObjectMovedBeforeThePush) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  PushSkill skill(scenario.robot, {});
  WorldView view;
  view.robot = scenario.robot.pose;
  view.objects = scenario.objects;
  skill.start(first_push(scenario), view);
  view.time = 0.1;
  view.objects[0].position += Vec2(0.05, 0.0);
  EXPECT_FALSE(skill.update(view));
  EXPECT_EQ(skill.status(), SkillStatus::objects_moved);
  EXPECT_FALSE(skill.pushing());
}

TEST(PushSkill, ApproachThatTakesTooLongTimesOut) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  PushSkillConfig config;
  config.time_limit = 1.0;
  PushSkill skill(scenario.robot, config);
  WorldView view;
  view.robot = scenario.robot.pose;
  view.objects = scenario.objects;
  skill.start(first_push(scenario), view);
  view.time = 1.5;  // the robot never moved
  EXPECT_FALSE(skill.update(view));
  EXPECT_EQ(skill.status(), SkillStatus::approach_timeout);
  EXPECT_EQ(to_string(skill.status()), "approach_timeout");
}

TEST(ExecutiveTick, TickedFromOutsideGivesTheSameRunAsRun) {
  const auto scenario = scenario::load_scenario("kegelring");
  RunResult looped = simulate(scenario);

  sim::Simulator simulator(scenario);
  SimPerception perception(simulator);
  Executive executive(scenario);
  WorldView view = perception.observe();
  executive.begin(view);
  while (const auto wheels = executive.tick(view)) {
    simulator.step({wheels->left, wheels->right});
    view = perception.observe();
  }
  RunResult ticked = executive.result();
  ASSERT_EQ(ticked.outcome, RunOutcome::cleared) << ticked.reason;
  EXPECT_EQ(ticked.sim_time, looped.sim_time);
  EXPECT_EQ(ticked.pushes_succeeded, looped.pushes_succeeded);
  EXPECT_EQ(ticked.path_length, looped.path_length);
  EXPECT_EQ(ticked.trajectory.size(), looped.trajectory.size());
  EXPECT_FALSE(executive.tick(view));  // ended runs stay ended
}

}  // namespace
}  // namespace terraclean::behavior
