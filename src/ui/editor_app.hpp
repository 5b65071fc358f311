// The editor's main loop: `orogen [PROJECT]` (src/app/cmd_editor.cpp parses the flags).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/document.hpp"

namespace orogen::ui {

struct EditorLaunch {
  std::string project;         // project file to open; empty: the default preset (or `preset`)
  std::string preset;          // built-in preset to start from instead of a file
  // The project (or preset) with the command line's --size, --seed, --sea-level and --set applied
  // (app/document_args.hpp): applied over it as one undoable edit, so the editor opens it modified.
  std::optional<Document> document;
  int frames = 0;              // > 0: run this many frames (after the terrain is on screen), then exit
  std::string screenshot;      // with frames: save the whole window here before exiting
  std::vector<std::string> edits;  // NODE.KEY=VALUE applied as commands once the first terrain is shown
  // NODE.KEY=FROM:TO:FRAMES: a simulated slider drag (one merged edit per frame, previews while it lasts,
  // then release) once the first terrain is shown, before `edits`.
  std::string drag;
  // With frames: once the edits are shown, export the heightmap here as File > Export does (on the worker,
  // the frames go on meanwhile); the run ends when the file is written.
  std::string exportPath;
  std::string show;            // NODE or NODE:PORT shown in the viewport instead of the final terrain
  bool validation = false;     // Vulkan validation layer (also OROGEN_VALIDATION=1)
  int gpu = -1;                // Vulkan device index (--gpu); -1: $OROGEN_GPU or automatic
  int width = 0, height = 0;   // window size override (else the remembered one, default 1600x900)
};

// Runs the editor; returns the process exit code. Without a display it prints one line and returns 1.
int runEditor(const EditorLaunch& launch);

}  // namespace orogen::ui
