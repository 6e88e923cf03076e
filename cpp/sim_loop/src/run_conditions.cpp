// A run's conditions in and out of its run file.

#include "terraclean/sim_loop/run_conditions.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "terraclean/scenario/json_text.hpp"

namespace terraclean::sim_loop {

namespace {

using Json = nlohmann::ordered_json;

/// Reads the fields of one JSON object, naming `source` and the path of
/// anything wrong.
class Fields {
 public:
  Fields(const Json& object, std::string source, std::string path, std::initializer_list<std::string_view> known)
      : object_(object), source_(std::move(source)), path_(std::move(path)) {
    if (!object.is_object()) fail("", "must be an object", object);
    for (const auto& [key, value] : object.items()) {
      bool listed = false;
      for (const std::string_view name : known) listed = listed || name == key;
      if (!listed) fail("/" + scenario::pointer_key(key), "is not a field here", value);
    }
  }

  const Json& at(const std::string& key) const {
    if (!object_.contains(key)) fail("/" + key, "is missing", nullptr);
    return object_.at(key);
  }

  double number(const std::string& key) const {
    const Json& value = at(key);
    if (!value.is_number()) fail("/" + key, "must be a number", value);
    return value.get<double>();
  }

  int integer(const std::string& key, int low, int high) const {
    const Json& value = at(key);
    if (!value.is_number_integer() || value.get<long long>() < low || value.get<long long>() > high) {
      fail("/" + key, "must be a whole number from " + std::to_string(low) + " to " + std::to_string(high), value);
    }
    return value.get<int>();
  }

  std::uint64_t seed(const std::string& key) const {
    const Json& value = at(key);
    if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<long long>() >= 0)) {
      fail("/" + key, "must be a whole number from 0 to 2^64-1", value);
    }
    return value.get<std::uint64_t>();
  }

  Fields object(const std::string& key, std::initializer_list<std::string_view> known) const {
    return Fields(at(key), source_, path_ + "/" + key, known);
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what, const Json& value) const {
    throw std::invalid_argument(source_ + ": " + path_ + key + ": " + what +
                                (value.is_null() ? std::string() : ", got " + scenario::value_text(value)));
  }

  const std::string& path() const { return path_; }

 private:
  const Json& object_;
  std::string source_;
  std::string path_;
};

}  // namespace

Json conditions_to_json(const SimulateOptions& options) {
  Json conditions = {{"seed", options.seed},
                     {"odometry_noise", options.odometry_noise},
                     {"perception", to_string(options.perception)}};
  if (options.perception == PerceptionKind::vision) {
    const SimCameraOptions& camera = options.camera;
    conditions["camera"] = {
        {"tilt", camera.tilt},
        {"distance", camera.distance},
        {"image", {camera.image.width, camera.image.height}},
        {"distortion",
         {{"k1", camera.distortion.k1}, {"k2", camera.distortion.k2}, {"p1", camera.distortion.p1},
          {"p2", camera.distortion.p2}, {"k3", camera.distortion.k3}}},
        {"noise",
         {{"gaussian", camera.noise.gaussian}, {"salt", camera.noise.salt}, {"blur", camera.noise.blur},
          {"gradient", camera.noise.gradient}, {"vignetting", camera.noise.vignetting}}},
        {"frame_rate", camera.frame_rate},
        {"latency", camera.latency},
        {"jpeg_quality", camera.jpeg_quality}};
  }
  return conditions;
}

void conditions_from_json(const Json& conditions, const std::string& source, SimulateOptions& options) {
  const Fields fields(conditions, source, "/conditions", {"seed", "odometry_noise", "perception", "camera"});
  SimulateOptions read = options;
  read.seed = fields.seed("seed");
  read.odometry_noise = fields.number("odometry_noise");
  if (!(read.odometry_noise >= 0.0)) fields.fail("/odometry_noise", "must be >= 0", fields.at("odometry_noise"));
  const Json& perception = fields.at("perception");
  const std::optional<PerceptionKind> kind =
      perception.is_string() ? perception_kind_from_string(perception.get<std::string>()) : std::nullopt;
  if (!kind) fields.fail("/perception", "must be \"truth\" or \"vision\"", perception);
  read.perception = *kind;
  if (*kind == PerceptionKind::truth) {
    if (conditions.contains("camera")) fields.fail("/camera", "is only for perception vision", conditions["camera"]);
  } else {
    const Fields camera = fields.object("camera", {"tilt", "distance", "image", "distortion", "noise", "frame_rate",
                                                   "latency", "jpeg_quality"});
    SimCameraOptions& out = read.camera;
    out.tilt = camera.number("tilt");
    if (!(std::abs(out.tilt) < 0.5 * std::numbers::pi)) {
      camera.fail("/tilt", "must be within (-pi/2, pi/2) rad", camera.at("tilt"));
    }
    out.distance = camera.number("distance");
    if (!(out.distance > 0.0)) camera.fail("/distance", "must be > 0 m", camera.at("distance"));
    const Json& image = camera.at("image");
    if (!image.is_array() || image.size() != 2 || !image[0].is_number_integer() || !image[1].is_number_integer() ||
        image[0].get<long long>() < 1 || image[1].get<long long>() < 1 || image[0].get<long long>() > 16384 ||
        image[1].get<long long>() > 16384) {
      camera.fail("/image", "must be [width, height] in pixels, each from 1 to 16384", image);
    }
    out.image = {image[0].get<int>(), image[1].get<int>()};
    const Fields distortion = camera.object("distortion", {"k1", "k2", "p1", "p2", "k3"});
    out.distortion = {distortion.number("k1"), distortion.number("k2"), distortion.number("p1"),
                      distortion.number("p2"), distortion.number("k3")};
    const Fields noise = camera.object("noise", {"gaussian", "salt", "blur", "gradient", "vignetting"});
    out.noise.gaussian = noise.number("gaussian");
    out.noise.salt = noise.number("salt");
    out.noise.blur = noise.number("blur");
    out.noise.gradient = noise.number("gradient");
    out.noise.vignetting = noise.number("vignetting");
    out.frame_rate = camera.number("frame_rate");
    out.latency = camera.integer("latency", 0, 30);
    out.jpeg_quality = camera.integer("jpeg_quality", 0, 100);
    try {
      out.validate();
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(source + ": " + camera.path() + ": " + error.what());
    }
  }
  options = std::move(read);
}

}  // namespace terraclean::sim_loop
