// The spatial index agrees with testing every object.

#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace terraclean::planning
