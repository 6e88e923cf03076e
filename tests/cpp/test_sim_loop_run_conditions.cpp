// A run's conditions (seed, odometry noise, perception, camera) written into
// its run file and read back.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "terraclean/sim_loop/run_conditions.hpp"

namespace terraclean::sim_loop {
namespace {

SimulateOptions vision_options() {
  SimulateOptions options;
  options.seed = 12345678901234ULL;
  options.odometry_noise = 0.02;
  options.perception = PerceptionKind::vision;
  options.camera.tilt = 0.3;
  options.camera.distance = 2.5;
  options.camera.image = {800, 600};
  options.camera.distortion = {-0.1, 0.02, 0.001, -0.002, 0.003};
  options.camera.noise = vision::CameraNoise::scaled(1.7);
  options.camera.frame_rate = 25.0;
  options.camera.latency = 2;
  options.camera.jpeg_quality = 80;
  return options;
}

TEST(RunConditions, VisionSettingsComeBackExactlyThroughText) {
  const SimulateOptions written = vision_options();
  const nlohmann::ordered_json text = nlohmann::ordered_json::parse(conditions_to_json(written).dump());
  SimulateOptions read;
  conditions_from_json(text, "run.json", read);
  EXPECT_EQ(read.seed, written.seed);
  EXPECT_EQ(read.odometry_noise, written.odometry_noise);
  EXPECT_EQ(read.perception, PerceptionKind::vision);
  const SimCameraOptions& a = read.camera;
  const SimCameraOptions& b = written.camera;
  EXPECT_EQ(a.tilt, b.tilt);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.image.width, 800);
  EXPECT_EQ(a.image.height, 600);
  EXPECT_EQ(a.distortion.k1, b.distortion.k1);
  EXPECT_EQ(a.distortion.k2, b.distortion.k2);
  EXPECT_EQ(a.distortion.p1, b.distortion.p1);
  EXPECT_EQ(a.distortion.p2, b.distortion.p2);
  EXPECT_EQ(a.distortion.k3, b.distortion.k3);
  EXPECT_EQ(a.noise.gaussian, b.noise.gaussian);
  EXPECT_EQ(a.noise.salt, b.noise.salt);
  EXPECT_EQ(a.noise.blur, b.noise.blur);
  EXPECT_EQ(a.noise.gradient, b.noise.gradient);
  EXPECT_EQ(a.noise.vignetting, b.noise.vignetting);
  EXPECT_EQ(a.frame_rate, b.frame_rate);
  EXPECT_EQ(a.latency, b.latency);
  EXPECT_EQ(a.jpeg_quality, b.jpeg_quality);
}

TEST(RunConditions, TruthHasNoCamera) {
  SimulateOptions truth;
  truth.seed = 7;
  const nlohmann::ordered_json json = conditions_to_json(truth);
  EXPECT_EQ(json.dump(), R"({"seed":7,"odometry_noise":0.0,"perception":"truth"})");
  SimulateOptions read = vision_options();
  conditions_from_json(json, "run.json", read);
  EXPECT_EQ(read.seed, 7u);
  EXPECT_EQ(read.perception, PerceptionKind::truth);
}

/// The message conditions_from_json gives for `conditions`, which must be refused, leaving the options alone.
std::string refusal(const nlohmann::ordered_json& conditions) {
  SimulateOptions options;
  options.seed = 99;
  try {
    conditions_from_json(conditions, "run.json", options);
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(options.seed, 99u) << "a refused read changed the options";
    EXPECT_EQ(options.perception, PerceptionKind::truth);
    return error.what();
  }
  ADD_FAILURE() << "accepted: " << conditions.dump();
  return {};
}

TEST(RunConditions, BadFieldsAreNamedByTheirPathAndChangeNothing) {
  const nlohmann::ordered_json good = conditions_to_json(vision_options());
  auto with = [&](const nlohmann::json::json_pointer& where, const nlohmann::ordered_json& value) {
    nlohmann::ordered_json changed = good;
    changed[where] = value;
    return changed;
  };
  EXPECT_EQ(refusal(with("/camera/latency"_json_pointer, 31)),
            "run.json: /conditions/camera/latency: must be a whole number from 0 to 30, got 31");
  EXPECT_EQ(refusal(with("/perception"_json_pointer, "sonar")),
            R"(run.json: /conditions/perception: must be "truth" or "vision", got "sonar")");
  EXPECT_EQ(refusal(with("/seed"_json_pointer, -1)),
            "run.json: /conditions/seed: must be a whole number from 0 to 2^64-1, got -1");
  EXPECT_EQ(refusal(with("/camera/image"_json_pointer, {800})),
            "run.json: /conditions/camera/image: must be [width, height] in pixels, each from 1 to 16384, got [800]");
  EXPECT_EQ(refusal(with("/camera/noise/salt"_json_pointer, "lots")),
            R"(run.json: /conditions/camera/noise/salt: must be a number, got "lots")");
  EXPECT_NE(refusal(with("/camera/frame_rate"_json_pointer, 0.0)).find("run.json: /conditions/camera: "),
            std::string::npos);
  EXPECT_EQ(refusal(with("/lens"_json_pointer, 1)), "run.json: /conditions/lens: is not a field here, got 1");
  nlohmann::ordered_json no_camera = good;
  no_camera.erase("camera");
  EXPECT_EQ(refusal(no_camera), "run.json: /conditions/camera: is missing");
  nlohmann::ordered_json truth_with_camera = good;
  truth_with_camera["perception"] = "truth";
  EXPECT_NE(refusal(truth_with_camera).find("/conditions/camera: is only for perception vision"), std::string::npos);
  EXPECT_EQ(refusal(nlohmann::ordered_json::array()), "run.json: /conditions: must be an object, got []");
}

}  // namespace
}  // namespace terraclean::sim_loop
