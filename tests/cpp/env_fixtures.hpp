#pragma once
// Episodes of uniformly random masked macro actions, for the macro env's
// tests of mask and step agreement.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "terraclean/env/env.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::test {

/// Resets `env` with `seed` and plays one episode of actions drawn
/// uniformly, with scenario::Rng(seed), from those its mask allows; calls
/// `check(action, result)` after every step. Returns the steps taken. A
/// mask that allows nothing fails the calling test.
inline std::size_t random_masked_episode(env::Env& env, std::uint64_t seed,
                                         const std::function<void(std::size_t, const env::StepResult&)>& check) {
  env.reset(seed);
  scenario::Rng rng(seed);
  env::StepResult result;
  std::size_t steps = 0;
  while (!result.terminated && !result.truncated) {
    const std::vector<std::uint8_t> mask = env.action_mask();
    std::vector<std::size_t> allowed;
    for (std::size_t a = 0; a < mask.size(); ++a) {
      if (mask[a]) allowed.push_back(a);
    }
    EXPECT_FALSE(allowed.empty()) << "seed " << seed << ": the mask allows nothing";
    if (allowed.empty()) {
      break;
    }
    const std::size_t action = allowed[rng.below(allowed.size())];
    result = env.step_macro(action);
    ++steps;
    check(action, result);
  }
  return steps;
}

}  // namespace terraclean::test
