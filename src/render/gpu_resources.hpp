// Move-only RAII wrappers for the few GPU objects the renderer allocates (one VkDeviceMemory per resource:
// the renderer owns a handful of big buffers and images, so no sub-allocator is needed).
//
// Lifetime scheme (one for the whole renderer, vk_handle.hpp): every Vulkan object is owned by exactly one
// UniqueHandle whose destructor destroys it; these two are built from them. Owners are destroyed before the
// Context (declare the Context first / outlive it).
// Destroying an object that the GPU may still use is the caller's bug: wait for the queue (Context::waitIdle)
// or the frame's fence first.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <source_location>
#include <utility>

#include "render/vk_handle.hpp"

namespace orogen::render {

class Context;

class GpuBuffer {
 public:
  GpuBuffer() = default;
  // hostVisible: HOST_VISIBLE|HOST_COHERENT and persistently mapped (mapped() != nullptr); else DEVICE_LOCAL.
  // Throws VulkanError naming the caller's file and line (`loc`); nothing leaks.
  GpuBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
            std::source_location loc = std::source_location::current());
  ~GpuBuffer() { reset(); }
  GpuBuffer(GpuBuffer&& o) noexcept { *this = std::move(o); }
  GpuBuffer& operator=(GpuBuffer&& o) noexcept;
  GpuBuffer(const GpuBuffer&) = delete;
  GpuBuffer& operator=(const GpuBuffer&) = delete;

  void reset();
  VkBuffer handle() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  explicit operator bool() const { return bool(buffer_); }

 private:
  UniqueDeviceMemory memory_;  // declared first: freed after the buffer
  UniqueBuffer buffer_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

class GpuImage {
 public:
  GpuImage() = default;
  // A 2D device-local image with `mipLevels` levels and a view of all of them (aspect from the format).
  GpuImage(const Context& ctx, std::uint32_t width, std::uint32_t height, VkFormat format, VkImageUsageFlags usage,
           std::uint32_t mipLevels = 1, std::source_location loc = std::source_location::current());
  ~GpuImage() { reset(); }
  GpuImage(GpuImage&& o) noexcept { *this = std::move(o); }
  GpuImage& operator=(GpuImage&& o) noexcept;
  GpuImage(const GpuImage&) = delete;
  GpuImage& operator=(const GpuImage&) = delete;

  void reset();
  VkImage handle() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkFormat format() const { return format_; }
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  std::uint32_t mipLevels() const { return mipLevels_; }
  explicit operator bool() const { return bool(image_); }

 private:
  std::uint32_t mipLevels_ = 1;
  UniqueDeviceMemory memory_;  // destroyed in reverse: view, image, memory
  UniqueImage image_;
  UniqueImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::uint32_t width_ = 0, height_ = 0;
};

// Records a whole-buffer memory barrier (no queue family transfer).
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkAccessFlags src, VkAccessFlags dst,
                   VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage);

// Records a layout transition of all mip levels with a conservative (ALL_COMMANDS) barrier.
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, std::uint32_t mipLevels = 1);

bool isDepthFormat(VkFormat f);

}  // namespace orogen::render
