// Pictures in Python: PNG files, PNG bytes for Jupyter, and RGB arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/imgproc.hpp>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "terraclean/render/top_down.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

void bind_render(py::module_& /*module*/) {
  // Adds the picture methods to the Scenario class bound in bind_scenario.cpp.
  auto scenario_class = py::reinterpret_borrow<py::class_<scenario::Scenario>>(py::type::of<scenario::Scenario>());
  scenario_class
      .def(
          "render",
          [](const scenario::Scenario& s, const py::object& path, int width_px, bool labels) {
            const auto options = picture_options(width_px, labels);
            const std::string file = fspath(path);
            without_gil([&] {
              render::save_png(render::render_scenario(s, options), file);
            });
          },
          "path"_a, "width"_a = 800, "labels"_a = true,
          "Draw the scenario from above into a PNG file: floor, boundary line, objects with ids, robot with "
          "heading and manoeuvre disc, scale bar.")
      .def(
          "png",
          [](const scenario::Scenario& s, int width_px, bool labels) {
            const auto options = picture_options(width_px, labels);
            return png_bytes(without_gil([&] { return render::render_scenario(s, options); }));
          },
          "width"_a = 800, "labels"_a = true, "The picture as PNG bytes.")
      .def("_repr_png_", [](const scenario::Scenario& s) { return png_bytes(render::render_scenario(s, picture_options(480))); })
      .def(
          "image",
          [](const scenario::Scenario& s, int width_px, bool labels) {
            const auto options = picture_options(width_px, labels);
            const cv::Mat bgr = without_gil([&] { return render::render_scenario(s, options); });
            py::array_t<std::uint8_t> rgb({bgr.rows, bgr.cols, 3});
            cv::Mat view(bgr.rows, bgr.cols, CV_8UC3, rgb.mutable_data());
            cv::cvtColor(bgr, view, cv::COLOR_BGR2RGB);
            return rgb;
          },
          "width"_a = 800, "labels"_a = true, "The picture as an (H, W, 3) uint8 array in RGB order.");
}

}  // namespace terraclean::bindings
