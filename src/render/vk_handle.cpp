#include "render/vk_handle.hpp"

#include <cstdlib>
#include <mutex>
#include <string>

namespace orogen::render {

namespace detail {
void destroyDebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger) {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, messenger, nullptr);
}
}  // namespace detail

namespace faultinject {
namespace {

struct Plan {
  std::mutex mutex;
  bool initialised = false;
  int failAt = 0;        // 1-based creation index to fail; 0: none
  std::string failName;  // or: the first creation whose name contains this
  int count = 0;
  bool fired = false;
};

// The one place the environment is read: OROGEN_TEST_FAIL_AT=N or =NAME.
Plan& plan() {
  static Plan p;
  return p;
}

void initLocked(Plan& p) {
  if (p.initialised) return;
  p.initialised = true;
  const char* env = std::getenv("OROGEN_TEST_FAIL_AT");
  if (!env || !*env) return;
  char* end = nullptr;
  const long n = std::strtol(env, &end, 10);
  if (*end == '\0' && n > 0) p.failAt = int(n);
  else p.failName = env;
}

}  // namespace

void failAt(int n) {
  Plan& p = plan();
  std::lock_guard lock(p.mutex);
  p.initialised = true;
  p.failAt = n > 0 ? n : 0;
  p.failName.clear();
  p.count = 0;
  p.fired = false;
}

void failAtName(const std::string& name) {
  Plan& p = plan();
  std::lock_guard lock(p.mutex);
  p.initialised = true;
  p.failAt = 0;
  p.failName = name;
  p.count = 0;
  p.fired = false;
}

int creations() {
  Plan& p = plan();
  std::lock_guard lock(p.mutex);
  return p.count;
}

bool fired() {
  Plan& p = plan();
  std::lock_guard lock(p.mutex);
  return p.fired;
}

VkResult next(const char* what, VkResult injected) {
  Plan& p = plan();
  std::lock_guard lock(p.mutex);
  initLocked(p);
  ++p.count;
  if (p.fired) return VK_SUCCESS;
  const bool hit = (p.failAt > 0 && p.count == p.failAt) ||
                   (!p.failName.empty() && std::string(what).find(p.failName) != std::string::npos);
  if (!hit) return VK_SUCCESS;
  p.fired = true;
  return injected;
}

}  // namespace faultinject

void throwCreateFailed(VkResult r, const char* what, const std::source_location& loc) {
  throw VulkanError(r, what, loc.file_name(), int(loc.line()));
}

UniqueCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool, const char* what,
                                          std::source_location loc) {
  VkCommandBufferAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  ai.commandPool = pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  return createHandle<UniqueCommandBuffer>(
      detail::CommandPoolRef{device, pool}, what,
      [&](VkCommandBuffer* out) { return vkAllocateCommandBuffers(device, &ai, out); }, VK_ERROR_OUT_OF_DEVICE_MEMORY,
      loc);
}

}  // namespace orogen::render
