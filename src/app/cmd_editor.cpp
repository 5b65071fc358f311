// orogen [PROJECT]: the interactive editor (the default command).
#include <CLI/CLI.hpp>

#include <iostream>

#include "app/commands.hpp"
#include "app/version.hpp"

namespace orogen::app {

Subcommand addEditorCommand(CLI::App&) {
  return {nullptr, []() -> int {
            std::cout << "Orogen " << kVersion << " - procedural terrain editor.\n"
                      << "The interactive editor is not available in this build yet; see orogen --help for "
                         "the command line.\n";
            return 0;
          }};
}

}  // namespace orogen::app
