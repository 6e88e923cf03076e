#include "conversions.hpp"

#include <opencv2/imgcodecs.hpp>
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

}  // namespace terraclean::bindings
