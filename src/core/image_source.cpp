#include "core/image_source.hpp"

namespace orogen {
namespace {
ImageLoader& loaderSlot() {
  static ImageLoader loader;
  return loader;
}
ImageProber& proberSlot() {
  static ImageProber prober;
  return prober;
}
}  // namespace

void setImageLoader(ImageLoader loader) { loaderSlot() = std::move(loader); }
const ImageLoader& imageLoader() { return loaderSlot(); }

void setImageProber(ImageProber prober) { proberSlot() = std::move(prober); }
std::uint64_t imageLoadBytes(const ImageLoadRequest& request) {
  if (!proberSlot() || request.path.empty()) return 0;
  auto bytes = proberSlot()(request);
  return bytes ? *bytes : 0;
}

}  // namespace orogen
