// The renderer's one error scheme for device failures: VK_CHECK(expr) (and the creation helpers of
// vk_handle.hpp) throw orogen::render::VulkanError naming the call or step, the VkResult, file and line, as one
// line. It becomes an orogen::Error only at the boundary: Context::create() returns Result (it converts its own
// VulkanErrors and never throws); everything else made from a Context throws, and the entry points (the
// `orogen render` command, runEditor) catch it and print "error: ..." (exit 1). User errors never go this way.
// Owners (vk_handle.hpp) make every throw leak-free.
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
