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
    s.cmd = allocateCommandBuffer(d, ctx.commandPool(), "vkAllocateCommandBuffers (swapchain frame)");
    VkFenceCreateInfo fi{};
    fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    s.fence = createDeviceHandle<UniqueFence>(d, vkCreateFence, fi, "vkCreateFence (swapchain frame)");
    VkSemaphoreCreateInfo si{};
    si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    s.acquired = createDeviceHandle<UniqueSemaphore>(d, vkCreateSemaphore, si, "vkCreateSemaphore (image acquired)");
  }
  create(extent);
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy themselves
}

VkFormat Swapchain::depthFormat() const { return ctx_.deviceInfo().depthFormat; }

void Swapchain::destroySwapchain() {
  renderDone_.clear();
  framebuffers_.clear();
  views_.clear();
  images_.clear();
  swapchain_.reset();
  depth_.reset();
  usage_ = 0;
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
  if (format_ != chosen.format || !overlayPass_) {
    format_ = VK_FORMAT_UNDEFINED;  // until all three exist (a failure part-way leaves no stale pass in use)
    clearPass_ = createRenderPass(d, chosen.format, depthFormat(), true, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    loadPass_ = createRenderPass(d, chosen.format, depthFormat(), false, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    overlayPass_ = createOverlayRenderPass(d, chosen.format, depthFormat(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                           VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    format_ = chosen.format;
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
  swapchain_ = createDeviceHandle<UniqueSwapchain>(d, vkCreateSwapchainKHR, info, "vkCreateSwapchainKHR");
  vkGetSwapchainImagesKHR(d, swapchain_.get(), &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(d, swapchain_.get(), &n, images_.data());
  depth_ = GpuImage(ctx_, extent.width, extent.height, depthFormat(), VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  for (VkImage img : images_) {
    VkImageViewCreateInfo vi{};
    vi.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    vi.image = img;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    views_.push_back(createDeviceHandle<UniqueImageView>(d, vkCreateImageView, vi, "vkCreateImageView (swapchain image)"));
    framebuffers_.push_back(createFramebuffer(d, clearPass_.get(), views_.back().get(), depth_.view(), extent,
                                              "vkCreateFramebuffer (swapchain image)"));
    VkSemaphoreCreateInfo si{};
    si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    renderDone_.push_back(createDeviceHandle<UniqueSemaphore>(d, vkCreateSemaphore, si, "vkCreateSemaphore (render done)"));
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
  VK_CHECK(vkWaitForFences(d, 1, s.fence.address(), VK_TRUE, UINT64_MAX));
  frame.waitMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::uint32_t index = 0;
  const VkResult r = vkAcquireNextImageKHR(d, swapchain_.get(), UINT64_MAX, s.acquired.get(), VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);
  VK_CHECK(vkResetFences(d, 1, s.fence.address()));
  VK_CHECK(vkResetCommandBuffer(s.cmd.get(), 0));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(s.cmd.get(), &bi));
  frame.imageIndex = index;
  frame.cmd = s.cmd.get();
  frame.target.clearPass = clearPass_.get();
  frame.target.loadPass = loadPass_.get();
  frame.target.framebuffer = framebuffers_[index].get();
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
  si.pWaitSemaphores = s.acquired.address();
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &frame.cmd;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = renderDone_[frame.imageIndex].address();
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, s.fence.get()));
  VkPresentInfoKHR pi{};
  pi.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = renderDone_[frame.imageIndex].address();
  pi.swapchainCount = 1;
  pi.pSwapchains = swapchain_.address();
  pi.pImageIndices = &frame.imageIndex;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (staging) {  // the copy ran before the present in the same submission: wait for it, not for the present
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, s.fence.address(), VK_TRUE, UINT64_MAX));
    *rgba = toRgba(staging.mapped(), ext, format_, true);
  }
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(r);
  return true;
}

}  // namespace orogen::render
