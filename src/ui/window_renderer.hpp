// WindowRenderer: the editor window's frames on a render::Swapchain (one frame in flight) and the ImGui
// Vulkan backend.
//
// Frame: beginFrame() waits for the previous frame, acquires a swapchain image and opens a command buffer
// (the caller records its offscreen 3D passes into it); endFrame() clears the swapchain image, blits the
// cached 3D view image into the viewport rectangle (ImGui 1.86's Vulkan backend cannot sample user
// textures, so the viewport window is transparent and the picture goes underneath), draws ImGui on top
// (Swapchain::overlayRenderPass), submits and presents. Out-of-date, suboptimal or resized swapchains are
// recreated at the next beginFrame(); a minimised window (0x0) skips frames. Swapchain images without
// TRANSFER_DST (a surface that forbids it): the UI is drawn on a cleared window without the 3D view, with a
// warning on stderr.
//
// Everything Vulkan-generic (swapchain, render passes, readback) is render::Swapchain's; this file is editor
// glue only.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "render/context.hpp"
#include "render/gpu_resources.hpp"
#include "render/headless.hpp"
#include "render/swapchain.hpp"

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

  VkExtent2D extent() const { return swapchain_.valid() ? swapchain_.extent() : VkExtent2D{0, 0}; }
  // The window's colour format: render the viewport image in it so endFrame() copies instead of blitting.
  VkFormat colorFormat() const { return swapchain_.colorFormat(); }
  void setVsync(bool vsync);
  // Milliseconds beginFrame() waited for the previous frame's GPU work (Info panel).
  double lastGpuMilliseconds() const { return lastGpuMs_; }

 private:
  void recordViewportBlit(VkCommandBuffer cmd, VkImage target, const ViewportBlit& blit, const float clearColor[3]);

  const render::Context& ctx_;
  Window& window_;
  bool vsync_;
  render::Swapchain swapchain_;
  render::Swapchain::Frame frame_;
  VkExtent2D requested_{0, 0};  // framebuffer size the swapchain was last made for
  VkDescriptorPool imguiPool_ = VK_NULL_HANDLE;
  bool recreate_ = false;
  bool frameOpen_ = false;
  bool imguiReady_ = false;
  double lastGpuMs_ = 0.0;
};

}  // namespace orogen::ui
