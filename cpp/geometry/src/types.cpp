#include "terraclean/geometry/types.hpp"

#include <cmath>

namespace terraclean::geometry {

Vec2 unit_vector(double angle) { return {std::cos(angle), std::sin(angle)}; }

}  // namespace terraclean::geometry
