#include "render/vk_check.hpp"

namespace orogen::render {

const char* vkResultName(VkResult r) {
  switch (r) {
#define OROGEN_VK_CASE(x) \
  case x:                 \
    return #x;
    OROGEN_VK_CASE(VK_SUCCESS)
    OROGEN_VK_CASE(VK_NOT_READY)
    OROGEN_VK_CASE(VK_TIMEOUT)
    OROGEN_VK_CASE(VK_INCOMPLETE)
    OROGEN_VK_CASE(VK_SUBOPTIMAL_KHR)
    OROGEN_VK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    OROGEN_VK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    OROGEN_VK_CASE(VK_ERROR_INITIALIZATION_FAILED)
    OROGEN_VK_CASE(VK_ERROR_DEVICE_LOST)
    OROGEN_VK_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    OROGEN_VK_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    OROGEN_VK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    OROGEN_VK_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    OROGEN_VK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    OROGEN_VK_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    OROGEN_VK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    OROGEN_VK_CASE(VK_ERROR_SURFACE_LOST_KHR)
    OROGEN_VK_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    OROGEN_VK_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef OROGEN_VK_CASE
    default:
      return "VK_ERROR_(unknown)";
  }
}

namespace {
// "src/render/context.cpp" rather than the build machine's absolute path.
std::string shortPath(const char* file) {
  const std::string f = file;
  const std::size_t at = f.rfind("/src/");
  return at == std::string::npos ? f : f.substr(at + 1);
}
}  // namespace

VulkanError::VulkanError(VkResult result, const char* expr, const char* file, int line)
    : std::runtime_error(std::string("Vulkan call failed with ") + vkResultName(result) + ": " + expr + " (" +
                         shortPath(file) + ":" + std::to_string(line) + ")"),
      result_(result) {}

}  // namespace orogen::render
