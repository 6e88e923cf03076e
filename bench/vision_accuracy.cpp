// The detector's accuracy against ground truth over noise levels
// (CameraNoise::scaled: 0 clean, 1 moderate) for a camera straight above
// the Kegelring and one tilted 20 degrees with distortion, over random
// layouts (circle and square territories, cans and boxes). Prints the median
// and largest errors and the failures per level, and the first level at
// which detection fails.
//
//   build/.../bench/bench_vision_accuracy [layouts]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "terraclean/scenario/generator.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/camera_renderer.hpp"
#include "terraclean/vision/detector.hpp"

namespace {

using namespace terraclean;
using namespace terraclean::vision;

/// A random layout: even seeds a 0.5 m circle, odd seeds a 0.8 m square;
/// every third object a box.
scenario::Scenario layout(std::uint64_t seed) {
  scenario::GeneratorOptions options;
  options.seed = seed;
  options.objects = 8;
  options.territory = seed % 2 == 0 ? scenario::TerritoryShape::circle : scenario::TerritoryShape::square;
  options.territory_size = seed % 2 == 0 ? 0.5 : 0.8;
  options.radius_min = 0.025;
  options.radius_max = 0.045;
  options.min_gap = 0.01;
  options.robot_gap = 0.01;
  scenario::Scenario scene = scenario::generate(options);
  for (std::size_t k = 2; k < scene.objects.size(); k += 3) {
    scenario::Object& object = scene.objects[k];
    const double corner = 35.0 * std::numbers::pi / 180.0;
    object.shape = scenario::ObjectShape::box;
    object.size = {2.0 * object.radius * std::cos(corner), 2.0 * object.radius * std::sin(corner)};
    object.angle = 0.7 * static_cast<double>(k + seed);
  }
  return scene;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double largest(const std::vector<double>& values) {
  return values.empty() ? std::nan("") : *std::max_element(values.begin(), values.end());
}

struct Sweep {
  std::vector<double> center, radius, robot_position, robot_heading, territory;
  int objects = 0, missed = 0, extra = 0, robot_missed = 0, territory_missed = 0;
  double total_ms = 0.0;
  int frames = 0;

  int failures() const { return missed + extra + robot_missed + territory_missed; }
};

void measure(const scenario::Scenario& scene, const FrameDetections& found, Sweep& sweep) {
  std::vector<bool> used(found.objects.size(), false);
  for (const scenario::Object& object : scene.objects) {
    ++sweep.objects;
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < found.objects.size(); ++i) {
      const double d = (found.objects[i].position - object.position).norm();
      if (!used[i] && d < 0.03 && (!best || d < (found.objects[*best].position - object.position).norm())) best = i;
    }
    if (!best) {
      ++sweep.missed;
      continue;
    }
    used[*best] = true;
    sweep.center.push_back((found.objects[*best].position - object.position).norm());
    sweep.radius.push_back(std::abs(found.objects[*best].radius - object.radius));
  }
  sweep.extra += static_cast<int>(std::count(used.begin(), used.end(), false));
  if (found.robot) {
    sweep.robot_position.push_back((found.robot->position - scene.robot.pose.position).norm());
    sweep.robot_heading.push_back(
        std::abs(std::remainder(found.robot->heading - scene.robot.pose.heading, 2.0 * std::numbers::pi)));
  } else {
    ++sweep.robot_missed;
  }
  const geometry::ConvexRegion& truth = scene.territory;
  if (!found.territory || found.territory->is_circle() != truth.is_circle() ||
      found.territory->vertices().size() != truth.vertices().size()) {
    ++sweep.territory_missed;
  } else if (truth.is_circle()) {
    sweep.territory.push_back((found.territory->center() - truth.center()).norm() +
                              std::abs(found.territory->radius() - truth.radius()));
  } else {
    for (const Vec2& v : truth.vertices()) {
      double nearest = 1e9;
      for (const Vec2& w : found.territory->vertices()) nearest = std::min(nearest, (v - w).norm());
      sweep.territory.push_back(nearest);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int layouts = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::vector<double> levels{0.0, 0.5, 1.0, 2.0, 4.0, 8.0};
  std::printf("errors in mm (median / max); heading in degrees; territory: circle |dc|+|dr|, square vertices\n");
  for (const bool tilted : {false, true}) {
    OverheadView view;
    if (tilted) {
      view.tilt = 20.0 * std::numbers::pi / 180.0;
      view.distortion.k1 = -0.08;
      view.distortion.k2 = 0.02;
    }
    const PinholeCamera camera = PinholeCamera::overhead(view);
    std::printf("\ncamera: %s\n", tilted ? "tilted 20 deg, k1 -0.08, k2 0.02" : "straight down");
    std::printf("%5s | %13s | %13s | %13s | %13s | %13s | %s\n", "level", "centre", "radius", "robot pos",
                "robot head", "territory", "failures (missed/extra/robot/territory) of objects, ms/frame");
    std::optional<double> failing;
    for (const double level : levels) {
      Sweep sweep;
      for (int k = 0; k < layouts; ++k) {
        const std::uint64_t seed = static_cast<std::uint64_t>(k + 1);
        const scenario::Scenario scene = layout(seed);
        DetectorConfig config;
        config.marker_size = scene.robot.marker_size;
        config.robot_footprint = scene.robot.footprint;
        config.line_width = scene.line_width;
        Detector detector(Calibration::of(camera), config);
        const CameraRenderer renderer(scene, camera, CameraNoise::scaled(level, seed));
        const cv::Mat frame = renderer.render(initial_scene(scene), seed);
        detector.detect(frame);  // Finds the territory and the marker.
        const FrameDetections found = detector.detect(frame);
        sweep.total_ms += found.times.total;
        ++sweep.frames;
        measure(scene, found, sweep);
      }
      const auto mm = [](const std::vector<double>& v) {
        char text[32];
        std::snprintf(text, sizeof text, "%5.2f / %5.2f", 1e3 * median(v), 1e3 * largest(v));
        return std::string(text);
      };
      const auto deg = [](const std::vector<double>& v) {
        char text[32];
        std::snprintf(text, sizeof text, "%5.2f / %5.2f", median(v) * 180.0 / std::numbers::pi,
                      largest(v) * 180.0 / std::numbers::pi);
        return std::string(text);
      };
      std::printf("%5.1f | %s | %s | %s | %s | %s | %d/%d/%d/%d of %d, %.2f\n", level, mm(sweep.center).c_str(),
                  mm(sweep.radius).c_str(), mm(sweep.robot_position).c_str(), deg(sweep.robot_heading).c_str(),
                  mm(sweep.territory).c_str(), sweep.missed, sweep.extra, sweep.robot_missed, sweep.territory_missed,
                  sweep.objects, sweep.total_ms / sweep.frames);
      if (!failing && sweep.failures() > 0) failing = level;
    }
    if (failing) {
      std::printf("detection starts failing at level %.1f\n", *failing);
    } else {
      std::printf("no failures up to level %.1f\n", levels.back());
    }
  }
  return 0;
}
