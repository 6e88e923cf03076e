#include "terraclean/render/run_picture.hpp"

#include <cstdio>
#include <string>

namespace terraclean::render {

namespace {

const cv::Scalar kTrajectory(205, 95, 0);    // blue, as plan paths
const cv::Scalar kCaption(40, 40, 40);

Canvas draw_state(const scenario::Scenario& scenario, const std::vector<Vec2>& object_positions,
                  const std::vector<double>& object_angles, const scenario::Pose& robot,
                  const std::vector<Vec2>& trajectory, const std::string& caption, const TopDownOptions& options) {
  scenario::Scenario moved = scenario;
  for (std::size_t i = 0; i < moved.objects.size() && i < object_positions.size(); ++i) {
    moved.objects[i].position = object_positions[i];
    if (i < object_angles.size()) {
      moved.objects[i].angle = object_angles[i];
    }
  }
  moved.robot.pose = robot;
  Canvas canvas = draw_scenario(moved, options);
  const int thickness = std::max(1, options.width_px / 400);
  canvas.polyline(trajectory, kTrajectory, thickness);
  // Below the title, clear of the scale bar.
  const double height = std::max(10.0, options.width_px / 40.0);
  if (options.caption) {
    canvas.text_px({10, static_cast<int>(3.2 * height) + 10}, caption, kCaption, height);
  }
  return canvas;
}

}  // namespace

cv::Mat render_run(const scenario::Scenario& scenario, const behavior::RunResult& run, const TopDownOptions& options) {
  std::vector<Vec2> positions;
  for (const auto& object : run.objects) {
    positions.push_back(object.final_position);
  }
  std::vector<Vec2> trajectory;
  for (const auto& point : run.trajectory) {
    trajectory.push_back(point.pose.position);
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "%s after %.1f s", std::string(behavior::to_string(run.outcome)).c_str(),
                run.sim_time);
  // Final box angles are not in the run result: boxes are drawn at their start angle.
  return draw_state(scenario, positions, {}, run.final_pose, trajectory, caption, options).image().clone();
}

cv::Mat render_state(const scenario::Scenario& scenario, const std::vector<Vec2>& object_positions,
                     const std::vector<double>& object_angles, const scenario::Pose& robot,
                     const std::vector<Vec2>& trajectory, double time, const TopDownOptions& options) {
  char caption[64];
  std::snprintf(caption, sizeof caption, "t = %.1f s", time);
  return draw_state(scenario, object_positions, object_angles, robot, trajectory, caption, options).image().clone();
}

cv::Mat render_simulator(const sim::Simulator& simulator, const std::vector<Vec2>& trajectory,
                         const TopDownOptions& options) {
  std::vector<Vec2> positions;
  std::vector<double> angles;
  for (const auto& state : simulator.objects()) {
    positions.push_back(state.position);
    angles.push_back(state.angle);
  }
  return render_state(simulator.scenario(), positions, angles, simulator.robot().pose, trajectory, simulator.time(),
                      options);
}

}  // namespace terraclean::render
