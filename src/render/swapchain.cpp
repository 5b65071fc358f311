#include "render/swapchain.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstring>

#include "render/context.hpp"
#include "render/vk_check.hpp"

namespace orogen::render {

Swapchain::Swapchain(const Context& ctx, VkExtent2D extent, bool vsync)
    : Swapchain(ctx, extent, SwapchainOptions{vsync, false, kFramesInFlight}) {}

Swapchain::Swapchain(const Context& ctx, VkExtent2D extent, const SwapchainOptions& options)
    : ctx_(ctx),
      vsync_(options.vsync),
      wantTransfer_(options.transfer),
      framesInFlight_(std::clamp(options.framesInFlight, 1, kFramesInFlight)) {
  assert(ctx.surface() != VK_NULL_HANDLE && "Swapchain needs a Context created with ContextOptions::createSurface");
  const VkDevice d = ctx.device();
  for (Slot& s : slots_) {
    VkCommandBufferAllocateInfo ai{};
    ai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    ai.commandPool = ctx.commandPool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(d, &ai, &s.cmd));
    VkFenceCreateInfo fi{};
    fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VK_CHECK(vkCreateFence(d, &fi, nullptr, &s.fence));
    VkSemaphoreCreateInfo si{};
    si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VK_CHECK(vkCreateSemaphore(d, &si, nullptr, &s.acquired));
  }
  create(extent);
}

Swapchain::~Swapchain() {
  const VkDevice d = ctx_.device();
  vkDeviceWaitIdle(d);
  destroySwapchain();
  for (Slot& s : slots_) {
    vkFreeCommandBuffers(d, ctx_.commandPool(), 1, &s.cmd);
    vkDestroyFence(d, s.fence, nullptr);
    vkDestroySemaphore(d, s.acquired, nullptr);
  }
  if (clearPass_) vkDestroyRenderPass(d, clearPass_, nullptr);
  if (loadPass_) vkDestroyRenderPass(d, loadPass_, nullptr);
  if (overlayPass_) vkDestroyRenderPass(d, overlayPass_, nullptr);
}

VkFormat Swapchain::depthFormat() const { return ctx_.deviceInfo().depthFormat; }

void Swapchain::destroySwapchain() {
  const VkDevice d = ctx_.device();
  for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(d, f, nullptr);
  for (VkImageView v : views_) vkDestroyImageView(d, v, nullptr);
  for (VkSemaphore s : renderDone_) vkDestroySemaphore(d, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  renderDone_.clear();
  images_.clear();
  depth_.reset();
  usage_ = 0;
  if (swapchain_) vkDestroySwapchainKHR(d, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

void Swapchain::create(VkExtent2D want) {
  const VkPhysicalDevice pd = ctx_.physicalDevice();
  const VkSurfaceKHR surface = ctx_.surface();
  const VkDevice d = ctx_.device();
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(want.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(want.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  extent_ = extent;
  if (extent.width == 0 || extent.height == 0 || want.width == 0 || want.height == 0) {
    extent_ = {0, 0};
    return;  // minimised: no swapchain until recreate() with a real size
  }

  std::uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data());
  VkSurfaceFormatKHR chosen = formats.empty() ? VkSurfaceFormatKHR{VK_FORMAT_B8G8R8A8_UNORM, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR}
                                              : formats.front();
  for (const auto& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  if (format_ != chosen.format) {
    if (clearPass_) vkDestroyRenderPass(d, clearPass_, nullptr);
    if (loadPass_) vkDestroyRenderPass(d, loadPass_, nullptr);
    if (overlayPass_) vkDestroyRenderPass(d, overlayPass_, nullptr);
    format_ = chosen.format;
    clearPass_ = createRenderPass(d, format_, depthFormat(), true, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    loadPass_ = createRenderPass(d, format_, depthFormat(), false, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    overlayPass_ = createOverlayRenderPass(d, format_, depthFormat(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                           VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  }

  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, nullptr);
  std::vector<VkPresentModeKHR> modes(n);
  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, modes.data());
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  if (!vsync_) {
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
        mode = m;
        break;
      }
  }
  std::uint32_t count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface;
  info.minImageCount = count;
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  // TRANSFER_SRC whenever allowed (window screenshots); TRANSFER_DST on request (blits into the window).
  usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  if (wantTransfer_) usage_ |= caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageUsage = usage_;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR))
    info.compositeAlpha = VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  VK_CHECK(vkCreateSwapchainKHR(d, &info, nullptr, &swapchain_));
  vkGetSwapchainImagesKHR(d, swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(d, swapchain_, &n, images_.data());
  depth_ = GpuImage(ctx_, extent.width, extent.height, depthFormat(), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  for (VkImage img : images_) {
    VkImageViewCreateInfo vi{};
    vi.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    vi.image = img;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(d, &vi, nullptr, &view));
    views_.push_back(view);
    VkImageView att[2] = {view, depth_.view()};
    VkFramebufferCreateInfo fb{};
    fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fb.renderPass = clearPass_;
    fb.attachmentCount = 2;
    fb.pAttachments = att;
    fb.width = extent.width;
    fb.height = extent.height;
    fb.layers = 1;
    VkFramebuffer f = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(d, &fb, nullptr, &f));
    framebuffers_.push_back(f);
    VkSemaphoreCreateInfo si{};
    si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore s = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(d, &si, nullptr, &s));
    renderDone_.push_back(s);
  }
}

void Swapchain::recreate(VkExtent2D extent) { recreate(extent, vsync_); }

void Swapchain::recreate(VkExtent2D extent, bool vsync) {
  ctx_.waitIdle();
  vsync_ = vsync;
  destroySwapchain();
  create(extent);
}

bool Swapchain::beginFrame(Frame& frame) {
  if (!swapchain_) return false;
  Slot& s = slots_[std::size_t(slot_)];
  const VkDevice d = ctx_.device();
  const auto t0 = std::chrono::steady_clock::now();
  VK_CHECK(vkWaitForFences(d, 1, &s.fence, VK_TRUE, UINT64_MAX));
  frame.waitMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::uint32_t index = 0;
  const VkResult r = vkAcquireNextImageKHR(d, swapchain_, UINT64_MAX, s.acquired, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);
  VK_CHECK(vkResetFences(d, 1, &s.fence));
  VK_CHECK(vkResetCommandBuffer(s.cmd, 0));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(s.cmd, &bi));
  frame.imageIndex = index;
  frame.cmd = s.cmd;
  frame.target.clearPass = clearPass_;
  frame.target.loadPass = loadPass_;
  frame.target.framebuffer = framebuffers_[index];
  frame.image = images_[index];
  frame.target.extent = extent_;
  frame.target.colorFormat = format_;
  frame.target.depthFormat = depthFormat();
  return true;
}

bool Swapchain::endFrame(const Frame& frame) { return endFrame(frame, nullptr); }

bool Swapchain::endFrame(const Frame& frame, std::vector<std::uint8_t>* rgba) {
  Slot& s = slots_[std::size_t(slot_)];
  slot_ = (slot_ + 1) % framesInFlight_;
  const VkExtent2D ext = frame.target.extent;
  GpuBuffer staging;
  if (rgba) {
    rgba->clear();
    if (transferSrc()) {
      staging = GpuBuffer(ctx_, VkDeviceSize(ext.width) * ext.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
      recordColorReadback(frame.cmd, frame.image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, ext, staging.handle());
    }
  }
  VK_CHECK(vkEndCommandBuffer(frame.cmd));
  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &s.acquired;
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &frame.cmd;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &renderDone_[frame.imageIndex];
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, s.fence));
  VkPresentInfoKHR pi{};
  pi.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &renderDone_[frame.imageIndex];
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &frame.imageIndex;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (staging) {  // the copy ran before the present in the same submission: wait for it, not for the present
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &s.fence, VK_TRUE, UINT64_MAX));
    *rgba = toRgba(staging.mapped(), ext, format_, true);
  }
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(r);
  return true;
}

}  // namespace orogen::render
