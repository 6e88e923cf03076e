#include "terraclean/planning/planning_state.hpp"

#include <algorithm>
#include <utility>

namespace terraclean::planning {

void PlanningState::reset(const geometry::ConvexRegion& territory, std::span<const scenario::Object> objects,
                          const scenario::Robot& robot, double resolution, double astar_weight) {
  territory_ = &territory;
  robot_ = robot;
  position_ = robot.pose.position;
  heading_ = robot.pose.heading;
  pusher_ = {robot.circumradius(), 0.5 * robot.footprint.length, 0.5 * robot.footprint.width};
  ids_.clear();
  by_id_.clear();
  discs_.clear();
  double largest = 0.0;
  for (const auto& object : objects) {
    by_id_.emplace(object.id, ids_.size());
    ids_.push_back(object.id);
    discs_.push_back(object.disc());
    largest = std::max(largest, object.radius);
  }
  index_.reset(discs_, 2.0 * (robot.maneuver_radius + largest));
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    if (territory.disc_outside(discs_[i])) {
      index_.remove(i);  // already cleared
    }
  }
  finder_.reset(territory, robot.circumradius(), resolution, astar_weight);
}

std::size_t PlanningState::index_of(const std::string& id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? discs_.size() : it->second;
}

std::vector<std::size_t> PlanningState::alive_objects() const {
  std::vector<std::size_t> alive;
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    if (index_.alive(i)) {
      alive.push_back(i);
    }
  }
  return alive;
}

std::size_t PlanningState::alive_count() const {
  std::size_t count = 0;
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    count += index_.alive(i) ? 1 : 0;
  }
  return count;
}

std::vector<std::size_t> PlanningState::by_distance() const {
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    if (index_.alive(i)) {
      by_distance.emplace_back((discs_[i].center - position_).squaredNorm(), i);
    }
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<std::size_t> order;
  order.reserve(by_distance.size());
  for (const auto& entry : by_distance) {
    order.push_back(entry.second);
  }
  return order;
}

void PlanningState::remove(std::size_t i) {
  index_.remove(i);
  finder_.object_removed(discs_[i]);
}

void PlanningState::move(std::size_t i, const Vec2& center) {
  const Disc from = discs_[i];
  discs_[i].center = center;
  index_.move(i, center);
  finder_.object_moved(from, discs_[i]);
}

void PlanningState::apply(std::size_t i, const Push& push) {
  if (push.kind == PushKind::relocate) {
    move(i, push.object_final);
  } else {
    remove(i);
    for (const std::string& carried : push.carried) {
      const std::size_t j = index_of(carried);
      if (j < discs_.size() && index_.alive(j)) {
        remove(j);
      }
    }
  }
  position_ = push.robot_final;
  heading_ = push.direction;
}

}  // namespace terraclean::planning
