// An independent checker of "terraclean-plan" files; see plan_checker.hpp.
// Deliberately shares no code with the project's libraries.

#include "support/plan_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "support/checker_geometry.hpp"

namespace terraclean::test {
namespace {

using checker::along_axis;
using checker::axis_offset;
using checker::distance;
using checker::distance_to_corridor;
using checker::distance_to_segment;
using checker::heading_vector;
using checker::kPi;
using checker::Point;
using checker::Territory;
using checker::wrap_angle;

using Json = nlohmann::json;
using Messages = std::vector<std::string>;

// Tolerances of the plan contract (docs/formats.md, "Plan").
constexpr double kContactTolerance = 1e-9;  ///< Overlap allowed between bodies, and with the boundary [m].
constexpr double kWidthTolerance = 1e-9;    ///< Corridor width [m].
constexpr double kLengthTolerance = 1e-6;   ///< Corridor length, minimal-corridor distance [m].
constexpr double kAngleTolerance = 1e-6;    ///< Rotation [rad].
constexpr double kAxisTolerance = 1e-6;     ///< Distance of a final position from the corridor axis [m].
constexpr double kStartTolerance = 1e-3;    ///< Start place against c - u (r + R_MR) [m].
constexpr double kEndpointTolerance = 1e-9; ///< Path ends against robot position and start [m].

// ---------------------------------------------------------------- messages

/// `value` as a short decimal, e.g. "-0.0031".
std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

/// `p` as "(x, y)".
std::string point_text(Point p) { return "(" + number_text(p.x) + ", " + number_text(p.y) + ")"; }

// ---------------------------------------------------------------- reading JSON

/// The member `key` of `object`, or nullptr when `object` is no JSON object
/// or lacks it.
const Json* member(const Json& object, const char* key) {
  if (!object.is_object()) {
    return nullptr;
  }
  const auto found = object.find(key);
  return found == object.end() ? nullptr : &*found;
}

/// A finite number at `value`, or a message naming `what` (e.g. "push 0 (can1): direction").
std::optional<double> read_number(const Json* value, const std::string& what, Messages& out) {
  if (value == nullptr) {
    out.push_back(what + " is missing");
    return std::nullopt;
  }
  if (!value->is_number()) {
    out.push_back(what + " is not a number");
    return std::nullopt;
  }
  const double number = value->get<double>();
  if (!std::isfinite(number)) {
    out.push_back(what + " is not finite");
    return std::nullopt;
  }
  return number;
}

/// A string at `value`, or a message naming `what`.
std::optional<std::string> read_string(const Json* value, const std::string& what, Messages& out) {
  if (value == nullptr) {
    out.push_back(what + " is missing");
    return std::nullopt;
  }
  if (!value->is_string()) {
    out.push_back(what + " is not a string");
    return std::nullopt;
  }
  return value->get<std::string>();
}

/// The first `count` finite numbers of an array at `value` (it may hold more,
/// as a pose does), or a message naming `what`.
std::optional<std::vector<double>> read_numbers(const Json* value, std::size_t count, const std::string& what,
                                                Messages& out) {
  if (value == nullptr) {
    out.push_back(what + " is missing");
    return std::nullopt;
  }
  if (!value->is_array() || value->size() < count) {
    out.push_back(what + " is not an array of " + std::to_string(count) + " numbers");
    return std::nullopt;
  }
  std::vector<double> numbers;
  for (std::size_t i = 0; i < count; ++i) {
    const auto number = read_number(&(*value)[i], what + "[" + std::to_string(i) + "]", out);
    if (!number) {
      return std::nullopt;
    }
    numbers.push_back(*number);
  }
  return numbers;
}

/// A point [x, y] at `value`, or a message naming `what`.
std::optional<Point> read_point(const Json* value, const std::string& what, Messages& out) {
  const auto numbers = read_numbers(value, 2, what, out);
  if (!numbers) {
    return std::nullopt;
  }
  return Point{(*numbers)[0], (*numbers)[1]};
}

/// Reports every non-finite number under `value`, which is at `where`.
void check_all_finite(const Json& value, const std::string& where, Messages& out) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    out.push_back(where + " is not finite");
  } else if (value.is_object()) {
    for (const auto& [key, item] : value.items()) {
      check_all_finite(item, where + "/" + key, out);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      check_all_finite(value[i], where + "/" + std::to_string(i), out);
    }
  }
}

// ---------------------------------------------------------------- the scenario

/// An object as the model sees it: its circumscribed circle.
struct Object {
  std::string id;
  Point position;       ///< Centre [m].
  double radius = 0.0;  ///< Circumscribed radius r [m].
};

/// The scenario, reduced to what the plan contract needs.
struct Scenario {
  Territory territory;
  Point robot_position;                ///< From robot.pose [m].
  double maneuver_radius = 0.0;        ///< R_MR [m].
  double robot_circumradius = 0.0;     ///< rho = hypot(L, W) / 2 of the footprint [m].
  std::vector<Object> objects;         ///< In file order.
};

std::optional<Territory> read_territory(const Json& scenario, Messages& out) {
  const Json* territory = member(scenario, "territory");
  if (const Json* circle = territory ? member(*territory, "circle") : nullptr) {
    const auto center = read_point(member(*circle, "center"), "scenario: territory.circle.center", out);
    const auto radius = read_number(member(*circle, "radius"), "scenario: territory.circle.radius", out);
    if (!center || !radius) {
      return std::nullopt;
    }
    return Territory::circle(*center, *radius);
  }
  const Json* polygon = territory ? member(*territory, "polygon") : nullptr;
  if (polygon == nullptr || !polygon->is_array()) {
    out.push_back("scenario: territory is neither a circle nor a polygon");
    return std::nullopt;
  }
  std::vector<Point> vertices;
  for (std::size_t i = 0; i < polygon->size(); ++i) {
    const auto vertex = read_point(&(*polygon)[i], "scenario: territory.polygon[" + std::to_string(i) + "]", out);
    if (!vertex) {
      return std::nullopt;
    }
    vertices.push_back(*vertex);
  }
  if (vertices.size() < 3 || Territory::signed_area(vertices) == 0.0) {
    out.push_back("scenario: territory polygon is degenerate");
    return std::nullopt;
  }
  return Territory::polygon(std::move(vertices));
}

std::optional<Scenario> read_scenario(const Json& json, Messages& out) {
  const std::size_t errors_before = out.size();
  const auto format = read_string(member(json, "format"), "scenario: format", out);
  if (format && *format != "terraclean-scenario") {
    out.push_back("scenario: format is '" + *format + "', expected 'terraclean-scenario'");
  }
  const auto territory = read_territory(json, out);
  const Json* robot = member(json, "robot");
  const auto pose = read_numbers(robot ? member(*robot, "pose") : nullptr, 3, "scenario: robot.pose", out);
  const auto maneuver_radius =
      read_number(robot ? member(*robot, "maneuver_radius") : nullptr, "scenario: robot.maneuver_radius", out);
  const Json* footprint = robot ? member(*robot, "footprint") : nullptr;
  const auto length = read_number(footprint ? member(*footprint, "length") : nullptr,
                                  "scenario: robot.footprint.length", out);
  const auto width = read_number(footprint ? member(*footprint, "width") : nullptr,
                                 "scenario: robot.footprint.width", out);

  std::vector<Object> objects;
  const Json* list = member(json, "objects");
  if (list == nullptr || !list->is_array()) {
    out.push_back("scenario: objects is not an array");
  } else {
    std::set<std::string> ids;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Json& item = (*list)[i];
      const std::string where = "scenario: objects[" + std::to_string(i) + "]";
      const auto id = read_string(member(item, "id"), where + ".id", out);
      const auto position = read_point(member(item, "position"), where + ".position", out);
      const auto radius = read_number(member(item, "radius"), where + ".radius", out);
      if (id && !ids.insert(*id).second) {
        out.push_back(where + ": duplicate id '" + *id + "'");
      }
      if (id && position && radius) {
        objects.push_back({*id, *position, *radius});
      }
    }
  }
  if (out.size() != errors_before) {
    return std::nullopt;
  }
  return Scenario{*territory, Point{(*pose)[0], (*pose)[1]}, *maneuver_radius,
                  0.5 * std::hypot(*length, *width), std::move(objects)};
}

// ---------------------------------------------------------------- the plan

/// The kinds of push of plan format version 2. Every push of version 1 is an
/// out push.
enum class PushKind {
  out,       ///< Pushes the object out of the territory.
  group,     ///< An out push whose robot front carries other objects out too.
  relocate,  ///< Moves the object a chosen distance and leaves it inside.
};

std::optional<PushKind> kind_named(const std::string& name) {
  if (name == "out") {
    return PushKind::out;
  }
  if (name == "group") {
    return PushKind::group;
  }
  if (name == "relocate") {
    return PushKind::relocate;
  }
  return std::nullopt;
}

std::string kind_name(PushKind kind) {
  switch (kind) {
    case PushKind::group:
      return "group";
    case PushKind::relocate:
      return "relocate";
    case PushKind::out:
      break;
  }
  return "out";
}

/// One entry of `pushes`, read and checked for shape.
struct PushRecord {
  PushKind kind = PushKind::out;
  double direction = 0.0;  ///< Heading of u [rad].
  double rotation = 0.0;   ///< Signed angle from the minimal corridor [rad].
  Point start;             ///< Start place S [m].
  double corridor_length = 0.0;  ///< [m]
  double corridor_width = 0.0;   ///< [m]
  std::vector<Point> path;       ///< Robot path to S [m].
  Point object_final;            ///< [m]
  Point robot_final;             ///< [m]
  std::vector<std::string> carried;  ///< Group pushes: the objects that leave with the pushed one.
  double distance = 0.0;             ///< Relocations: the object's travel d along u [m].
};

std::optional<std::vector<Point>> read_path(const Json* value, const std::string& what, Messages& out) {
  if (value == nullptr) {
    out.push_back(what + " is missing");
    return std::nullopt;
  }
  if (!value->is_array()) {
    out.push_back(what + " is not an array");
    return std::nullopt;
  }
  std::vector<Point> path;
  for (std::size_t i = 0; i < value->size(); ++i) {
    const auto point = read_point(&(*value)[i], what + "[" + std::to_string(i) + "]", out);
    if (!point) {
      return std::nullopt;
    }
    path.push_back(*point);
  }
  return path;
}

/// The fields every push has, in either version; nothing if any is missing
/// or malformed.
std::optional<PushRecord> read_common_fields(const Json& push, const std::string& prefix, Messages& out) {
  const auto direction = read_number(member(push, "direction"), prefix + ": direction", out);
  const auto rotation = read_number(member(push, "rotation"), prefix + ": rotation", out);
  const auto start = read_point(member(push, "start"), prefix + ": start", out);
  const Json* corridor = member(push, "corridor");
  const auto length = read_number(corridor ? member(*corridor, "length") : nullptr, prefix + ": corridor.length", out);
  const auto width = read_number(corridor ? member(*corridor, "width") : nullptr, prefix + ": corridor.width", out);
  const auto path = read_path(member(push, "path"), prefix + ": path", out);
  const auto object_final = read_point(member(push, "object_final"), prefix + ": object_final", out);
  const auto robot_final = read_point(member(push, "robot_final"), prefix + ": robot_final", out);
  if (!direction || !rotation || !start || !length || !width || !path || !object_final || !robot_final) {
    return std::nullopt;
  }
  return PushRecord{PushKind::out, *direction, *rotation, *start, *length, *width, *path, *object_final,
                    *robot_final, {}, 0.0};
}

/// The push's kind: every version 1 push is an out push, and the keys that
/// version 2 added are unknown keys there. Nothing when a version 2 push
/// names no known kind.
std::optional<PushKind> read_kind(const Json& push, int version, const std::string& prefix, Messages& out) {
  if (version == 1) {
    for (const char* key : {"kind", "carried", "distance"}) {
      if (member(push, key) != nullptr) {
        out.push_back(prefix + ": unknown key '" + key + "' in version 1");
      }
    }
    return PushKind::out;
  }
  const auto name = read_string(member(push, "kind"), prefix + ": kind", out);
  if (!name) {
    return std::nullopt;
  }
  const auto kind = kind_named(*name);
  if (!kind) {
    out.push_back(prefix + ": unknown kind '" + *name + "'");
  }
  return kind;
}

/// A group push's `carried`: a non-empty array of distinct ids.
std::optional<std::vector<std::string>> read_carried(const Json* value, const std::string& prefix, Messages& out) {
  const std::string what = prefix + ": carried";
  if (value == nullptr) {
    out.push_back(what + " is missing");
    return std::nullopt;
  }
  if (!value->is_array()) {
    out.push_back(what + " is not an array");
    return std::nullopt;
  }
  if (value->empty()) {
    out.push_back(what + " is empty");
    return std::nullopt;
  }
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < value->size(); ++k) {
    const auto id = read_string(&(*value)[k], what + "[" + std::to_string(k) + "]", out);
    if (!id) {
      return std::nullopt;
    }
    if (std::find(ids.begin(), ids.end(), *id) != ids.end()) {
      out.push_back(what + " lists " + *id + " twice");
      return std::nullopt;
    }
    ids.push_back(*id);
  }
  return ids;
}

/// A relocation's `distance` d: finite and positive [m].
std::optional<double> read_distance(const Json* value, const std::string& prefix, Messages& out) {
  const auto d = read_number(value, prefix + ": distance", out);
  if (d && *d <= 0.0) {
    out.push_back(prefix + ": distance " + number_text(*d) + " m is not positive");
    return std::nullopt;
  }
  return d;
}

/// Reads into `record` the fields of its kind, `carried` and `distance`, and
/// reports either on a push of another kind. False when one that the kind
/// needs is missing or malformed.
bool read_kind_fields(const Json& push, const std::string& prefix, PushRecord& record, Messages& out) {
  const Json* carried = member(push, "carried");
  const Json* travel = member(push, "distance");
  bool readable = true;
  if (record.kind == PushKind::group) {
    const auto ids = read_carried(carried, prefix, out);
    readable = readable && ids.has_value();
    record.carried = ids.value_or(std::vector<std::string>{});
  } else if (carried != nullptr) {
    out.push_back(prefix + ": carried is only for group pushes, not '" + kind_name(record.kind) + "'");
  }
  if (record.kind == PushKind::relocate) {
    const auto d = read_distance(travel, prefix, out);
    readable = readable && d.has_value();
    record.distance = d.value_or(0.0);
  } else if (travel != nullptr) {
    out.push_back(prefix + ": distance is only for relocate pushes, not '" + kind_name(record.kind) + "'");
  }
  return readable;
}

/// Reads every field of `push`, of kind `kind` (nothing when unknown) in a
/// plan of format `version`; nothing if any is missing or malformed.
std::optional<PushRecord> read_push(const Json& push, int version, std::optional<PushKind> kind,
                                    const std::string& prefix, Messages& out) {
  auto record = read_common_fields(push, prefix, out);
  if (!kind) {
    return std::nullopt;
  }
  PushRecord fields;
  fields.kind = *kind;
  // Version 1 has reported the keys of version 2 as unknown already.
  const bool readable = version == 1 || read_kind_fields(push, prefix, fields, out);
  if (!record || !readable) {
    return std::nullopt;
  }
  record->kind = fields.kind;
  record->carried = std::move(fields.carried);
  record->distance = fields.distance;
  return record;
}

// ---------------------------------------------------------------- the checks of one push

/// What one push is checked against: the scenario, the pushed object, and
/// the other objects still on the territory.
struct PushContext {
  const Scenario& scenario;
  const Object& object;
  std::vector<const Object*> others;   ///< Remaining objects but the pushed one.
  std::vector<const Object*> carried;  ///< Group pushes: those of `others` that leave with it.
  std::string prefix;                  ///< "push i (id)".
};

/// The corridor's width w = max(2 r, 2 R_MR) [m].
double corridor_width(const PushContext& context) {
  return std::max(2.0 * context.object.radius, 2.0 * context.scenario.maneuver_radius);
}

/// The corridor's stated width, the same for every kind.
void check_corridor_width(const PushContext& context, const PushRecord& push, Messages& out) {
  const double width = corridor_width(context);
  if (std::abs(push.corridor_width - width) > kWidthTolerance) {
    out.push_back(context.prefix + ": corridor width " + number_text(push.corridor_width) +
                  " m, expected max(2r, 2R_MR) = " + number_text(width) + " m");
  }
}

/// Condition 1 proper: the corridor rectangle, `length` from the centre along
/// the push, meets none of `obstacles`.
void check_corridor_clear(const PushContext& context, const PushRecord& push, double length,
                          const std::vector<const Object*>& obstacles, Messages& out) {
  const Object& object = context.object;
  const Point u = heading_vector(push.direction);
  const double half_width = 0.5 * corridor_width(context);
  for (const Object* other : obstacles) {
    const double gap = distance_to_corridor(other->position, object.position, u, length, half_width) - other->radius;
    if (gap < -kContactTolerance) {
      out.push_back(context.prefix + ": corridor meets " + other->id + ": gap " + number_text(gap) + " m");
    }
  }
}

/// Condition 1 of a push out, and the corridor's stated size: it runs to the
/// boundary and meets none of `obstacles`.
void check_corridor_out(const PushContext& context, const PushRecord& push,
                        const std::vector<const Object*>& obstacles, Messages& out) {
  const double length =
      context.scenario.territory.exit_distance(context.object.position, heading_vector(push.direction));
  check_corridor_width(context, push, out);
  if (std::abs(push.corridor_length - length) > kLengthTolerance) {
    out.push_back(context.prefix + ": corridor length " + number_text(push.corridor_length) + " m, expected " +
                  number_text(length) + " m to the boundary");
  }
  check_corridor_clear(context, push, length, obstacles, out);
}

/// `rotation` against the minimal corridor.
void check_rotation(const PushContext& context, const PushRecord& push, Messages& out) {
  const Territory& territory = context.scenario.territory;
  const Point c = context.object.position;
  if (std::abs(push.rotation) > kPi + kAngleTolerance) {
    out.push_back(context.prefix + ": rotation " + number_text(push.rotation) + " rad is outside [-pi, pi]");
  }
  const double minimal = -territory.signed_distance(c);
  const double unrotated = territory.exit_distance(c, heading_vector(push.direction - push.rotation));
  if (std::abs(unrotated - minimal) > kLengthTolerance) {
    out.push_back(context.prefix + ": direction - rotation leads " + number_text(unrotated) +
                  " m to the boundary, the minimal corridor " + number_text(minimal) + " m");
    return;
  }
  if (const auto nearest = territory.nearest_boundary_heading(c)) {
    const double expected = wrap_angle(push.direction - *nearest);
    if (std::abs(wrap_angle(push.rotation - expected)) > kAngleTolerance) {
      out.push_back(context.prefix + ": rotation " + number_text(push.rotation) + " rad, expected " +
                    number_text(expected) + " rad from the minimal corridor");
    }
  }
}

/// Condition 2, and the start place's position.
void check_start_place(const PushContext& context, const PushRecord& push, Messages& out) {
  const Object& object = context.object;
  const double r_mr = context.scenario.maneuver_radius;
  const Point expected = object.position - (object.radius + r_mr) * heading_vector(push.direction);
  const double offset = distance(push.start, expected);
  if (offset > kStartTolerance) {
    out.push_back(context.prefix + ": start " + point_text(push.start) + " is " + number_text(offset) +
                  " m from c - u(r + R_MR) = " + point_text(expected));
  }
  const double margin = -context.scenario.territory.signed_distance(push.start) - r_mr;
  if (margin < -kContactTolerance) {
    out.push_back(context.prefix + ": F_MR at start leaves the territory: margin " + number_text(margin) + " m");
  }
  for (const Object* other : context.others) {
    const double gap = distance(push.start, other->position) - (other->radius + r_mr);
    if (gap < -kContactTolerance) {
      out.push_back(context.prefix + ": F_MR at start meets " + other->id + ": gap " + number_text(gap) + " m");
    }
  }
}

/// Condition 3. `robot` is the robot's position before the push, if known.
void check_path(const PushContext& context, const PushRecord& push, std::optional<Point> robot, Messages& out) {
  const std::vector<Point>& path = push.path;
  if (path.size() < 2) {
    out.push_back(context.prefix + ": path has " + std::to_string(path.size()) + " points, expected at least 2");
  }
  if (path.empty()) {
    return;
  }
  if (robot && distance(path.front(), *robot) > kEndpointTolerance) {
    out.push_back(context.prefix + ": path starts at " + point_text(path.front()) + ", not at the robot position " +
                  point_text(*robot));
  }
  if (distance(path.back(), push.start) > kEndpointTolerance) {
    out.push_back(context.prefix + ": path ends at " + point_text(path.back()) + ", not at start " +
                  point_text(push.start));
  }
  const double rho = context.scenario.robot_circumradius;
  // The territory is convex, so a swept disc stays inside when its end discs do.
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double margin = -context.scenario.territory.signed_distance(path[k]) - rho;
    if (margin < -kContactTolerance) {
      out.push_back(context.prefix + ": path point " + std::to_string(k) + " " + point_text(path[k]) +
                    " leaves the territory: margin " + number_text(margin) + " m");
    }
  }
  std::vector<const Object*> obstacles = context.others;
  obstacles.push_back(&context.object);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    for (const Object* obstacle : obstacles) {
      const double gap = distance_to_segment(obstacle->position, path[k], path[k + 1]) - (obstacle->radius + rho);
      if (gap < -kContactTolerance) {
        out.push_back(context.prefix + ": path segment " + std::to_string(k) + " meets " + obstacle->id + ": gap " +
                      number_text(gap) + " m");
      }
    }
  }
}

/// `point`, a final position named `what`, lies on the corridor axis.
void check_on_axis(const PushContext& context, const PushRecord& push, const char* what, Point point,
                   Messages& out) {
  const double offset = axis_offset(point, context.object.position, heading_vector(push.direction));
  if (offset > kAxisTolerance) {
    out.push_back(context.prefix + ": " + what + " " + point_text(point) + " is off the axis by " +
                  number_text(offset) + " m");
  }
}

/// The pushed object's final position, out of the territory.
void check_object_final(const PushContext& context, const PushRecord& push, Messages& out) {
  const Object& object = context.object;
  const Point u = heading_vector(push.direction);
  check_on_axis(context, push, "object_final", push.object_final, out);
  if (along_axis(push.object_final, object.position, u) <= 0.0) {
    out.push_back(context.prefix + ": object_final " + point_text(push.object_final) +
                  " is not ahead of the object along the push");
  }
  const double gap = context.scenario.territory.signed_distance(push.object_final) - object.radius;
  if (gap < -kContactTolerance) {
    out.push_back(context.prefix + ": object_final " + point_text(push.object_final) +
                  " is not fully outside the territory: gap " + number_text(gap) + " m");
  }
}

/// The robot's final position after a push out.
void check_robot_final(const PushContext& context, const PushRecord& push, Messages& out) {
  check_on_axis(context, push, "robot_final", push.robot_final, out);
  const double depth = context.scenario.territory.signed_distance(push.robot_final);
  const double margin = -depth - context.scenario.robot_circumradius;
  if (depth > kContactTolerance) {
    out.push_back(context.prefix + ": robot_final centre " + point_text(push.robot_final) +
                  " is outside the territory by " + number_text(depth) + " m");
  } else if (margin < -kContactTolerance) {
    out.push_back(context.prefix + ": robot_final " + point_text(push.robot_final) +
                  ": robot circle leaves the territory: margin " + number_text(margin) + " m");
  }
}

/// What an out push and a group push share: Conditions 1-3, with the
/// corridor clear of `corridor_obstacles`, and the final positions.
void check_push_out(const PushContext& context, const PushRecord& push, std::optional<Point> robot,
                    const std::vector<const Object*>& corridor_obstacles, Messages& out) {
  check_corridor_out(context, push, corridor_obstacles, out);
  check_rotation(context, push, out);
  check_start_place(context, push, out);
  check_path(context, push, robot, out);
  check_object_final(context, push, out);
  check_robot_final(context, push, out);
}

// ---------------------------------------------------------------- group pushes

/// Each carried object lies ahead of the pushed one, its whole disc within
/// the robot's front band: at most R_MR - r_j from the axis.
void check_carried_in_band(const PushContext& context, const PushRecord& push, Messages& out) {
  const Point c = context.object.position;
  const Point u = heading_vector(push.direction);
  const double r_mr = context.scenario.maneuver_radius;
  for (const Object* carried : context.carried) {
    const double ahead = along_axis(carried->position, c, u);
    if (ahead <= 0.0) {
      out.push_back(context.prefix + ": carried " + carried->id + " is not ahead of the pushed object: along " +
                    number_text(ahead) + " m");
    }
    const double lateral = axis_offset(carried->position, c, u);
    const double band = r_mr - carried->radius;
    if (lateral > band + kContactTolerance) {
      out.push_back(context.prefix + ": carried " + carried->id + " is outside the front band: lateral " +
                    number_text(lateral) + " m > R_MR - r = " + number_text(band) + " m");
    }
  }
}

/// Each carried object's final centre under the bulldozer model: the robot's
/// flat front face ends D - r ahead of c (D the pushed object's travel), and
/// moves every carried object whose rear is behind it until its rear is at
/// the face. That disc must lie fully outside the territory.
void check_carried_final(const PushContext& context, const PushRecord& push, Messages& out) {
  const Point c = context.object.position;
  const Point u = heading_vector(push.direction);
  const double face = distance(push.object_final, c) - context.object.radius;
  for (const Object* carried : context.carried) {
    const double rear = along_axis(carried->position, c, u) - carried->radius;
    const Point final_centre = carried->position + std::max(0.0, face - rear) * u;
    const double gap = context.scenario.territory.signed_distance(final_centre) - carried->radius;
    if (gap < -kContactTolerance) {
      out.push_back(context.prefix + ": carried " + carried->id + " ends at " + point_text(final_centre) +
                    ", not fully outside the territory: gap " + number_text(gap) + " m");
    }
  }
}

/// A group push: an out push whose corridor may hold the carried objects,
/// which must sit in the front band and end outside too.
void check_group_push(const PushContext& context, const PushRecord& push, std::optional<Point> robot,
                      Messages& out) {
  std::vector<const Object*> uncarried;
  for (const Object* other : context.others) {
    if (std::find(context.carried.begin(), context.carried.end(), other) == context.carried.end()) {
      uncarried.push_back(other);
    }
  }
  check_carried_in_band(context, push, out);
  check_push_out(context, push, robot, uncarried, out);
  check_carried_final(context, push, out);
}

// ---------------------------------------------------------------- relocations

/// A relocation's corridor: `length` is the distance d, and the rectangle
/// from c to c + d u meets no other remaining object.
void check_relocation_corridor(const PushContext& context, const PushRecord& push, Messages& out) {
  check_corridor_width(context, push, out);
  if (std::abs(push.corridor_length - push.distance) > kLengthTolerance) {
    out.push_back(context.prefix + ": corridor length " + number_text(push.corridor_length) +
                  " m, expected the distance " + number_text(push.distance) + " m");
  }
  check_corridor_clear(context, push, push.distance, context.others, out);
}

/// The relocated object's final place: c + d u, its disc inside the territory
/// and clear of the other objects.
void check_relocation_final(const PushContext& context, const PushRecord& push, Messages& out) {
  const Object& object = context.object;
  const Point expected = object.position + push.distance * heading_vector(push.direction);
  const double offset = distance(push.object_final, expected);
  if (offset > kLengthTolerance) {
    out.push_back(context.prefix + ": object_final " + point_text(push.object_final) + " is " +
                  number_text(offset) + " m from c + d u = " + point_text(expected));
  }
  const double margin = -context.scenario.territory.signed_distance(push.object_final) - object.radius;
  if (margin < -kContactTolerance) {
    out.push_back(context.prefix + ": relocation final disc leaves the territory: margin " + number_text(margin) +
                  " m");
  }
  for (const Object* other : context.others) {
    const double gap = distance(push.object_final, other->position) - (other->radius + object.radius);
    if (gap < -kContactTolerance) {
      out.push_back(context.prefix + ": relocation final disc meets " + other->id + ": gap " + number_text(gap) +
                    " m");
    }
  }
}

/// The robot after a relocation: on the axis, behind the object, and free to
/// manoeuvre there (F_MR inside).
void check_relocation_robot_final(const PushContext& context, const PushRecord& push, Messages& out) {
  check_on_axis(context, push, "robot_final", push.robot_final, out);
  if (along_axis(push.robot_final, push.object_final, heading_vector(push.direction)) >= 0.0) {
    out.push_back(context.prefix + ": robot_final " + point_text(push.robot_final) +
                  " is not behind object_final along the push");
  }
  const double margin =
      -context.scenario.territory.signed_distance(push.robot_final) - context.scenario.maneuver_radius;
  if (margin < -kContactTolerance) {
    out.push_back(context.prefix + ": F_MR at robot_final leaves the territory: margin " + number_text(margin) +
                  " m");
  }
}

/// A relocation: the object moves d along u and stays inside.
void check_relocation(const PushContext& context, const PushRecord& push, std::optional<Point> robot,
                      Messages& out) {
  check_relocation_corridor(context, push, out);
  check_rotation(context, push, out);
  check_start_place(context, push, out);
  check_path(context, push, robot, out);
  check_relocation_final(context, push, out);
  check_relocation_robot_final(context, push, out);
}

// ---------------------------------------------------------------- the replay

/// The state the pushes change.
struct Replay {
  std::vector<Object> remaining;  ///< Objects still on the territory, in file order, where they are now.
  std::set<std::string> removed;  ///< Ids pushed out so far.
  std::optional<Point> robot;     ///< Robot position; unknown after a malformed push.
};

const Object* find_object(const std::vector<Object>& objects, const std::string& id) {
  const auto found = std::find_if(objects.begin(), objects.end(), [&](const Object& o) { return o.id == id; });
  return found == objects.end() ? nullptr : &*found;
}

/// The objects that a group push carries, among those still on the territory.
std::vector<const Object*> find_carried(const PushRecord& push, const std::optional<std::string>& pushed_id,
                                        const Replay& replay, const std::string& prefix, Messages& out) {
  std::vector<const Object*> carried;
  for (const std::string& id : push.carried) {
    const Object* object = find_object(replay.remaining, id);
    if (id == pushed_id) {
      out.push_back(prefix + ": carried lists the pushed object itself");
    } else if (object == nullptr) {
      out.push_back(prefix + ": carried " + id +
                    (replay.removed.count(id) ? ": object was already pushed out" : ": unknown object"));
    } else {
      carried.push_back(object);
    }
  }
  return carried;
}

/// Takes the objects `ids` off the territory.
void remove_objects(const std::vector<std::string>& ids, Replay& replay) {
  for (const std::string& id : ids) {
    const auto found = std::find_if(replay.remaining.begin(), replay.remaining.end(),
                                    [&](const Object& o) { return o.id == id; });
    if (found != replay.remaining.end()) {
      replay.removed.insert(id);
      replay.remaining.erase(found);
    }
  }
}

/// Checks `push`, readable, of the object `object`, still on the territory.
void check_push(const Scenario& scenario, const Object& object, const std::vector<const Object*>& carried,
                const PushRecord& push, const Replay& replay, const std::string& prefix, Messages& out) {
  // The territory is closed: a centre on the line itself may be pushed.
  if (scenario.territory.signed_distance(object.position) > 1e-9) {
    out.push_back(prefix + ": object centre " + point_text(object.position) + " is not inside the territory");
    return;
  }
  PushContext context{scenario, object, {}, carried, prefix};
  for (const Object& other : replay.remaining) {
    if (&other != &object) {
      context.others.push_back(&other);
    }
  }
  switch (push.kind) {
    case PushKind::out:
      check_push_out(context, push, replay.robot, context.others, out);
      break;
    case PushKind::group:
      check_group_push(context, push, replay.robot, out);
      break;
    case PushKind::relocate:
      check_relocation(context, push, replay.robot, out);
      break;
  }
}

/// Checks pushes[index] of a plan of format `version` and applies it to
/// `replay`: a relocation moves its object, any other push takes its object
/// (and a group push the carried ones) off the territory.
void replay_push(const Scenario& scenario, int version, const Json& json, std::size_t index, Replay& replay,
                 Messages& out) {
  std::string prefix = "push " + std::to_string(index);
  const auto id = read_string(member(json, "object"), prefix + ": object", out);
  if (id) {
    prefix += " (" + *id + ")";
  }
  const auto kind = read_kind(json, version, prefix, out);
  const auto push = read_push(json, version, kind, prefix, out);
  const Object* object = id ? find_object(replay.remaining, *id) : nullptr;
  if (id && object == nullptr) {
    out.push_back(prefix + (replay.removed.count(*id) ? ": object was already pushed out" : ": unknown object"));
  }
  std::vector<std::string> leaving;
  if (push) {
    const auto carried = find_carried(*push, id, replay, prefix, out);
    if (object != nullptr) {
      check_push(scenario, *object, carried, *push, replay, prefix, out);
    }
    for (const Object* item : carried) {
      leaving.push_back(item->id);
    }
  }
  if (object != nullptr) {
    if (kind != PushKind::relocate) {
      leaving.push_back(object->id);
    } else if (push) {
      replay.remaining[static_cast<std::size_t>(object - replay.remaining.data())].position = push->object_final;
    }
  }
  remove_objects(leaving, replay);
  replay.robot = push ? std::optional<Point>(push->robot_final) : std::nullopt;
}

/// One of the four conditions' reasons; a cancelled plan may also leave
/// objects "not_examined".
bool is_known_reason(const std::string& reason, const std::optional<std::string>& outcome) {
  return reason == "no_clear_corridor" || reason == "start_outside" || reason == "start_blocked" ||
         reason == "no_path" || (reason == "not_examined" && outcome == "cancelled");
}

/// `outcome` and `remaining` against the objects left after the replay.
void check_ending(const Json& plan, const std::optional<std::string>& outcome, const Replay& replay,
                  const Scenario& scenario, Messages& out) {
  if (outcome == "cleared" && !replay.remaining.empty()) {
    std::string ids;
    for (const Object& object : replay.remaining) {
      ids += (ids.empty() ? "" : ", ") + object.id;
    }
    out.push_back("plan: outcome 'cleared' but " + std::to_string(replay.remaining.size()) +
                  " objects remain: " + ids);
  }
  if (outcome && *outcome != "cleared" && replay.remaining.empty()) {
    out.push_back("plan: outcome '" + *outcome + "' but no objects remain");
  }
  const Json* remaining = member(plan, "remaining");
  if (remaining == nullptr || !remaining->is_array()) {
    out.push_back("plan: remaining is not an array");
    return;
  }
  std::set<std::string> listed;
  for (std::size_t k = 0; k < remaining->size(); ++k) {
    const Json& entry = (*remaining)[k];
    std::string prefix = "remaining " + std::to_string(k);
    const auto id = read_string(member(entry, "object"), prefix + ": object", out);
    if (id) {
      prefix += " (" + *id + ")";
    }
    const auto reason = read_string(member(entry, "reason"), prefix + ": reason", out);
    if (reason && !is_known_reason(*reason, outcome)) {
      out.push_back(prefix + ": unknown reason '" + *reason + "'");
    }
    if (!id) {
      continue;
    }
    if (!listed.insert(*id).second) {
      out.push_back(prefix + ": listed twice");
    } else if (find_object(replay.remaining, *id) == nullptr) {
      out.push_back(prefix + (find_object(scenario.objects, *id) ? ": object was pushed out" : ": unknown object"));
    }
  }
  for (const Object& object : replay.remaining) {
    if (!listed.count(object.id)) {
      out.push_back("plan: " + object.id + " remains on the territory but is not in remaining");
    }
  }
}

/// What the header says: the outcome, if readable, and the format version
/// the pushes are read by (1 when the version is not a known one).
struct Header {
  std::optional<std::string> outcome;
  int version = 1;
};

/// Format, version 1 or 2, and the names of algorithm and outcome
/// ("extended" is an algorithm of version 2 only).
Header check_header(const Json& plan, Messages& out) {
  Header header;
  if (!plan.is_object()) {
    out.push_back("plan: not a JSON object");
    return header;
  }
  const auto format = read_string(member(plan, "format"), "plan: format", out);
  if (format && *format != "terraclean-plan") {
    out.push_back("plan: format is '" + *format + "', expected 'terraclean-plan'");
  }
  const Json* version = member(plan, "version");
  const bool known_version = version != nullptr && version->is_number_integer() &&
                             (version->get<long long>() == 1 || version->get<long long>() == 2);
  if (!known_version) {
    out.push_back("plan: version is " + (version ? version->dump() : std::string("missing")) +
                  ", expected 1 or 2");
  } else {
    header.version = static_cast<int>(version->get<long long>());
  }
  const auto algorithm = read_string(member(plan, "algorithm"), "plan: algorithm", out);
  const bool known_algorithm = algorithm && (*algorithm == "primitive" || *algorithm == "minimal" ||
                                             *algorithm == "single_object" ||
                                             (*algorithm == "extended" && header.version == 2));
  if (algorithm && !known_algorithm) {
    out.push_back("plan: unknown algorithm '" + *algorithm + "'");
  }
  header.outcome = read_string(member(plan, "outcome"), "plan: outcome", out);
  const auto& outcome = header.outcome;
  if (outcome && *outcome != "cleared" && *outcome != "impossible" && *outcome != "cancelled") {
    out.push_back("plan: unknown outcome '" + *outcome + "'");
    header.outcome.reset();
  }
  if (const Json* stats = member(plan, "stats")) {
    check_all_finite(*stats, "plan: stats", out);
  }
  return header;
}

}  // namespace

std::vector<std::string> check_plan(const nlohmann::json& scenario_json, const nlohmann::json& plan) {
  Messages out;
  const auto scenario = read_scenario(scenario_json, out);
  const Header header = check_header(plan, out);
  if (!scenario) {
    return out;
  }
  Replay replay{scenario->objects, {}, scenario->robot_position};
  const Json* pushes = member(plan, "pushes");
  if (pushes == nullptr || !pushes->is_array()) {
    out.push_back("plan: pushes is not an array");
    return out;
  }
  for (std::size_t i = 0; i < pushes->size(); ++i) {
    replay_push(*scenario, header.version, (*pushes)[i], i, replay, out);
  }
  check_ending(plan, header.outcome, replay, *scenario, out);
  return out;
}

}  // namespace terraclean::test
