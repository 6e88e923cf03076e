// `terraclean render FILE -o PNG`: a top-down picture of a scenario.

#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "terraclean/render/top_down.hpp"
#include "terraclean/scenario/json.hpp"
#include "terraclean/scenario/summary.hpp"

namespace terraclean::apps {

namespace {

struct RenderArguments {
  std::string scenario;
  std::string output;
  int width_px = 800;
  bool no_labels = false;
  bool quiet = false;
};

}  // namespace

void add_render_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand("render", "Draw a scenario from above as a PNG, and print a summary");
  auto args = std::make_shared<RenderArguments>();
  command->add_option("FILE", args->scenario, "Scenario file or built-in example name")->required();
  command->add_option("-o,--output", args->output, "PNG file to write")->required();
  command->add_option("--width", args->width_px, "Image width in pixels")->check(CLI::Range(16, 16384));
  command->add_flag("--no-labels", args->no_labels, "Leave out the object ids");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  command->callback([args, &status] {
    status = run_reporting_errors([&] {
      const scenario::Scenario loaded = scenario::load_scenario(args->scenario);
      render::TopDownOptions options;
      options.width_px = args->width_px;
      options.labels = !args->no_labels;
      const cv::Mat image = render::render_scenario(loaded, options);
      render::save_png(image, args->output);
      if (!args->quiet) {
        std::cout << scenario::summarize(loaded) << "wrote " << args->output << " (" << image.cols << " x "
                  << image.rows << " px)\n";
      }
      return kSuccess;
    });
  });
}

}  // namespace terraclean::apps
