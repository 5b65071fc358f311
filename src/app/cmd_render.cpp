// orogen render: render a terrain headless to a PNG.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"

namespace orogen::app {
namespace {
struct RenderArgs {
  std::string project;
  std::string preset;
  std::string output;
};
}  // namespace

Subcommand addRenderCommand(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = root.add_subcommand("render", "Render a terrain headless to a PNG (no display needed)");
  cmd->add_option("project", args->project, "Project file (.xml)");
  cmd->add_option("--preset", args->preset, "Built-in preset name");
  cmd->add_option("-o,--output", args->output, "Output PNG");
  return {cmd, []() -> int {
            std::cerr << "error: orogen render is not implemented yet\n";
            return 2;
          }};
}

}  // namespace orogen::app
