// Algorithm 3 (and 1, 2) on the paper's figures and on degenerate input.
// Every plan is checked by the independent checker.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planning_fixtures.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/object_index.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;
using test::checked_plan;
using test::find_push;
using test::make_scenario;

constexpr double kPi = std::numbers::pi;

TEST(Planner, Fig5And6OneObjectIsPushedAlongItsMinimalCorridor) {
  const auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.3, 0.1}});
  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  ASSERT_EQ(plan.pushes.size(), 1u);
  const Push& push = plan.pushes[0];
  EXPECT_EQ(push.object, "can");
  EXPECT_DOUBLE_EQ(push.rotation, 0.0);
  EXPECT_NEAR(push.direction, std::atan2(0.1, 0.3), 1e-12);
  const Vec2 u = geometry::unit_vector(push.direction);
  EXPECT_LT((push.start - (Vec2(0.3, 0.1) - u * (0.035 + 0.11))).norm(), 1e-12);
  EXPECT_NEAR(push.corridor_length, 0.5 - std::hypot(0.3, 0.1), 1e-12);
  EXPECT_DOUBLE_EQ(push.corridor_width, 0.22);
  // Just past the boundary: the circle is outside, by no more than the margin.
  EXPECT_NEAR(push.object_final.norm(), 0.5 + 0.035, 1e-5);
  EXPECT_GE(push.object_final.norm(), 0.5 + 0.035);
  EXPECT_TRUE(plan.remaining.empty());
}

TEST(Planner, Fig7BlockedCorridorIsRotatedAndOccupiedStartPlaceIsSkipped) {
  const auto scenario = scenario::load_scenario("fig7");
  // The situation the example is built for, seen through the planner's parts.
  ObjectIndex index;
  std::vector<geometry::Disc> discs;
  for (const auto& object : scenario.objects) {
    discs.push_back(object.disc());
  }
  index.reset(discs, 0.3);
  const double r_mr = scenario.robot.maneuver_radius;
  const auto blocked = corridor_along(scenario.territory, discs[0], minimal_corridor_heading(scenario.territory, discs[0].center), r_mr);
  EXPECT_EQ(index.rectangle_meets(blocked->rectangle(), 0), std::optional<std::size_t>(1));
  const auto crowded = corridor_along(scenario.territory, discs[2], minimal_corridor_heading(scenario.territory, discs[2].center), r_mr);
  EXPECT_FALSE(index.rectangle_meets(crowded->rectangle(), 2));
  const Vec2 crowded_start = start_place(discs[2], crowded->direction, r_mr);
  EXPECT_EQ(index.disc_meets({crowded_start, r_mr}, 2), std::optional<std::size_t>(3));

  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  ASSERT_EQ(plan.pushes.size(), 4u);
  // Whichever goes first while its neighbour is still there must turn away
  // from T_min; pushed later, alone, it may use T_min.
  for (const auto& [object, neighbour] : {std::pair{"blocked", "blocker"}, std::pair{"crowded", "crowder"}}) {
    const Push* push = find_push(plan, object);
    const Push* other = find_push(plan, neighbour);
    ASSERT_NE(push, nullptr);
    ASSERT_NE(other, nullptr);
    if (push < other) {
      EXPECT_GT(std::abs(push->rotation), 1e-6) << object;
    }
  }
}

TEST(Planner, Fig7WithTheNeighboursFixedTheRotationIsNonZero) {
  // Only the blocked object can be pushed while the blocker stays put: its
  // push must turn away from T_min.
  const auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.6), -0.3, -0.25,
                                      {{"blocked", 0.35, 0.0}, {"blocker", 0.5, 0.04}});
  Planner planner;
  const World world{scenario.territory, scenario.objects};
  const Decision decision = planner.next_push(world, scenario.robot);
  ASSERT_TRUE(decision.push.has_value());
  EXPECT_EQ(decision.push->object, "blocked");
  EXPECT_GT(std::abs(decision.push->rotation), 0.0);
  EXPECT_GT(decision.candidates, 1u);
}

TEST(Planner, Fig9Example1TheOthersAreClearedAndTheOutcomeIsHonest) {
  const auto scenario = scenario::load_scenario("fig9");
  const Plan plan = checked_plan(scenario);
  // Every object either was pushed or is listed with a reason.
  // The free cans are cleared; the three cans closer than 2 R_MR by the
  // line have no start place, and say so.
  EXPECT_EQ(plan.outcome, Outcome::impossible);
  ASSERT_EQ(plan.pushes.size(), 2u);
  EXPECT_NE(find_push(plan, "free1"), nullptr);
  EXPECT_NE(find_push(plan, "free2"), nullptr);
  ASSERT_EQ(plan.remaining.size(), 3u);
  for (const auto& left : plan.remaining) {
    EXPECT_EQ(left.reason, FailureReason::start_blocked) << left.object;
  }
}

TEST(Planner, Fig10Example2ClosedRingIsImpossibleWithNoPathQuickly) {
  const auto scenario = scenario::load_scenario("fig10");
  const Plan plan = checked_plan(scenario);
  EXPECT_EQ(plan.outcome, Outcome::impossible);
  EXPECT_TRUE(plan.pushes.empty());
  ASSERT_EQ(plan.remaining.size(), scenario.objects.size());
  for (const auto& left : plan.remaining) {
    EXPECT_EQ(left.reason, FailureReason::no_path) << left.object;
  }
  // One exhaustive A* search proves the ring's inside unreachable; the rest
  // is answered from it. The grid of a 1 m ring at 5 mm has 40 000 cells.
  EXPECT_LE(plan.stats.astar_expansions, 40'000u);
  EXPECT_EQ(plan.stats.decisions, 1u);
}

TEST(Planner, Fig12DenseLayoutThatEnclosesNothingIsCleared) {
  const auto scenario = scenario::load_scenario("fig12");
  const Plan plan = checked_plan(scenario);
  EXPECT_EQ(plan.outcome, Outcome::cleared);
  EXPECT_EQ(plan.pushes.size(), scenario.objects.size());
}

TEST(Planner, BuiltInExamplesGiveCheckedPlans) {
  for (const char* name : {"kegelring", "bench-push"}) {
    const auto scenario = scenario::load_scenario(name);
    const Plan plan = checked_plan(scenario);
    EXPECT_EQ(plan.outcome, Outcome::cleared) << name;
  }
}

TEST(Planner, ObjectAtTheCentreOfACircleHasEveryDirectionMinimal) {
  const auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, -0.3, {{"centre", 0.0, 0.0}});
  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  EXPECT_TRUE(std::isfinite(plan.pushes[0].direction));
  EXPECT_NEAR(plan.pushes[0].corridor_length, 0.5, 1e-12);
}

TEST(Planner, ObjectTouchingTheBoundaryIsPushedOut) {
  const auto scenario = make_scenario(ConvexRegion::square({0, 0}, 1.0), 0.0, 0.0, {{"edge", 0.465, 0.1}});
  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  EXPECT_NEAR(plan.pushes[0].direction, 0.0, 1e-12);
  EXPECT_NEAR(plan.pushes[0].corridor_length, 0.035, 1e-12);
}

TEST(Planner, ObjectCentredOnTheBoundaryIsPushedOut) {
  const auto scenario = make_scenario(ConvexRegion::square({0, 0}, 1.0), 0.0, 0.0, {{"on_line", 0.5, 0.1}});
  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  EXPECT_NEAR(plan.pushes[0].corridor_length, 0.0, 1e-12);
}

TEST(Planner, ZeroObjectsIsClearedWithoutPushes) {
  const auto scenario = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {});
  const Plan plan = checked_plan(scenario);
  EXPECT_EQ(plan.outcome, Outcome::cleared);
  EXPECT_TRUE(plan.pushes.empty());
  EXPECT_TRUE(plan.remaining.empty());
}

TEST(Planner, RobotAlreadyAtTheStartPlaceGetsAZeroLengthPath) {
  const double r = 0.035;
  const double r_mr = 0.11;
  // The object's nearest boundary point is straight right of it; S is left.
  const auto scenario = make_scenario(ConvexRegion::square({0, 0}, 1.0), 0.3 - r - r_mr, 0.0, {{"can", 0.3, 0.0, r}});
  const Plan plan = checked_plan(scenario);
  ASSERT_EQ(plan.outcome, Outcome::cleared);
  const Push& push = plan.pushes[0];
  ASSERT_EQ(push.path.size(), 2u);
  EXPECT_EQ(push.path[0], scenario.robot.pose.position);
  EXPECT_LT((push.path[1] - push.path[0]).norm(), 1e-12);
}

TEST(Planner, PathGoesAroundAWallOfObjects) {
  // A row of cans, too close together to be pushed themselves, stands
  // between the robot and the target's start place.
  const auto scenario = make_scenario(ConvexRegion::square({0, 0}, 2.0), -0.6, 0.0,
                                      {{"w1", -0.3, -0.2}, {"w2", -0.3, -0.1}, {"w3", -0.3, 0.0}, {"w4", -0.3, 0.1},
                                       {"w5", -0.3, 0.2}, {"target", 0.6, 0.0}});
  const Plan plan = checked_plan(scenario);
  EXPECT_EQ(plan.outcome, Outcome::impossible);
  ASSERT_EQ(plan.pushes.size(), 1u);
  EXPECT_EQ(plan.pushes[0].object, "target");
  EXPECT_GT(plan.pushes[0].path.size(), 2u);
  EXPECT_EQ(plan.remaining.size(), 5u);
}

TEST(Planner, SamePlanEveryTime) {
  const auto scenario = scenario::load_scenario("kegelring");
  Planner planner;
  Plan first = planner.plan_all(scenario);
  Plan second = Planner().plan_all(scenario);
  Plan again = planner.plan_all(scenario);
  first.stats.planning_ms = second.stats.planning_ms = again.stats.planning_ms = 0.0;
  EXPECT_EQ(dump_plan(first), dump_plan(second));
  EXPECT_EQ(dump_plan(first), dump_plan(again));
}

TEST(Planner, CoarseGridsStillGiveExactPaths) {
  const auto scenario = scenario::load_scenario("fig12");
  for (const double grid : {0.002, 0.02, 0.05}) {
    PlannerConfig config;
    config.grid_resolution = grid;
    const Plan plan = checked_plan(scenario, config);
    EXPECT_NE(plan.outcome, Outcome::cancelled) << grid;
  }
}

TEST(Planner, AngleStepChangesTheSearch) {
  const auto scenario = scenario::load_scenario("fig7");
  for (const double degrees : {1.0, 5.0, 30.0, 90.0, 180.0}) {
    PlannerConfig config;
    config.angle_step = degrees * kPi / 180.0;
    const Plan plan = checked_plan(scenario, config);
    EXPECT_NE(plan.outcome, Outcome::cancelled) << degrees;
  }
}

TEST(Planner, Algorithm1NeedsExactlyOneObject) {
  PlannerConfig config;
  config.algorithm = Algorithm::single_object;
  const auto one = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {{"can", 0.25, 0.0}});
  EXPECT_EQ(checked_plan(one, config).outcome, Outcome::cleared);
  const auto two = make_scenario(ConvexRegion::circle({0, 0}, 0.5), 0.0, 0.0, {{"a", 0.25, 0.0}, {"b", -0.25, 0.0}});
  try {
    Planner(config).plan_all(two);
    FAIL() << "Algorithm 1 planned two objects";
  } catch (const PreconditionError& error) {
    EXPECT_EQ(error.precondition(), "one_object");
  }
}

TEST(Planner, Algorithm2ReportsTheFailedPrecondition) {
  PlannerConfig config;
  config.algorithm = Algorithm::minimal;
  const auto spaced = make_scenario(ConvexRegion::circle({0, 0}, 0.6), 0.0, 0.0, {{"a", 0.35, 0.0}, {"b", -0.35, 0.0}});
  const Plan plan = checked_plan(spaced, config);
  EXPECT_EQ(plan.outcome, Outcome::cleared);
  for (const Push& push : plan.pushes) {
    EXPECT_EQ(push.rotation, 0.0);
  }
  const auto crowded = make_scenario(ConvexRegion::circle({0, 0}, 0.6), 0.0, -0.3, {{"a", 0.35, 0.0}, {"b", 0.35, 0.15}});
  try {
    Planner(config).plan_all(crowded);
    FAIL() << "Algorithm 2 planned objects closer than 2 R_MR";
  } catch (const PreconditionError& error) {
    EXPECT_EQ(error.precondition(), "spacing");
    EXPECT_NE(std::string(error.what()).find("a and b"), std::string::npos) << error.what();
  }
  const auto blocked = scenario::load_scenario("fig7");
  try {
    Planner(config).plan_all(make_scenario(blocked.territory, -0.3, -0.25, {{"blocked", 0.2, 0.0}, {"blocker", 0.5, 0.04}}));
    FAIL() << "Algorithm 2 planned a blocked minimal corridor";
  } catch (const PreconditionError& error) {
    EXPECT_EQ(error.precondition(), "clear_minimal_corridors");
  }
}

TEST(Planner, CancelledPlanningListsTheObjectsNotExamined) {
  const auto scenario = scenario::load_scenario("kegelring");
  int asked = 0;
  const Plan plan = Planner().plan_all(scenario, [&] { return ++asked > 3; });
  EXPECT_EQ(plan.outcome, Outcome::cancelled);
  EXPECT_EQ(plan.pushes.size() + plan.remaining.size(), scenario.objects.size());
  for (const auto& left : plan.remaining) {
    EXPECT_EQ(left.reason, FailureReason::not_examined);
  }
  const Plan expired = Planner().plan_all(scenario, stop_after(std::chrono::seconds(0)));
  EXPECT_EQ(expired.outcome, Outcome::cancelled);
  EXPECT_TRUE(expired.pushes.empty());
}

TEST(Planner, ConfigurationOutOfRangeIsRejected) {
  PlannerConfig config;
  config.angle_step = 0.0;
  EXPECT_THROW(Planner{config}, std::invalid_argument);
  config.angle_step = 4.0;
  EXPECT_THROW(Planner{config}, std::invalid_argument);
  config = {};
  config.grid_resolution = -0.01;
  EXPECT_THROW(Planner{config}, std::invalid_argument);
  config.grid_resolution = std::nan("");
  EXPECT_THROW(Planner{config}, std::invalid_argument);
  config = {};
  config.algorithm = static_cast<Algorithm>(5);
  EXPECT_THROW(Planner{config}, std::invalid_argument);
}

TEST(Planner, ExtendedSettingsOutOfRangeAreRejectedByName) {
  const auto message = [](const auto& change) {
    PlannerConfig config;
    config.algorithm = Algorithm::extended;
    change(config.extended);
    try {
      Planner planner(config);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([](ExtendedConfig& c) { c.time.drive_speed = 0.0; }),
            "extended.time.drive_speed must be > 0, got 0");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.carried_credit = -1.0; }), "extended.carried_credit must be >= 0, got -1");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.compared_objects = 0; }), "extended.compared_objects must be > 0, got 0");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.max_nodes = 0; }), "extended.max_nodes must be > 0, got 0");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.lookahead = 0; }), "extended.lookahead must be > 0, got 0");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.lookahead_beam = 0; }), "extended.lookahead_beam must be > 0, got 0");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.relocation_distances = {2.0, 1.0}; }),
            "extended.relocation_distances must be increasing multiples of R_MR > 0, got 1 after 2");
  EXPECT_EQ(message([](ExtendedConfig& c) { c.relocation_distances.clear(); }),
            "extended.relocation_distances must not be empty");
  EXPECT_EQ(message([](ExtendedConfig&) {}), "accepted");
}

TEST(Planner, DefaultGridIsOneCentimetreOrScaleOver200WithinALimit) {
  EXPECT_DOUBLE_EQ(default_grid_resolution(ConvexRegion::circle({0, 0}, 0.5)), 0.005);
  EXPECT_DOUBLE_EQ(default_grid_resolution(ConvexRegion::square({0, 0}, 10.0)), 0.01);
  EXPECT_DOUBLE_EQ(default_grid_resolution(ConvexRegion::square({0, 0}, 100.0)), 0.025);
}

}  // namespace
}  // namespace terraclean::planning
