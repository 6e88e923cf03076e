// Macro mode with MacroActions::extended (TerritoryCleaningMacro-v1): out
// and group pushes, relocations by each distance, and contact pushes; the
// mask and the step agree on every kind; the extended policy's actions clear
// the paper's failure cases; contact pushes only where no out or group push
// exists, within their budget; the same seed and actions give the same episode.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "env_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "terraclean/behavior/policy.hpp"
#include "terraclean/env/env.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::env {
namespace {

constexpr std::size_t kSlots = 16;
constexpr std::size_t kBins = 8;
constexpr std::size_t kKinds = 6;  // out, four relocation distances, contact
constexpr std::size_t kContact = kKinds - 1;

EnvConfig extended_config(bool group_pushes = true) {
  EnvConfig config;
  config.action_mode = ActionMode::macro;
  config.macro_actions = MacroActions::extended;
  config.executive.contact_pushes = 12;
  config.executive.planner.extended.group_pushes = group_pushes;
  return config;
}

ScenarioSource source(const std::string& name) { return {{scenario::load_scenario(name)}, std::nullopt}; }

std::size_t slot_of(std::size_t action) { return action / (kKinds * kBins); }
std::size_t kind_of(std::size_t action) { return (action / kBins) % kKinds; }

/// The extended policy's planner, as the executive's `extended` policy has it.
planning::PlannerConfig extended_search() {
  planning::PlannerConfig search = behavior::policy_config("extended").planner;
  search.check_preconditions = false;
  return search;
}

/// A ring of `cans` cans around the robot's start, with gaps of half 2 R_MR.
scenario::Scenario ring(std::uint64_t seed, int cans) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.layout = scenario::Layout::ring;
  options.objects = cans;
  options.ring_gap = 0.5 * 2.0 * options.robot.maneuver_radius;
  options.territory_size = 0.6;
  options.robot_gap = 0.02;
  return scenario::generate(options);
}

const std::set<MacroFailure> kPlanningFailures{MacroFailure::no_clear_corridor, MacroFailure::start_outside, MacroFailure::start_blocked, MacroFailure::no_path};
const std::set<MacroFailure> kClosedKinds{MacroFailure::object_pushable, MacroFailure::push_exists, MacroFailure::contacts_spent};

TEST(EnvMacroExtended, HasKDActionsOfEachKind) {
  Env env(source("kegelring"), extended_config());
  EXPECT_EQ(env.action_count(), kSlots * kKinds * kBins);
  env.reset(0);
  EXPECT_EQ(env.action_mask().size(), env.action_count());
  EnvConfig v0 = extended_config();
  v0.macro_actions = MacroActions::out;
  EXPECT_EQ(Env(source("kegelring"), v0).action_count(), kSlots * kBins) << "v0 keeps its action space";
}

TEST(EnvMacroExtended, EveryUnmaskedActionPushesAndEveryMaskedOneSaysWhy) {
  // Every action of the first state, each from a fresh episode: the mask
  // and the step agree, kind by kind. Without group pushes, a closed ring
  // with the robot outside is opened by relocations.
  const std::vector<std::pair<scenario::Scenario, bool>> layouts{{scenario::load_scenario("fig9"), true},
                                                                 {scenario::load_scenario("fig10"), true},
                                                                 {ring(0, 10), false},
                                                                 {scenario::load_scenario("kegelring"), true}};
  for (const auto& [layout, group_pushes] : layouts) {
    const std::string name = layout.name;
    Env probe({{layout}, std::nullopt}, extended_config(group_pushes));
    probe.reset(3);
    const std::vector<std::uint8_t> mask = probe.action_mask();
    const std::size_t objects = probe.scenario().objects.size();
    std::vector<std::size_t> allowed_by_kind(kKinds, 0);
    for (std::size_t action = 0; action < mask.size(); ++action) {
      if (slot_of(action) >= objects) {
        EXPECT_EQ(mask[action], 0) << name << ": empty slot, action " << action;
        continue;
      }
      Env env({{layout}, std::nullopt}, extended_config(group_pushes));
      env.reset(3);
      const StepResult result = env.step_macro(action);
      if (mask[action]) {
        ++allowed_by_kind[kind_of(action)];
        EXPECT_FALSE(kPlanningFailures.contains(result.macro_failure) || kClosedKinds.contains(result.macro_failure))
            << name << " action " << action << ": " << result.macro_failure;
        EXPECT_GT(result.physics_steps, 6u) << name << " action " << action;
        EXPECT_EQ(result.pushes_attempted, 1u);
      } else {
        EXPECT_TRUE(kPlanningFailures.contains(result.macro_failure) || kClosedKinds.contains(result.macro_failure))
            << name << " action " << action << ": " << result.macro_failure;
        EXPECT_EQ(result.pushes_attempted, 0u);
      }
    }
    const std::size_t relocations = allowed_by_kind[1] + allowed_by_kind[2] + allowed_by_kind[3] + allowed_by_kind[4];
    if (name == "kegelring") {
      EXPECT_GT(allowed_by_kind[0], 8u) << "every can has out pushes";
    } else {
      EXPECT_GT(allowed_by_kind[0] + relocations, 0u) << name << ": the paper's failure case has planned pushes";
    }
    if (!group_pushes) {
      EXPECT_GT(relocations, 0u) << name << ": opened by relocation";
    }
    if (allowed_by_kind[0] > 0) {
      EXPECT_EQ(allowed_by_kind[kContact], 0u) << name << ": no contact push where an out push exists";
    }
    RecordProperty(name + (group_pushes ? "" : "_no_groups") + "_relocations_open",
                   static_cast<int>(relocations));
  }
}

TEST(EnvMacroExtended, ARelocationIsOpenOnlyForAnObjectWithNoOutPush) {
  Env env({{ring(0, 10)}, std::nullopt}, extended_config(/*group_pushes=*/false));
  env.reset(0);
  const std::vector<std::uint8_t> mask = env.action_mask();
  const std::size_t objects = env.scenario().objects.size();
  std::size_t relocations = 0;
  for (std::size_t slot = 0; slot < objects; ++slot) {
    bool out = false;
    bool relocate = false;
    for (std::size_t kind = 0; kind < kContact; ++kind) {
      for (std::size_t bin = 0; bin < kBins; ++bin) {
        const bool open = mask[(slot * kKinds + kind) * kBins + bin] != 0;
        (kind == 0 ? out : relocate) |= open;
        relocations += kind > 0 && open ? 1 : 0;
      }
    }
    EXPECT_FALSE(out && relocate) << "slot " << slot;
  }
  EXPECT_GT(relocations, 0u) << "the ring is opened by relocation";
}

TEST(EnvMacroExtended, TheExtendedPolicysActionsClearThePapersFailureCases) {
  // With group pushes, and without them (relocations then open the rings).
  std::vector<scenario::Scenario> layouts{scenario::load_scenario("fig9"), scenario::load_scenario("fig10")};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    layouts.push_back(ring(seed, 9 + static_cast<int>(seed)));
  }
  std::size_t relocations = 0;
  for (const bool group_pushes : {true, false}) {
    planning::PlannerConfig search = extended_search();
    search.extended.group_pushes = group_pushes;
    for (const scenario::Scenario& layout : layouts) {
      Env env({{layout}, std::nullopt}, extended_config(group_pushes));
      env.reset(0);
      StepResult result;
      for (int step = 0; step < 80 && !result.terminated && !result.truncated; ++step) {
        const auto action = env.primitive_action(search);
        ASSERT_TRUE(action) << layout.name << " step " << step;
        ASSERT_EQ(env.action_mask()[*action], 1) << layout.name << ": the policy's action " << *action << " is masked";
        relocations += kind_of(*action) > 0 && kind_of(*action) < kContact ? 1 : 0;
        result = env.step_macro(*action);
        EXPECT_FALSE(kPlanningFailures.contains(result.macro_failure)) << layout.name << ": " << result.macro_failure;
      }
      EXPECT_TRUE(result.terminated) << layout.name << (group_pushes ? "" : " without group pushes") << ": removed "
                                     << result.removed << ", " << result.truncation;
    }
  }
  RecordProperty("relocations", static_cast<int>(relocations));
  EXPECT_GT(relocations, 0u);
}

TEST(EnvMacroExtended, ContactPushesOnlyWhereNoOutPushExistsAndWithinTheirBudget) {
  EnvConfig config = extended_config();
  config.executive.contact_pushes = 1;
  Env env({{test::boxed_in_ring()}, std::nullopt}, config);
  env.reset(0);
  std::vector<std::uint8_t> mask = env.action_mask();
  for (std::size_t action = 0; action < mask.size(); ++action) {
    if (slot_of(action) < 12) {
      EXPECT_EQ(mask[action], kind_of(action) == kContact ? 1 : 0) << "action " << action;
    }
  }
  const auto action = env.primitive_action(extended_search());
  ASSERT_TRUE(action) << "the executive would push by contact here";
  EXPECT_EQ(kind_of(*action), kContact);
  EXPECT_EQ(*action % kBins, 0u) << "along T_min";
  const StepResult result = env.step_macro(*action);
  EXPECT_EQ(result.contact_pushes, 1u);
  EXPECT_EQ(result.pushes_attempted, 1u);
  if (!result.terminated && !result.truncated) {
    mask = env.action_mask();
    for (std::size_t a = 0; a < mask.size(); ++a) {
      if (kind_of(a) == kContact) {
        EXPECT_EQ(mask[a], 0) << "the budget of one is spent, action " << a;
      }
    }
    Env again({{test::boxed_in_ring()}, std::nullopt}, config);
    again.reset(0);
    again.step_macro(*action);
    const StepResult spent = again.step_macro(*action);
    EXPECT_TRUE(spent.macro_failure == MacroFailure::contacts_spent || spent.macro_failure == MacroFailure::object_absent ||
                spent.macro_failure == MacroFailure::push_exists)
        << spent.macro_failure;
  }
}

TEST(EnvMacroExtended, MaskedActionsNeverFailForAPlanningReason) {
  std::size_t steps = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    Env env({{ring(seed, 10)}, std::nullopt}, extended_config());
    steps += test::random_masked_episode(env, seed, [&](std::size_t action, const StepResult& result) {
      EXPECT_FALSE(kPlanningFailures.contains(result.macro_failure) || kClosedKinds.contains(result.macro_failure) ||
                   result.macro_failure == MacroFailure::object_absent)
          << "seed " << seed << " action " << action << ": " << result.macro_failure;
    });
  }
  EXPECT_GT(steps, 30u);
}

TEST(EnvMacroExtended, SameSeedAndActionsGiveTheSameEpisode) {
  const planning::PlannerConfig search = extended_search();
  Env first(source("fig10"), extended_config());
  Env second(source("fig10"), extended_config());
  ASSERT_EQ(first.reset(5), second.reset(5));
  StepResult a;
  for (int step = 0; step < 40 && !a.terminated && !a.truncated; ++step) {
    const auto action = first.primitive_action(search);
    ASSERT_TRUE(action);
    ASSERT_EQ(action, second.primitive_action(search));
    a = first.step_macro(*action);
    const StepResult b = second.step_macro(*action);
    ASSERT_EQ(a.observation, b.observation);
    ASSERT_EQ(a.reward, b.reward);
    ASSERT_EQ(a.sim_time, b.sim_time);
    ASSERT_EQ(a.macro_failure, b.macro_failure);
  }
  EXPECT_TRUE(a.terminated);
}

}  // namespace
}  // namespace terraclean::env
