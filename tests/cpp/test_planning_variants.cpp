// The planner's variants for the policy comparison: the cost order,
// Algorithm 2 without its precondition, and the naive baseline's decision.
// The planner's plans go through the independent checker.

#include <gtest/gtest.h>

#include "planning_fixtures.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/naive_push.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;
using test::checked_plan;
using test::make_scenario;

// Robot below the centre; `near` is nearer but needs a 0.4 m push, `far`
// a 0.2 m push: path plus push is about 0.61 m against 0.45 m.
scenario::Scenario near_and_cheap() {
  return make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, -0.2, {{"near", -0.1, 0.0}, {"far", 0.3, 0.0}});
}

TEST(PlannerVariants, NearestOrderPushesTheNearestObjectFirst) {
  const Plan plan = checked_plan(near_and_cheap());
  ASSERT_EQ(plan.pushes.size(), 2u);
  EXPECT_EQ(plan.pushes[0].object, "near");
}

TEST(PlannerVariants, CostOrderPushesTheCheapestObjectFirst) {
  PlannerConfig config;
  config.order = ObjectOrder::cost;
  const Plan plan = checked_plan(near_and_cheap(), config);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  ASSERT_EQ(plan.pushes.size(), 2u);
  EXPECT_EQ(plan.pushes[0].object, "far");
}

TEST(PlannerVariants, CostOrderClearsWhatTheNearestOrderClears) {
  PlannerConfig config;
  config.order = ObjectOrder::cost;
  for (const char* name : {"kegelring", "fig7", "fig12"}) {
    EXPECT_EQ(checked_plan(scenario::load_scenario(name), config).outcome, Outcome::cleared) << name;
  }
}

TEST(PlannerVariants, Algorithm2WithoutItsPreconditionSearchesTMinOnly) {
  PlannerConfig config;
  config.algorithm = Algorithm::minimal;
  config.check_preconditions = false;
  // fig9's crowded cans break Algorithm 2's spacing precondition; without the
  // check the free cans are still pushed along T_min.
  const Plan plan = checked_plan(scenario::load_scenario("fig9"), config);
  EXPECT_FALSE(plan.pushes.empty());
  for (const Push& push : plan.pushes) {
    EXPECT_EQ(push.rotation, 0.0);
  }
  EXPECT_FALSE(plan.remaining.empty());
}

TEST(NaivePush, PushesTheNearestObjectAlongTMinWithAStraightPath) {
  const auto scenario = near_and_cheap();
  const Decision decision = naive_push(World{scenario.territory, scenario.objects}, scenario.robot);
  ASSERT_TRUE(decision.push);
  EXPECT_EQ(decision.push->object, "near");
  EXPECT_EQ(decision.object_index, 0u);
  EXPECT_NEAR(decision.push->direction, minimal_corridor_heading(scenario.territory, {-0.1, 0.0}), 1e-12);
  ASSERT_EQ(decision.push->path.size(), 2u);
  EXPECT_EQ(decision.push->path.front(), scenario.robot.pose.position);
  EXPECT_EQ(decision.push->path.back(), decision.push->start);
  // The object's circle ends outside.
  EXPECT_TRUE(scenario.territory.disc_outside({decision.push->object_final, 0.035}));
}

TEST(NaivePush, ChecksNothingSoTheClosedRingStillGetsAPush) {
  // Fig. 10: the planner finds no path to any start place; the naive
  // baseline drives straight at one anyway.
  const auto ring = scenario::load_scenario("fig10");
  EXPECT_FALSE(Planner().next_push(World{ring.territory, ring.objects}, ring.robot).push);
  EXPECT_TRUE(naive_push(World{ring.territory, ring.objects}, ring.robot).push);
}

TEST(NaivePush, NoObjectOnTheTerritoryGivesNoPush) {
  auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {{"out", 0.3, 0.0}});
  scenario.objects[0].position = {0.8, 0.0};
  EXPECT_FALSE(naive_push(World{scenario.territory, scenario.objects}, scenario.robot).push);
}

TEST(ContactPush, PushesAlongTheGivenHeadingFromItsStartPlace) {
  const scenario::Scenario scenario = scenario::load_scenario("kegelring");
  const World world{scenario.territory, scenario.objects};
  const scenario::Object& object = scenario.objects[2];
  const double minimal = minimal_corridor_heading(scenario.territory, object.position);
  const double turn = 0.75;
  const Push push = contact_push(world, scenario.robot, 2, minimal + turn);
  EXPECT_EQ(push.object, object.id);
  EXPECT_EQ(push.kind, PushKind::out);
  EXPECT_NEAR(std::remainder(push.direction - (minimal + turn), 2.0 * std::numbers::pi), 0.0, 1e-12);
  EXPECT_NEAR(push.rotation, turn, 1e-12);
  const Vec2 u{std::cos(push.direction), std::sin(push.direction)};
  const double back = object.radius + scenario.robot.maneuver_radius;
  EXPECT_NEAR(push.start.x(), object.position.x() - back * u.x(), 1e-12);
  EXPECT_NEAR(push.start.y(), object.position.y() - back * u.y(), 1e-12);
  ASSERT_EQ(push.path.size(), 2u) << "the straight line from the robot";
  EXPECT_EQ(push.path.front(), scenario.robot.pose.position);
  EXPECT_EQ(push.path.back(), push.start);
  EXPECT_THROW(contact_push(world, scenario.robot, scenario.objects.size(), 0.0), std::out_of_range);
}

TEST(ContactPush, IsTheNaivePushAlongTMin) {
  const scenario::Scenario scenario = scenario::load_scenario("kegelring");
  const World world{scenario.territory, scenario.objects};
  const Decision naive = naive_push(world, scenario.robot);
  ASSERT_TRUE(naive.push);
  const Vec2 c = scenario.objects[naive.object_index].position;
  const Push contact =
      contact_push(world, scenario.robot, naive.object_index, minimal_corridor_heading(scenario.territory, c));
  Plan by_contact;
  by_contact.pushes = {contact};
  Plan by_naive;
  by_naive.pushes = {*naive.push};
  EXPECT_EQ(dump_plan(by_contact), dump_plan(by_naive));
  EXPECT_NEAR(contact.rotation, 0.0, 1e-12);
}

}  // namespace
}  // namespace terraclean::planning
