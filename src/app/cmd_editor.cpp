// orogen [PROJECT]: the interactive editor (the default command).
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/document_args.hpp"
#include "app/version.hpp"

#ifdef OROGEN_HAVE_UI
#include "ui/editor_app.hpp"
#endif

namespace orogen::app {

#ifdef OROGEN_HAVE_UI
Subcommand addEditorCommand(CLI::App& root) {
  auto launch = std::make_shared<ui::EditorLaunch>();
  root.add_option("project", launch->project, "Project file to open in the editor (default: a built-in terrain)");
  root.add_option("--preset", launch->preset, "Start the editor from a built-in preset (e.g. fbm, alpine)");
  root.add_option("--frames", launch->frames,
                  "Run the editor for N frames once the terrain is on screen, then exit (tests, screenshots)")
      ->check(CLI::Range(1, 1000000));
  root.add_option("--screenshot", launch->screenshot, "With --frames: save the whole window as PNG before exiting");
  root.add_option("--edit", launch->edits,
                  "With --frames: apply NODE.KEY=VALUE as an undoable edit once the terrain is shown")
      ->take_all();
  root.add_option("--drag", launch->drag,
                  "With --frames: simulate a slider drag NODE.KEY=FROM:TO:FRAMES (previews, then one undo step)");
  root.add_option("--export", launch->exportPath,
                  "With --frames: export the heightmap to PATH as File > Export does (a worker; frames go on)");
  root.add_option("--show", launch->show,
                  "Show NODE or NODE:PORT (e.g. hydraulic:flow) in the viewport instead of the final terrain");
  root.add_flag("--validate", launch->validation, "Enable the Vulkan validation layer (or OROGEN_VALIDATION=1)");
  addGpuOption(root, launch->gpu);
  root.add_option("--window-width", launch->width, "Window width (default: the remembered size, 1600)")
      ->check(CLI::Range(200, 16384));
  root.add_option("--window-height", launch->height, "Window height (default: the remembered size, 900)")
      ->check(CLI::Range(150, 16384));
  return {nullptr, [launch]() -> int { return ui::runEditor(*launch); }};
}
#else
Subcommand addEditorCommand(CLI::App&) {
  return {nullptr, []() -> int {
            std::cout << "Orogen " << kVersion << " - procedural terrain editor.\n"
                      << "This build has no interactive editor (configured without the renderer or the UI); see "
                         "orogen --help for the command line.\n";
            return 1;
          }};
}
#endif

}  // namespace orogen::app
