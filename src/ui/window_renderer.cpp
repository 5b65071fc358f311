#include "ui/window_renderer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include "render/render_target.hpp"
#include "render/vk_check.hpp"
#include "ui/platform.hpp"
#include "ui/x11_present.hpp"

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

// Software devices keep their pictures in host memory: show them through MIT-SHM (see the header).
std::unique_ptr<ShmPresenter> makeShmPresenter(const render::Context& ctx, const Window& window) {
  const char* mode = std::getenv("OROGEN_PRESENT");
  const std::string m = mode ? mode : "";
  if (m == "swapchain" || (m != "shm" && ctx.deviceInfo().type != "cpu")) return nullptr;
  void* display = nullptr;
  unsigned long xwindow = 0;
  std::string why = "not an X11 window";
  std::unique_ptr<ShmPresenter> p;
  if (window.x11Handles(display, xwindow)) p = ShmPresenter::create(display, xwindow, why);
  if (p) std::fprintf(stderr, "orogen: presenting through MIT-SHM (software Vulkan device)\n");
  else std::fprintf(stderr, "orogen: presenting through the Vulkan swapchain (no MIT-SHM present: %s)\n", why.c_str());
  return p;
}

}  // namespace

WindowRenderer::WindowRenderer(const render::Context& ctx, Window& window, bool vsync)
    : ctx_(ctx), window_(window), vsync_(vsync), shm_(makeShmPresenter(ctx, window)), requested_(framebufferExtent(window)) {
  VkRenderPass imguiPass = VK_NULL_HANDLE;
  std::uint32_t images = 2;
  if (shm_) {
    sw_.pass = render::createOverlayRenderPass(ctx_.device(), VK_FORMAT_B8G8R8A8_UNORM, ctx_.deviceInfo().depthFormat,
                                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    sw_.cmd = render::allocateCommandBuffer(ctx_.device(), ctx_.commandPool(), "vkAllocateCommandBuffers (window frame)");
    VkFenceCreateInfo fi{};
    fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    sw_.fence = render::createDeviceHandle<render::UniqueFence>(ctx_.device(), vkCreateFence, fi, "vkCreateFence (window frame)");
    imguiPass = sw_.pass.get();
  } else {
    swapchain_ = std::make_unique<render::Swapchain>(ctx, framebufferExtent(window), swapchainOptions(vsync));
    if (!swapchain_->valid())
      throw render::VulkanError(VK_ERROR_INITIALIZATION_FAILED, "window has no size", __FILE__, __LINE__);
    if (!swapchain_->transferDst())
      std::fprintf(stderr, "orogen: warning: this window surface cannot take blits (no TRANSFER_DST swapchain "
                           "images): the 3D view is not shown\n");
    // All of the swapchain's passes are compatible: the pipeline works in whichever endFrame() uses.
    imguiPass = swapchain_->overlayRenderPass();
    images = std::max<std::uint32_t>(2, swapchain_->imageCount());
  }

  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo pi{};
  pi.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pi.maxSets = 16;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = sizes;
  imguiPool_ = render::createDeviceHandle<render::UniqueDescriptorPool>(ctx_.device(), vkCreateDescriptorPool, pi,
                                                                       "vkCreateDescriptorPool (ImGui)");

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physicalDevice();
  info.Device = ctx_.device();
  info.QueueFamily = ctx_.queueFamily();
  info.Queue = ctx_.queue();
  info.DescriptorPool = imguiPool_.get();
  info.Subpass = 0;
  info.MinImageCount = images;
  info.ImageCount = images;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  if (!ImGui_ImplVulkan_Init(&info, imguiPass))
    throw render::VulkanError(VK_ERROR_INITIALIZATION_FAILED, "ImGui_ImplVulkan_Init", __FILE__, __LINE__);
  imgui_.ready = true;
  ctx_.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  warmUpScaledBlit();
}

void WindowRenderer::warmUpScaledBlit() {
  // A software device compiles its blit shader on the first scaled blit (tens of ms): do one tiny blit now,
  // so the first camera drag or slider preview (half-resolution pictures, scaled up) does not stall.
  const VkFormat f = colorFormat();
  const VkImageUsageFlags use =
      VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;  // (a view)
  // Odd sizes: the compiled variant depends on whether sizes are powers of two, and real ones are not.
  render::GpuImage a(ctx_, 5, 3, f, use), b(ctx_, 9, 7, f, use);
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    render::transitionImage(cmd, a.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    render::transitionImage(cmd, b.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkImageBlit region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {5, 3, 1};
    region.dstOffsets[1] = {9, 7, 1};
    vkCmdBlitImage(cmd, a.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, b.handle(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_LINEAR);
  });
}

WindowRenderer::ImGuiBackend::~ImGuiBackend() {
  if (ready) ImGui_ImplVulkan_Shutdown();
}

WindowRenderer::~WindowRenderer() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy themselves (ImGui backend first)
}

VkExtent2D WindowRenderer::extent() const {
  if (shm_) return sw_.extent;
  return swapchain_->valid() ? swapchain_->extent() : VkExtent2D{0, 0};
}

VkFormat WindowRenderer::colorFormat() const { return shm_ ? VK_FORMAT_B8G8R8A8_UNORM : swapchain_->colorFormat(); }

void WindowRenderer::destroySoftwareTarget() {
  sw_.framebuffer.reset();
  sw_.color = {};
  sw_.depth = {};
  sw_.pixels = {};
  sw_.extent = {0, 0};
}

void WindowRenderer::ensureSoftwareTarget(VkExtent2D extent) {
  if (sw_.framebuffer && !(sw_.extent != extent)) return;
  ctx_.waitIdle();
  destroySoftwareTarget();
  sw_.color = render::GpuImage(ctx_, extent.width, extent.height, VK_FORMAT_B8G8R8A8_UNORM,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                   VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  sw_.depth = render::GpuImage(ctx_, extent.width, extent.height, ctx_.deviceInfo().depthFormat,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  sw_.pixels = render::GpuBuffer(ctx_, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  sw_.framebuffer = render::createFramebuffer(ctx_.device(), sw_.pass.get(), sw_.color.view(), sw_.depth.view(), extent,
                                             "vkCreateFramebuffer (window picture)");
  sw_.extent = extent;
}

void WindowRenderer::setVsync(bool vsync) {
  if (vsync == vsync_ || shm_) {
    vsync_ = vsync;
    return;
  }
  vsync_ = vsync;
  recreate_ = true;
}

VkCommandBuffer WindowRenderer::beginFrame() {
  lastGpuMs_ = 0.0;
  window_.applyTestResize();
  window_.applyTestInput();
  const VkExtent2D fb = framebufferExtent(window_);
  if (fb.width == 0 || fb.height == 0) return VK_NULL_HANDLE;  // minimised: draw nothing (the caller waits)
  if (shm_) {  // endFrame() waited for the previous frame already
    ensureSoftwareTarget(fb);
    VK_CHECK(vkResetCommandBuffer(sw_.cmd.get(), 0));
    VkCommandBufferBeginInfo bi{};
    bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(sw_.cmd.get(), &bi));
    frameOpen_ = true;
    return sw_.cmd.get();
  }
  if (recreate_ || !swapchain_->valid() || fb != requested_) {
    const std::uint32_t images = swapchain_->imageCount();
    swapchain_->recreate(fb, vsync_);  // waits for the GPU
    requested_ = fb;
    recreate_ = false;
    if (!swapchain_->valid()) return VK_NULL_HANDLE;
    if (swapchain_->imageCount() != images) ImGui_ImplVulkan_SetMinImageCount(std::max<std::uint32_t>(2, swapchain_->imageCount()));
  }
  if (!swapchain_->beginFrame(frame_)) {  // out of date: recreate next time
    recreate_ = true;
    return VK_NULL_HANDLE;
  }
  lastGpuMs_ = frame_.waitMilliseconds;
  frameOpen_ = true;
  return frame_.cmd;
}

void WindowRenderer::recordViewportBlit(VkCommandBuffer cmd, VkImage image, VkExtent2D ext, VkFormat format,
                                        const ViewportBlit& blit, const float clearColor[3], const ViewportBlit* second) {
  render::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  // Clip the destination to the framebuffer (blits need in-bounds regions).
  const std::int32_t W = std::int32_t(ext.width), H = std::int32_t(ext.height);
  const auto usable = [&](const ViewportBlit& b) {
    const std::int32_t x0 = std::clamp(b.x, 0, W), y0 = std::clamp(b.y, 0, H);
    const std::int32_t x1 = std::clamp(b.x + b.width, 0, W), y1 = std::clamp(b.y + b.height, 0, H);
    return b.image && *b.image && x1 > x0 && y1 > y0 && b.width > 0 && b.height > 0;
  };
  const bool haveBlit = usable(blit);
  const bool haveSecond = second && usable(*second);
  // The opaque ImGui panels cover everything but the viewport, which the blit fills: clear only without one
  // (or when asked to), saving a full-window fill per frame on a CPU renderer. A second picture (the
  // comparison's right half) must be there too when the first claims to cover the rest.
  if (!haveBlit || !blit.coversRest || (second && !haveSecond)) {
    VkClearColorValue clear{};
    clear.float32[0] = clearColor[0];
    clear.float32[1] = clearColor[1];
    clear.float32[2] = clearColor[2];
    clear.float32[3] = 1.0f;
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
  }
  if (haveBlit) recordCopy(cmd, image, ext, format, blit);
  if (haveSecond) recordCopy(cmd, image, ext, format, *second);
}

void WindowRenderer::recordCopy(VkCommandBuffer cmd, VkImage image, VkExtent2D ext, VkFormat format,
                                const ViewportBlit& blit) {
  const std::int32_t W = std::int32_t(ext.width), H = std::int32_t(ext.height);
  const std::int32_t x0 = std::clamp(blit.x, 0, W), y0 = std::clamp(blit.y, 0, H);
  const std::int32_t x1 = std::clamp(blit.x + blit.width, 0, W), y1 = std::clamp(blit.y + blit.height, 0, H);
  const VkImage src = blit.image->handle();
  const double sx = double(blit.image->width()) / double(blit.width);
  const double sy = double(blit.image->height()) / double(blit.height);
  render::transitionImage(cmd, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  if (blit.image->format() == format && blit.image->width() == std::uint32_t(blit.width) &&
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
                              render::Image* screenshot, const ViewportBlit* second) {
  if (!frameOpen_) return;
  frameOpen_ = false;
  VkRenderPassBeginInfo rb{};
  rb.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  if (shm_) {
    const VkCommandBuffer cmd = sw_.cmd.get();
    recordViewportBlit(cmd, sw_.color.handle(), sw_.extent, VK_FORMAT_B8G8R8A8_UNORM, blit, clearColor, second);
    rb.renderPass = sw_.pass.get();  // LOAD from TRANSFER_DST_OPTIMAL, ends in TRANSFER_SRC_OPTIMAL
    rb.framebuffer = sw_.framebuffer.get();
    rb.renderArea = {{0, 0}, sw_.extent};
    vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
    if (drawData) ImGui_ImplVulkan_RenderDrawData(drawData, cmd);
    vkCmdEndRenderPass(cmd);
    presentSoftware(screenshot);
    return;
  }
  const VkCommandBuffer cmd = frame_.cmd;
  rb.framebuffer = frame_.target.framebuffer;
  rb.renderArea = {{0, 0}, frame_.target.extent};
  VkClearValue clears[2]{};
  if (swapchain_->transferDst()) {
    recordViewportBlit(cmd, frame_.image, frame_.target.extent, swapchain_->colorFormat(), blit, clearColor, second);
    rb.renderPass = swapchain_->overlayRenderPass();  // LOAD from TRANSFER_DST_OPTIMAL, ends in PRESENT_SRC_KHR
  } else {  // no blits into this window: the pass clears, and the 3D view is missing
    clears[0].color = {{clearColor[0], clearColor[1], clearColor[2], 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    rb.renderPass = swapchain_->renderPass();
    rb.clearValueCount = 2;
    rb.pClearValues = clears;
  }
  vkCmdBeginRenderPass(cmd, &rb, VK_SUBPASS_CONTENTS_INLINE);
  if (drawData) ImGui_ImplVulkan_RenderDrawData(drawData, cmd);
  vkCmdEndRenderPass(cmd);

  bool ok = true;
  if (screenshot) {
    ok = swapchain_->endFrame(frame_, &screenshot->rgba);  // waits; empty without TRANSFER_SRC
    const bool have = !screenshot->rgba.empty();
    screenshot->width = have ? frame_.target.extent.width : 0;
    screenshot->height = have ? frame_.target.extent.height : 0;
  } else {
    ok = swapchain_->endFrame(frame_);
  }
  if (!ok) recreate_ = true;  // out of date or suboptimal: recreate at the next beginFrame()
}

void WindowRenderer::presentSoftware(render::Image* screenshot) {
  const VkCommandBuffer cmd = sw_.cmd.get();
  render::recordColorReadback(cmd, sw_.color.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, sw_.extent,
                              sw_.pixels.handle());
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VK_CHECK(vkResetFences(ctx_.device(), 1, sw_.fence.address()));
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, sw_.fence.get()));
  const auto t0 = std::chrono::steady_clock::now();
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, sw_.fence.address(), VK_TRUE, UINT64_MAX));
  lastGpuMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t bytes = std::size_t(sw_.extent.width) * sw_.extent.height * 4;
  const auto* src = static_cast<const std::uint8_t*>(sw_.pixels.mapped());
  if (std::uint8_t* dst = shm_->pixels(sw_.extent.width, sw_.extent.height)) {
    std::memcpy(dst, src, bytes);
    shm_->present();
  }
  if (screenshot) {
    screenshot->width = sw_.extent.width;
    screenshot->height = sw_.extent.height;
    screenshot->rgba = render::toRgba(src, sw_.extent, VK_FORMAT_B8G8R8A8_UNORM, true);
  }
}

}  // namespace orogen::ui
