// The file names of the plan's enums (docs/formats.md, "Plan"): one table per
// enum, read both ways, so that a name and its value cannot drift apart.

#include "terraclean/planning/plan.hpp"

#include <array>
#include <utility>

namespace terraclean::planning {
namespace {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<Algorithm, 4> kAlgorithmNames{{
    {Algorithm::single_object, "single_object"},
    {Algorithm::minimal, "minimal"},
    {Algorithm::primitive, "primitive"},
    {Algorithm::extended, "extended"},
}};

constexpr NameTable<PushKind, 3> kPushKindNames{{
    {PushKind::out, "out"},
    {PushKind::group, "group"},
    {PushKind::relocate, "relocate"},
}};

constexpr NameTable<Outcome, 3> kOutcomeNames{{
    {Outcome::cleared, "cleared"},
    {Outcome::impossible, "impossible"},
    {Outcome::cancelled, "cancelled"},
}};

constexpr NameTable<FailureReason, 5> kReasonNames{{
    {FailureReason::no_clear_corridor, "no_clear_corridor"},
    {FailureReason::start_outside, "start_outside"},
    {FailureReason::start_blocked, "start_blocked"},
    {FailureReason::no_path, "no_path"},
    {FailureReason::not_examined, "not_examined"},
}};

/// The name of `value`; "unknown" for a value outside the enum (a cast).
template <typename Enum, std::size_t N>
std::string_view name_of(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [entry, name] : table) {
    if (entry == value) return name;
  }
  return "unknown";
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [entry, entry_name] : table) {
    if (entry_name == name) return entry;
  }
  return std::nullopt;
}

}  // namespace

bool same_push(const Push& a, const Push& b) { return a.object == b.object && a.start == b.start; }

std::string_view to_string(Algorithm algorithm) { return name_of(kAlgorithmNames, algorithm); }
std::string_view to_string(PushKind kind) { return name_of(kPushKindNames, kind); }
std::string_view to_string(Outcome outcome) { return name_of(kOutcomeNames, outcome); }
std::string_view to_string(FailureReason reason) { return name_of(kReasonNames, reason); }

std::optional<Algorithm> algorithm_from_string(std::string_view name) { return value_of(kAlgorithmNames, name); }
std::optional<PushKind> push_kind_from_string(std::string_view name) { return value_of(kPushKindNames, name); }
std::optional<Outcome> outcome_from_string(std::string_view name) { return value_of(kOutcomeNames, name); }
std::optional<FailureReason> failure_reason_from_string(std::string_view name) {
  return value_of(kReasonNames, name);
}

}  // namespace terraclean::planning
