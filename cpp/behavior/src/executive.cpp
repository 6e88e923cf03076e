#include "terraclean/behavior/executive.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <string>

#include "terraclean/control/path_follower.hpp"
#include "terraclean/control/positioner.hpp"
#include "terraclean/control/push_controller.hpp"
#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/planning/corridor.hpp"

namespace terraclean::behavior {

namespace {

enum class Phase { plan, approach, position, push, recover };

const scenario::Object* find_object(const WorldView& view, const std::string& id) {
  for (const auto* list : {&view.objects, &view.gone}) {
    for (const auto& object : *list) {
      if (object.id == id) {
        return &object;
      }
    }
  }
  return nullptr;
}

bool on_territory(const WorldView& view, const std::string& id) {
  return std::any_of(view.objects.begin(), view.objects.end(), [&](const auto& o) { return o.id == id; });
}

/// True if the robot's circumscribed circle at `pose` is a place the planner
/// can start a path from: inside the territory and clear of every object.
bool valid_start(const scenario::Scenario& scenario, const WorldView& view) {
  const double radius = scenario.robot.circumradius();
  if (!scenario.territory.contains_disc({view.robot.position, radius})) {
    return false;
  }
  return std::none_of(view.objects.begin(), view.objects.end(), [&](const scenario::Object& object) {
    return (object.position - view.robot.position).norm() < object.radius + radius;
  });
}

std::string describe_failures(const planning::Decision& decision) {
  std::string text = "no object can be pushed:";
  for (const auto& failure : decision.failures) {
    text += " " + failure.object + " (" + std::string(planning::to_string(failure.reason)) + ")";
  }
  return text;
}

}  // namespace

Executive::Executive(const scenario::Scenario& scenario, const ExecutiveConfig& config)
    : scenario_(scenario), config_(config) {}

RunResult Executive::run(Perception& perception, RobotDriver& driver, const RunProgress& progress) {
  RunResult result;
  planning::Planner planner(config_.planner);
  control::PathFollower follower(config_.control, scenario_.robot);
  control::Positioner positioner(config_.control, scenario_.robot);
  std::optional<control::PushController> pusher;

  Phase phase = Phase::plan;
  std::optional<planning::Push> push;
  std::map<std::string, Vec2> planned_at;  // where each object was when the push was planned
  std::map<std::string, std::size_t> failures;
  double phase_began = 0.0;
  int recoveries = 0;

  WorldView view = perception.observe();
  result.trajectory.push_back({view.time, view.robot});
  const auto finish = [&](RunOutcome outcome, std::string reason) {
    result.outcome = outcome;
    result.reason = std::move(reason);
  };
  const auto replan = [&] {
    ++result.replans;
    phase = Phase::plan;
  };
  const auto moved_since_planning = [&] {
    return std::any_of(view.objects.begin(), view.objects.end(), [&](const scenario::Object& object) {
      const auto it = planned_at.find(object.id);
      return it != planned_at.end() && (object.position - it->second).norm() > config_.moved_tolerance;
    });
  };

  for (;;) {
    if (view.time >= scenario_.time_limit || (progress && !progress(view.time))) {
      finish(RunOutcome::timeout, "");
      break;
    }
    if (view.outside_for > config_.max_time_outside) {
      finish(RunOutcome::failed, "the robot was fully outside the territory for more than " +
                                     std::to_string(config_.max_time_outside) + " s");
      break;
    }
    control::WheelSpeeds wheels;
    if (phase == Phase::plan) {
      if (view.objects.empty()) {
        finish(RunOutcome::cleared, "");
        break;
      }
      scenario::Robot robot = scenario_.robot;
      robot.pose = view.robot;
      const planning::Decision decision =
          planner.next_push(planning::World{scenario_.territory, view.objects}, robot);
      if (!decision.push) {
        if (!valid_start(scenario_, view) && recoveries < 3) {
          // Planning needs the robot's circle clear; back away and try again.
          ++recoveries;
          phase = Phase::recover;
          phase_began = view.time;
          continue;
        }
        finish(RunOutcome::impossible, describe_failures(decision));
        break;
      }
      push = decision.push;
      planned_at.clear();
      for (const auto& object : view.objects) {
        planned_at[object.id] = object.position;
      }
      follower.start(push->path);
      phase = Phase::approach;
      phase_began = view.time;
      continue;
    }
    if (phase == Phase::recover) {
      if (view.time - phase_began >= 0.5) {
        phase = Phase::plan;
        continue;
      }
      wheels = {-config_.control.back_off_speed, -config_.control.back_off_speed};
    } else if (phase == Phase::approach || phase == Phase::position) {
      if (moved_since_planning() || view.time - phase_began > config_.path_time_limit) {
        replan();
        continue;
      }
      if (phase == Phase::approach) {
        wheels = follower.update(view.robot);
        if (follower.done()) {
          positioner.start(push->direction);
          phase = Phase::position;
        }
      } else {
        wheels = positioner.update(view.robot);
        if (positioner.done()) {
          const scenario::Object* target = find_object(view, push->object);
          const Vec2 u = geometry::unit_vector(push->direction);
          const Vec2 origin = target->position;
          const double pushed_to = (push->object_final - origin).dot(u) - target->radius - 0.5 * scenario_.robot.footprint.length;
          // Back up at least as far as the plan's robot_final, so that the
          // robot's circle is inside again for the next path.
          control::ControllerConfig config = config_.control;
          config.back_off_distance = std::max(config.back_off_distance, pushed_to - (push->robot_final - origin).dot(u) + 0.01);
          pusher.emplace(config, scenario_.robot);
          pusher->start({origin, u, target->radius, pushed_to});
          ++result.pushes_attempted;
          phase = Phase::push;
          phase_began = view.time;
        }
      }
    } else if (phase == Phase::push) {
      const scenario::Object* target = find_object(view, push->object);
      wheels = pusher->update(view.robot, target->position);
      // A push that takes this long is stuck (the robot blocked): a failure.
      if (pusher->finished() || view.time - phase_began > config_.path_time_limit) {
        if (!on_territory(view, push->object)) {
          ++result.pushes_succeeded;
          phase = Phase::plan;
        } else if (++failures[push->object] >= config_.max_failures_per_object) {
          finish(RunOutcome::failed, "pushing " + push->object + " failed " + std::to_string(failures[push->object]) +
                                         " times");
          break;
        } else {
          replan();
        }
        continue;
      }
    }
    const Vec2 before = view.robot.position;
    driver.drive(wheels);
    view = perception.observe();
    result.path_length += (view.robot.position - before).norm();
    result.trajectory.push_back({view.time, view.robot});
  }
  result.sim_time = view.time;
  result.final_pose = view.robot;
  return result;
}

}  // namespace terraclean::behavior
