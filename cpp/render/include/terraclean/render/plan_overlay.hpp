#pragma once
/// A plan drawn over its scenario's top-down picture (docs/formats.md,
/// "Plan"): for every push in order, its corridor, the start place with F_MR,
/// the robot's path there, the push arrow to the object's final position and
/// the push number; the objects left behind, outlined with their reason; and,
/// in a strip below the picture, a caption with the outcome and a key.

#include <opencv2/core.hpp>
#include <string>

#include "terraclean/planning/plan.hpp"
#include "terraclean/render/canvas.hpp"
#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/scenario.hpp"

namespace terraclean::render {

/// Throws std::invalid_argument naming every push or remaining entry of
/// `plan` whose object id is not an object of `scenario`.
void require_plan_objects(const scenario::Scenario& scenario, const planning::Plan& plan);

/// The outcome and counts, e.g. "cleared: 8 pushes" or
/// "impossible: 3 pushed, 7 remaining".
std::string plan_caption(const planning::Plan& plan);

/// Draws `plan` over a canvas that already shows `scenario` (draw_scenario()),
/// then grows the canvas downwards by a strip with the caption and the key
/// (left out when the picture is too small for text: under about 440 px
/// square). Marks beyond the canvas are cut off; render_plan() first grows
/// the picture to hold them. Throws std::invalid_argument as
/// require_plan_objects().
void draw_plan(Canvas& canvas, const scenario::Scenario& scenario, const planning::Plan& plan);

/// The scenario's picture with `plan` drawn over it, grown where needed so
/// that every final object position and path point shows (by at most half
/// the view on each side), and the strip of draw_plan() below. A BGR, 8-bit,
/// 3-channel image.
cv::Mat render_plan(const scenario::Scenario& scenario, const planning::Plan& plan,
                    const TopDownOptions& options = {});

}  // namespace terraclean::render
