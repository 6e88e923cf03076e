#include "conversions.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace terraclean::bindings {
namespace py = pybind11;

py::tuple xy(const geometry::Vec2& p) { return py::make_tuple(p.x(), p.y()); }

std::string fspath(const py::object& path) { return py::module_::import("os").attr("fspath")(path).cast<std::string>(); }

render::TopDownOptions picture_options(int width_px, bool labels) {
  if (width_px < 16 || width_px > 16384) {
    throw py::value_error("width must be in [16, 16384] pixels, got " + std::to_string(width_px));
  }
  render::TopDownOptions options;
  options.width_px = width_px;
  options.labels = labels;
  return options;
}

py::bytes png_bytes(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

pybind11::array_t<std::uint8_t> rgb_of(const cv::Mat& bgr) {
  pybind11::array_t<std::uint8_t> rgb({bgr.rows, bgr.cols, 3});
  cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, rgb.mutable_data());
  cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat bgr_of(const pybind11::array_t<std::uint8_t, pybind11::array::c_style | pybind11::array::forcecast>& rgb) {
  if (rgb.ndim() != 3 || rgb.shape(2) != 3) {
    std::string shape;
    for (pybind11::ssize_t i = 0; i < rgb.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(rgb.shape(i));
    throw pybind11::value_error("image must be an (H, W, 3) uint8 RGB array, got shape (" + shape + ")");
  }
  const cv::Mat view(static_cast<int>(rgb.shape(0)), static_cast<int>(rgb.shape(1)), CV_8UC3,
                     const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace terraclean::bindings
