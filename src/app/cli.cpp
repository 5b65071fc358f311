#include "app/cli.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <new>
#include <string>

#include "app/commands.hpp"
#include "app/version.hpp"
#include "io/image_import.hpp"

namespace orogen::app {

int reportError(const Error& e) {
  std::cerr << "error: " << e.describe() << "\n";
  return e.exitCode();
}

int runCli(int argc, char** argv) {
  // Every entry point (generate, render, the editor) evaluates documents with the same node behaviour.
  io::registerImageLoader();
  CLI::App app{"Orogen " + std::string(kVersion) + " - procedural terrain editor", "orogen"};
  app.set_version_flag("--version", "orogen " + std::string(kVersion));
  app.require_subcommand(0, 1);

  const Subcommand editor = addEditorCommand(app);
  const Subcommand subcommands[] = {addGenerateCommand(app), addRenderCommand(app), addAnalyzeCommand(app),
                                     addCompareCommand(app), addVerifyCommand(app),
                                     addStitchCommand(app), addPlanCommand(app)};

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

  // Running out of memory where no estimate foresaw it (a renderer's buffers, a library's): one line and exit 1,
  // not an abort. Every file is written atomically, so nothing half-written is left behind.
  try {
    for (const Subcommand& s : subcommands)
      if (s.app->parsed()) return s.run();
    return editor.run();
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (try a smaller --size, or free memory)\n";
    return 1;
  }
}

}  // namespace orogen::app
