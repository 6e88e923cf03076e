#pragma once
/// What the executive sees: the world interface of the sense-plan-act loop.
/// Simulator ground truth (terraclean/sim_loop/sim_perception.hpp) or the
/// camera (terraclean/perception/vision_perception.hpp).

#include <vector>

#include "terraclean/scenario/scenario.hpp"

namespace terraclean::behavior {

/// One observation.
struct WorldView {
  double time = 0.0;                     ///< When it was taken [s].
  scenario::Pose robot;                  ///< The robot's pose [m, rad].
  std::vector<scenario::Object> objects; ///< Objects still on the territory, where they are now.
  std::vector<scenario::Object> gone;    ///< Objects already out, where they are now.
  double outside_for = 0.0;              ///< How long the robot's body has been fully outside, at a stretch [s].
  bool robot_lost = false;               ///< The robot's pose is not known (no marker for several frames, or no camera): stop.
  /// Perception is not yet sure of what it shows: some object was first
  /// seen only a few frames ago, or was missed in the last frames. A
  /// decision that nothing can be pushed is then not final.
  bool settling = false;
};

class Perception {
 public:
  virtual ~Perception() = default;
  /// The current state of the world.
  virtual WorldView observe() = 0;
};

}  // namespace terraclean::behavior
