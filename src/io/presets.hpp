// Built-in example terrains (assets/presets/NAME.xml).
//
// loadPreset("fbm") reads NAME.xml from the first folder that has it:
//   1. $OROGEN_PRESET_DIR (if set),
//   2. the installed tree: <folder of the executable>/../share/orogen/presets,
//   3. the source tree this binary was built from (assets/presets),
// and otherwise uses the copy compiled into the binary, so the binary also works alone.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/project.hpp"

namespace orogen::io {

// The preset the editor opens and `orogen render` draws when given nothing else.
inline constexpr std::string_view kDefaultPreset = "alpine";

// Names of every preset (built-in ones plus any extra NAME.xml found in the preset folders), sorted.
std::vector<std::string> presetNames();

// Loads a preset by name. Unknown names give a usage error listing the known ones.
Result<Project> loadPreset(std::string_view name);

// The XML text compiled into the binary for a preset, or empty if there is none (for tests).
std::string_view embeddedPresetXml(std::string_view name);

namespace detail {
struct EmbeddedPreset {
  const char* name;
  const char* xml;
};
std::span<const EmbeddedPreset> embeddedPresets();  // generated at build time (embed_presets.cmake)
}  // namespace detail

}  // namespace orogen::io
