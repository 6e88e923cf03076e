#pragma once
/// Algorithm::extended, the planner beyond the paper: every push it plans
/// meets the paper's Conditions 1-3 in exact geometry, but it chooses by
/// time, carries objects out together, and relocates objects when it is
/// stuck (docs/planning.md, "Beyond the paper").
///
/// Each decision compares the out and group pushes of the
/// `compared_objects` nearest objects, every corridor direction of each
/// (the rotating search's angle step), and takes the one of least
/// estimated time to clear: the push's own time (drive, turn, push, back
/// off), plus the drive from where it leaves the robot to the nearest other
/// object (a one-push look-ahead), less `carried_credit` for every object a
/// group push carries out. Paths are found only for pushes that could still
/// win (branch and bound on the straight-line drive). When none of those
/// objects can be pushed, the next ones are compared, and so on. When no
/// object can be pushed at all, the relocation search
/// (relocation_search.hpp) looks for relocations that make a push possible.

#include <cstddef>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include "terraclean/planning/planner.hpp"
#include "terraclean/planning/planning_state.hpp"
#include "terraclean/planning/push_conditions.hpp"
#include "terraclean/planning/relocation_search.hpp"

namespace terraclean::planning {

class ExtendedPlanner {
 public:
  ExtendedPlanner(const ExtendedConfig& config, double angle_step);

  /// Forgets how often each object was relocated (a new run).
  void begin_run();

  /// The next push for `state`. Asks `stop` before each group of objects;
  /// sets `stopped` when it fired.
  Decision decide(PlanningState& state, const StopRequest& stop, bool& stopped);

 private:
  /// The best push among the examined `candidates` (feasible ones), or the
  /// index past the end; paths are found as needed and stored.
  std::size_t choose(PlanningState& state, std::vector<OutCandidate>& candidates, const std::vector<std::size_t>& near,
                     double& best_time);
  /// The drive from `from` to the nearest object of `near` but `pushed` and
  /// `carried`, to its start place's distance [s].
  double hop_time(PlanningState& state, const Vec2& from, const std::vector<std::size_t>& near,
                  const OutCandidate& candidate) const;
  bool may_relocate(PlanningState& state, std::size_t object) const;
  /// The least estimated time of the next `depth` pushes from `state` on the
  /// kinematic model (look-ahead) [s].
  double continuation(PlanningState& state, std::size_t depth);
  /// The feasible pushes of the nearest objects with their straight-line
  /// estimates [s], best first.
  std::vector<std::pair<double, OutCandidate>> quick_pushes(PlanningState& state);

  ExtendedConfig config_;
  std::vector<double> rotations_;
  RelocationSearch search_;
  std::map<std::string, std::size_t> relocated_;  // relocations per object id this run
  std::size_t relocations_ = 0;
};

}  // namespace terraclean::planning
