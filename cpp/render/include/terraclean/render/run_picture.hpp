#pragma once
/// Pictures of a closed-loop run: the final state of the world with the
/// robot's trajectory drawn over it, and video frames of a running simulator.

#include <opencv2/core.hpp>

#include "terraclean/behavior/run.hpp"
#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/sim/simulator.hpp"

namespace terraclean::render {

/// `scenario` as it is at the end of `run` (objects where they ended, the
/// robot at its final pose), with the trajectory and a caption. BGR, 8-bit.
cv::Mat render_run(const scenario::Scenario& scenario, const behavior::RunResult& run,
                   const TopDownOptions& options = {});

/// `scenario` with its objects and robot moved to the given state, and the
/// trajectory so far; one video frame. BGR, 8-bit.
cv::Mat render_state(const scenario::Scenario& scenario, const std::vector<Vec2>& object_positions,
                     const std::vector<double>& object_angles, const scenario::Pose& robot,
                     const std::vector<Vec2>& trajectory, double time, const TopDownOptions& options = {});

/// render_state() of `simulator` now: its scenario with the objects and the
/// robot where the simulator has them, at its time.
cv::Mat render_simulator(const sim::Simulator& simulator, const std::vector<Vec2>& trajectory,
                         const TopDownOptions& options = {});

}  // namespace terraclean::render
