#pragma once
// One wrap function per part; module.cpp calls them all.

#include <pybind11/pybind11.h>

namespace terraclean::bindings {

void bind_scenario(pybind11::module_& module);
void bind_render(pybind11::module_& module);
void bind_planning(pybind11::module_& module);
void bind_grid_astar(pybind11::module_& module);
void bind_behavior(pybind11::module_& module);
void bind_env(pybind11::module_& module);
void bind_vector_env(pybind11::module_& module);
void bind_vision(pybind11::module_& module);
void bind_lens_calibration(pybind11::module_& module);
void bind_link(pybind11::module_& module);

}  // namespace terraclean::bindings
