// A ProjectCodec for tests: projects are kept in memory, keyed by path, and "text" is an index into a table.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ui/editor_model.hpp"

namespace orogen::ui::testing {

struct MemoryCodec {
  std::map<std::string, ProjectData> files;
  std::vector<ProjectData> texts;
  bool failSaves = false;

  ProjectCodec codec() {
    ProjectCodec c;
    c.load = [this](const std::filesystem::path& p) -> Result<ProjectData> {
      auto it = files.find(p.string());
      if (it == files.end()) return Error(p.string() + ":1: cannot open");
      return it->second;
    };
    c.parse = [this](const std::string& text, const std::string& name) -> Result<ProjectData> {
      if (!text.starts_with("doc:")) return Error(name + ":1: not a project");
      const std::size_t i = std::stoul(text.substr(4));
      if (i >= texts.size()) return Error(name + ":1: not a project");
      return texts[i];
    };
    c.toText = [this](const Document& d, const ViewSettings* v) {
      texts.push_back({d, v ? std::optional<ViewSettings>(*v) : std::nullopt});
      return "doc:" + std::to_string(texts.size() - 1);
    };
    c.save = [this](const std::filesystem::path& p, const Document& d, const ViewSettings* v) -> Status {
      if (failSaves) return Error(p.string() + ": disk full");
      files[p.string()] = {d, v ? std::optional<ViewSettings>(*v) : std::nullopt};
      return {};
    };
    return c;
  }
};

}  // namespace orogen::ui::testing
