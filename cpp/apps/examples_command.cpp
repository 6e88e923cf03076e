// `terraclean examples [NAME]`: list the built-in scenarios, or print one.

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/scenario/examples.hpp"

namespace terraclean::apps {

void add_examples_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("examples", "List the built-in example scenarios, or print one as JSON");
  auto name = std::make_shared<std::string>();
  command->add_option("NAME", *name, "An example to print");
  command->callback([name, &status] {
    if (name->empty()) {
      for (const scenario::Example& example : scenario::examples()) {
        std::cout << std::left << std::setw(12) << example.name << ' ' << example.description << '\n';
      }
      std::cout << "\nUse a name wherever a scenario file is expected, e.g. terraclean render kegelring -o k.png\n";
      status = kSuccess;
      return;
    }
    if (const scenario::Example* example = scenario::find_example(*name)) {
      std::cout << example->json;
      status = kSuccess;
      return;
    }
    std::cerr << "terraclean examples: no example named \"" << *name << "\"; run terraclean examples to list them\n";
    status = kBadInput;
  });
}

}  // namespace terraclean::apps
