// The camera calibration file `terraclean-camera` version 1 (docs/formats.md,
// "Camera calibration"). Reading walks the whole document and reports every
// problem with the JSON path of the value at fault; unknown keys are errors.

#include <Eigen/Dense>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/scenario/json_text.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {
namespace {

using Json = nlohmann::ordered_json;
using scenario::Problem;

constexpr const char* kFormat = "terraclean-camera";
constexpr int kVersion = 1;

Json matrix_json(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back(Json::array({m(r, 0), m(r, 1), m(r, 2)}));
  }
  return rows;
}

class Reader {
 public:
  std::vector<Problem> problems;

  void fail(std::string path, std::string rule, const Json& value) {
    problems.push_back({std::move(path), std::move(rule), scenario::value_text(value)});
  }

  bool finite_number(const Json& value) { return value.is_number() && std::isfinite(value.get<double>()); }

  /// A 3x3 matrix of finite numbers at `path`.
  std::optional<Eigen::Matrix3d> matrix(const Json& value, const std::string& path) {
    bool ok = value.is_array() && value.size() == 3;
    for (std::size_t r = 0; ok && r < 3; ++r) {
      ok = value[r].is_array() && value[r].size() == 3;
      for (std::size_t c = 0; ok && c < 3; ++c) ok = finite_number(value[r][c]);
    }
    if (!ok) {
      fail(path, "must be a 3x3 matrix of finite numbers [[a, b, c], [d, e, f], [g, h, i]]", value);
      return std::nullopt;
    }
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = value[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].get<double>();
    }
    return m;
  }
};

}  // namespace

Json calibration_to_json(const Calibration& calibration) {
  Json document = {{"format", kFormat},
                   {"version", kVersion},
                   {"image_size", Json::array({calibration.image().width, calibration.image().height})},
                   {"image_to_floor", matrix_json(calibration.image_to_floor())},
                   {"camera_matrix", nullptr},
                   {"distortion", nullptr}};
  if (calibration.intrinsics()) {
    document["camera_matrix"] = matrix_json(calibration.intrinsics()->matrix());
  }
  if (calibration.distortion()) {
    const Distortion& d = *calibration.distortion();
    document["distortion"] = Json::array({d.k1, d.k2, d.p1, d.p2, d.k3});
  }
  return document;
}

namespace {

/// What a calibration document holds, read and checked.
struct Contents {
  ImageSize image;
  std::optional<Eigen::Matrix3d> image_to_floor;  ///< nullopt in a lens-only file
  std::optional<Intrinsics> intrinsics;
  std::optional<Distortion> distortion;
};

enum class Kind { whole, lens };

/// Reads `document`, a whole calibration or (for Kind::lens) a lens-only
/// one; throws CalibrationError with every problem.
Contents read_contents(const Json& document, const std::string& source, Kind kind) {
  Reader reader;
  const auto report = [&]() {
    std::string text;
    for (const Problem& problem : reader.problems) {
      text += (text.empty() ? "" : "\n") + source + ": " + problem.message();
    }
    throw CalibrationError(text);
  };
  if (!document.is_object()) {
    reader.fail("", "a camera calibration must be a JSON object", document);
    report();
  }
  for (const auto& [key, value] : document.items()) {
    if (key != "format" && key != "version" && key != "image_size" && key != "image_to_floor" &&
        key != "camera_matrix" && key != "distortion") {
      reader.fail("/" + scenario::pointer_key(key), "unknown key", value);
    }
  }
  const auto member = [&](const char* key) -> const Json* {
    const auto it = document.find(key);
    if (it == document.end()) {
      reader.problems.push_back({std::string("/") + key, "is required", "nothing"});
      return nullptr;
    }
    return &*it;
  };

  if (const Json* format = member("format"); format && *format != kFormat) {
    reader.fail("/format", std::string("must be \"") + kFormat + "\"", *format);
  }
  if (const Json* version = member("version"); version && *version != kVersion) {
    reader.fail("/version", "must be " + std::to_string(kVersion), *version);
  }
  Contents contents;
  if (const Json* size = member("image_size")) {
    if (!size->is_array() || size->size() != 2) {
      reader.fail("/image_size", "must be [width, height] in pixels", *size);
    } else {
      for (std::size_t i = 0; i < 2; ++i) {
        const Json& side = (*size)[i];
        if (!side.is_number_integer() || side.get<long long>() <= 0 || side.get<long long>() > 100000) {
          reader.fail("/image_size/" + std::to_string(i), "must be a positive integer (pixels)", side);
        } else {
          (i == 0 ? contents.image.width : contents.image.height) = side.get<int>();
        }
      }
    }
  }
  if (const Json* h = member("image_to_floor")) {
    if (h->is_null() && kind == Kind::whole) {
      reader.fail("/image_to_floor",
                  "must be a 3x3 homography; null is a lens-only calibration, which the floor calibration "
                  "(terraclean calibrate IMAGE --lens FILE ...) completes",
                  *h);
    } else if (!h->is_null()) {
      contents.image_to_floor = reader.matrix(*h, "/image_to_floor");
      if (contents.image_to_floor && !(std::abs(contents.image_to_floor->determinant()) > 1e-300)) {
        reader.fail("/image_to_floor", "must be an invertible homography", *h);
        contents.image_to_floor.reset();
      }
    }
  }
  if (const Json* k = member("camera_matrix"); k && !k->is_null()) {
    if (const auto m = reader.matrix(*k, "/camera_matrix")) {
      const Eigen::Matrix3d& km = *m;
      if (!(km(0, 0) > 0.0) || !(km(1, 1) > 0.0) || km(0, 1) != 0.0 || km(1, 0) != 0.0 || km(2, 0) != 0.0 ||
          km(2, 1) != 0.0 || km(2, 2) != 1.0) {
        reader.fail("/camera_matrix", "must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0", *k);
      } else {
        contents.intrinsics = Intrinsics{km(0, 0), km(1, 1), km(0, 2), km(1, 2)};
      }
    }
  } else if (k && kind == Kind::lens) {
    reader.fail("/camera_matrix", "must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] for a lens", *k);
  }
  if (const Json* d = member("distortion"); d && !d->is_null()) {
    bool ok = d->is_array() && (d->size() == 4 || d->size() == 5);
    for (std::size_t i = 0; ok && i < d->size(); ++i) ok = reader.finite_number((*d)[i]);
    if (!ok) {
      reader.fail("/distortion", "must be null or [k1, k2, p1, p2] or [k1, k2, p1, p2, k3] of finite numbers", *d);
    } else {
      contents.distortion = Distortion{(*d)[0].get<double>(), (*d)[1].get<double>(), (*d)[2].get<double>(),
                                       (*d)[3].get<double>(), d->size() == 5 ? (*d)[4].get<double>() : 0.0};
      if (!contents.intrinsics && reader.problems.empty()) {
        reader.fail("/distortion", "needs a camera_matrix to undistort with", *d);
      }
    }
  }
  if (!reader.problems.empty()) report();
  return contents;
}

}  // namespace

Calibration calibration_from_json(const Json& document, const std::string& source) {
  const Contents contents = read_contents(document, source, Kind::whole);
  return Calibration(contents.image, *contents.image_to_floor, contents.intrinsics, contents.distortion);
}

Calibration parse_calibration(std::string_view text, const std::string& source) {
  Json document;
  try {
    document = scenario::parse_json_text(text, source);
  } catch (const scenario::ScenarioError& error) {
    throw CalibrationError(error.what());
  }
  return calibration_from_json(document, source);
}

Calibration load_calibration(const std::string& path) { return parse_calibration(scenario::read_file(path), path); }

void save_calibration(const Calibration& calibration, const std::string& path) {
  scenario::write_file_atomically(path, scenario::layout_json(calibration_to_json(calibration)));
}

Json lens_file_to_json(const LensFile& lens) {
  const Distortion& d = lens.lens.distortion;
  return {{"format", kFormat},
          {"version", kVersion},
          {"image_size", Json::array({lens.image.width, lens.image.height})},
          {"image_to_floor", nullptr},
          {"camera_matrix", matrix_json(lens.lens.intrinsics.matrix())},
          {"distortion", Json::array({d.k1, d.k2, d.p1, d.p2, d.k3})}};
}

LensFile lens_file_from_json(const Json& document, const std::string& source) {
  const Contents contents = read_contents(document, source, Kind::lens);
  return {contents.image, {*contents.intrinsics, contents.distortion.value_or(Distortion{})}};
}

LensFile load_lens_file(const std::string& path) {
  Json document;
  try {
    document = scenario::parse_json_text(scenario::read_file(path), path);
  } catch (const scenario::ScenarioError& error) {
    throw CalibrationError(error.what());
  }
  return lens_file_from_json(document, path);
}

void save_lens_file(const LensFile& lens, const std::string& path) {
  scenario::write_file_atomically(path, scenario::layout_json(lens_file_to_json(lens)));
}

}  // namespace terraclean::vision
