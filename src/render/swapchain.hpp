// Swapchain: the window target. Created from a Context made with ContextOptions::createSurface (so the
// device has VK_KHR_swapchain and a queue that presents to that surface). Colour format B8G8R8A8_UNORM or
// R8G8B8A8_UNORM (no sRGB curve, so the window shows exactly what offscreen renders and screenshots hold),
// plus one depth image; two frames in flight (or one: SwapchainOptions::framesInFlight).
//
// Loop:
//   Swapchain::Frame f;
//   if (!sc.beginFrame(f)) { sc.recreate(framebufferSize()); continue; }  // out of date, or 0x0 (minimised)
//   renderer.record(f.cmd, f.target, view);           // and/or your own render pass (ImGui) on f.target
//   if (!sc.endFrame(f)) sc.recreate(framebufferSize());                // resized / suboptimal
// f.target.clearPass / loadPass end in PRESENT_SRC_KHR, so several passes may follow each other in a frame
// (e.g. the 3D view with clearPass, then ImGui with loadPass). ImGui_ImplVulkan_Init can take renderPass().
//
// Transfers into the window (SwapchainOptions::transfer, e.g. the editor): the images also get TRANSFER_DST
// (and TRANSFER_SRC, which they get whenever the surface allows it), Frame::image is this frame's VkImage:
//   transitionImage(f.cmd, f.image, COLOR, UNDEFINED, TRANSFER_DST_OPTIMAL); clear/blit into it;
//   begin sc.overlayRenderPass() on f.target.framebuffer (colour LOAD from TRANSFER_DST_OPTIMAL, depth not
//   loaded, ends in PRESENT_SRC_KHR), draw the UI; sc.endFrame(f, &rgba) to also read the picture back.
// Check transferDst()/transferSrc(): a surface may not support them (then draw without transfers).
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

struct SwapchainOptions {
  bool vsync = true;      // FIFO; off: MAILBOX, else IMMEDIATE, else FIFO
  bool transfer = false;  // ask for TRANSFER_DST (clears/blits into the images); granted only if supported
  // 1: beginFrame() waits for the previous frame (for callers that reuse per-frame data); at most 2.
  int framesInFlight = 2;
};

class Swapchain {
 public:
  static constexpr int kFramesInFlight = 2;

  // `extent`: the window's framebuffer size in pixels (may be 0x0 while minimised).
  Swapchain(const Context& ctx, VkExtent2D extent, bool vsync = true);
  Swapchain(const Context& ctx, VkExtent2D extent, const SwapchainOptions& options);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  struct Frame {
    std::uint32_t imageIndex = 0;
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // begun (ONE_TIME_SUBMIT); record into it
    TargetPass target;                     // this image's framebuffer
    VkImage image = VK_NULL_HANDLE;        // this image (layout UNDEFINED or PRESENT_SRC_KHR at beginFrame)
    double waitMilliseconds = 0.0;         // how long beginFrame() waited for this slot's previous GPU work
  };

  // Waits for the oldest frame in flight, acquires an image, begins its command buffer. Returns false (and
  // begins nothing) when the swapchain is out of date or has a zero extent: call recreate().
  bool beginFrame(Frame& frame);
  // Ends the command buffer, submits it and presents. Returns false when the swapchain should be recreated.
  bool endFrame(const Frame& frame);
  // The same, and with `rgba` non-null also copies the finished image (after the last pass, in
  // PRESENT_SRC_KHR) to the host: RGBA8 (swizzled from BGRA formats), alpha 255, row-major, top row first,
  // frame.target.extent in size. Waits for the GPU. Needs transferSrc(); without it `rgba` is left empty.
  bool endFrame(const Frame& frame, std::vector<std::uint8_t>* rgba);
  // Rebuilds for a new framebuffer size (or vsync choice). Waits for the queue to go idle.
  void recreate(VkExtent2D extent);
  void recreate(VkExtent2D extent, bool vsync);

  VkExtent2D extent() const { return extent_; }
  bool valid() const { return bool(swapchain_); }  // false while minimised (0x0)
  VkFormat colorFormat() const { return format_; }
  VkFormat depthFormat() const;
  VkRenderPass renderPass() const { return clearPass_.get(); }  // clears colour+depth, ends in PRESENT_SRC_KHR
  VkRenderPass loadRenderPass() const { return loadPass_.get(); }
  // Colour LOAD from TRANSFER_DST_OPTIMAL, depth not loaded, ends in PRESENT_SRC_KHR: a pass after transfers
  // into Frame::image (needs transferDst()). Compatible with renderPass() (ImGui_ImplVulkan_Init can take it).
  VkRenderPass overlayRenderPass() const { return overlayPass_.get(); }
  bool transferDst() const { return (usage_ & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0; }  // of the current images
  bool transferSrc() const { return (usage_ & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0; }
  int framesInFlight() const { return framesInFlight_; }
  std::uint32_t imageCount() const { return std::uint32_t(images_.size()); }
  bool vsync() const { return vsync_; }

 private:
  void create(VkExtent2D extent);
  void destroySwapchain();

  const Context& ctx_;
  bool vsync_ = true;
  bool wantTransfer_ = false;
  int framesInFlight_ = kFramesInFlight;
  VkImageUsageFlags usage_ = 0;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  // Owners, destroyed in reverse order: per-image objects, the swapchain, the depth image, the frame slots,
  // the passes.
  UniqueRenderPass clearPass_, loadPass_, overlayPass_;
  struct Slot {
    UniqueCommandBuffer cmd;
    UniqueFence fence;
    UniqueSemaphore acquired;
  };
  std::array<Slot, kFramesInFlight> slots_{};
  int slot_ = 0;
  GpuImage depth_;
  UniqueSwapchain swapchain_;
  std::vector<VkImage> images_;  // owned by swapchain_
  std::vector<UniqueImageView> views_;
  std::vector<UniqueFramebuffer> framebuffers_;
  std::vector<UniqueSemaphore> renderDone_;  // one per image
};

}  // namespace orogen::render
