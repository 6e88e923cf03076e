// The random scenario generator: valid output, the requested gaps, the same
// bytes for the same options (on every machine), and a clear failure for an
// impossible packing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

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
  // xoshiro256** 1.0 seeded by SplitMix64, so the values below follow from the two
  // algorithms' published definitions alone, not from the compiler, the standard
  // library or the machine. They were computed once by an implementation of those
  // definitions written apart from rng.cpp, whose SplitMix64(0) gives the
  // published first outputs 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f.
  // A change here changes every generated scenario: see BytesAreFixedAcrossMachines.
  const std::uint64_t from_seed_0[] = {0x99ec5f36cb75f2b4ULL, 0xbf6e1f784956452aULL, 0x1a5f849d4933e6e0ULL,
                                       0x6aa594f1262d2d2cULL};
  const std::uint64_t from_seed_1[] = {0xb3f2af6d0fc710c5ULL, 0x853b559647364ceaULL, 0x92f89756082a4514ULL,
                                       0x642e1c7bc266a3a7ULL};
  Rng zero(0);
  for (const std::uint64_t expected : from_seed_0) {
    EXPECT_EQ(zero.next_u64(), expected);
  }
  Rng one(1);
  for (const std::uint64_t expected : from_seed_1) {
    EXPECT_EQ(one.next_u64(), expected);
  }

  // uniform(): the top 53 bits of the next draw times 2^-53, exactly (the first draw
  // of seed 42 is 0x15780b2e0c2ec716).
  const double uniform_from_seed_42[] = {0x1.5780b2e0c2ec0p-4, 0x1.84136619b444ep-2, 0x1.5c2ea66473c93p-1,
                                         0x1.d9715a8e0766cp-1};
  Rng unit(42);
  for (const double expected : uniform_from_seed_42) {
    EXPECT_EQ(unit.uniform(), expected);
  }

  // below(bound): a draw under (2^64 - bound) mod bound is rejected, the next one taken
  // modulo bound. With bound 7 (threshold 2) no draw of seed 42 is rejected...
  const std::uint64_t dice_from_seed_42[] = {2, 1, 5, 4, 4, 1, 2, 0, 5, 5};
  Rng dice(42);
  for (const std::uint64_t expected : dice_from_seed_42) {
    EXPECT_EQ(dice.below(7), expected);
  }
  // ...with bound 2^63 + 1 (threshold 2^63 - 1) seed 7's second draw, 0x475c3d964f482cd2,
  // is: the results are its draws 1, 3, 4 and 5, each minus the bound.
  const std::uint64_t bound = (std::uint64_t{1} << 63) + 1;
  const std::uint64_t wide_from_seed_7[] = {0x3358faf74ef97659ULL, 0x56f1d349952c7995ULL, 0x7b2938731e80723fULL,
                                            0x7da904ec7e540317ULL};
  Rng wide(7);
  for (const std::uint64_t expected : wide_from_seed_7) {
    EXPECT_EQ(wide.below(bound), expected);
  }

  Rng range(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = range.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(range.below(7), 7u);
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

// -- Layouts: the paper's failure cases ---------------------------------------

/// How far apart two objects' circles are, edge to edge [m].
double edge_gap(const Object& a, const Object& b) { return (a.position - b.position).norm() - a.radius - b.radius; }

/// Mean of the centres of objects [first, last).
geometry::Vec2 centroid(const Scenario& s, std::size_t first, std::size_t last) {
  geometry::Vec2 sum(0.0, 0.0);
  for (std::size_t i = first; i < last; ++i) {
    sum += s.objects[i].position;
  }
  return sum / static_cast<double>(last - first);
}

/// Rounding moves a centre by up to 0.1 mm / sqrt(2): a distance by up to this.
constexpr double kRounding = 1.5e-4;

GeneratorOptions ring_options(std::uint64_t seed) {
  GeneratorOptions options;
  options.seed = seed;
  options.layout = Layout::ring;
  options.objects = 12;
  options.ring_gap = 0.055;
  options.territory_size = 0.6;
  options.robot_gap = 0.02;
  return options;
}

TEST(GeneratorRing, NeighboursAreRingGapApartAndTheRobotIsOutside) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const GeneratorOptions options = ring_options(seed);
    const Scenario s = generate(options);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed;
    ASSERT_EQ(s.objects.size(), 12u);
    const double r = 0.035;
    const double ring_radius = (2.0 * r + 0.055) / (2.0 * std::sin(std::numbers::pi / 12));
    const geometry::Vec2 centre = centroid(s, 0, 12);
    for (std::size_t k = 0; k < 12; ++k) {
      const Object& can = s.objects[k];
      const Object& next = s.objects[(k + 1) % 12];
      EXPECT_NEAR(edge_gap(can, next), 0.055, 2.0 * options.jitter + kRounding) << "seed " << seed << " can " << k;
      EXPECT_GE(edge_gap(can, next), 0.0);
      EXPECT_NEAR((can.position - centre).norm(), ring_radius, 2.0 * options.jitter + kRounding);
      // The robot's manoeuvre disc (with robot_gap) clear of every can, outside the ring.
      EXPECT_GE((can.position - s.robot.pose.position).norm(), s.robot.maneuver_radius + 0.02 + r);
    }
    EXPECT_GT((s.robot.pose.position - centre).norm(), ring_radius + r + s.robot.maneuver_radius + 0.02 - 0.004);
    EXPECT_TRUE(s.territory.contains_disc({s.robot.pose.position, s.robot.maneuver_radius + 0.02}));
  }
}

TEST(GeneratorRing, JitterMovesTheCansButNeverOntoEachOther) {
  GeneratorOptions options = ring_options(4);
  options.ring_gap = 0.0005;  // smaller than the jitter: every shift must be checked
  options.jitter = 0.003;
  const Scenario s = generate(options);
  ASSERT_TRUE(validate(s).empty());
  double smallest = 1.0;
  double largest = 0.0;
  for (std::size_t k = 0; k < 12; ++k) {
    const double gap = edge_gap(s.objects[k], s.objects[(k + 1) % 12]);
    smallest = std::min(smallest, gap);
    largest = std::max(largest, gap);
  }
  EXPECT_GE(smallest, 0.0);
  EXPECT_GT(largest - smallest, 1e-3);  // the shifts are there
  options.jitter = 0.0;
  options.ring_gap = 0.055;
  const Scenario exact = generate(options);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_NEAR(edge_gap(exact.objects[k], exact.objects[(k + 1) % 12]), 0.055, kRounding);
  }
}

TEST(GeneratorRing, RingRadiusFixesTheRadiusAndTheGapFollows) {
  GeneratorOptions options = ring_options(7);
  options.ring_gap.reset();
  options.ring_radius = 0.3;
  options.objects = 9;
  options.jitter = 0.0;
  const Scenario s = generate(options);
  const double gap = 2.0 * 0.3 * std::sin(std::numbers::pi / 9) - 0.07;
  const geometry::Vec2 centre = centroid(s, 0, 9);
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_NEAR((s.objects[k].position - centre).norm(), 0.3, kRounding);
    EXPECT_NEAR(edge_gap(s.objects[k], s.objects[(k + 1) % 9]), gap, kRounding);
  }
}

TEST(GeneratorRing, RobotAndCansInside) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    GeneratorOptions options = ring_options(seed);
    options.objects = 10;
    options.ring_gap = 0.11;
    options.inside = 2;
    options.min_gap = 0.03;
    options.robot_side = RobotSide::inside;
    const Scenario s = generate(options);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed;
    ASSERT_EQ(s.objects.size(), 12u);
    const double r = 0.035;
    const double ring_radius = (2.0 * r + 0.11) / (2.0 * std::sin(std::numbers::pi / 10));
    const double slack = 2.0 * options.jitter + kRounding;  // the centroid moves with the shifts too
    const geometry::Vec2 centre = centroid(s, 0, 10);
    const double reach = s.robot.maneuver_radius + 0.02;
    EXPECT_LE((s.robot.pose.position - centre).norm() + reach, ring_radius - r + slack) << "seed " << seed;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const Object& o = s.objects[i];
      EXPECT_GE((o.position - s.robot.pose.position).norm(), reach + o.radius) << "seed " << seed;
      if (i >= 10) {  // the inside cans: wholly inside the ring, min_gap from every can
        EXPECT_LE((o.position - centre).norm() + o.radius, ring_radius - r + slack) << "seed " << seed;
        for (std::size_t j = 0; j < s.objects.size(); ++j) {
          if (j != i) {
            EXPECT_GE(edge_gap(o, s.objects[j]), 0.03 - 1e-12) << "seed " << seed;
          }
        }
      }
    }
  }
}

TEST(GeneratorRing, InsideCansWithTheRobotOutside) {
  GeneratorOptions options = ring_options(11);
  options.inside = 3;
  const Scenario s = generate(options);
  ASSERT_EQ(s.objects.size(), 15u);
  const geometry::Vec2 centre = centroid(s, 0, 12);
  const double ring_radius = (0.07 + 0.055) / (2.0 * std::sin(std::numbers::pi / 12));
  for (std::size_t i = 12; i < 15; ++i) {
    EXPECT_LE((s.objects[i].position - centre).norm() + 0.035, ring_radius - 0.035 + 0.005);
  }
  EXPECT_GT((s.robot.pose.position - centre).norm(), ring_radius);
}

GeneratorOptions cluster_options(std::uint64_t seed) {
  GeneratorOptions options;
  options.seed = seed;
  options.layout = Layout::cluster;
  options.clusters = 2;
  options.cluster_size = 7;
  options.gap_fraction = 0.25;
  options.territory_size = 0.75;
  options.robot_gap = 0.02;
  return options;
}

/// True if the cans [first, last) are joined through neighbours `pitch` apart.
bool joined_at_pitch(const Scenario& s, std::size_t first, std::size_t last, double pitch) {
  std::vector<std::size_t> reached{first};
  std::vector<bool> seen(last, false);
  seen[first] = true;
  for (std::size_t k = 0; k < reached.size(); ++k) {
    for (std::size_t j = first; j < last; ++j) {
      if (!seen[j] && std::abs((s.objects[j].position - s.objects[reached[k]].position).norm() - pitch) <= kRounding) {
        seen[j] = true;
        reached.push_back(j);
      }
    }
  }
  return reached.size() == last - first;
}

TEST(GeneratorCluster, CansSitOnATriangularLatticeAtThePitch) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const GeneratorOptions options = cluster_options(seed);
    const Scenario s = generate(options);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed;
    ASSERT_EQ(s.objects.size(), 14u);
    const double pitch = 0.07 + 0.25 * 2.0 * 0.11;
    for (std::size_t first : {std::size_t{0}, std::size_t{7}}) {
      EXPECT_TRUE(joined_at_pitch(s, first, first + 7, pitch)) << "seed " << seed;
      for (std::size_t i = first; i < first + 7; ++i) {
        for (std::size_t j = first; j < i; ++j) {
          const double d = (s.objects[i].position - s.objects[j].position).norm();
          // Lattice distances: the pitch, sqrt(3) pitch, 2 pitch, ...
          EXPECT_GE(d, pitch - kRounding) << "seed " << seed;
          EXPECT_TRUE(std::abs(d - pitch) <= kRounding || d >= std::sqrt(3.0) * pitch - kRounding) << d;
        }
      }
    }
    // Different clusters 2 R_MR apart, the robot's disc clear of every can.
    for (std::size_t i = 0; i < 7; ++i) {
      for (std::size_t j = 7; j < 14; ++j) {
        EXPECT_GE(edge_gap(s.objects[i], s.objects[j]), 2.0 * 0.11 - 1e-12) << "seed " << seed;
      }
    }
    const double reach = s.robot.maneuver_radius + 0.02;
    for (const Object& o : s.objects) {
      EXPECT_GE((o.position - s.robot.pose.position).norm(), reach + o.radius);
    }
    EXPECT_TRUE(s.territory.contains_disc({s.robot.pose.position, reach}));
  }
}

TEST(GeneratorCluster, ClustersAreIrregular) {
  // Different seeds grow different shapes: compare the sorted distances from each cluster's first can.
  std::vector<std::vector<double>> shapes;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    GeneratorOptions options = cluster_options(seed);
    options.clusters = 1;
    const Scenario s = generate(options);
    std::vector<double> distances;
    const geometry::Vec2 centre = centroid(s, 0, 7);
    for (const Object& o : s.objects) {
      distances.push_back(std::round((o.position - centre).norm() * 1e3));
    }
    std::sort(distances.begin(), distances.end());
    shapes.push_back(distances);
  }
  std::sort(shapes.begin(), shapes.end());
  EXPECT_GE(std::unique(shapes.begin(), shapes.end()) - shapes.begin(), 3);
}

TEST(GeneratorCluster, AgainstTheLineACanIsOneToThreeMillimetresFromIt) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    GeneratorOptions options = cluster_options(seed);
    options.against_line = true;
    options.clusters = 1 + static_cast<int>(seed % 2);
    options.territory = seed % 4 < 2 ? TerritoryShape::circle : TerritoryShape::square;
    options.territory_size = seed % 4 < 2 ? 0.5 : 1.0;
    const Scenario s = generate(options);
    ASSERT_TRUE(validate(s).empty()) << "seed " << seed;
    for (std::size_t q = 0; q < static_cast<std::size_t>(options.clusters); ++q) {
      double nearest = 1.0;
      for (std::size_t i = 7 * q; i < 7 * (q + 1); ++i) {
        const Object& o = s.objects[i];
        const double line_gap = -(s.territory.signed_distance(o.position) + o.radius);
        EXPECT_GE(line_gap, 0.0) << "seed " << seed;  // never on the line
        nearest = std::min(nearest, line_gap);
      }
      EXPECT_GE(nearest, 0.001) << "seed " << seed << " cluster " << q;
      EXPECT_LE(nearest, 0.003) << "seed " << seed << " cluster " << q;
    }
  }
}

TEST(GeneratorLayouts, SameOptionsSameBytesOtherSeedsOtherBytes) {
  GeneratorOptions ring = ring_options(5);
  ring.inside = 2;
  GeneratorOptions cluster = cluster_options(5);
  cluster.against_line = true;
  for (GeneratorOptions options : {ring, cluster}) {
    const std::string a = dump_scenario(generate(options));
    EXPECT_EQ(dump_scenario(generate(options)), a);
    options.seed = 6;
    EXPECT_NE(dump_scenario(generate(options)), a);
  }
}

TEST(GeneratorLayouts, CoordinatesAreRoundedToATenthOfAMillimetre) {
  for (const GeneratorOptions& options : {ring_options(2), cluster_options(2)}) {
    const Scenario s = generate(options);
    for (const Object& o : s.objects) {
      EXPECT_EQ(o.position.x(), std::round(o.position.x() * 1e4) / 1e4);
      EXPECT_EQ(o.position.y(), std::round(o.position.y() * 1e4) / 1e4);
    }
    EXPECT_EQ(s.robot.pose.position.x(), std::round(s.robot.pose.position.x() * 1e4) / 1e4);
  }
}

TEST(GeneratorLayouts, DefaultNamesSayTheLayout) {
  GeneratorOptions ring;
  ring.layout = Layout::ring;
  ring.objects = 10;
  ring.ring_gap = 0.05;
  ring.seed = 3;
  EXPECT_EQ(generate(ring).name, "generated-ring-circle:0.5-n10-gap0.05-seed3");
  GeneratorOptions cluster;
  cluster.layout = Layout::cluster;
  cluster.clusters = 2;
  cluster.against_line = true;
  EXPECT_EQ(generate(cluster).name, "generated-cluster-circle:0.5-n2x5-fraction0.5-line-seed0");
  EXPECT_EQ(parse_layout("ring"), Layout::ring);
  EXPECT_EQ(layout_name(Layout::cluster), "cluster");
  EXPECT_EQ(parse_robot_side("inside"), RobotSide::inside);
}

/// The GeneratorError's message, or "" if `options` generate.
std::string error_of(const GeneratorOptions& options) {
  try {
    generate(options);
  } catch (const GeneratorError& error) {
    return error.what();
  }
  return "";
}

TEST(GeneratorLayouts, BadOptionsNameTheOption) {
  GeneratorOptions options = cluster_options(0);
  options.gap_fraction = -1.0;
  EXPECT_EQ(error_of(options), "gap-fraction: must be > 0 and <= 1e6, got -1");
  options = cluster_options(0);
  options.cluster_size = 0;
  EXPECT_NE(error_of(options).find("cluster-size"), std::string::npos);
  options = cluster_options(0);
  options.against_line = true;
  options.boundary_gap = 0.1;
  EXPECT_NE(error_of(options).find("boundary-gap"), std::string::npos);

  options = ring_options(0);
  options.ring_radius = 0.3;
  const std::string both = error_of(options);
  EXPECT_NE(both.find("ring-gap"), std::string::npos) << both;
  EXPECT_NE(both.find("ring-radius"), std::string::npos) << both;
  options = ring_options(0);
  options.ring_gap = -0.01;
  EXPECT_EQ(error_of(options).rfind("ring-gap:", 0), 0u);
  options = ring_options(0);
  options.ring_gap.reset();
  options.ring_radius = 0.05;  // 12 cans of radius 0.035 need 0.1352 m
  EXPECT_EQ(error_of(options).rfind("ring-radius:", 0), 0u) << error_of(options);
  options = ring_options(0);
  options.objects = 2;
  EXPECT_EQ(error_of(options).rfind("objects:", 0), 0u);
  options = ring_options(0);
  options.jitter = -1.0;
  EXPECT_EQ(error_of(options).rfind("jitter:", 0), 0u);
  options = ring_options(0);
  options.inside = -1;
  EXPECT_EQ(error_of(options).rfind("inside:", 0), 0u);

  // An option of another layout is a mistake, not silently ignored.
  options = {};
  options.ring_gap = 0.1;
  EXPECT_EQ(error_of(options), "ring-gap: only applies to layout ring, got layout uniform");
  options = ring_options(0);
  options.against_line = true;
  EXPECT_EQ(error_of(options).rfind("against-line:", 0), 0u);

  EXPECT_THROW(parse_layout("hexagonal"), GeneratorError);
  EXPECT_THROW(parse_robot_side("left"), GeneratorError);
}

TEST(GeneratorLayouts, ImpossibleFitsFailClearly) {
  GeneratorOptions options = ring_options(0);
  options.objects = 14;
  options.ring_gap = 0.1;
  options.territory_size = 0.4;
  const std::string ring = error_of(options);
  EXPECT_EQ(ring.rfind("ring: a ring of 14 cans with ring-gap 0.1 m has radius 0.382 m and does not fit in "
                       "circle:0.4",
                       0),
            0u)
      << ring;
  options.objects = 9;  // fits, but leaves no room for the robot outside
  options.territory_size = 0.4;
  EXPECT_EQ(error_of(options).rfind("robot-side:", 0), 0u) << error_of(options);
  options.robot_side = RobotSide::inside;
  options.ring_gap = 0.02;  // radius 0.1316 m: too small inside for the robot
  options.territory_size = 0.5;
  EXPECT_NE(error_of(options).find("robot-side: inside"), std::string::npos) << error_of(options);
  options = ring_options(0);
  options.inside = 40;
  options.max_attempts = 300;
  EXPECT_NE(error_of(options).find("cannot place inside can"), std::string::npos) << error_of(options);

  GeneratorOptions cluster = cluster_options(0);
  cluster.clusters = 3;
  cluster.cluster_size = 12;
  cluster.gap_fraction = 1.0;
  cluster.territory_size = 0.5;
  cluster.max_attempts = 500;
  const std::string clusters = error_of(cluster);
  EXPECT_NE(clusters.find("cannot place cluster"), std::string::npos) << clusters;
  EXPECT_NE(clusters.find("of 3"), std::string::npos) << clusters;
}

}  // namespace
}  // namespace terraclean::scenario
