#include "render/gpu_resources.hpp"

#include "render/context.hpp"
#include "render/vk_check.hpp"

namespace orogen::render {

bool isDepthFormat(VkFormat f) {
  return f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D16_UNORM ||
         f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_X8_D24_UNORM_PACK32;
}

namespace {
UniqueDeviceMemory allocateMemory(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags props,
                                  const char* what, const std::source_location& loc) {
  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, props);
  return createDeviceHandle<UniqueDeviceMemory>(ctx.device(), vkAllocateMemory, alloc, what, loc);
}
}  // namespace

GpuBuffer::GpuBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                     std::source_location loc)
    : size_(size) {
  const VkDevice device = ctx.device();
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  buffer_ = createDeviceHandle<UniqueBuffer>(device, vkCreateBuffer, info, "vkCreateBuffer", loc);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device, buffer_.get(), &req);
  memory_ = allocateMemory(ctx, req,
                           hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                       : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                           "vkAllocateMemory (buffer)", loc);
  VK_CHECK(vkBindBufferMemory(device, buffer_.get(), memory_.get(), 0));
  if (hostVisible) VK_CHECK(vkMapMemory(device, memory_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_));
}

GpuBuffer& GpuBuffer::operator=(GpuBuffer&& o) noexcept {
  if (this != &o) {
    reset();
    memory_ = std::move(o.memory_);
    buffer_ = std::move(o.buffer_);
    size_ = std::exchange(o.size_, 0);
    mapped_ = std::exchange(o.mapped_, nullptr);
  }
  return *this;
}

void GpuBuffer::reset() {
  buffer_.reset();
  memory_.reset();  // unmaps
  mapped_ = nullptr;
  size_ = 0;
}

GpuImage::GpuImage(const Context& ctx, std::uint32_t width, std::uint32_t height, VkFormat format,
                   VkImageUsageFlags usage, std::uint32_t mipLevels, std::source_location loc)
    : mipLevels_(mipLevels), format_(format), width_(width), height_(height) {
  const VkDevice device = ctx.device();
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mipLevels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  image_ = createDeviceHandle<UniqueImage>(device, vkCreateImage, info, "vkCreateImage", loc);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, image_.get(), &req);
  memory_ = allocateMemory(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "vkAllocateMemory (image)", loc);
  VK_CHECK(vkBindImageMemory(device, image_.get(), memory_.get(), 0));
  VkImageViewCreateInfo view{};
  view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  view.image = image_.get();
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {
      static_cast<VkImageAspectFlags>(isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT),
      0, mipLevels, 0, 1};
  view_ = createDeviceHandle<UniqueImageView>(device, vkCreateImageView, view, "vkCreateImageView (image)", loc);
}

GpuImage& GpuImage::operator=(GpuImage&& o) noexcept {
  if (this != &o) {
    reset();
    memory_ = std::move(o.memory_);
    image_ = std::move(o.image_);
    view_ = std::move(o.view_);
    format_ = std::exchange(o.format_, VK_FORMAT_UNDEFINED);
    width_ = std::exchange(o.width_, 0);
    height_ = std::exchange(o.height_, 0);
    mipLevels_ = std::exchange(o.mipLevels_, 1);
  }
  return *this;
}

void GpuImage::reset() {
  view_.reset();
  image_.reset();
  memory_.reset();
}

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkAccessFlags src, VkAccessFlags dst, VkPipelineStageFlags srcStage,
                   VkPipelineStageFlags dstStage) {
  VkBufferMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.buffer = buffer;
  b.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 1, &b, 0, nullptr);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, std::uint32_t mipLevels) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mipLevels, 0, 1};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &b);
}

}  // namespace orogen::render
