#pragma once
/// An independent checker of "terraclean-plan" files (ARCHITECTURE.md, "Plan").
///
/// It replays a plan's pushes against its scenario and checks the paper's
/// Conditions 1-3 and the plan's other fields in exact geometry. It shares no
/// code with the planner: its small geometry (circle and convex-polygon
/// territories, rectangles, discs, segments) is a second implementation, so
/// that a bug in the project's geometry cannot hide itself in the tests.
/// tests/python/plan_checker.py is the same checker in Python.
///
/// All lengths are in metres and all angles in radians, as in the files.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace terraclean::test {

/// Checks `plan` (format "terraclean-plan", version 1) against `scenario`
/// (format "terraclean-scenario", every key present, as the project's writer
/// emits it).
///
/// Returns one human-readable message per violation, naming the push by its
/// index in `pushes` (from 0) and its object id, and the numbers involved, for
/// example "push 2 (can4): corridor meets can7: gap -0.0031 m". An empty
/// result means the plan is valid. Malformed input is reported as messages,
/// never thrown.
///
/// The pushes are replayed in order: the robot starts at its pose's position
/// and ends each push at `robot_final`; each push removes its object. Checked:
/// - the pushed object exists and is still on the territory;
/// - Condition 1: the corridor has width max(2 r, 2 R_MR) (1e-9 m) and runs
///   from the object's centre along `direction` to the boundary (1e-6 m), and
///   its rectangle meets no other remaining object (1e-9 m);
/// - `rotation` is the signed angle from the minimal corridor: the heading
///   `direction - rotation` reaches the boundary after the minimal distance
///   (1e-6 m) and, where the nearest boundary point is unique, equals the
///   heading to it (1e-6 rad);
/// - Condition 2: `start` is c - u (r + R_MR) (1e-3 m), and F_MR there lies
///   inside the territory and meets no other remaining object (1e-9 m);
/// - Condition 3: `path` runs from the robot's position to `start` (1e-9 m),
///   and the robot's circumscribed circle (radius hypot(L, W) / 2), swept
///   along it, stays inside the territory and meets no remaining object,
///   the pushed one included (1e-9 m);
/// - `object_final` lies ahead on the corridor axis (1e-6 m) with the object's
///   circle fully outside the territory (1e-9 m);
/// - `robot_final` lies on the axis (1e-6 m) with the robot's circumscribed
///   circle inside the territory (1e-9 m);
/// - `outcome` is "cleared" exactly when no object remains, and `remaining`
///   lists each remaining object once, with a known reason;
/// - format, version, algorithm and outcome names, and finite numbers.
///
/// `scenario` and `plan` may also be nlohmann::ordered_json values; they
/// convert implicitly.
std::vector<std::string> check_plan(const nlohmann::json& scenario, const nlohmann::json& plan);

}  // namespace terraclean::test
