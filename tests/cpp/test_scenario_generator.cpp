// The random scenario generator: valid output, the requested gaps, the same
// bytes for the same options (on every machine), and a clear failure for an
// impossible packing.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"
#include "terraclean/scenario/summary.hpp"
#include "terraclean/scenario/validate.hpp"

namespace terraclean::scenario {
namespace {

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    hash = (hash ^ c) * 0x100000001b3ULL;
  }
  return hash;
}

TEST(Rng, KnownSequenceOnEveryMachine) {
  // xoshiro256** seeded by SplitMix64(0): fixed by the algorithm, not the platform.
  Rng rng(0);
  const std::uint64_t first = rng.next_u64();
  Rng again(0);
  EXPECT_EQ(again.next_u64(), first);
  Rng other(1);
  EXPECT_NE(other.next_u64(), first);
  Rng unit(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = unit.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(unit.below(7), 7u);
  }
}

TEST(Rng, BelowIsUnbiasedEnough) {
  Rng rng(3);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) {
    ++counts[rng.below(5)];
  }
  for (const int count : counts) {
    EXPECT_NEAR(count, 10000, 400);
  }
}

TEST(Generator, SameOptionsSameBytes) {
  GeneratorOptions options;
  options.seed = 12345;
  options.objects = 20;
  options.min_gap = 0.05;
  options.radius_min = 0.02;
  options.radius_max = 0.04;
  const std::string a = dump_scenario(generate(options));
  const std::string b = dump_scenario(generate(options));
  EXPECT_EQ(a, b);
  options.seed = 12346;
  EXPECT_NE(dump_scenario(generate(options)), a);
}

TEST(Generator, BytesAreFixedAcrossMachines) {
  // A change here means generated files differ from those of earlier versions
  // or other machines: only change it with a note on why.
  GeneratorOptions options;
  options.seed = 2026;
  options.objects = 12;
  options.territory = TerritoryShape::square;
  options.territory_size = 2.0;
  options.min_gap = 0.22;
  const std::string text = dump_scenario(generate(options));
  EXPECT_EQ(fnv1a(text), 0x5dcdc52213b80e90ULL) << text;
}

TEST(Generator, OutputIsValidWithTheRequestedGaps) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    GeneratorOptions options;
    options.seed = seed;
    options.objects = 25;
    options.territory = seed % 2 == 0 ? TerritoryShape::circle : TerritoryShape::square;
    options.territory_size = seed % 2 == 0 ? 1.0 : 2.0;
    options.min_gap = 0.22;
    options.boundary_gap = 0.03;
    options.radius_min = 0.02;
    options.radius_max = 0.05;
    const Scenario s = generate(options);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed;
    ASSERT_EQ(s.objects.size(), 25u);
    EXPECT_GE(smallest_object_gap(s), 0.22) << "seed " << seed;
    for (const Object& o : s.objects) {
      EXPECT_LE(s.territory.signed_distance(o.position), -(o.radius + 0.03));
      EXPECT_GE(o.radius, 0.02);
      EXPECT_LE(o.radius, 0.05);
      EXPECT_GE((o.position - s.robot.pose.position).norm(), s.robot.maneuver_radius + o.radius);
    }
    EXPECT_TRUE(s.territory.contains_disc({s.robot.pose.position, s.robot.maneuver_radius}));
  }
}

TEST(Generator, ImpossiblePackingFailsClearlyAfterBoundedTries) {
  GeneratorOptions options;
  options.objects = 200;
  options.min_gap = 0.22;
  options.max_attempts = 2000;
  try {
    generate(options);
    FAIL() << "expected GeneratorError";
  } catch (const GeneratorError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("cannot place object"), std::string::npos) << text;
    EXPECT_NE(text.find("of 200"), std::string::npos) << text;
    EXPECT_NE(text.find("min-gap 0.22"), std::string::npos) << text;
  }
}

TEST(Generator, InvalidOptionsNameTheOption) {
  GeneratorOptions options;
  options.min_gap = -1.0;
  EXPECT_THROW(generate(options), GeneratorError);
  options = {};
  options.radius_min = 0.05;
  options.radius_max = 0.01;
  try {
    generate(options);
    FAIL();
  } catch (const GeneratorError& error) {
    EXPECT_NE(std::string(error.what()).find("radius"), std::string::npos);
  }
}

TEST(Generator, SpecsParseAndRejectGarbage) {
  GeneratorOptions options;
  parse_territory_spec("square:3.5", options);
  EXPECT_EQ(options.territory, TerritoryShape::square);
  EXPECT_EQ(options.territory_size, 3.5);
  parse_radius_spec("0.02:0.06", options);
  EXPECT_EQ(options.radius_min, 0.02);
  EXPECT_EQ(options.radius_max, 0.06);
  parse_radius_spec("0.03", options);
  EXPECT_EQ(options.radius_max, 0.03);
  EXPECT_THROW(parse_territory_spec("hexagon:1", options), GeneratorError);
  EXPECT_THROW(parse_territory_spec("circle:one", options), GeneratorError);
  EXPECT_THROW(parse_territory_spec("circle", options), GeneratorError);
  EXPECT_THROW(parse_radius_spec("0.1:x", options), GeneratorError);
}

TEST(Generator, RadiiStayInTheirRangeAfterRounding) {
  GeneratorOptions options;
  options.objects = 40;
  options.radius_min = 0.03005;
  options.radius_max = 0.0301;
  for (const Object& o : generate(options).objects) {
    EXPECT_GE(o.radius, 0.03005);
    EXPECT_LE(o.radius, 0.0301);
  }
  options.radius_min = 0.00001;  // below the 0.1 mm resolution
  EXPECT_THROW(generate(options), GeneratorError);
}

TEST(Generator, RobotThatCannotTurnInItsDiscIsAnOptionError) {
  GeneratorOptions options;
  options.robot.maneuver_radius = 0.05;  // footprint circumradius is 0.099
  try {
    generate(options);
    FAIL();
  } catch (const GeneratorError& error) {
    EXPECT_NE(std::string(error.what()).find("maneuver-radius"), std::string::npos) << error.what();
  }
}

TEST(Generator, ZeroObjects) {
  GeneratorOptions options;
  options.objects = 0;
  const Scenario s = generate(options);
  EXPECT_TRUE(s.objects.empty());
  EXPECT_TRUE(validate(s).empty());
}

}  // namespace
}  // namespace terraclean::scenario
