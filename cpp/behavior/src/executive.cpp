#include "terraclean/behavior/executive.hpp"

#include <algorithm>

#include "terraclean/planning/naive_push.hpp"

namespace terraclean::behavior {

namespace {

std::string describe_failures(const planning::Decision& decision) {
  std::string text = "no object can be pushed:";
  for (const auto& failure : decision.failures) {
    text += " " + failure.object + " (" + std::string(planning::to_string(failure.reason)) + ")";
  }
  return text;
}

/// How long the robot backs away when planning needs its circle clear [s].
constexpr double kRecoverTime = 0.5;

}  // namespace

bool valid_start(const scenario::Scenario& scenario, const WorldView& view) {
  const double radius = scenario.robot.circumradius();
  if (!scenario.territory.contains_disc({view.robot.position, radius})) {
    return false;
  }
  return std::none_of(view.objects.begin(), view.objects.end(), [&](const scenario::Object& object) {
    return (object.position - view.robot.position).norm() < object.radius + radius;
  });
}

planning::PushTimeModel push_time_model(const control::ControllerConfig& control, const scenario::Robot& robot) {
  planning::PushTimeModel model;
  model.drive_speed = std::min(control.cruise_speed, robot.max_speed);
  model.push_speed = std::min(control.push_speed, robot.max_speed);
  model.back_off_time = control.back_off_distance / control.back_off_speed + 0.1;
  return model;
}

namespace {

/// `config` with its planner timed at its own controller's speeds.
ExecutiveConfig timed(ExecutiveConfig config, const scenario::Robot& robot) {
  if (config.planner.algorithm == planning::Algorithm::extended) {
    config.planner.extended.time = push_time_model(config.control, robot);
  }
  return config;
}

}  // namespace

Executive::Executive(const scenario::Scenario& scenario, const ExecutiveConfig& config)
    : scenario_(scenario),
      config_(timed(config, scenario.robot)),
      planner_(config_.planner),
      skill_(scenario.robot, config_.skill()) {}

void Executive::begin(const WorldView& view) {
  result_ = {};
  result_.trajectory.push_back({view.time, view.robot});
  phase_ = Phase::plan;
  failures_.clear();
  recoveries_ = 0;
  stuck_since_ = -1.0;
  last_pose_ = view.robot;
  holding_ = false;
  last_reason_.clear();
  planner_.begin_run();
}

std::string_view Executive::state() const {
  switch (phase_) {
    case Phase::plan:
      return holding_ ? "hold" : "plan";
    case Phase::recover:
      return "recover";
    case Phase::skill:
      return skill_.phase_name();
    case Phase::done:
      return "done";
  }
  return "done";
}

void Executive::finish(RunOutcome outcome, std::string reason, const WorldView& view) {
  result_.outcome = outcome;
  result_.reason = std::move(reason);
  result_.sim_time = view.time;
  result_.final_pose = view.robot;
  phase_ = Phase::done;
  last_reason_ = std::string(to_string(outcome)) + (result_.reason.empty() ? "" : ": " + result_.reason);
}

std::optional<control::WheelSpeeds> Executive::tick(const WorldView& view) {
  if (phase_ == Phase::done) {
    return std::nullopt;
  }
  holding_ = false;
  if (result_.trajectory.back().time != view.time) {
    result_.path_length += (view.robot.position - last_pose_.position).norm();
    result_.trajectory.push_back({view.time, view.robot});
    last_pose_ = view.robot;
  }
  result_.sim_time = view.time;
  result_.final_pose = view.robot;
  if (view.time >= scenario_.time_limit) {
    finish(RunOutcome::timeout, "", view);
    return std::nullopt;
  }
  if (view.outside_for > config_.max_time_outside) {
    finish(RunOutcome::failed,
           "the robot was fully outside the territory for more than " + std::to_string(config_.max_time_outside) +
               " s",
           view);
    return std::nullopt;
  }
  if (view.robot_lost) {
    // Without a pose every command is a guess: stand still, and plan afresh
    // from wherever the robot is found again.
    if (phase_ == Phase::skill || phase_ == Phase::recover) {
      ++result_.replans;
      phase_ = Phase::plan;
    }
    holding_ = true;
    last_reason_ = "robot lost: standing still";
    return control::WheelSpeeds{0.0, 0.0};
  }
  for (;;) {
    if (phase_ == Phase::plan) {
      if (view.objects.empty()) {
        finish(RunOutcome::cleared, "", view);
        return std::nullopt;
      }
      scenario::Robot robot = scenario_.robot;
      robot.pose = view.robot;
      const planning::World world{scenario_.territory, view.objects};
      planning::Decision decision = config_.strategy == Strategy::naive ? planning::naive_push(world, robot)
                                                                         : planner_.next_push(world, robot);
      unchecked_ = false;
      if (!decision.push) {
        if (stuck_since_ < 0.0) {
          stuck_since_ = view.time;
        }
        if (view.settling && view.time - stuck_since_ < config_.settle_time) {
          // Perception may be wrong for a few frames: look again.
          holding_ = true;
          last_reason_ = "no push while perception settles: looking again";
          return control::WheelSpeeds{0.0, 0.0};
        }
        if (!valid_start(scenario_, view) && recoveries_ < 3) {
          // Planning needs the robot's circle clear; back away and try again.
          ++recoveries_;
          phase_ = Phase::recover;
          recover_began_ = view.time;
          last_reason_ = "no push from here: backing away";
          continue;
        }
        if (result_.pushes_unchecked < config_.contact_pushes) {
          // Nothing meets the conditions: change the layout by contact.
          planning::Decision contact = planning::naive_push(world, robot);
          if (contact.push) {
            decision = std::move(contact);
            unchecked_ = true;
            ++result_.pushes_unchecked;
          }
        }
        if (!decision.push) {
          finish(RunOutcome::impossible, describe_failures(decision), view);
          return std::nullopt;
        }
      }
      stuck_since_ = -1.0;
      skill_.start(*decision.push, view, unchecked_);
      counted_push_ = false;
      phase_ = Phase::skill;
      continue;
    }
    if (phase_ == Phase::recover) {
      if (view.time - recover_began_ >= kRecoverTime) {
        phase_ = Phase::plan;
        continue;
      }
      return control::WheelSpeeds{-config_.control.back_off_speed, -config_.control.back_off_speed};
    }
    // Phase::skill
    const std::optional<control::WheelSpeeds> wheels = skill_.update(view);
    if (skill_.pushing() && !counted_push_) {
      ++result_.pushes_attempted;
      counted_push_ = true;
    }
    if (wheels) {
      return wheels;
    }
    const std::string object = skill_.push().object;
    last_reason_ = "push of " + object + ": " + std::string(to_string(skill_.status()));
    switch (skill_.status()) {
      case SkillStatus::succeeded:
        ++result_.pushes_succeeded;
        phase_ = Phase::plan;
        break;
      case SkillStatus::push_failed:
        if (!unchecked_ && ++failures_[object] >= config_.max_failures_per_object) {
          finish(RunOutcome::failed, "pushing " + object + " failed " + std::to_string(failures_[object]) + " times",
                 view);
          return std::nullopt;
        }
        ++result_.replans;
        phase_ = Phase::plan;
        break;
      default:  // objects moved, or the approach took too long: plan again
        ++result_.replans;
        phase_ = Phase::plan;
        break;
    }
  }
}

RunResult Executive::run(Perception& perception, RobotDriver& driver, const RunProgress& progress) {
  WorldView view = perception.observe();
  begin(view);
  for (;;) {
    if (progress && !progress(view.time)) {
      finish(RunOutcome::stopped_by_operator, "stopped by the caller", view);
      break;
    }
    const std::optional<control::WheelSpeeds> wheels = tick(view);
    if (!wheels) {
      break;
    }
    driver.drive(*wheels);
    view = perception.observe();
  }
  return result_;
}

}  // namespace terraclean::behavior
