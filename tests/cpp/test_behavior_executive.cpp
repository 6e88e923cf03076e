// The closed loop in the simulator: planner, controllers and Box2D together.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario_fixtures.hpp"
#include "terraclean/behavior/run_json.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::behavior {
namespace {

using sim_loop::SimDriver;
using sim_loop::SimPerception;
using sim_loop::SimulateOptions;
using sim_loop::simulate;

using geometry::ConvexRegion;

/// The run without its wall time, which is the only thing allowed to differ.
std::string comparable(RunResult run) {
  run.wall_time = 0.0;
  return dump_run(run);
}

/// Distance of `p` from the line through `origin` along heading `angle` [m].
double off_axis(const Vec2& p, const Vec2& origin, double angle) {
  const Vec2 u = geometry::unit_vector(angle);
  return std::abs(geometry::cross(u, p - origin));
}

TEST(Executive, OneCanIsPushedOutAlongItsCorridor) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  const RunResult run = simulate(scenario);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason;
  ASSERT_TRUE(run.objects[0].removed);
  const double heading = planning::minimal_corridor_heading(scenario.territory, {0.25, 0.1});
  const double lateral = off_axis(run.objects[0].final_position, {0.25, 0.1}, heading);
  RecordProperty("lateral_error_m", std::to_string(lateral));
  // bench/push_accuracy.py measures at most 4 mm over 40 random cans.
  EXPECT_LT(lateral, 0.01) << "the can left its corridor axis by " << lateral << " m";
  EXPECT_EQ(run.pushes_succeeded, 1u);
}

TEST(Executive, OneBoxIsPushedOut) {
  auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"box", 0.25, 0.1, 0.05}});
  scenario.objects[0].shape = scenario::ObjectShape::box;
  scenario.objects[0].size = {0.06, 0.06};
  scenario.objects[0].angle = 0.3;
  const RunResult run = simulate(scenario);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason;
  EXPECT_TRUE(run.objects[0].removed);
}

TEST(Executive, KegelringIsClearedWithinTheContestTime) {
  const auto scenario = scenario::load_scenario("kegelring");
  const RunResult run = simulate(scenario);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason << "\n" << summarize(run);
  EXPECT_LE(run.sim_time, 120.0);
  for (const auto& object : run.objects) {
    EXPECT_TRUE(object.removed) << object.id;
  }
  EXPECT_LT(run.time_outside, 5.0);
  RecordProperty("sim_time_s", std::to_string(run.sim_time));
}

TEST(Executive, ClosedRingIsReportedImpossible) {
  const RunResult run = simulate(scenario::load_scenario("fig10"));
  EXPECT_EQ(run.outcome, RunOutcome::impossible);
  EXPECT_NE(run.reason.find("no_path"), std::string::npos) << run.reason;
}

TEST(Executive, SameScenarioAndSeedGiveTheSameRun) {
  const auto scenario = scenario::load_scenario("fig7");
  SimulateOptions options;
  options.seed = 5;
  EXPECT_EQ(comparable(simulate(scenario, options)), comparable(simulate(scenario, options)));
}

TEST(Executive, SpacedGeneratedScenariosAreCleared) {
  int cleared = 0;
  constexpr int kSeeds = 6;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    scenario::GeneratorOptions options;
    options.seed = static_cast<std::uint64_t>(seed);
    options.objects = 5;
    options.territory_size = 0.8;
    options.min_gap = 2.0 * options.robot.maneuver_radius;
    options.boundary_gap = options.min_gap;
    const auto generated = scenario::generate(options);
    const RunResult run = simulate(generated);
    cleared += run.outcome == RunOutcome::cleared;
    EXPECT_EQ(run.outcome, RunOutcome::cleared) << "seed " << seed << ": " << run.reason << "\n" << summarize(run);
  }
  EXPECT_EQ(cleared, kSeeds);
}

/// Ground truth, but the pose is lost for a stretch of ticks.
class LosingPerception final : public Perception {
 public:
  LosingPerception(const sim::Simulator& simulator, int lost_from, int lost_until)
      : truth_(simulator), lost_from_(lost_from), lost_until_(lost_until) {}
  WorldView observe() override {
    WorldView view = truth_.observe();
    view.robot_lost = tick_ >= lost_from_ && tick_ < lost_until_;
    ++tick_;
    return view;
  }

 private:
  SimPerception truth_;
  int lost_from_;
  int lost_until_;
  int tick_ = 0;
};

TEST(Executive, StandsStillWhileThePoseIsLostThenCarriesOn) {
  const auto scenario = test::make_scenario(ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  sim::Simulator simulator(scenario);
  LosingPerception perception(simulator, 30, 90);
  Executive executive(scenario);
  WorldView view = perception.observe();
  executive.begin(view);
  for (int tick = 1; tick < 2000; ++tick) {
    const auto wheels = executive.tick(view);
    if (!wheels) break;
    if (view.robot_lost) {
      EXPECT_EQ(wheels->left, 0.0);
      EXPECT_EQ(wheels->right, 0.0);
    }
    simulator.step({wheels->left, wheels->right});
    view = perception.observe();
  }
  ASSERT_EQ(executive.result().outcome, RunOutcome::cleared) << executive.result().reason;
  EXPECT_GE(executive.result().replans, 1u);
}

}  // namespace
}  // namespace terraclean::behavior

namespace terraclean::behavior {
namespace {

using sim_loop::SimDriver;
using sim_loop::SimPerception;
using sim_loop::SimulateOptions;
using sim_loop::simulate;

TEST(Executive, SaysItsStateThePushUnderWayAndWhy) {
  const auto scenario =
      test::make_scenario(geometry::ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  sim::Simulator simulator(scenario);
  SimPerception perception(simulator);
  SimDriver driver(simulator);
  Executive executive(scenario);
  WorldView view = perception.observe();
  executive.begin(view);
  EXPECT_EQ(executive.state(), "plan");
  EXPECT_EQ(executive.current_push(), nullptr);
  std::vector<std::string> states;
  std::string pushed;
  for (;;) {
    const std::optional<control::WheelSpeeds> wheels = executive.tick(view);
    const std::string state(executive.state());
    if (states.empty() || states.back() != state) states.push_back(state);
    if (const planning::Push* push = executive.current_push()) {
      pushed = push->object;
      EXPECT_TRUE(state == "approach" || state == "position" || state == "push") << state;
    } else {
      EXPECT_TRUE(state != "approach" && state != "position" && state != "push") << state;
    }
    if (!wheels) break;
    driver.drive(*wheels);
    view = perception.observe();
  }
  ASSERT_EQ(executive.result().outcome, RunOutcome::cleared) << executive.result().reason;
  EXPECT_EQ(pushed, "can");
  const auto at = [&](const char* state) { return std::find(states.begin(), states.end(), state) - states.begin(); };
  EXPECT_LT(at("position"), at("push"));
  EXPECT_EQ(states.back(), "done");
  EXPECT_EQ(executive.last_reason(), "cleared");
}

TEST(Executive, SimulateShowsTheExecutiveToAnObserverAfterEveryStep) {
  const auto scenario =
      test::make_scenario(geometry::ConvexRegion::circle({0, 0}, 0.5), -0.2, -0.1, {{"can", 0.25, 0.1}});
  SimulateOptions options;
  std::size_t steps = 0;
  std::size_t with_push = 0;
  std::size_t observed = 0;
  options.observer = [&](const sim::Simulator&) { ++steps; };
  options.executive_observer = [&](const Executive& executive, const sim::Simulator& simulator) {
    ++observed;
    EXPECT_EQ(observed, steps) << "the step observer runs first";
    EXPECT_GT(simulator.time(), 0.0);
    with_push += executive.current_push() != nullptr ? 1 : 0;
  };
  const RunResult run = simulate(scenario, options);
  ASSERT_EQ(run.outcome, RunOutcome::cleared) << run.reason;
  EXPECT_EQ(observed, steps);
  EXPECT_GT(with_push, 10u);
}

}  // namespace
}  // namespace terraclean::behavior
