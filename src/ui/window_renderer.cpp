#include "ui/window_renderer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/vk_check.hpp"
#include "ui/platform.hpp"

namespace orogen::ui {

namespace {

void checkImGuiVk(VkResult r) {
  if (r != VK_SUCCESS) throw render::VulkanError(r, "ImGui Vulkan backend", __FILE__, __LINE__);
}

VkExtent2D framebufferExtent(const Window& window) {
  int w = 0, h = 0;
  window.framebufferSize(w, h);
  return {std::uint32_t(std::max(w, 0)), std::uint32_t(std::max(h, 0))};
}

bool operator!=(VkExtent2D a, VkExtent2D b) { return a.width != b.width || a.height != b.height; }

render::SwapchainOptions swapchainOptions(bool vsync) {
  render::SwapchainOptions o;
  o.vsync = vsync;
  o.transfer = true;     // the viewport blit and the clear go straight into the swapchain image
  o.framesInFlight = 1;  // beginFrame() returning means the previous frame is done (latency, screenshots)
  return o;
}

}  // namespace

WindowRenderer::WindowRenderer(const render::Context& ctx, Window& window, bool vsync)
    : ctx_(ctx),
      window_(window),
      vsync_(vsync),
      swapchain_(ctx, framebufferExtent(window), swapchainOptions(vsync)),
      requested_(framebufferExtent(window)) {
  if (!swapchain_.valid())
    throw render::VulkanError(VK_ERROR_INITIALIZATION_FAILED, "window has no size", __FILE__, __LINE__);
  if (!swapchain_.transferDst())
    std::fprintf(stderr, "orogen: warning: this window surface cannot take blits (no TRANSFER_DST swapchain "
                         "images): the 3D view is not shown\n");

  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo pi{};
  pi.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pi.maxSets = 16;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(ctx_.device(), &pi, nullptr, &imguiPool_));

  const std::uint32_t images = std::max<std::uint32_t>(2, swapchain_.imageCount());
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physicalDevice();
  info.Device = ctx_.device();
  info.QueueFamily = ctx_.queueFamily();
  info.Queue = ctx_.queue();
  info.DescriptorPool = imguiPool_;
  info.Subpass = 0;
  info.MinImageCount = images;
  info.ImageCount = images;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  // All of the swapchain's passes are compatible: the pipeline works in whichever endFrame() uses.
  ImGui_ImplVulkan_Init(&info, swapchain_.overlayRenderPass());
  imguiReady_ = true;
  ctx_.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

WindowRenderer::~WindowRenderer() {
  ctx_.waitIdle();
  if (imguiReady_) ImGui_ImplVulkan_Shutdown();
  if (imguiPool_) vkDestroyDescriptorPool(ctx_.device(), imguiPool_, nullptr);
}

void WindowRenderer::setVsync(bool vsync) {
  if (vsync == vsync_) return;
  vsync_ = vsync;
  recreate_ = true;
}

VkCommandBuffer WindowRenderer::beginFrame() {
  lastGpuMs_ = 0.0;
  window_.applyTestResize();
  const VkExtent2D fb = framebufferExtent(window_);
  if (fb.width == 0 || fb.height == 0) return VK_NULL_HANDLE;  // minimised: draw nothing (the caller waits)
  if (recreate_ || !swapchain_.valid() || fb != requested_) {
    const std::uint32_t images = swapchain_.imageCount();
    swapchain_.recreate(fb, vsync_);  // waits for the GPU
    requested_ = fb;
    recreate_ = false;
    if (!swapchain_.valid()) return VK_NULL_HANDLE;
    if (swapchain_.imageCount() != images) ImGui_ImplVulkan_SetMinImageCount(std::max<std::uint32_t>(2, swapchain_.imageCount()));
  }
  if (!swapchain_.beginFrame(frame_)) {  // out of date: recreate next time
    recreate_ = true;
    return VK_NULL_HANDLE;
  }
  lastGpuMs_ = frame_.waitMilliseconds;
  frameOpen_ = true;
  return frame_.cmd;
}

void WindowRenderer::recordViewportBlit(VkCommandBuffer cmd, VkImage image, const ViewportBlit& blit,
                                        const float clearColor[3]) {
  render::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  // Clip the destination to the framebuffer (blits need in-bounds regions).
  const VkExtent2D ext = frame_.target.extent;
  const std::int32_t W = std::int32_t(ext.width), H = std::int32_t(ext.height);
  const std::int32_t x0 = std::clamp(blit.x, 0, W), y0 = std::clamp(blit.y, 0, H);
  const std::int32_t x1 = std::clamp(blit.x + blit.width, 0, W), y1 = std::clamp(blit.y + blit.height, 0, H);
  const bool haveBlit = blit.image && *blit.image && x1 > x0 && y1 > y0 && blit.width > 0 && blit.height > 0;
  // The opaque ImGui panels cover everything but the viewport, which the blit fills: clear only without one
  // (or when asked to), saving a full-window fill per frame on a CPU renderer.
  if (!haveBlit || !blit.coversRest) {
    VkClearColorValue clear{};
    clear.float32[0] = clearColor[0];
    clear.float32[1] = clearColor[1];
    clear.float32[2] = clearColor[2];
    clear.float32[3] = 1.0f;
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
  }
  if (!haveBlit) return;
  const VkImage src = blit.image->handle();
  const double sx = double(blit.image->width()) / double(blit.width);
  const double sy = double(blit.image->height()) / double(blit.height);
  render::transitionImage(cmd, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  if (blit.image->format() == swapchain_.colorFormat() && blit.image->width() == std::uint32_t(blit.width) &&
      blit.image->height() == std::uint32_t(blit.height)) {
    // Same size and format: a plain copy (a memcpy on a CPU renderer; a filtered blit costs a draw).
    VkImageCopy copy{};
    copy.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.srcOffset = {x0 - blit.x, y0 - blit.y, 0};
    copy.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.dstOffset = {x0, y0, 0};
    copy.extent = {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0), 1};
    vkCmdCopyImage(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
  } else {
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[0] = {std::int32_t((x0 - blit.x) * sx), std::int32_t((y0 - blit.y) * sy), 0};
    region.srcOffsets[1] = {std::min(std::int32_t(blit.image->width()), std::int32_t(std::ceil((x1 - blit.x) * sx))),
                            std::min(std::int32_t(blit.image->height()), std::int32_t(std::ceil((y1 - blit.y) * sy))), 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[0] = {x0, y0, 0};
    region.dstOffsets[1] = {x1, y1, 1};
    vkCmdBlitImage(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_LINEAR);
  }
  render::transitionImage(cmd, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

void WindowRenderer::endFrame(ImDrawData* drawData, const ViewportBlit& blit, const float clearColor[3],
                              render::Image* screenshot) {
  if (!frameOpen_) return;
  frameOpen_ = false;
  const VkCommandBuffer cmd = frame_.cmd;
  VkRenderPassBeginInfo rb{};
  rb.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rb.framebuffer = frame_.target.framebuffer;
  rb.renderArea = {{0, 0}, frame_.target.extent};
  VkClearValue clears[2]{};
  if (swapchain_.transferDst()) {
    recordViewportBlit(cmd, frame_.image, blit, clearColor);
    rb.renderPass = swapchain_.overlayRenderPass();  // LOAD from TRANSFER_DST_OPTIMAL, ends in PRESENT_SRC_KHR
  } else {  // no blits into this window: the pass clears, and the 3D view is missing
    clears[0].color = {{clearColor[0], clearColor[1], clearColor[2], 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    rb.renderPass = swapchain_.renderPass();
    rb.clearValueCount = 2;
    rb.pClearValues = clears;
  }
  vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
  if (drawData) ImGui_ImplVulkan_RenderDrawData(drawData, cmd);
  vkCmdEndRenderPass(cmd);

  bool ok = true;
  if (screenshot) {
    ok = swapchain_.endFrame(frame_, &screenshot->rgba);  // waits; empty without TRANSFER_SRC
    const bool have = !screenshot->rgba.empty();
    screenshot->width = have ? frame_.target.extent.width : 0;
    screenshot->height = have ? frame_.target.extent.height : 0;
  } else {
    ok = swapchain_.endFrame(frame_);
  }
  if (!ok) recreate_ = true;  // out of date or suboptimal: recreate at the next beginFrame()
}

}  // namespace orogen::ui
