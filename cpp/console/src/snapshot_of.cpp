// Snapshots from the executive, the tracker and the link driver.

#include "terraclean/console/snapshot_of.hpp"

namespace terraclean::console {

Snapshot snapshot_of(const behavior::Executive& executive, const behavior::WorldView& view) {
  Snapshot snapshot;
  const behavior::RunResult& run = executive.result();
  snapshot.run_time = view.time;
  snapshot.robot = view.robot;
  snapshot.robot_lost = view.robot_lost;
  for (const scenario::Object& object : view.objects) {
    snapshot.objects.push_back({object.id, object.position, object.radius, ObjectState::seen});
  }
  for (const scenario::Object& object : view.gone) {
    snapshot.objects.push_back({object.id, object.position, object.radius, ObjectState::gone});
  }
  if (const planning::Push* push = executive.current_push()) {
    snapshot.push = *push;
  }
  snapshot.state = std::string(executive.state());
  snapshot.reason = executive.last_reason();
  snapshot.objects_left = view.objects.size();
  snapshot.pushes_attempted = run.pushes_attempted;
  snapshot.pushes_succeeded = run.pushes_succeeded;
  snapshot.replans = run.replans;
  return snapshot;
}

void mark_detections(Snapshot& snapshot, const vision::Detections& detections) {
  snapshot.objects.clear();
  for (const vision::TrackedObject& object : detections.objects) {
    ObjectState state = ObjectState::seen;
    if (!object.inside) {
      state = ObjectState::gone;
    } else if (object.hidden) {
      state = ObjectState::hidden;
    } else if (object.unseen > 0) {
      state = ObjectState::unseen;
    }
    snapshot.objects.push_back({object.id, object.position, object.radius, state});
  }
  snapshot.robot_stale = detections.robot && detections.robot->stale;
}

void mark_run_end(Snapshot& snapshot, const behavior::RunResult& run, const scenario::Scenario& scenario) {
  snapshot.run_time = run.sim_time;
  snapshot.robot = run.final_pose;
  snapshot.robot_lost = false;
  snapshot.robot_stale = false;
  snapshot.objects.clear();
  snapshot.objects_left = 0;
  for (const behavior::ObjectResult& object : run.objects) {
    double radius = 0.0;
    for (const scenario::Object& given : scenario.objects) {
      if (given.id == object.id) radius = given.radius;
    }
    snapshot.objects.push_back({object.id, object.final_position, radius,
                                object.removed ? ObjectState::gone : ObjectState::seen});
    snapshot.objects_left += object.removed ? 0 : 1;
  }
  snapshot.push.reset();
  snapshot.state = "done";
  snapshot.pushes_attempted = run.pushes_attempted;
  snapshot.pushes_succeeded = run.pushes_succeeded;
  snapshot.replans = run.replans;
  snapshot.mode = RunMode::ended;
  snapshot.outcome = std::string(behavior::to_string(run.outcome));
  snapshot.reason = run.reason;
}

LinkStatus link_status_of(const link::LinkRobotDriver& driver) {
  LinkStatus status;
  const link::LinkHealth& health = driver.health();
  const firmware::LinkCounters& counters = driver.counters();
  status.frames_ok = counters.frames_ok;
  status.bad_crc = counters.bad_crc;
  status.sequence_lost = counters.sequence_lost;
  status.commands_sent = health.commands_sent;
  status.telemetry_received = health.telemetry_received;
  status.overruns = health.overruns;
  status.since_telemetry = driver.since_telemetry();
  if (health.last_telemetry) {
    status.battery = health.last_telemetry->battery_mv / 1000.0;
    status.left_speed = health.last_telemetry->left_speed;
    status.right_speed = health.last_telemetry->right_speed;
  }
  return status;
}

}  // namespace terraclean::console
