#include "terraclean/sim_loop/sim_perception.hpp"

namespace terraclean::sim_loop {

behavior::WorldView SimPerception::observe() {
  behavior::WorldView view;
  view.time = simulator_.time();
  view.robot = simulator_.robot().pose;
  const auto& objects = simulator_.scenario().objects;
  const auto& states = simulator_.objects();
  for (std::size_t i = 0; i < states.size(); ++i) {
    scenario::Object seen = objects[i];
    seen.position = states[i].position;
    seen.angle = states[i].angle;
    (states[i].removed ? view.gone : view.objects).push_back(seen);
  }
  if (simulator_.robot_outside()) {
    if (outside_since_ < 0.0) {
      outside_since_ = view.time;
    }
    view.outside_for = view.time - outside_since_;
  } else {
    outside_since_ = -1.0;
  }
  return view;
}

}  // namespace terraclean::sim_loop
