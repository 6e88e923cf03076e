// Synthetic calibration views (chessboard_renderer.hpp).
//
// The undistorted ray of every pixel corner comes from the lens model's
// exact inverse (Distortion::remove), and the homography [r1 r2 t]^-1 of the
// board's pose takes it to the board plane. A pixel is then the
// quadrilateral between its four corners' board points (the distortion is
// far too smooth to bend its sides within a pixel), and its value is the
// pattern's exact mean over that quadrilateral: the quadrilateral is cut
// along every square edge that crosses it, and each piece weighs its
// square's value by its area. So edges are anti-aliased exactly, with no
// sampling pattern to bias where a corner finder puts them. Where a pixel
// reaches behind the camera or spans several squares (a board seen nearly
// edge on), 4 x 4 point samples stand in.

#include "terraclean/vision/chessboard_renderer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "brightness_falloff.hpp"

namespace terraclean::vision {

namespace {

constexpr double kBlack = 30.0;
constexpr double kWhite = 225.0;
constexpr double kBackground = 110.0;
constexpr double kMargin = 0.5;  ///< White beyond the outer squares [squares].
constexpr int kSamples = 4;      ///< Per axis, where point samples stand in.

/// A point in board coordinates [squares].
using Point = std::array<double, 2>;

/// A small convex polygon in board coordinates [squares].
class Piece {
 public:
  /// A convex quadrilateral cut by 4 + 4 lines has at most 12 vertices.
  static constexpr std::size_t kCapacity = 16;

  Piece() = default;
  explicit Piece(const std::array<Point, 4>& corners) : count_(4) {
    std::copy(corners.begin(), corners.end(), points_.begin());
  }

  bool empty() const { return count_ < 3; }

  double area() const {
    double twice = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
      const Point& a = points_[i];
      const Point& b = points_[(i + 1) % count_];
      twice += a[0] * b[1] - a[1] * b[0];
    }
    return 0.5 * std::abs(twice);
  }

  /// A point inside (the mean of the vertices of a convex polygon).
  Point inner_point() const {
    Point sum{0.0, 0.0};
    for (std::size_t i = 0; i < count_; ++i) {
      sum[0] += points_[i][0];
      sum[1] += points_[i][1];
    }
    return {sum[0] / static_cast<double>(count_), sum[1] / static_cast<double>(count_)};
  }

  /// The part where coordinate `axis` is at most `value` (`below`) or at least it.
  Piece cut(std::size_t axis, double value, bool below) const {
    Piece out;
    const auto inside = [&](const Point& p) { return below ? p[axis] <= value : p[axis] >= value; };
    for (std::size_t i = 0; i < count_ && out.count_ + 2 <= kCapacity; ++i) {
      const Point& a = points_[i];
      const Point& b = points_[(i + 1) % count_];
      const bool a_in = inside(a);
      const bool b_in = inside(b);
      if (a_in) out.points_[out.count_++] = a;
      if (a_in != b_in) {
        const double t = (value - a[axis]) / (b[axis] - a[axis]);
        out.points_[out.count_++] = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
      }
    }
    return out;
  }

  double low(std::size_t axis) const {
    double m = points_[0][axis];
    for (std::size_t i = 1; i < count_; ++i) m = std::min(m, points_[i][axis]);
    return m;
  }
  double high(std::size_t axis) const {
    double m = points_[0][axis];
    for (std::size_t i = 1; i < count_; ++i) m = std::max(m, points_[i][axis]);
    return m;
  }

 private:
  std::array<Point, kCapacity> points_{};
  std::size_t count_ = 0;
};

/// The board's pattern in board coordinates [squares]: squares over
/// [-1, columns] x [-1, rows], the corner square (-1, -1) black, the white
/// margin, the background beyond.
class Pattern {
 public:
  explicit Pattern(const Chessboard& board) : columns_(board.columns), rows_(board.rows) {}

  double at(const Point& p) const {
    const double s = p[0];
    const double t = p[1];
    if (s < -1.0 - kMargin || s >= columns_ + kMargin || t < -1.0 - kMargin || t >= rows_ + kMargin) {
      return kBackground;
    }
    if (s < -1.0 || s >= columns_ || t < -1.0 || t >= rows_) {
      return kWhite;
    }
    const auto i = static_cast<long>(std::floor(s));
    const auto j = static_cast<long>(std::floor(t));
    return (i + j) % 2 == 0 ? kBlack : kWhite;
  }

  /// The edges along `axis` that lie strictly between `low` and `high`,
  /// ascending; false if there are more than `kMostEdges`.
  static constexpr std::size_t kMostEdges = 4;
  bool edges(std::size_t axis, double low, double high, std::array<double, kMostEdges>& out, std::size_t& count) const {
    const int last = axis == 0 ? columns_ : rows_;
    count = 0;
    const auto add = [&](double edge) {
      if (edge > low && edge < high) {
        if (count == kMostEdges) return false;
        out[count++] = edge;
      }
      return true;
    };
    if (!add(-1.0 - kMargin)) return false;
    const double first = std::max(-1.0, std::ceil(low));
    const double stop = std::min(static_cast<double>(last), std::floor(high));
    for (double edge = first; edge <= stop; edge += 1.0) {
      if (!add(edge)) return false;
    }
    return add(last + kMargin);
  }

  /// The pattern's mean over `pixel`, a convex quadrilateral; nullopt if it
  /// crosses too many edges.
  std::optional<double> mean(const Piece& pixel) const {
    std::array<double, kMostEdges> xs{};
    std::array<double, kMostEdges> ys{};
    std::size_t nx = 0;
    std::size_t ny = 0;
    if (!edges(0, pixel.low(0), pixel.high(0), xs, nx) || !edges(1, pixel.low(1), pixel.high(1), ys, ny)) {
      return std::nullopt;
    }
    if (nx == 0 && ny == 0) {
      return at(pixel.inner_point());
    }
    double weighted = 0.0;
    double total = 0.0;
    Piece rest = pixel;
    for (std::size_t i = 0; i <= nx && !rest.empty(); ++i) {
      Piece column = i < nx ? rest.cut(0, xs[i], true) : rest;
      if (i < nx) rest = rest.cut(0, xs[i], false);
      for (std::size_t j = 0; j <= ny && !column.empty(); ++j) {
        const Piece cell = j < ny ? column.cut(1, ys[j], true) : column;
        if (j < ny) column = column.cut(1, ys[j], false);
        if (cell.empty()) continue;
        const double area = cell.area();
        weighted += area * at(cell.inner_point());
        total += area;
      }
    }
    return total > 0.0 ? weighted / total : at(pixel.inner_point());
  }

 private:
  int columns_;
  int rows_;
};

}  // namespace

cv::Mat render_chessboard(const PinholeCamera& camera, const Chessboard& board, const BoardPose& pose,
                          const CameraNoise& noise, std::uint64_t frame_index) {
  board.validate();
  noise.validate();
  const int width = camera.image().width;
  const int height = camera.image().height;
  const Intrinsics& k = camera.intrinsics();
  const Distortion& distortion = camera.distortion();

  // Board point ~ [r1 r2 t]^-1 (ray, 1), scaled here to squares; the third
  // component is 1 / depth, positive in front of the camera.
  Eigen::Matrix3d plane;
  plane.col(0) = pose.rotation.col(0) * board.square;
  plane.col(1) = pose.rotation.col(1) * board.square;
  plane.col(2) = pose.translation;
  const bool seen = std::abs(plane.determinant()) > 1e-15;
  const Eigen::Matrix3d to_board = seen ? Eigen::Matrix3d(plane.inverse()) : Eigen::Matrix3d::Zero();

  // The undistorted ray (x, y) of each pixel corner (u - 1/2, v - 1/2), and
  // its board point.
  const auto stride = static_cast<std::size_t>(width + 1);
  std::vector<Vec2> rays(stride * static_cast<std::size_t>(height + 1));
  std::vector<Eigen::Vector3d> hits(rays.size());
  for (int j = 0; j <= height; ++j) {
    for (int i = 0; i <= width; ++i) {
      const std::size_t at = static_cast<std::size_t>(j) * stride + static_cast<std::size_t>(i);
      rays[at] = distortion.remove({(i - 0.5 - k.cx) / k.fx, (j - 0.5 - k.cy) / k.fy});
      hits[at] = to_board * Eigen::Vector3d(rays[at].x(), rays[at].y(), 1.0);
    }
  }

  const Pattern pattern(board);
  const auto sampled = [&](std::size_t at) {
    // 4 x 4 point samples of the rays, bilinear between the pixel's corners.
    const Vec2& r00 = rays[at];
    const Vec2& r10 = rays[at + 1];
    const Vec2& r01 = rays[at + stride];
    const Vec2& r11 = rays[at + stride + 1];
    double sum = 0.0;
    for (int b = 0; b < kSamples; ++b) {
      const double fb = (b + 0.5) / kSamples;
      const Vec2 left = r00 + fb * (r01 - r00);
      const Vec2 right = r10 + fb * (r11 - r10);
      for (int a = 0; a < kSamples; ++a) {
        const Vec2 ray = left + ((a + 0.5) / kSamples) * (right - left);
        const Eigen::Vector3d p = to_board * Eigen::Vector3d(ray.x(), ray.y(), 1.0);
        sum += p.z() > 0.0 ? pattern.at({p.x() / p.z(), p.y() / p.z()}) : kBackground;
      }
    }
    return sum / (kSamples * kSamples);
  };

  const BrightnessFalloff falloff(noise, width, height);
  cv::Mat frame(height, width, CV_8UC3);
  for (int v = 0; v < height; ++v) {
    auto* out = frame.ptr<std::uint8_t>(v);
    for (int u = 0; u < width; ++u) {
      double value = kBackground;  // also where the board is seen edge on
      if (seen) {
        const std::size_t at = static_cast<std::size_t>(v) * stride + static_cast<std::size_t>(u);
        const std::array<const Eigen::Vector3d*, 4> corner{&hits[at], &hits[at + 1], &hits[at + stride + 1],
                                                           &hits[at + stride]};
        bool in_front = true;
        std::array<Point, 4> quad;
        for (std::size_t c = 0; c < 4; ++c) {
          in_front = in_front && corner[c]->z() > 0.0;
          quad[c] = {corner[c]->x() / corner[c]->z(), corner[c]->y() / corner[c]->z()};
        }
        std::optional<double> mean;
        if (in_front) {
          mean = pattern.mean(Piece(quad));
        }
        value = mean ? *mean : sampled(at);
      }
      const auto grey = static_cast<std::uint8_t>(std::clamp(value * falloff.gain(u, v), 0.0, 255.0) + 0.5);
      out[3 * u] = grey;
      out[3 * u + 1] = grey;
      out[3 * u + 2] = grey;
    }
  }
  if (const int kernel = lens_blur_kernel(noise); kernel > 0) {
    cv::GaussianBlur(frame, frame, cv::Size(kernel, kernel), noise.blur, noise.blur, cv::BORDER_REFLECT_101);
  }
  add_sensor_noise(frame, noise, frame_index);
  return frame;
}

}  // namespace terraclean::vision
