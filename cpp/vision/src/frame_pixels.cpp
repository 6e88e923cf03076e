// Fused pixel passes of the detector (see frame_pixels.hpp).

#include "frame_pixels.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace terraclean::vision::pixels {

void value_and_chroma(const cv::Mat& bgr, cv::Mat& value, cv::Mat& chroma) {
  CV_Assert(bgr.type() == CV_8UC3);
  value.create(bgr.size(), CV_8U);
  chroma.create(bgr.size(), CV_8U);
  for (int row = 0; row < bgr.rows; ++row) {
    const uchar* in = bgr.ptr<uchar>(row);
    uchar* v_out = value.ptr<uchar>(row);
    uchar* c_out = chroma.ptr<uchar>(row);
    int col = 0;
#if CV_SIMD128
    for (; col + 16 <= bgr.cols; col += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(in + 3 * col, b, g, r);
      const cv::v_uint8x16 hi = cv::v_max(b, cv::v_max(g, r));
      const cv::v_uint8x16 lo = cv::v_min(b, cv::v_min(g, r));
      cv::v_store(v_out + col, hi);
      cv::v_store(c_out + col, hi - lo);
    }
#endif
    for (; col < bgr.cols; ++col) {
      const uchar* p = in + 3 * col;
      const uchar hi = std::max(p[0], std::max(p[1], p[2]));
      const uchar lo = std::min(p[0], std::min(p[1], p[2]));
      v_out[col] = hi;
      c_out[col] = static_cast<uchar>(hi - lo);
    }
  }
}

void chroma_mask(const cv::Mat& bgr, const cv::Mat& threshold, cv::Mat& mask) {
  CV_Assert(bgr.type() == CV_8UC3 && threshold.type() == CV_8U && threshold.size() == bgr.size());
  mask.create(bgr.size(), CV_8U);
  for (int row = 0; row < bgr.rows; ++row) {
    const uchar* in = bgr.ptr<uchar>(row);
    const uchar* limit = threshold.ptr<uchar>(row);
    uchar* out = mask.ptr<uchar>(row);
    int col = 0;
#if CV_SIMD128
    for (; col + 16 <= bgr.cols; col += 16) {
      cv::v_uint8x16 b, g, r;
      cv::v_load_deinterleave(in + 3 * col, b, g, r);
      const cv::v_uint8x16 spread = cv::v_max(b, cv::v_max(g, r)) - cv::v_min(b, cv::v_min(g, r));
      cv::v_store(out + col, spread > cv::v_load(limit + col));
    }
#endif
    for (; col < bgr.cols; ++col) {
      const uchar* p = in + 3 * col;
      const int spread = std::max(p[0], std::max(p[1], p[2])) - std::min(p[0], std::min(p[1], p[2]));
      out[col] = spread > limit[col] ? 255 : 0;
    }
  }
}

namespace {

constexpr int kBlock = 16;   // Side of the averaged blocks [px].
constexpr int kDegree = 4;   // Degree of the brightness polynomial.

/// The monomials x^i y^j, i + j <= kDegree, at normalised block coordinates.
Eigen::VectorXd monomials(double x, double y) {
  Eigen::VectorXd terms((kDegree + 1) * (kDegree + 2) / 2);
  int k = 0;
  for (int total = 0; total <= kDegree; ++total) {
    for (int i = 0; i <= total; ++i) {
      terms[k++] = std::pow(x, i) * std::pow(y, total - i);
    }
  }
  return terms;
}

}  // namespace

cv::Mat floor_brightness(const cv::Mat& value, const cv::Mat& chroma) {
  const cv::Size blocks((value.cols + kBlock - 1) / kBlock, (value.rows + kBlock - 1) / kBlock);
  cv::Mat block_value;
  cv::Mat block_chroma;
  cv::resize(value, block_value, blocks, 0.0, 0.0, cv::INTER_AREA);
  cv::resize(chroma, block_chroma, blocks, 0.0, 0.0, cv::INTER_AREA);

  const int count = blocks.area();
  const auto normalised = [](int index, int size) { return size > 1 ? 2.0 * index / (size - 1) - 1.0 : 0.0; };
  Eigen::MatrixXd design(count, (kDegree + 1) * (kDegree + 2) / 2);
  Eigen::VectorXd level(count);
  std::vector<double> grey_levels;
  for (int by = 0; by < blocks.height; ++by) {
    for (int bx = 0; bx < blocks.width; ++bx) {
      const int k = by * blocks.width + bx;
      design.row(k) = monomials(normalised(bx, blocks.width), normalised(by, blocks.height)).transpose();
      level[k] = block_value.at<uchar>(by, bx);
      if (block_chroma.at<uchar>(by, bx) < 0.15 * level[k]) grey_levels.push_back(level[k]);
    }
  }
  // Start from the blocks near the median grey level, then refit on the blocks
  // that agree with the fit: floor, not line, robot or objects.
  double median = 128.0;
  if (!grey_levels.empty()) {
    std::nth_element(grey_levels.begin(), grey_levels.begin() + static_cast<long>(grey_levels.size() / 2),
                     grey_levels.end());
    median = grey_levels[grey_levels.size() / 2];
  }
  Eigen::VectorXd fit = Eigen::VectorXd::Constant(count, median);
  for (int round = 0; round < 5; ++round) {
    const double low = round == 0 ? 0.7 : 0.88;
    const double high = round == 0 ? 1.3 : 1.1;
    std::vector<int> chosen;
    for (int k = 0; k < count; ++k) {
      const int by = k / blocks.width;
      const int bx = k % blocks.width;
      const double ratio = level[k] / std::max(fit[k], 1.0);
      if (ratio > low && ratio < high && block_chroma.at<uchar>(by, bx) < 0.15 * level[k]) chosen.push_back(k);
    }
    if (chosen.size() < static_cast<std::size_t>(2 * design.cols())) break;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(chosen.size()), design.cols());
    Eigen::VectorXd b(static_cast<Eigen::Index>(chosen.size()));
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      a.row(static_cast<Eigen::Index>(i)) = design.row(chosen[i]);
      b[static_cast<Eigen::Index>(i)] = level[chosen[i]];
    }
    const Eigen::VectorXd coefficients = a.colPivHouseholderQr().solve(b);
    fit = design * coefficients;
  }

  cv::Mat block_fit(blocks, CV_32F);
  for (int k = 0; k < count; ++k) {
    block_fit.at<float>(k / blocks.width, k % blocks.width) = static_cast<float>(std::clamp(fit[k], 1.0, 255.0));
  }
  // Block centres sit at kBlock/2 - 0.5 px; a linear resize of the block grid
  // puts them there.
  cv::Mat brightness;
  cv::resize(block_fit, brightness, cv::Size(blocks.width * kBlock, blocks.height * kBlock), 0.0, 0.0,
             cv::INTER_LINEAR);
  return brightness(cv::Rect(0, 0, value.cols, value.rows)).clone();
}

}  // namespace terraclean::vision::pixels
