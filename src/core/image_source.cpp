#include "core/image_source.hpp"

namespace orogen {
namespace {
ImageLoader& loaderSlot() {
  static ImageLoader loader;
  return loader;
}
}  // namespace

void setImageLoader(ImageLoader loader) { loaderSlot() = std::move(loader); }
const ImageLoader& imageLoader() { return loaderSlot(); }

}  // namespace orogen
