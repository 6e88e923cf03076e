#include "json_convert.hpp"

#include <string>

namespace terraclean::bindings {
namespace py = pybind11;
using Json = nlohmann::ordered_json;

namespace {

/// As deep as the scenario reader accepts; also stops reference cycles.
constexpr std::size_t kMaxDepth = 64;

Json convert(py::handle value, const std::string& path, std::size_t depth) {
  if (depth > kMaxDepth) {
    throw py::value_error((path.empty() ? "/" : path) + ": nested deeper than " + std::to_string(kMaxDepth) +
                          " levels (or a reference cycle)");
  }
  if (value.is_none()) {
    return nullptr;
  }
  if (py::isinstance<py::bool_>(value)) {
    return value.cast<bool>();
  }
  if (py::isinstance<py::str>(value)) {
    try {
      return value.cast<std::string>();
    } catch (const py::cast_error&) {
      PyErr_Clear();
      throw py::value_error((path.empty() ? "/" : path) + ": must be valid Unicode text (no lone surrogates)");
    }
  }
  if (py::hasattr(value, "dtype") && py::hasattr(value, "tolist")) {
    return convert(value.attr("tolist")(), path, depth + 1);  // numpy scalars and arrays
  }
  if (py::isinstance<py::float_>(value)) {
    return value.cast<double>();
  }
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    const py::int_ integer = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (!integer) {
      throw py::error_already_set();
    }
    try {
      return integer.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return integer.cast<double>();  // beyond 64 bits: as JSON would read it
    }
  }
  if (py::hasattr(value, "__float__")) {
    return value.cast<double>();
  }
  if (py::isinstance<py::dict>(value)) {
    Json object = Json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error((path.empty() ? "/" : path) + ": keys must be strings, got " +
                             py::repr(key).cast<std::string>());
      }
      const std::string name = key.cast<std::string>();
      object[name] = convert(item, path + "/" + name, depth + 1);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Json array = Json::array();
    std::size_t index = 0;
    for (const py::handle item : value) {
      array.push_back(convert(item, path + "/" + std::to_string(index++), depth + 1));
    }
    return array;
  }
  throw py::type_error((path.empty() ? "/" : path) + ": cannot be written as JSON, got " +
                       py::repr(value).cast<std::string>());
}

}  // namespace

Json to_json(py::handle value) { return convert(value, "", 0); }

py::object to_python(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(value.get<double>());
    case Json::value_t::string:
      return py::str(value.get<std::string>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& item : value) {
        list.append(to_python(item));
      }
      return list;
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) {
        dict[py::str(key)] = to_python(item);
      }
      return dict;
    }
    default:
      return py::none();
  }
}

}  // namespace terraclean::bindings
