// The kinematic push model: where the object and the robot end up. The exit
// distance is checked against a slow bisection written here, on circles and
// random convex polygons, also for directions along an edge or through a
// vertex; a group push carries every object out and no farther than needed;
// a relocation is refused exactly when a disc it ends with leaves the
// territory. Lengths in metres, angles in radians.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "eigen_near.hpp"
#include "random_source.hpp"

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"

namespace terraclean::planning {
namespace {

using geometry::ConvexRegion;

TEST(KinematicPush, ObjectEndsJustOutside) {
  for (const auto& territory : {ConvexRegion::circle({0, 0}, 0.5), ConvexRegion::square({0, 0}, 1.0)}) {
    const Disc can{{0.2, 0.1}, 0.035};
    const Vec2 u = Vec2(1.0, 0.3).normalized();
    const double t = exit_distance(territory, can, u);
    const geometry::Disc moved{can.center + u * t, can.radius};
    EXPECT_TRUE(territory.disc_outside(moved));
    EXPECT_NEAR(territory.signed_distance(moved.center), can.radius, 2 * kPushMargin);
  }
}

TEST(KinematicPush, RobotEndsOnTheAxisInside) {
  const auto territory = ConvexRegion::circle({0, 0}, 0.5);
  const Disc can{{0.3, 0.0}, 0.035};
  const Vec2 u(1.0, 0.0);
  const Vec2 start = start_place(can, u, 0.11);
  const auto result = kinematic_push(territory, can, u, start, {0.0992, 0.075});
  ASSERT_TRUE(result);
  EXPECT_NEAR(result->object_final.x(), 0.535, 1e-5);
  EXPECT_EQ(result->robot_final.y(), 0.0);
  EXPECT_TRUE(territory.contains_disc({result->robot_final, 0.0992}));
  // It backed up until its circle was inside: it touches the boundary.
  EXPECT_NEAR(territory.signed_distance(result->robot_final), -0.0992, 1e-8);
}

TEST(KinematicPush, RobotStaysAtThePushPointWhenItFitsInside) {
  // A robot of no width: no backing up needed, it stops with its nose on
  // the object.
  const auto territory = ConvexRegion::square({0, 0}, 1.0);
  const Disc can{{0.3, 0.0}, 0.035};
  const Vec2 u(1.0, 0.0);
  const auto result = kinematic_push(territory, can, u, start_place(can, u, 0.11), {0.0, 0.075});
  ASSERT_TRUE(result);
  EXPECT_NEAR(result->robot_final.x(), result->object_final.x() - 0.035 - 0.075, 1e-12);
}

TEST(KinematicPush, VeryObliquePushIsInvalid) {
  // Crossing the top edge at 10 degrees, the can's centre must go
  // r / sin(10 deg) = 0.2 m past the line before the can is out: further
  // than the robot's nose and the can's radius reach, so the robot's centre
  // would have to leave the territory.
  const auto territory = ConvexRegion::square({0, 0}, 1.0);
  const Disc can{{0.0, 0.46}, 0.035};
  const Vec2 u = geometry::unit_vector(10.0 * std::numbers::pi / 180.0);
  EXPECT_FALSE(kinematic_push(territory, can, u, start_place(can, u, 0.11), {0.0992, 0.075}));
}

TEST(KinematicPush, AdvanceInsideIsExact) {
  const auto circle = ConvexRegion::circle({0, 0}, 0.5);
  EXPECT_NEAR(advance_inside(circle, {0.0, 0.0}, {1.0, 0.0}, 0.1), 0.4, 1e-15);
  const auto square = ConvexRegion::square({0, 0}, 1.0);
  EXPECT_NEAR(advance_inside(square, {0.0, 0.0}, Vec2(1.0, 1.0).normalized(), 0.1), 0.4 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(advance_inside(square, {0.45, 0.0}, {1.0, 0.0}, 0.1), 0.0);
}

/// The least t >= 0 with signed_distance(c + t u) >= r, by bisection: the
/// signed distance to a convex region is convex along a line, and below r
/// at t = 0 for a centre inside, so it stays >= r once it gets there.
double reference_exit(const ConvexRegion& territory, const Disc& object, const Vec2& u) {
  const auto out = [&](double t) { return territory.signed_distance(object.center + u * t) >= object.radius; };
  double inside = 0.0;
  double outside = 2.0 * territory.extent() + (object.center - territory.center()).norm() + object.radius + 1.0;
  EXPECT_TRUE(out(outside));
  EXPECT_FALSE(out(inside));
  for (int step = 0; step < 300; ++step) {
    const double middle = 0.5 * (inside + outside);
    (out(middle) ? outside : inside) = middle;
  }
  return outside;
}

/// A random centre inside `territory`, at least `depth` [m] inside.
Vec2 random_inside(test::RandomSource& random, const ConvexRegion& territory, double depth) {
  const geometry::Bounds bounds = territory.bounds();
  for (;;) {
    const Vec2 p = random.in_box(bounds.min, bounds.max);
    if (territory.signed_distance(p) < -depth) return p;
  }
}

ConvexRegion random_territory(test::RandomSource& random, int trial) {
  if (trial % 3 == 0) {
    return ConvexRegion::circle(random.in_box(-2.0, 2.0), random.uniform(0.3, 2.0));
  }
  return ConvexRegion::polygon(random.convex_polygon(3 + random.index(9)));
}

Vec2 rotated(const Vec2& v, double angle) {
  return {std::cos(angle) * v.x() - std::sin(angle) * v.y(), std::sin(angle) * v.x() + std::cos(angle) * v.y()};
}

/// Directions worth trying from `c`: random ones, and for a polygon each
/// edge's direction (both senses) and each vertex's, exactly and turned by
/// tiny angles; for a circle the radial and tangent directions.
std::vector<Vec2> directions_from(test::RandomSource& random, const ConvexRegion& territory, const Vec2& c) {
  std::vector<Vec2> out;
  for (int k = 0; k < 4; ++k) out.push_back(random.direction());
  std::vector<Vec2> special;
  if (territory.is_circle()) {
    const Vec2 radial = c - territory.center();
    if (radial.norm() > 1e-9) {
      special.push_back(radial.normalized());
      special.push_back(Vec2(-radial.y(), radial.x()).normalized());
    }
  } else {
    const auto& v = territory.vertices();
    const std::size_t k = random.index(v.size());
    const Vec2 edge = (v[(k + 1) % v.size()] - v[k]).normalized();
    special.push_back(edge);
    special.push_back(-edge);
    special.push_back((v[random.index(v.size())] - c).normalized());
  }
  for (const Vec2& u : special) {
    for (const double turn : {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3, -1e-3}) {
      out.push_back(rotated(u, turn).normalized());
    }
  }
  return out;
}

TEST(KinematicPush, ExitDistanceIsTheLeastTravelThatTakesTheDiscOut) {
  test::RandomSource random(41);
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const ConvexRegion territory = random_territory(random, trial);
    for (int object = 0; object < 4; ++object) {
      const double r = random.uniform(0.001, 0.3) * territory.extent();
      // Centres deep inside, and just inside the boundary.
      const Disc disc{random_inside(random, territory, object == 3 ? 0.0 : 1e-3), r};
      for (const Vec2& u : directions_from(random, territory, disc.center)) {
        const double t = exit_distance(territory, disc, u);
        const double reference = reference_exit(territory, disc, u);
        const std::string where = "trial " + std::to_string(trial) + ", centre (" + std::to_string(disc.center.x()) +
                                  ", " + std::to_string(disc.center.y()) + "), r " + std::to_string(r) + ", u (" +
                                  std::to_string(u.x()) + ", " + std::to_string(u.y()) + ")";
        EXPECT_NEAR(t, reference + kPushMargin, 1e-9) << where;
        EXPECT_TRUE(territory.disc_outside({disc.center + u * t, r})) << where;
        EXPECT_FALSE(territory.disc_outside({disc.center + u * (reference - 1e-7), r})) << where;
        EXPECT_FALSE(territory.disc_outside({disc.center + u * (t - kPushMargin - 1e-7), r}))
            << where << ": slightly less is not outside";
        ++checked;
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(KinematicPush, ExitDistanceFromACircleCentreAndAlongAnEdge) {
  // From the centre of a circle every heading needs R + r.
  const auto circle = ConvexRegion::circle({0.3, -0.2}, 0.5);
  for (int k = 0; k < 16; ++k) {
    const Vec2 u = geometry::unit_vector(2.0 * std::numbers::pi * k / 16.0);
    EXPECT_NEAR(exit_distance(circle, {{0.3, -0.2}, 0.035}, u), 0.535 + kPushMargin, 1e-12);
  }
  // Along the bottom edge of the unit square, 0.01 inside it: out past the
  // right edge, x from 0.1 to 0.5 + r.
  const auto square = ConvexRegion::square({0.0, 0.0}, 1.0);
  EXPECT_NEAR(exit_distance(square, {{0.1, -0.49}, 0.035}, {1.0, 0.0}), 0.435 + kPushMargin, 1e-12);
  // Through the corner (0.5, 0.5) on the diagonal: the disc leaves when its
  // centre is r beyond the corner.
  const Vec2 diagonal = Vec2(1.0, 1.0).normalized();
  EXPECT_NEAR(exit_distance(square, {{0.0, 0.0}, 0.035}, diagonal), 0.5 * std::sqrt(2.0) + 0.035 + kPushMargin,
              1e-12);
}

TEST(KinematicPush, GroupTravelTakesEveryCarriedObjectOutAndNoFarther) {
  test::RandomSource random(42);
  const double maneuver = 0.11;  // R_MR [m]: the front band's half width
  int moved = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const ConvexRegion territory = random_territory(random, trial);
    const Disc object{random_inside(random, territory, 0.05), random.uniform(0.01, 0.06)};
    const Vec2 u = random.direction();
    const Vec2 n(-u.y(), u.x());
    // Up to 4 objects ahead in the band, their centres inside the territory.
    std::vector<Disc> carried;
    const std::size_t count = random.index(5);
    for (int tries = 0; carried.size() < count && tries < 200; ++tries) {
      const double radius = random.uniform(0.01, 0.06);
      const Vec2 c = object.center + u * random.uniform(0.0, 1.0) + n * random.uniform(-1.0, 1.0) * (maneuver - radius);
      if (territory.contains(c) && (c - object.center).dot(u) > 0.0) carried.push_back({c, radius});
    }
    const GroupTravel result = group_travel(territory, object, carried, u);
    ASSERT_EQ(result.carried.size(), carried.size());
    EXPECT_TRUE(territory.disc_outside({object.center + u * result.travel, object.radius})) << "trial " << trial;
    EXPECT_GE(result.travel, exit_distance(territory, object, u) - 1e-12);
    for (std::size_t k = 0; k < carried.size(); ++k) {
      const Vec2 final = result.carried[k];
      EXPECT_EQ(final, carried_final(object, carried[k], u, result.travel)) << "trial " << trial;
      EXPECT_TRUE(territory.disc_outside({final, carried[k].radius})) << "trial " << trial << ", carried " << k;
      // It slides along the axis, forward only; moved, its rear is at the face.
      const Vec2 slide = final - carried[k].center;
      EXPECT_NEAR(slide.dot(n), 0.0, 1e-12);
      EXPECT_GE(slide.dot(u), 0.0);
      if (slide.norm() > 0.0) {
        ++moved;
        EXPECT_NEAR((final - object.center).dot(u) - carried[k].radius, result.travel - object.radius, 1e-12);
      }
    }
    // A little less travel leaves one of them (the pushed one or a carried
    // one) not fully outside.
    const double less = result.travel - kPushMargin - 1e-7;
    bool all_out = territory.disc_outside({object.center + u * less, object.radius});
    for (const Disc& other : carried) {
      all_out = all_out && territory.disc_outside({carried_final(object, other, u, less), other.radius});
    }
    EXPECT_FALSE(all_out) << "trial " << trial << ": the face went farther than needed";
  }
  EXPECT_GT(moved, 200);
}

TEST(KinematicPush, CarriedFinalMovesOnlyWhatTheFaceReaches) {
  const Disc object{{0.0, 0.0}, 0.035};
  const Vec2 u(1.0, 0.0);
  // The face starts at x = 0.035 and ends at travel - 0.035.
  const Disc near{{0.1, 0.02}, 0.03};  // rear at x = 0.07
  EXPECT_EIGEN_NEAR(carried_final(object, near, u, 0.3), Vec2(0.295, 0.02), 1e-15);
  EXPECT_EIGEN_NEAR(carried_final(object, near, u, 0.1), Vec2(0.1, 0.02), 1e-15) << "face at 0.065: not reached";
}

TEST(KinematicPush, RelocationIsRefusedExactlyWhenADiscLeaves) {
  test::RandomSource random(43);
  const PushingRobot robot{0.0992, 0.075};  // body radius and nose [m]
  const double maneuver = 0.11;
  int valid = 0;
  int refused[3] = {0, 0, 0};  // by the first disc that leaves: object, robot, F_MR
  for (int trial = 0; trial < 3000; ++trial) {
    const ConvexRegion territory = trial % 2 == 0 ? ConvexRegion::circle({0.0, 0.0}, 0.5)
                                                  : ConvexRegion::polygon(random.convex_polygon(3 + random.index(6)));
    const double r = random.uniform(0.02, 0.06);
    const Disc object{random_inside(random, territory, r), r};
    const Vec2 u = random.direction();
    const double distance = random.uniform(0.0, 0.8);
    const Vec2 final = object.center + u * distance;
    const Vec2 pushing_at = final - u * (r + robot.nose);
    const Vec2 backed_off = final - u * (r + maneuver);
    // Each disc's margin inside [m]: >= 0 when inside.
    const double margins[3] = {-territory.signed_distance(final) - r,
                               -territory.signed_distance(pushing_at) - robot.body_radius,
                               -territory.signed_distance(backed_off) - maneuver};
    if (std::abs(margins[0]) < 1e-9 || std::abs(margins[1]) < 1e-9 || std::abs(margins[2]) < 1e-9) {
      continue;  // on an outline: either answer is right
    }
    const auto result = relocation_push(territory, object, u, distance, robot, maneuver);
    const bool expected = margins[0] > 0.0 && margins[1] > 0.0 && margins[2] > 0.0;
    ASSERT_EQ(result.has_value(), expected) << "trial " << trial << ", margins " << margins[0] << ", "
                                            << margins[1] << ", " << margins[2];
    if (result) {
      ++valid;
      EXPECT_EIGEN_NEAR(result->object_final, object.center + u * distance, 1e-15);
      EXPECT_EIGEN_NEAR(result->robot_final, result->object_final - u * (r + maneuver), 1e-15);
      EXPECT_TRUE(territory.contains_disc({result->robot_final, maneuver}));
      EXPECT_TRUE(territory.contains_disc({result->object_final, r}));
    } else {
      ++refused[margins[0] < 0.0 ? 0 : margins[1] < 0.0 ? 1 : 2];
    }
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(refused[0], 100) << "refused for the object's final disc";
  EXPECT_GT(refused[1], 20) << "refused for the robot's circle at the end of the push";
  EXPECT_GT(refused[2], 20) << "refused for F_MR at robot_final";
}

}  // namespace
}  // namespace terraclean::planning
