// Shared by the window tests (swapchain_smoke, swapchain_transfer_smoke, swapchain_fault_smoke; run under
// xvfb-run): the framebuffer size of a GLFW window, a validated Context that can present to it, and the
// recording of a cleared frame. Header-only, because render_tests does not link GLFW.
#pragma once

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdint>
#include <memory>

#include "core/error.hpp"
#include "render/context.hpp"
#include "render/gpu_resources.hpp"
#include "render/swapchain.hpp"

namespace orogen::render::test {

inline VkExtent2D framebufferSize(GLFWwindow* w) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(w, &fw, &fh);
  return {std::uint32_t(fw), std::uint32_t(fh)};
}

// Validation on, GLFW's instance extensions, a surface for `win`.
inline Result<std::unique_ptr<Context>> windowContext(GLFWwindow* win) {
  ContextOptions o;
  o.validation = true;
  std::uint32_t n = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n);
  for (std::uint32_t i = 0; i < n; ++i) o.instanceExtensions.emplace_back(exts[i]);
  o.createSurface = [win](VkInstance inst, VkSurfaceKHR* s) { return glfwCreateWindowSurface(inst, win, nullptr, s); };
  return Context::create(o);
}

// Records into frame `f` of `sc`: its image cleared to `colour` by transfer, then the (empty) overlay pass.
inline void recordClearedFrame(const Swapchain& sc, const Swapchain::Frame& f, const VkClearColorValue& colour) {
  transitionImage(f.cmd, f.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(f.cmd, f.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
  VkRenderPassBeginInfo rb{};
  rb.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rb.renderPass = sc.overlayRenderPass();
  rb.framebuffer = f.target.framebuffer;
  rb.renderArea = {{0, 0}, f.target.extent};
  vkCmdBeginRenderPass(f.cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdEndRenderPass(f.cmd);
}

}  // namespace orogen::render::test
