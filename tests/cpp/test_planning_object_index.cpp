// The spatial index agrees with testing every object: each query, after
// removals and after moves (also far outside the discs' first bounding box),
// answers what testing every alive disc at its current centre answers.
// Lengths in metres.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"
#include "terraclean/geometry/sweep.hpp"
#include "terraclean/planning/object_index.hpp"

namespace terraclean::planning {
namespace {

TEST(ObjectIndex, FindsOnlyAliveOthersThatMeet) {
  const std::vector<Disc> discs{{{0.0, 0.0}, 0.05}, {{0.2, 0.0}, 0.05}, {{5.0, 5.0}, 0.05}};
  ObjectIndex index;
  index.reset(discs, 0.2);
  EXPECT_EQ(index.disc_meets({{0.1, 0.0}, 0.06}), std::optional<std::size_t>(0));
  EXPECT_EQ(index.disc_meets({{0.1, 0.0}, 0.06}, 0), std::optional<std::size_t>(1));
  EXPECT_FALSE(index.disc_meets({{0.1, 0.0}, 0.05}, 0)) << "touching is not meeting";
  index.remove(1);
  EXPECT_FALSE(index.disc_meets({{0.1, 0.0}, 0.06}, 0));
  EXPECT_FALSE(index.alive(1));
  // A long sweep reaches a far bucket.
  EXPECT_EQ(index.sweep_meets({0.5, 0.5}, {5.0, 4.9}, 0.1), std::optional<std::size_t>(2));
}

TEST(ObjectIndex, AgreesWithTestingAllPairs) {
  test::RandomSource random(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Disc> discs;
    const int count = 1 + static_cast<int>(random.uniform(0, 60));
    for (int i = 0; i < count; ++i) {
      discs.push_back({{random.uniform(-2, 2), random.uniform(-2, 2)}, random.uniform(0.01, 0.2)});
    }
    ObjectIndex index;
    index.reset(discs, random.uniform(0.05, 1.0));
    for (int i = 0; i < count; i += 3) {
      index.remove(static_cast<std::size_t>(i));
    }
    for (int query = 0; query < 40; ++query) {
      const Vec2 a(random.uniform(-3, 3), random.uniform(-3, 3));
      const Vec2 b(random.uniform(-3, 3), random.uniform(-3, 3));
      const double radius = random.uniform(0.0, 0.3);
      const geometry::OrientedRect rectangle = geometry::OrientedRect::from_axis(a, b, 2 * radius + 0.01);
      bool disc_expected = false;
      bool sweep_expected = false;
      bool rectangle_expected = false;
      for (int i = 0; i < count; ++i) {
        if (!index.alive(static_cast<std::size_t>(i))) {
          continue;
        }
        const Disc& d = discs[static_cast<std::size_t>(i)];
        disc_expected |= (d.center - a).norm() < d.radius + radius;
        sweep_expected |= !geometry::swept_disc_clear(a, b, radius, d);
        rectangle_expected |= rectangle.intersects(d);
      }
      EXPECT_EQ(index.disc_meets({a, radius}).has_value(), disc_expected);
      EXPECT_EQ(index.sweep_meets(a, b, radius).has_value(), sweep_expected);
      EXPECT_EQ(index.rectangle_meets(rectangle).has_value(), rectangle_expected);
    }
  }
}

TEST(ObjectIndex, EmptyIndexMeetsNothing) {
  ObjectIndex index;
  index.reset({}, 0.1);
  EXPECT_FALSE(index.disc_meets({{0, 0}, 1.0}));
  EXPECT_FALSE(index.sweep_meets({0, 0}, {1, 1}, 1.0));
}

/// The brute-force view: every disc, where it is now, and whether alive.
struct Reference {
  std::vector<Disc> discs;
  std::vector<bool> alive;

  template <typename Meets>
  std::vector<std::size_t> all(std::optional<std::size_t> except, const Meets& meets) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < discs.size(); ++i) {
      if (alive[i] && !(except && *except == i) && meets(discs[i])) out.push_back(i);
    }
    return out;
  }
};

bool discs_meet(const Disc& a, const Disc& b) {
  return (a.center - b.center).norm() < a.radius + b.radius;
}

std::vector<std::size_t> sorted(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

/// A single-answer query returns nothing exactly when the brute-force set is
/// empty, and otherwise one of its members.
void expect_one_of(const std::optional<std::size_t>& answer, const std::vector<std::size_t>& expected,
                   const char* what) {
  if (expected.empty()) {
    EXPECT_FALSE(answer.has_value()) << what << " found " << *answer;
  } else {
    ASSERT_TRUE(answer.has_value()) << what << " missed " << expected.size() << " discs";
    EXPECT_NE(std::find(expected.begin(), expected.end(), *answer), expected.end()) << what << " gave " << *answer;
  }
}

TEST(ObjectIndex, MovedDiscsAgreeWithTestingAllDiscs) {
  test::RandomSource random(17);
  int met = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Reference reference;
    const std::size_t count = 1 + random.index(50);
    for (std::size_t i = 0; i < count; ++i) {
      reference.discs.push_back({random.in_box(-1.0, 1.0), random.uniform(0.01, 0.15)});
    }
    reference.alive.assign(count, true);
    ObjectIndex index;
    index.reset(reference.discs, random.uniform(0.05, 0.8));
    // Interleave removals, moves nearby, moves far outside the first
    // bounding box (and back), and moves of removed discs.
    for (int step = 0; step < 12; ++step) {
      const std::size_t i = random.index(count);
      const int what = static_cast<int>(random.index(5));
      if (what == 0) {
        index.remove(i);
        reference.alive[i] = false;
      } else {
        Vec2 to = random.in_box(-1.2, 1.2);
        if (what == 1) to = random.in_box(-40.0, 40.0);
        if (what == 2) to = reference.discs[i].center + random.in_box(-0.1, 0.1);
        index.move(i, to);
        reference.discs[i].center = to;
      }
      EXPECT_EIGEN_NEAR(index.disc(i).center, reference.discs[i].center, 0.0);
      EXPECT_EQ(index.alive(i), reference.alive[i]);
      for (int query = 0; query < 15; ++query) {
        // Queries near the discs, near a moved one, and far away.
        Vec2 a = random.in_box(-1.5, 1.5);
        if (query % 3 == 1) a = reference.discs[i].center + random.in_box(-0.3, 0.3);
        if (query % 5 == 4) a = random.in_box(-45.0, 45.0);
        Vec2 b = a + random.in_box(-1.0, 1.0);
        if (query % 4 == 3) b = random.in_box(-45.0, 45.0);  // a long sweep
        const double radius = random.uniform(0.0, 0.3);
        const std::optional<std::size_t> except =
            query % 2 == 0 ? std::optional<std::size_t>(random.index(count)) : std::nullopt;
        const Disc disc{a, radius};
        const auto rectangle = geometry::OrientedRect::from_axis(a, b, random.uniform(0.0, 0.4));

        const auto disc_set = reference.all(except, [&](const Disc& d) { return discs_meet(d, disc); });
        const auto rectangle_set = reference.all(except, [&](const Disc& d) { return rectangle.intersects(d); });
        const auto sweep_set =
            reference.all(except, [&](const Disc& d) { return !geometry::swept_disc_clear(a, b, radius, d); });
        met += static_cast<int>(disc_set.size() + rectangle_set.size() + sweep_set.size());

        expect_one_of(index.disc_meets(disc, except), disc_set, "disc_meets");
        expect_one_of(index.rectangle_meets(rectangle, except), rectangle_set, "rectangle_meets");
        expect_one_of(index.sweep_meets(a, b, radius, except), sweep_set, "sweep_meets");

        std::vector<std::size_t> out{count + 7};  // appended to, not replaced
        index.disc_all(disc, except, out);
        ASSERT_EQ(out.front(), count + 7);
        out.erase(out.begin());
        EXPECT_EQ(sorted(out), disc_set) << "disc_all, trial " << trial;
        out.clear();
        index.rectangle_all(rectangle, except, out);
        EXPECT_EQ(sorted(out), rectangle_set) << "rectangle_all, trial " << trial;
        std::vector<std::size_t> visited;
        index.visit_meeting(rectangle, except, [&](std::size_t j) {
          visited.push_back(j);
          return false;
        });
        EXPECT_EQ(sorted(visited), rectangle_set) << "visit_meeting, trial " << trial;
        if (::testing::Test::HasFailure()) {
          return;
        }
      }
    }
  }
  EXPECT_GT(met, 5000) << "the queries met discs often enough to mean something";
}

TEST(ObjectIndex, MovedFarAwayIsFoundThereAndNotAtHome) {
  const std::vector<Disc> discs{{{0.0, 0.0}, 0.05}, {{0.3, 0.0}, 0.05}, {{0.0, 0.3}, 0.05}};
  ObjectIndex index;
  index.reset(discs, 0.1);
  index.move(1, {100.0, -50.0});
  EXPECT_FALSE(index.disc_meets({{0.3, 0.0}, 0.02}));
  EXPECT_EQ(index.disc_meets({{100.0, -50.03}, 0.02}), std::optional<std::size_t>(1));
  EXPECT_EQ(index.sweep_meets({0.0, -1.0}, {200.0, -99.0}, 0.01, 0), std::optional<std::size_t>(1));
  // Moved twice, then back home.
  index.move(1, {-7.0, 3.0});
  EXPECT_FALSE(index.disc_meets({{100.0, -50.0}, 0.02}));
  index.move(1, {0.3, 0.0});
  EXPECT_EQ(index.disc_meets({{0.3, 0.0}, 0.02}), std::optional<std::size_t>(1));
  std::vector<std::size_t> out;
  index.disc_all({{0.15, 0.0}, 0.11}, std::nullopt, out);
  EXPECT_EQ(sorted(out), (std::vector<std::size_t>{0, 1})) << "found once, not twice";
  // A removed disc stays removed when moved, and a moved one when removed.
  index.remove(2);
  index.move(2, {0.3, 0.0});
  index.remove(1);
  EXPECT_FALSE(index.disc_meets({{0.3, 0.0}, 0.02}));
  EXPECT_FALSE(index.alive(2));
}

TEST(ObjectIndex, VisitMeetingStopsWhenTheVisitorSaysSo) {
  // Ten discs along a corridor, two of them moved into it from far away.
  std::vector<Disc> discs;
  for (int k = 0; k < 10; ++k) discs.push_back({{0.1 * k, 0.0}, 0.03});
  discs.push_back({{5.0, 5.0}, 0.03});
  discs.push_back({{-5.0, 5.0}, 0.03});
  discs.push_back({{0.5, 0.09}, 0.03});  // beside the corridor: 0.04 m from it
  ObjectIndex index;
  index.reset(discs, 0.05);
  index.move(10, {0.45, 0.02});
  index.move(11, {0.95, -0.02});
  const auto corridor = geometry::OrientedRect::from_axis({-0.1, 0.0}, {1.1, 0.0}, 0.1);
  std::vector<std::size_t> all;
  index.visit_meeting(corridor, std::nullopt, [&](std::size_t j) {
    all.push_back(j);
    return false;
  });
  ASSERT_EQ(all.size(), 12u);
  EXPECT_EQ(std::find(all.begin(), all.end(), 12u), all.end()) << "the disc beside it is not visited";
  for (std::size_t stop = 1; stop <= all.size(); ++stop) {
    std::vector<std::size_t> seen;
    index.visit_meeting(corridor, std::nullopt, [&](std::size_t j) {
      seen.push_back(j);
      return seen.size() == stop;
    });
    EXPECT_EQ(seen.size(), stop) << "no call after the visitor returned true";
    std::vector<std::size_t> unique = sorted(seen);
    EXPECT_EQ(std::unique(unique.begin(), unique.end()), unique.end()) << "each disc visited once";
    for (const std::size_t j : seen) EXPECT_TRUE(corridor.intersects(index.disc(j)));
  }
  // Nor is the one excepted.
  std::vector<std::size_t> excepting;
  index.visit_meeting(corridor, 10, [&](std::size_t j) {
    excepting.push_back(j);
    return false;
  });
  EXPECT_EQ(excepting.size(), 11u);
  EXPECT_EQ(std::find(excepting.begin(), excepting.end(), 10u), excepting.end());
}

}  // namespace
}  // namespace terraclean::planning
