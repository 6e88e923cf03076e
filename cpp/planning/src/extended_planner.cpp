// Algorithm::extended's decisions (extended_planner.hpp).

#include "terraclean/planning/extended_planner.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/push_time.hpp"

namespace terraclean::planning {

namespace {

bool contains(const std::vector<std::size_t>& list, std::size_t value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

}  // namespace

ExtendedPlanner::ExtendedPlanner(const ExtendedConfig& config, double angle_step)
    : config_(config), rotations_(rotation_order(angle_step)), search_(config_, rotations_) {}

void ExtendedPlanner::begin_run() {
  relocated_.clear();
  relocations_ = 0;
}

double ExtendedPlanner::hop_time(PlanningState& state, const Vec2& from, const std::vector<std::size_t>& near,
                                 const OutCandidate& candidate) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const std::size_t k : near) {
    if (k == candidate.object || contains(candidate.carried, k)) {
      continue;
    }
    const Disc& other = state.disc(k);
    nearest = std::min(nearest, std::max(0.0, (other.center - from).norm() - other.radius - state.maneuver_radius()));
  }
  return std::isfinite(nearest) ? nearest / config_.time.drive_speed : 0.0;
}

std::size_t ExtendedPlanner::choose(PlanningState& state, std::vector<OutCandidate>& candidates,
                                    const std::vector<std::size_t>& near, double& best_time) {
  // Every clear push with a lower bound of its time: the straight-line
  // drive, the push just to the boundary, no hop. Branch and bound on it,
  // completing pushes and finding paths only for those that could still win.
  const PushTimeModel& model = config_.time;
  const double nose = state.pusher().nose;
  struct Estimate {
    double lower = 0.0;  // [s]
    double drive = 0.0;  // on the straight line [s]
    std::size_t index = 0;
  };
  std::vector<Estimate> estimates;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const OutCandidate& candidate = candidates[k];
    if (!candidate.clear) {
      continue;
    }
    const double drive = straight_drive_time(model, state.heading(), state.position(), candidate.push.start,
                                             candidate.push.direction);
    const double pushing = std::max(0.0, state.maneuver_radius() + candidate.corridor_length - nose);
    const double lower = drive + pushing / model.push_speed + model.back_off_time -
                         config_.carried_credit * static_cast<double>(candidate.carried.size());
    estimates.push_back({lower, drive, k});
  }
  std::stable_sort(estimates.begin(), estimates.end(),
                   [](const Estimate& a, const Estimate& b) { return a.lower < b.lower; });
  std::size_t best = candidates.size();
  const auto beaten = [&](double time) {
    return config_.lookahead == 1 && best != candidates.size() && time >= best_time;
  };
  const std::size_t searches_before = state.finder().searches();
  std::vector<std::pair<double, std::size_t>> ranked;  // look-ahead: the best few, by their own time
  for (const Estimate& estimate : estimates) {
    if (beaten(estimate.lower)) {
      break;
    }
    OutCandidate& candidate = candidates[estimate.index];
    if (!complete_out(state, candidate)) {
      continue;
    }
    const double rest = push_time(model, candidate.push, state.disc(candidate.object).radius, nose) +
                        hop_time(state, candidate.push.robot_final, near, candidate) -
                        config_.carried_credit * static_cast<double>(candidate.carried.size());
    if (beaten(estimate.drive + rest)) {
      continue;
    }
    // Grid searches are the dear part: after a few, only straight lines.
    const bool searches_left = state.finder().searches() - searches_before < config_.path_searches;
    if (!searches_left && !state.finder().segment_clear(state.position(), candidate.push.start, state.index())) {
      continue;
    }
    auto path = state.finder().find(state.position(), candidate.push.start, state.index());
    candidate.reachable = path.has_value();
    if (!path) {
      candidate.failure = FailureReason::no_path;
      continue;
    }
    const double time = drive_time(model, state.heading(), *path, candidate.push.direction) + rest;
    candidate.push.path = std::move(*path);
    if (config_.lookahead > 1) {
      // Look ahead from the best few instead of bounding by the hop.
      ranked.emplace_back(time - hop_time(state, candidate.push.robot_final, near, candidate), estimate.index);
      if (ranked.size() == config_.lookahead_beam) break;
      continue;
    }
    if (!beaten(time)) {
      best = estimate.index;
      best_time = time;
    }
  }
  for (const auto& [time, index] : ranked) {
    // Carry the push out on the kinematic model, then the best continuation.
    const OutCandidate& candidate = candidates[index];
    const Vec2 position = state.position();
    const double heading = state.heading();
    state.hide(candidate.object);
    for (const std::size_t j : candidate.carried) state.hide(j);
    state.set_robot(candidate.push.robot_final, candidate.push.direction);
    const double value = time + continuation(state, config_.lookahead - 1);
    for (const std::size_t j : candidate.carried) state.unhide(j);
    state.unhide(candidate.object);
    state.set_robot(position, heading);
    if (best == candidates.size() || value < best_time) {
      best = index;
      best_time = value;
    }
  }
  return best;
}

std::vector<std::pair<double, OutCandidate>> ExtendedPlanner::quick_pushes(PlanningState& state) {
  const PushTimeModel& model = config_.time;
  constexpr double kBlockedDetour = 1.5;  // a blocked straight line, driven round
  std::vector<std::pair<double, OutCandidate>> found;
  const std::vector<std::size_t> order = state.by_distance();
  const std::size_t count = std::min(order.size(), std::max<std::size_t>(1, config_.compared_objects));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = order[k];
    const double minimal = minimal_corridor_heading(state.territory(), state.disc(i).center);
    for (const double rotation : rotations_) {
      OutCandidate candidate = examine_push(state, i, minimal, rotation, config_.group_pushes);
      if (!candidate.feasible) continue;
      double drive = straight_drive_time(model, state.heading(), state.position(), candidate.push.start,
                                         candidate.push.direction);
      if (!state.finder().segment_clear(state.position(), candidate.push.start, state.index())) {
        drive *= kBlockedDetour;
      }
      const double time = drive + push_time(model, candidate.push, state.disc(i).radius, state.pusher().nose) -
                          config_.carried_credit * static_cast<double>(candidate.carried.size());
      found.emplace_back(time, std::move(candidate));
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return found;
}

double ExtendedPlanner::continuation(PlanningState& state, std::size_t depth) {
  if (depth == 0 || state.alive_count() == 0) {
    return 0.0;
  }
  std::vector<std::pair<double, OutCandidate>> pushes = quick_pushes(state);
  if (pushes.empty()) {
    return 2.0 * config_.carried_credit * static_cast<double>(state.alive_count());  // stuck there
  }
  if (depth == 1) {
    return pushes.front().first;
  }
  double best = std::numeric_limits<double>::infinity();
  const std::size_t beam = std::min(pushes.size(), config_.lookahead_beam);
  const Vec2 position = state.position();
  const double heading = state.heading();
  for (std::size_t k = 0; k < beam; ++k) {
    const OutCandidate& candidate = pushes[k].second;
    state.hide(candidate.object);
    for (const std::size_t j : candidate.carried) state.hide(j);
    state.set_robot(candidate.push.robot_final, candidate.push.direction);
    best = std::min(best, pushes[k].first + continuation(state, depth - 1));
    for (const std::size_t j : candidate.carried) state.unhide(j);
    state.unhide(candidate.object);
    state.set_robot(position, heading);
  }
  return best;
}

bool ExtendedPlanner::may_relocate(PlanningState& state, std::size_t object) const {
  const auto it = relocated_.find(state.id(object));
  return it == relocated_.end() || it->second < config_.max_relocations_per_object;
}

Decision ExtendedPlanner::decide(PlanningState& state, const StopRequest& stop, bool& stopped) {
  Decision decision;
  const std::size_t expansions_before = state.finder().expansions();
  const std::vector<std::size_t> order = state.by_distance();
  const std::size_t group = std::max<std::size_t>(1, config_.compared_objects);
  std::vector<FailureReason> reasons(state.size(), FailureReason::no_clear_corridor);
  for (std::size_t first = 0; first < order.size(); first += group) {
    if (stop && stop()) {
      stopped = true;
      return decision;
    }
    const std::vector<std::size_t> near(order.begin() + static_cast<std::ptrdiff_t>(first),
                                        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), first + group)));
    std::vector<OutCandidate> candidates;
    for (const std::size_t i : near) {
      const double minimal = minimal_corridor_heading(state.territory(), state.disc(i).center);
      for (const double rotation : rotations_) {
        candidates.push_back(examine_out(state, i, minimal, rotation, config_.group_pushes));
      }
    }
    decision.candidates += candidates.size();
    double best_time = 0.0;
    const std::size_t best = choose(state, candidates, near, best_time);
    if (best != candidates.size()) {
      decision.push = std::move(candidates[best].push);
      decision.object_index = candidates[best].object;
      decision.estimated_time = best_time;
      decision.astar_expansions = state.finder().expansions() - expansions_before;
      return decision;
    }
    // Nothing chosen: every clear push was completed and its path asked.
    for (const OutCandidate& candidate : candidates) {
      reasons[candidate.object] = std::max(reasons[candidate.object], candidate.failure);
    }
  }
  // Stuck: no object has an out or group push. Relocate.
  const std::size_t limit = config_.max_relocations > 0 ? config_.max_relocations : 3 * state.size();
  if (relocations_ >= limit) {
    decision.bound = "relocations";
  } else {
    const SearchResult found =
        search_.run(state, search_.survey(state), [&](std::size_t object) { return may_relocate(state, object); });
    decision.search_nodes = found.nodes;
    decision.bound = found.bound;
    if (found.relocation) {
      decision.push = found.relocation;
      decision.object_index = found.object;
      decision.estimated_time = found.estimated_time;
      ++relocated_[found.relocation->object];
      ++relocations_;
    }
  }
  if (!decision.push) {
    for (const std::size_t i : order) {
      decision.failures.push_back({state.id(i), reasons[i]});
    }
  }
  decision.astar_expansions = state.finder().expansions() - expansions_before;
  return decision;
}

}  // namespace terraclean::planning
