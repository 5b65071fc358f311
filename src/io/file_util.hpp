// Small file helpers shared by the io module (internal).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace orogen::io {

// The whole file, or an error naming it. Files over `maxBytes` are rejected.
Result<std::string> readFileBytes(const std::filesystem::path& path, std::uintmax_t maxBytes);

// ".png" for "a/B.PNG"; empty when there is none.
std::string lowerExtension(const std::filesystem::path& path);

// Newlines replaced by spaces, trailing spaces removed (library messages shown as one line).
std::string oneLine(std::string text);

}  // namespace orogen::io
