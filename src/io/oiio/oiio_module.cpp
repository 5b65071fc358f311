// liborogen_oiio.so: the only code that links OpenImageIO (see io/oiio_plugin.hpp for why it is a module).
#include <OpenImageIO/imageio.h>

#include <exception>

#include "io/oiio_plugin.hpp"

namespace {

using orogen::io::OiioImage;

OIIO::TypeDesc typeOf(int sample) {
  switch (sample) {
    case 0: return OIIO::TypeDesc::UINT8;
    case 1: return OIIO::TypeDesc::UINT16;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

std::string lastError(const std::string& own) {
  std::string global = OIIO::geterror();  // also clears OIIO's global error so it is not printed at exit
  return own.empty() ? global : own;
}

bool writeImage(const char* path, const char* format, int w, int h, int channels, int sample, const void* pixels,
                const char* compression, std::string* error) {
  try {
    auto out = OIIO::ImageOutput::create(format);
    if (!out) {
      *error = lastError("");
      return false;
    }
    const OIIO::TypeDesc type = typeOf(sample);
    OIIO::ImageSpec spec(w, h, channels, type);
    if (compression && *compression) spec.attribute("compression", compression);
    if (!out->open(path, spec)) {
      *error = lastError(out->geterror());
      return false;
    }
    const bool ok = out->write_image(type, pixels);
    const bool closed = out->close();
    if (!ok || !closed) {
      *error = lastError(out->geterror());
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

bool readImage(const char* path, int maxSize, OiioImage* img, std::string* error) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      *error = lastError("");
      if (error->empty()) *error = "unknown image format";
      return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.width > maxSize || spec.height > maxSize || spec.depth > 1 ||
        spec.nchannels < 1) {
      *error = "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
               (spec.nchannels < 1 ? " with no channels" : "");
      img->width = spec.width;
      img->height = spec.height;
      in->close();
      return false;
    }
    const auto base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
    img->isFloat = base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::DOUBLE;
    img->width = spec.width;
    img->height = spec.height;
    img->channels = spec.nchannels;
    img->pixels.assign(std::size_t(spec.width) * std::size_t(spec.height), 0.0f);
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, img->pixels.data())) {
      *error = lastError(in->geterror());
      if (error->empty()) *error = "cannot decode";
      return false;
    }
    in->close();
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

const orogen::io::OiioModuleApi kApi = {orogen::io::kOiioModuleVersion, writeImage, readImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const orogen::io::OiioModuleApi* orogen_oiio_module() {
  return &kApi;
}
