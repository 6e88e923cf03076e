#pragma once
/// Small top-down images of a scenario's state, for image observations
/// (96 x 96 by default): the look of render_scenario() without labels,
/// title or scale bar, drawn ten to twenty times faster (7.7 us with the
/// objects at rest and 14 us with them all moving, against 0.13 ms at
/// 96 x 96).
///
/// The territory, its line and the margin do not move during an episode:
/// they are drawn once, for the scenario. Objects rarely move (only the
/// pushed ones): the leading objects that stood still since the last image
/// are kept drawn on a copy of the territory (the object layer), and only
/// the others are drawn again, in the same order, so that the image is the
/// same, byte for byte, as one drawn whole. Each image then copies that
/// layer and paints the remaining objects and the robot by area coverage, computed from each
/// pixel centre's signed distance to the shape (exact for straight edges,
/// within a few hundredths of a pixel's area for these curves), only in the
/// shapes' bounding boxes. Outlines are the same widths as
/// render_scenario()'s, the manoeuvre disc is dashed the same way, and the
/// picture is fitted into the image, keeping its aspect, on the margin
/// colour. tests/cpp/test_render_observation_image.cpp states how close it
/// comes to render_scenario() at the same size.

#include <cstdint>
#include <span>
#include <vector>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::render {

/// Where an object is in one image: its centre [m] and angle [rad].
struct ObjectPlacement {
  geometry::Vec2 position{0.0, 0.0};
  double angle = 0.0;

  bool operator==(const ObjectPlacement&) const = default;
};

class ObservationImage {
 public:
  /// Images of `width` x `height` pixels of `scenario`'s territory, with its
  /// objects' shapes and its robot's footprint and manoeuvre disc. Throws
  /// std::invalid_argument naming width or height outside [16, 4096].
  ObservationImage(const scenario::Scenario& scenario, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Bytes of one image: height x width x 3.
  std::size_t size() const { return background_.size(); }

  /// Draws the objects at `objects` (one per scenario object, in order)
  /// and the robot at `robot` into `rgb`: size() bytes, rows top to bottom,
  /// RGB order. Throws std::invalid_argument for a wrong count or size.
  /// Not to be called from two threads at once: it updates the object
  /// layer.
  void draw(std::span<const ObjectPlacement> objects, const scenario::Pose& robot, std::span<std::uint8_t> rgb) const;

 private:
  /// Paints objects [first, last) at `objects` into `rgb`.
  void draw_objects(std::span<const ObjectPlacement> objects, std::size_t first, std::size_t last,
                    std::span<std::uint8_t> rgb) const;
  /// Paints the robot at `robot`: manoeuvre disc, footprint, heading arrow.
  void draw_robot(const scenario::Pose& robot, std::span<std::uint8_t> rgb) const;

  /// Pixel position of a world point [m] (pixel (i, j) covers [i, i+1) x [j, j+1)).
  geometry::Vec2 to_pixel(const geometry::Vec2& p) const;

  struct Shape {
    bool box = false;
    double radius = 0.0;       ///< [m]
    geometry::Vec2 size{0.0, 0.0};  ///< A box's length and width [m].
  };

  int width_ = 0;
  int height_ = 0;
  geometry::Vec2 origin_{0.0, 0.0};  ///< World point [m] at pixel (0, 0).
  double scale_ = 1.0;               ///< Pixels per metre.
  /// The picture render_scenario() draws `width` wide, scaled by this to
  /// fit the image (1 unless the picture is taller than the image).
  double shrink_ = 1.0;
  int thin_whole_ = 1;  ///< Outline width in that picture [px]: palette::thin_px().
  std::vector<std::uint8_t> background_;  ///< The territory, line and margin.
  /// The background with the first layer_objects_.size() objects drawn at
  /// layer_objects_ (the object layer), and the placements of the last
  /// image: an object that stood still since then joins the layer.
  mutable std::vector<std::uint8_t> layer_;
  mutable std::vector<ObjectPlacement> layer_objects_;
  mutable std::vector<ObjectPlacement> last_objects_;
  std::vector<Shape> shapes_;
  scenario::Footprint footprint_;
  double maneuver_radius_ = 0.0;  ///< [m]
};

}  // namespace terraclean::render
