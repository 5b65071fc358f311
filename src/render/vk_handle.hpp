// Vulkan object lifetime: every Vulkan object the renderer (and the editor's window glue) creates is owned by
// exactly one UniqueHandle (or a GpuBuffer/GpuImage built from them). A UniqueHandle is move-only and destroys
// its object in its destructor, so an exception thrown at any point of a constructor releases everything the
// constructor had already created (members are destroyed in reverse declaration order: declare parents first
// - the instance before its surface, the device before its objects, an image before its view).
//
// Objects that belong to a parent and need no destruction of their own are kept as plain handles: descriptor
// sets (freed with their pool), swapchain images (owned by the swapchain), queues, physical devices.
//
// Creation goes through createHandle()/createDeviceHandle() (or tryCreate() where the caller maps a VkResult
// itself), which pass each creation through the test hook below and throw VulkanError naming the step.
//
// Test hook (read in one place, vk_handle.cpp): OROGEN_TEST_FAIL_AT=N makes the N-th Vulkan object creation of
// the process (1-based: instance, messenger, surface, device, pools, memory, buffers, images, views, passes,
// framebuffers, pipelines, command buffers, fences...) fail as if the driver had returned
// VK_ERROR_OUT_OF_DEVICE_MEMORY (VK_ERROR_INITIALIZATION_FAILED for the instance and the device), without
// calling the driver. OROGEN_TEST_FAIL_AT=NAME fails the first creation whose step name contains NAME
// (e.g. vkCreateGraphicsPipelines). Tests in-process use faultinject::failAt().
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <source_location>
#include <string>
#include <utility>

#include "render/vk_check.hpp"

namespace orogen::render {

// Destroy(parent, handle) releases `handle`; it is only called for non-null handles.
template <class Parent, class T, void (*Destroy)(Parent, T)>
class UniqueHandle {
 public:
  using parent_type = Parent;
  using handle_type = T;

  UniqueHandle() = default;
  UniqueHandle(Parent parent, T handle) noexcept : parent_(parent), handle_(handle) {}
  ~UniqueHandle() { reset(); }
  UniqueHandle(UniqueHandle&& o) noexcept : parent_(o.parent_), handle_(std::exchange(o.handle_, T{})) {}
  UniqueHandle& operator=(UniqueHandle&& o) noexcept {
    if (this != &o) {
      reset();
      parent_ = o.parent_;
      handle_ = std::exchange(o.handle_, T{});
    }
    return *this;
  }
  UniqueHandle(const UniqueHandle&) = delete;
  UniqueHandle& operator=(const UniqueHandle&) = delete;

  void reset() noexcept {
    if (handle_ != T{}) Destroy(parent_, std::exchange(handle_, T{}));
  }
  // Gives up ownership (the caller destroys the handle).
  [[nodiscard]] T release() noexcept { return std::exchange(handle_, T{}); }
  T get() const { return handle_; }
  const T* address() const { return &handle_; }  // for Vulkan calls taking arrays of one
  Parent parent() const { return parent_; }
  explicit operator bool() const { return handle_ != T{}; }

 private:
  Parent parent_{};
  T handle_{};
};

namespace detail {

template <class T, void (*D)(VkDevice, T, const VkAllocationCallbacks*)>
void destroyDeviceChild(VkDevice device, T handle) {
  D(device, handle, nullptr);
}
template <class T, void (*D)(VkInstance, T, const VkAllocationCallbacks*)>
void destroyInstanceChild(VkInstance instance, T handle) {
  D(instance, handle, nullptr);
}
inline void destroyInstance(std::nullptr_t, VkInstance instance) { vkDestroyInstance(instance, nullptr); }
inline void destroyDevice(std::nullptr_t, VkDevice device) { vkDestroyDevice(device, nullptr); }
void destroyDebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger);  // looked up at run time

struct CommandPoolRef {
  VkDevice device = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
};
inline void freeCommandBuffer(CommandPoolRef pool, VkCommandBuffer cmd) {
  vkFreeCommandBuffers(pool.device, pool.pool, 1, &cmd);
}

}  // namespace detail

template <class T, void (*D)(VkDevice, T, const VkAllocationCallbacks*)>
using DeviceHandle = UniqueHandle<VkDevice, T, &detail::destroyDeviceChild<T, D>>;

using UniqueInstance = UniqueHandle<std::nullptr_t, VkInstance, &detail::destroyInstance>;
using UniqueDebugMessenger = UniqueHandle<VkInstance, VkDebugUtilsMessengerEXT, &detail::destroyDebugMessenger>;
using UniqueSurface =
    UniqueHandle<VkInstance, VkSurfaceKHR, &detail::destroyInstanceChild<VkSurfaceKHR, vkDestroySurfaceKHR>>;
using UniqueDevice = UniqueHandle<std::nullptr_t, VkDevice, &detail::destroyDevice>;
using UniqueCommandPool = DeviceHandle<VkCommandPool, vkDestroyCommandPool>;
using UniqueCommandBuffer = UniqueHandle<detail::CommandPoolRef, VkCommandBuffer, &detail::freeCommandBuffer>;
using UniqueFence = DeviceHandle<VkFence, vkDestroyFence>;
using UniqueSemaphore = DeviceHandle<VkSemaphore, vkDestroySemaphore>;
using UniqueDeviceMemory = DeviceHandle<VkDeviceMemory, vkFreeMemory>;
using UniqueBuffer = DeviceHandle<VkBuffer, vkDestroyBuffer>;
using UniqueImage = DeviceHandle<VkImage, vkDestroyImage>;
using UniqueImageView = DeviceHandle<VkImageView, vkDestroyImageView>;
using UniqueSampler = DeviceHandle<VkSampler, vkDestroySampler>;
using UniqueRenderPass = DeviceHandle<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = DeviceHandle<VkFramebuffer, vkDestroyFramebuffer>;
using UniqueShaderModule = DeviceHandle<VkShaderModule, vkDestroyShaderModule>;
using UniquePipelineLayout = DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipeline = DeviceHandle<VkPipeline, vkDestroyPipeline>;
using UniqueDescriptorSetLayout = DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniqueDescriptorPool = DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueSwapchain = DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR>;

// The failure-injection hook (see the top of this file).
namespace faultinject {
// Arms the hook: the n-th creation from now (1-based) fails, once; 0 disarms. Resets the count.
void failAt(int n);
// Arms the hook by step name: the first creation whose name contains `name` fails, once; "" disarms.
void failAtName(const std::string& name);
// Creations counted since the last failAt()/failAtName() (or the start of the process).
int creations();
// Whether the armed failure has been injected.
bool fired();
// Counts one creation named `what`; returns `injected` when it is the one to fail, else VK_SUCCESS.
VkResult next(const char* what, VkResult injected);
}  // namespace faultinject

// Passes one creation through the hook, then runs `call` (which returns the driver's VkResult).
template <class Call>
VkResult tryCreate(const char* what, Call&& call, VkResult injected = VK_ERROR_OUT_OF_DEVICE_MEMORY) {
  const VkResult r = faultinject::next(what, injected);
  return r != VK_SUCCESS ? r : call();
}

[[noreturn]] void throwCreateFailed(VkResult r, const char* what, const std::source_location& loc);

// Creates one object with `call(&raw)` and hands it to a new H owned under `parent`; throws VulkanError
// (naming `what`, the file and the line) when the hook or the driver fails.
template <class H, class Call>
H createHandle(typename H::parent_type parent, const char* what, Call&& call,
               VkResult injected = VK_ERROR_OUT_OF_DEVICE_MEMORY,
               std::source_location loc = std::source_location::current()) {
  typename H::handle_type raw{};
  const VkResult r = tryCreate(what, [&] { return call(&raw); }, injected);
  if (r != VK_SUCCESS) throwCreateFailed(r, what, loc);
  return H(parent, raw);
}

// The common case: fn(device, &info, nullptr, &handle), e.g. createDeviceHandle<UniqueFence>(d, vkCreateFence,
// info, "vkCreateFence (frame fence)").
template <class H, class Info>
H createDeviceHandle(VkDevice device,
                     VkResult (*fn)(VkDevice, const Info*, const VkAllocationCallbacks*, typename H::handle_type*),
                     const Info& info, const char* what, std::source_location loc = std::source_location::current()) {
  return createHandle<H>(
      device, what, [&](typename H::handle_type* out) { return fn(device, &info, nullptr, out); },
      VK_ERROR_OUT_OF_DEVICE_MEMORY, loc);
}

// One primary command buffer from `pool`, freed back to it.
UniqueCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool, const char* what,
                                          std::source_location loc = std::source_location::current());

}  // namespace orogen::render
