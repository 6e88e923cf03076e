// ObservationImage draws what render_state() draws at observation size,
// without labels, title or scale bar, fitted into the image as image
// observations are: within the tolerance stated here, on every example,
// with objects moved, turned and pushed over the line.

#include "terraclean/render/observation_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "terraclean/render/run_picture.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/rng.hpp"

namespace terraclean::render {
namespace {

using geometry::Vec2;

/// The reference: render_state() at the image's width, scaled down with
/// INTER_AREA when too tall and centred on the margin colour, in RGB.
std::vector<std::uint8_t> reference(const scenario::Scenario& s, const std::vector<ObjectPlacement>& objects,
                                    const scenario::Pose& robot, int width, int height) {
  TopDownOptions options;
  options.width_px = width;
  options.labels = false;
  options.scale_bar = false;
  options.title = false;
  options.caption = false;
  std::vector<Vec2> positions;
  std::vector<double> angles;
  for (const ObjectPlacement& o : objects) {
    positions.push_back(o.position);
    angles.push_back(o.angle);
  }
  cv::Mat bgr = render_state(s, positions, angles, robot, {}, 0.0, options);
  const double scale = std::min(static_cast<double>(width) / bgr.cols, static_cast<double>(height) / bgr.rows);
  if (scale < 1.0) {
    cv::Mat smaller;
    cv::resize(bgr, smaller, cv::Size(), scale, scale, cv::INTER_AREA);
    bgr = smaller;
  }
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3);
  cv::Mat out(height, width, CV_8UC3, rgb.data());
  const cv::Vec3b margin = bgr.at<cv::Vec3b>(0, 0);
  out.setTo(cv::Scalar(margin[0], margin[1], margin[2]));
  bgr.copyTo(out(cv::Rect((width - bgr.cols) / 2, (height - bgr.rows) / 2, bgr.cols, bgr.rows)));
  cv::cvtColor(out, out, cv::COLOR_BGR2RGB);
  return rgb;
}

/// How far two images are apart, over every channel of every pixel.
struct Difference {
  double mean = 0.0;           ///< Mean absolute difference [levels of 255].
  double share_over_64 = 0.0;  ///< Share of channel values more than 64 levels apart.
};

Difference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0.0;
  std::size_t far = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const int d = std::abs(static_cast<int>(a[k]) - static_cast<int>(b[k]));
    sum += d;
    far += d > 64 ? 1 : 0;
  }
  return {sum / static_cast<double>(a.size()), static_cast<double>(far) / static_cast<double>(a.size())};
}

/// The documented tolerance (docs/environments.md, "Image observations"),
/// at 96 px and larger (the examples measure 0.6 to 1.8 levels, and 0.02 to
/// 0.35 % of the values):
/// a mean difference under 2 levels, and under 1 % of the values more
/// than 64 levels apart (edges that the two renderers antialias
/// differently by a fraction of a pixel).
void expect_within_tolerance(const Difference& d, const std::string& where) {
  EXPECT_LT(d.mean, 2.0) << where;
  EXPECT_LT(d.share_over_64, 0.01) << where;
}

/// The scenario's objects where they start, or moved and turned at random
/// by up to `spread` [m] (so that some cross the line).
std::vector<ObjectPlacement> placements(const scenario::Scenario& s, double spread, scenario::Rng& rng) {
  std::vector<ObjectPlacement> objects;
  for (const scenario::Object& o : s.objects) {
    objects.push_back({o.position + spread * Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)),
                       o.angle + (spread > 0.0 ? rng.uniform(-3.0, 3.0) : 0.0)});
  }
  return objects;
}

TEST(RenderObservationImage, LooksLikeTheRendererOnEveryExample) {
  scenario::Rng rng(7);
  for (const char* name : {"kegelring", "fig7", "fig9", "fig10", "fig12", "bench-push"}) {
    const scenario::Scenario s = scenario::load_scenario(name);
    const ObservationImage image(s, 96, 96);
    std::vector<std::uint8_t> ours(image.size());
    for (int k = 0; k < 6; ++k) {
      const std::vector<ObjectPlacement> objects = placements(s, k == 0 ? 0.0 : 0.4, rng);
      scenario::Pose robot = s.robot.pose;
      robot.heading += 0.9 * k;
      robot.position += 0.05 * k * Vec2(std::cos(k), std::sin(k));
      image.draw(objects, robot, ours);
      const std::string where = std::string(name) + ", state " + std::to_string(k);
      expect_within_tolerance(difference(ours, reference(s, objects, robot, 96, 96)), where);
    }
  }
}

TEST(RenderObservationImage, LooksLikeTheRendererAtOtherSizes) {
  scenario::Rng rng(3);
  const scenario::Scenario s = scenario::load_scenario("kegelring");
  for (const auto& [width, height] : {std::pair{96, 64}, {160, 120}, {120, 160}, {256, 256}}) {
    const ObservationImage image(s, width, height);
    std::vector<std::uint8_t> ours(image.size());
    const std::vector<ObjectPlacement> objects = placements(s, 0.2, rng);
    image.draw(objects, s.robot.pose, ours);
    expect_within_tolerance(difference(ours, reference(s, objects, s.robot.pose, width, height)),
                            std::to_string(width) + " x " + std::to_string(height));
  }
}

/// Images drawn one after another, as an episode draws them (objects that
/// stand still, one pushed, one moved and put back, all moved at once, a
/// box turned), are byte for byte what a new ObservationImage draws for
/// the same state: the kept object layer never shows a stale object.
TEST(RenderObservationImage, KeptObjectsGiveTheSameImageAsAWholeDraw) {
  scenario::Rng rng(11);
  for (const char* name : {"kegelring", "bench-push", "fig9"}) {
    const scenario::Scenario s = scenario::load_scenario(name);
    const ObservationImage kept(s, 96, 96);
    std::vector<std::uint8_t> ours(kept.size());
    std::vector<std::uint8_t> whole(kept.size());
    std::vector<ObjectPlacement> objects = placements(s, 0.0, rng);
    scenario::Pose robot = s.robot.pose;
    for (int k = 0; k < 60; ++k) {
      const std::size_t n = objects.size();
      const std::size_t pushed = static_cast<std::size_t>(k / 6) % n;
      if (k % 6 < 3) {
        objects[pushed].position += Vec2(0.01, 0.004);  // pushed for three images, then at rest
        objects[pushed].angle += 0.1;
      }
      if (k % 17 == 5) {
        const ObjectPlacement was = objects[0];
        objects[0].position += Vec2(0.05, 0.0);
        kept.draw(objects, robot, ours);
        objects[0] = was;  // back where the layer had it
      }
      if (k % 23 == 11) {
        objects = placements(s, 0.3, rng);
      }
      robot.heading += 0.2;
      robot.position += Vec2(0.003, -0.002);
      kept.draw(objects, robot, ours);
      const ObservationImage fresh(s, 96, 96);
      fresh.draw(objects, robot, whole);
      ASSERT_EQ(ours, whole) << name << ", image " << k;
    }
  }
}

TEST(RenderObservationImage, BadSizesAndCountsAreNamed) {
  const scenario::Scenario s = scenario::load_scenario("kegelring");
  EXPECT_THROW(ObservationImage(s, 8, 96), std::invalid_argument);
  EXPECT_THROW(ObservationImage(s, 96, 5000), std::invalid_argument);
  const ObservationImage image(s, 96, 96);
  std::vector<std::uint8_t> rgb(image.size());
  const std::vector<ObjectPlacement> too_few(s.objects.size() - 1);
  EXPECT_THROW(image.draw(too_few, s.robot.pose, rgb), std::invalid_argument);
  std::vector<std::uint8_t> small(image.size() - 3);
  scenario::Rng rng(1);
  EXPECT_THROW(image.draw(placements(s, 0.0, rng), s.robot.pose, small), std::invalid_argument);
}

}  // namespace
}  // namespace terraclean::render
