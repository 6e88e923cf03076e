// `terraclean plan FILE`: Algorithm 3 (or 1, 2, or the extended planner) with
// the kinematic push model.

#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/planning/plan_summary.hpp"
#include "terraclean/planning/planner.hpp"
#include "terraclean/render/plan_overlay.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::apps {

namespace {

struct PlanArguments {
  std::string scenario;
  bool json = false;
  std::string output;
  std::string image;
  std::string algorithm = "3";
  double angle_step_deg = 5.0;
  double grid = 0.0;
  bool quiet = false;
};

int run_plan(const PlanArguments& args) {
  const scenario::Scenario loaded = scenario::load_scenario(args.scenario);
  planning::PlannerConfig config;
  config.algorithm = args.algorithm == "extended" ? planning::Algorithm::extended
                                                  : static_cast<planning::Algorithm>(std::stoi(args.algorithm));
  config.angle_step = args.angle_step_deg * std::numbers::pi / 180.0;
  config.grid_resolution = args.grid;
  planning::Planner planner(config);
  planning::Plan plan;
  try {
    plan = planner.plan_all(loaded);
  } catch (const planning::PreconditionError& error) {
    std::cerr << "terraclean plan: algorithm " << args.algorithm << " cannot run: " << error.what() << '\n';
    return kTaskFailed;
  }
  const std::string text = planning::dump_plan(plan);
  if (!args.output.empty()) {
    scenario::write_file_atomically(args.output, text);
  }
  if (!args.image.empty()) {
    render::save_png(render::render_plan(loaded, plan), args.image);
  }
  if (args.json && args.output.empty()) {
    std::cout << text;
  } else if (!args.quiet) {
    std::cout << loaded.name << ": " << planning::summarize(plan);
    if (!args.output.empty()) {
      std::cout << "wrote " << args.output << '\n';
    }
    if (!args.image.empty()) {
      std::cout << "wrote " << args.image << '\n';
    }
  }
  return plan.outcome == planning::Outcome::cleared ? kSuccess : kTaskFailed;
}

}  // namespace

void add_plan_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "plan",
      "Plan the pushes that clear a scenario (the paper's Algorithm 3, or 1, 2, or extended); exit 1 if impossible");
  auto args = std::make_shared<PlanArguments>();
  command->add_option("FILE", args->scenario, "Scenario file or built-in example name")->required();
  command->add_flag("--json", args->json, "Print the plan as JSON (terraclean-plan) instead of a summary");
  command->add_option("-o,--output", args->output, "Write the plan JSON to this file");
  command->add_option("--image", args->image, "Draw the plan over the scenario into this PNG");
  command
      ->add_option("--algorithm", args->algorithm,
                   "1: one object, 2: minimal corridors, 3: rotating search (the paper's), extended: beyond the "
                   "paper, with group and relocation pushes chosen by time")
      ->check(CLI::IsMember({"1", "2", "3", "extended"}))
      ->capture_default_str();
  command->add_option("--angle-step", args->angle_step_deg, "Step of the rotating corridor search [deg], in (0, 180]")
      ->check(CLI::Range(1e-3, 180.0))
      ->capture_default_str();
  command->add_option("--grid", args->grid,
                      "A* cell size [m] (default: 1 cm, or the territory's size / 200 if finer)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  command->callback([args, &status] { status = run_reporting_errors([&] { return run_plan(*args); }); });
}

}  // namespace terraclean::apps
