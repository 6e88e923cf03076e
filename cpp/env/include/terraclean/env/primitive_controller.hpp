#pragma once
/// The paper's primitive model driving an Env in velocity mode: the
/// closed-loop executive, ticked once per env step on the env's ground
/// truth, its wheel speeds returned as the env's normalised action.

#include <array>
#include <memory>

#include "terraclean/behavior/executive.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"
#include "terraclean/sim_loop/simulate.hpp"
#include "terraclean/env/env.hpp"

namespace terraclean::env {

class PrimitiveController {
 public:
  explicit PrimitiveController(const behavior::ExecutiveConfig& config = {});
  ~PrimitiveController();
  PrimitiveController(PrimitiveController&&) noexcept;
  PrimitiveController& operator=(PrimitiveController&&) noexcept;

  /// Starts following the model on `env`'s current episode; call after
  /// each env.reset(). `env` must outlive the controller's use of it.
  void reset(const Env& env);
  /// The action for `env`'s current state: left and right wheel speeds as
  /// fractions of max_speed in [-1, 1]; zeros once the executive has ended
  /// (cleared, impossible or failed). Throws std::logic_error before reset().
  std::array<double, 2> act(const Env& env);
  /// The executive's run so far (outcome, reason, pushes).
  const behavior::RunResult& result() const;

 private:
  behavior::ExecutiveConfig config_;
  std::unique_ptr<behavior::Executive> executive_;
  std::unique_ptr<sim_loop::SimPerception> perception_;
};

}  // namespace terraclean::env
