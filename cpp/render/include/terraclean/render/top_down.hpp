#pragma once
/// Top-down pictures of a scenario: the floor, the boundary line at its real
/// width, the objects with their ids, and the robot with its heading and
/// manoeuvre disc, plus a scale bar.

#include <opencv2/core.hpp>
#include <string>

#include "terraclean/render/canvas.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::render {

/// What a top-down picture shows.
struct TopDownOptions {
  int width_px = 800;         ///< Image width [px]; the height follows the territory's aspect.
  bool labels = true;         ///< Object ids next to the objects.
  bool maneuver_disc = true;  ///< The robot's manoeuvre disc F_MR, dashed.
  bool scale_bar = true;      ///< A scale bar in the lower-left corner.
  bool title = true;          ///< The scenario name in the upper-left corner.
  bool caption = true;        ///< render_run, render_state: the outcome or time below the title.
};

/// Draws the scenario onto a new canvas sized for it.
Canvas draw_scenario(const scenario::Scenario& scenario, const TopDownOptions& options = {});

/// The picture as a BGR, 8-bit, 3-channel image.
cv::Mat render_scenario(const scenario::Scenario& scenario, const TopDownOptions& options = {});

/// Encodes `image` as PNG and writes it atomically. Throws std::runtime_error
/// naming the path on failure.
void save_png(const cv::Mat& image, const std::string& path);

}  // namespace terraclean::render
