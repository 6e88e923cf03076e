// `terraclean generate`: a random valid scenario; the same arguments give the
// same bytes on every machine.

#include <iostream>
#include <sstream>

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
  std::string layout = "uniform";
  std::string robot_side = "outside";
  double ring_gap = scenario::kDefaultRingGap;  // used only if given
  double ring_radius = 0.0;                     // used only if given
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
  command->add_option("--layout", args->layout,
                      "uniform (anywhere), ring (a closed ring of cans) or cluster (cans closer than 2 R_MR)")
      ->capture_default_str();
  command->add_option("--objects", options.objects, "Number of objects; for a ring, its cans")->capture_default_str();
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
  std::ostringstream default_ring_gap;
  default_ring_gap << scenario::kDefaultRingGap;
  auto* ring_gap = command->add_option("--ring-gap", args->ring_gap,
                                       "Ring: edge-to-edge gap between neighbouring cans [m]; the ring's radius "
                                       "follows")
                       ->default_str(default_ring_gap.str());
  auto* ring_radius = command->add_option("--ring-radius", args->ring_radius,
                                          "Ring: radius of the circle of can centres [m], instead of --ring-gap");
  command->add_option("--inside", options.inside, "Ring: cans placed at random inside the ring")
      ->capture_default_str();
  command->add_option("--robot-side", args->robot_side, "Ring: the robot outside or inside the ring")
      ->capture_default_str();
  command->add_option("--jitter", options.jitter, "Ring: largest random shift of a can's centre [m]")
      ->capture_default_str();
  command->add_option("--clusters", options.clusters, "Cluster: number of clusters")->capture_default_str();
  command->add_option("--cluster-size", options.cluster_size, "Cluster: cans per cluster")->capture_default_str();
  command->add_option("--gap-fraction", options.gap_fraction,
                      "Cluster: edge-to-edge gap between neighbouring cans, as a fraction of 2 R_MR")
      ->capture_default_str();
  command->add_flag("--against-line", options.against_line,
                    "Cluster: slide each cluster until a can is 1 to 3 mm from the boundary");
  command->add_option("--max-attempts", options.max_attempts,
                      "Placement tries per object (or ring, or cluster) before giving up")
      ->capture_default_str();
  command->add_option("--name", options.name, "Scenario name (default: from the options)");
  command->add_option("--time-limit", options.time_limit, "The scenario's time limit [s]")->capture_default_str();
  command->add_option("-o,--output", args->output, "Scenario file to write (default: standard output)");
  command->callback([args, ring_gap, ring_radius, &status] {
    status = run_reporting_errors([&] {
      scenario::parse_territory_spec(args->territory, args->options);
      scenario::parse_radius_spec(args->radius, args->options);
      args->options.layout = scenario::parse_layout(args->layout);
      args->options.robot_side = scenario::parse_robot_side(args->robot_side);
      if (ring_gap->count() > 0) {
        args->options.ring_gap = args->ring_gap;
      }
      if (ring_radius->count() > 0) {
        args->options.ring_radius = args->ring_radius;
      }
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
