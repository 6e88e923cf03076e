// The plan file format `terraclean-plan` (docs/formats.md, "Plan"): version 2
// is written, versions 1 and 2 are read.
//
// Writing gives every field in the documented order, in the project's JSON
// layout, whose numbers are the shortest text that reads back to the same
// double: plan_from_json(plan_to_json(p)) gives p back bit for bit.
//
// Reading mirrors the scenario reader: it walks the whole document, collects
// every problem with the JSON pointer of the value at fault, and throws them
// together as one scenario::ScenarioError. Every key is required except
// "stats", whose counters each default to zero; unknown keys are errors.
// Version 1 has no push kinds: every push is an out push, and "kind",
// "carried" and "distance" are unknown keys there.

#include "terraclean/planning/plan_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json_layout.hpp"
#include "terraclean/scenario/json_text.hpp"
#include "terraclean/scenario/json_writers.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::planning {
namespace {

using Json = nlohmann::ordered_json;
using scenario::Problem;
using scenario::ScenarioError;
using scenario::pointer_key;
using scenario::value_text;

/// The names of PlanStats::bound.
constexpr std::array<std::string_view, 3> kSearchBounds{"depth", "nodes", "relocations"};

// ---------------------------------------------------------------- writing --

/// JSON has no words for NaN or infinities: such a plan is a bug in its
/// maker, reported as std::domain_error naming the field.
constexpr std::string_view kWriter = "plan_to_json";

double finite(double value, const std::string& path) { return scenario::finite_number(value, kWriter, path); }

Json point_json(const Vec2& p, const std::string& path) { return scenario::point_json(p, kWriter, path); }

Json push_json(const Push& push, const std::string& path) {
  Json route = Json::array();
  for (std::size_t i = 0; i < push.path.size(); ++i) {
    route.push_back(point_json(push.path[i], path + "/path/" + std::to_string(i)));
  }
  Json written = {{"object", push.object},
          {"kind", to_string(push.kind)},
          {"direction", finite(push.direction, path + "/direction")},
          {"rotation", finite(push.rotation, path + "/rotation")},
          {"start", point_json(push.start, path + "/start")},
          {"corridor",
           {{"length", finite(push.corridor_length, path + "/corridor/length")},
            {"width", finite(push.corridor_width, path + "/corridor/width")}}},
          {"path", std::move(route)},
          {"object_final", point_json(push.object_final, path + "/object_final")},
          {"robot_final", point_json(push.robot_final, path + "/robot_final")}};
  if (push.kind == PushKind::group) {
    written["carried"] = push.carried;
  }
  if (push.kind == PushKind::relocate) {
    written["distance"] = finite(push.distance, path + "/distance");
  }
  return written;
}

// ---------------------------------------------------------------- reading --

/// The quoted names of an enum's values, e.g. "\"cleared\", \"impossible\"".
template <typename Enum>
std::string quoted_names(std::initializer_list<Enum> values) {
  std::string names;
  for (const Enum value : values) {
    names += (names.empty() ? "\"" : ", \"") + std::string(to_string(value)) + "\"";
  }
  return names;
}

/// Walks a plan document, filling a Plan and collecting problems. Each
/// reading function leaves its output unchanged when the value is at fault.
class Reader {
 public:
  std::vector<Problem> problems;

  void fail(std::string path, std::string rule, std::string value) {
    problems.push_back({std::move(path), std::move(rule), std::move(value)});
  }

  /// Checks `value` is an object whose keys are all in `known`.
  bool object(const Json& value, const std::string& path, std::initializer_list<std::string_view> known) {
    if (!value.is_object()) {
      fail(path, "must be an object", value_text(value));
      return false;
    }
    for (const auto& [key, item] : value.items()) {
      bool found = false;
      for (const std::string_view name : known) found = found || key == name;
      if (!found) fail(path + "/" + pointer_key(key), "unknown key", value_text(item));
    }
    return true;
  }

  /// The member `key` of the object `parent`, or nullptr; a problem if
  /// `required` and missing.
  const Json* member(const Json& parent, const std::string& path, std::string_view key, bool required = true) {
    const auto it = parent.find(key);
    if (it != parent.end()) return &*it;
    if (required) fail(path + "/" + std::string(key), "is required", "nothing");
    return nullptr;
  }

  void number(const Json& value, const std::string& path, double& out) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      fail(path, "must be a finite number", value_text(value));
      return;
    }
    out = value.get<double>();
  }

  void count(const Json& value, const std::string& path, std::size_t& out) {
    if (!value.is_number_unsigned()) {
      fail(path, "must be a non-negative integer", value_text(value));
      return;
    }
    out = value.get<std::size_t>();
  }

  void length(const Json& value, const std::string& path, double& out) {
    double read = 0.0;
    const std::size_t before = problems.size();
    number(value, path, read);
    if (problems.size() != before) return;
    if (read < 0.0) {
      fail(path, "must be >= 0 (metres)", value_text(value));
      return;
    }
    out = read;
  }

  void point(const Json& value, const std::string& path, Vec2& out) {
    bool ok = value.is_array() && value.size() == 2;
    for (std::size_t i = 0; ok && i < 2; ++i) {
      ok = value[i].is_number() && std::isfinite(value[i].get<double>());
    }
    if (!ok) {
      fail(path, "must be [x, y] of finite numbers", value_text(value));
      return;
    }
    out = {value[0].get<double>(), value[1].get<double>()};
  }

  void text(const Json& value, const std::string& path, std::string& out) {
    if (!value.is_string()) {
      fail(path, "must be a string", value_text(value));
      return;
    }
    out = value.get<std::string>();
  }

  /// An enum value by its file name, e.g. "cleared".
  template <typename Enum>
  void name(const Json& value, const std::string& path, std::optional<Enum> (*from_string)(std::string_view),
            std::initializer_list<Enum> all, Enum& out) {
    const std::optional<Enum> read =
        value.is_string() ? from_string(value.get_ref<const std::string&>()) : std::nullopt;
    if (!read || std::find(all.begin(), all.end(), *read) == all.end()) {
      fail(path, "must be one of " + quoted_names(all), value_text(value));
      return;
    }
    out = *read;
  }

  /// The version the document says, 1 or 2; 0 when it is missing or wrong,
  /// and then the rest is read as either, so that only the version is
  /// reported.
  int version = 0;

  void header(const Json& document) {
    if (const Json* format = member(document, "", "format")) {
      if (!format->is_string() || format->get_ref<const std::string&>() != kPlanFormat) {
        fail("/format", "must be \"" + std::string(kPlanFormat) + "\"", value_text(*format));
      }
    }
    if (const Json* value = member(document, "", "version")) {
      if (value->is_number() && (value->get<double>() == 1.0 || value->get<double>() == 2.0)) {
        version = static_cast<int>(value->get<double>());
      } else {
        fail("/version", "must be 1 or 2", value_text(*value));
      }
    }
  }

  Push push(const Json& value, const std::string& path) {
    Push push;
    const bool kinds = version != 1;
    if (!object(value, path,
                kinds ? std::initializer_list<std::string_view>{"object", "kind", "direction", "rotation", "start",
                                                                "corridor", "path", "object_final", "robot_final",
                                                                "carried", "distance"}
                      : std::initializer_list<std::string_view>{"object", "direction", "rotation", "start",
                                                                "corridor", "path", "object_final",
                                                                "robot_final"})) {
      return push;
    }
    if (const Json* id = member(value, path, "object")) text(*id, path + "/object", push.object);
    if (kinds) {
      if (const Json* kind = member(value, path, "kind", version == 2)) {
        name(*kind, path + "/kind", &push_kind_from_string, {PushKind::out, PushKind::group, PushKind::relocate},
             push.kind);
      }
      kind_fields(value, path, push);
    }
    if (const Json* direction = member(value, path, "direction")) number(*direction, path + "/direction", push.direction);
    if (const Json* rotation = member(value, path, "rotation")) number(*rotation, path + "/rotation", push.rotation);
    if (const Json* start = member(value, path, "start")) point(*start, path + "/start", push.start);
    if (const Json* corridor = member(value, path, "corridor")) {
      const std::string at = path + "/corridor";
      if (object(*corridor, at, {"length", "width"})) {
        if (const Json* l = member(*corridor, at, "length")) length(*l, at + "/length", push.corridor_length);
        if (const Json* w = member(*corridor, at, "width")) length(*w, at + "/width", push.corridor_width);
      }
    }
    if (const Json* route = member(value, path, "path")) {
      if (!route->is_array()) {
        fail(path + "/path", "must be an array of [x, y] points", value_text(*route));
      } else {
        push.path.assign(route->size(), Vec2(0.0, 0.0));
        for (std::size_t i = 0; i < route->size(); ++i) {
          point((*route)[i], path + "/path/" + std::to_string(i), push.path[i]);
        }
      }
    }
    if (const Json* final = member(value, path, "object_final")) {
      point(*final, path + "/object_final", push.object_final);
    }
    if (const Json* final = member(value, path, "robot_final")) point(*final, path + "/robot_final", push.robot_final);
    return push;
  }

  /// "carried" belongs to group pushes and "distance" to relocations, each
  /// required there and an error elsewhere.
  void kind_fields(const Json& value, const std::string& path, Push& push) {
    const Json* carried = member(value, path, "carried", push.kind == PushKind::group);
    if (carried != nullptr && push.kind != PushKind::group) {
      fail(path + "/carried", "only a group push carries objects", value_text(*carried));
    } else if (carried != nullptr) {
      ids(*carried, path + "/carried", push.carried);
    }
    const Json* distance = member(value, path, "distance", push.kind == PushKind::relocate);
    if (distance != nullptr && push.kind != PushKind::relocate) {
      fail(path + "/distance", "only a relocation has a distance", value_text(*distance));
    } else if (distance != nullptr) {
      double read = 0.0;
      const std::size_t before = problems.size();
      number(*distance, path + "/distance", read);
      if (problems.size() == before && !(read > 0.0)) {
        fail(path + "/distance", "must be > 0 (metres)", value_text(*distance));
      } else if (problems.size() == before) {
        push.distance = read;
      }
    }
  }

  /// A non-empty array of distinct object ids.
  void ids(const Json& value, const std::string& path, std::vector<std::string>& out) {
    if (!value.is_array() || value.empty()) {
      fail(path, "must be a non-empty array of object ids", value_text(value));
      return;
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      std::string id;
      const std::size_t before = problems.size();
      text(value[i], path + "/" + std::to_string(i), id);
      if (problems.size() != before) continue;
      if (std::find(out.begin(), out.end(), id) != out.end()) {
        fail(path + "/" + std::to_string(i), "must not repeat an id", value_text(value[i]));
        continue;
      }
      out.push_back(std::move(id));
    }
  }

  void pushes(const Json& document, std::vector<Push>& out) {
    const Json* value = member(document, "", "pushes");
    if (value == nullptr) return;
    if (!value->is_array()) {
      fail("/pushes", "must be an array of pushes", value_text(*value));
      return;
    }
    for (std::size_t i = 0; i < value->size(); ++i) {
      out.push_back(push((*value)[i], "/pushes/" + std::to_string(i)));
    }
  }

  void remaining(const Json& document, std::vector<Remaining>& out) {
    const Json* value = member(document, "", "remaining");
    if (value == nullptr) return;
    if (!value->is_array()) {
      fail("/remaining", "must be an array of {\"object\", \"reason\"}", value_text(*value));
      return;
    }
    for (std::size_t i = 0; i < value->size(); ++i) {
      const std::string path = "/remaining/" + std::to_string(i);
      const Json& item = (*value)[i];
      Remaining entry;
      if (object(item, path, {"object", "reason"})) {
        if (const Json* id = member(item, path, "object")) text(*id, path + "/object", entry.object);
        if (const Json* reason = member(item, path, "reason")) {
          name(*reason, path + "/reason", &failure_reason_from_string,
               {FailureReason::no_clear_corridor, FailureReason::start_outside, FailureReason::start_blocked,
                FailureReason::no_path, FailureReason::not_examined},
               entry.reason);
        }
      }
      out.push_back(std::move(entry));
    }
  }

  void stats(const Json& document, PlanStats& out) {
    const Json* value = member(document, "", "stats", /*required=*/false);
    if (value == nullptr ||
        !object(*value, "/stats",
                version != 1 ? std::initializer_list<std::string_view>{"planning_ms", "astar_expansions", "decisions",
                                                                       "candidates", "relocations", "search_nodes",
                                                                       "bound"}
                             : std::initializer_list<std::string_view>{"planning_ms", "astar_expansions", "decisions",
                                                                       "candidates"})) {
      return;
    }
    if (const Json* ms = member(*value, "/stats", "planning_ms", false)) number(*ms, "/stats/planning_ms", out.planning_ms);
    if (const Json* n = member(*value, "/stats", "astar_expansions", false)) {
      count(*n, "/stats/astar_expansions", out.astar_expansions);
    }
    if (const Json* n = member(*value, "/stats", "decisions", false)) count(*n, "/stats/decisions", out.decisions);
    if (const Json* n = member(*value, "/stats", "candidates", false)) count(*n, "/stats/candidates", out.candidates);
    if (version == 1) {
      return;
    }
    if (const Json* n = member(*value, "/stats", "relocations", false)) count(*n, "/stats/relocations", out.relocations);
    if (const Json* n = member(*value, "/stats", "search_nodes", false)) {
      count(*n, "/stats/search_nodes", out.search_nodes);
    }
    if (const Json* bound = member(*value, "/stats", "bound", false); bound != nullptr && !bound->is_null()) {
      const bool known = bound->is_string() && std::find(kSearchBounds.begin(), kSearchBounds.end(),
                                                         bound->get_ref<const std::string&>()) != kSearchBounds.end();
      if (known) {
        out.bound = bound->get<std::string>();
      } else {
        fail("/stats/bound", "must be null or one of \"depth\", \"nodes\", \"relocations\"",
             value_text(*bound));
      }
    }
  }
};

}  // namespace

Json plan_to_json(const Plan& plan) {
  Json pushes = Json::array();
  for (std::size_t i = 0; i < plan.pushes.size(); ++i) {
    pushes.push_back(push_json(plan.pushes[i], "/pushes/" + std::to_string(i)));
  }
  Json remaining = Json::array();
  for (const Remaining& entry : plan.remaining) {
    remaining.push_back({{"object", entry.object}, {"reason", to_string(entry.reason)}});
  }
  return {{"format", kPlanFormat},
          {"version", kPlanVersion},
          {"algorithm", to_string(plan.algorithm)},
          {"outcome", to_string(plan.outcome)},
          {"pushes", std::move(pushes)},
          {"remaining", std::move(remaining)},
          {"stats",
           {{"planning_ms", finite(plan.stats.planning_ms, "/stats/planning_ms")},
            {"astar_expansions", plan.stats.astar_expansions},
            {"decisions", plan.stats.decisions},
            {"candidates", plan.stats.candidates},
            {"relocations", plan.stats.relocations},
            {"search_nodes", plan.stats.search_nodes},
            {"bound", plan.stats.bound ? Json(*plan.stats.bound) : Json(nullptr)}}}};
}

std::string dump_plan(const Plan& plan) { return scenario::layout_json(plan_to_json(plan)); }

Json push_to_json(const Push& push) { return push_json(push, ""); }

Push push_from_json(const Json& value, const std::string& source) {
  Reader reader;
  reader.version = kPlanVersion;
  Push push = reader.push(value, "");
  if (!reader.problems.empty()) throw ScenarioError(source, std::move(reader.problems));
  return push;
}

Plan plan_from_json(const Json& document, const std::string& source) {
  if (!document.is_object()) {
    throw ScenarioError(source, {{"", "a plan must be a JSON object", value_text(document)}});
  }
  Reader reader;
  Plan plan;
  reader.object(document, "", {"format", "version", "algorithm", "outcome", "pushes", "remaining", "stats"});
  reader.header(document);
  if (const Json* algorithm = reader.member(document, "", "algorithm")) {
    if (reader.version != 1) {
      reader.name(*algorithm, "/algorithm", &algorithm_from_string,
                  {Algorithm::primitive, Algorithm::minimal, Algorithm::single_object, Algorithm::extended},
                  plan.algorithm);
    } else {
      reader.name(*algorithm, "/algorithm", &algorithm_from_string,
                  {Algorithm::primitive, Algorithm::minimal, Algorithm::single_object}, plan.algorithm);
    }
  }
  if (const Json* outcome = reader.member(document, "", "outcome")) {
    reader.name(*outcome, "/outcome", &outcome_from_string,
                {Outcome::cleared, Outcome::impossible, Outcome::cancelled}, plan.outcome);
  }
  reader.pushes(document, plan.pushes);
  reader.remaining(document, plan.remaining);
  reader.stats(document, plan.stats);
  if (!reader.problems.empty()) throw ScenarioError(source, std::move(reader.problems));
  return plan;
}

Plan parse_plan(std::string_view text, const std::string& source) {
  return plan_from_json(scenario::parse_json_text(text, source), source);
}

Plan load_plan(const std::string& path) { return parse_plan(scenario::read_file(path), path); }

void save_plan(const Plan& plan, const std::string& path) {
  scenario::write_file_atomically(path, dump_plan(plan));
}

}  // namespace terraclean::planning
