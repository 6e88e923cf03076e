#pragma once
// Small conversions that several bind_<part>.cpp files share: points as
// tuples, path-like objects as strings, and pictures.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>

#include <opencv2/core.hpp>
#include <string>

#include "terraclean/geometry/types.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/render/top_down.hpp"

namespace terraclean::bindings {

/// A point as the tuple (x, y) [m].
pybind11::tuple xy(const geometry::Vec2& p);

/// os.fspath(path) as a string: str and pathlib paths alike.
std::string fspath(const pybind11::object& path);

/// Picture settings; raises ValueError naming `width` outside [16, 16384] px.
render::TopDownOptions picture_options(int width_px, bool labels = true);

/// GeneratorOptions from terraclean.generate's keyword arguments; raises
/// TypeError naming an unknown key or a value of the wrong type.
scenario::GeneratorOptions generator_options(const pybind11::dict& kwargs);

/// Runs `work`, which must touch no Python object, with the GIL released,
/// so that other Python threads run while C++ draws, plans or steps.
template <class Work>
auto without_gil(Work&& work) {
  pybind11::gil_scoped_release release;
  return work();
}

/// A BGR picture as an (H, W, 3) uint8 RGB array.
pybind11::array_t<std::uint8_t> rgb_of(const cv::Mat& bgr);

/// An (H, W, 3) uint8 RGB array as a BGR picture; raises ValueError
/// naming the shape if it is not one.
cv::Mat bgr_of(const pybind11::array_t<std::uint8_t, pybind11::array::c_style | pybind11::array::forcecast>& rgb);

/// `image` encoded as PNG bytes.
pybind11::bytes png_bytes(const cv::Mat& image);

}  // namespace terraclean::bindings
