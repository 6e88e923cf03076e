// `terraclean validate FILE...`: exit 0 if every scenario is valid, else 2
// with every problem listed as "FILE: /json/path: rule, got value".

#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/problem.hpp"

namespace terraclean::apps {

void add_validate_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("validate", "Check scenario files (or example names) against every rule");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("FILE", *files, "Scenario files or built-in example names")->required();
  command->callback([files, &status] {
    status = kSuccess;
    for (const std::string& file : *files) {
      const int result = run_reporting_errors([&] {
        const scenario::Scenario loaded = scenario::load_scenario(file);
        std::cout << file << ": valid (" << loaded.objects.size() << " objects)\n";
        return kSuccess;
      });
      if (result != kSuccess && status != kInternal) {
        status = result;
      }
    }
  });
}

}  // namespace terraclean::apps
