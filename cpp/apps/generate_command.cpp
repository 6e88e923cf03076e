// `terraclean generate`: a random valid scenario; the same arguments give the
// same bytes on every machine.

#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/summary.hpp"

namespace terraclean::apps {

namespace {

struct GenerateArguments {
  scenario::GeneratorOptions options;
  std::string territory = "circle:0.5";
  std::string radius = "0.035";
  std::string output;
};

}  // namespace

void add_generate_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("generate", "Write a random valid scenario");
  auto args = std::make_shared<GenerateArguments>();
  scenario::GeneratorOptions& options = args->options;
  command->add_option("--seed", options.seed, "Random seed, 0 to 2^64-1")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--objects", options.objects, "Number of objects")->capture_default_str();
  command->add_option("--territory", args->territory, "circle:RADIUS or square:SIDE, in metres")
      ->capture_default_str();
  command->add_option("--min-gap", options.min_gap,
                      "Smallest edge-to-edge gap between objects [m]; the paper's guarantee needs >= 2 R_MR")
      ->capture_default_str();
  command->add_option("--radius", args->radius, "Object radius, or a range MIN:MAX [m]")->capture_default_str();
  command->add_option("--boundary-gap", options.boundary_gap, "Smallest gap from an object to the boundary [m]")
      ->capture_default_str();
  command->add_option("--robot-gap", options.robot_gap,
                      "Extra gap between objects and the robot's manoeuvre disc [m]")
      ->capture_default_str();
  command->add_option("--maneuver-radius", options.robot.maneuver_radius, "The robot's R_MR [m]")
      ->capture_default_str();
  command->add_option("--max-attempts", options.max_attempts, "Placement tries per object before giving up")
      ->capture_default_str();
  command->add_option("--name", options.name, "Scenario name (default: from the options)");
  command->add_option("-o,--output", args->output, "Scenario file to write (default: standard output)");
  command->callback([args, &status] {
    status = run_reporting_errors([&] {
      scenario::parse_territory_spec(args->territory, args->options);
      scenario::parse_radius_spec(args->radius, args->options);
      const scenario::Scenario generated = scenario::generate(args->options);
      const std::string text = scenario::dump_scenario(generated);
      if (args->output.empty()) {
        std::cout << text;
      } else {
        scenario::write_file_atomically(args->output, text);
        std::cout << scenario::summarize(generated) << "wrote " << args->output << '\n';
      }
      return kSuccess;
    });
  });
}

}  // namespace terraclean::apps
