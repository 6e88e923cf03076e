#pragma once
/// The paper's Conditions 1 and 2 for the extended planner's three kinds of
/// push, in exact geometry, telling also which objects are in the way: the
/// relocation search uses those to decide what to move. Condition 3 (a path
/// to the start place) is asked of the path finder afterwards, only for the
/// pushes worth it.
///
/// - An out or group push of object i along u: its corridor (from c_i to the
///   boundary, width max(2 r, 2 R_MR)) meets no other object, except, for a
///   group push, objects ahead of it in the robot's front band
///   (|lateral offset| <= R_MR - r_j), which are carried out with it; F_MR at
///   the start place lies inside and meets no other object; the push is
///   valid under the kinematic model (the robot's centre stays inside, and
///   each carried object's sweep to its final place meets no other object).
/// - Beyond the paper, for every kind: the robot's body (its footprint,
///   heading along u) on its way from the start place to c_i, the band
///   between F_MR and the corridor that neither covers, meets no other
///   object; and the robot ends where a path can start: after an out or
///   group push its circumscribed circle at robot_final meets no object
///   that stays.
/// - A relocation of i by a distance d along u: its corridor from c_i to
///   c_i + d u meets no other object; the object's final disc lies inside
///   and meets no other object; F_MR at the start place lies inside and
///   meets no other object, and so does the body band, as above; after the
///   push, F_MR at robot_final lies inside and meets no other object.

#include <cstddef>
#include <optional>
#include <vector>

#include "terraclean/planning/plan.hpp"
#include "terraclean/planning/planning_state.hpp"

namespace terraclean::planning {

/// One direction of one object, examined for an out (or group) push.
struct OutCandidate {
  std::size_t object = 0;
  double rotation = 0.0;            ///< From T_min [rad].
  bool clear = false;               ///< Conditions 1 and 2 hold (examine_out()).
  bool feasible = false;            ///< Clear, and the push is valid under the kinematic model (complete_out()).
  bool reachable = false;           ///< Feasible, and the robot can reach the start place, once asked.
  FailureReason failure = FailureReason::no_clear_corridor;  ///< Why not, when not feasible.
  /// Objects in the way (corridor or F_MR), when that is why it failed, as
  /// many as examine_out() was asked to record, plus one if there are more
  /// (kMaxBlockers + 1 copies of the object itself: moving others cannot help).
  std::vector<std::size_t> blockers;
  std::vector<std::size_t> carried; ///< Objects a group push carries out.
  double corridor_length = 0.0;     ///< From the centre to the boundary along u [m].
  Push push;                        ///< Once feasible: the push, without its path.
};

/// How many objects in the way are worth recording (OutCandidate::blockers).
inline constexpr std::size_t kMaxBlockers = 2;

/// Examines Conditions 1 and 2 for object i of `state` along the heading
/// `minimal + rotation` [rad], `minimal` being its T_min heading. Group
/// pushes only where `group_pushes`. Records up to `blockers_wanted`
/// objects in the way (0: stops at the first).
OutCandidate examine_out(PlanningState& state, std::size_t i, double minimal, double rotation, bool group_pushes,
                         std::size_t blockers_wanted = 0);

/// Completes a clear candidate under the kinematic model: where the objects
/// and the robot end. Sets `feasible` and fills `push` (without its path)
/// when the push is valid; returns `feasible`.
bool complete_out(PlanningState& state, OutCandidate& candidate);

/// examine_out() then complete_out().
OutCandidate examine_push(PlanningState& state, std::size_t i, double minimal, double rotation, bool group_pushes,
                          std::size_t blockers_wanted = 0);

/// A relocation of object i of `state` by `distance` [m] along the heading
/// `minimal + rotation` [rad], without its path; nullopt where the geometry
/// forbids it. `farther_fails` is set when a longer distance along the same
/// heading cannot work either (the corridor or the final disc is blocked, or
/// the final disc leaves the territory).
std::optional<Push> examine_relocation(PlanningState& state, std::size_t i, double minimal, double rotation,
                                       double distance, bool& farther_fails);

}  // namespace terraclean::planning
