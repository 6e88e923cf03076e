#pragma once
// The subcommands of `terraclean`. Each adds itself to the app and, when run,
// stores its exit status (see exit_codes.hpp) in `status`.

#include <CLI/CLI.hpp>

namespace terraclean::apps {

void add_validate_command(CLI::App& app, int& status);
void add_generate_command(CLI::App& app, int& status);
void add_plan_command(CLI::App& app, int& status);
void add_simulate_command(CLI::App& app, int& status);
void add_render_command(CLI::App& app, int& status);
void add_examples_command(CLI::App& app, int& status);
void add_detect_command(CLI::App& app, int& status);
void add_calibrate_command(CLI::App& app, int& status);
void add_robot_sim_command(CLI::App& app, int& status);
void add_control_command(CLI::App& app, int& status);
void add_report_command(CLI::App& app, int& status);

}  // namespace terraclean::apps
