#pragma once
/// Whether a rectangle has left a convex region: the test of "fully outside"
/// for the robot's body (the Kegelring 5 s rule) in the simulator and in the
/// vision pipeline alike.

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/oriented_rect.hpp"

namespace terraclean::geometry {

/// True if the rectangle shares no interior point with the closed region
/// (touching counts as outside). A disc: the distance from its centre to the
/// rectangle is at least its radius. A convex polygon: separating-axis test
/// on the rectangle's two axes and the polygon's edge normals.
bool rect_outside(const ConvexRegion& region, const OrientedRect& rect);

}  // namespace terraclean::geometry
