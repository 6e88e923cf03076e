// `terraclean report RUN -o run.html`: one self-contained HTML file of a run
// (docs/console.md, "The run report"), from a `control --log` JSON-lines
// file or a `simulate --json` run file.

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/console/report_sources.hpp"
#include "terraclean/console/run_report.hpp"
#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/json.hpp"

namespace terraclean::apps {

namespace {

struct ReportArguments {
  std::string run;
  std::string output;
  std::string scenario;
  std::optional<std::uint64_t> seed;  // only for run files without conditions
  double sample_rate = 10.0;  // [Hz]
  bool quiet = false;
};

int run_report(const ReportArguments& args) {
  if (!(args.sample_rate > 0.0 && args.sample_rate <= 100.0)) {
    throw std::invalid_argument("--sample-rate must be within (0, 100] Hz, got " + std::to_string(args.sample_rate));
  }
  std::ifstream file(args.run);
  if (!file) {
    throw std::invalid_argument(args.run + ": cannot read");
  }
  std::stringstream text;
  text << file.rdbuf();
  const std::string content = text.str();
  std::optional<scenario::Scenario> scenario;
  if (!args.scenario.empty()) scenario = scenario::load_scenario(args.scenario);

  // A run file is one JSON document; a control log is one per line.
  nlohmann::ordered_json document = nlohmann::ordered_json::parse(content, nullptr, false);
  console::RunReport report;
  if (!document.is_discarded() && document.is_object() && document.contains("format")) {
    if (!scenario) {
      throw std::invalid_argument(args.run + " is a run file: --scenario must give the scenario it was run on");
    }
    report = console::report_of_simulation(document, args.run, *scenario, args.seed, args.sample_rate);
  } else {
    report = console::report_of_control_log(args.run, scenario, args.sample_rate);
  }
  const std::string html = console::report_html(report);
  scenario::write_file_atomically(args.output, html);
  if (!args.quiet) {
    std::cout << "wrote " << args.output << " (" << report.samples.size() << " samples, " << report.events.size()
              << " events, " << html.size() / 1024 << " KiB)\n";
  }
  return kSuccess;
}

}  // namespace

void add_report_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "report", "Turn a control --log file or a simulate run file into one self-contained HTML report");
  auto args = std::make_shared<ReportArguments>();
  command->add_option("RUN", args->run, "A control --log JSON-lines file, or a simulate --json run file")->required();
  command->add_option("-o,--output", args->output, "The HTML file to write")->required();
  command->add_option("--scenario", args->scenario,
                      "Scenario file or example name: the one a run file was run on (required for run files, which "
                      "are replayed); for a control log, the robot's shape and territory");
  command->add_option("--seed", args->seed,
                      "For a run file that does not record its conditions: the seed it was run with (default 0); "
                      "newer run files give theirs");
  command->add_option("--sample-rate", args->sample_rate, "Timeline samples per second of the run [Hz]")
      ->capture_default_str();
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  command->callback([args, &status] { status = run_reporting_errors([&] { return run_report(*args); }); });
}

}  // namespace terraclean::apps
