#pragma once
/// An independent checker of "terraclean-plan" files (docs/formats.md, "Plan").
///
/// It replays a plan's pushes against its scenario and checks the paper's
/// Conditions 1-3 and the plan's other fields in exact geometry. It shares no
/// code with the planner: its small geometry (circle and convex-polygon
/// territories, rectangles, discs, segments; support/checker_geometry.hpp) is
/// a second implementation, so that a bug in the project's geometry cannot
/// hide itself in the tests.
/// tests/python/plan_checker.py is the same checker in Python.
///
/// All lengths are in metres and all angles in radians, as in the files.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace terraclean::test {

/// Checks `plan` (format "terraclean-plan", version 1 or 2) against
/// `scenario` (format "terraclean-scenario", every key present, as the
/// project's writer emits it).
///
/// Returns one human-readable message per violation, naming the push by its
/// index in `pushes` (from 0) and its object id, and the numbers involved, for
/// example "push 2 (can4): corridor meets can7: gap -0.0031 m". An empty
/// result means the plan is valid. Malformed input is reported as messages,
/// never thrown.
///
/// Notation: c, r are the pushed object's centre and radius before the push,
/// u the unit vector of `direction`, R_MR the robot's maneuver radius, rho =
/// hypot(L, W) / 2 its circumscribed radius, w = max(2 r, 2 R_MR).
///
/// The pushes are replayed in order: the robot starts at its pose's position
/// and ends each push at `robot_final`. In version 1 every push is an out
/// push, and `kind`, `carried` and `distance` are unknown keys. In version 2
/// each push has a `kind`: "out", "group" or "relocate"; `carried` belongs to
/// group pushes only and `distance` to relocations only.
///
/// An out push (either version) removes its object. Checked:
/// - the pushed object exists and is still on the territory;
/// - Condition 1: the corridor has width w (1e-9 m) and runs from c along u
///   to the boundary (1e-6 m), and its rectangle meets no other remaining
///   object (1e-9 m);
/// - `rotation` is the signed angle from the minimal corridor: the heading
///   `direction - rotation` reaches the boundary after the minimal distance
///   (1e-6 m) and, where the nearest boundary point is unique, equals the
///   heading to it (1e-6 rad);
/// - Condition 2: `start` is c - u (r + R_MR) (1e-3 m), and F_MR (radius
///   R_MR) there lies inside the territory and meets no other remaining
///   object (1e-9 m);
/// - Condition 3: `path` runs from the robot's position to `start` (1e-9 m),
///   and the robot's circumscribed circle (radius rho), swept along it, stays
///   inside the territory and meets no remaining object, the pushed one
///   included (1e-9 m);
/// - `object_final` lies ahead on the corridor axis (1e-6 m) with the object's
///   circle fully outside the territory (1e-9 m);
/// - `robot_final` lies on the axis (1e-6 m) with the robot's circumscribed
///   circle inside the territory (1e-9 m).
///
/// A group push is an out push that also carries the objects `carried` (a
/// non-empty list of distinct ids of other remaining objects) out; it removes
/// them all. Checked as an out push, except that the corridor may hold the
/// carried objects (Conditions 2 and 3 count them as obstacles), and:
/// - each carried object j lies ahead, s_j = (c_j - c) . u > 0, and its disc
///   within the robot's front band: at most R_MR - r_j from the axis (1e-9 m);
/// - the bulldozer model: the robot's front face ends D - r ahead of c along
///   u, D = |object_final - c|, and pushes each carried object whose rear
///   s_j - r_j is behind it until its rear is at the face; each carried disc,
///   so moved, lies fully outside the territory (1e-9 m).
///
/// A relocation moves its object `distance` d > 0 along u and leaves it on
/// the territory at `object_final`, where later pushes see it. Checked:
/// - the corridor has length d (1e-6 m) and width w (1e-9 m), and the
///   rectangle from c to c + d u meets no other remaining object (1e-9 m);
/// - `rotation`, Condition 2 and Condition 3 as for an out push;
/// - `object_final` is c + d u (1e-6 m), and its disc lies inside the
///   territory and meets no other remaining object (1e-9 m);
/// - `robot_final` lies on the axis (1e-6 m), behind `object_final` along u,
///   with F_MR there inside the territory (1e-9 m).
///
/// Then, for every plan:
/// - `outcome` is "cleared" exactly when no object remains, and `remaining`
///   lists each remaining object once, with a known reason;
/// - format, version, algorithm ("extended" in version 2 only) and outcome
///   names, and finite numbers (in `stats` too, whose keys are otherwise
///   free).
///
/// `scenario` and `plan` may also be nlohmann::ordered_json values; they
/// convert implicitly.
std::vector<std::string> check_plan(const nlohmann::json& scenario, const nlohmann::json& plan);

}  // namespace terraclean::test
