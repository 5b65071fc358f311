// orogen [PROJECT]: the interactive editor (the default command). It takes the document flags of `generate`
// and `render` (document_args.hpp: PROJECT or --preset, --size, --seed, --sea-level, --set), checked before any
// window opens, so a bad value is the same one line and exit 2 as there. With --size, --seed, --sea-level or
// --set the editor opens the project (or preset) and applies them as one undoable edit: an unsaved, modified
// document (docs/editor.md).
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
  auto doc = std::make_shared<DocumentArgs>();
  addDocumentOptions(root, *doc, /*withThreads=*/false);
  root.get_option("project")->description("Project file to open in the editor (default: a built-in terrain)");
  root.get_option("--preset")->description("Start the editor from a built-in preset (e.g. fbm, alpine)");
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
  return {nullptr, [launch, doc]() -> int {
            launch->project = doc->project;
            launch->preset = doc->preset;
            // A preset or any document flag: build the document as generate does, so bad values are refused
            // here, before a window opens. A project alone keeps the editor's own error dialog for a file it
            // cannot read.
            if (!doc->preset.empty() || hasDocumentChanges(*doc)) {
              auto loaded = buildDocument(*doc);
              if (!loaded) return reportError(loaded.error());
              printWarnings(*loaded);
              if (hasDocumentChanges(*doc)) launch->document = std::move(loaded->document);
            }
            return ui::runEditor(*launch);
          }};
}
#else
Subcommand addEditorCommand(CLI::App& root) {
  // The same document flags, so they parse (and are checked) as in a build with the editor.
  auto doc = std::make_shared<DocumentArgs>();
  addDocumentOptions(root, *doc, /*withThreads=*/false);
  return {nullptr, [doc]() -> int {
            if (!doc->preset.empty() || hasDocumentChanges(*doc))
              if (auto loaded = buildDocument(*doc); !loaded) return reportError(loaded.error());
            std::cout << "Orogen " << kVersion << " - procedural terrain editor.\n"
                      << "This build has no interactive editor (configured without the renderer or the UI); see "
                         "orogen --help for the command line.\n";
            return 1;
          }};
}
#endif

}  // namespace orogen::app
