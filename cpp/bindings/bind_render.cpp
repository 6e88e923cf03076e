// Pictures in Python: PNG files, PNG bytes for Jupyter, and RGB arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "bindings.hpp"
#include "terraclean/render/top_down.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

render::TopDownOptions options_for(int width_px, bool labels) {
  if (width_px < 16 || width_px > 16384) {
    throw py::value_error("width must be in [16, 16384] pixels, got " + std::to_string(width_px));
  }
  render::TopDownOptions options;
  options.width_px = width_px;
  options.labels = labels;
  return options;
}

py::bytes png_bytes(const scenario::Scenario& s, int width_px, bool labels) {
  const cv::Mat image = render::render_scenario(s, options_for(width_px, labels));
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace

void bind_render(py::module_& /*module*/) {
  // Adds the picture methods to the Scenario class bound in bind_scenario.cpp.
  auto scenario_class = py::reinterpret_borrow<py::class_<scenario::Scenario>>(py::type::of<scenario::Scenario>());
  scenario_class
      .def(
          "render",
          [](const scenario::Scenario& s, const py::object& path, int width_px, bool labels) {
            const cv::Mat image = render::render_scenario(s, options_for(width_px, labels));
            render::save_png(image, py::module_::import("os").attr("fspath")(path).cast<std::string>());
          },
          "path"_a, "width"_a = 800, "labels"_a = true,
          "Draw the scenario from above into a PNG file: floor, boundary line, objects with ids, robot with "
          "heading and manoeuvre disc, scale bar.")
      .def("png", &png_bytes, "width"_a = 800, "labels"_a = true, "The picture as PNG bytes.")
      .def("_repr_png_", [](const scenario::Scenario& s) { return png_bytes(s, 480, true); })
      .def(
          "image",
          [](const scenario::Scenario& s, int width_px, bool labels) {
            const cv::Mat bgr = render::render_scenario(s, options_for(width_px, labels));
            py::array_t<std::uint8_t> rgb({bgr.rows, bgr.cols, 3});
            cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, rgb.mutable_data());
            cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
            return rgb;
          },
          "width"_a = 800, "labels"_a = true, "The picture as an (H, W, 3) uint8 array in RGB order.");
}

}  // namespace terraclean::bindings
