// makeExportDocument(): the document an export came from, for its sidecar (export.hpp, orogen verify).
#include <filesystem>

#include "core/evaluator.hpp"
#include "io/export.hpp"
#include "io/project.hpp"

namespace orogen::io {

std::shared_ptr<const ExportDocument> makeExportDocument(const Document& document, const ViewSettings* view,
                                                         std::string generatorVersion) {
  auto d = std::make_shared<ExportDocument>();
  d->projectText = projectToXml(document, view);
  if (auto key = contentKey(document, document.terrain.width, document.terrain.height)) d->contentKey = *key;
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::absolute(
      document.baseDir.empty() ? std::filesystem::path(".") : std::filesystem::path(document.baseDir), ec);
  std::filesystem::path folder = base.lexically_normal();
  if (!folder.has_filename() && folder != folder.root_path())
    folder = folder.parent_path();  // "a/b/" -> "a/b"
  d->baseDir = ec ? document.baseDir : folder.string();
  d->generatorVersion = std::move(generatorVersion);
  d->inputs = exportInputs(document);
  return d;
}

std::vector<ExportDocument::Input> exportInputs(const Document& document) {
  std::vector<ExportDocument::Input> inputs;
  for (const Document::InputFile& f : document.inputFiles())
    inputs.push_back({f.node, f.key, f.path, fileDigest(f.path)});
  return inputs;
}

}  // namespace orogen::io
