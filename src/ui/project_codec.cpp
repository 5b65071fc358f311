#include "ui/project_codec.hpp"

#include "io/project.hpp"

namespace orogen::ui {

namespace {
Result<ProjectData> convert(Result<io::Project> p) {
  if (!p) return std::move(p).error();
  return ProjectData{std::move(p->document), p->view};
}
}  // namespace

ProjectCodec projectCodecFromIo() {
  ProjectCodec c;
  c.load = [](const std::filesystem::path& path) { return convert(io::loadProject(path)); };
  c.parse = [](const std::string& text, const std::string& name) { return convert(io::parseProject(text, name)); };
  c.toText = [](const Document& d, const ViewSettings* v) { return io::projectToXml(d, v); };
  c.save = [](const std::filesystem::path& path, const Document& d, const ViewSettings* v) {
    return io::saveProject(path, d, v);
  };
  return c;
}

}  // namespace orogen::ui
