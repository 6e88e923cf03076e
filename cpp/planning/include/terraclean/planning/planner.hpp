#pragma once
/// The primitive behaviour model (PAPER.md, Algorithms 1-3) as a planner over
/// the kinematic push model: choose the next object, its corridor, start
/// place and path, and, for a whole scenario, push after push until the
/// territory is clear or nothing more can be pushed.

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/planning/plan.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::planning {

/// Which object is pushed next, among those that can be pushed.
enum class ObjectOrder {
  nearest,  ///< The paper's rule: the nearest object (to the robot's centre) that can be pushed.
  cost,     ///< The cheapest: least path length to its start place plus push (corridor) length.
};

/// Planner settings. The defaults are those of `terraclean plan`.
struct PlannerConfig {
  /// Which of the paper's algorithms to run.
  Algorithm algorithm = Algorithm::primitive;
  /// Step of the rotating corridor search [rad], in (0, pi]. Default 5 deg.
  double angle_step = 5.0 * std::numbers::pi / 180.0;
  /// A* cell size [m]; 0 picks default_grid_resolution().
  double grid_resolution = 0.0;
  /// The order objects are chosen in. With `cost`, every object is
  /// searched at each decision, not only up to the first that can be pushed.
  ObjectOrder order = ObjectOrder::nearest;
  /// Algorithms 1 and 2 check their precondition and throw
  /// PreconditionError; false runs their search without it (a policy
  /// variant: T_min only, whatever the layout).
  bool check_preconditions = true;
};

/// The default A* cell size [m]: 1 cm, or the territory's scale (the larger
/// side of its bounding box) / 200, whichever is finer; but never finer than
/// the scale / 4000, so that the grid keeps within 4000 cells a side. So a
/// 1 m ring gets 5 mm cells, a 10 m field 1 cm cells, and a 100 m field
/// 2.5 cm cells.
double default_grid_resolution(const geometry::ConvexRegion& territory);

/// The state the planner sees: the territory and the objects on it. Objects
/// whose circle already lies fully outside are ignored.
struct World {
  const geometry::ConvexRegion& territory;
  std::span<const scenario::Object> objects;
};

/// One decision of Algorithm 3 (or 1, 2): the push to make now, or why no
/// object can be pushed.
struct Decision {
  std::optional<Push> push;            ///< The push, if some object meets Conditions 1-3.
  std::size_t object_index = 0;        ///< Index in World::objects of the pushed object.
  std::vector<Remaining> failures;     ///< Objects examined and rejected, nearest first, with reasons.
  std::size_t candidates = 0;          ///< Corridor directions examined.
  std::size_t astar_expansions = 0;    ///< A* cells expanded.
};

/// One candidate push: object `object_index` of World::objects along its
/// minimal corridor T_min turned by `rotation` [rad, counter-clockwise].
struct Candidate {
  std::size_t object_index = 0;
  double rotation = 0.0;
};

/// What a candidate came to: the push when Conditions 1-3 hold, otherwise
/// the first condition that failed (no_clear_corridor for an object already
/// outside the territory).
struct CandidateResult {
  std::optional<Push> push;
  FailureReason failure = FailureReason::no_clear_corridor;
};

/// Thrown by Algorithms 1 and 2 when their precondition does not hold.
class PreconditionError : public std::runtime_error {
 public:
  /// `precondition`: "one_object", "clear_minimal_corridors" or "spacing".
  PreconditionError(std::string precondition, const std::string& detail);
  const std::string& precondition() const { return precondition_; }

 private:
  std::string precondition_;
};

/// Asked before each object is examined; returning true ends planning with
/// Outcome::cancelled.
using StopRequest = std::function<bool()>;

/// A StopRequest that fires once `budget` has passed from now.
StopRequest stop_after(std::chrono::steady_clock::duration budget);

/// The planner. It keeps its buffers (spatial index, occupancy grid, A*)
/// between calls, so repeated planning allocates little. Not thread-safe:
/// use one planner per thread.
class Planner {
 public:
  /// Throws std::invalid_argument naming the setting if `config` is out of range.
  explicit Planner(PlannerConfig config = {});
  ~Planner();
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  const PlannerConfig& config() const { return config_; }

  /// The next push for a robot at `robot.pose` in `world` (step 1 to 12 of
  /// Algorithm 3, once). Throws PreconditionError for Algorithms 1 and 2.
  Decision next_push(const World& world, const scenario::Robot& robot);

  /// Checks each candidate for a robot at `robot.pose` in `world`, as the
  /// rotating search would (whatever the algorithm), sharing one occupancy
  /// grid between them. Throws std::out_of_range for an object index
  /// outside World::objects.
  std::vector<CandidateResult> examine(const World& world, const scenario::Robot& robot,
                                       std::span<const Candidate> candidates);

  /// Plans the whole scenario with the kinematic push model: after each push
  /// the object is gone and the robot stands at the push's robot_final.
  Plan plan_all(const scenario::Scenario& scenario, const StopRequest& stop = {});

 private:
  class Session;
  PlannerConfig config_;
  std::unique_ptr<Session> session_;
};

}  // namespace terraclean::planning
