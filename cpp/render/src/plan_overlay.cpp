/// A plan drawn over its scenario's top-down picture.
///
/// Layers, bottom to top: the corridors, tinted (docs/model.md, Definition
/// 3), a relocation's in teal; the red rings of the objects left behind; for
/// each push the robot's path, the start place S with F_MR dashed around it
/// (Definitions 2 and 6), the push arrow and the object's final position as a
/// hollow circle (a relocation: a teal arrow that ends inside, at the dashed
/// target disc; a group push: a thin arrow for each object it carries out);
/// the push numbers; the reasons of the objects left behind. Each push starts
/// from where the plan has left its objects (a relocated one from its
/// target). Below the picture, a strip with the caption and a key, so that
/// they hide none of the plan. Sizes follow the picture, as in top_down.cpp,
/// so that small and large pictures look alike.

#include "terraclean/render/plan_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "terraclean/geometry/oriented_rect.hpp"
#include "terraclean/planning/kinematic_push.hpp"

namespace terraclean::render {
namespace {

using planning::Plan;
using planning::Push;
using planning::Remaining;

// Colours, BGR. The scenario uses grey, red (cans), teal (boxes), blue-grey
// (robot), amber (heading) and steel blue (F_MR); the plan adds these.
const cv::Scalar kCorridor(40, 205, 250);      // corridor tint: warm yellow
const cv::Scalar kCorridorEdge(0, 150, 215);   // corridor outline: gold
const cv::Scalar kPath(205, 95, 0);            // robot path, start place, its F_MR: strong blue
const cv::Scalar kPush(170, 20, 160);          // push arrow and final position: purple
const cv::Scalar kRelocation(150, 140, 0);     // a relocation's corridor, arrow and target: teal
const cv::Scalar kRemaining(0, 0, 225);        // objects left behind: red
const cv::Scalar kBadge(45, 45, 45);           // push number disc: near black
const cv::Scalar kBadgeText(255, 255, 255);
const cv::Scalar kCleared(0, 110, 0);          // caption of a cleared plan: green
const cv::Scalar kNotCleared(0, 0, 170);       // caption otherwise: dark red
const cv::Scalar kFooter(242, 242, 242);       // the strip with the caption and the key
const cv::Scalar kText(35, 35, 35);

/// How much of the corridor colour covers what is beneath.
constexpr double kCorridorOpacity = 0.3;
/// Text smaller than this [px] is not drawn by Canvas; the footer and the
/// push numbers are left out altogether below it.
constexpr double kMinTextPx = 6.0;
/// How far beyond the scenario's view render_plan() grows the picture at
/// most, as a fraction of the view's size on each side.
constexpr double kMaxGrowth = 0.5;

/// Picture-relative sizes [px].
struct Sizes {
  double unit;       ///< sqrt(width * height) of the picture [px].
  int thin;          ///< Thin lines: 2 px at 800 px, never under 1.
  int bold;          ///< Paths and arrows.
  double pad;        ///< Margin of the caption and key in the strip below.
  double metre_px;   ///< Pixels per metre.

  explicit Sizes(const Canvas& canvas)
      : unit(std::sqrt(static_cast<double>(canvas.image().cols) * canvas.image().rows)),
        thin(std::max(1, static_cast<int>(std::lround(unit / 400.0)))),
        bold(thin + 1),
        pad(std::round(std::max(3.0, 0.02 * unit))),
        metre_px(canvas.scale()) {}

  /// `px` pixels in metres.
  double metres(double px) const { return px / metre_px; }
};

/// The scenario's objects by id.
std::map<std::string, const scenario::Object*, std::less<>> objects_by_id(const scenario::Scenario& scenario) {
  std::map<std::string, const scenario::Object*, std::less<>> objects;
  for (const scenario::Object& object : scenario.objects) objects.emplace(object.id, &object);
  return objects;
}

/// The push's unit direction u.
Vec2 push_axis(const Push& push) { return geometry::unit_vector(push.direction); }

/// The corridor (Definition 3): from the object's centre `from` along u,
/// `corridor_length` long and `corridor_width` wide.
geometry::OrientedRect corridor_of(const Push& push, const Vec2& from) {
  const Vec2 end = from + push.corridor_length * push_axis(push);
  return geometry::OrientedRect::from_axis(from, end, push.corridor_width);
}

/// Where each object is when each push begins: the scenario's positions,
/// moved by the plan's relocations.
std::vector<std::map<std::string, Vec2, std::less<>>> positions_before(const scenario::Scenario& scenario,
                                                                       const Plan& plan) {
  std::map<std::string, Vec2, std::less<>> where;
  for (const scenario::Object& object : scenario.objects) where.emplace(object.id, object.position);
  std::vector<std::map<std::string, Vec2, std::less<>>> before;
  for (const Push& push : plan.pushes) {
    before.push_back(where);
    if (push.kind == planning::PushKind::relocate) where[push.object] = push.object_final;
  }
  return before;
}

/// A reason as words: "no_clear_corridor" becomes "no clear corridor".
std::string reason_words(planning::FailureReason reason) {
  std::string words(planning::to_string(reason));
  std::replace(words.begin(), words.end(), '_', ' ');
  return words;
}

/// The ring around an object left behind [m]: just outside its circle.
geometry::Disc remaining_ring(const scenario::Object& object, const Sizes& sizes) {
  return {object.position, object.radius + sizes.metres(1.5 * sizes.thin + 1.0)};
}

/// The push number in a dark disc beside the object, on the side of the
/// corridor away from the object's id label (which sits to its upper right).
void draw_push_number(Canvas& canvas, const Push& push, const Vec2& position, double radius, std::size_t number,
                      const Sizes& sizes) {
  const double text_px = 0.016 * sizes.unit;
  if (text_px < kMinTextPx) return;
  const std::string label = std::to_string(number);
  const cv::Size text = canvas.text_size(label, text_px);
  const double radius_px = std::max(0.85 * text_px, 0.5 * text.width + 0.3 * text_px);
  const Vec2 u = push_axis(push);
  Vec2 side(-u.y(), u.x());
  if (side.x() + side.y() > 0.0) side = -side;
  const Vec2 centre = position + side * (radius + sizes.metres(radius_px + 2.0 * sizes.thin));
  canvas.fill_disc({centre, sizes.metres(radius_px)}, kBadge);
  const cv::Point2d c = canvas.to_pixel(centre);
  canvas.text(canvas.to_world({c.x - 0.5 * text.width, c.y + 0.5 * text.height}), label, kBadgeText, text_px);
}

/// The reason an object was left behind, centred below its ring.
void draw_reason(Canvas& canvas, const Remaining& remaining, const scenario::Object& object, const Sizes& sizes) {
  const double text_px = 0.0135 * sizes.unit;
  const std::string label = reason_words(remaining.reason);
  const cv::Size text = canvas.text_size(label, text_px);
  const geometry::Disc ring = remaining_ring(object, sizes);
  const cv::Point2d below = canvas.to_pixel(ring.center - Vec2(0.0, ring.radius));
  canvas.text(canvas.to_world({below.x - 0.5 * text.width, below.y + sizes.thin + 3.0 + text.height}), label,
              kRemaining, text_px);
}

/// One key entry's mark, `swatch` pixels wide, from `left` at height `y` [px].
void draw_swatch(Canvas& canvas, std::size_t entry, double left, double y, double swatch, double row,
                 const Sizes& sizes) {
  const auto world = [&canvas](double x_px, double y_px) { return canvas.to_world({x_px, y_px}); };
  const double right = left + swatch;
  switch (entry) {
    case 0: {
      const geometry::OrientedRect band =
          geometry::OrientedRect::from_axis(world(left, y), world(right, y), sizes.metres(0.7 * row));
      canvas.fill_rect_translucent(band, kCorridor, kCorridorOpacity);
      canvas.stroke_rect(band, kCorridorEdge, 1);
      break;
    }
    case 1:
      canvas.polyline({world(left, y + 0.25 * row), world(left + 0.45 * swatch, y - 0.25 * row),
                       world(right, y + 0.1 * row)},
                      kPath, sizes.bold);
      break;
    case 2: {
      const Vec2 centre = world(0.5 * (left + right), y);
      canvas.stroke_disc({centre, sizes.metres(0.42 * row)}, kPath, 1, /*dashed=*/true);
      canvas.fill_disc({centre, sizes.metres(0.1 * row)}, kPath);
      break;
    }
    case 3:
      canvas.arrow(world(left, y), world(left + 0.62 * swatch, y), kPush, sizes.bold);
      canvas.stroke_disc({world(right - 0.22 * row, y), sizes.metres(0.22 * row)}, kPush, sizes.thin);
      break;
    case 4:
      canvas.stroke_disc({world(0.5 * (left + right), y), sizes.metres(0.28 * row)}, kRemaining, sizes.bold);
      break;
    default:
      canvas.arrow(world(left, y), world(left + 0.62 * swatch, y), kRelocation, sizes.bold);
      canvas.stroke_disc({world(right - 0.22 * row, y), sizes.metres(0.22 * row)}, kRelocation, sizes.thin,
                         /*dashed=*/true);
      break;
  }
}

/// A strip added below the picture, so that it hides none of the plan: the
/// caption (outcome and counts), then a key to the plan's marks, wrapped to
/// the picture's width. Left out of pictures too small for text.
void draw_footer(Canvas& canvas, const Plan& plan, const Sizes& sizes) {
  const double text_px = 0.016 * sizes.unit;
  const double caption_px = 0.021 * sizes.unit;
  if (text_px < kMinTextPx + 1.0) return;
  const bool relocations = std::any_of(plan.pushes.begin(), plan.pushes.end(), [](const Push& push) {
    return push.kind == planning::PushKind::relocate;
  });
  std::vector<std::string_view> entries{"corridor", "robot path", "start S and F_MR", "push, final position",
                                        "not pushed"};
  if (relocations) entries.push_back("relocation, target");
  const double row = 2.0 * text_px;
  const double swatch = 3.2 * text_px;
  const double gap = 0.6 * text_px;
  const double spacing = 1.6 * text_px;
  const double width = canvas.image().cols;

  // Where each entry goes: its left edge and its line.
  std::vector<std::pair<double, int>> places;
  double x = sizes.pad;
  int line = 0;
  for (const std::string_view entry : entries) {
    const double entry_width = swatch + gap + canvas.text_size(entry, text_px).width;
    if (x > sizes.pad && x + entry_width > width - sizes.pad) {
      x = sizes.pad;
      ++line;
    }
    places.emplace_back(x, line);
    x += entry_width + spacing;
  }
  const double caption_row = 1.8 * caption_px;
  const double margin = 0.5 * sizes.pad;
  const double strip = std::ceil(margin + caption_row + row * (line + 1) + margin);

  const double top = canvas.image().rows;
  const Vec2 view_min = canvas.to_world({0.0, top});
  const Vec2 view_max = canvas.to_world({width, 0.0});
  canvas.extend_to_include({Vec2(view_min.x(), view_min.y() - sizes.metres(strip)), view_max}, kFooter);

  const double caption_baseline = top + margin + 0.5 * (caption_row + caption_px);
  canvas.text_px({static_cast<int>(sizes.pad), static_cast<int>(std::lround(caption_baseline))}, plan_caption(plan),
                 plan.outcome == planning::Outcome::cleared ? kCleared : kNotCleared, caption_px);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto [left, entry_line] = places[i];
    const double y = top + margin + caption_row + row * (entry_line + 0.5);
    draw_swatch(canvas, i, left, y, swatch, row, sizes);
    canvas.text_px({static_cast<int>(std::lround(left + swatch + gap)), static_cast<int>(std::lround(y + 0.5 * text_px))},
                   entries[i], kText, text_px);
  }
}

/// Everything of `plan` that should show: final object positions with their
/// circles, path points, start places with F_MR, final robot positions [m].
geometry::Bounds plan_bounds(const scenario::Scenario& scenario, const Plan& plan) {
  const auto objects = objects_by_id(scenario);
  geometry::Bounds bounds = scenario.territory.bounds();
  const auto include = [&bounds](const Vec2& p, double radius) {
    bounds.min = bounds.min.cwiseMin(p - Vec2(radius, radius));
    bounds.max = bounds.max.cwiseMax(p + Vec2(radius, radius));
  };
  for (const Push& push : plan.pushes) {
    const auto found = objects.find(push.object);
    include(push.object_final, found != objects.end() ? found->second->radius : 0.0);
    include(push.start, scenario.robot.maneuver_radius);
    include(push.robot_final, 0.0);
    for (const Vec2& p : push.path) include(p, 0.0);
  }
  return bounds;
}

}  // namespace

void require_plan_objects(const scenario::Scenario& scenario, const Plan& plan) {
  const auto objects = objects_by_id(scenario);
  std::string unknown;
  const auto check = [&](const std::string& id, const std::string& path) {
    if (objects.find(id) == objects.end()) {
      unknown += (unknown.empty() ? "" : ", ") + path + " \"" + id + "\"";
    }
  };
  for (std::size_t i = 0; i < plan.pushes.size(); ++i) {
    check(plan.pushes[i].object, "/pushes/" + std::to_string(i));
    for (std::size_t k = 0; k < plan.pushes[i].carried.size(); ++k) {
      check(plan.pushes[i].carried[k], "/pushes/" + std::to_string(i) + "/carried/" + std::to_string(k));
    }
  }
  for (std::size_t i = 0; i < plan.remaining.size(); ++i) {
    check(plan.remaining[i].object, "/remaining/" + std::to_string(i));
  }
  if (!unknown.empty()) {
    throw std::invalid_argument("the plan names objects that scenario \"" + scenario.name + "\" does not have: " +
                                unknown);
  }
}

std::string plan_caption(const Plan& plan) {
  const std::size_t pushes = plan.pushes.size();
  const std::string outcome(planning::to_string(plan.outcome));
  if (plan.outcome == planning::Outcome::cleared && plan.remaining.empty()) {
    return outcome + ": " + std::to_string(pushes) + (pushes == 1 ? " push" : " pushes");
  }
  return outcome + ": " + std::to_string(pushes) + " pushed, " + std::to_string(plan.remaining.size()) +
         " remaining";
}

void draw_plan(Canvas& canvas, const scenario::Scenario& scenario, const Plan& plan) {
  require_plan_objects(scenario, plan);
  const auto objects = objects_by_id(scenario);
  const Sizes sizes(canvas);
  const double maneuver_radius = scenario.robot.maneuver_radius;

  const auto before = positions_before(scenario, plan);
  for (std::size_t i = 0; i < plan.pushes.size(); ++i) {
    const Push& push = plan.pushes[i];
    const bool relocation = push.kind == planning::PushKind::relocate;
    const geometry::OrientedRect corridor = corridor_of(push, before[i].at(push.object));
    canvas.fill_rect_translucent(corridor, relocation ? kRelocation : kCorridor, kCorridorOpacity);
    canvas.stroke_rect(corridor, relocation ? kRelocation : kCorridorEdge, 1);
  }
  for (const Remaining& remaining : plan.remaining) {
    canvas.stroke_disc(remaining_ring(*objects.at(remaining.object), sizes), kRemaining, sizes.bold);
  }
  for (std::size_t i = 0; i < plan.pushes.size(); ++i) {
    const Push& push = plan.pushes[i];
    const double radius = objects.at(push.object)->radius;
    const Vec2& from = before[i].at(push.object);
    canvas.polyline(push.path, kPath, sizes.bold);
    canvas.stroke_disc({push.start, maneuver_radius}, kPath, sizes.thin, /*dashed=*/true);
    canvas.fill_disc({push.start, sizes.metres(1.5 * sizes.bold)}, kPath);
    if (push.kind == planning::PushKind::relocate) {
      canvas.arrow(from, push.object_final, kRelocation, sizes.bold);
      canvas.stroke_disc({push.object_final, radius}, kRelocation, sizes.bold, /*dashed=*/true);
      continue;
    }
    canvas.arrow(from, push.object_final, kPush, sizes.bold);
    canvas.stroke_disc({push.object_final, radius}, kPush, sizes.thin);
    const double travel = (push.object_final - from).norm();
    for (const std::string& id : push.carried) {
      const geometry::Disc carried{before[i].at(id), objects.at(id)->radius};
      const Vec2 end = planning::carried_final({from, radius}, carried, push_axis(push), travel);
      canvas.arrow(carried.center, end, kPush, sizes.thin);
      canvas.stroke_disc({end, carried.radius}, kPush, sizes.thin);
    }
  }
  for (std::size_t i = 0; i < plan.pushes.size(); ++i) {
    const Push& push = plan.pushes[i];
    draw_push_number(canvas, push, before[i].at(push.object), objects.at(push.object)->radius, i + 1, sizes);
  }
  for (const Remaining& remaining : plan.remaining) {
    draw_reason(canvas, remaining, *objects.at(remaining.object), sizes);
  }
  draw_footer(canvas, plan, sizes);
}

cv::Mat render_plan(const scenario::Scenario& scenario, const Plan& plan, const TopDownOptions& options) {
  require_plan_objects(scenario, plan);
  Canvas canvas = draw_scenario(scenario, options);
  // The scenario's view, and at most kMaxGrowth of it more on each side: a
  // stray point far away must not make a giant picture.
  const cv::Mat& image = canvas.image();
  const Vec2 view_min = canvas.to_world({0.0, static_cast<double>(image.rows)});
  const Vec2 view_max = canvas.to_world({static_cast<double>(image.cols), 0.0});
  const Vec2 reach = kMaxGrowth * (view_max - view_min);
  geometry::Bounds wanted = plan_bounds(scenario, plan);
  const double pad = 4.0 / canvas.scale();  // keeps outlines whole
  wanted.min = (wanted.min - Vec2(pad, pad)).cwiseMax(view_min - reach);
  wanted.max = (wanted.max + Vec2(pad, pad)).cwiseMin(view_max + reach);
  const cv::Vec3b corner = image.at<cv::Vec3b>(0, 0);  // the background beyond the line
  canvas.extend_to_include(wanted, cv::Scalar(corner[0], corner[1], corner[2]));
  draw_plan(canvas, scenario, plan);
  return canvas.image();
}

}  // namespace terraclean::render
