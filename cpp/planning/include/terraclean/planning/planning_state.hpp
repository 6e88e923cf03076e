#pragma once
/// The state one planning run works on: the territory, the objects still on
/// it where they are now, the robot's position, and the search structures
/// that answer the paper's conditions (a spatial index over the objects and
/// the path finder's grid). Pushes change it: an out or group push removes
/// objects, a relocation moves one.

#include <cstddef>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/planning/kinematic_push.hpp"
#include "terraclean/planning/object_index.hpp"
#include "terraclean/planning/path_finder.hpp"
#include "terraclean/planning/plan.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::planning {

class PlanningState {
 public:
  /// Starts from `objects` on `territory` (objects already fully outside are
  /// left out) and the robot at `robot.pose`. The path finder keeps its grid
  /// from the previous reset where the territory, robot and `resolution`
  /// [m] are the same; its A* runs with `astar_weight`. `territory` must
  /// outlive the state's use of it.
  void reset(const geometry::ConvexRegion& territory, std::span<const scenario::Object> objects,
             const scenario::Robot& robot, double resolution, double astar_weight = 1.0);

  const geometry::ConvexRegion& territory() const { return *territory_; }
  const scenario::Robot& robot() const { return robot_; }
  /// R_MR [m].
  double maneuver_radius() const { return robot_.maneuver_radius; }
  const PushingRobot& pusher() const { return pusher_; }

  /// Objects, alive or not, by their index in the objects given to reset().
  std::size_t size() const { return discs_.size(); }
  const std::string& id(std::size_t i) const { return ids_[i]; }
  /// Object i's circle where it is now [m].
  const Disc& disc(std::size_t i) const { return discs_[i]; }
  bool alive(std::size_t i) const { return index_.alive(i); }
  /// The index of the object with `id`, or size() if there is none.
  std::size_t index_of(const std::string& id) const;
  /// Alive objects, in index order.
  std::vector<std::size_t> alive_objects() const;
  std::size_t alive_count() const;
  /// Alive objects by their distance d_i from the robot, nearest first, ties
  /// in index order (steps 1-2 of Algorithm 3).
  std::vector<std::size_t> by_distance() const;

  /// The robot's position [m].
  const Vec2& position() const { return position_; }
  /// The robot's heading [rad]: its pose's, then each push's direction.
  double heading() const { return heading_; }
  void set_robot(const Vec2& position, double heading) {
    position_ = position;
    heading_ = heading;
  }

  ObjectIndex& index() { return index_; }
  PathFinder& finder() { return finder_; }

  /// Object i left the territory.
  void remove(std::size_t i);
  /// Object i is out of the spatial index only, for a look-ahead: the path
  /// finder's grid still holds it, so paths are not to be asked until
  /// unhide().
  void hide(std::size_t i) { index_.remove(i); }
  void unhide(std::size_t i) { index_.restore(i); }
  /// Object i now lies at `center` [m].
  void move(std::size_t i, const Vec2& center);
  /// Carries out `push` of object i under the kinematic model: its object
  /// (and the carried ones) leave, or a relocated one moves; the robot ends
  /// at robot_final.
  void apply(std::size_t i, const Push& push);

 private:
  const geometry::ConvexRegion* territory_ = nullptr;
  scenario::Robot robot_;
  PushingRobot pusher_;
  std::vector<std::string> ids_;
  std::unordered_map<std::string, std::size_t> by_id_;
  std::vector<Disc> discs_;
  Vec2 position_{0.0, 0.0};
  double heading_ = 0.0;
  ObjectIndex index_;
  PathFinder finder_;
};

}  // namespace terraclean::planning
