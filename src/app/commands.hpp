// Subcommands of the orogen CLI. Each lives in its own cmd_*.cpp: add<Name>Command() declares its options on
// the root CLI11 app and returns the function that runs it once parsing succeeded.
//
// Conventions for every command: return 0 ok, 1 runtime error, 2 bad usage; report user errors with
// reportError() (one line on stderr); progress goes to stderr, machine-readable output (--stats) to stdout.
#pragma once

#include <functional>

#include "core/error.hpp"

namespace CLI {
class App;
}

namespace orogen::app {

struct Subcommand {
  CLI::App* app = nullptr;   // the CLI11 subcommand (nullptr for the root/editor command)
  std::function<int()> run;  // called after a successful parse
};

Subcommand addGenerateCommand(CLI::App& root);  // cmd_generate.cpp
Subcommand addRenderCommand(CLI::App& root);    // cmd_render.cpp
Subcommand addAnalyzeCommand(CLI::App& root);   // cmd_analyze.cpp
Subcommand addCompareCommand(CLI::App& root);   // cmd_compare.cpp
Subcommand addVerifyCommand(CLI::App& root);    // cmd_verify.cpp
Subcommand addStitchCommand(CLI::App& root);    // cmd_stitch.cpp: GeoTIFF tiles -> VRT or one GeoTIFF
Subcommand addPlanCommand(CLI::App& root);      // cmd_plan.cpp
Subcommand addEditorCommand(CLI::App& root);    // cmd_editor.cpp: `orogen [PROJECT]`, the default

// Prints "error: <describe()>" on stderr and returns the error's exit code.
int reportError(const Error& e);

}  // namespace orogen::app
