// The C++ environment on the Kegelring example: a velocity step with random
// wheel speeds (the part of a Python env step that is not the interpreter),
// a macro step of the paper's model, the action mask and the image, and a
// batch of the vector env on 1 and 2 threads (its scaling without Python).
//
//   build/.../bench/bench_env --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <vector>

#include "terraclean/env/env.hpp"
#include "terraclean/env/vector_env.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"

namespace {

using namespace terraclean;

void BM_EnvStep(benchmark::State& state) {
  env::Env environment({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  environment.reset(0);
  scenario::Rng random(1);
  for (auto _ : state) {
    const env::StepResult result = environment.step(random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0));
    if (result.terminated || result.truncated) {
      environment.reset(random.next_u64());
    }
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_EnvStep);

/// One macro step of the paper's model (plan one push, drive it out), the
/// Kegelring cleared over and over: the time a macro step costs in C++.
void BM_EnvMacroStep(benchmark::State& state) {
  env::EnvConfig config;
  config.action_mode = env::ActionMode::macro;
  env::Env environment({{scenario::load_scenario("kegelring")}, std::nullopt}, config);
  environment.reset(0);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const auto action = environment.primitive_action();
    const env::StepResult result = environment.step_macro(action.value_or(0));
    if (result.terminated || result.truncated) {
      environment.reset(++seed);
    }
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_EnvMacroStep)->Unit(benchmark::kMicrosecond);

/// The action mask: every slot and direction bin checked (16 x 8) on the
/// Kegelring start.
void BM_EnvActionMask(benchmark::State& state) {
  env::EnvConfig config;
  config.action_mode = env::ActionMode::macro;
  env::Env environment({{scenario::load_scenario("kegelring")}, std::nullopt}, config);
  environment.reset(0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(environment.action_mask());
  }
}
BENCHMARK(BM_EnvActionMask)->Unit(benchmark::kMicrosecond);

/// The 96 x 96 image observation.
void BM_EnvImage(benchmark::State& state) {
  env::Env environment({{scenario::load_scenario("kegelring")}, std::nullopt}, {});
  environment.reset(0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(environment.image());
  }
}
BENCHMARK(BM_EnvImage)->Unit(benchmark::kMicrosecond);

/// One velocity batch of 8 envs on range(0) threads, with every output a
/// Python batch has.
void BM_VectorEnvStep(benchmark::State& state) {
  constexpr std::size_t kEnvs = 8;
  env::VectorEnv vector({{scenario::load_scenario("kegelring")}, std::nullopt}, {}, kEnvs,
                        static_cast<std::size_t>(state.range(0)));
  std::vector<float> observations(kEnvs * vector.observation_size());
  std::vector<double> rewards(kEnvs), sim_time(kEnvs), path_length(kEnvs);
  std::vector<std::uint8_t> terminated(kEnvs), truncated(kEnvs);
  std::vector<std::uint64_t> removed(kEnvs), seeds(kEnvs, 7);
  const env::VectorOutputs out{.observations = observations, .rewards = rewards, .terminated = terminated,
                               .truncated = truncated, .removed = removed, .sim_time = sim_time,
                               .path_length = path_length};
  vector.reset(std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6, 7, 8}, out);
  scenario::Rng random(1);
  std::vector<double> speeds(2 * kEnvs);
  for (auto _ : state) {
    for (double& speed : speeds) {
      speed = random.uniform(-1.0, 1.0);
    }
    vector.step(speeds, seeds, out);
    benchmark::DoNotOptimize(observations.data());
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kEnvs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VectorEnvStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
