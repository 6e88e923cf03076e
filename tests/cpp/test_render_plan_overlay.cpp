// Plan pictures: the marks of a plan where they belong, in their colours,
// over an otherwise unchanged scenario picture; the strip below with the
// caption; a picture grown to hold final positions beyond the view;
// and deterministic bytes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "terraclean/render/plan_overlay.hpp"

namespace terraclean::render {
namespace {

using geometry::ConvexRegion;
using planning::FailureReason;
using planning::Outcome;
using planning::Plan;
using planning::Push;
using scenario::Scenario;

// The overlay's colours (plan_overlay.cpp), BGR.
const cv::Vec3b kPathColour(205, 95, 0);
const cv::Vec3b kPushColour(170, 20, 160);
const cv::Vec3b kRemainingColour(0, 0, 225);

constexpr double kManeuverRadius = 0.11;

Scenario ring_scenario() {
  Scenario s;
  s.name = "plan-overlay";
  s.territory = ConvexRegion::circle({0.0, 0.0}, 0.5);
  s.line_width = 0.05;
  s.robot.pose = {{-0.3, -0.2}, 0.0};
  s.robot.maneuver_radius = kManeuverRadius;
  s.objects.push_back({.id = "a", .position = {0.25, 0.0}, .radius = 0.035});
  s.objects.push_back({.id = "b", .position = {-0.2, 0.25}, .radius = 0.035});
  return s;
}

/// Object "a" pushed out along +x; "b" left behind.
Plan ring_plan() {
  Plan plan;
  plan.outcome = Outcome::impossible;
  Push push;
  push.object = "a";
  push.direction = 0.0;
  push.start = {0.25 - (0.035 + kManeuverRadius), 0.0};
  push.corridor_length = 0.25;
  push.corridor_width = 2.0 * kManeuverRadius;
  push.path = {{-0.3, -0.2}, {0.0, -0.15}, push.start};
  push.object_final = {0.5 + 0.035 + 1e-6, 0.0};
  push.robot_final = {0.5 - 0.075, 0.0};
  plan.pushes = {push};
  plan.remaining = {{"b", FailureReason::no_path}};
  return plan;
}

/// The picture's pixel mapping when it has the scenario picture's view.
Canvas scenario_canvas(const Scenario& s) { return draw_scenario(s); }

cv::Vec3b pixel(const cv::Mat& image, const Canvas& view, const Vec2& p) {
  const cv::Point2d px = view.to_pixel(p);
  const int u = std::clamp(static_cast<int>(std::floor(px.x)), 0, image.cols - 1);
  const int v = std::clamp(static_cast<int>(std::floor(px.y)), 0, image.rows - 1);
  return image.at<cv::Vec3b>(v, u);
}

int distance(const cv::Vec3b& a, const cv::Vec3b& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

/// The smallest colour distance to `colour` within `reach` pixels of `p`.
int nearest_match(const cv::Mat& image, const Canvas& view, const Vec2& p, const cv::Vec3b& colour, int reach = 1) {
  const cv::Point2d px = view.to_pixel(p);
  int best = std::numeric_limits<int>::max();
  for (int dv = -reach; dv <= reach; ++dv) {
    for (int du = -reach; du <= reach; ++du) {
      const int u = static_cast<int>(std::floor(px.x)) + du;
      const int v = static_cast<int>(std::floor(px.y)) + dv;
      if (u >= 0 && v >= 0 && u < image.cols && v < image.rows) {
        best = std::min(best, distance(image.at<cv::Vec3b>(v, u), colour));
      }
    }
  }
  return best;
}

TEST(RenderPlanOverlay, ScenarioViewWithAStripBelow) {
  const Scenario s = ring_scenario();
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, ring_plan());
  EXPECT_EQ(planned.type(), CV_8UC3);
  EXPECT_EQ(planned.cols, bare.cols);
  EXPECT_GT(planned.rows, bare.rows + 40);
  EXPECT_LT(planned.rows, bare.rows + 160);
  // The strip is light, and the scenario's corners above it are unchanged.
  EXPECT_EQ(planned.at<cv::Vec3b>(planned.rows - 1, planned.cols - 1), cv::Vec3b(242, 242, 242));
  EXPECT_EQ(planned.at<cv::Vec3b>(bare.rows - 1, bare.cols - 1), bare.at<cv::Vec3b>(bare.rows - 1, bare.cols - 1));
  EXPECT_EQ(planned.at<cv::Vec3b>(0, bare.cols - 1), bare.at<cv::Vec3b>(0, bare.cols - 1));
}

TEST(RenderPlanOverlay, CaptionInTheStripHasTheOutcomeColour) {
  const Scenario s = ring_scenario();
  const int scenario_rows = render_scenario(s).rows;
  // Pixels of the strip's upper half (the caption's line) leaning to a colour.
  const auto leaning = [scenario_rows](const cv::Mat& image, int channel) {
    int count = 0;
    const int caption_end = scenario_rows + (image.rows - scenario_rows) / 3;
    for (int v = scenario_rows; v < caption_end; ++v) {
      for (int u = 0; u < image.cols / 2; ++u) {
        const cv::Vec3b c = image.at<cv::Vec3b>(v, u);
        const int others = channel == 1 ? std::max(c[0], c[2]) : std::max(c[0], c[1]);
        count += c[channel] - others > 40 ? 1 : 0;
      }
    }
    return count;
  };
  const cv::Mat impossible = render_plan(s, ring_plan());
  EXPECT_GT(leaning(impossible, 2), 100);  // red
  EXPECT_EQ(leaning(impossible, 1), 0);
  Plan cleared = ring_plan();
  cleared.outcome = Outcome::cleared;
  cleared.remaining.clear();
  const cv::Mat done = render_plan(s, cleared);
  EXPECT_GT(leaning(done, 1), 100);  // green
  EXPECT_EQ(leaning(done, 2), 0);
}

TEST(RenderPlanOverlay, CorridorIsTintedAndUntouchedFloorIsNot) {
  const Scenario s = ring_scenario();
  const Canvas view = scenario_canvas(s);
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, ring_plan());
  // Inside the corridor, off its axis (the arrow) and away from the object.
  const Vec2 in_corridor(0.36, 0.07);
  const cv::Vec3b before = pixel(bare, view, in_corridor);
  const cv::Vec3b after = pixel(planned, view, in_corridor);
  EXPECT_GT(distance(before, after), 30) << before << " -> " << after;
  EXPECT_LT(after[0], before[0] - 30);  // yellow takes blue away
  EXPECT_GT(after[2], 200);             // and keeps red
  // Floor far from every mark, and the object left behind, are unchanged.
  for (const Vec2& p : {Vec2(-0.35, 0.05), Vec2(0.1, 0.35), Vec2(-0.2, 0.25)}) {
    EXPECT_EQ(pixel(planned, view, p), pixel(bare, view, p)) << p.transpose();
  }
}

TEST(RenderPlanOverlay, PathPixelsHaveThePathColour) {
  const Scenario s = ring_scenario();
  const Canvas view = scenario_canvas(s);
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, ring_plan());
  const std::vector<Vec2> path = ring_plan().pushes[0].path;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (const double t : {0.35, 0.5, 0.65}) {
      const Vec2 p = path[k] + t * (path[k + 1] - path[k]);
      EXPECT_LE(nearest_match(planned, view, p, kPathColour), 12) << p.transpose();
      EXPECT_GT(nearest_match(bare, view, p, kPathColour), 150) << p.transpose();
    }
  }
  // The start place: a dot, and F_MR dashed around it (some of it drawn).
  EXPECT_LE(nearest_match(planned, view, ring_plan().pushes[0].start, kPathColour), 12);
  int drawn = 0;
  for (int k = 0; k < 36; ++k) {
    const double angle = 0.1 + k * 2.0 * std::acos(-1.0) / 36.0;
    const Vec2 on_circle = ring_plan().pushes[0].start + kManeuverRadius * Vec2(std::cos(angle), std::sin(angle));
    drawn += nearest_match(planned, view, on_circle, kPathColour) <= 60 ? 1 : 0;
  }
  EXPECT_GT(drawn, 8);
  EXPECT_LT(drawn, 34);  // dashed, not solid
}

TEST(RenderPlanOverlay, PushArrowAndFinalPositionHaveThePushColour) {
  const Scenario s = ring_scenario();
  const Canvas view = scenario_canvas(s);
  const cv::Mat planned = render_plan(s, ring_plan());
  const Plan plan = ring_plan();
  EXPECT_LE(nearest_match(planned, view, {0.4, 0.0}, kPushColour), 12);  // the arrow's shaft
  const Vec2 final = plan.pushes[0].object_final;
  EXPECT_LE(nearest_match(planned, view, final + Vec2(0.0, 0.035), kPushColour), 40);  // the hollow circle
  EXPECT_LE(nearest_match(planned, view, final + Vec2(0.0, -0.035), kPushColour), 40);
  EXPECT_GT(nearest_match(planned, view, final + Vec2(0.0, 0.02), kPushColour), 150);  // hollow inside
}

TEST(RenderPlanOverlay, RemainingObjectIsOutlinedInRed) {
  const Scenario s = ring_scenario();
  const Canvas view = scenario_canvas(s);
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, ring_plan());
  const double ring_radius = 0.035 + 4.0 / view.scale();  // 1.5 * 2 px + 1 px beyond the object
  int red = 0;
  for (int k = 0; k < 12; ++k) {
    const double angle = 0.2 + k * 2.0 * std::acos(-1.0) / 12.0;
    const Vec2 p = s.objects[1].position + ring_radius * Vec2(std::cos(angle), std::sin(angle));
    red += nearest_match(planned, view, p, kRemainingColour) <= 30 ? 1 : 0;
    EXPECT_GT(nearest_match(bare, view, p, kRemainingColour), 30) << "no red ring in the bare picture";
  }
  EXPECT_GE(red, 11);
  // The pushed object has none.
  int red_around_pushed = 0;
  for (int k = 0; k < 12; ++k) {
    const double angle = 0.2 + k * 2.0 * std::acos(-1.0) / 12.0;
    const Vec2 p = s.objects[0].position + ring_radius * Vec2(std::cos(angle), std::sin(angle));
    red_around_pushed += nearest_match(planned, view, p, kRemainingColour) <= 30 ? 1 : 0;
  }
  EXPECT_EQ(red_around_pushed, 0);
  // Its reason is written below it, in red: anti-aliased strokes, so count
  // the pixels turned reddish there.
  int red_text = 0;
  const cv::Point2d from = view.to_pixel({-0.3, 0.21});
  const cv::Point2d to = view.to_pixel({-0.1, 0.16});
  for (int v = static_cast<int>(from.y); v <= static_cast<int>(to.y); ++v) {
    for (int u = static_cast<int>(from.x); u <= static_cast<int>(to.x); ++u) {
      const cv::Vec3b c = planned.at<cv::Vec3b>(v, u);
      red_text += c[2] - std::max(c[0], c[1]) > 80 && c != bare.at<cv::Vec3b>(v, u) ? 1 : 0;
    }
  }
  EXPECT_GT(red_text, 40);
}

TEST(RenderPlanOverlay, PictureGrowsToHoldFinalPositionsBeyondTheView) {
  Scenario s = ring_scenario();
  s.line_width = 0.01;
  s.objects[0].radius = 0.12;  // its final circle reaches 0.74 m, the view 0.59 m
  Plan plan = ring_plan();
  plan.pushes[0].start = {0.25 - (0.12 + kManeuverRadius), 0.0};
  plan.pushes[0].path.back() = plan.pushes[0].start;
  plan.pushes[0].object_final = {0.5 + 0.12 + 1e-6, 0.0};
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, plan);
  EXPECT_GT(planned.cols, bare.cols);
  EXPECT_LT(planned.rows, bare.rows + 160);  // only the strip below
  // Grown on the right only: the left part has the same mapping.
  const Canvas view = scenario_canvas(s);
  EXPECT_LE(nearest_match(planned, view, plan.pushes[0].object_final + Vec2(0.12, 0.0), kPushColour), 40);
  EXPECT_EQ(pixel(planned, view, {-0.35, 0.05}), pixel(bare, view, {-0.35, 0.05}));
  // The new strip is background.
  const cv::Vec3b corner = bare.at<cv::Vec3b>(0, 0);
  EXPECT_EQ(planned.at<cv::Vec3b>(0, planned.cols - 1), corner);
}

TEST(RenderPlanOverlay, StrayPointsDoNotMakeAGiantPicture) {
  const Scenario s = ring_scenario();
  Plan plan = ring_plan();
  plan.pushes[0].path.push_back({1000.0, -1000.0});
  const cv::Mat bare = render_scenario(s);
  const cv::Mat planned = render_plan(s, plan);
  EXPECT_LE(planned.cols, 2 * bare.cols + 2);
  EXPECT_LE(planned.rows, 2 * bare.rows + bare.rows / 4);  // and the strip
}

TEST(RenderPlanOverlay, DrawPlanOnAScenarioCanvasAddsOnlyTheStrip) {
  const Scenario s = ring_scenario();
  Canvas canvas = draw_scenario(s);
  const cv::Size before = canvas.image().size();
  const cv::Point2d centre = canvas.to_pixel({0.0, 0.0});
  draw_plan(canvas, s, ring_plan());
  EXPECT_EQ(canvas.image().cols, before.width);
  EXPECT_GT(canvas.image().rows, before.height);
  EXPECT_EQ(canvas.to_pixel({0.0, 0.0}), centre);
  EXPECT_EQ(cv::norm(canvas.image(), render_plan(s, ring_plan()), cv::NORM_INF), 0.0);
}

TEST(RenderPlanOverlay, BytesAreDeterministic) {
  const Scenario s = ring_scenario();
  std::vector<uchar> first;
  std::vector<uchar> second;
  ASSERT_TRUE(cv::imencode(".png", render_plan(s, ring_plan()), first));
  ASSERT_TRUE(cv::imencode(".png", render_plan(s, ring_plan()), second));
  EXPECT_EQ(first, second);
}

TEST(RenderPlanOverlay, SmallPicturesAndEmptyPlansDraw) {
  const Scenario s = ring_scenario();
  TopDownOptions small;
  small.width_px = 96;
  const cv::Mat tiny = render_plan(s, ring_plan(), small);
  const cv::Mat tiny_bare = render_scenario(s, small);
  EXPECT_EQ(tiny.size(), tiny_bare.size());  // no strip: no room for text
  EXPECT_GT(cv::norm(tiny, tiny_bare, cv::NORM_L1), 0.0);
  const cv::Mat nothing = render_plan(s, Plan{});
  const cv::Mat bare = render_scenario(s);
  EXPECT_EQ(nothing.cols, bare.cols);
  EXPECT_EQ(cv::norm(nothing(cv::Rect(0, 0, bare.cols, bare.rows)), bare, cv::NORM_INF), 0.0);
}

TEST(RenderPlanOverlay, UnknownObjectIdsAreNamed) {
  const Scenario s = ring_scenario();
  Plan plan = ring_plan();
  plan.pushes[0].object = "ghost";
  plan.remaining[0].object = "phantom";
  try {
    render_plan(s, plan);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "the plan names objects that scenario \"plan-overlay\" does not have: /pushes/0 \"ghost\", "
                 "/remaining/0 \"phantom\"");
  }
  EXPECT_NO_THROW(require_plan_objects(s, ring_plan()));
}

TEST(RenderPlanOverlay, CaptionGivesOutcomeAndCounts) {
  Plan plan;
  EXPECT_EQ(plan_caption(plan), "cleared: 0 pushes");
  plan.pushes.resize(1);
  EXPECT_EQ(plan_caption(plan), "cleared: 1 push");
  plan.pushes.resize(8);
  EXPECT_EQ(plan_caption(plan), "cleared: 8 pushes");
  plan.outcome = Outcome::impossible;
  plan.pushes.resize(3);
  plan.remaining.resize(7);
  EXPECT_EQ(plan_caption(plan), "impossible: 3 pushed, 7 remaining");
  plan.outcome = Outcome::cancelled;
  EXPECT_EQ(plan_caption(plan), "cancelled: 3 pushed, 7 remaining");
}

}  // namespace
}  // namespace terraclean::render
