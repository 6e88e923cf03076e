// The paper's sufficient condition: with every pair of objects at least
// 2 R_MR apart (and each far enough from the line for its start place to lie
// inside), Algorithm 3 clears the territory. Hundreds of generated scenarios,
// every plan checked independently.

#include <gtest/gtest.h>

#include "planning_fixtures.hpp"
#include "terraclean/scenario/generator.hpp"

namespace terraclean::planning {
namespace {

scenario::GeneratorOptions spaced_options(std::uint64_t seed) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.objects = 1 + static_cast<int>(seed % 12);
  options.territory = seed % 3 == 0 ? scenario::TerritoryShape::square : scenario::TerritoryShape::circle;
  options.territory_size = options.territory == scenario::TerritoryShape::square ? 2.4 : 1.1;
  const double r_mr = options.robot.maneuver_radius;
  options.min_gap = 2.0 * r_mr;
  options.boundary_gap = 2.0 * r_mr;
  options.radius_min = 0.02;
  options.radius_max = 0.06;
  return options;
}

TEST(PlannerProperty, SpacedObjectsAreAlwaysCleared) {
  int planned = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const scenario::Scenario scenario = scenario::generate(spaced_options(seed));
    const Plan plan = test::checked_plan(scenario);
    EXPECT_EQ(plan.outcome, Outcome::cleared) << "seed " << seed << "\n" << scenario::dump_scenario(scenario);
    ++planned;
  }
  EXPECT_EQ(planned, 300);
}

TEST(PlannerProperty, CrowdedObjectsGiveCheckedPlansEitherWay) {
  // Without the spacing nothing is guaranteed, but every push emitted must
  // still meet Conditions 1-3 and the outcome must be honest.
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    scenario::GeneratorOptions options = spaced_options(seed);
    options.objects = 6 + static_cast<int>(seed % 20);
    options.min_gap = 0.01;
    options.boundary_gap = 0.0;
    const scenario::Scenario scenario = scenario::generate(options);
    const Plan plan = test::checked_plan(scenario);
    EXPECT_EQ(plan.pushes.size() + plan.remaining.size(), scenario.objects.size()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace terraclean::planning
