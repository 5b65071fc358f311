// Swapchain: the window target. Created from a Context made with ContextOptions::createSurface (so the
// device has VK_KHR_swapchain and a queue that presents to that surface). Colour format B8G8R8A8_UNORM or
// R8G8B8A8_UNORM (no sRGB curve, so the window shows exactly what offscreen renders and screenshots hold),
// plus one depth image; two frames in flight.
//
// Loop:
//   Swapchain::Frame f;
//   if (!sc.beginFrame(f)) { sc.recreate(framebufferSize()); continue; }  // out of date, or 0x0 (minimised)
//   renderer.record(f.cmd, f.target, view);           // and/or your own render pass (ImGui) on f.target
//   if (!sc.endFrame(f)) sc.recreate(framebufferSize());                // resized / suboptimal
// f.target.clearPass / loadPass end in PRESENT_SRC_KHR, so several passes may follow each other in a frame
// (e.g. the 3D view with clearPass, then ImGui with loadPass). ImGui_ImplVulkan_Init can take renderPass().
//
// Threads: the render thread only. recreate() waits for the queue to go idle.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <vector>

#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"

namespace orogen::render {

class Context;

class Swapchain {
 public:
  static constexpr int kFramesInFlight = 2;

  // `extent`: the window's framebuffer size in pixels (may be 0x0 while minimised).
  Swapchain(const Context& ctx, VkExtent2D extent, bool vsync = true);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  struct Frame {
    std::uint32_t imageIndex = 0;
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // begun (ONE_TIME_SUBMIT); record into it
    TargetPass target;                     // this image's framebuffer
  };

  // Waits for the oldest frame in flight, acquires an image, begins its command buffer. Returns false (and
  // begins nothing) when the swapchain is out of date or has a zero extent: call recreate().
  bool beginFrame(Frame& frame);
  // Ends the command buffer, submits it and presents. Returns false when the swapchain should be recreated.
  bool endFrame(const Frame& frame);
  // Rebuilds for a new framebuffer size (or vsync choice). Waits for the queue to go idle.
  void recreate(VkExtent2D extent);
  void recreate(VkExtent2D extent, bool vsync);

  VkExtent2D extent() const { return extent_; }
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }  // false while minimised (0x0)
  VkFormat colorFormat() const { return format_; }
  VkFormat depthFormat() const;
  VkRenderPass renderPass() const { return clearPass_; }  // clears colour+depth, ends in PRESENT_SRC_KHR
  VkRenderPass loadRenderPass() const { return loadPass_; }
  std::uint32_t imageCount() const { return std::uint32_t(images_.size()); }
  bool vsync() const { return vsync_; }

 private:
  void create(VkExtent2D extent);
  void destroySwapchain();

  const Context& ctx_;
  bool vsync_ = true;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkRenderPass clearPass_ = VK_NULL_HANDLE, loadPass_ = VK_NULL_HANDLE;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkSemaphore> renderDone_;  // one per image
  GpuImage depth_;
  struct Slot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;
  };
  std::array<Slot, kFramesInFlight> slots_{};
  int slot_ = 0;
};

}  // namespace orogen::render
