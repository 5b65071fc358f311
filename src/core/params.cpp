#include "core/params.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace orogen {
namespace {

std::string formatNumber(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  assert(ec == std::errc());
  return std::string(buf, end);
}

std::string knownKeys(std::span<const ParamSpec> schema) {
  std::string known;
  for (const auto& s : schema) {
    if (!known.empty()) known += ", ";
    known += s.key;
  }
  return known;
}

// A read of a key the schema lacks is a programmer error (a typo in a node's code), in every build: the
// index would be -1.
[[noreturn]] void throwUnknownKey(const char* function, std::span<const ParamSpec> schema, std::string_view key) {
  throw std::logic_error(std::string("ParamSet::") + function + ": unknown parameter '" + std::string(key) +
                         "' (known: " + knownKeys(schema) + ")");
}

}  // namespace

std::string_view paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Int: return "int";
    case ParamType::Float: return "float";
    case ParamType::Bool: return "bool";
    case ParamType::Enum: return "enum";
    case ParamType::Text: return "text";
  }
  return "?";
}

std::string ParamSpec::allowedRange() const {
  switch (type) {
    case ParamType::Bool: return "true or false";
    case ParamType::Text: return "any text";
    case ParamType::Enum: {
      std::string s = "one of: ";
      for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i) s += ", ";
        s += choices[i];
      }
      return s;
    }
    case ParamType::Int: return "an integer between " + formatNumber(min) + " and " + formatNumber(max);
    case ParamType::Float: return "between " + formatNumber(min) + " and " + formatNumber(max);
  }
  return {};
}

ParamSpec floatParam(std::string_view key, std::string_view label, double min, double max, double def,
                     std::string_view unit, std::string_view help) {
  return ParamSpec{key, label, ParamType::Float, min, max, def, unit, help, {}, false};
}

ParamSpec intParam(std::string_view key, std::string_view label, int min, int max, int def,
                   std::string_view help) {
  return ParamSpec{key, label, ParamType::Int, double(min), double(max), double(def), "", help, {}, false};
}

ParamSpec seedParam(std::string_view key, std::string_view label) {
  return ParamSpec{key,   label, ParamType::Int,
                   0.0,   4294967295.0,
                   0.0,   "",
                   "Random seed; mixed with the document's global seed", {}, true};
}

ParamSpec boolParam(std::string_view key, std::string_view label, bool def, std::string_view help) {
  return ParamSpec{key, label, ParamType::Bool, 0.0, 1.0, def ? 1.0 : 0.0, "", help, {}, false};
}

ParamSpec enumParam(std::string_view key, std::string_view label, std::vector<std::string_view> choices,
                    int def, std::string_view help) {
  const double max = double(choices.size()) - 1.0;
  return ParamSpec{key, label, ParamType::Enum, 0.0, max, double(def), "", help, std::move(choices), false};
}

ParamSpec textParam(std::string_view key, std::string_view label, std::string_view help) {
  return ParamSpec{key, label, ParamType::Text, 0.0, 0.0, 0.0, "", help, {}, false};
}

ParamSpec fileParam(std::string_view key, std::string_view label, std::string_view help) {
  ParamSpec s = textParam(key, label, help);
  s.isFile = true;
  return s;
}

Status validateParam(const ParamSpec& spec, double value) {
  if (spec.type == ParamType::Text) return {};
  const auto bad = [&](std::string what) {
    return Error::usage(what + ": must be " + spec.allowedRange()).forParameter(std::string(spec.key));
  };
  if (!std::isfinite(value)) return bad("value " + formatNumber(value) + " is not a finite number");
  if (spec.type != ParamType::Float && value != std::floor(value))
    return bad("value " + formatNumber(value) + " is not a whole number");
  if (value < spec.min || value > spec.max) return bad("value " + formatNumber(value) + " is out of range");
  return {};
}

Result<double> parseParamValue(const ParamSpec& spec, std::string_view text) {
  const auto bad = [&]() -> Result<double> {
    return Error::usage("value '" + std::string(text) + "' is not valid: must be " + spec.allowedRange())
        .forParameter(std::string(spec.key));
  };
  if (spec.type == ParamType::Bool) {
    if (text == "true" || text == "1" || text == "on" || text == "yes") return 1.0;
    if (text == "false" || text == "0" || text == "off" || text == "no") return 0.0;
    return bad();
  }
  if (spec.type == ParamType::Enum) {
    for (std::size_t i = 0; i < spec.choices.size(); ++i)
      if (spec.choices[i] == text) return double(i);
  }
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last) return bad();
  OROGEN_TRY(validateParam(spec, v));
  return v;
}

std::string formatParamValue(const ParamSpec& spec, double value) {
  switch (spec.type) {
    case ParamType::Bool: return value != 0.0 ? "true" : "false";
    case ParamType::Enum: {
      const auto i = std::size_t(value);
      return i < spec.choices.size() ? std::string(spec.choices[i]) : formatNumber(value);
    }
    case ParamType::Int:
    case ParamType::Float:
    case ParamType::Text: return formatNumber(value);
  }
  return formatNumber(value);
}

namespace {
Error unknownKey(std::span<const ParamSpec> schema, std::string_view key);
}  // namespace

ParamSet::ParamSet(std::span<const ParamSpec> schema) : schema_(schema) {
  values_.reserve(schema.size());
  for (const auto& spec : schema) values_.push_back(spec.defaultValue);
  texts_.resize(schema.size());
}

const std::string& ParamSet::getText(std::string_view key) const {
  const int i = indexOf(key);
  if (i < 0) throwUnknownKey("getText", schema_, key);
  return texts_[std::size_t(i)];
}

Status ParamSet::setText(std::string_view key, std::string text) {
  const int i = indexOf(key);
  if (i < 0) return unknownKey(schema_, key);
  if (schema_[std::size_t(i)].type != ParamType::Text)
    return setFromText(key, text);
  texts_[std::size_t(i)] = std::move(text);
  return {};
}

std::string ParamSet::format(std::size_t index) const {
  if (index >= schema_.size())
    throw std::logic_error("ParamSet::format: parameter index " + std::to_string(index) + " is not below " +
                           std::to_string(schema_.size()) + " (known: " + knownKeys(schema_) + ")");
  if (schema_[index].type == ParamType::Text) return texts_[index];
  return formatParamValue(schema_[index], values_[index]);
}

std::string ParamSet::format(std::string_view key) const {
  const int i = indexOf(key);
  if (i < 0) throwUnknownKey("format", schema_, key);
  return format(std::size_t(i));
}

int ParamSet::indexOf(std::string_view key) const {
  for (std::size_t i = 0; i < schema_.size(); ++i)
    if (schema_[i].key == key) return int(i);
  return -1;
}

const ParamSpec* ParamSet::spec(std::string_view key) const {
  const int i = indexOf(key);
  return i < 0 ? nullptr : &schema_[std::size_t(i)];
}

double ParamSet::get(std::string_view key) const {
  const int i = indexOf(key);
  if (i < 0) throwUnknownKey("get", schema_, key);
  return values_[std::size_t(i)];
}

namespace {
Error unknownKey(std::span<const ParamSpec> schema, std::string_view key) {
  return Error::usage("unknown parameter (known: " + knownKeys(schema) + ")").forParameter(std::string(key));
}
}  // namespace

Status ParamSet::set(std::string_view key, double value) {
  const int i = indexOf(key);
  if (i < 0) return unknownKey(schema_, key);
  OROGEN_TRY(validateParam(schema_[std::size_t(i)], value));
  values_[std::size_t(i)] = value;
  return {};
}

Status ParamSet::setFromText(std::string_view key, std::string_view text) {
  const int i = indexOf(key);
  if (i < 0) return unknownKey(schema_, key);
  if (schema_[std::size_t(i)].type == ParamType::Text) {
    texts_[std::size_t(i)] = std::string(text);
    return {};
  }
  auto v = parseParamValue(schema_[std::size_t(i)], text);
  if (!v) return std::move(v).error();
  values_[std::size_t(i)] = *v;
  return {};
}

void ParamSet::resetToDefault(std::string_view key) {
  const int i = indexOf(key);
  if (i < 0) throwUnknownKey("resetToDefault", schema_, key);
  values_[std::size_t(i)] = schema_[std::size_t(i)].defaultValue;
}

const ParamDriver* ParamSet::driver(std::size_t index) const {
  return index < drivers_.size() && !drivers_[index].empty() ? &drivers_[index] : nullptr;
}

const ParamDriver* ParamSet::driver(std::string_view key) const {
  const int i = indexOf(key);
  return i < 0 ? nullptr : driver(std::size_t(i));
}

bool ParamSet::hasDrivers() const {
  for (const ParamDriver& d : drivers_)
    if (!d.empty()) return true;
  return false;
}

Status ParamSet::checkDrivable(std::string_view key) const {
  const int i = indexOf(key);
  if (i < 0) return Error::usage("unknown parameter '" + std::string(key) + "' (known: " + knownKeys(schema_) + ")");
  if (schema_[std::size_t(i)].perSample) return {};
  std::string perSample;
  for (const ParamSpec& s : schema_)
    if (s.perSample) perSample += (perSample.empty() ? "" : ", ") + std::string(s.key);
  const std::string which = perSample.empty() ? "none of this node's parameters can be" : "these can: " + perSample;
  return Error::usage("parameter '" + std::string(key) + "' cannot be driven by a map (" + which + ")");
}

Status ParamSet::checkDriverRange(std::string_view key, double min, double max) const {
  const ParamSpec& spec = *this->spec(key);  // checkDrivable() first
  for (double v : {min, max})
    if (!std::isfinite(v) || v < spec.min || v > spec.max)
      return Error::usage("parameter '" + std::string(key) + "': map range " + formatNumber(min) + ".." +
                          formatNumber(max) + " must lie " + spec.allowedRange());
  return {};
}

Status ParamSet::setDriver(std::string_view key, ParamDriver d) {
  OROGEN_TRY(checkDrivable(key));
  if (!d.empty()) OROGEN_TRY(checkDriverRange(key, d.min, d.max));
  const int i = indexOf(key);
  if (drivers_.size() < values_.size()) drivers_.resize(values_.size());
  drivers_[std::size_t(i)] = std::move(d);
  if (!hasDrivers()) drivers_.clear();  // so a set without drivers compares equal to a fresh one
  return {};
}

}  // namespace orogen
