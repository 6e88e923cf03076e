#pragma once
/// Snapshots filled from the parts of a run: the executive and what it sees,
/// the camera tracker's detections, and the radio link's driver.

#include "terraclean/behavior/executive.hpp"
#include "terraclean/behavior/perception.hpp"
#include "terraclean/console/snapshot.hpp"
#include "terraclean/link/link_robot_driver.hpp"
#include "terraclean/vision/tracker.hpp"

namespace terraclean::console {

/// The executive's state, counts and push, and the robot and objects as
/// `view` has them (objects on the territory seen, those out gone).
/// Leaves elapsed, loop periods, link and mode for the caller.
Snapshot snapshot_of(const behavior::Executive& executive, const behavior::WorldView& view);

/// Replaces the snapshot's objects and the robot's staleness with what the
/// tracker holds: missed objects as unseen, those under the robot as hidden.
void mark_detections(Snapshot& snapshot, const vision::Detections& detections);

/// Makes `snapshot` the end of the simulated run `run` of `scenario`: its
/// final robot pose and objects (out ones gone), counts, outcome and reason,
/// mode ended, no push.
void mark_run_end(Snapshot& snapshot, const behavior::RunResult& run, const scenario::Scenario& scenario);

/// The link's health and the robot's last telemetry.
LinkStatus link_status_of(const link::LinkRobotDriver& driver);

}  // namespace terraclean::console
