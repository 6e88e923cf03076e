#include "terraclean/behavior/push_skill.hpp"

#include <algorithm>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/sweep.hpp"

namespace terraclean::behavior {

namespace {

const scenario::Object* find_object(const WorldView& view, const std::string& id) {
  for (const auto* list : {&view.objects, &view.gone}) {
    for (const auto& object : *list) {
      if (object.id == id) {
        return &object;
      }
    }
  }
  return nullptr;
}

bool on_territory(const WorldView& view, const std::string& id) {
  return std::any_of(view.objects.begin(), view.objects.end(), [&](const auto& o) { return o.id == id; });
}

}  // namespace

std::string_view to_string(SkillStatus status) {
  switch (status) {
    case SkillStatus::running:
      return "running";
    case SkillStatus::succeeded:
      return "succeeded";
    case SkillStatus::objects_moved:
      return "objects_moved";
    case SkillStatus::approach_timeout:
      return "approach_timeout";
    case SkillStatus::push_failed:
      return "push_failed";
  }
  return "unknown";
}

std::string_view PushSkill::phase_name() const {
  switch (phase_) {
    case Phase::approach:
      return "approach";
    case Phase::position:
      return "position";
    case Phase::push:
      return "push";
  }
  return "push";
}

PushSkill::PushSkill(const scenario::Robot& robot, const PushSkillConfig& config)
    : robot_(robot), config_(config), follower_(config.control, robot), positioner_(config.control, robot) {}

void PushSkill::start(const planning::Push& push, const WorldView& view, bool contact) {
  push_ = push;
  contact_ = contact;
  started_at_.clear();
  for (const auto& object : view.objects) {
    started_at_[object.id] = object.position;
  }
  follower_.start(push_.path);
  pusher_.reset();
  phase_ = Phase::approach;
  status_ = SkillStatus::running;
  phase_began_ = view.time;
}

bool PushSkill::moved_since_start(const WorldView& view) const {
  const double body = robot_.circumradius();
  return std::any_of(view.objects.begin(), view.objects.end(), [&](const scenario::Object& object) {
    const auto it = started_at_.find(object.id);
    if (it == started_at_.end()) {
      // Seen since the skill began (perception found it late): in the way
      // of the path, it ends the skill too.
      for (std::size_t k = 0; k + 1 < push_.path.size(); ++k) {
        if (geometry::distance_to_segment(object.position, push_.path[k], push_.path[k + 1]) <
            object.radius + body) {
          return true;
        }
      }
      return false;
    }
    return (object.position - it->second).norm() > config_.moved_tolerance;
  });
}

std::optional<control::WheelSpeeds> PushSkill::update(const WorldView& view) {
  if (status_ != SkillStatus::running) {
    return std::nullopt;
  }
  if (phase_ == Phase::approach || phase_ == Phase::position) {
    if (!contact_ && moved_since_start(view)) {
      status_ = SkillStatus::objects_moved;
      return std::nullopt;
    }
    if (view.time - phase_began_ > config_.time_limit) {
      status_ = SkillStatus::approach_timeout;
      return std::nullopt;
    }
    if (phase_ == Phase::approach) {
      const control::WheelSpeeds wheels = follower_.update(view.robot);
      if (follower_.done()) {
        positioner_.start(push_.direction);
        phase_ = Phase::position;
      }
      return wheels;
    }
    const control::WheelSpeeds wheels = positioner_.update(view.robot);
    if (positioner_.done()) {
      const scenario::Object* target = find_object(view, push_.object);
      if (target == nullptr || !on_territory(view, push_.object)) {
        // It went (a contact push's approach, or perception lost it): plan again.
        status_ = SkillStatus::objects_moved;
        return std::nullopt;
      }
      const Vec2 u = geometry::unit_vector(push_.direction);
      const Vec2 origin = target->position;
      const double pushed_to = (push_.object_final - origin).dot(u) - target->radius - 0.5 * robot_.footprint.length;
      // Back up at least as far as the plan's robot_final, so that the
      // robot's circle is inside again for the next path.
      control::ControllerConfig config = config_.control;
      config.back_off_distance =
          std::max(config.back_off_distance, pushed_to - (push_.robot_final - origin).dot(u) + 0.01);
      pusher_.emplace(config, robot_);
      pusher_->start({origin, u, target->radius, pushed_to, push_.kind == planning::PushKind::relocate});
      phase_ = Phase::push;
      phase_began_ = view.time;
    }
    return wheels;
  }
  const scenario::Object* target = find_object(view, push_.object);
  if (target == nullptr) {
    status_ = SkillStatus::push_failed;  // perception lost the object being pushed
    return std::nullopt;
  }
  const control::WheelSpeeds wheels = pusher_->update(view.robot, target->position);
  // A push that takes this long is stuck (the robot blocked): a failure.
  if (pusher_->finished() || view.time - phase_began_ > config_.time_limit) {
    const bool on = on_territory(view, push_.object);
    if (push_.kind == planning::PushKind::relocate) {
      const bool placed = on && (target->position - push_.object_final).norm() <= config_.relocate_tolerance;
      status_ = placed ? SkillStatus::succeeded : SkillStatus::push_failed;
    } else {
      status_ = on ? SkillStatus::push_failed : SkillStatus::succeeded;
    }
    return std::nullopt;
  }
  return wheels;
}

}  // namespace terraclean::behavior
