// Flags every terrain-producing command takes (`generate`, `render`, `analyze` and the editor, `orogen
// [PROJECT]`), and how they become a Document:
//   [PROJECT.xml | --preset NAME] [--size N|WxH|engine-preset] [--seed N] [--sea-level M|none]
//   [--set NODE.KEY=VALUE]... [--link NODE.KEY=OTHER[:PORT][,MIN,MAX]]... [--threads N]   (the editor: all but --threads)
//
// Usage:
//   auto args = std::make_shared<DocumentArgs>();
//   addDocumentOptions(*cmd, *args);
//   ... in the run callback:
//   auto doc = buildDocument(*args);
//   if (!doc) return reportError(doc.error());
//   printWarnings(*doc);
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/view_settings.hpp"

namespace CLI {
class App;
}

namespace orogen::app {

struct DocumentArgs {
  std::string project;            // positional PROJECT.xml
  std::string preset;             // --preset NAME
  std::string size;               // --size N | WxH | engine preset
  std::string seed;               // --seed N (text: parsed by buildDocument for a clear message)
  std::string seaLevel;           // --sea-level METRES | none
  std::vector<std::string> sets;  // --set NODE.KEY=VALUE, in order
  std::vector<std::string> links;  // --link NODE.KEY=OTHER[:PORT][,MIN,MAX], in order, after the sets
  int threads = 0;                // --threads N (0 = all cores)
};

// Declares the flags above on `cmd`. `args` must outlive the parse (keep it in a shared_ptr). The editor
// passes withThreads = false (its worker threads are its own).
void addDocumentOptions(CLI::App& cmd, DocumentArgs& args, bool withThreads = true);

// True when any of --size, --seed, --sea-level, --set or --link was given (changes to the loaded document).
bool hasDocumentChanges(const DocumentArgs& args);

struct LoadedDocument {
  Document document;
  std::optional<ViewSettings> view;  // from the project file, if it had one
  std::string source;                // "alps.xml" or "preset fbm", for messages
  int threads = 0;                   // validated --threads (0 = all cores)
  std::vector<std::string> warnings; // e.g. a size an engine rejects; print with printWarnings()
};

// Loads the project or preset (the default preset, io::kDefaultPreset, when neither is given), then applies
// --size, --seed, --sea-level and every --set in order, and registers the image loader for the project's folder.
// Errors are one line: usage errors (bad flag values, PROJECT and --preset together) exit 2; an unreadable
// or invalid project file exits 1.
// --threads N: 0 (all cores) to kMaxThreads; one line naming the range otherwise.
Status checkThreads(int threads);
Result<LoadedDocument> buildDocument(const DocumentArgs& args);

// FILE can be written: its folder exists and is writable, and FILE is not a folder. Errors (exit 1) say
// "FLAG FILE: folder DIR does not exist" and the like; checked before any work so a failure is one line.
Status checkWritable(const std::string& flag, const std::string& file);

// "warning: ..." lines on stderr.
void printWarnings(const LoadedDocument& doc);

// --gpu N: the Vulkan device index, on every command that chooses a device (render, the editor).
void addGpuOption(CLI::App& cmd, int& gpu);

}  // namespace orogen::app
