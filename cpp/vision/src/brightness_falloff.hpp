#pragma once
// The scene-side degradations of CameraNoise that every synthetic view
// shares: the brightness falloff (a left-to-right gradient times
// vignetting) and the lens blur's kernel. Private to the renderers.

#include <opencv2/core.hpp>

#include "terraclean/vision/camera_renderer.hpp"

namespace terraclean::vision {

/// Brightness gain of each pixel of a `width` x `height` image.
class BrightnessFalloff {
 public:
  BrightnessFalloff(const CameraNoise& noise, int width, int height)
      : gradient_(noise.gradient), vignetting_(noise.vignetting), width_(width), height_(height) {
    const double diagonal2 = 0.25 * ((width - 1.0) * (width - 1.0) + (height - 1.0) * (height - 1.0));
    inverse_corner_radius2_ = diagonal2 > 0.0 ? 1.0 / diagonal2 : 0.0;
  }

  /// The gain of pixel (u, v): 1 - gradient * u / (width - 1), times
  /// 1 - vignetting * (radius / corner radius)^2.
  double gain(int u, int v) const {
    const double across = width_ > 1 ? static_cast<double>(u) / (width_ - 1) : 0.0;
    const double du = u - 0.5 * (width_ - 1);
    const double dv = v - 0.5 * (height_ - 1);
    return (1.0 - gradient_ * across) * (1.0 - vignetting_ * (du * du + dv * dv) * inverse_corner_radius2_);
  }

 private:
  double gradient_;
  double vignetting_;
  int width_;
  int height_;
  double inverse_corner_radius2_ = 0.0;
};

/// The side of the Gaussian kernel of the lens blur [px], 0 without blur:
/// OpenCV's own choice for 8-bit images.
inline int lens_blur_kernel(const CameraNoise& noise) {
  return noise.blur > 0.0 ? (cvRound(noise.blur * 6.0 + 1.0) | 1) : 0;
}

}  // namespace terraclean::vision
