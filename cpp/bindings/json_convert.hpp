#pragma once
// Python values <-> JSON documents, keeping NaN and infinities so that the
// scenario rules (not the JSON syntax) report them with their paths.

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace terraclean::bindings {

/// dict, list, tuple, str, int, float, bool, None and numpy scalars/arrays.
/// Throws pybind11::type_error naming the JSON path of anything else.
nlohmann::ordered_json to_json(pybind11::handle value);

pybind11::object to_python(const nlohmann::ordered_json& value);

}  // namespace terraclean::bindings
