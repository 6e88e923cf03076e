// Grid A* in Python: terraclean._core.grid_astar on a numpy occupancy grid.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "bindings.hpp"
#include "terraclean/planning/grid_astar.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    text += (i > 0 ? ", " : "") + std::to_string(a.shape(i));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

/// The grid as a C-contiguous array of one byte per cell, nonzero = blocked.
/// bool and uint8 arrays that are already C-contiguous are used as they are;
/// anything else becomes `blocked != 0` (so NaN counts as blocked).
py::array blocked_bytes(const py::object& blocked) {
  const py::module_ np = py::module_::import("numpy");
  py::array a = np.attr("asarray")(blocked);
  if (a.ndim() != 2) {
    throw py::value_error("blocked must be a 2-D array of shape (rows, cols), got shape " + shape_text(a));
  }
  if (a.shape(0) == 0 || a.shape(1) == 0) {
    throw py::value_error("blocked must have at least one row and one column, got shape " + shape_text(a));
  }
  constexpr auto int_max = static_cast<py::ssize_t>(std::numeric_limits<int>::max());
  if (a.shape(0) > int_max || a.shape(1) > int_max) {
    throw py::value_error("blocked is too large: shape " + shape_text(a));
  }
  const char kind = a.dtype().kind();
  if (a.dtype().itemsize() == 1 && (kind == 'b' || kind == 'u')) {
    return np.attr("ascontiguousarray")(a);  // the same array when already contiguous
  }
  return np.attr("ascontiguousarray")(np.attr("not_equal")(a, 0), "dtype"_a = np.attr("bool_"));
}

/// A (row, col) pair of integers inside a grid of `rows` x `cols` cells.
planning::GridCell cell_arg(const char* name, const py::object& value, py::ssize_t rows, py::ssize_t cols) {
  const auto fail = [&](const std::string& why) {
    throw py::value_error(std::string(name) + " " + why + ", got " + py::repr(value).cast<std::string>());
  };
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || !py::hasattr(value, "__len__") ||
      !py::hasattr(value, "__getitem__") || py::len(value) != 2) {
    fail("must be a (row, col) pair of integers");
  }
  long long rc[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const py::object item = value[py::int_(i)];
    // Integers and integer numpy scalars only: 1.5 and True are refused.
    if (py::isinstance<py::bool_>(item) || !py::hasattr(item, "__index__")) {
      fail("must be a (row, col) pair of integers");
    }
    const py::int_ number = item.attr("__index__")();
    const py::int_ low(-1);
    const py::int_ high(std::numeric_limits<int>::max());
    if (number.attr("__lt__")(low).cast<bool>() || number.attr("__gt__")(high).cast<bool>()) {
      rc[i] = -1;  // far outside either way
    } else {
      rc[i] = number.cast<long long>();
    }
  }
  if (rc[0] < 0 || rc[0] >= rows || rc[1] < 0 || rc[1] >= cols) {
    fail("is outside the grid of shape (" + std::to_string(rows) + ", " + std::to_string(cols) + ")");
  }
  return {static_cast<int>(rc[1]), static_cast<int>(rc[0])};
}

py::tuple grid_astar(const py::object& blocked, const py::object& start, const py::object& goal,
                     double diagonal_cost) {
  if (!(diagonal_cost >= 1.0 && diagonal_cost <= 2.0)) {
    throw py::value_error("diagonal_cost must be in [1, 2], got " +
                          py::repr(py::float_(diagonal_cost)).cast<std::string>());
  }
  const py::array grid_array = blocked_bytes(blocked);
  const py::ssize_t rows = grid_array.shape(0);
  const py::ssize_t cols = grid_array.shape(1);
  const planning::GridCell from = cell_arg("start", start, rows, cols);
  const planning::GridCell to = cell_arg("goal", goal, rows, cols);

  planning::GridView grid;
  grid.width = static_cast<int>(cols);
  grid.height = static_cast<int>(rows);
  grid.blocked = static_cast<const std::uint8_t*>(grid_array.data());
  planning::AstarOptions options;
  options.diagonal_cost = diagonal_cost;

  // One search object per thread, so that its buffers are reused between
  // calls and threads can search at the same time.
  static thread_local planning::GridAstar astar;
  planning::GridPath path;
  {
    py::gil_scoped_release release;
    path = astar.find_path(grid, from, to, options);
  }

  const py::int_ expansions(static_cast<unsigned long long>(path.expansions));
  if (!path.found) {
    return py::make_tuple(py::none(), 0.0, expansions);
  }
  const auto n = static_cast<py::ssize_t>(path.cells.size());
  py::array_t<std::int32_t> cells({n, static_cast<py::ssize_t>(2)});
  std::int32_t* out = cells.mutable_data();
  for (const planning::GridCell& c : path.cells) {
    *out++ = c.y;
    *out++ = c.x;
  }
  return py::make_tuple(cells, path.cost, expansions);
}

}  // namespace

void bind_grid_astar(py::module_& module) {
  module.def("grid_astar", &grid_astar, "blocked"_a, "start"_a, "goal"_a, "diagonal_cost"_a = std::sqrt(2.0),
             R"doc(Cheapest 8-connected path on an occupancy grid, by A*.

blocked: 2-D array of shape (rows, cols); nonzero (True) cells are obstacles.
    C-contiguous bool or uint8 arrays are used without a copy; other arrays
    are converted (blocked != 0).
start, goal: (row, col) cells inside the grid (ValueError otherwise).
diagonal_cost: cost of a diagonal step in straight steps, in [1, 2]; the
    default sqrt(2) gives octile lengths, 1 gives Chebyshev lengths (and the
    fastest search). Diagonal steps may pass between two blocked orthogonal
    neighbours.

Returns (path, cost, expansions): path is an int32 array of shape (N, 2) of
(row, col) from start to goal, both included, or None when there is no path
(also when start or goal is blocked); cost is the path cost in straight steps
(0.0 without a path); expansions counts the cells taken off the open list.
The path is optimal, and ties are broken deterministically (smaller f, then
larger g, then smaller row-major index). The GIL is released during the
search; each thread keeps its own reusable search buffers.)doc");
}

}  // namespace terraclean::bindings
