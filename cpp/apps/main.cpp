// `terraclean`: clear a territory of objects by pushing them out
// (docs/architecture.md, "The command-line contract").

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace terraclean::apps;
  CLI::App app{"terraclean: plan, simulate and draw a robot clearing a territory of objects"};
  app.set_version_flag("--version", std::string("terraclean ") + TERRACLEAN_VERSION);
  app.require_subcommand(1);
  int status = kSuccess;
  add_validate_command(app, status);
  add_generate_command(app, status);
  add_plan_command(app, status);
  add_simulate_command(app, status);
  add_render_command(app, status);
  add_examples_command(app, status);
  add_detect_command(app, status);
  add_calibrate_command(app, status);
  add_robot_sim_command(app, status);
  add_control_command(app, status);
  add_report_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kBadInput;
  } catch (const std::exception& error) {
    std::cerr << "terraclean: internal error: " << error.what() << '\n';
    return kInternal;
  }
  return status;
}
