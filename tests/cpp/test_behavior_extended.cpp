// The extended planner in the closed loop (policy "extended"): the paper's
// failure cases cleared in Box2D, a relocation carried out to its target, the
// contact pushes of a locked layout, and the policies by name.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "terraclean/behavior/policy.hpp"
#include "terraclean/behavior/push_skill.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::behavior {
namespace {

using sim_loop::SimPerception;
using sim_loop::SimulateOptions;
using sim_loop::simulate;

SimulateOptions policy(const std::string& name) {
  SimulateOptions options;
  options.executive = policy_config(name);
  options.policy = name;
  return options;
}

scenario::Scenario closed_ring(std::uint64_t seed) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.layout = scenario::Layout::ring;
  options.objects = 10;
  options.ring_gap = 0.5 * 2.0 * options.robot.maneuver_radius;
  options.territory_size = 0.6;
  options.robot_gap = 0.02;
  options.time_limit = 300.0;
  return scenario::generate(options);
}

/// The first ring, from seed `from` on, so tight (edge gaps of 2 cm, under
/// a tenth of 2 R_MR) that no push or relocation meeting the conditions can
/// touch it from outside (the extended plan is impossible with nothing to
/// search).
scenario::Scenario locked_ring(std::uint64_t from) {
  scenario::GeneratorOptions options;
  options.layout = scenario::Layout::ring;
  options.objects = 9;
  options.ring_gap = 0.02;
  options.territory_size = 0.5;
  options.robot_gap = 0.02;
  options.time_limit = 300.0;
  planning::PlannerConfig config;
  config.algorithm = planning::Algorithm::extended;
  for (options.seed = from; options.seed < from + 50; ++options.seed) {
    const scenario::Scenario layout = scenario::generate(options);
    planning::Planner planner(config);
    const planning::Plan plan = planner.plan_all(layout);
    if (plan.outcome == planning::Outcome::impossible && plan.pushes.empty() && plan.stats.search_nodes == 0) {
      return layout;
    }
  }
  throw std::logic_error("no locked ring among 50 seeds");
}

TEST(ExtendedExecutive, ClearsThePapersExamplesInTheSimulator) {
  for (const char* name : {"fig9", "fig10"}) {
    const auto scenario = scenario::load_scenario(name);
    EXPECT_NE(simulate(scenario, policy("primitive")).outcome, RunOutcome::cleared) << name;
    const RunResult run = simulate(scenario, policy("extended"));
    ASSERT_EQ(run.outcome, RunOutcome::cleared) << name << ": " << run.reason << "\n" << summarize(run);
    EXPECT_EQ(run.policy, "extended");
    EXPECT_EQ(run.pushes_unchecked, 0u) << name << ": every push met the conditions";
    EXPECT_LE(run.sim_time, scenario.time_limit);
  }
}

TEST(ExtendedExecutive, ClearsTheKegelringFasterThanThePapersModel) {
  const auto ring = scenario::load_scenario("kegelring");
  const RunResult paper = simulate(ring, policy("primitive"));
  const RunResult beyond = simulate(ring, policy("extended"));
  ASSERT_EQ(paper.outcome, RunOutcome::cleared);
  ASSERT_EQ(beyond.outcome, RunOutcome::cleared) << beyond.reason;
  EXPECT_LT(beyond.sim_time, paper.sim_time);
}

TEST(ExtendedExecutive, ARelocationStopsItsObjectOnTheTarget) {
  // Plan the ring's opening relocation (group pushes off, so that it is one),
  // then carry it out with the push skill in Box2D.
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    const scenario::Scenario ring = closed_ring(seed);
    planning::PlannerConfig config;
    config.algorithm = planning::Algorithm::extended;
    config.extended.group_pushes = false;
    planning::Planner planner(config);
    const planning::Decision decision = planner.next_push({ring.territory, ring.objects}, ring.robot);
    ASSERT_TRUE(decision.push);
    ASSERT_EQ(decision.push->kind, planning::PushKind::relocate);

    sim::Simulator simulator(ring);
    SimPerception perception(simulator);
    const ExecutiveConfig executive;
    PushSkill skill(ring.robot, executive.skill());
    WorldView view = perception.observe();
    skill.start(*decision.push, view);
    for (int step = 0; step < 60 * 60; ++step) {
      const auto wheels = skill.update(view);
      if (!wheels) break;
      simulator.step({wheels->left, wheels->right});
      view = perception.observe();
    }
    ASSERT_EQ(skill.status(), SkillStatus::succeeded) << "seed " << seed;
    const auto& objects = simulator.scenario().objects;
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const auto& object) { return object.id == decision.push->object; });
    const auto& state = simulator.objects()[static_cast<std::size_t>(it - objects.begin())];
    const double error = (state.position - decision.push->object_final).norm();
    RecordProperty("relocation_error_m", std::to_string(error));
    EXPECT_LT(error, 0.01) << "seed " << seed << ": the can stopped " << error << " m from its target";
    EXPECT_FALSE(state.removed);
  }
}

TEST(ExtendedExecutive, RelocationsClearARingInTheClosedLoop) {
  SimulateOptions options = policy("extended");
  options.executive.planner.extended.group_pushes = false;
  options.executive.contact_pushes = 0;
  const RunResult run = simulate(closed_ring(1), options);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason << "\n" << summarize(run);
  EXPECT_EQ(run.pushes_unchecked, 0u);
}

TEST(ExtendedExecutive, ALockedRingNeedsContactPushes) {
  const scenario::Scenario ring = locked_ring(0);
  SimulateOptions strict = policy("extended");
  strict.executive.contact_pushes = 0;
  const RunResult stopped = simulate(ring, strict);
  EXPECT_EQ(stopped.outcome, RunOutcome::impossible) << "no push meets the conditions: the paper's answer";
  EXPECT_EQ(stopped.pushes_unchecked, 0u);

  const RunResult run = simulate(ring, policy("extended"));
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason << "\n" << summarize(run);
  EXPECT_GE(run.pushes_unchecked, 1u);
  EXPECT_LE(run.pushes_unchecked, policy_config("extended").contact_pushes);
  const auto document = run_to_json(run);
  EXPECT_EQ(document["pushes"]["unchecked"], run.pushes_unchecked);
}

TEST(ExtendedExecutive, TheSameRunEveryTime) {
  const scenario::Scenario ring = locked_ring(10);
  RunResult first = simulate(ring, policy("extended"));
  RunResult second = simulate(ring, policy("extended"));
  first.wall_time = second.wall_time = 0.0;
  EXPECT_EQ(dump_run(first), dump_run(second));
}

TEST(Policies, EveryNameGivesItsBehaviour) {
  EXPECT_EQ(policy_names(), (std::vector<std::string>{"primitive", "extended", "ordered", "cost", "minimal", "naive"}));
  EXPECT_EQ(policy_config("primitive").planner.algorithm, planning::Algorithm::primitive);
  EXPECT_EQ(policy_config("primitive").contact_pushes, 0u);
  EXPECT_EQ(policy_config("extended").planner.algorithm, planning::Algorithm::extended);
  EXPECT_GT(policy_config("extended").contact_pushes, 0u);
  EXPECT_EQ(policy_config("extended").planner.extended.lookahead, 1u);
  EXPECT_EQ(policy_config("ordered").planner.algorithm, planning::Algorithm::extended);
  EXPECT_GT(policy_config("ordered").planner.extended.lookahead, 1u);
  EXPECT_EQ(policy_config("cost").planner.order, planning::ObjectOrder::cost);
  EXPECT_EQ(policy_config("minimal").planner.algorithm, planning::Algorithm::minimal);
  EXPECT_FALSE(policy_config("minimal").planner.check_preconditions);
  EXPECT_EQ(policy_config("naive").strategy, Strategy::naive);
  try {
    policy_config("greedy");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "unknown policy \"greedy\"; known: primitive, extended, ordered, cost, minimal, naive");
  }
}

}  // namespace
}  // namespace terraclean::behavior
