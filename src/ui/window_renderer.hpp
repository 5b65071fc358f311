// WindowRenderer: the editor window's swapchain, one frame in flight, and the ImGui Vulkan backend.
//
// Frame: beginFrame() waits for the previous frame, acquires a swapchain image and opens a command buffer
// (the caller records its offscreen 3D passes into it); endFrame() clears the swapchain image, blits the
// cached 3D view image into the viewport rectangle (ImGui 1.86's Vulkan backend cannot sample user
// textures, so the viewport window is transparent and the picture goes underneath), draws ImGui on top,
// submits and presents. Out-of-date or resized swapchains are recreated; a minimised window (0x0) skips
// frames.
//
// This is editor glue on top of render::Context (render/ has no window target with a transfer-capable
// swapchain yet): it only uses render's public API.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "render/context.hpp"
#include "render/gpu_resources.hpp"
#include "render/headless.hpp"

struct ImDrawData;

namespace orogen::ui {

class Window;

struct ViewportBlit {
  const render::GpuImage* image = nullptr;  // colour image in SHADER_READ_ONLY_OPTIMAL (OffscreenTarget)
  std::int32_t x = 0, y = 0, width = 0, height = 0;  // destination rectangle in framebuffer pixels
  bool coversRest = false;  // the UI draws opaque panels over everything outside the rectangle (no clear)
};

class WindowRenderer {
 public:
  WindowRenderer(const render::Context& ctx, Window& window, bool vsync);
  ~WindowRenderer();
  WindowRenderer(const WindowRenderer&) = delete;
  WindowRenderer& operator=(const WindowRenderer&) = delete;

  // Null when no frame can be drawn now (minimised, swapchain being recreated): skip this frame.
  VkCommandBuffer beginFrame();
  // Finishes the frame begun by beginFrame(). With `screenshot`, waits and copies the presented picture
  // (the whole window, UI included) into it.
  void endFrame(ImDrawData* drawData, const ViewportBlit& blit, const float clearColor[3],
                render::Image* screenshot = nullptr);

  VkExtent2D extent() const { return extent_; }
  void setVsync(bool vsync);
  // Milliseconds beginFrame() waited for the previous frame's GPU work (Info panel).
  double lastGpuMilliseconds() const { return lastGpuMs_; }

 private:
  void createSwapchain();
  void destroySwapchain();

  const render::Context& ctx_;
  Window& window_;
  bool vsync_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> renderDone_;  // one per swapchain image
  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  std::uint32_t imageIndex_ = 0;
  bool recreate_ = false;
  bool frameOpen_ = false;
  bool imguiReady_ = false;
  double lastGpuMs_ = 0.0;
};

}  // namespace orogen::ui
