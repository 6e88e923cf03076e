// Env's image observation, drawn by render::ObservationImage.

#include <stdexcept>
#include <string>

#include "terraclean/env/env.hpp"
#include "terraclean/render/observation_image.hpp"

namespace terraclean::env {

std::vector<std::uint8_t> Env::image() const {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(config_.image_width) * config_.image_height * 3);
  draw_image(rgb);
  return rgb;
}

void Env::draw_image(std::span<std::uint8_t> rgb) const {
  const sim::Simulator& sim = simulator();  // throws before reset()
  if (!image_) {
    image_ = std::make_unique<render::ObservationImage>(*scenario_, config_.image_width, config_.image_height);
  }
  std::vector<render::ObjectPlacement> objects;
  objects.reserve(sim.objects().size());
  for (const sim::ObjectState& state : sim.objects()) {
    objects.push_back({state.position, state.angle});
  }
  image_->draw(objects, sim.robot().pose, rgb);
}

}  // namespace terraclean::env
