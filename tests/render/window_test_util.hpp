// Shared by the window tests (swapchain_smoke, swapchain_transfer_smoke; run under xvfb-run): the
// framebuffer size of a GLFW window and a validated Context that can present to it. Header-only, because
// render_tests does not link GLFW.
#pragma once

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdint>
#include <memory>

#include "core/error.hpp"
#include "render/context.hpp"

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

}  // namespace orogen::render::test
