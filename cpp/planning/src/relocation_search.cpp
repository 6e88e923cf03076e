// The relocation search of the extended planner (relocation_search.hpp).

#include "terraclean/planning/relocation_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/push_time.hpp"

namespace terraclean::planning {

/// One relocation: the object, where it was and goes, and the robot's place
/// and heading before and after.
struct RelocationSearch::Step {
  Push push;
  std::size_t object = 0;
  Vec2 from{0.0, 0.0};
  Vec2 robot_before{0.0, 0.0};
  double heading_before = 0.0;
};

struct RelocationSearch::Child {
  Step step;
  std::size_t unblocked = 0;  ///< Pushes it alone blocked that it no longer does.
  double time = 0.0;          ///< Estimated time of the relocation [s].
};

struct RelocationSearch::Goal {
  std::vector<Step> steps;
  double time = 0.0;
};

namespace {

/// True if `disc` meets the corridor or the start place's F_MR of `entry`'s
/// push direction (an out push of its object, in `state`).
bool meets_push_area(PlanningState& state, const OutCandidate& entry, const Disc& disc) {
  const Disc& object = state.disc(entry.object);
  const double minimal = minimal_corridor_heading(state.territory(), object.center);
  const auto corridor = corridor_along(state.territory(), object, minimal + entry.rotation, state.maneuver_radius());
  if (!corridor) {
    return true;
  }
  if (corridor->rectangle().intersects(disc)) {
    return true;
  }
  const Vec2 start = start_place(object, corridor->direction, state.maneuver_radius());
  const double reach = state.maneuver_radius() + disc.radius;
  return (disc.center - start).squaredNorm() < reach * reach;
}

double push_estimate(const ExtendedConfig& config, PlanningState& state, const Push& push, double object_radius) {
  return straight_drive_time(config.time, state.heading(), state.position(), push.start, push.direction) +
         push_time(config.time, push, object_radius, state.pusher().nose);
}

}  // namespace

RelocationSearch::RelocationSearch(const ExtendedConfig& config, std::span<const double> rotations)
    : config_(config), rotations_(rotations.begin(), rotations.end()) {}

std::vector<OutCandidate> RelocationSearch::survey(PlanningState& state) {
  std::vector<OutCandidate> entries;
  for (const std::size_t i : state.alive_objects()) {
    const double minimal = minimal_corridor_heading(state.territory(), state.disc(i).center);
    for (const double rotation : rotations_) {
      OutCandidate entry = examine_push(state, i, minimal, rotation, config_.group_pushes, kMaxBlockers);
      if (entry.feasible) {
        entry.reachable = state.finder().reachable(state.position(), entry.push.start, state.index());
      }
      entries.push_back(std::move(entry));
    }
  }
  return entries;
}

void RelocationSearch::apply(PlanningState& state, const Step& step) {
  state.move(step.object, step.push.object_final);
  state.set_robot(step.push.robot_final, step.push.direction);
}

void RelocationSearch::undo(PlanningState& state, const Step& step) {
  state.move(step.object, step.from);
  state.set_robot(step.robot_before, step.heading_before);
}

std::vector<RelocationSearch::Child> RelocationSearch::children(PlanningState& state,
                                                                 const std::vector<OutCandidate>& survey,
                                                                 const MayRelocate& may_relocate) {
  // The pushes each object alone blocks, to score the moves that free them.
  std::vector<std::vector<const OutCandidate*>> alone_blocks(state.size());
  for (const OutCandidate& entry : survey) {
    if (entry.blockers.size() == 1 && entry.blockers[0] != entry.object) {
      alone_blocks[entry.blockers[0]].push_back(&entry);
    }
  }
  const double maneuver = state.maneuver_radius();
  const std::size_t headings = config_.relocation_headings;
  std::vector<Child> found;
  for (const std::size_t m : state.alive_objects()) {
    if (may_relocate && !may_relocate(m)) {
      continue;
    }
    const Disc disc = state.disc(m);
    const double minimal = minimal_corridor_heading(state.territory(), disc.center);
    for (std::size_t k = 0; k < headings; ++k) {
      const double rotation = wrap_angle(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(headings));
      for (const double multiple : config_.relocation_distances) {
        bool farther_fails = false;
        auto push = examine_relocation(state, m, minimal, rotation, multiple * maneuver, farther_fails);
        if (!push) {
          if (farther_fails) break;
          continue;
        }
        if (!state.finder().reachable(state.position(), push->start, state.index())) {
          break;  // the start place is the same for every distance
        }
        Child child;
        child.step = {*push, m, disc.center, state.position(), state.heading()};
        child.time = push_estimate(config_, state, *push, disc.radius);
        const Disc moved{push->object_final, disc.radius};
        for (const OutCandidate* entry : alone_blocks[m]) {
          child.unblocked += meets_push_area(state, *entry, moved) ? 0 : 1;
        }
        found.push_back(std::move(child));
      }
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Child& a, const Child& b) {
    return a.unblocked != b.unblocked ? a.unblocked > b.unblocked : a.time < b.time;
  });
  return found;
}

std::optional<double> RelocationSearch::unlocked_push(PlanningState& state, const std::vector<OutCandidate>& survey,
                                                      std::size_t moved) {
  std::optional<double> best;
  const auto consider = [&](std::size_t i, double rotation) {
    const double minimal = minimal_corridor_heading(state.territory(), state.disc(i).center);
    const OutCandidate entry = examine_push(state, i, minimal, rotation, config_.group_pushes);
    if (!entry.feasible || !state.finder().reachable(state.position(), entry.push.start, state.index())) {
      return;
    }
    const double time = push_estimate(config_, state, entry.push, state.disc(i).radius) -
                        config_.carried_credit * static_cast<double>(entry.carried.size());
    if (!best || time < *best) {
      best = time;
    }
  };
  for (const double rotation : rotations_) {
    consider(moved, rotation);
  }
  for (const OutCandidate& entry : survey) {
    if (entry.object == moved || !state.alive(entry.object)) {
      continue;
    }
    const bool blocked_by_it = entry.blockers.size() == 1 && entry.blockers[0] == moved;
    const bool unreachable = entry.feasible && !entry.reachable;
    if (blocked_by_it || unreachable) {
      consider(entry.object, entry.rotation);
    }
  }
  return best;
}

SearchResult RelocationSearch::run(PlanningState& state, const std::vector<OutCandidate>& root_survey,
                                   const MayRelocate& may_relocate) {
  SearchResult result;
  struct Node {
    std::vector<Step> steps;
    std::vector<OutCandidate> survey;
    double time = 0.0;
  };
  std::vector<Node> level;
  level.push_back({{}, root_survey, 0.0});
  bool cut_by_nodes = false;
  bool cut_by_depth = false;
  for (std::size_t depth = 1; depth <= config_.max_depth && !level.empty(); ++depth) {
    std::optional<Goal> best;
    struct Prospect {
      std::vector<Step> steps;
      double time;
      std::size_t unblocked;
    };
    std::vector<Prospect> next;
    for (const Node& node : level) {
      for (const Step& step : node.steps) apply(state, step);
      const std::vector<Child> options = children(state, node.survey, may_relocate);
      std::size_t tested = 0;
      for (const Child& child : options) {
        if (tested == config_.tests_per_state) {
          cut_by_nodes = true;  // untested relocations remain
          break;
        }
        if (result.nodes == config_.max_nodes) {
          cut_by_nodes = true;
          break;
        }
        ++tested;
        ++result.nodes;
        apply(state, child.step);
        const std::optional<double> unlocked = unlocked_push(state, node.survey, child.step.object);
        undo(state, child.step);
        std::vector<Step> steps = node.steps;
        steps.push_back(child.step);
        const double time = node.time + child.time;
        if (unlocked) {
          if (!best || time + *unlocked < best->time) {
            best = Goal{std::move(steps), time + *unlocked};
          }
        } else {
          next.push_back({std::move(steps), time, child.unblocked});
        }
      }
      for (auto step = node.steps.rbegin(); step != node.steps.rend(); ++step) undo(state, *step);
      if (result.nodes == config_.max_nodes) break;
    }
    if (best) {
      // The first relocation, with its path from where the robot stands now.
      Step first = best->steps.front();
      auto path = state.finder().find(state.position(), first.push.start, state.index());
      if (path) {
        first.push.path = std::move(*path);
        result.relocation = first.push;
        result.object = first.object;
        result.estimated_time = best->time;
        result.depth = best->steps.size();
        return result;
      }
    }
    if (result.nodes == config_.max_nodes) {
      cut_by_nodes = true;
      break;
    }
    if (depth == config_.max_depth) {
      cut_by_depth = cut_by_depth || !next.empty();
      break;
    }
    // The most promising states go on: most pushes freed, then least time.
    std::stable_sort(next.begin(), next.end(), [](const Prospect& a, const Prospect& b) {
      return a.unblocked != b.unblocked ? a.unblocked > b.unblocked : a.time < b.time;
    });
    if (next.size() > config_.beam) {
      next.resize(config_.beam);
    }
    level.clear();
    for (Prospect& candidate : next) {
      if (result.nodes == config_.max_nodes) {
        cut_by_nodes = true;
        break;
      }
      ++result.nodes;
      for (const Step& step : candidate.steps) apply(state, step);
      Node node{std::move(candidate.steps), survey(state), candidate.time};
      for (auto step = node.steps.rbegin(); step != node.steps.rend(); ++step) undo(state, *step);
      level.push_back(std::move(node));
    }
  }
  if (cut_by_nodes) {
    result.bound = "nodes";
  } else if (cut_by_depth) {
    result.bound = "depth";
  }
  return result;
}

}  // namespace terraclean::planning
