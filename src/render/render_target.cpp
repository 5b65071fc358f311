#include "render/render_target.hpp"

#include <cstring>
#include <utility>

#include "render/context.hpp"
#include "render/vk_check.hpp"

namespace orogen::render {

namespace {

struct AttachmentOps {
  VkAttachmentLoadOp colorLoad;
  VkImageLayout colorInitial;
  VkAttachmentLoadOp depthLoad;
  VkImageLayout depthInitial;
  VkImageLayout colorFinal;
};

UniqueRenderPass makeRenderPass(VkDevice device, VkFormat color, VkFormat depth, const AttachmentOps& ops) {
  VkAttachmentDescription att[2]{};
  att[0].format = color;
  att[0].samples = VK_SAMPLE_COUNT_1_BIT;
  att[0].loadOp = ops.colorLoad;
  att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[0].initialLayout = ops.colorInitial;
  att[0].finalLayout = ops.colorFinal;
  att[1].format = depth;
  att[1].samples = VK_SAMPLE_COUNT_1_BIT;
  att[1].loadOp = ops.depthLoad;
  att[1].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[1].initialLayout = ops.depthInitial;
  att[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &colorRef;
  sub.pDepthStencilAttachment = &depthRef;
  // Conservative external dependencies: whatever came before (uploads, a previous pass, a present acquire)
  // finishes before this pass touches the attachments; later work (sampling, copies) waits for it.
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  deps[0].srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  deps[0].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  deps[1].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = 2;
  info.pAttachments = att;
  info.subpassCount = 1;
  info.pSubpasses = &sub;
  info.dependencyCount = 2;
  info.pDependencies = deps;
  return createDeviceHandle<UniqueRenderPass>(device, vkCreateRenderPass, info, "vkCreateRenderPass");
}

}  // namespace

UniqueRenderPass createRenderPass(VkDevice device, VkFormat color, VkFormat depth, bool clear, VkImageLayout finalLayout) {
  if (clear)
    return makeRenderPass(device, color, depth,
                          {VK_ATTACHMENT_LOAD_OP_CLEAR, VK_IMAGE_LAYOUT_UNDEFINED, VK_ATTACHMENT_LOAD_OP_CLEAR,
                           VK_IMAGE_LAYOUT_UNDEFINED, finalLayout});
  return makeRenderPass(device, color, depth,
                        {VK_ATTACHMENT_LOAD_OP_LOAD, finalLayout, VK_ATTACHMENT_LOAD_OP_LOAD,
                         VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, finalLayout});
}

UniqueRenderPass createOverlayRenderPass(VkDevice device, VkFormat color, VkFormat depth, VkImageLayout colorInitial,
                                         VkImageLayout finalLayout) {
  return makeRenderPass(device, color, depth,
                        {VK_ATTACHMENT_LOAD_OP_LOAD, colorInitial, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                         VK_IMAGE_LAYOUT_UNDEFINED, finalLayout});
}

UniqueFramebuffer createFramebuffer(VkDevice device, VkRenderPass pass, VkImageView color, VkImageView depth,
                                    VkExtent2D extent, const char* what) {
  VkImageView views[2] = {color, depth};
  VkFramebufferCreateInfo fb{};
  fb.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fb.renderPass = pass;
  fb.attachmentCount = 2;
  fb.pAttachments = views;
  fb.width = extent.width;
  fb.height = extent.height;
  fb.layers = 1;
  return createDeviceHandle<UniqueFramebuffer>(device, vkCreateFramebuffer, fb, what);
}

void recordColorReadback(VkCommandBuffer cmd, VkImage image, VkImageLayout layout, VkExtent2D extent, VkBuffer buffer) {
  transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout);
  bufferBarrier(cmd, buffer, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_HOST_BIT);
}

std::vector<std::uint8_t> toRgba(const void* src, VkExtent2D extent, VkFormat format, bool opaque) {
  const auto* p = static_cast<const std::uint8_t*>(src);
  std::vector<std::uint8_t> out(p, p + std::size_t(extent.width) * extent.height * 4);
  const bool bgr = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
  for (std::size_t i = 0; i < out.size(); i += 4) {
    if (bgr) std::swap(out[i], out[i + 2]);
    if (opaque) out[i + 3] = 255;
  }
  return out;
}

OffscreenTarget::OffscreenTarget(const Context& ctx, std::uint32_t width, std::uint32_t height, VkFormat colorFormat)
    : ctx_(ctx) {
  const VkFormat depthFormat = ctx.deviceInfo().depthFormat;
  color_ = GpuImage(ctx, width, height, colorFormat,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  depth_ = GpuImage(ctx, width, height, depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  pass_.extent = {width, height};
  pass_.colorFormat = colorFormat;
  pass_.depthFormat = depthFormat;
  clearPass_ = createRenderPass(ctx.device(), colorFormat, depthFormat, true, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  loadPass_ = createRenderPass(ctx.device(), colorFormat, depthFormat, false, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  framebuffer_ = createFramebuffer(ctx.device(), clearPass_.get(), color_.view(), depth_.view(), {width, height},
                                   "vkCreateFramebuffer (offscreen target)");
  pass_.clearPass = clearPass_.get();
  pass_.loadPass = loadPass_.get();
  pass_.framebuffer = framebuffer_.get();
}

std::vector<std::uint8_t> OffscreenTarget::readback() const {
  const VkDeviceSize bytes = VkDeviceSize(width()) * height() * 4;
  GpuBuffer staging(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    recordColorReadback(cmd, color_.handle(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, pass_.extent, staging.handle());
  });
  return toRgba(staging.mapped(), pass_.extent, pass_.colorFormat, false);
}

}  // namespace orogen::render
