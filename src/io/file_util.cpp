#include "io/file_util.hpp"

#include <algorithm>
#include <fstream>

namespace orogen::io {

Result<std::string> readFileBytes(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error("cannot open: " + ec.message()).inFile(path.string());
  if (size > maxBytes) return Error("file is too large (" + std::to_string(size) + " bytes)").inFile(path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error("cannot open file").inFile(path.string());
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(size));
  if (in.gcount() != std::streamsize(size)) return Error("cannot read file").inFile(path.string());
  return bytes;
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace orogen::io
