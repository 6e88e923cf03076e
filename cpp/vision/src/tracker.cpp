// The tracker: stable object ids by greedy nearest association, objects
// hidden under the robot carried along with it for a while, others missed
// kept briefly, and the robot's last pose kept when its marker is missed
// (docs/formats.md, "Detections").

#include "terraclean/vision/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "terraclean/geometry/oriented_rect.hpp"

namespace terraclean::vision {
namespace {

/// Where a point fixed to the robot at `from` is when the robot is at `to` [m].
Vec2 carried(const Vec2& p, const scenario::Pose& from, const scenario::Pose& to) {
  const double turn = to.heading - from.heading;
  const double c = std::cos(turn);
  const double s = std::sin(turn);
  const Vec2 d = p - from.position;
  return to.position + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
}

}  // namespace

Tracker::Tracker(TrackerConfig config) : config_(config) { current_.robot_lost = true; }

const Detections& Tracker::update(const FrameDetections& frame) {
  if (frame.territory) current_.territory = frame.territory;

  // The robot: this frame's marker pose, or the last one, aged.
  std::optional<scenario::Pose> previous_pose;
  if (current_.robot) previous_pose = current_.robot->pose;
  if (frame.robot) {
    current_.robot = TrackedRobot{*frame.robot, false, 0};
    frames_without_marker_ = 0;
  } else {
    ++frames_without_marker_;
    if (current_.robot) {
      current_.robot->stale = true;
      ++current_.robot->age;
    }
  }
  current_.robot_lost = !current_.robot || frames_without_marker_ >= config_.robot_lost_after;

  // Objects hidden under the robot moved with it.
  std::vector<TrackedObject>& tracks = current_.objects;
  if (frame.robot && previous_pose) {
    for (TrackedObject& track : tracks) {
      if (track.hidden) track.position = carried(track.position, *previous_pose, *frame.robot);
    }
  }

  // Greedy nearest association within the gate.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    for (std::size_t d = 0; d < frame.objects.size(); ++d) {
      const double distance = (tracks[t].position - frame.objects[d].position).norm();
      if (distance <= config_.gate) pairs.emplace_back(distance, t, d);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> track_matched(tracks.size(), false);
  std::vector<bool> detection_matched(frame.objects.size(), false);
  for (const auto& [distance, t, d] : pairs) {
    if (track_matched[t] || detection_matched[d]) continue;
    track_matched[t] = true;
    detection_matched[d] = true;
    const ObjectBlob& blob = frame.objects[d];
    tracks[t].position = blob.position;
    tracks[t].radius = blob.radius;
    tracks[t].inside = blob.inside;
    tracks[t].unseen = 0;
    tracks[t].hidden = false;
    ++tracks[t].seen;
  }

  // Missed tracks: hidden while the robot's body covers them (carried with
  // it) up to max_hidden frames; else unconfirmed, kept in place up to
  // max_unseen frames.
  std::vector<TrackedObject> kept;
  kept.reserve(tracks.size() + frame.objects.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    TrackedObject& track = tracks[t];
    if (!track_matched[t]) {
      ++track.unseen;
      const bool carried_already = track.hidden;  // moved with the robot above
      track.hidden = false;
      if (current_.robot) {
        Vec2 predicted = track.position;
        if (!carried_already && frame.robot && previous_pose) {
          predicted = carried(predicted, *previous_pose, *frame.robot);
        }
        const geometry::OrientedRect body(current_.robot->pose.position, config_.robot_footprint.length,
                                          config_.robot_footprint.width, current_.robot->pose.heading);
        if (body.distance_to(predicted) <= config_.hidden_margin) {
          track.hidden = true;
          track.position = predicted;
        }
      }
      if (current_.territory) track.inside = current_.territory->signed_distance(track.position) < track.radius;
      if (track.unseen > (track.hidden ? config_.max_hidden : config_.max_unseen)) continue;
    }
    kept.push_back(std::move(track));
  }
  for (std::size_t d = 0; d < frame.objects.size(); ++d) {
    if (detection_matched[d]) continue;
    const ObjectBlob& blob = frame.objects[d];
    kept.push_back(
        TrackedObject{"t" + std::to_string(next_id_++), blob.position, blob.radius, blob.inside, 0, false, 1});
  }
  tracks = std::move(kept);
  return current_;
}

}  // namespace terraclean::vision
