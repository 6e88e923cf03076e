// Macro mode: one planned push per step, its action mask, the primitive
// model's choice, and the image observation.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "env_fixtures.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/env/env.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::env {
namespace {

EnvConfig macro_config() {
  EnvConfig config;
  config.action_mode = ActionMode::macro;
  return config;
}

ScenarioSource kegelring() { return {{scenario::load_scenario("kegelring")}, std::nullopt}; }

TEST(EnvMacro, HasKTimesDActions) {
  Env env(kegelring(), macro_config());
  EXPECT_EQ(env.action_count(), 16u * 8u);
  env.reset(0);
  EXPECT_EQ(env.action_mask().size(), env.action_count());
  Env velocity(kegelring(), {});
  EXPECT_EQ(velocity.action_count(), 0u);
}

TEST(EnvMacro, PrimitiveActionsClearKegelringForEverySeed) {
  // The paper's model, one macro step per push: 8 cans, 8 steps.
  Env env(kegelring(), macro_config());
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed);
    StepResult result;
    int steps = 0;
    while (!result.terminated && !result.truncated && steps < 40) {
      const auto action = env.primitive_action();
      ASSERT_TRUE(action) << "seed " << seed << " step " << steps;
      ASSERT_EQ(env.action_mask()[*action], 1) << "the primitive action is masked out";
      result = env.step_macro(*action);
      EXPECT_EQ(result.macro_failure, MacroFailure::none) << "seed " << seed << " step " << steps;
      ++steps;
    }
    EXPECT_TRUE(result.terminated) << "seed " << seed << " removed " << result.removed;
    EXPECT_EQ(steps, 8) << "seed " << seed;
    EXPECT_EQ(result.pushes_attempted, 8u);
    EXPECT_EQ(result.pushes_succeeded, 8u);
    EXPECT_GT(result.path_length, 1.0) << "eight pushes on a 1.2 m ring";
    EXPECT_LT(result.sim_time, env.scenario().time_limit);
  }
}

/// Steps the model's variant `search` until the episode ends or it finds no
/// push; returns the last result.
StepResult run_variant(Env& env, const planning::PlannerConfig& search, std::vector<std::size_t>& actions) {
  StepResult result;
  while (!result.terminated && !result.truncated) {
    const auto action = env.primitive_action(search);
    if (!action) {
      break;
    }
    actions.push_back(*action);
    result = env.step_macro(*action);
    EXPECT_EQ(result.macro_failure, MacroFailure::none) << "action " << *action;
  }
  return result;
}

TEST(EnvMacro, TheCostOrderedModelClearsKegelring) {
  Env env(kegelring(), macro_config());
  planning::PlannerConfig cost;
  cost.order = planning::ObjectOrder::cost;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    env.reset(seed);
    std::vector<std::size_t> actions;
    EXPECT_TRUE(run_variant(env, cost, actions).terminated) << "seed " << seed;
  }
}

TEST(EnvMacro, Algorithm2AlonePushesAlongTMinOnly) {
  // Without the rotating search, a can that a push has nudged into its
  // neighbour's corridor may be left: Algorithm 2 alone does not always
  // clear the ring, which is what the comparison is to show.
  Env env(kegelring(), macro_config());
  planning::PlannerConfig minimal;
  minimal.algorithm = planning::Algorithm::minimal;
  minimal.check_preconditions = false;
  std::size_t removed = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    env.reset(seed);
    std::vector<std::size_t> actions;
    removed += run_variant(env, minimal, actions).removed;
    for (const std::size_t action : actions) {
      EXPECT_EQ(action % 8, 0u) << "bin 0 is T_min";
    }
  }
  RecordProperty("removed_of_80", static_cast<int>(removed));
  EXPECT_GE(removed, 50u);  // 60 measured
}

TEST(EnvMacro, EveryUnmaskedActionPushesAndEveryMaskedOneFailsItsConditions) {
  Env probe(kegelring(), macro_config());
  probe.reset(3);
  const std::vector<std::uint8_t> mask = probe.action_mask();
  std::size_t allowed = 0;
  for (std::size_t action = 0; action < mask.size(); ++action) {
    if (action / 8 >= 8) {
      EXPECT_EQ(mask[action], 0) << "empty slot " << action / 8;
      continue;
    }
    Env env(kegelring(), macro_config());
    env.reset(3);
    const StepResult result = env.step_macro(action);
    if (mask[action]) {
      ++allowed;
      EXPECT_NE(result.macro_failure, MacroFailure::no_clear_corridor) << action;
      EXPECT_NE(result.macro_failure, MacroFailure::start_outside) << action;
      EXPECT_NE(result.macro_failure, MacroFailure::start_blocked) << action;
      EXPECT_NE(result.macro_failure, MacroFailure::no_path) << action;
      EXPECT_GT(result.physics_steps, 6u) << action;
    } else {
      EXPECT_TRUE(std::set<MacroFailure>({MacroFailure::no_clear_corridor, MacroFailure::start_outside, MacroFailure::start_blocked, MacroFailure::no_path})
                      .contains(result.macro_failure))
          << action << ": " << result.macro_failure;
      EXPECT_EQ(result.physics_steps, 6u) << "a failed macro waits one control period";
    }
  }
  EXPECT_GT(allowed, 8u);
}

/// A random Kegelring layout: 6 to 9 cans in the 1 m ring.
scenario::Scenario random_kegelring(std::uint64_t seed) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.objects = 6 + static_cast<int>(seed % 4);
  options.robot_gap = 0.02;
  return scenario::generate(options);
}

TEST(EnvMacro, ThePrimitiveMacroEpisodeIsTheExecutivesRun) {
  // With the start as the scenario has it, the model's macro actions make
  // the executive's pushes: the same outcome, and where cleared, the same
  // clock to the bit.
  EnvConfig config = macro_config();
  config.start_heading_jitter = 0.0;
  config.start_position_jitter = 0.0;
  int cleared = 0;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    const scenario::Scenario layout = random_kegelring(seed);
    sim_loop::SimulateOptions options;
    options.seed = seed;
    const behavior::RunResult run = sim_loop::simulate(layout, options);
    Env env({{layout}, std::nullopt}, config);
    env.reset(seed);
    StepResult result;
    for (int step = 0; step < 200 && !result.terminated && !result.truncated; ++step) {
      const auto action = env.primitive_action();
      ASSERT_TRUE(action) << "seed " << seed << ": the model has a push until the episode ends";
      result = env.step_macro(*action);
      EXPECT_TRUE(result.macro_failure == MacroFailure::none || result.macro_failure == MacroFailure::objects_moved ||
                  result.macro_failure == MacroFailure::push_failed || result.macro_failure == MacroFailure::approach_timeout)
          << "seed " << seed << ": " << result.macro_failure;
    }
    const bool run_cleared = run.outcome == behavior::RunOutcome::cleared;
    EXPECT_EQ(result.terminated, run_cleared) << "seed " << seed << ": " << run.reason;
    if (run_cleared && result.terminated) {
      ++cleared;
      EXPECT_EQ(result.sim_time, run.sim_time) << "seed " << seed;
      EXPECT_EQ(result.pushes_succeeded, run.pushes_succeeded) << "seed " << seed;
    } else if (!result.terminated) {
      EXPECT_EQ(result.truncation, "nothing_pushable") << "seed " << seed << ": ends as soon as nothing can be pushed";
    }
  }
  EXPECT_GE(cleared, 4);
}

TEST(EnvMacro, MaskedActionsNeverFailForAPlanningReason) {
  const std::set<MacroFailure> planning_failures{MacroFailure::object_absent, MacroFailure::no_clear_corridor, MacroFailure::start_outside,
                                                MacroFailure::start_blocked, MacroFailure::no_path};
  std::size_t steps = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    Env env({{random_kegelring(seed)}, std::nullopt}, macro_config());
    steps += test::random_masked_episode(env, seed, [&](std::size_t action, const StepResult& result) {
      EXPECT_FALSE(planning_failures.contains(result.macro_failure))
          << "seed " << seed << " action " << action << ": " << result.macro_failure;
    });
  }
  EXPECT_GT(steps, 50u);
}

TEST(EnvMacro, NothingPushableEndsTheEpisodeAtOnce) {
  // The paper's Example 2: no out push has a path, so the first step ends
  // the episode instead of waiting to the time limit.
  Env env({{scenario::load_scenario("fig10")}, std::nullopt}, macro_config());
  env.reset(0);
  const StepResult result = env.step_macro(0);
  EXPECT_TRUE(result.truncated);
  EXPECT_FALSE(result.terminated);
  EXPECT_EQ(result.truncation, "nothing_pushable");
  EXPECT_LT(result.sim_time, 1.0);
  EXPECT_FALSE(env.primitive_action().has_value());
}

TEST(EnvMacro, AbsentObjectsAreMaskedAndReported) {
  Env env(kegelring(), macro_config());
  env.reset(0);
  const StepResult result = env.step_macro(15 * 8);  // slot 15: Kegelring has 8 cans
  EXPECT_EQ(result.macro_failure, MacroFailure::object_absent);
  EXPECT_NEAR(result.sim_time, 0.1, 1e-6);  // six physics steps of 1/60 s
  EXPECT_LT(result.reward, 0.0);  // the time cost
  // Once a can is out, its slot is masked.
  const std::size_t action = *env.primitive_action();
  ASSERT_EQ(env.step_macro(action).macro_failure, MacroFailure::none);
  const auto mask = env.action_mask();
  const std::size_t slot = action / 8;
  EXPECT_TRUE(std::all_of(mask.begin() + static_cast<long>(slot * 8), mask.begin() + static_cast<long>(slot * 8 + 8),
                          [](std::uint8_t flag) { return flag == 0; }));
  EXPECT_EQ(env.step_macro(action).macro_failure, MacroFailure::object_absent);
}

TEST(EnvMacro, SameSeedAndActionsGiveTheSameObservations) {
  Env first(kegelring(), macro_config());
  Env second(kegelring(), macro_config());
  EXPECT_EQ(first.reset(11), second.reset(11));
  for (std::size_t action : {0u, 9u, 17u, 26u, 35u, 44u, 53u, 62u}) {
    const StepResult a = first.step_macro(action);
    const StepResult b = second.step_macro(action);
    ASSERT_EQ(a.observation, b.observation);
    ASSERT_EQ(a.reward, b.reward);
    ASSERT_EQ(a.macro_failure, b.macro_failure);
  }
}

TEST(EnvMacro, ModesAndRangesAreChecked) {
  Env env(kegelring(), macro_config());
  EXPECT_THROW(env.step_macro(0), std::logic_error);  // before reset
  env.reset(0);
  EXPECT_THROW(env.step_macro(16 * 8), std::out_of_range);
  EXPECT_THROW(env.step(0.0, 0.0), std::logic_error);
  Env velocity(kegelring(), {});
  velocity.reset(0);
  EXPECT_THROW(velocity.step_macro(0), std::logic_error);
  EXPECT_THROW(velocity.action_mask(), std::logic_error);
}

TEST(EnvImage, IsAnRgbImageOfTheConfiguredSize) {
  EnvConfig config;
  config.image_width = 96;
  config.image_height = 64;
  Env env(kegelring(), config);
  env.reset(0);
  const std::vector<std::uint8_t> image = env.image();
  ASSERT_EQ(image.size(), 96u * 64u * 3u);
  EXPECT_EQ(image, env.image());  // the same state, the same pixels
  std::set<std::uint8_t> reds;
  for (std::size_t i = 0; i < image.size(); i += 3) {
    reds.insert(image[i]);
  }
  EXPECT_GT(reds.size(), 10u) << "the image should show the floor, the line, the cans and the robot";
  for (int k = 0; k < 10; ++k) {
    env.step(1.0, 1.0);
  }
  EXPECT_NE(image, env.image()) << "the robot moved";
}

}  // namespace
}  // namespace terraclean::env
