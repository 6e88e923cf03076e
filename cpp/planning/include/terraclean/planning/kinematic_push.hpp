#pragma once
/// The kinematic push model of a plan (docs/formats.md, "Plan"): where the
/// objects and the robot end up after a push along a corridor, for each kind
/// of push: out, group (out, carrying the objects ahead) and relocation.

#include <optional>
#include <span>
#include <vector>

#include "terraclean/geometry/convex_region.hpp"
#include "terraclean/geometry/types.hpp"

namespace terraclean::planning {

using geometry::Disc;
using geometry::Vec2;

/// The robot as the push model sees it.
struct PushingRobot {
  double body_radius = 0.0;  ///< Circumscribed radius of the footprint, rho [m].
  double nose = 0.0;         ///< From the robot's centre to its front face, half the footprint length [m].
  double half_width = 0.0;   ///< Half the footprint's width, across its heading [m].
};

/// Final positions of one push.
struct PushResult {
  Vec2 object_final;  ///< Object centre once its circle is fully outside the territory [m].
  Vec2 robot_final;   ///< Robot centre after the push, inside the territory [m].
};

/// How far [m] the object's centre must slide from `object.center` along the
/// unit `direction` until its circle lies fully outside the convex
/// `territory`, plus `kPushMargin`. The object starts inside.
double exit_distance(const geometry::ConvexRegion& territory, const Disc& object, const Vec2& direction);

/// The largest advance t >= 0 [m] along the unit `direction` for which a
/// disc of `radius` centred at `from + t direction` still lies inside the
/// territory; `from`'s disc must lie inside. Exact for circles and polygons.
double advance_inside(const geometry::ConvexRegion& territory, const Vec2& from, const Vec2& direction, double radius);

/// Extra distance [m] the object is pushed past "just outside", so that
/// "fully outside" survives rounding in any independent check.
inline constexpr double kPushMargin = 1e-6;

/// The push from the start place `start` along `direction`:
/// - the robot drives along the axis until its front face has carried the
///   object's circle fully outside (`object_final`);
/// - it then backs up along the axis, if needed, until its circumscribed
///   circle is inside the territory again (`robot_final`), so that it can
///   turn and drive to the next start place.
/// nullopt when the push is not valid: the robot's centre would have to
/// leave the territory to push the object out (a very oblique corridor).
std::optional<PushResult> kinematic_push(const geometry::ConvexRegion& territory, const Disc& object,
                                         const Vec2& direction, const Vec2& start, const PushingRobot& robot);

/// kinematic_push() with the object carried `travel` [m] along `direction`
/// rather than just out: `travel` must be at least its exit_distance().
std::optional<PushResult> kinematic_push_by(const geometry::ConvexRegion& territory, const Disc& object,
                                            const Vec2& direction, const Vec2& start, const PushingRobot& robot,
                                            double travel);

/// The group push's "bulldozer" model. The robot's flat front face pushes
/// the object, and every carried object ahead of it in the front band, along
/// the axis: when the face ends at axis coordinate F (from the object's
/// centre), a carried object j, its centre s_j ahead along the axis, ends
/// with its rear at the face: c_j + max(0, F - (s_j - r_j)) u. The face goes
/// just far enough for every one of them to be fully outside.
struct GroupTravel {
  double travel = 0.0;         ///< The pushed object's travel along u, F + r [m].
  std::vector<Vec2> carried;   ///< Each carried object's final centre [m], in the order given.
};

/// Where a carried object `other` ends when the pushed `object` travels
/// `travel` [m] along the unit `direction` (the face ending at travel - r).
Vec2 carried_final(const Disc& object, const Disc& other, const Vec2& direction, double travel);

/// The travel of a group push of `object` carrying `carried` (each ahead of
/// it, in the front band) along the unit `direction`.
GroupTravel group_travel(const geometry::ConvexRegion& territory, const Disc& object, std::span<const Disc> carried,
                         const Vec2& direction);

/// A relocation: the robot pushes `object` `distance` [m] along the unit
/// `direction` and stops, then backs off to the start place of the object's
/// new position, so that F_MR there touches it: robot_final =
/// object_final - u (r + R_MR). nullopt when the relocation is not valid:
/// the object's final disc leaves the territory, the robot's circumscribed
/// circle would leave it at the end of the push, or F_MR at robot_final would.
std::optional<PushResult> relocation_push(const geometry::ConvexRegion& territory, const Disc& object,
                                          const Vec2& direction, double distance, const PushingRobot& robot,
                                          double maneuver_radius);

}  // namespace terraclean::planning
