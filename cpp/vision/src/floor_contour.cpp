// Floor-mapped contours and their geometry (see floor_contour.hpp).

#include "floor_contour.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace terraclean::vision::contour {

std::vector<Vec2> to_floor(const Calibration& calibration, const std::vector<cv::Point>& pixels, cv::Point offset,
                           double outward) {
  const int n = static_cast<int>(pixels.size());
  std::vector<Vec2> floor;
  floor.reserve(pixels.size());
  if (n == 0) return floor;
  // cv::findContours orders outer contours one way round; the sign of the
  // area says which way, and so which side of the tangent is outside.
  double twice_area = 0.0;
  for (int i = 0; i < n; ++i) {
    const cv::Point& a = pixels[i];
    const cv::Point& b = pixels[(i + 1) % n];
    twice_area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  const double side = twice_area >= 0.0 ? 1.0 : -1.0;
  constexpr int kReach = 2;  // Tangent from the points this far either side [contour steps].
  for (int i = 0; i < n; ++i) {
    const cv::Point& next = pixels[(i + kReach) % n];
    const cv::Point& previous = pixels[((i - kReach) % n + n) % n];
    Vec2 normal(side * (next.y - previous.y), -side * (next.x - previous.x));
    const double length = normal.norm();
    if (length > 0.0) normal /= length;
    const Vec2 pixel(pixels[i].x + offset.x + outward * normal.x(), pixels[i].y + offset.y + outward * normal.y());
    floor.push_back(calibration.to_floor(pixel));
  }
  return floor;
}

double area(const std::vector<Vec2>& polygon) {
  if (polygon.size() < 3) return 0.0;
  const Vec2 origin = polygon.front();
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    twice += geometry::cross(polygon[i] - origin, polygon[i + 1] - origin);
  }
  return 0.5 * twice;
}

Vec2 centroid(const std::vector<Vec2>& polygon) {
  if (polygon.empty()) return {0.0, 0.0};
  // Relative to the first vertex, which keeps the sums well conditioned.
  const Vec2 origin = polygon.front();
  double twice_area = 0.0;
  Vec2 moment(0.0, 0.0);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i] - origin;
    const Vec2 b = polygon[(i + 1) % polygon.size()] - origin;
    const double c = geometry::cross(a, b);
    twice_area += c;
    moment += c * (a + b);
  }
  if (std::abs(twice_area) < 1e-18) {
    Vec2 mean(0.0, 0.0);
    for (const Vec2& p : polygon) mean += p;
    return mean / static_cast<double>(polygon.size());
  }
  return origin + moment / (3.0 * twice_area);
}

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (points.size() < 3) return points;
  // Andrew's monotone chain: lower hull left to right, upper hull back.
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && geometry::cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && geometry::cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

double distance_to_boundary(const std::vector<Vec2>& hull, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % hull.size()];
    const Vec2 edge = b - a;
    const double length2 = edge.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(edge) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * edge - p).norm());
  }
  return best;
}

CircleFit fit_circle(const std::vector<Vec2>& points) {
  CircleFit fit;
  if (points.size() < 3) return fit;
  Vec2 mean(0.0, 0.0);
  for (const Vec2& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  // Algebraic (Kasa) fit about the mean: x^2 + y^2 + D x + E y + F = 0.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Vec2& p : points) {
    const Vec2 q = p - mean;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    normal += row * row.transpose();
    rhs -= row * q.squaredNorm();
  }
  const Eigen::Vector3d def = normal.ldlt().solve(rhs);
  Vec2 center(-0.5 * def[0], -0.5 * def[1]);
  double radius = std::sqrt(std::max(center.squaredNorm() - def[2], 0.0));
  // Gauss-Newton on the geometric distances.
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const Vec2& p : points) {
      const Vec2 d = p - mean - center;
      const double distance = d.norm();
      if (distance < 1e-12) continue;
      const Eigen::Vector3d j(-d.x() / distance, -d.y() / distance, -1.0);
      jtj += j * j.transpose();
      jtr += j * (distance - radius);
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    center += step.head<2>();
    radius += step[2];
    if (step.norm() < 1e-10) break;
  }
  fit.center = mean + center;
  fit.radius = radius;
  for (const Vec2& p : points) {
    fit.max_residual = std::max(fit.max_residual, std::abs((p - fit.center).norm() - radius));
  }
  return fit;
}

double enclosing_radius(const std::vector<Vec2>& points) {
  if (points.empty()) return 0.0;
  // In float about the first point: sub-micrometre resolution at object scale.
  const Vec2 origin = points.front();
  std::vector<cv::Point2f> relative;
  relative.reserve(points.size());
  for (const Vec2& p : points) {
    relative.emplace_back(static_cast<float>(p.x() - origin.x()), static_cast<float>(p.y() - origin.y()));
  }
  cv::Point2f center;
  float radius = 0.0F;
  cv::minEnclosingCircle(relative, center, radius);
  return radius;
}

}  // namespace terraclean::vision::contour
