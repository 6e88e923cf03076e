#pragma once
/// The synthetic overhead camera: what a PinholeCamera sees of a scene, fast
/// enough to render every control step (a 1280x720 frame in a few ms).
///
/// It draws a light floor with mild texture, the black boundary line at its
/// real width outside the territory, objects as seen from above (cans as
/// shaded discs, boxes as rectangles, each in a saturated colour), the robot
/// (a grey body with a white top plate) with its ArUco marker DICT_4X4_50
/// id 0, `marker_size` wide and centred on the robot, corner 0 to corner 1
/// along its heading; and, optionally, floor markers for calibration. All of
/// it lies in the floor plane. Noise options are seeded per frame, so the
/// same scene, options and frame index give the same pixels.
///
/// How: the constructor finds the floor point of every pixel once (through
/// the lens model and the floor homography), renders the static floor and
/// folds the brightness falloff into it. A frame copies that floor, then
/// evaluates each body's shape in floor coordinates, pixel by pixel, inside
/// its projected bounding box only, so perspective and lens distortion are
/// exact and edges are anti-aliased over about one pixel. The lens blur is
/// applied to the scene (to the static floor once, and to small patches
/// around the bodies per frame); the sensor noise comes last, so `gaussian`
/// and `salt` are what the frame shows.
///
/// Colours (BGR, before the brightness falloff; see camera_renderer.cpp for
/// the exact values): floor grey ~195-212 with a faint warm tint, line grey
/// ~25, robot body grey 140, top plate 240, marker black 20, objects from a
/// palette of saturated colours by their index in the scenario.

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/camera.hpp"

namespace terraclean::vision {

/// Image degradations, each off at zero.
struct CameraNoise {
  std::uint64_t seed = 0;   ///< With the frame index, seeds every random choice.
  double gaussian = 0.0;    ///< Std. dev. of additive per-pixel noise [grey levels of 255].
  double salt = 0.0;        ///< Fraction of pixels set to pure black or white.
  double blur = 0.0;        ///< Gaussian blur sigma [px].
  double gradient = 0.0;    ///< Brightness falls linearly by this fraction from the left edge to the right.
  double vignetting = 0.0;  ///< Brightness falls by this fraction at the image corners (cos^4-like).

  /// The "moderate" level the accuracy bounds are stated at.
  static CameraNoise moderate(std::uint64_t seed = 0);
  /// `moderate()` with every amount multiplied by `level` (0: clean, 1: moderate;
  /// fractions are capped below 1). Throws std::invalid_argument if `level` < 0.
  static CameraNoise scaled(double level, std::uint64_t seed = 0);

  /// Throws std::invalid_argument naming the field and the value if one is out
  /// of range: gaussian >= 0, salt in [0, 1], blur in [0, 20] px, gradient and
  /// vignetting in [0, 1).
  void validate() const;
};

/// The sensor part of CameraNoise on an 8-bit frame, in place: Gaussian noise
/// of `noise.gaussian` grey levels on every channel of every pixel, then
/// `noise.salt` of the pixels set to black or white. Seeded from
/// (`noise.seed`, `frame_index`): the same inputs give the same bytes. Blur,
/// gradient and vignetting are the renderer's (they act on the scene).
void add_sensor_noise(cv::Mat& frame, const CameraNoise& noise, std::uint64_t frame_index);

/// An ArUco marker (DICT_4X4_50) lying on the floor, for calibration.
struct FloorMarker {
  int id = 1;
  Vec2 center{0.0, 0.0};  ///< [m].
  double size = 0.06;     ///< Side of the black square [m].
  double angle = 0.0;     ///< Direction from its corner 0 to corner 1 [rad].
};

/// What the camera sees at one instant.
struct SceneState {
  std::vector<scenario::Object> objects;   ///< Where each object is now (position, angle).
  std::optional<scenario::Pose> robot;     ///< The robot, or nothing when it is out of the scene.
};

/// Renders frames of one scenario through one camera. render() is const and
/// keeps no state between calls, so threads may share a renderer.
class CameraRenderer {
 public:
  /// Draws `scenario`'s territory, line and robot shape as seen by `camera`.
  /// The static floor is rendered once here.
  CameraRenderer(const scenario::Scenario& scenario, const PinholeCamera& camera, const CameraNoise& noise = {},
                 std::vector<FloorMarker> floor_markers = {});
  ~CameraRenderer();
  CameraRenderer(CameraRenderer&&) noexcept;
  CameraRenderer& operator=(CameraRenderer&&) noexcept;

  /// Renders `scene` into `frame` (CV_8UC3, BGR, the camera's image size;
  /// reallocated only if needed). `frame_index` varies the noise.
  void render(const SceneState& scene, std::uint64_t frame_index, cv::Mat& frame) const;
  cv::Mat render(const SceneState& scene, std::uint64_t frame_index = 0) const;

  /// The noise-free frame: the static floor and the bodies, with the
  /// brightness falloff and the lens blur but no sensor noise. render() is
  /// draw_scene() followed by add_sensor_noise().
  void draw_scene(const SceneState& scene, cv::Mat& frame) const;

  /// The static floor as this camera sees it (territory, line, floor
  /// markers; falloff and blur applied), CV_8UC3 BGR.
  const cv::Mat& background() const;

  const PinholeCamera& camera() const;
  const CameraNoise& noise() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// The scene of a scenario as it is in its file.
SceneState initial_scene(const scenario::Scenario& scenario);

}  // namespace terraclean::vision
