#pragma once
/// Macro mode's state: the direction bins as sectors of the rotating
/// search, the planners behind step_macro(), action_mask() and
/// primitive_action(), and the pushes last examined for the mask.
///
/// Direction bin j is the sector of corridor rotations nearest to
/// j * 360 / D degrees from T_min, taken at the executive's angle step
/// (5 degrees: 9 rotations a bin for D = 8). An action pushes its object
/// along the first rotation of its sector that meets Conditions 1-3, in the
/// rotating search's order (0, +step, -step, ...). So the push the paper's
/// model chooses (the first feasible rotation of the nearest object that
/// has one) is exactly what the action of its bin does, and a bin is masked
/// in exactly when some rotation of its sector works.
///
/// With MacroActions::extended, relocation bins are sectors of
/// kV1RelocationHeadings relocation headings (evenly from T_min) in the
/// same way, one kind per distance of kV1RelocationDistances, and a contact
/// action pushes along its bin's centre. These are v1's own, not the
/// planner's defaults (which may change): its action space, and what each
/// action does, stay those its saved models were trained on.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "terraclean/env/env.hpp"
#include "terraclean/planning/corridor.hpp"
#include "terraclean/planning/planner.hpp"

namespace terraclean::env {

/// TerritoryCleaningMacro-v1's relocations: headings from T_min, and the
/// distances of its relocation kinds as multiples of R_MR.
inline constexpr std::size_t kV1RelocationHeadings = 24;
inline const std::vector<double> kV1RelocationDistances{0.25, 0.5, 1.0, 3.0};

class Env::Macro {
 public:
  explicit Macro(const EnvConfig& config)
      : bins_(config.direction_bins),
        bin_step_(2.0 * std::numbers::pi / static_cast<double>(config.direction_bins)),
        sectors_(config.direction_bins),
        relocation_sectors_(config.direction_bins),
        distances_(config.macro_actions == MacroActions::extended ? kV1RelocationDistances : std::vector<double>{}),
        planner_(config.executive.planner),
        primitive_(config.executive.planner) {
    for (const double rotation : planning::rotation_order(config.executive.planner.angle_step)) {
      sectors_[bin(rotation)].push_back(rotation);
    }
    for (const double rotation :
         planning::rotation_order(2.0 * std::numbers::pi / static_cast<double>(kV1RelocationHeadings))) {
      relocation_sectors_[bin(rotation)].push_back(rotation);
    }
  }

  std::size_t bins() const { return bins_; }
  /// Action kinds: 1 (out pushes), or out, a relocation per distance, contact.
  std::size_t kinds() const { return distances_.empty() ? 1 : distances_.size() + 2; }
  /// Relocation distances as multiples of R_MR (none with MacroActions::out).
  const std::vector<double>& distances() const { return distances_; }
  /// The kind of contact actions (MacroActions::extended).
  std::size_t contact_kind() const { return distances_.size() + 1; }
  /// Action (slot (kinds) + kind) D + bin.
  std::size_t action(std::size_t slot, std::size_t kind, std::size_t bin) const {
    return (slot * kinds() + kind) * bins_ + bin;
  }
  /// The rotations [rad] of bin j's sector, in the rotating search's order.
  const std::vector<double>& sector(std::size_t bin) const { return sectors_[bin]; }
  /// The relocation headings' rotations [rad] of bin j's sector, nearest its centre first.
  const std::vector<double>& relocation_sector(std::size_t bin) const { return relocation_sectors_[bin]; }
  /// The centre of bin j: T_min turned by j * 360 / D degrees [rad].
  double bin_centre(std::size_t bin) const { return bin_step_ * static_cast<double>(bin); }
  /// The bin whose sector holds `rotation` [rad].
  std::size_t bin(double rotation) const {
    const long steps = std::lround(rotation / bin_step_);
    const long bins = static_cast<long>(bins_);
    return static_cast<std::size_t>(((steps % bins) + bins) % bins);
  }

  planning::Planner& planner() { return planner_; }
  /// A new episode: the model's planner forgets the last one's relocations.
  void begin_episode() { primitive_.begin_run(); }
  /// Algorithm 3 (or `search`'s algorithm, order and precondition check) at
  /// the executive's angle step.
  planning::Planner& primitive(const planning::PlannerConfig& search) {
    const planning::PlannerConfig& held = primitive_.config();
    if (search.algorithm != held.algorithm || search.order != held.order ||
        search.check_preconditions != held.check_preconditions || search.grid_resolution != held.grid_resolution ||
        search.angle_step != held.angle_step || search.extended.lookahead != held.extended.lookahead ||
        search.extended.group_pushes != held.extended.group_pushes) {
      primitive_ = planning::Planner(search);
    }
    return primitive_;
  }

  /// The pushes examined for every action at simulator state `version`.
  struct Examined {
    std::uint64_t version = 0;
    std::vector<std::optional<planning::Push>> pushes;  ///< Per action; nullopt where it would fail.
    std::vector<MacroFailure> failures;                 ///< Per action: why not (none where it pushes).
  };
  std::optional<Examined> examined;

 private:
  std::size_t bins_;
  double bin_step_;
  std::vector<std::vector<double>> sectors_;
  std::vector<std::vector<double>> relocation_sectors_;
  std::vector<double> distances_;
  planning::Planner planner_;    ///< Sectors of candidates.
  planning::Planner primitive_;  ///< Algorithm 3 and its variants.
};

}  // namespace terraclean::env
