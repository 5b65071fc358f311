// Device failures: VK_CHECK(expr) throws orogen::render::VulkanError naming the VkResult, file and line.
// Callers at the top (the CLI, the editor loop) catch it and report one line; user errors never go this way.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace orogen::render {

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const char* expr, const char* file, int line);
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

const char* vkResultName(VkResult r);

}  // namespace orogen::render

#define VK_CHECK(expr)                                                              \
  do {                                                                              \
    const VkResult vk_check_result_ = (expr);                                       \
    if (vk_check_result_ != VK_SUCCESS)                                             \
      throw ::orogen::render::VulkanError(vk_check_result_, #expr, __FILE__, __LINE__); \
  } while (0)
