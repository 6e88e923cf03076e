// The conditions of out, group and relocation pushes (push_conditions.hpp).

#include "terraclean/planning/push_conditions.hpp"

#include <algorithm>
#include <cmath>

#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/kinematic_push.hpp"

namespace terraclean::planning {

namespace {

Vec2 left_normal(const Vec2& u) { return {-u.y(), u.x()}; }

/// Adds `more` to `blockers` without repeats, keeping at most `enough`.
void note_blockers(std::vector<std::size_t>& blockers, const std::vector<std::size_t>& more, std::size_t enough) {
  for (const std::size_t j : more) {
    if (blockers.size() >= enough) {
      return;
    }
    if (std::find(blockers.begin(), blockers.end(), j) == blockers.end()) {
      blockers.push_back(j);
    }
  }
}

/// True if an alive object other than `pushed` and `carried` meets the disc
/// of `radius` [m] swept from `from` to `to`.
bool sweep_meets_others(PlanningState& state, const Vec2& from, const Vec2& to, double radius, std::size_t pushed,
                        const std::vector<std::size_t>& carried, std::vector<std::size_t>& scratch) {
  const auto others = [&](const std::vector<std::size_t>& met) {
    return std::any_of(met.begin(), met.end(), [&](std::size_t k) {
      return k != pushed && std::find(carried.begin(), carried.end(), k) == carried.end();
    });
  };
  scratch.clear();
  state.index().disc_all({to, radius}, std::nullopt, scratch);
  if (others(scratch)) {
    return true;
  }
  if ((to - from).norm() <= 0.0) {
    return false;
  }
  scratch.clear();
  state.index().rectangle_all(geometry::OrientedRect::from_axis(from, to, 2.0 * radius), std::nullopt, scratch);
  return others(scratch);
}

}  // namespace

OutCandidate examine_out(PlanningState& state, std::size_t i, double minimal, double rotation, bool group_pushes,
                         std::size_t blockers_wanted) {
  OutCandidate result;
  result.object = i;
  result.rotation = rotation;
  const geometry::ConvexRegion& territory = state.territory();
  const Disc& disc = state.disc(i);
  const double maneuver = state.maneuver_radius();
  const auto corridor = corridor_along(territory, disc, minimal + rotation, maneuver);
  if (!corridor) {
    result.blockers.assign(kMaxBlockers + 1, i);
    return result;  // the object is not on the territory
  }
  const Vec2 u = corridor->direction;
  const Vec2 n = left_normal(u);
  const std::size_t enough = blockers_wanted + 1;  // beyond this many, stop looking
  // Condition 2 first, the cheaper: F_MR at the start place inside and free.
  const Vec2 start = start_place(disc, u, maneuver);
  const Disc maneuver_area{start, maneuver};
  if (!territory.contains_disc(maneuver_area)) {
    result.failure = FailureReason::start_outside;
    result.blockers.assign(kMaxBlockers + 1, i);  // moving others never helps
    return result;
  }
  std::vector<std::size_t> crowding;
  state.index().disc_all(maneuver_area, i, crowding);
  std::sort(crowding.begin(), crowding.end());
  note_blockers(result.blockers, crowding, enough);
  // Beyond the paper: the robot's body on its way from the start place to
  // the object, where neither F_MR nor the corridor covers it, meets no
  // other object either. Heading along u, the body is the footprint's width
  // across the axis (its circumscribed circle, turning, stays in F_MR).
  if (result.blockers.size() < enough) {
    crowding.clear();
    state.index().visit_meeting(
        geometry::OrientedRect::from_axis(start, disc.center, 2.0 * state.pusher().half_width), i,
        [&](std::size_t j) {
          crowding.push_back(j);
          return crowding.size() >= enough;
        });
    std::sort(crowding.begin(), crowding.end());
    note_blockers(result.blockers, crowding, enough);
  }
  // Condition 1, with the objects ahead in the front band carried instead of blocking.
  std::vector<std::size_t> in_way;
  if (result.blockers.size() < enough) {
    state.index().visit_meeting(corridor->rectangle(), i, [&](std::size_t j) {
      const Disc& other = state.disc(j);
      const Vec2 offset = other.center - disc.center;
      const bool carriable = offset.dot(u) > 0.0 && std::abs(offset.dot(n)) <= maneuver - other.radius;
      if (group_pushes && carriable) {
        result.carried.push_back(j);
      } else if (std::find(result.blockers.begin(), result.blockers.end(), j) == result.blockers.end()) {
        result.blockers.push_back(j);
        in_way.push_back(j);
      }
      return result.blockers.size() >= enough;
    });
  }
  if (!result.blockers.empty()) {
    result.failure = in_way.empty() ? FailureReason::start_blocked : FailureReason::no_clear_corridor;
    return result;
  }
  std::sort(result.carried.begin(), result.carried.end());
  result.clear = true;
  result.corridor_length = corridor->length;
  Push& push = result.push;
  push.object = state.id(i);
  push.kind = result.carried.empty() ? PushKind::out : PushKind::group;
  push.direction = corridor->heading;
  push.rotation = rotation;
  push.start = start;
  push.corridor_length = corridor->length;
  push.corridor_width = corridor->width;
  return result;
}

bool complete_out(PlanningState& state, OutCandidate& candidate) {
  if (!candidate.clear || candidate.feasible) {
    return candidate.feasible;
  }
  const geometry::ConvexRegion& territory = state.territory();
  const Disc& disc = state.disc(candidate.object);
  Push& push = candidate.push;
  const Vec2 u = geometry::unit_vector(push.direction);
  // The kinematic push: every pushed and carried object out, the robot inside.
  std::vector<Disc> carried_discs;
  for (const std::size_t j : candidate.carried) {
    carried_discs.push_back(state.disc(j));
  }
  const GroupTravel travel = group_travel(territory, disc, carried_discs, u);
  const auto pushed = kinematic_push_by(territory, disc, u, push.start, state.pusher(), travel.travel);
  bool valid = pushed.has_value();
  std::vector<std::size_t> scratch;
  for (std::size_t k = 0; valid && k < candidate.carried.size(); ++k) {
    valid = !sweep_meets_others(state, carried_discs[k].center, travel.carried[k], carried_discs[k].radius,
                                candidate.object, candidate.carried, scratch);
  }
  // The robot ends where it can turn and a path can start: its
  // circumscribed circle there meets no object that stays.
  valid = valid && !sweep_meets_others(state, pushed->robot_final, pushed->robot_final, state.pusher().body_radius,
                                       candidate.object, candidate.carried, scratch);
  if (!valid) {
    candidate.clear = false;
    candidate.failure = FailureReason::no_clear_corridor;
    candidate.blockers.assign(kMaxBlockers + 1, candidate.object);
    return false;
  }
  candidate.feasible = true;
  push.object_final = pushed->object_final;
  push.robot_final = pushed->robot_final;
  push.carried.clear();
  for (const std::size_t j : candidate.carried) {
    push.carried.push_back(state.id(j));
  }
  return true;
}

OutCandidate examine_push(PlanningState& state, std::size_t i, double minimal, double rotation, bool group_pushes,
                          std::size_t blockers_wanted) {
  OutCandidate candidate = examine_out(state, i, minimal, rotation, group_pushes, blockers_wanted);
  complete_out(state, candidate);
  return candidate;
}

std::optional<Push> examine_relocation(PlanningState& state, std::size_t i, double minimal, double rotation,
                                       double distance, bool& farther_fails) {
  farther_fails = false;
  const geometry::ConvexRegion& territory = state.territory();
  const Disc& disc = state.disc(i);
  const double maneuver = state.maneuver_radius();
  const double heading = wrap_angle(minimal + rotation);
  const Vec2 u = geometry::unit_vector(heading);
  // F_MR at the start place: the same for every distance.
  const Vec2 start = start_place(disc, u, maneuver);
  const Disc maneuver_area{start, maneuver};
  if (!territory.contains_disc(maneuver_area) || state.index().disc_meets(maneuver_area, i) ||
      state.index().rectangle_meets(
          geometry::OrientedRect::from_axis(start, disc.center, 2.0 * state.pusher().half_width), i)) {
    farther_fails = true;
    return std::nullopt;
  }
  const auto moved = relocation_push(territory, disc, u, distance, state.pusher(), maneuver);
  const Vec2 target = disc.center + u * distance;
  const double width = corridor_width(disc.radius, maneuver);
  if (!territory.contains_disc({target, disc.radius}) ||
      state.index().rectangle_meets(geometry::OrientedRect::from_axis(disc.center, target, width), i) ||
      state.index().disc_meets({target, disc.radius}, i)) {
    farther_fails = true;
    return std::nullopt;
  }
  // The robot afterwards: F_MR at robot_final inside and clear, so that the
  // next path can start there.
  if (!moved || state.index().disc_meets({moved->robot_final, maneuver}, i)) {
    return std::nullopt;
  }
  Push push;
  push.object = state.id(i);
  push.kind = PushKind::relocate;
  push.direction = heading;
  push.rotation = rotation;
  push.start = start;
  push.corridor_length = distance;
  push.corridor_width = width;
  push.object_final = moved->object_final;
  push.robot_final = moved->robot_final;
  push.distance = distance;
  return push;
}

}  // namespace terraclean::planning
