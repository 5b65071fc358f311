// Parameter schema and values.
//
// Each node type declares its parameters once, as a table of ParamSpec. The editor's sliders, the XML
// reader/writer, `--set node.key=value`, validation and docs/nodes.md are all generated from that table.
// Values are stored as double in schema order (ints, bools and enum indices are exact in a double).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/port_ref.hpp"

namespace orogen {

enum class ParamType { Int, Float, Bool, Enum, Text };  // Text: a string, e.g. a file path

std::string_view paramTypeName(ParamType type);

struct ParamSpec {
  std::string_view key;    // stable identifier used in files and on the command line ("octaves")
  std::string_view label;  // shown in the UI ("Octaves")
  ParamType type = ParamType::Float;
  double min = 0.0;        // inclusive; for Enum: 0
  double max = 1.0;        // inclusive; for Enum: choices.size() - 1; for Bool: 1
  double defaultValue = 0.0;
  std::string_view unit;   // "m", "per km", "" ...
  std::string_view help;   // one line, shown as tooltip and in docs/nodes.md
  std::vector<std::string_view> choices;  // Enum only: the names of the values, index == value
  bool isSeed = false;     // the editor shows a dice button
  bool isFile = false;     // Text only: a file the node reads (relative to Document::baseDir)
  // Float only: the type reads it sample by sample (NodeRun::field), so a map may drive it (ParamDriver).
  bool perSample = false;
  // The value a project file that lacks this key means: the behaviour from before the parameter existed, so an
  // old file evaluates as it did (files written since always carry every key). Unset: the default.
  std::optional<double> absentInFile = std::nullopt;

  // "between 1 and 16" / "one of: replace, add, ..." / "true or false"
  std::string allowedRange() const;
};

// Convenience builders for readable schema tables.
ParamSpec floatParam(std::string_view key, std::string_view label, double min, double max, double def,
                     std::string_view unit, std::string_view help);
ParamSpec intParam(std::string_view key, std::string_view label, int min, int max, int def,
                   std::string_view help);
ParamSpec seedParam(std::string_view key = "seed", std::string_view label = "Seed");
ParamSpec boolParam(std::string_view key, std::string_view label, bool def, std::string_view help);
ParamSpec enumParam(std::string_view key, std::string_view label, std::vector<std::string_view> choices,
                    int def, std::string_view help);
// A text parameter (default empty), e.g. a file path. Its numeric value is unused.
ParamSpec textParam(std::string_view key, std::string_view label, std::string_view help);
// A text parameter naming a file the node reads: cache and content keys cover the file's canonical path
// (not how the project spells it), and sidecars record the file's size and hash (Document::inputFiles()).
ParamSpec fileParam(std::string_view key, std::string_view label, std::string_view help);

// Checks one value against its spec: finite, in range, integral for Int/Bool/Enum.
Status validateParam(const ParamSpec& spec, double value);

// Parses text for a parameter: numbers, "true"/"false" for bools, choice names (or indices) for enums.
Result<double> parseParamValue(const ParamSpec& spec, std::string_view text);

// Canonical text for files: shortest decimal that round-trips, "true"/"false", enum choice names.
std::string formatParamValue(const ParamSpec& spec, double value);

// A map driving a per-sample parameter (ParamSpec::perSample): at each sample the value is
// min + (max - min) * clamp(map, 0, 1), clamped to the parameter's allowed range (so it never leaves
// min..max: reach functions rely on it). Unlinked: the parameter's own value.
struct ParamDriver {
  PortRef link;      // NODE or NODE:PORT (a 0..1 mask port, typically)
  double min = 0.0;  // the value where the map is 0
  double max = 1.0;  // ... and where it is 1
  bool empty() const { return link.empty(); }
  bool operator==(const ParamDriver&) const = default;
};

// The values of one node, in schema order. The schema outlives the set (it is static per node type).
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(std::span<const ParamSpec> schema);  // every value at its default

  std::span<const ParamSpec> schema() const { return schema_; }
  std::span<const double> values() const { return values_; }

  // Index of `key` in the schema, or -1.
  int indexOf(std::string_view key) const;
  const ParamSpec* spec(std::string_view key) const;

  // Text of a Text parameter (empty for others).
  std::span<const std::string> texts() const { return texts_; }
  const std::string& getText(std::string_view key) const;
  Status setText(std::string_view key, std::string text);
  // Canonical text of any parameter (formatParamValue, or the string of a Text parameter).
  std::string format(std::string_view key) const;
  std::string format(std::size_t index) const;

  // Typed reads. The key must exist in the schema: an unknown key (a typo in a node's code, a programmer
  // error) throws std::logic_error naming the key and the known keys, in every build. So do getText(),
  // format() and resetToDefault() with an unknown key or index.
  double get(std::string_view key) const;
  float getFloat(std::string_view key) const { return float(get(key)); }
  int getInt(std::string_view key) const { return int(get(key)); }
  bool getBool(std::string_view key) const { return get(key) != 0.0; }

  // Validated writes; errors name the parameter and the allowed range (the caller adds the node).
  Status set(std::string_view key, double value);
  Status setFromText(std::string_view key, std::string_view text);
  void resetToDefault(std::string_view key);

  // The map driving a per-sample parameter, by schema index; null when none (the parameter's own value).
  const ParamDriver* driver(std::size_t index) const;
  const ParamDriver* driver(std::string_view key) const;
  bool hasDrivers() const;
  // Every driver slot by schema index (empty: undriven); writable for relinking (a renamed or removed node).
  std::span<const ParamDriver> drivers() const { return drivers_; }
  std::span<ParamDriver> drivers() { return drivers_; }
  // Drives `key` (a per-sample parameter: others are refused, naming the ones that can) by a map; min and max
  // must lie in the parameter's range. An empty link clears it. Errors name the parameter and the range.
  Status setDriver(std::string_view key, ParamDriver driver);
  // setDriver()'s checks: `key` names a per-sample parameter (else the error names those that are), and
  // min..max lies in its range (call checkDrivable() first).
  Status checkDrivable(std::string_view key) const;
  Status checkDriverRange(std::string_view key, double min, double max) const;

  bool operator==(const ParamSet& other) const {
    return values_ == other.values_ && texts_ == other.texts_ && drivers_ == other.drivers_;
  }

 private:
  std::span<const ParamSpec> schema_;
  std::vector<double> values_;
  std::vector<std::string> texts_;  // parallel to values_; only Text parameters use it
  std::vector<ParamDriver> drivers_;  // parallel to values_ once a driver is set (else empty)
};

}  // namespace orogen
