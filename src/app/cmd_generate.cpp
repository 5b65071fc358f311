// orogen generate: evaluate a terrain and export it.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "core/terrain_size.hpp"

namespace orogen::app {
namespace {
struct GenerateArgs {
  std::string project;
  std::string preset;
  std::string size;
  std::string output;
};
}  // namespace

Subcommand addGenerateCommand(CLI::App& root) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = root.add_subcommand("generate", "Evaluate a terrain and export heightmaps, maps and meshes");
  cmd->add_option("project", args->project, "Project file (.xml)");
  cmd->add_option("--preset", args->preset, "Built-in preset name");
  cmd->add_option("--size", args->size, "N, WxH or an engine preset (unreal-2017, unity-1025, ...)");
  cmd->add_option("-o,--output", args->output, "Output file");
  return {cmd, [args]() -> int {
            if (!args->size.empty()) {
              auto size = parseTerrainSize(args->size);
              if (!size) return reportError(Error::usage("--size " + size.error().message()));
            }
            std::cerr << "error: orogen generate is not implemented yet\n";
            return 2;
          }};
}

}  // namespace orogen::app
