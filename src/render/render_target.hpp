// Render targets: a colour + depth framebuffer the TerrainRenderer draws into. Two kinds share one render
// path: OffscreenTarget (headless renders, screenshots, the editor's 3D view image that ImGui samples) and
// Swapchain (swapchain.hpp, a window).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "render/gpu_resources.hpp"
#include "render/vk_handle.hpp"

namespace orogen::render {

class Context;

// What a renderer needs to draw into a target (handles borrowed from the target, which owns them). clearPass clears colour and depth; loadPass keeps both (to
// continue a render split across several submissions/frames). Both are compatible with each other.
struct TargetPass {
  VkRenderPass clearPass = VK_NULL_HANDLE;
  VkRenderPass loadPass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkExtent2D extent{0, 0};
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  // A tile of a larger picture (tiled screenshots): the picture's size and this target's top-left pixel in
  // it; the renderer frames the camera for the picture and draws this part of it (an off-centre projection,
  // tileClip() in camera.hpp). picture 0 x 0: the target is the whole picture.
  VkExtent2D picture{0, 0};
  VkOffset2D tileOffset{0, 0};
};

// A colour+depth render pass. clear: load ops CLEAR from UNDEFINED; else LOAD from `finalLayout` (colour) and
// DEPTH_STENCIL_ATTACHMENT_OPTIMAL (depth). Colour ends in `finalLayout`; depth is stored.
UniqueRenderPass createRenderPass(VkDevice device, VkFormat color, VkFormat depth, bool clear, VkImageLayout finalLayout);

// A colour+depth pass that draws over a colour image other commands wrote first (transfers: a clear, a blit):
// colour LOAD from `colorInitial` (e.g. TRANSFER_DST_OPTIMAL), depth not loaded (DONT_CARE from UNDEFINED, left
// in DEPTH_STENCIL_ATTACHMENT_OPTIMAL), colour ends in `finalLayout`. Compatible with createRenderPass()'s
// passes for the same formats (same framebuffers); needs no clear values.
UniqueRenderPass createOverlayRenderPass(VkDevice device, VkFormat color, VkFormat depth, VkImageLayout colorInitial,
                                         VkImageLayout finalLayout);

// A framebuffer with a colour and a depth view.
UniqueFramebuffer createFramebuffer(VkDevice device, VkRenderPass pass, VkImageView color, VkImageView depth,
                                    VkExtent2D extent, const char* what);

// Records a copy of a whole single-mip colour image (4 bytes per pixel) into `buffer` (host-visible,
// >= width*height*4 bytes): `layout` -> TRANSFER_SRC_OPTIMAL, copy, back to `layout`, then a transfer -> host
// barrier on the buffer. Read the buffer after the command buffer's fence.
void recordColorReadback(VkCommandBuffer cmd, VkImage image, VkImageLayout layout, VkExtent2D extent, VkBuffer buffer);

// Host copy of read-back pixels (`src`: width*height*4 bytes of an 8-bit RGBA or BGRA `format`) as RGBA8,
// alpha 255 when `opaque` (swapchain images may leave alpha undefined).
std::vector<std::uint8_t> toRgba(const void* src, VkExtent2D extent, VkFormat format, bool opaque);

// An offscreen colour (R8G8B8A8_UNORM, or B8G8R8A8_UNORM to match a window's swapchain so the picture can be
// copied into it without a blit) + depth image pair. After each pass the colour image is in
// SHADER_READ_ONLY_OPTIMAL: sample it, copy it, or read it back.
class OffscreenTarget {
 public:
  OffscreenTarget(const Context& ctx, std::uint32_t width, std::uint32_t height,
                  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM);
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  const TargetPass& target() const { return pass_; }
  std::uint32_t width() const { return pass_.extent.width; }
  std::uint32_t height() const { return pass_.extent.height; }
  const GpuImage& colorImage() const { return color_; }  // layout SHADER_READ_ONLY_OPTIMAL between passes
  // Must have been rendered at least once (clearPass) before being read back or sampled.
  // Copies the colour image to the host: RGBA8 (BGRA images are swizzled), row-major, top row first. Waits
  // for the GPU.
  std::vector<std::uint8_t> readback() const;

 private:
  const Context& ctx_;
  GpuImage color_, depth_;
  UniqueRenderPass clearPass_, loadPass_;
  UniqueFramebuffer framebuffer_;  // destroyed first, then the passes, then the images
  TargetPass pass_;                // borrowed copies of the handles above
};

}  // namespace orogen::render
