// `terraclean render FILE -o PNG [--plan PLAN]`: a top-down picture of a
// scenario, or of a plan over it.

#include <iostream>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/planning/plan_json.hpp"
#include "terraclean/render/plan_overlay.hpp"
#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/summary.hpp"

namespace terraclean::apps {

namespace {

struct RenderArguments {
  std::string scenario;
  std::string output;
  std::string plan;  // empty: the scenario alone
  int width_px = 800;
  bool no_labels = false;
  bool quiet = false;
};

/// The plan file, checked against the scenario: every object it names must
/// be one of the scenario's (std::invalid_argument naming the file if not).
planning::Plan load_matching_plan(const std::string& path, const scenario::Scenario& scenario) {
  planning::Plan plan = planning::load_plan(path);
  try {
    render::require_plan_objects(scenario, plan);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(path + ": " + error.what());
  }
  return plan;
}

}  // namespace

void add_render_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("render", "Draw a scenario (or a plan over it) from above as a PNG, and print a summary");
  auto args = std::make_shared<RenderArguments>();
  command->add_option("FILE", args->scenario, "Scenario file or built-in example name")->required();
  command->add_option("-o,--output", args->output, "PNG file to write")->required();
  command->add_option("--plan", args->plan, "Plan file (terraclean plan FILE --json) to draw over the scenario");
  command->add_option("--width", args->width_px, "Image width in pixels")->check(CLI::Range(16, 16384));
  command->add_flag("--no-labels", args->no_labels, "Leave out the object ids");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  command->callback([args, &status] {
    status = run_reporting_errors([&] {
      const scenario::Scenario loaded = scenario::load_scenario(args->scenario);
      std::optional<planning::Plan> plan;
      if (!args->plan.empty()) plan = load_matching_plan(args->plan, loaded);
      render::TopDownOptions options;
      options.width_px = args->width_px;
      options.labels = !args->no_labels;
      const cv::Mat image = plan ? render::render_plan(loaded, *plan, options) : render::render_scenario(loaded, options);
      render::save_png(image, args->output);
      if (!args->quiet) {
        std::cout << scenario::summarize(loaded);
        if (plan) {
          std::cout << "plan: " << planning::to_string(plan->algorithm) << ", " << render::plan_caption(*plan)
                    << "\n";
        }
        std::cout << "wrote " << args->output << " (" << image.cols << " x " << image.rows << " px)\n";
      }
      return kSuccess;
    });
  });
}

}  // namespace terraclean::apps
