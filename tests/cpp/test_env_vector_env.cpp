// The vector environment: N envs in threads give what N single envs give
// with the same seeds and actions, whatever the thread count, with NEXT_STEP
// autoreset; bad arguments are named.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "terraclean/env/env.hpp"
#include "terraclean/env/vector_env.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::env {
namespace {

/// Kegelring with short time limits, so that episodes end every 20 to 30
/// steps and at different steps in different envs (the scenario is picked
/// by the reset seed).
ScenarioSource short_rings() {
  scenario::Scenario three = scenario::load_scenario("kegelring");
  three.time_limit = 3.0;
  scenario::Scenario two = three;
  two.time_limit = 2.0;
  return {{three, two}, std::nullopt};
}

/// Every output of one batch, in buffers sized for `v`.
struct Batch {
  std::vector<float> observations;
  std::vector<double> rewards;
  std::vector<std::uint8_t> terminated;
  std::vector<std::uint8_t> truncated;
  std::vector<std::uint64_t> removed;
  std::vector<double> sim_time;
  std::vector<std::uint64_t> physics_steps;
  std::vector<MacroFailure> failures;

  explicit Batch(const VectorEnv& v)
      : observations(v.size() * v.observation_size(), -99.0F),
        rewards(v.size(), -99.0),
        terminated(v.size(), 9),
        truncated(v.size(), 9),
        removed(v.size(), 99),
        sim_time(v.size(), -99.0),
        physics_steps(v.size(), 99),
        failures(v.size(), MacroFailure::not_examined) {}  // what no row holds: "unwritten"

  VectorOutputs outputs() {
    return {.observations = observations,
            .rewards = rewards,
            .terminated = terminated,
            .truncated = truncated,
            .removed = removed,
            .sim_time = sim_time,
            .physics_steps = physics_steps,
            .macro_failures = failures};
  }

  std::vector<float> observation(std::size_t i) const {
    const std::size_t size = observations.size() / rewards.size();
    return {observations.begin() + static_cast<std::ptrdiff_t>(i * size),
            observations.begin() + static_cast<std::ptrdiff_t>((i + 1) * size)};
  }

  bool operator==(const Batch&) const = default;
};

/// N single Envs stepped by hand as VectorEnv steps its own: an env whose
/// last step ended the episode is reset with its autoreset seed.
class Reference {
 public:
  Reference(const ScenarioSource& source, const EnvConfig& config, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      envs_.emplace_back(source, config);
    }
    ended_.assign(n, false);
  }

  Env& env(std::size_t i) { return envs_[i]; }

  /// Checks row i of `batch` against the reset observation of env i.
  void expect_reset_row(std::size_t i, std::uint64_t seed, const Batch& batch, const std::string& where) {
    EXPECT_EQ(batch.observation(i), envs_[i].reset(seed)) << where;
    EXPECT_EQ(batch.rewards[i], 0.0) << where;
    EXPECT_EQ(batch.terminated[i], 0) << where;
    EXPECT_EQ(batch.truncated[i], 0) << where;
    EXPECT_EQ(batch.removed[i], 0U) << where;
    EXPECT_EQ(batch.sim_time[i], 0.0) << where;
    EXPECT_EQ(batch.physics_steps[i], 0U) << where;
    EXPECT_EQ(batch.failures[i], MacroFailure::none) << where;
    ended_[i] = false;
  }

  /// Checks row i of `batch` against env i's step (or autoreset); returns
  /// whether it was an autoreset.
  template <class StepFn>
  bool expect_row(std::size_t i, std::uint64_t autoreset_seed, const Batch& batch, const std::string& where,
                  StepFn step) {
    if (ended_[i]) {
      expect_reset_row(i, autoreset_seed, batch, where);
      return true;
    }
    const StepResult result = step(envs_[i]);
    EXPECT_EQ(batch.observation(i), result.observation) << where;
    EXPECT_EQ(batch.rewards[i], result.reward) << where;
    EXPECT_EQ(batch.terminated[i], result.terminated ? 1 : 0) << where;
    EXPECT_EQ(batch.truncated[i], result.truncated ? 1 : 0) << where;
    EXPECT_EQ(batch.removed[i], result.removed) << where;
    EXPECT_EQ(batch.sim_time[i], result.sim_time) << where;
    EXPECT_EQ(batch.physics_steps[i], result.physics_steps) << where;
    EXPECT_EQ(batch.failures[i], result.macro_failure) << where;
    ended_[i] = result.terminated || result.truncated;
    return false;
  }

 private:
  std::vector<Env> envs_;
  std::vector<bool> ended_;
};

double left_speed(std::size_t i, int k) { return std::sin(0.1 * k + static_cast<double>(i)); }
double right_speed(std::size_t i, int k) { return std::cos(0.07 * k + 2.0 * static_cast<double>(i)); }

/// How run_velocity steps: step(), or start_step() and finish_step().
enum class Stepping { whole, in_halves };

/// Steps a velocity-mode VectorEnv of n envs and `threads` threads for
/// `steps` steps against n single envs; returns every batch and counts the
/// autoresets.
std::vector<Batch> run_velocity(std::size_t n, std::size_t threads, int steps, int* autoresets = nullptr,
                                Stepping stepping = Stepping::whole) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, n, threads);
  Reference reference(source, {}, n);
  scenario::Rng seeds(42);
  std::vector<Batch> batches;

  std::vector<std::uint64_t> reset_seeds(n);
  for (auto& seed : reset_seeds) {
    seed = seeds.next_u64();
  }
  Batch batch(vector);
  vector.reset(reset_seeds, batch.outputs());
  for (std::size_t i = 0; i < n; ++i) {
    reference.expect_reset_row(i, reset_seeds[i], batch, "reset, env " + std::to_string(i));
  }
  batches.push_back(batch);

  int resets = 0;
  std::vector<double> speeds(2 * n);
  std::vector<std::uint64_t> autoreset_seeds(n);
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      speeds[2 * i] = left_speed(i, k);
      speeds[2 * i + 1] = right_speed(i, k);
      autoreset_seeds[i] = seeds.next_u64();
    }
    Batch stepped(vector);
    if (stepping == Stepping::whole) {
      vector.step(speeds, autoreset_seeds, stepped.outputs());
    } else {
      vector.start_step(speeds, autoreset_seeds, stepped.outputs());
      EXPECT_TRUE(vector.step_started());
      // The inputs were copied: the caller may reuse its buffers at once.
      std::fill(speeds.begin(), speeds.end(), 0.0);
      vector.finish_step();
      EXPECT_FALSE(vector.step_started());
      for (std::size_t i = 0; i < n; ++i) {
        speeds[2 * i] = left_speed(i, k);
        speeds[2 * i + 1] = right_speed(i, k);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::string where = "step " + std::to_string(k) + ", env " + std::to_string(i);
      resets += reference.expect_row(i, autoreset_seeds[i], stepped, where,
                                     [&](Env& e) { return e.step(speeds[2 * i], speeds[2 * i + 1]); });
      EXPECT_EQ(vector.autoreset_pending()[i], stepped.terminated[i] | stepped.truncated[i]) << where;
    }
    batches.push_back(std::move(stepped));
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  if (autoresets != nullptr) {
    *autoresets = resets;
  }
  return batches;
}

TEST(VectorEnv, MatchesSingleEnvsAcrossAutoresets) {
  int autoresets = 0;
  run_velocity(3, 1, 300, &autoresets);
  EXPECT_GE(autoresets, 3 * 9);  // episodes of 20 or 30 steps
}

TEST(VectorEnv, MatchesSingleEnvsWithTwoThreads) {
  int autoresets = 0;
  run_velocity(5, 2, 300, &autoresets);
  EXPECT_GE(autoresets, 5 * 9);
}

TEST(VectorEnv, ResultsDoNotDependOnTheThreadCount) {
  const std::vector<Batch> one = run_velocity(4, 1, 200);
  EXPECT_TRUE(one == run_velocity(4, 2, 200));
  EXPECT_TRUE(one == run_velocity(4, 4, 200));
}

TEST(VectorEnv, StepsStartedAndFinishedMatchSingleEnvsWhateverTheThreadCount) {
  int autoresets = 0;
  const std::vector<Batch> halves = run_velocity(4, 2, 200, &autoresets, Stepping::in_halves);
  EXPECT_GE(autoresets, 4 * 6);
  EXPECT_TRUE(halves == run_velocity(4, 1, 200));
  EXPECT_TRUE(halves == run_velocity(4, 1, 200, nullptr, Stepping::in_halves));
  EXPECT_TRUE(halves == run_velocity(4, 3, 200, nullptr, Stepping::in_halves));
}

TEST(VectorEnv, OtherCallsWhileAStepRunsAreRefused) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, 3, 2);
  Batch batch(vector);
  const std::vector<std::uint64_t> seeds{1, 2, 3};
  EXPECT_THROW(vector.finish_step(), std::logic_error);  // nothing started
  vector.reset(seeds, batch.outputs());
  const std::vector<double> speeds(6, 0.5);
  vector.start_step(speeds, seeds, batch.outputs());
  EXPECT_THROW(vector.start_step(speeds, seeds, batch.outputs()), std::logic_error);
  EXPECT_THROW(vector.step(speeds, seeds, batch.outputs()), std::logic_error);
  EXPECT_THROW(vector.reset(seeds, batch.outputs()), std::logic_error);
  vector.finish_step();
  EXPECT_THROW(vector.finish_step(), std::logic_error);
  EXPECT_GT(batch.sim_time[0], 0.0);
}

TEST(VectorEnv, AStepLeftStartedIsFinishedBeforeTheEnvGoes) {
  std::vector<double> sim_time(2, -1.0);  // outlives the env, as start_step() asks
  {
    VectorEnv vector(short_rings(), {}, 2, 2);
    const std::vector<std::uint64_t> seeds{1, 2};
    vector.reset(seeds, {});
    vector.start_step(std::vector<double>(4, 0.5), seeds, {.sim_time = sim_time});
  }
  EXPECT_GT(sim_time[0], 0.0);
  EXPECT_GT(sim_time[1], 0.0);
}

TEST(VectorEnv, BadArgumentsOfAStartedStepThrowBeforeAnyEnvRuns) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, 2, 2);
  Batch batch(vector);
  const std::vector<std::uint64_t> seeds{1, 2};
  EXPECT_THROW(vector.start_step(std::vector<double>(4, 0.1), seeds, batch.outputs()), std::logic_error);  // no reset
  vector.reset(seeds, batch.outputs());
  EXPECT_THROW(vector.start_step(std::vector<double>(3, 0.1), seeds, batch.outputs()), std::invalid_argument);
  EXPECT_FALSE(vector.step_started());
  EXPECT_THROW(vector.start_step_macro(std::vector<std::int64_t>{0, 0}, seeds, batch.outputs()), std::logic_error);
  EXPECT_FALSE(vector.step_started());
}

TEST(VectorEnv, WorkersThatFellAsleepBetweenBatchesWakeUp) {
  // Pauses longer than the workers spin, so that every batch wakes them.
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, 4, 3);
  Reference reference(source, {}, 4);
  const std::vector<std::uint64_t> seeds{5, 6, 7, 8};
  Batch batch(vector);
  vector.reset(seeds, batch.outputs());
  for (std::size_t i = 0; i < 4; ++i) {
    reference.expect_reset_row(i, seeds[i], batch, "reset, env " + std::to_string(i));
  }
  for (int k = 0; k < 40; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::vector<double> speeds;
    for (std::size_t i = 0; i < 4; ++i) {
      speeds.push_back(left_speed(i, k));
      speeds.push_back(right_speed(i, k));
    }
    vector.step(speeds, seeds, batch.outputs());
    for (std::size_t i = 0; i < 4; ++i) {
      reference.expect_row(i, seeds[i], batch, "step " + std::to_string(k) + ", env " + std::to_string(i),
                           [&](Env& e) { return e.step(speeds[2 * i], speeds[2 * i + 1]); });
    }
  }
}

TEST(VectorEnv, ThreadsAreCappedAtTheNumberOfEnvs) {
  VectorEnv vector(short_rings(), {}, 2, 8);
  EXPECT_EQ(vector.size(), 2U);
  EXPECT_EQ(vector.threads(), 2U);
  EXPECT_EQ(VectorEnv(short_rings(), {}, 3, 1).threads(), 1U);
}

TEST(VectorEnv, NextStepAutoresetReturnsTheResetObservation) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, 2, 2);
  const std::vector<std::uint64_t> seeds{7, 8};
  Batch batch(vector);
  vector.reset(seeds, batch.outputs());
  // Drive until env 0's episode ends, then step once more.
  const std::vector<double> speeds{0.5, 0.5, -0.5, 0.5};
  const std::vector<std::uint64_t> autoreset_seeds{1234, 5678};
  int steps = 0;
  do {
    vector.step(speeds, autoreset_seeds, batch.outputs());
    ++steps;
  } while (batch.truncated[0] == 0 && batch.terminated[0] == 0 && steps < 1000);
  ASSERT_EQ(batch.truncated[0], 1);
  EXPECT_EQ(vector.autoreset_pending()[0], 1);
  EXPECT_NE(batch.sim_time[0], 0.0);

  Batch next(vector);
  vector.step(speeds, autoreset_seeds, next.outputs());
  Env fresh(source, {});
  EXPECT_EQ(next.observation(0), fresh.reset(1234));
  EXPECT_EQ(next.rewards[0], 0.0);
  EXPECT_EQ(next.terminated[0], 0);
  EXPECT_EQ(next.truncated[0], 0);
  EXPECT_EQ(next.sim_time[0], 0.0);
  EXPECT_EQ(vector.autoreset_pending()[0], 0);
  // The step after the reset is a step of the new episode.
  vector.step(speeds, autoreset_seeds, next.outputs());
  EXPECT_EQ(next.observation(0), fresh.step(0.5, 0.5).observation);
  EXPECT_GT(next.sim_time[0], 0.0);
}

TEST(VectorEnv, ResetWithAMaskResetsOnlyThoseEnvs) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, {}, 3, 2);
  Batch batch(vector);
  vector.reset(std::vector<std::uint64_t>{1, 2, 3}, batch.outputs());
  const std::vector<double> speeds{0.5, 0.4, 0.3, 0.2, 0.1, 0.0};
  const std::vector<std::uint64_t> unused{0, 0, 0};
  for (int k = 0; k < 5; ++k) {
    vector.step(speeds, unused, batch.outputs());
  }
  Batch partial(vector);
  vector.reset(std::vector<std::uint64_t>{0, 9, 0}, std::vector<std::uint8_t>{0, 1, 0}, partial.outputs());
  Env fresh(source, {});
  EXPECT_EQ(partial.observation(1), fresh.reset(9));
  EXPECT_EQ(partial.rewards[0], -99.0);  // rows of envs not reset are not written
  EXPECT_EQ(partial.rewards[2], -99.0);
  // Env 0 goes on with its episode.
  Env single(source, {});
  single.reset(1);
  for (int k = 0; k < 5; ++k) {
    single.step(0.5, 0.4);
  }
  vector.step(speeds, unused, batch.outputs());
  EXPECT_EQ(batch.observation(0), single.step(0.5, 0.4).observation);
  EXPECT_EQ(batch.observation(1), fresh.step(0.3, 0.2).observation);
}

TEST(VectorEnv, BadArgumentsAreNamed) {
  const auto message = [](auto&& make) {
    try {
      make();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no std::invalid_argument");
  };
  EXPECT_NE(message([] { VectorEnv(short_rings(), {}, 0, 1); }).find("num_envs"), std::string::npos);
  EXPECT_NE(message([] { VectorEnv(short_rings(), {}, 2, 0); }).find("num_threads"), std::string::npos);
  EXPECT_THROW(VectorEnv({}, {}, 2, 1), std::invalid_argument);  // Env's own check

  VectorEnv vector(short_rings(), {}, 2, 2);
  Batch batch(vector);
  const std::vector<double> speeds(4, 0.0);
  const std::vector<std::uint64_t> seeds{1, 2};
  EXPECT_THROW(vector.step(speeds, seeds, batch.outputs()), std::logic_error);  // before reset()
  EXPECT_THROW(vector.reset(std::vector<std::uint64_t>{1}, batch.outputs()), std::invalid_argument);
  EXPECT_THROW(vector.reset(seeds, std::vector<std::uint8_t>{1, 0}, batch.outputs()), std::logic_error);
  vector.reset(seeds, batch.outputs());
  EXPECT_NE(message([&] { vector.step(std::vector<double>(3, 0.0), seeds, batch.outputs()); }).find("wheel_speeds"),
            std::string::npos);
  EXPECT_THROW(vector.step(speeds, std::vector<std::uint64_t>{1}, batch.outputs()), std::invalid_argument);
  std::vector<double> short_rewards(1);
  VectorOutputs wrong = batch.outputs();
  wrong.rewards = short_rewards;
  EXPECT_NE(message([&] { vector.step(speeds, seeds, wrong); }).find("rewards"), std::string::npos);
  EXPECT_THROW(vector.step_macro(std::vector<std::int64_t>{0, 0}, seeds, batch.outputs()), std::logic_error);
  std::vector<std::uint8_t> masks;
  EXPECT_THROW(vector.action_masks(masks), std::logic_error);
  EXPECT_THROW(vector.env(2), std::out_of_range);
  // The failed calls changed nothing: the envs still match single envs.
  vector.step(speeds, seeds, batch.outputs());
  Env single(short_rings(), {});
  single.reset(1);
  EXPECT_EQ(batch.observation(0), single.step(0.0, 0.0).observation);
}

TEST(VectorEnv, OnlyTheBuffersGivenAreWritten) {
  VectorEnv vector(short_rings(), {}, 2, 2);
  std::vector<double> rewards(2, -1.0);
  const std::vector<std::uint64_t> seeds{1, 2};
  vector.reset(seeds, {});
  vector.step(std::vector<double>{1.0, 1.0, 0.5, 1.0}, seeds, {.rewards = rewards});
  Env single(short_rings(), {});
  single.reset(2);
  EXPECT_EQ(rewards[1], single.step(0.5, 1.0).reward);
}

TEST(VectorEnv, ImagesAreEachEnvsImage) {
  EnvConfig config;
  config.image_width = 40;
  config.image_height = 32;
  VectorEnv vector(short_rings(), config, 3, 2);
  ASSERT_EQ(vector.image_size(), 40U * 32U * 3U);
  std::vector<std::uint8_t> images(3 * vector.image_size());
  const std::vector<std::uint64_t> seeds{1, 2, 3};
  vector.reset(seeds, {.images = images});
  Env single(short_rings(), config);
  single.reset(3);
  const auto row = [&](std::size_t i) {
    return std::vector<std::uint8_t>(images.begin() + static_cast<std::ptrdiff_t>(i * vector.image_size()),
                                     images.begin() + static_cast<std::ptrdiff_t>((i + 1) * vector.image_size()));
  };
  EXPECT_EQ(row(2), single.image());
  vector.step(std::vector<double>(6, 0.8), seeds, {.images = images});
  single.step(0.8, 0.8);
  EXPECT_EQ(row(2), single.image());
  EXPECT_EQ(row(1), vector.env(1).image());
}

/// Generator options under which some seeds pack and some do not.
scenario::GeneratorOptions hard_packing() {
  scenario::GeneratorOptions options;
  options.objects = 16;
  options.min_gap = 0.07;
  options.max_attempts = 20;
  return options;
}

TEST(VectorEnv, AnEnvsExceptionIsRethrownInTheCallingThread) {
  // Seeds that pack and seeds that fail alternately, the failures with
  // different messages, as single envs say.
  const ScenarioSource source{{}, hard_packing()};
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> messages;
  for (std::uint64_t seed = 0; seeds.size() < 6 && seed < 1000; ++seed) {
    try {
      Env(source, {}).reset(seed);
      if (seeds.size() % 2 == 0) {
        seeds.push_back(seed);
        messages.emplace_back();
      }
    } catch (const scenario::GeneratorError& error) {
      if (seeds.size() % 2 == 1 && std::find(messages.begin(), messages.end(), error.what()) == messages.end()) {
        seeds.push_back(seed);
        messages.emplace_back(error.what());
      }
    }
  }
  ASSERT_EQ(seeds.size(), 6U) << "the packing options no longer give both outcomes";
  for (std::size_t threads : {1, 2, 3}) {
    VectorEnv vector(source, {}, seeds.size(), threads);
    try {
      vector.reset(seeds, {});
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const scenario::GeneratorError& error) {
      EXPECT_EQ(std::string(error.what()), messages[1]) << threads << " threads: env 1's, the first to fail";
    }
    // The pool survives: a batch that does not throw runs.
    std::vector<std::uint64_t> good(seeds.size(), seeds[0]);
    EXPECT_NO_THROW(vector.reset(good, {}));
  }
}

// Macro mode: meaningful once Env::step_macro() and action_mask() exist.

EnvConfig macro_config() {
  EnvConfig config;
  config.action_mode = ActionMode::macro;
  return config;
}

/// A valid action where there is one (the first masked-in action after a
/// random start), else a random one.
std::int64_t pick(const std::vector<std::uint8_t>& mask, scenario::Rng& random) {
  const std::size_t start = random.below(mask.size());
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (mask[(start + k) % mask.size()] != 0) {
      return static_cast<std::int64_t>((start + k) % mask.size());
    }
  }
  return static_cast<std::int64_t>(start);
}

std::vector<Batch> run_macro(std::size_t n, std::size_t threads, int steps, int* autoresets,
                             Stepping stepping = Stepping::whole) {
  const ScenarioSource source = short_rings();
  VectorEnv vector(source, macro_config(), n, threads);
  Reference reference(source, macro_config(), n);
  const std::size_t count = vector.action_count();
  EXPECT_EQ(count, 16U * 8U);
  std::vector<Batch> batches;
  std::vector<std::uint64_t> seeds(n);
  for (std::size_t i = 0; i < n; ++i) {
    seeds[i] = 100 + i;
  }
  Batch batch(vector);
  vector.reset(seeds, batch.outputs());
  for (std::size_t i = 0; i < n; ++i) {
    reference.expect_reset_row(i, seeds[i], batch, "reset, env " + std::to_string(i));
  }
  batches.push_back(batch);
  scenario::Rng random(5);
  std::vector<std::uint8_t> masks(n * count);
  std::vector<std::int64_t> actions(n);
  int resets = 0;
  for (int k = 0; k < steps && !::testing::Test::HasFailure(); ++k) {
    vector.action_masks(masks);
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<std::uint8_t> mask(masks.begin() + static_cast<std::ptrdiff_t>(i * count),
                                           masks.begin() + static_cast<std::ptrdiff_t>((i + 1) * count));
      EXPECT_EQ(mask, reference.env(i).action_mask()) << "step " << k << ", env " << i;
      actions[i] = pick(mask, random);
      seeds[i] = random.next_u64();
    }
    Batch stepped(vector);
    if (stepping == Stepping::whole) {
      vector.step_macro(actions, seeds, stepped.outputs());
    } else {
      vector.start_step_macro(actions, seeds, stepped.outputs());
      EXPECT_THROW(vector.action_masks(masks), std::logic_error);
      vector.finish_step();
    }
    for (std::size_t i = 0; i < n; ++i) {
      resets += reference.expect_row(i, seeds[i], stepped, "step " + std::to_string(k) + ", env " + std::to_string(i),
                                     [&](Env& e) { return e.step_macro(static_cast<std::size_t>(actions[i])); });
    }
    batches.push_back(std::move(stepped));
  }
  *autoresets = resets;
  return batches;
}

TEST(VectorEnvMacro, MatchesSingleEnvsAndDoesNotDependOnTheThreadCount) {
  int autoresets = 0;
  const std::vector<Batch> one = run_macro(3, 1, 20, &autoresets);
  EXPECT_GT(autoresets, 0);  // macros are long: 2 to 3 s episodes end within a few steps
  EXPECT_TRUE(one == run_macro(3, 2, 20, &autoresets));
  EXPECT_TRUE(one == run_macro(3, 2, 20, &autoresets, Stepping::in_halves));
}

TEST(VectorEnvMacro, ActionsOutsideTheRangeAreNamed) {
  VectorEnv vector(short_rings(), macro_config(), 2, 2);
  const std::vector<std::uint64_t> seeds{1, 2};
  vector.reset(seeds, {});
  const auto count = static_cast<std::int64_t>(vector.action_count());
  ASSERT_GT(count, 0);
  EXPECT_THROW(vector.step_macro(std::vector<std::int64_t>{0, count}, seeds, {}), std::out_of_range);
  EXPECT_THROW(vector.step_macro(std::vector<std::int64_t>{-1, 0}, seeds, {}), std::out_of_range);
  EXPECT_THROW(vector.step(std::vector<double>(4, 0.0), seeds, {}), std::logic_error);
  EXPECT_NO_THROW(vector.step_macro(std::vector<std::int64_t>{0, count - 1}, seeds, {}));
}

}  // namespace
}  // namespace terraclean::env
