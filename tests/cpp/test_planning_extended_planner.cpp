// The extended planner beyond the paper (extended_planner.hpp): the paper's
// failure cases cleared, every plan replayed by the independent checker with
// its own geometry (group and relocation pushes included), on the paper's
// examples and on generated rings and clusters; no layout Algorithm 3 clears
// left uncleared; the same plan every time; honest "impossible" answers.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "planning_fixtures.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/scenario/generator.hpp"

namespace terraclean::planning {
namespace {

PlannerConfig extended(bool group_pushes = true) {
  PlannerConfig config;
  config.algorithm = Algorithm::extended;
  config.extended.group_pushes = group_pushes;
  return config;
}

std::size_t count_kind(const Plan& plan, PushKind kind) {
  std::size_t count = 0;
  for (const Push& push : plan.pushes) count += push.kind == kind ? 1 : 0;
  return count;
}

/// A plan's bytes without its wall-clock time.
std::string comparable(Plan plan) {
  plan.stats.planning_ms = 0.0;
  return dump_plan(plan);
}

scenario::GeneratorOptions ring(std::uint64_t seed, int cans, double gap_fraction, double territory, int inside = 0) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.layout = scenario::Layout::ring;
  options.objects = cans;
  options.inside = inside;
  options.ring_gap = gap_fraction * 2.0 * options.robot.maneuver_radius;
  options.territory_size = territory;
  options.robot_gap = 0.02;
  return options;
}

scenario::GeneratorOptions cluster(std::uint64_t seed, int clusters, int size, double gap_fraction, double territory,
                                   bool against_line) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.layout = scenario::Layout::cluster;
  options.clusters = clusters;
  options.cluster_size = size;
  options.gap_fraction = gap_fraction;
  options.against_line = against_line;
  options.territory_size = territory;
  options.robot_gap = 0.02;
  return options;
}

TEST(ExtendedPlanner, ClearsThePapersExampleOne) {
  const auto scenario = scenario::load_scenario("fig9");
  EXPECT_EQ(test::checked_plan(scenario).outcome, Outcome::impossible);  // Algorithm 3 stops here
  const Plan plan = test::checked_plan(scenario, extended());
  ASSERT_EQ(plan.outcome, Outcome::cleared) << dump_plan(plan);
  EXPECT_EQ(plan.algorithm, Algorithm::extended);
  // The three cans by the line go out together: one group push carries two.
  EXPECT_GE(count_kind(plan, PushKind::group), 1u);
}

TEST(ExtendedPlanner, ClearsThePapersExampleTwo) {
  const auto scenario = scenario::load_scenario("fig10");
  EXPECT_EQ(test::checked_plan(scenario).outcome, Outcome::impossible);
  const Plan plan = test::checked_plan(scenario, extended());
  ASSERT_EQ(plan.outcome, Outcome::cleared) << dump_plan(plan);
}

TEST(ExtendedPlanner, OpensARingByRelocationWithoutGroupPushes) {
  // Without group pushes the way into a closed ring is to push one can in.
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const scenario::Scenario layout = scenario::generate(ring(seed, 10, 0.5, 0.6));
    EXPECT_EQ(test::checked_plan(layout).outcome, Outcome::impossible);
    const Plan plan = test::checked_plan(layout, extended(/*group_pushes=*/false));
    ASSERT_EQ(plan.outcome, Outcome::cleared) << dump_plan(plan);
    ASSERT_GE(count_kind(plan, PushKind::relocate), 1u);
    EXPECT_EQ(plan.pushes.front().kind, PushKind::relocate) << "the robot starts outside the ring";
    EXPECT_EQ(plan.stats.relocations, count_kind(plan, PushKind::relocate));
    EXPECT_GT(plan.stats.search_nodes, 0u);
    EXPECT_EQ(count_kind(plan, PushKind::group), 0u);
    // The relocated can is pushed out later from where the relocation left it.
    const Push& relocation = plan.pushes.front();
    bool pushed_later = false;
    for (std::size_t k = 1; k < plan.pushes.size(); ++k) {
      pushed_later = pushed_later || plan.pushes[k].object == relocation.object;
    }
    EXPECT_TRUE(pushed_later);
  }
}

TEST(ExtendedPlanner, EveryPlanOnGeneratedRingsAndClustersPassesTheChecker) {
  std::set<PushKind> kinds;
  int cleared = 0;
  int plans = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    for (const scenario::GeneratorOptions& options :
         {ring(seed, 9, 0.25, 0.5), ring(seed, 10, 0.5, 0.6), ring(seed, 12, 0.75, 0.75, 2), ring(seed, 14, 0.5, 0.75),
          cluster(seed, 1, 7, 0.25, 0.5, true), cluster(seed, 1, 9, 0.35, 0.6, true),
          cluster(seed, 2, 6, 0.4, 0.75, false)}) {
      const scenario::Scenario layout = scenario::generate(options);
      for (const bool group : {true, false}) {
        const Plan plan = test::checked_plan(layout, extended(group));
        ++plans;
        cleared += plan.outcome == Outcome::cleared ? 1 : 0;
        for (const Push& push : plan.pushes) kinds.insert(push.kind);
        EXPECT_EQ(plan.pushes.size() - plan.stats.relocations + plan.remaining.size() +
                      [&] {
                        std::size_t carried = 0;
                        for (const Push& push : plan.pushes) carried += push.carried.size();
                        return carried;
                      }(),
                  layout.objects.size())
            << layout.name << ": every object is pushed out, carried out or left, once";
      }
    }
  }
  EXPECT_EQ(kinds, (std::set<PushKind>{PushKind::out, PushKind::group, PushKind::relocate}));
  EXPECT_GT(cleared, plans / 3);
}

TEST(ExtendedPlanner, ClearsWhereverAlgorithmThreeDoes) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    scenario::GeneratorOptions options;
    options.seed = seed;
    options.objects = 4 + static_cast<int>(seed % 9);
    options.territory_size = seed % 2 == 0 ? 0.5 : 0.75;
    options.robot_gap = 0.02;
    const scenario::Scenario layout = scenario::generate(options);
    const Plan paper = test::checked_plan(layout);
    const Plan beyond = test::checked_plan(layout, extended());
    if (paper.outcome == Outcome::cleared) {
      EXPECT_EQ(beyond.outcome, Outcome::cleared) << layout.name;
    }
  }
}

TEST(ExtendedPlanner, TheSamePlanEveryTime) {
  for (const auto& options : {ring(3, 10, 0.5, 0.6), cluster(4, 2, 6, 0.3, 0.75, true)}) {
    const scenario::Scenario layout = scenario::generate(options);
    for (const bool group : {true, false}) {
      Planner first(extended(group));
      Planner second(extended(group));
      const Plan a = first.plan_all(layout);
      EXPECT_EQ(comparable(a), comparable(second.plan_all(layout))) << layout.name;
      EXPECT_EQ(comparable(a), comparable(first.plan_all(layout))) << "a planner reused gives the same plan";
    }
  }
}

TEST(ExtendedPlanner, ALockedLayoutIsImpossibleWithNothingToSearch) {
  const scenario::Scenario boxed = test::boxed_in_ring();
  const Plan plan = test::checked_plan(boxed, extended());
  EXPECT_EQ(plan.outcome, Outcome::impossible);
  EXPECT_EQ(plan.pushes.size(), 0u);
  EXPECT_EQ(plan.remaining.size(), 12u);
  EXPECT_EQ(plan.stats.search_nodes, 0u);
  EXPECT_EQ(plan.stats.bound, std::nullopt) << "nothing was cut short: nothing is legal";
}

TEST(ExtendedPlanner, ACutSearchSaysWhichBoundRanOut) {
  const scenario::Scenario layout = scenario::generate(ring(0, 10, 0.5, 0.6));
  PlannerConfig config = extended(/*group_pushes=*/false);
  config.extended.tests_per_state = 1;
  config.extended.max_nodes = 1;
  const Plan plan = test::checked_plan(layout, config);
  if (plan.outcome == Outcome::impossible) {
    EXPECT_EQ(plan.stats.bound, "nodes");
  } else {
    EXPECT_EQ(plan.stats.bound, std::nullopt);
  }
  config.extended.max_nodes = 400;
  config.extended.max_relocations = 1;
  config.extended.max_depth = 1;
  const Plan capped = test::checked_plan(layout, config);
  EXPECT_LE(capped.stats.relocations, 1u);
  if (capped.outcome == Outcome::impossible) {
    EXPECT_TRUE(capped.stats.bound.has_value());
  }
}

/// The ordered policy's planner: the extended one with a look-ahead.
PlannerConfig ordered(std::size_t lookahead = 3) {
  PlannerConfig config = extended();
  config.extended.lookahead = lookahead;
  return config;
}

TEST(ExtendedPlanner, ALookAheadPlanPassesTheCheckerWhereverAlgorithmThreeClears) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    scenario::GeneratorOptions options;
    options.seed = 300 + seed;
    options.objects = 6 + static_cast<int>(seed % 4);
    options.robot_gap = 0.02;
    const scenario::Scenario layout = scenario::generate(options);
    const Plan paper = test::checked_plan(layout);
    const Plan plan = test::checked_plan(layout, ordered());
    if (paper.outcome == Outcome::cleared) {
      EXPECT_EQ(plan.outcome, Outcome::cleared) << layout.name;
    }
  }
}

TEST(ExtendedPlanner, ALookAheadCanChooseAnotherOrder) {
  // Looking three pushes ahead changes at least some first choices.
  std::size_t differing = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    scenario::GeneratorOptions options;
    options.seed = 400 + seed;
    options.objects = 8;
    options.robot_gap = 0.02;
    const scenario::Scenario layout = scenario::generate(options);
    const Plan near = test::checked_plan(layout, ordered(1));
    const Plan ahead = test::checked_plan(layout, ordered(3));
    ASSERT_FALSE(near.pushes.empty());
    ASSERT_FALSE(ahead.pushes.empty());
    differing += comparable(near) != comparable(ahead) ? 1 : 0;
  }
  EXPECT_GT(differing, 0u);
}

TEST(ExtendedPlanner, TheSameLookAheadPlanEveryTime) {
  scenario::GeneratorOptions options;
  options.seed = 77;
  options.objects = 9;
  const scenario::Scenario layout = scenario::generate(options);
  Planner first(ordered());
  Planner second(ordered());
  const Plan a = first.plan_all(layout);
  EXPECT_EQ(comparable(a), comparable(second.plan_all(layout)));
  EXPECT_EQ(comparable(a), comparable(first.plan_all(layout)));
}

TEST(ExtendedPlanner, AlgorithmThreeIsUntouched) {
  // The extension lives beside the paper's algorithm: Algorithm 3 plans out
  // pushes only, with no search statistics.
  for (const char* name : {"fig7", "fig12", "kegelring", "bench-push"}) {
    const Plan plan = test::checked_plan(scenario::load_scenario(name));
    EXPECT_EQ(count_kind(plan, PushKind::out), plan.pushes.size()) << name;
    EXPECT_EQ(plan.stats.search_nodes, 0u);
    EXPECT_EQ(plan.stats.relocations, 0u);
  }
}

}  // namespace
}  // namespace terraclean::planning
