#pragma once
/// The primitive behaviour model (docs/model.md, Algorithms 1-3), and the
/// extension beyond it (docs/planning.md, "Beyond the paper"), as a planner
/// over the kinematic push model: choose the next push, its corridor, start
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
#include "terraclean/planning/push_time.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::planning {

/// Which object is pushed next, among those that can be pushed.
enum class ObjectOrder {
  nearest,  ///< The paper's rule: the nearest object (to the robot's centre) that can be pushed.
  cost,     ///< The cheapest: least path length to its start place plus push (corridor) length.
};

/// Settings of Algorithm::extended, the planner beyond the paper.
struct ExtendedConfig {
  /// How pushes are timed: the planner takes the push that most shortens
  /// the estimated time to clear.
  PushTimeModel time;
  /// The nearest objects whose pushes are compared at each decision, > 0;
  /// the next ones are looked at only when none of these can be pushed.
  std::size_t compared_objects = 8;
  /// Carry objects ahead of the pushed one out with it where the geometry
  /// allows (group pushes).
  bool group_pushes = true;
  /// What a carried object is worth: the time its own push would take [s].
  double carried_credit = 4.0;
  /// Grid searches (A*) per decision for the pushes compared, >= 1; beyond
  /// them only pushes whose start place is in straight sight compete.
  std::size_t path_searches = 1;
  /// Pushes looked ahead, >= 1. With 1, a push's estimate ends with the
  /// drive to the next object; with more, the `lookahead_beam` best pushes
  /// are each followed by the best continuation of that many pushes on the
  /// kinematic model (straight-line drives, half as long again where the
  /// line is blocked), and a state left with objects but no push counts
  /// twice carried_credit per object.
  std::size_t lookahead = 1;
  std::size_t lookahead_beam = 4;  ///< Pushes followed up at each level of the look-ahead, >= 1.
  /// The relocation search, when no out or group push exists:
  std::size_t max_depth = 3;              ///< Relocations in a row it looks ahead, >= 1.
  std::size_t max_nodes = 400;            ///< States it examines per decision, >= 1.
  /// Headings tried per object, evenly spaced from T_min, >= 1: every
  /// 5 degrees, as the rotating search's corridors. In tight clusters and
  /// rings only a few degrees of heading leave the start place free.
  std::size_t relocation_headings = 72;
  /// Distances tried per heading, as multiples of R_MR, increasing, > 0.
  /// The short ones open tight clusters: there, every legal relocation
  /// moves its object less than R_MR.
  std::vector<double> relocation_distances{0.1, 0.25, 0.5, 1.0, 3.0};
  std::size_t tests_per_state = 48;       ///< Relocations of one state tested for what they unlock, >= 1.
  std::size_t beam = 6;                   ///< States kept for the next relocation when none unlocks a push, >= 1.
  /// Plan-wide bounds: relocations of one object, and in all (0: three per object on the territory).
  std::size_t max_relocations_per_object = 3;
  std::size_t max_relocations = 0;
};

/// Planner settings. The defaults are those of `terraclean plan`.
struct PlannerConfig {
  /// Which algorithm to run: one of the paper's, or the extension.
  Algorithm algorithm = Algorithm::primitive;
  /// Step of the rotating corridor search [rad], in (0, pi]. Default 5 deg.
  double angle_step = 5.0 * std::numbers::pi / 180.0;
  /// A* cell size [m]; 0 picks default_grid_resolution().
  double grid_resolution = 0.0;
  /// Weight of the A* heuristic, in [1, 10]. 1 finds the shortest grid
  /// path. Above 1 paths may be up to that factor longer, but far fewer
  /// cells are searched where objects force detours: with 1.25, the robot's
  /// travel in measured plans grew by 0.1 to 0.5 %, and a 1000-object plan
  /// on a 22 m square searched 26 times fewer cells.
  double astar_weight = 1.25;
  /// The order objects are chosen in. With `cost`, every object is
  /// searched at each decision, not only up to the first that can be pushed.
  ObjectOrder order = ObjectOrder::nearest;
  /// Algorithms 1 and 2 check their precondition and throw
  /// PreconditionError; false runs their search without it (a policy
  /// variant: T_min only, whatever the layout).
  bool check_preconditions = true;
  /// Algorithm::extended's settings.
  ExtendedConfig extended;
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

/// One decision of Algorithm 3 (or 1, 2, or the extended planner): the push
/// to make now, or why no object can be pushed.
struct Decision {
  std::optional<Push> push;            ///< The push, if some object meets Conditions 1-3.
  std::size_t object_index = 0;        ///< Index in World::objects of the pushed object.
  std::vector<Remaining> failures;     ///< Objects examined and rejected, nearest first, with reasons.
  std::size_t candidates = 0;          ///< Corridor directions examined.
  std::size_t astar_expansions = 0;    ///< A* cells expanded.
  std::size_t search_nodes = 0;        ///< States the relocation search examined (extended).
  std::optional<std::string> bound;    ///< Extended, no push: the search bound that ran out, if any.
  double estimated_time = 0.0;         ///< Extended: the push's estimated time [s].
};

/// One candidate push: object `object_index` of World::objects along its
/// minimal corridor T_min turned by `rotation` [rad, counter-clockwise].
struct Candidate {
  std::size_t object_index = 0;
  double rotation = 0.0;
};

/// What a candidate set's pushes are, and under which conditions.
enum class CandidateKind {
  paper_out,  ///< Out pushes under the paper's Conditions 1-3, as Algorithm 3 examines them.
  out,        ///< Out or group pushes (group where ExtendedConfig::group_pushes), as the extended planner examines them.
  relocate,   ///< Relocations by CandidateSet::distance, as the extended planner examines them.
};

/// Candidate pushes of one object: T_min turned by each of `rotations` [rad,
/// counter-clockwise], tried in that order.
struct CandidateSet {
  std::size_t object_index = 0;
  std::span<const double> rotations;
  CandidateKind kind = CandidateKind::paper_out;
  double distance = 0.0;  ///< A relocation's length [m], > 0 (CandidateKind::relocate only).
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

  /// Starts a new run of next_push() decisions: forgets what the extended
  /// planner remembers between them (how often each object was relocated).
  /// plan_all() starts one itself.
  void begin_run();

  /// The next push for a robot at `robot.pose` in `world` (step 1 to 12 of
  /// Algorithm 3, once). Throws PreconditionError for Algorithms 1 and 2.
  Decision next_push(const World& world, const scenario::Robot& robot);

  /// Checks each candidate for a robot at `robot.pose` in `world`, as the
  /// rotating search would (whatever the algorithm), sharing one occupancy
  /// grid between them. Throws std::out_of_range for an object index
  /// outside World::objects.
  std::vector<CandidateResult> examine(const World& world, const scenario::Robot& robot,
                                       std::span<const Candidate> candidates);

  /// How first_of() works through its sets.
  struct FirstOfOptions {
    /// Find each push's path; without, Condition 3 is asked of the grid's
    /// components (a path exists), and the pushes have no path.
    bool paths = true;
    /// Stop after the first set that has a push (the rest get no push).
    bool stop_at_first = false;
    /// With paths, an out set (CandidateKind::out) gives, of its candidates
    /// that meet the conditions, the one of least estimated time
    /// (ExtendedConfig::time: the straight drive to its start place, the
    /// push, less carried_credit per carried object), not the first.
    bool quickest = false;
  };

  /// For each set, the first of its candidates that meets Conditions 1-3, as
  /// the rotating search would take it; where none does, the furthest
  /// condition any of them reached (no_clear_corridor for an empty set or an
  /// object already outside; a relocation that fails its geometry reports
  /// no_clear_corridor). One reset serves them all. Throws
  /// std::out_of_range for an object index outside World::objects, and
  /// std::invalid_argument for a relocation whose distance is not > 0.
  std::vector<CandidateResult> first_of(const World& world, const scenario::Robot& robot,
                                        std::span<const CandidateSet> sets, FirstOfOptions options);
  std::vector<CandidateResult> first_of(const World& world, const scenario::Robot& robot,
                                        std::span<const CandidateSet> sets) {
    return first_of(world, robot, sets, FirstOfOptions{});
  }

  /// Plans the whole scenario with the kinematic push model: after each push
  /// the object is gone and the robot stands at the push's robot_final.
  Plan plan_all(const scenario::Scenario& scenario, const StopRequest& stop = {});

 private:
  class Session;
  PlannerConfig config_;
  std::unique_ptr<Session> session_;
};

}  // namespace terraclean::planning
