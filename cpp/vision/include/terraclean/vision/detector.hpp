#pragma once
/// Finds the territory, the objects and the robot in one camera frame, in
/// floor coordinates [m] through a Calibration. Stateless across frames but
/// for an optional search window around the last marker (see Tracker for
/// ids and stale poses).

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/scenario/scenario.hpp"
#include "terraclean/vision/calibration.hpp"

namespace terraclean::vision {

struct DetectorConfig {
  double marker_size = 0.06;              ///< Side of the robot's marker [m].
  double marker_height = 0.0;             ///< Height of the marker above the floor [m]; > 0 needs a calibration with a camera matrix.
  int robot_marker_id = 0;                ///< DICT_4X4_50 id of the robot's marker.
  scenario::Footprint robot_footprint;    ///< Robot body, masked out of the object search [m].
  double min_object_radius = 0.01;        ///< Smaller blobs are noise [m].
  double max_object_radius = 0.15;        ///< Larger blobs are not objects [m].
  double circle_tolerance = 0.004;        ///< The outline is reported as a circle when every point lies this close to one [m].
  double line_width = 0.05;               ///< Width of the boundary line, drawn outwards [m].
  double outside_margin = 0.15;           ///< Blobs whose centre lies farther than this beyond the line are ignored [m].
  double robot_margin = 0.01;             ///< Blobs centred within the footprint grown by this are the robot's; pixels within the footprint shrunk by this are not searched [m].
  double object_chroma = 0.3;             ///< A pixel is object colour when max(B,G,R) - min(B,G,R) exceeds this fraction of the local floor brightness (and three times the frame's median chroma, the noise).
  double marker_search_radius = 0.1;      ///< The marker window reaches this far beyond the marker's last position [m].
  double full_frame_scale = 0.5;          ///< Scale of the whole-frame marker search, when the window misses (1: full resolution).
  /// The radius of the scene's cans, when every object is one (0: not
  /// known). A blob of k such cans' area, for k >= 2 (cans pushed together,
  /// or resting against each other), is then reported as k cans of this
  /// radius, at the centres of the blob's k-means clusters [m].
  double can_radius = 0.0;
};

/// One object blob.
struct ObjectBlob {
  Vec2 position{0.0, 0.0};  ///< Centre [m].
  double radius = 0.0;      ///< Circumscribed radius [m].
  bool inside = true;       ///< False once fully outside the territory.
};

/// Milliseconds spent in each stage of one detect() call [ms].
struct DetectionTimes {
  double territory = 0.0;  ///< Finding the territory (only when not yet known; else ~0).
  double marker = 0.0;     ///< The robot's marker and pose.
  double objects = 0.0;    ///< The coloured blobs.
  double total = 0.0;
};

/// What one frame shows.
struct FrameDetections {
  std::optional<geometry::ConvexRegion> territory;  ///< Inner edge of the line; nullopt if not found.
  std::vector<ObjectBlob> objects;
  std::optional<scenario::Pose> robot;              ///< From the marker, if seen in this frame.
  std::array<Vec2, 4> marker_corners{};             ///< Raw pixels of the robot marker's corners, when seen [px].
  DetectionTimes times;
};

class Detector {
 public:
  explicit Detector(Calibration calibration, DetectorConfig config = {});
  ~Detector();
  Detector(Detector&&) noexcept;
  Detector& operator=(Detector&&) noexcept;
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  /// Detects in `frame` (CV_8UC3 BGR of the calibration's image size).
  /// The territory is found in the first frame and kept (refind_territory()
  /// finds it again on the next one). The marker is searched near its last
  /// position first, then in the whole frame.
  FrameDetections detect(const cv::Mat& frame);
  void refind_territory();

  const Calibration& calibration() const { return calibration_; }
  const DetectorConfig& config() const { return config_; }
  /// The territory found so far, if any.
  const std::optional<geometry::ConvexRegion>& territory() const { return territory_; }

 private:
  /// The ArUco dictionary and parameters, and per-frame buffers.
  struct Workspace;

  void find_territory(const cv::Mat& frame);
  std::optional<std::array<Vec2, 4>> find_marker(const cv::Mat& frame);
  std::vector<ObjectBlob> find_objects(const cv::Mat& frame, const std::optional<scenario::Pose>& robot);
  /// The cans of a blob of about `count` cans' area (contour `pixels` in the
  /// search window), as blobs of the can radius.
  std::vector<ObjectBlob> split_cans(const std::vector<cv::Point>& pixels, int count);

  Calibration calibration_;
  DetectorConfig config_;
  std::optional<geometry::ConvexRegion> territory_;
  std::optional<Vec2> last_marker_pixel_;  ///< Centre of the marker when last seen [px].
  double marker_pixels_ = 0.0;             ///< Side of the marker in the image when last seen [px].
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace terraclean::vision
