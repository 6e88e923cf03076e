#include "terraclean/env/primitive_controller.hpp"
#include "terraclean/sim_loop/sim_perception.hpp"

#include <algorithm>
#include <stdexcept>

namespace terraclean::env {

PrimitiveController::PrimitiveController(const behavior::ExecutiveConfig& config) : config_(config) {}

PrimitiveController::~PrimitiveController() = default;
PrimitiveController::PrimitiveController(PrimitiveController&&) noexcept = default;
PrimitiveController& PrimitiveController::operator=(PrimitiveController&&) noexcept = default;

void PrimitiveController::reset(const Env& env) {
  executive_ = std::make_unique<behavior::Executive>(env.scenario(), config_);
  perception_ = std::make_unique<sim_loop::SimPerception>(env.simulator());
  executive_->begin(perception_->observe());
}

std::array<double, 2> PrimitiveController::act(const Env& env) {
  if (!executive_) {
    throw std::logic_error("PrimitiveController::reset(env) must be called before act()");
  }
  const auto wheels = executive_->tick(perception_->observe());
  if (!wheels) {
    return {0.0, 0.0};
  }
  const double max_speed = env.scenario().robot.max_speed;
  return {std::clamp(wheels->left / max_speed, -1.0, 1.0), std::clamp(wheels->right / max_speed, -1.0, 1.0)};
}

const behavior::RunResult& PrimitiveController::result() const {
  if (!executive_) {
    throw std::logic_error("PrimitiveController::reset(env) must be called before result()");
  }
  return executive_->result();
}

}  // namespace terraclean::env
