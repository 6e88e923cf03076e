// The vector environment for terraclean.vector: N C++ envs reset and
// stepped by C++ threads with the GIL released, NEXT_STEP autoreset, and
// batches as NumPy arrays. Actions are checked here, before any env runs.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "env_options.hpp"
#include "terraclean/env/vector_env.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

using Floats = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Integers = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using Seeds = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>;
using Flags = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

bool macro_mode(const env::VectorEnv& v) { return v.config().action_mode == env::ActionMode::macro; }

std::string shape_text(const py::array& array) { return py::str(array.attr("shape")).cast<std::string>(); }

std::string dtype_text(const py::array& array) { return py::str(array.dtype()).cast<std::string>(); }

/// `values` as a C-contiguous Array (of uint64 seeds or uint8 flags) of
/// shape (N,); raises ValueError naming `name` for another shape.
template <class Array>
Array per_env(const py::handle& values, std::size_t n, const char* name) {
  const auto array = py::array::ensure(values);
  if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != n) {
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(n) + ",), one per env, got " +
                          (array ? shape_text(array) : py::repr(values).cast<std::string>()));
  }
  return Array::ensure(array);
}

/// Copies `count` values of type T from a C-contiguous buffer.
template <class T>
std::vector<double> widen(const void* data, std::size_t count) {
  const T* values = static_cast<const T*>(data);
  return std::vector<double>(values, values + count);
}

/// Velocity mode: actions as N x 2 doubles; raises ValueError unless a
/// floating-point array of shape (N, 2) with finite values.
std::vector<double> wheel_actions(const py::handle& actions, std::size_t n) {
  const auto array = py::array::ensure(actions);
  // Built only for an error: a step's own cost is a few microseconds.
  const auto expected = [n] {
    return "actions must be a float array of shape (" + std::to_string(n) +
           ", 2) (left and right wheel speeds in [-1, 1] for each env)";
  };
  if (!array) {
    throw py::value_error(expected() + ", got " + py::repr(actions).cast<std::string>());
  }
  if (array.dtype().kind() != 'f') {
    throw py::value_error(expected() + ", got dtype " + dtype_text(array));
  }
  if (array.ndim() != 2 || static_cast<std::size_t>(array.shape(0)) != n || array.shape(1) != 2) {
    throw py::value_error(expected() + ", got shape " + shape_text(array));
  }
  // float32 (the action space's dtype) and float64 are read in place; other
  // widths and strided arrays are converted first.
  const bool contiguous = (array.flags() & py::array::c_style) != 0;
  std::vector<double> speeds;
  if (contiguous && array.dtype().is(py::dtype::of<float>())) {
    speeds = widen<float>(array.data(), 2 * n);
  } else if (contiguous && array.dtype().is(py::dtype::of<double>())) {
    speeds = widen<double>(array.data(), 2 * n);
  } else {
    speeds = widen<double>(Floats::ensure(array).data(), 2 * n);
  }
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (!std::isfinite(speeds[k])) {
      throw py::value_error("actions must be finite, got " + std::to_string(speeds[k]) + " for env " +
                            std::to_string(k / 2));
    }
  }
  return speeds;
}

/// Macro mode: actions as N int64s; raises ValueError unless an integer
/// array of shape (N,) with values in [0, count).
Integers macro_actions(const py::handle& actions, std::size_t n, std::size_t count) {
  const auto array = py::array::ensure(actions);
  const auto expected = [n, count] {
    return "macro actions must be an integer array of shape (" + std::to_string(n) + ",) with values in [0, " +
           std::to_string(count) + ")";
  };
  if (!array) {
    throw py::value_error(expected() + ", got " + py::repr(actions).cast<std::string>());
  }
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::value_error(expected() + ", got dtype " + dtype_text(array));
  }
  if (array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != n) {
    throw py::value_error(expected() + ", got shape " + shape_text(array));
  }
  if (kind == 'u') {
    const auto wide = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(array);
    for (std::size_t i = 0; i < n; ++i) {
      if (wide.data()[i] >= count) {
        throw py::value_error(expected() + ", got " + std::to_string(wide.data()[i]) + " for env " + std::to_string(i));
      }
    }
  }
  Integers values = Integers::ensure(array);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t a = values.data()[i];
    if (a < 0 || static_cast<std::uint64_t>(a) >= count) {
      throw py::value_error(expected() + ", got " + std::to_string(a) + " for env " + std::to_string(i));
    }
  }
  return values;
}

/// A new C-contiguous NumPy array of `shape`, stored in `holder`, as a span
/// of `count` values of type Out (bools and int64s take the 0/1 flags and
/// counts C++ writes as uint8 and uint64).
template <class T, class Out = T>
std::span<Out> new_array(py::object& holder, const std::vector<py::ssize_t>& shape, std::size_t count) {
  py::array_t<T> array(shape);
  Out* data = reinterpret_cast<Out*>(array.mutable_data());
  holder = std::move(array);
  return {data, count};
}

/// NumPy arrays for one batch, and the VectorOutputs that point into them.
/// Arrays that a batch does not fill are not made (a default py::array_t
/// would be an allocation of its own).
struct BatchArrays {
  py::object observations;  ///< float32 (N, size), unless images.
  py::object images;        ///< uint8 (N, H, W, 3), with observation="image".
  py::object rewards, terminated, truncated, removed, sim_time, path_length;
  py::object pushes_attempted, pushes_succeeded, contact_pushes, planning_seconds, physics_seconds;  ///< Macro mode.
  std::vector<env::MacroFailure> macro_failures;
  std::vector<std::string> truncations;
  bool as_images = false;
  bool macro = false;
  env::VectorOutputs outputs;

  /// `as_images`: the observations are images (observation="image");
  /// `macro`: the macro-mode info too.
  BatchArrays(const env::VectorEnv& v, bool images_wanted, bool macro_wanted)
      : as_images(images_wanted), macro(macro_wanted) {
    const auto n = static_cast<py::ssize_t>(v.size());
    const auto count = v.size();
    if (as_images) {
      const auto& c = v.config();
      outputs.images = new_array<std::uint8_t>(
          images, {n, py::ssize_t{c.image_height}, py::ssize_t{c.image_width}, py::ssize_t{3}}, count * v.image_size());
    } else {
      outputs.observations = new_array<float>(observations, {n, static_cast<py::ssize_t>(v.observation_size())},
                                              count * v.observation_size());
    }
    outputs.rewards = new_array<double>(rewards, {n}, count);
    outputs.terminated = new_array<bool, std::uint8_t>(terminated, {n}, count);
    outputs.truncated = new_array<bool, std::uint8_t>(truncated, {n}, count);
    outputs.removed = new_array<std::int64_t, std::uint64_t>(removed, {n}, count);
    outputs.sim_time = new_array<double>(sim_time, {n}, count);
    outputs.path_length = new_array<double>(path_length, {n}, count);
    if (macro) {
      outputs.pushes_attempted = new_array<std::int64_t, std::uint64_t>(pushes_attempted, {n}, count);
      outputs.pushes_succeeded = new_array<std::int64_t, std::uint64_t>(pushes_succeeded, {n}, count);
      outputs.contact_pushes = new_array<std::int64_t, std::uint64_t>(contact_pushes, {n}, count);
      outputs.planning_seconds = new_array<double>(planning_seconds, {n}, count);
      outputs.physics_seconds = new_array<double>(physics_seconds, {n}, count);
      macro_failures.resize(count);
      truncations.resize(count);
      outputs.macro_failures = macro_failures;
      outputs.truncations = truncations;
    }
  }

  /// True when no one but this set holds any of its arrays, so that a new
  /// batch may be written into them unseen.
  bool unshared() const {
    for (const py::object* array : {&observations, &images, &rewards, &terminated, &truncated, &removed, &sim_time,
                                    &path_length, &pushes_attempted, &pushes_succeeded, &contact_pushes,
                                    &planning_seconds, &physics_seconds}) {
      if (*array && array->ref_count() != 1) {
        return false;
      }
    }
    return true;
  }

  py::object observation() const { return as_images ? images : observations; }

  /// The info arrays, keyed as the single env's info.
  py::dict info() const {
    py::dict info;
    info["removed"] = removed;
    info["sim_time"] = sim_time;
    info["path_length"] = path_length;
    if (macro) {
      info["pushes_attempted"] = pushes_attempted;
      info["pushes_succeeded"] = pushes_succeeded;
      info["contact_pushes"] = contact_pushes;
      // Object arrays of str, as gymnasium.vector batches a str info.
      const auto strings = [](const auto& values, const auto& name) {
        py::array array(py::dtype("O"), std::vector<py::ssize_t>{static_cast<py::ssize_t>(values.size())});
        for (std::size_t i = 0; i < values.size(); ++i) {
          array[py::int_(i)] = py::str(std::string(name(values[i])));
        }
        return array;
      };
      const auto same = [](const std::string& text) -> const std::string& { return text; };
      info["macro_failure"] = strings(macro_failures, [](env::MacroFailure f) { return env::to_string(f); });
      info["truncation"] = strings(truncations, same);
      info["planning_seconds"] = planning_seconds;
      info["physics_seconds"] = physics_seconds;
    }
    return info;
  }
};

/// The step batches' arrays, kept for reuse: a step is written into a set
/// that nobody holds any more (the caller has let go of the step's result
/// and of every view of it) instead of new arrays, which would cost about a
/// tenth of a velocity batch to allocate. What a caller still holds is
/// never written again.
class BatchPool {
 public:
  /// A set for a batch of this kind: a kept one that is neither shared nor
  /// in a started step, or a new one (kept when there is room).
  std::shared_ptr<BatchArrays> take(const env::VectorEnv& v, bool images, bool macro) {
    std::shared_ptr<BatchArrays>* room = nullptr;
    for (std::shared_ptr<BatchArrays>& set : sets_) {
      if (set.use_count() != 1 || !set->unshared()) {
        continue;
      }
      if (set->as_images == images && set->macro == macro) {
        return set;
      }
      room = &set;
    }
    auto fresh = std::make_shared<BatchArrays>(v, images, macro);
    if (sets_.size() < kSets) {
      sets_.push_back(fresh);
    } else if (room != nullptr) {
      *room = fresh;  // a free set of another kind
    }
    return fresh;
  }

 private:
  // A caller typically holds the last step's result, and the Python
  // wrapper the observations before it: a third set lets a step loop
  // reuse its arrays, a fourth covers a started step.
  static constexpr std::size_t kSets = 4;
  std::vector<std::shared_ptr<BatchArrays>> sets_;
};

bool image_observations(const std::string& observation) {
  if (observation != "vector" && observation != "image") {
    throw py::value_error("observation must be 'vector' or 'image', got '" + observation + "'");
  }
  return observation == "image";
}

/// The VectorEnv that Python holds, with the arrays of a step that send()
/// started and recv() has not collected yet.
struct BoundVectorEnv {
  // Declared first, so destroyed last: the env finishes a started step,
  // which writes into these arrays, before it goes.
  BatchPool pool;
  std::shared_ptr<BatchArrays> sent;
  std::unique_ptr<env::VectorEnv> v;
};

/// A step's (observations, rewards, terminated, truncated, info).
py::tuple step_tuple(const BatchArrays& batch) {
  return py::make_tuple(batch.observation(), batch.rewards, batch.terminated, batch.truncated, batch.info());
}

/// Checks a step's actions and seeds, and steps the envs with the GIL
/// released: the whole step (VectorEnv::step() or step_macro()), or with
/// `started` only its first half (start_step() or start_step_macro(), which
/// copy the inputs), so that the workers know to spin for the next batch
/// only after a whole one.
void step_envs(env::VectorEnv& v, const py::handle& actions, const py::handle& autoreset_seeds, BatchArrays& batch,
               bool started) {
  const Seeds seeds = per_env<Seeds>(autoreset_seeds, v.size(), "autoreset_seeds");
  const std::span<const std::uint64_t> seed_span(seeds.data(), v.size());
  if (macro_mode(v)) {
    const Integers indices = macro_actions(actions, v.size(), v.action_count());
    const std::span<const std::int64_t> index_span(indices.data(), v.size());
    py::gil_scoped_release release;
    started ? v.start_step_macro(index_span, seed_span, batch.outputs) : v.step_macro(index_span, seed_span, batch.outputs);
  } else {
    const std::vector<double> speeds = wheel_actions(actions, v.size());
    py::gil_scoped_release release;
    started ? v.start_step(speeds, seed_span, batch.outputs) : v.step(speeds, seed_span, batch.outputs);
  }
}

/// Waits for the started step without the GIL.
void finish(env::VectorEnv& v) {
  py::gil_scoped_release release;
  v.finish_step();
}

/// Raises RuntimeError when send() started a step that recv() did not collect.
void check_not_sent(const BoundVectorEnv& b, const char* what) {
  if (b.sent) {
    throw std::runtime_error(std::string(what) + "() while a step started by send() runs: call recv() first");
  }
}

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<BoundVectorEnv>(m, "VectorEnv",
                             "num_envs C++ envs (terraclean.vector's core) stepped by num_threads C++ threads with "
                             "the GIL released; an env whose episode ended is reset on its next step (NEXT_STEP).")
      .def(py::init([](const std::vector<scenario::Scenario>& scenarios, const py::object& generator,
                       std::size_t num_envs, std::size_t num_threads, const py::kwargs& settings) {
             env::ScenarioSource source = scenario_source(scenarios, generator);
             const env::EnvConfig config = env_config(settings);
             py::gil_scoped_release release;
             auto bound = std::make_unique<BoundVectorEnv>();
             bound->v = std::make_unique<env::VectorEnv>(std::move(source), config, num_envs, num_threads);
             return bound;
           }),
           "scenarios"_a, "generator"_a = py::none(), py::kw_only(), "num_envs"_a, "num_threads"_a = 1,
           "Takes Env's arguments (scenarios, generator, and EnvConfig's fields as keywords), and num_envs and "
           "num_threads (capped at num_envs; 1 steps the envs in the calling thread).")
      .def_property_readonly("num_envs", [](const BoundVectorEnv& b) { return b.v->size(); })
      .def_property_readonly("num_threads", [](const BoundVectorEnv& b) { return b.v->threads(); })
      .def_property_readonly("action_mode",
                             [](const BoundVectorEnv& b) { return macro_mode(*b.v) ? "macro" : "velocity"; })
      .def_property_readonly("action_count", [](const BoundVectorEnv& b) { return b.v->action_count(); })
      .def_property_readonly("image_shape", [](const BoundVectorEnv& b) {
        return py::make_tuple(b.v->config().image_height, b.v->config().image_width, 3);
      })
      .def_property_readonly("observation_names", [](const BoundVectorEnv& b) { return b.v->layout().names; })
      .def_property_readonly("autoreset_pending",
                             [](const BoundVectorEnv& b) {
                               const auto pending = b.v->autoreset_pending();
                               py::array_t<bool> flags(static_cast<py::ssize_t>(pending.size()));
                               std::transform(pending.begin(), pending.end(), flags.mutable_data(),
                                              [](std::uint8_t f) { return f != 0; });
                               return flags;
                             },
                             "One bool per env: True where the next step resets the env (its episode ended).")
      .def_property_readonly("autoreset_envs",
                             [](const BoundVectorEnv& b) {
                               py::list envs;
                               const auto pending = b.v->autoreset_pending();
                               for (std::size_t i = 0; i < pending.size(); ++i) {
                                 if (pending[i] != 0) {
                                   envs.append(i);
                                 }
                               }
                               return envs;
                             },
                             "The indices of the envs that the next step resets, as a list.")
      .def(
          "env",
          [](BoundVectorEnv& b, std::size_t i) -> env::Env& {
            check_not_sent(b, "env");
            return b.v->env(i);
          },
          "i"_a,
          py::return_value_policy::reference_internal,
          "Env i (a terraclean._core.Env), e.g. to render it; not to be stepped on its own.")
      .def(
          "reset",
          [](BoundVectorEnv& b, const py::handle& seeds, const py::object& mask, const std::string& observation) {
            check_not_sent(b, "reset");
            env::VectorEnv& v = *b.v;
            const bool images = image_observations(observation);
            const Seeds seed_array = per_env<Seeds>(seeds, v.size(), "seeds");
            BatchArrays batch(v, images, false);
            const std::span<const std::uint64_t> seed_span(seed_array.data(), v.size());
            if (mask.is_none()) {
              py::gil_scoped_release release;
              v.reset(seed_span, batch.outputs);
            } else {
              const auto mask_array = py::array::ensure(mask);
              if (!mask_array || mask_array.dtype().kind() != 'b') {
                throw py::value_error("mask must be a bool array of shape (" + std::to_string(v.size()) + ",)");
              }
              const Flags flags = per_env<Flags>(mask_array, v.size(), "mask");
              py::gil_scoped_release release;
              v.reset(seed_span, {flags.data(), v.size()}, batch.outputs);
            }
            return py::make_tuple(batch.observation(), batch.info());
          },
          "seeds"_a, "mask"_a = py::none(), "observation"_a = "vector",
          "Resets env i with seeds[i] (uint64, shape (N,)); with a bool `mask`, only the envs where it is True "
          "(their rows of the result; the other rows are undefined). Returns (observations, info): float32 "
          "(N, size) observations, or uint8 (N, H, W, 3) RGB images with observation='image', and info arrays "
          "removed and sim_time.")
      .def(
          "step",
          [](BoundVectorEnv& b, const py::handle& actions, const py::handle& autoreset_seeds,
             const std::string& observation) {
            check_not_sent(b, "step");
            if (macro_mode(*b.v)) {
              throw py::value_error("step() takes wheel speeds, in velocity mode; this VectorEnv is in macro mode: "
                                    "use step_macro()");
            }
            const auto batch = b.pool.take(*b.v, image_observations(observation), false);
            step_envs(*b.v, actions, autoreset_seeds, *batch, /*started=*/false);
            return step_tuple(*batch);
          },
          "actions"_a, "autoreset_seeds"_a, "observation"_a = "vector",
          "Velocity mode: float actions of shape (N, 2); env i steps, or, where its last step ended the episode, "
          "is reset with autoreset_seeds[i] (reward 0, not terminated or truncated, the reset observation). "
          "Returns (observations, rewards, terminated, truncated, info) as arrays.")
      .def(
          "step_macro",
          [](BoundVectorEnv& b, const py::handle& actions, const py::handle& autoreset_seeds,
             const std::string& observation) {
            check_not_sent(b, "step_macro");
            if (!macro_mode(*b.v)) {
              throw py::value_error("step_macro() is for macro mode; this VectorEnv is in velocity mode: use step()");
            }
            const auto batch = b.pool.take(*b.v, image_observations(observation), true);
            step_envs(*b.v, actions, autoreset_seeds, *batch, /*started=*/false);
            return step_tuple(*batch);
          },
          "actions"_a, "autoreset_seeds"_a, "observation"_a = "vector",
          "Macro mode: integer actions of shape (N,) in [0, action_count); otherwise as step(), with info also "
          "holding macro_failure (str), planning_seconds and physics_seconds.")
      .def(
          "send",
          [](BoundVectorEnv& b, const py::handle& actions, const py::handle& autoreset_seeds,
             const std::string& observation) {
            check_not_sent(b, "send");
            auto batch = b.pool.take(*b.v, image_observations(observation), macro_mode(*b.v));
            step_envs(*b.v, actions, autoreset_seeds, *batch, /*started=*/true);
            b.sent = std::move(batch);
          },
          "actions"_a, "autoreset_seeds"_a, "observation"_a = "vector",
          "Starts step() (velocity mode) or step_macro() (macro mode) with these arguments, checked here, and "
          "returns while the C++ threads step the envs; recv() gives its result.")
      .def(
          "recv",
          [](BoundVectorEnv& b) {
            if (!b.sent) {
              throw std::runtime_error("recv() without a step started by send()");
            }
            const std::shared_ptr<BatchArrays> batch = std::move(b.sent);
            finish(*b.v);
            return step_tuple(*batch);
          },
          "Waits for the step send() started (this thread helps) and returns what step() or step_macro() would.")
      .def_property_readonly(
          "sent", [](const BoundVectorEnv& b) { return static_cast<bool>(b.sent); },
          "True between send() and recv().")
      .def(
          "action_masks",
          [](BoundVectorEnv& b) {
            check_not_sent(b, "action_masks");
            env::VectorEnv& v = *b.v;
            if (!macro_mode(v)) {
              throw py::value_error("action_masks() needs action_mode='macro'");
            }
            std::vector<std::uint8_t> masks(v.size() * v.action_count());
            {
              py::gil_scoped_release release;
              v.action_masks(masks);
            }
            py::array_t<bool> flags({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(v.action_count())});
            std::transform(masks.begin(), masks.end(), flags.mutable_data(), [](std::uint8_t f) { return f != 0; });
            return flags;
          },
          "Macro mode: bool (N, action_count), each env's Env.action_mask(), computed in the threads.");
}

}  // namespace terraclean::bindings
