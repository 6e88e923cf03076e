// The tracker: stable ids while objects move, objects hidden under the robot
// carried along with it, the robot's stale pose and its loss; and the
// detections JSON it feeds.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "terraclean/vision/detections_json.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::vision {
namespace {

FrameDetections frame_with(std::vector<ObjectBlob> objects, std::optional<scenario::Pose> robot) {
  FrameDetections frame;
  frame.territory = geometry::ConvexRegion::circle({0.0, 0.0}, 0.5);
  frame.objects = std::move(objects);
  frame.robot = robot;
  return frame;
}

ObjectBlob blob(double x, double y) { return {{x, y}, 0.035, true}; }

const TrackedObject* find(const Detections& detections, const std::string& id) {
  for (const TrackedObject& object : detections.objects) {
    if (object.id == id) return &object;
  }
  return nullptr;
}

TEST(VisionTracker, KeepsIdsWhileObjectsMoveAndSwapOrder) {
  Tracker tracker;
  const scenario::Pose far_robot{{-0.4, -0.4}, 0.0};
  tracker.update(frame_with({blob(0.1, 0.1), blob(0.3, 0.0), blob(-0.2, 0.2)}, far_robot));
  ASSERT_EQ(tracker.current().objects.size(), 3U);
  for (int step = 1; step <= 10; ++step) {
    const double d = 0.01 * step;
    // The detector's order is arbitrary: give them reversed on odd frames.
    std::vector<ObjectBlob> seen{blob(0.1 + d, 0.1), blob(0.3, d), blob(-0.2 - d, 0.2 - d)};
    if (step % 2 == 1) std::reverse(seen.begin(), seen.end());
    const Detections& now = tracker.update(frame_with(seen, far_robot));
    ASSERT_EQ(now.objects.size(), 3U);
    EXPECT_NEAR(find(now, "t1")->position.x(), 0.1 + d, 1e-12);
    EXPECT_NEAR(find(now, "t2")->position.y(), d, 1e-12);
    EXPECT_NEAR(find(now, "t3")->position.x(), -0.2 - d, 1e-12);
  }
  // A new object gets a new id; a vanished one is dropped after max_unseen.
  const Detections& now = tracker.update(frame_with({blob(0.2, 0.1), blob(0.3, 0.1), blob(0.0, -0.3)}, far_robot));
  EXPECT_NE(find(now, "t4"), nullptr);
  TrackerConfig config;
  for (int i = 0; i < config.max_unseen; ++i) tracker.update(frame_with({blob(0.2, 0.1), blob(0.3, 0.1)}, far_robot));
  EXPECT_NE(find(tracker.current(), "t4"), nullptr) << "survives max_unseen frames";
  EXPECT_EQ(find(tracker.current(), "t4")->unseen, config.max_unseen);
  tracker.update(frame_with({blob(0.2, 0.1), blob(0.3, 0.1)}, far_robot));
  EXPECT_EQ(find(tracker.current(), "t4"), nullptr);
  EXPECT_EQ(find(tracker.current(), "t3"), nullptr);
}

TEST(VisionTracker, AnObjectHiddenUnderTheRobotMovesWithItAndKeepsItsId) {
  Tracker tracker;
  const TrackerConfig config;
  // The object's centre under the robot's body (front edge 0.075 m ahead).
  scenario::Pose robot{{0.0, 0.0}, 0.0};
  tracker.update(frame_with({blob(0.06, 0.0), blob(-0.3, 0.3)}, robot));
  ASSERT_EQ(tracker.current().objects.size(), 2U);
  // The robot drives forward and turns; the object is no longer seen.
  for (int step = 1; step <= 20; ++step) {
    robot = {{0.01 * step, 0.0}, 0.02 * step};
    tracker.update(frame_with({blob(-0.3, 0.3)}, robot));
  }
  const TrackedObject* hidden = find(tracker.current(), "t1");
  ASSERT_NE(hidden, nullptr) << "a hidden track is kept beyond max_unseen";
  EXPECT_TRUE(hidden->hidden);
  EXPECT_EQ(hidden->unseen, 20);
  // Carried rigidly: 0.06 m ahead of the robot's centre along its heading.
  const Vec2 expected = robot.position + 0.06 * geometry::unit_vector(robot.heading);
  EXPECT_NEAR((hidden->position - expected).norm(), 0.0, 1e-9);
  // It reappears where predicted: same id, visible again.
  const Detections& now = tracker.update(frame_with({blob(expected.x() + 0.01, expected.y()), blob(-0.3, 0.3)}, robot));
  ASSERT_EQ(now.objects.size(), 2U);
  EXPECT_FALSE(find(now, "t1")->hidden);
  EXPECT_EQ(find(now, "t1")->unseen, 0);
  EXPECT_NEAR(find(now, "t1")->position.x(), expected.x() + 0.01, 1e-12);
  // Hidden for longer than max_hidden frames, it is dropped.
  for (int step = 0; step <= config.max_hidden; ++step) tracker.update(frame_with({blob(-0.3, 0.3)}, robot));
  EXPECT_EQ(find(tracker.current(), "t1"), nullptr) << "no track outlives max_hidden frames unseen";
}

TEST(VisionTracker, AMissedObjectBesideTheRobotIsNoGhost) {
  // A can just ahead of the bumper that is no longer seen (pushed out, or
  // merged into another blob) is not carried along in front of the robot:
  // it is dropped after max_unseen frames, where it was.
  Tracker tracker;
  const TrackerConfig config;
  scenario::Pose robot{{0.0, 0.0}, 0.0};
  tracker.update(frame_with({blob(0.11, 0.0), blob(-0.3, 0.3)}, robot));
  for (int step = 1; step <= config.max_unseen; ++step) {
    robot = {{-0.01 * step, 0.0}, 0.0};  // backing off after the push
    const Detections& now = tracker.update(frame_with({blob(-0.3, 0.3)}, robot));
    const TrackedObject* missed = find(now, "t1");
    ASSERT_NE(missed, nullptr) << "kept for max_unseen frames";
    EXPECT_FALSE(missed->hidden);
    EXPECT_EQ(missed->position, Vec2(0.11, 0.0)) << "where it was last seen, not moved with the robot";
  }
  robot = {{-0.01 * (config.max_unseen + 1), 0.0}, 0.0};
  EXPECT_EQ(find(tracker.update(frame_with({blob(-0.3, 0.3)}, robot)), "t1"), nullptr);
}

TEST(VisionTracker, CountsTheFramesATrackWasSeenIn) {
  Tracker tracker;
  for (int frame = 1; frame <= 4; ++frame) {
    const Detections& now = tracker.update(frame_with({blob(0.2, 0.1)}, scenario::Pose{{-0.3, 0.0}, 0.0}));
    EXPECT_EQ(find(now, "t1")->seen, frame);
  }
}

TEST(VisionTracker, KeepsAStalePoseAndLosesTheRobotAfterThreeFrames) {
  Tracker tracker;
  EXPECT_TRUE(tracker.current().robot_lost) << "unknown before the first marker";
  const scenario::Pose pose{{0.1, 0.2}, 0.5};
  const Detections& seen = tracker.update(frame_with({}, pose));
  ASSERT_TRUE(seen.robot.has_value());
  EXPECT_FALSE(seen.robot->stale);
  EXPECT_EQ(seen.robot->age, 0);
  EXPECT_FALSE(seen.robot_lost);
  for (int missed = 1; missed <= 4; ++missed) {
    const Detections& now = tracker.update(frame_with({}, std::nullopt));
    ASSERT_TRUE(now.robot.has_value());
    EXPECT_TRUE(now.robot->stale);
    EXPECT_EQ(now.robot->age, missed);
    EXPECT_EQ(now.robot->pose.position, pose.position);
    EXPECT_EQ(now.robot_lost, missed >= 3) << "after " << missed << " frames";
  }
  const Detections& back = tracker.update(frame_with({}, pose));
  EXPECT_FALSE(back.robot->stale);
  EXPECT_FALSE(back.robot_lost);
}

TEST(VisionTracker, KeepsTheTerritoryWhenAFrameHasNone) {
  Tracker tracker;
  tracker.update(frame_with({}, std::nullopt));
  FrameDetections empty;
  const Detections& now = tracker.update(empty);
  ASSERT_TRUE(now.territory.has_value());
  EXPECT_DOUBLE_EQ(now.territory->radius(), 0.5);
}

TEST(VisionDetectionsJson, WritesTheDocumentedLayout) {
  Tracker tracker;
  tracker.update(frame_with({blob(0.21, -0.08), {{0.6, 0.0}, 0.035, false}}, scenario::Pose{{0.02, 0.01}, 1.57}));
  const nlohmann::ordered_json json = detections_to_json(tracker.current());
  EXPECT_EQ(json.dump(),
            R"({"format":"terraclean-detections","version":1,"territory":{"circle":{"center":[0.0,0.0],"radius":0.5}},)"
            R"("objects":[{"id":"t1","position":[0.21,-0.08],"radius":0.035,"inside":true},)"
            R"({"id":"t2","position":[0.6,0.0],"radius":0.035,"inside":false}],)"
            R"("robot":{"pose":[0.02,0.01,1.57],"stale":false,"age":0},"robot_lost":false})");
  EXPECT_EQ(dump_detections_line(tracker.current()), json.dump());

  Detections polygon;
  polygon.territory = geometry::ConvexRegion::square({0.0, 0.0}, 1.0);
  const nlohmann::ordered_json square = detections_to_json(polygon);
  EXPECT_EQ(square["territory"]["polygon"].size(), 4U);
  EXPECT_TRUE(square["robot"].is_null());
  EXPECT_FALSE(square["robot_lost"].get<bool>());
  EXPECT_TRUE(detections_to_json(Detections{})["territory"].is_null());

  Detections broken;
  broken.objects.push_back({"t1", {std::nan(""), 0.0}, 0.03, true, 0, false});
  EXPECT_THROW(detections_to_json(broken), std::domain_error);
}

}  // namespace
}  // namespace terraclean::vision
