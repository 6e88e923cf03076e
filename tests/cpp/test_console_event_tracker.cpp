// Events derived from successive snapshots.

#include <gtest/gtest.h>

#include "terraclean/console/event_tracker.hpp"

namespace terraclean::console {
namespace {

std::vector<std::string> kinds(const std::vector<ConsoleEvent>& events) {
  std::vector<std::string> result;
  for (const auto& event : events) result.push_back(event.kind);
  return result;
}

TEST(EventTracker, ReportsPushesReplansLossAndOperator) {
  EventTracker tracker;
  Snapshot snapshot;
  snapshot.objects_left = 2;
  EXPECT_TRUE(tracker.update(snapshot).empty());

  planning::Push push;
  push.object = "can1";
  snapshot.push = push;
  snapshot.elapsed = 1.0;
  EXPECT_EQ(kinds(tracker.update(snapshot)), std::vector<std::string>{"push_started"});
  EXPECT_TRUE(tracker.update(snapshot).empty());  // nothing changed

  snapshot.push.reset();
  snapshot.pushes_succeeded = 1;
  snapshot.objects_left = 1;
  const auto finished = tracker.update(snapshot);
  ASSERT_EQ(kinds(finished), std::vector<std::string>{"push_finished"});
  EXPECT_NE(finished[0].text.find("can1"), std::string::npos) << finished[0].text;
  EXPECT_NE(finished[0].text.find("1 objects left"), std::string::npos) << finished[0].text;

  snapshot.replans = 1;
  snapshot.reason = "push of can2: objects_moved";
  const auto replanned = tracker.update(snapshot);
  ASSERT_EQ(kinds(replanned), std::vector<std::string>{"replan"});
  EXPECT_NE(replanned[0].text.find("objects_moved"), std::string::npos);

  snapshot.robot_lost = true;
  EXPECT_EQ(kinds(tracker.update(snapshot)), std::vector<std::string>{"robot_lost"});
  snapshot.robot_lost = false;
  EXPECT_EQ(kinds(tracker.update(snapshot)), std::vector<std::string>{"robot_found"});

  snapshot.mode = RunMode::paused;
  EXPECT_EQ(kinds(tracker.update(snapshot)), std::vector<std::string>{"operator"});
  snapshot.mode = RunMode::stopped;
  snapshot.stop_acknowledged = true;
  const auto stopped = tracker.update(snapshot);
  ASSERT_EQ(kinds(stopped), std::vector<std::string>{"operator"});
  EXPECT_NE(stopped[0].text.find("acknowledged"), std::string::npos);
}

TEST(EventTracker, LinkWarningsAtMostOnceASecond) {
  EventTracker tracker;
  Snapshot snapshot;
  snapshot.link = LinkStatus{};
  tracker.update(snapshot);
  int warnings = 0;
  for (int i = 1; i <= 60; ++i) {  // one bad CRC every 1/30 s for 2 s
    snapshot.elapsed = i / 30.0;
    snapshot.link->bad_crc = static_cast<std::uint64_t>(i);
    for (const auto& event : tracker.update(snapshot)) warnings += event.kind == "warning" ? 1 : 0;
  }
  EXPECT_GE(warnings, 1);
  EXPECT_LE(warnings, 3);
}

}  // namespace
}  // namespace terraclean::console
