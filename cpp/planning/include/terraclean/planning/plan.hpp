#pragma once
/// A plan: the pushes that clear a territory under the kinematic push model,
/// and the objects that could not be pushed (docs/formats.md, "Plan").

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terraclean/geometry/types.hpp"

namespace terraclean::planning {

using geometry::Vec2;

/// Which algorithm made the plan: one of the paper's three, or the
/// extension beyond it.
enum class Algorithm {
  single_object = 1,  ///< Algorithm 1: one object, minimal corridor.
  minimal = 2,        ///< Algorithm 2: several objects, minimal corridors.
  primitive = 3,      ///< Algorithm 3: general placement, rotating search.
  extended = 4,       ///< Beyond the paper: out, group and relocation pushes chosen by time (docs/planning.md).
};

/// What a push does to its object.
enum class PushKind {
  out,       ///< The paper's push: along a clear corridor until the object is fully outside.
  group,     ///< An out push that carries the objects ahead of it in the robot's front band out too.
  relocate,  ///< Moves the object a chosen distance and leaves it on the territory.
};

/// How planning ended.
enum class Outcome {
  cleared,     ///< Every object is pushed out.
  impossible,  ///< Objects remain and none of them can be pushed.
  cancelled,   ///< The caller's stop callback ended planning early (C++ API only).
};

/// Why an object could not be pushed: the condition its most nearly
/// feasible candidate direction failed (checked in this order).
enum class FailureReason {
  no_clear_corridor,  ///< Condition 1: every corridor meets another object (or leads out too obliquely to push).
  start_outside,      ///< Condition 2: F_MR at the start place leaves the territory.
  start_blocked,      ///< Condition 2: F_MR at the start place meets another object.
  no_path,            ///< Condition 3: the robot cannot reach the start place.
  not_examined,       ///< Planning was cancelled before the object was examined (Outcome::cancelled only).
};

/// One push along a clear corridor.
struct Push {
  std::string object;       ///< Object id.
  PushKind kind = PushKind::out;
  double direction = 0.0;   ///< Push heading u, world frame [rad], in (-pi, pi].
  double rotation = 0.0;    ///< Signed angle from the minimal corridor's heading [rad], in [-pi, pi].
  Vec2 start{0.0, 0.0};     ///< Start place S = c - u (r + R_MR) [m].
  double corridor_length = 0.0;  ///< From the object's centre to the boundary along u; a relocation's `distance` [m].
  double corridor_width = 0.0;   ///< max(2 r, 2 R_MR) [m].
  std::vector<Vec2> path;   ///< Robot path from its current position to `start` [m].
  Vec2 object_final{0.0, 0.0};   ///< Object centre after the push: on the axis, fully outside (a relocation: c + distance u, inside) [m].
  Vec2 robot_final{0.0, 0.0};    ///< Robot position after the push: on the axis, inside [m].
  std::vector<std::string> carried;  ///< Group pushes: ids of the objects carried out ahead of this one.
  double distance = 0.0;         ///< Relocations: how far the object's centre moves along u [m], > 0.
};

/// An object left on the territory.
struct Remaining {
  std::string object;  ///< Object id.
  FailureReason reason = FailureReason::no_clear_corridor;
};

/// Counters of one planning run.
struct PlanStats {
  double planning_ms = 0.0;          ///< Wall time spent planning [ms].
  std::size_t astar_expansions = 0;  ///< Grid cells expanded by all A* searches.
  std::size_t decisions = 0;         ///< Object selections made (one per push, plus the final failed one).
  std::size_t candidates = 0;        ///< Corridor directions examined.
  std::size_t relocations = 0;       ///< Relocation pushes in the plan (extended only).
  std::size_t search_nodes = 0;      ///< States the relocation search examined (extended only).
  std::optional<std::string> bound;  ///< Extended, impossible: the search bound that ran out ("depth", "nodes" or "relocations"), or none.
};

/// The result of planning a whole scenario.
struct Plan {
  Algorithm algorithm = Algorithm::primitive;
  Outcome outcome = Outcome::cleared;
  std::vector<Push> pushes;
  std::vector<Remaining> remaining;
  PlanStats stats;
};

/// File names of the enums: "primitive" / "minimal" / "single_object" /
/// "extended", "out" / "group" / "relocate", "cleared" / "impossible" /
/// "cancelled", and the reason names above.
/// Whether `a` and `b` are the same push: of the same object from the same
/// start place. A push planned again from elsewhere is another push.
bool same_push(const Push& a, const Push& b);

std::string_view to_string(Algorithm algorithm);
std::string_view to_string(PushKind kind);
std::string_view to_string(Outcome outcome);
std::string_view to_string(FailureReason reason);
std::optional<Algorithm> algorithm_from_string(std::string_view name);
std::optional<PushKind> push_kind_from_string(std::string_view name);
std::optional<Outcome> outcome_from_string(std::string_view name);
std::optional<FailureReason> failure_reason_from_string(std::string_view name);

}  // namespace terraclean::planning
