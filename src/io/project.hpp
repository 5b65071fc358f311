// Project files: the whole Document (plus, when saved from the editor, its ViewSettings) as XML.
// The format is described in docs/file-format.md. Writing is canonical (fixed element and attribute order,
// every parameter on its own line, shortest round-tripping numbers), so load -> save of a saved file gives
// the same bytes and a one-slider change is a one-line diff.
//
// Errors are "FILE:LINE: message" and a failed load returns no Document at all (nothing partial).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/view_settings.hpp"

namespace orogen::io {

// The newest version this build reads and writes (1: no ports; 2: an empty input is the enabled node above;
// 3: links are explicit (empty: none) and nodes have canvas positions; 4: the terrain is an explicit
// <output> element (before: the last node), and named outputs). Older files read as before, bit for bit.
inline constexpr int kProjectFormatVersion = 4;

struct Project {
  Document document;
  std::optional<ViewSettings> view;  // present when the file has a <view> element
};

// Parses project XML. `fileName` is used in error messages only.
Result<Project> parseProject(std::string_view xml, const std::string& fileName);
// Reads and parses a file (at most 64 MiB).
Result<Project> loadProject(const std::filesystem::path& path);

// Canonical XML text of a document (and view settings when `view` is non-null).
std::string projectToXml(const Document& document, const ViewSettings* view = nullptr);
// Saves atomically (temporary file in the same folder, fsync, rename) and keeps the previous file as
// PATH.bak. A failed save leaves PATH untouched. Validates the document first.
Status saveProject(const std::filesystem::path& path, const Document& document,
                   const ViewSettings* view = nullptr);

}  // namespace orogen::io
