#pragma once
// Fused passes over the BGR pixels of a camera frame for the detector: each
// reads every pixel once and computes brightness and chroma together, so no
// full-frame colour conversion is needed (internal to cpp/vision).

#include <opencv2/core.hpp>

namespace terraclean::vision::pixels {

/// For every pixel of `bgr` (CV_8UC3): `value` = max(B, G, R) and `chroma` =
/// max(B, G, R) - min(B, G, R), both CV_8U grey levels.
void value_and_chroma(const cv::Mat& bgr, cv::Mat& value, cv::Mat& chroma);

/// `mask` (CV_8U, 255 or 0) marks the pixels of `bgr` whose chroma
/// max(B, G, R) - min(B, G, R) exceeds the per-pixel `threshold` (CV_8U, the
/// same size) [grey levels].
void chroma_mask(const cv::Mat& bgr, const cv::Mat& threshold, cv::Mat& mask);

/// The brightness of the bare floor under every pixel [grey levels, CV_32F of
/// `value`'s size]: a smooth surface (a polynomial of degree 4 in u and v)
/// fitted robustly to 16 x 16 px block averages of `value` that look like
/// floor (unsaturated, neither much darker nor brighter than the fit), so the
/// boundary line, the robot and the objects do not pull it. Follows lighting
/// gradients and vignetting.
cv::Mat floor_brightness(const cv::Mat& value, const cv::Mat& chroma);

}  // namespace terraclean::vision::pixels
