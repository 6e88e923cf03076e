#pragma once
/// Gives objects stable ids across frames, and keeps the robot's last pose
/// when its marker is not seen (docs/formats.md, "Detections").

#include <optional>
#include <string>
#include <vector>

#include "terraclean/vision/detector.hpp"

namespace terraclean::vision {

/// How long a track lives without being seen. A track the robot's body
/// covers (its centre within the footprint grown by hidden_margin) is
/// hidden: it moves with the robot, since the robot is all that can have
/// moved it, for up to max_hidden frames. Any other track missed in a frame
/// is unconfirmed: kept where it was for up to max_unseen frames (a blob
/// lost to noise), then dropped. So nothing not seen outlives max_hidden
/// frames (at the camera's 30 to 60 frames a second, 1 to 2 s) as an
/// obstacle, and a can that left the view, or merged with another, is gone
/// after max_unseen frames.
struct TrackerConfig {
  double gate = 0.05;               ///< Largest move between frames still associated [m].
  int max_unseen = 4;               ///< Frames an unconfirmed track survives unseen.
  int max_hidden = 60;              ///< Frames a track hidden under the robot survives unseen.
  int robot_lost_after = 3;         ///< After this many frames in a row without a marker the robot counts as lost.
  scenario::Footprint robot_footprint;
  double hidden_margin = 0.01;      ///< A missed track whose centre is within the body grown by this is hidden under it [m].
};

struct TrackedObject {
  std::string id;            ///< "t1", "t2", ... in order of first sight; never reused.
  Vec2 position{0.0, 0.0};   ///< [m].
  double radius = 0.0;       ///< [m].
  bool inside = true;        ///< False once fully outside.
  int unseen = 0;            ///< Frames since last seen (0: seen in this frame).
  bool hidden = false;       ///< Not seen, and predicted to move with the robot.
  int seen = 0;              ///< Frames it was seen in.
};

struct TrackedRobot {
  scenario::Pose pose;
  bool stale = false;  ///< Not seen in this frame: the last pose.
  int age = 0;         ///< Frames since the marker was last seen.
};

/// The detections JSON of one frame, ids and staleness included.
struct Detections {
  std::optional<geometry::ConvexRegion> territory;
  std::vector<TrackedObject> objects;
  std::optional<TrackedRobot> robot;  ///< nullopt until a marker is first seen.
  bool robot_lost = false;            ///< No marker in the last robot_lost_after frames (or ever): stop the robot.
};

class Tracker {
 public:
  /// Before the first frame the robot is unknown and counts as lost.
  explicit Tracker(TrackerConfig config = {});
  /// Folds in one frame's detections.
  const Detections& update(const FrameDetections& frame);
  const Detections& current() const { return current_; }

 private:
  TrackerConfig config_;
  Detections current_;
  int next_id_ = 1;
  int frames_without_marker_ = 0;  ///< Frames in a row without a marker.
};

}  // namespace terraclean::vision
