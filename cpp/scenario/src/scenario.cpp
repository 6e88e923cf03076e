#include "terraclean/scenario/scenario.hpp"

#include <cmath>

namespace terraclean::scenario {

geometry::OrientedRect Robot::body() const {
  return {pose.position, footprint.length, footprint.width, pose.heading};
}

double Robot::circumradius() const { return 0.5 * std::hypot(footprint.length, footprint.width); }

geometry::OrientedRect Object::box() const { return {position, size.x(), size.y(), angle}; }

}  // namespace terraclean::scenario
