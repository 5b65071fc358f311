#include "app/cli.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "app/version.hpp"
#include "core/error.hpp"
#include "core/terrain_size.hpp"

namespace orogen::app {
namespace {

int reportError(const Error& e) {
  std::cerr << "error: " << e.describe() << "\n";
  return e.exitCode();
}

struct GenerateArgs {
  std::string project;
  std::string preset;
  std::string size;
  std::string output;
};

struct RenderArgs {
  std::string project;
  std::string preset;
  std::string output;
};

}  // namespace

int runCli(int argc, char** argv) {
  CLI::App app{"Orogen " + std::string(kVersion) + " - procedural terrain editor", "orogen"};
  app.set_version_flag("--version", "orogen " + std::string(kVersion));
  app.require_subcommand(0, 1);

  GenerateArgs gen;
  auto* generate = app.add_subcommand("generate", "Evaluate a terrain and export heightmaps, maps and meshes");
  generate->add_option("project", gen.project, "Project file (.xml)");
  generate->add_option("--preset", gen.preset, "Built-in preset name");
  generate->add_option("--size", gen.size, "N, WxH or an engine preset (unreal-2017, unity-1025, ...)");
  generate->add_option("-o,--output", gen.output, "Output file");

  RenderArgs ren;
  auto* render = app.add_subcommand("render", "Render a terrain headless to a PNG (no display needed)");
  render->add_option("project", ren.project, "Project file (.xml)");
  render->add_option("--preset", ren.preset, "Built-in preset name");
  render->add_option("-o,--output", ren.output, "Output PNG");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    std::cerr << "error: " << msg << " (see orogen --help)\n";
    return 2;
  }

  if (generate->parsed()) {
    if (!gen.size.empty()) {
      auto size = parseTerrainSize(gen.size);
      if (!size) return reportError(Error::usage("--size " + size.error().message()));
    }
    std::cerr << "error: orogen generate is not implemented yet\n";
    return 2;
  }
  if (render->parsed()) {
    std::cerr << "error: orogen render is not implemented yet\n";
    return 2;
  }
  std::cout << "Orogen " << kVersion << " - procedural terrain editor.\n"
            << "The interactive editor is not available in this build yet; see orogen --help for the "
               "command line.\n";
  return 0;
}

}  // namespace orogen::app
