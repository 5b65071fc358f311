#include "io/exr_codec.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>

#include "io/file_util.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

// OpenEXR's one global pool of worker threads, made once with a thread per core; each file then uses at most
// the threads its caller allows.
int poolThreads(int wanted) {
  static std::once_flag once;
  static int size = 0;
  std::call_once(once, [] {
    size = std::clamp(int(std::thread::hardware_concurrency()), 1, 64);
    Imf::setGlobalThreadCount(size);
  });
  return std::clamp(wanted, 0, size);
}

// An output stream that remembers a failed write: OpenEXR writes the line-offset table in OutputFile's
// destructor and swallows exceptions there, so a full disk would otherwise go unnoticed.
class FileOut : public Imf::OStream {
 public:
  explicit FileOut(const fs::path& path) : Imf::OStream(path.c_str()), file_(std::fopen(path.c_str(), "wb")) {
    if (!file_) openError_ = std::strerror(errno);
  }
  ~FileOut() override {
    if (file_) std::fclose(file_);
  }
  bool ok() const { return file_ && !failed_; }
  const std::string& openError() const { return openError_; }
  bool close() {
    const bool flushed = file_ && std::fflush(file_) == 0;
    const bool closed = file_ && std::fclose(file_) == 0;
    file_ = nullptr;
    return flushed && closed && !failed_;
  }
  void write(const char c[], int n) override {
    if (std::fwrite(c, 1, std::size_t(n), file_) != std::size_t(n)) {
      failed_ = true;
      throw std::runtime_error("write failed (disk full?)");
    }
  }
  uint64_t tellp() override { return uint64_t(std::ftell(file_)); }
  void seekp(uint64_t pos) override {
    if (std::fseek(file_, long(pos), SEEK_SET) != 0) {
      failed_ = true;
      throw std::runtime_error("seek failed");
    }
  }

 private:
  std::FILE* file_;
  std::string openError_;
  bool failed_ = false;
};

}  // namespace

Status writeExr(const fs::path& path, int width, int height, const float* pixels, int threads) {
  FileOut out(path);
  if (!out.ok()) return Error("cannot create file: " + out.openError()).inFile(path.string());
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = 1;  // as for PNG and TIFF: barely larger, several times faster
    header.lineOrder() = Imf::INCREASING_Y;
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(pixels)), sizeof(float),
                              sizeof(float) * std::size_t(width)));
    Imf::OutputFile file(out, header, poolThreads(threads));
    file.setFrameBuffer(fb);
    file.writePixels(height);
  } catch (const std::exception& e) {
    return Error("cannot write EXR: " + oneLine(e.what())).inFile(path.string());
  }
  if (!out.close()) return Error("cannot write EXR: write failed (disk full?)").inFile(path.string());
  return {};
}

Result<DecodedImage> readExr(const fs::path& path, int maxSize, int threads) {
  DecodedImage img;
  try {
    Imf::InputFile file(path.c_str(), poolThreads(threads));
    const Imf::Header& header = file.header();
    const Imath::Box2i dw = header.dataWindow();
    const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
    img.width = int(std::clamp<long long>(w, 0, 1 << 30));
    img.height = int(std::clamp<long long>(h, 0, 1 << 30));
    if (w < 1 || h < 1 || w > maxSize || h > maxSize) return img;
    const Imf::ChannelList& channels = header.channels();
    const Imf::Channel* channel = nullptr;
    const char* name = nullptr;
    for (const char* want : {"R", "Y"})
      if (const Imf::Channel* c = channels.findChannel(want); c && !channel) {
        channel = c;
        name = want;
      }
    if (!channel && channels.begin() != channels.end()) {
      channel = &channels.begin().channel();
      name = channels.begin().name();
    }
    if (!channel) return Error("cannot read image: the EXR file has no channels").inFile(path.string());
    if (channel->xSampling != 1 || channel->ySampling != 1)
      return Error(std::string("cannot read image: channel ") + name + " is subsampled").inFile(path.string());
    img.isFloat = channel->type != Imf::UINT;
    img.pixels.assign(std::size_t(w) * std::size_t(h), 0.0f);
    Imf::FrameBuffer fb;
    fb.insert(name, Imf::Slice::Make(Imf::FLOAT, img.pixels.data(), dw, sizeof(float), sizeof(float) * std::size_t(w)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const std::exception& e) {
    return Error("cannot read image: " + oneLine(e.what())).inFile(path.string());
  }
  if (!img.isFloat)  // 32-bit unsigned integers as 0..1 of their range, as OpenImageIO gives them
    for (float& v : img.pixels) v = float(double(v) / 4294967295.0);
  return img;
}

}  // namespace orogen::io
