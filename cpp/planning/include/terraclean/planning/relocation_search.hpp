#pragma once
/// The extended planner's search when it is stuck: no object has an out or
/// group push that meets Conditions 1-3. It looks for a short sequence of
/// relocation pushes after which one does, and returns its first relocation
/// (the planner re-plans after every push).
///
/// A bounded beam search over states, in the spirit of navigation among
/// movable obstacles and minimum-constraint removal: a state's children are
/// its feasible relocations (every object, `relocation_headings` headings,
/// `relocation_distances`), tried first where they move an object out of
/// the way of a push it alone blocked. A child is a goal when some push of
/// the moved object, or of an object whose push it blocked or whose start
/// place the robot could not reach, now meets Conditions 1-3. Of the goals
/// at the least depth it takes the one of least estimated time (the
/// relocations plus the push they unlock). It is deterministic: its bounds
/// are counts of states, never wall time.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "terraclean/planning/planner.hpp"
#include "terraclean/planning/planning_state.hpp"
#include "terraclean/planning/push_conditions.hpp"

namespace terraclean::planning {

/// What the search found.
struct SearchResult {
  std::optional<Push> relocation;    ///< The first relocation of the best sequence, with its path.
  std::size_t object = 0;            ///< Its object's index in the state.
  double estimated_time = 0.0;       ///< The whole sequence and the push it unlocks [s].
  std::size_t depth = 0;             ///< Relocations in the sequence.
  std::size_t nodes = 0;             ///< States examined.
  std::optional<std::string> bound;  ///< When nothing was found: "depth" or "nodes" if that bound cut the search.
};

/// Which objects may still be relocated (the plan-wide bounds).
using MayRelocate = std::function<bool(std::size_t object)>;

class RelocationSearch {
 public:
  /// `rotations` [rad]: the corridor rotations examined for out pushes.
  RelocationSearch(const ExtendedConfig& config, std::span<const double> rotations);

  /// Searches from `state` (restored before returning), given `survey`:
  /// every direction of every alive object, examined, with the reachability
  /// of the feasible ones' start places decided.
  SearchResult run(PlanningState& state, const std::vector<OutCandidate>& survey, const MayRelocate& may_relocate);

  /// Examines every direction of every alive object of `state` for an out or
  /// group push, and decides the reachability of the feasible ones.
  std::vector<OutCandidate> survey(PlanningState& state);

 private:
  struct Step;   // one relocation, applied or to apply
  struct Child;  // a relocation of a state, scored
  struct Goal;
  std::vector<Child> children(PlanningState& state, const std::vector<OutCandidate>& survey,
                              const MayRelocate& may_relocate);
  std::optional<double> unlocked_push(PlanningState& state, const std::vector<OutCandidate>& survey,
                                      std::size_t moved);
  void apply(PlanningState& state, const Step& step);
  void undo(PlanningState& state, const Step& step);

  ExtendedConfig config_;
  std::vector<double> rotations_;
};

}  // namespace terraclean::planning
