// terraclean._core: the compiled core of the terraclean package.

#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, module) {
  module.doc() = "terraclean's C++ core: scenarios, geometry, planning, simulation and pictures";
  module.attr("__version__") = TERRACLEAN_VERSION;
  terraclean::bindings::bind_scenario(module);
  terraclean::bindings::bind_render(module);
  terraclean::bindings::bind_planning(module);
  terraclean::bindings::bind_grid_astar(module);
  terraclean::bindings::bind_behavior(module);
  terraclean::bindings::bind_env(module);
  terraclean::bindings::bind_vector_env(module);
  terraclean::bindings::bind_vision(module);
  terraclean::bindings::bind_lens_calibration(module);
  terraclean::bindings::bind_link(module);
}
