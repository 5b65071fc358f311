#include "ui/window_renderer.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "render/vk_check.hpp"
#include "ui/platform.hpp"

namespace orogen::ui {

namespace {

void checkImGuiVk(VkResult r) {
  if (r != VK_SUCCESS) throw render::VulkanError(r, "ImGui Vulkan backend", __FILE__, __LINE__);
}

}  // namespace

WindowRenderer::WindowRenderer(const render::Context& ctx, Window& window, bool vsync)
    : ctx_(ctx), window_(window), vsync_(vsync) {
  VkDevice dev = ctx_.device();
  VkFenceCreateInfo fi{};
  fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VK_CHECK(vkCreateFence(dev, &fi, nullptr, &fence_));
  VkSemaphoreCreateInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  VK_CHECK(vkCreateSemaphore(dev, &si, nullptr, &acquired_));
  VkCommandBufferAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  ai.commandPool = ctx_.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &cmd_));

  createSwapchain();
  if (swapchain_ == VK_NULL_HANDLE) throw render::VulkanError(VK_ERROR_INITIALIZATION_FAILED, "window has no size", __FILE__, __LINE__);

  // The ImGui pass draws over the cleared + blitted image: LOAD, then present (or copy for a screenshot).
  VkAttachmentDescription att{};
  att.format = format_;
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  att.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  VkSubpassDependency dep[2]{};
  dep[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dep[0].dstSubpass = 0;
  dep[0].srcStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  dep[0].dstStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  dep[0].srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  dep[0].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  dep[1].srcSubpass = 0;
  dep[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dep[1].srcStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  dep[1].dstStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  dep[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep[1].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT;
  VkRenderPassCreateInfo rp{};
  rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  rp.attachmentCount = 1;
  rp.pAttachments = &att;
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 2;
  rp.pDependencies = dep;
  VK_CHECK(vkCreateRenderPass(dev, &rp, nullptr, &pass_));
  // Framebuffers need the pass: build them now (createSwapchain() builds them on later recreations).
  destroySwapchain();
  createSwapchain();

  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
  VkDescriptorPoolCreateInfo pi{};
  pi.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pi.maxSets = 16;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &imguiPool_));

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx_.instance();
  info.PhysicalDevice = ctx_.physicalDevice();
  info.Device = dev;
  info.QueueFamily = ctx_.queueFamily();
  info.Queue = ctx_.queue();
  info.DescriptorPool = imguiPool_;
  info.Subpass = 0;
  info.MinImageCount = std::max<std::uint32_t>(2, std::uint32_t(images_.size()));
  info.ImageCount = std::max<std::uint32_t>(2, std::uint32_t(images_.size()));
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  ImGui_ImplVulkan_Init(&info, pass_);
  imguiReady_ = true;
  ctx_.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

WindowRenderer::~WindowRenderer() {
  ctx_.waitIdle();
  if (imguiReady_) ImGui_ImplVulkan_Shutdown();
  destroySwapchain();
  VkDevice dev = ctx_.device();
  if (imguiPool_) vkDestroyDescriptorPool(dev, imguiPool_, nullptr);
  if (pass_) vkDestroyRenderPass(dev, pass_, nullptr);
  vkFreeCommandBuffers(dev, ctx_.commandPool(), 1, &cmd_);
  vkDestroySemaphore(dev, acquired_, nullptr);
  vkDestroyFence(dev, fence_, nullptr);
}

void WindowRenderer::setVsync(bool vsync) {
  if (vsync == vsync_) return;
  vsync_ = vsync;
  recreate_ = true;
}

void WindowRenderer::createSwapchain() {
  int fw = 0, fh = 0;
  window_.framebufferSize(fw, fh);
  if (fw <= 0 || fh <= 0) return;  // minimised
  VkPhysicalDevice pd = ctx_.physicalDevice();
  VkSurfaceKHR surface = ctx_.surface();
  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(std::uint32_t(fw), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(std::uint32_t(fh), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) return;

  std::uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data()));
  // UNORM: the 3D image holds display-ready (sRGB-encoded) bytes and is copied unchanged, like ImGui colours.
  VkSurfaceFormatKHR chosen = formats.at(0);
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  format_ = chosen.format;

  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, nullptr));
  std::vector<VkPresentModeKHR> modes(n);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, modes.data()));
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  if (!vsync_)
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
        mode = m;
        break;
      }

  std::uint32_t count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{};
  ci.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  ci.surface = surface;
  ci.minImageCount = count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                  (caps.supportedUsageFlags & (VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                        ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                        : caps.currentTransform;
  ci.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR))
    ci.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
  ci.presentMode = mode;
  ci.clipped = VK_TRUE;
  VkDevice dev = ctx_.device();
  VK_CHECK(vkCreateSwapchainKHR(dev, &ci, nullptr, &swapchain_));
  extent_ = extent;

  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &n, nullptr));
  images_.resize(n);
  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &n, images_.data()));
  VkSemaphoreCreateInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  for (VkImage img : images_) {
    VkImageViewCreateInfo vi{};
    vi.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    vi.image = img;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(dev, &vi, nullptr, &view));
    views_.push_back(view);
    VkSemaphore s = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(dev, &si, nullptr, &s));
    renderDone_.push_back(s);
    if (pass_) {
      VkFramebufferCreateInfo fb{};
      fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
      fb.renderPass = pass_;
      fb.attachmentCount = 1;
      fb.pAttachments = &view;
      fb.width = extent.width;
      fb.height = extent.height;
      fb.layers = 1;
      VkFramebuffer f = VK_NULL_HANDLE;
      VK_CHECK(vkCreateFramebuffer(dev, &fb, nullptr, &f));
      framebuffers_.push_back(f);
    }
  }
  if (imguiReady_) ImGui_ImplVulkan_SetMinImageCount(std::max<std::uint32_t>(2, n));
}

void WindowRenderer::destroySwapchain() {
  VkDevice dev = ctx_.device();
  for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(dev, f, nullptr);
  for (VkImageView v : views_) vkDestroyImageView(dev, v, nullptr);
  for (VkSemaphore s : renderDone_) vkDestroySemaphore(dev, s, nullptr);
  framebuffers_.clear();
  views_.clear();
  renderDone_.clear();
  images_.clear();
  if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
  extent_ = {0, 0};
}

VkCommandBuffer WindowRenderer::beginFrame() {
  VkDevice dev = ctx_.device();
  const auto t0 = std::chrono::steady_clock::now();
  VK_CHECK(vkWaitForFences(dev, 1, &fence_, VK_TRUE, UINT64_MAX));
  lastGpuMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  int fw = 0, fh = 0;
  window_.framebufferSize(fw, fh);
  if (fw <= 0 || fh <= 0) return VK_NULL_HANDLE;  // minimised: draw nothing, no busy loop (caller waits)
  if (recreate_ || swapchain_ == VK_NULL_HANDLE || std::uint32_t(fw) != extent_.width ||
      std::uint32_t(fh) != extent_.height) {
    ctx_.waitIdle();
    destroySwapchain();
    createSwapchain();
    recreate_ = false;
    if (swapchain_ == VK_NULL_HANDLE) return VK_NULL_HANDLE;
  }
  const VkResult r = vkAcquireNextImageKHR(dev, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &imageIndex_);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    recreate_ = true;
    return VK_NULL_HANDLE;
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) VK_CHECK(r);
  if (r == VK_SUBOPTIMAL_KHR) recreate_ = true;  // still usable for this frame
  VK_CHECK(vkResetFences(dev, 1, &fence_));
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
  frameOpen_ = true;
  return cmd_;
}

void WindowRenderer::endFrame(ImDrawData* drawData, const ViewportBlit& blit, const float clearColor[3],
                              render::Image* screenshot) {
  if (!frameOpen_) return;
  frameOpen_ = false;
  VkImage image = images_[imageIndex_];
  render::transitionImage(cmd_, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkClearColorValue clear{};
  clear.float32[0] = clearColor[0];
  clear.float32[1] = clearColor[1];
  clear.float32[2] = clearColor[2];
  clear.float32[3] = 1.0f;
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  // Clip the destination to the framebuffer (blits need in-bounds regions).
  const std::int32_t W = std::int32_t(extent_.width), H = std::int32_t(extent_.height);
  const std::int32_t x0 = std::clamp(blit.x, 0, W), y0 = std::clamp(blit.y, 0, H);
  const std::int32_t x1 = std::clamp(blit.x + blit.width, 0, W), y1 = std::clamp(blit.y + blit.height, 0, H);
  const bool haveBlit = blit.image && *blit.image && x1 > x0 && y1 > y0 && blit.width > 0 && blit.height > 0;
  // The opaque ImGui panels cover everything but the viewport, which the blit fills: clear only without one
  // (or when asked to, for a screenshot), saving a full-window fill per frame on a CPU renderer.
  if (!haveBlit || !blit.coversRest) vkCmdClearColorImage(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1, &range);
  if (haveBlit) {
    const VkImage src = blit.image->handle();
    const double sx = double(blit.image->width()) / double(blit.width);
    const double sy = double(blit.image->height()) / double(blit.height);
    render::transitionImage(cmd_, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[0] = {std::int32_t((x0 - blit.x) * sx), std::int32_t((y0 - blit.y) * sy), 0};
    region.srcOffsets[1] = {std::min(std::int32_t(blit.image->width()), std::int32_t(std::ceil((x1 - blit.x) * sx))),
                            std::min(std::int32_t(blit.image->height()), std::int32_t(std::ceil((y1 - blit.y) * sy))),
                            1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[0] = {x0, y0, 0};
    region.dstOffsets[1] = {x1, y1, 1};
    vkCmdBlitImage(cmd_, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region, VK_FILTER_LINEAR);
    render::transitionImage(cmd_, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  }
  render::transitionImage(cmd_, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);

  VkRenderPassBeginInfo rb{};

  rb.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  rb.renderPass = pass_;
  rb.framebuffer = framebuffers_[imageIndex_];
  rb.renderArea = {{0, 0}, extent_};
  vkCmdBeginRenderPass(cmd_, &rb, VK_SUBPASS_CONTENTS_INLINE);
  if (drawData) ImGui_ImplVulkan_RenderDrawData(drawData, cmd_);
  vkCmdEndRenderPass(cmd_);

  render::GpuBuffer readback;
  if (screenshot) {
    readback = render::GpuBuffer(ctx_, VkDeviceSize(extent_.width) * extent_.height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    render::transitionImage(cmd_, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd_, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &copy);
    render::transitionImage(cmd_, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  }
  VK_CHECK(vkEndCommandBuffer(cmd_));

  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &acquired_;
  si.pWaitDstStageMask = &waitStage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &renderDone_[imageIndex_];
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, fence_));

  VkPresentInfoKHR pi{};

  pi.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &renderDone_[imageIndex_];
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &imageIndex_;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
    recreate_ = true;
  else if (r != VK_SUCCESS)
    VK_CHECK(r);

  if (screenshot) {
    VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
    screenshot->width = extent_.width;
    screenshot->height = extent_.height;
    screenshot->rgba.resize(std::size_t(extent_.width) * extent_.height * 4);
    std::memcpy(screenshot->rgba.data(), readback.mapped(), screenshot->rgba.size());
    const bool bgr = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;
    for (std::size_t i = 0; i < screenshot->rgba.size(); i += 4) {
      if (bgr) std::swap(screenshot->rgba[i], screenshot->rgba[i + 2]);
      screenshot->rgba[i + 3] = 255;
    }
  }
}

}  // namespace orogen::ui
