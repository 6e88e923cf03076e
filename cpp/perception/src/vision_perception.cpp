#include "terraclean/perception/vision_perception.hpp"

#include "terraclean/geometry/separation.hpp"

namespace terraclean::perception {

namespace {

/// Frames a new track must be seen in before perception is sure of it.
constexpr int kConfirmedAfter = 3;

}  // namespace

double can_radius(const scenario::Scenario& scenario) {
  if (scenario.objects.empty()) {
    return 0.0;
  }
  const double radius = scenario.objects.front().radius;
  for (const scenario::Object& object : scenario.objects) {
    if (object.shape != scenario::ObjectShape::circle || object.radius != radius) {
      return 0.0;
    }
  }
  return radius;
}

vision::DetectorConfig detector_config(const scenario::Robot& robot, double line_width, double marker_height) {
  vision::DetectorConfig config;
  config.line_width = line_width;
  config.marker_height = marker_height;
  config.marker_size = robot.marker_size;
  config.robot_footprint = robot.footprint;
  return config;
}

vision::TrackerConfig tracker_config(const scenario::Robot& robot) {
  vision::TrackerConfig config;
  config.robot_footprint = robot.footprint;
  return config;
}

VisionPerception::VisionPerception(const scenario::Scenario& scenario, vision::FrameSource& camera,
                                   vision::Calibration calibration, FrameObserver observer, double marker_height)
    : scenario_(scenario),
      camera_(camera),
      detector_(std::move(calibration),
                [&] {
                  vision::DetectorConfig config = detector_config(scenario.robot, scenario.line_width, marker_height);
                  config.can_radius = can_radius(scenario);
                  return config;
                }()),
      tracker_(tracker_config(scenario.robot)),
      observer_(std::move(observer)) {}

behavior::WorldView VisionPerception::observe() {
  behavior::WorldView view;
  std::optional<vision::Frame> frame = camera_lost_ ? std::nullopt : camera_.next();
  if (frame && last_index_ && frame->index == *last_index_) {
    // No new frame since the last look: the view stays what it was.
  } else if (frame) {
    last_index_ = frame->index;
    frame_ = detector_.detect(frame->image);
    tracker_.update(frame_);
    last_time_ = frame->time;
    if (observer_) {
      observer_(*frame, tracker_.current());
    }
  } else {
    camera_lost_ = true;
  }
  const vision::Detections& seen = tracker_.current();
  view.time = last_time_;
  view.robot = seen.robot ? seen.robot->pose : scenario_.robot.pose;
  view.robot_lost = camera_lost_ || !seen.robot || seen.robot_lost;
  for (const vision::TrackedObject& tracked : seen.objects) {
    scenario::Object object;
    object.id = tracked.id;
    object.position = tracked.position;
    object.radius = tracked.radius;
    (tracked.inside ? view.objects : view.gone).push_back(object);
    view.settling = view.settling || (tracked.inside && (tracked.unseen > 0 || tracked.seen < kConfirmedAfter));
  }
  scenario::Robot robot = scenario_.robot;
  robot.pose = view.robot;
  if (!view.robot_lost && geometry::rect_outside(scenario_.territory, robot.body())) {
    if (outside_since_ < 0.0) {
      outside_since_ = view.time;
    }
    view.outside_for = view.time - outside_since_;
  } else if (!view.robot_lost) {
    outside_since_ = -1.0;
  }
  return view;
}

}  // namespace terraclean::perception
