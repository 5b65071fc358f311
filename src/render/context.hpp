// Vulkan context: instance (+ optional validation), physical device choice, logical device, one queue,
// a command pool. Headless by default; windowed callers (the editor) pass their instance extensions and a
// surface factory and get a device with VK_KHR_swapchain and a queue that can present to that surface.
//
// Device choice: the GPU given by options.gpuIndex, else $OROGEN_GPU, else the first discrete GPU, else
// integrated, virtual, then CPU (lavapipe). Devices without Vulkan 1.2, geometry shaders, a graphics queue
// (or present support for the surface) are rejected; the error lists why each one was.
//
// Validation: options.validation or OROGEN_VALIDATION=1 enables VK_LAYER_KHRONOS_validation; every message
// (warning or error) goes to stderr as one "vulkan: ..." line and is counted in validationMessageCount(),
// which stays readable after the Context is gone (leak reports come out at vkDestroyDevice/Instance).
//
// Threads: the Context is used from one thread (the render thread). submitAndWait() blocks.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/vk_handle.hpp"

namespace orogen::render {

struct ContextOptions {
  bool validation = false;  // OROGEN_VALIDATION=1 also turns it on
  int gpuIndex = -1;        // index into vkEnumeratePhysicalDevices; -1: $OROGEN_GPU or automatic
  std::vector<std::string> instanceExtensions;  // e.g. glfwGetRequiredInstanceExtensions()
  // Optional: creates the window surface once the instance exists (e.g. glfwCreateWindowSurface). The
  // Context owns the returned surface (destroys it before the instance).
  std::function<VkResult(VkInstance, VkSurfaceKHR*)> createSurface;
  // Behave as a device without fillModeNonSolid (the barycentric wireframe path), for tests.
  bool withoutFillModeNonSolid = false;
  // Where "using GPU ..." and other one-line notes go; default: stderr with an "orogen: " prefix.
  std::function<void(const std::string&)> log;
};

struct DeviceInfo {
  std::string name;          // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string type;          // "discrete", "integrated", "virtual", "cpu", "other"
  std::uint32_t apiVersion = 0;
  int index = -1;            // index in vkEnumeratePhysicalDevices
  bool fillModeNonSolid = false;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  std::string apiVersionString() const;
};

class Context {
 public:
  // Errors: no driver ("install mesa-vulkan-drivers"), no suitable GPU (with reasons), --gpu out of range,
  // and any Vulkan failure while creating it (one line naming the step). Never throws: everything created
  // before a failure is destroyed again (vk_handle.hpp).
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_.get(); }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }                  // graphics + transfer (+ present if a surface)
  std::uint32_t queueFamily() const { return queueFamily_; }
  VkSurfaceKHR surface() const { return surface_.get(); }    // VK_NULL_HANDLE when headless
  VkCommandPool commandPool() const { return pool_.get(); }  // RESET_COMMAND_BUFFER allowed
  const DeviceInfo& deviceInfo() const { return info_; }
  bool validationEnabled() const { return validation_; }

  // Records `record` into a one-time command buffer, submits it and waits for it to finish.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record) const;
  void waitIdle() const;

  // Memory type index with `typeBits` and `props`; throws VulkanError if none.
  std::uint32_t memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags props) const;

  // Number of validation messages printed by any Context in this process so far.
  static int validationMessageCount();

 private:
  Context() = default;
  static Result<std::unique_ptr<Context>> createImpl(const ContextOptions& options);
  // Declaration order is destruction order reversed: the pool before the device, the device before the
  // surface and the messenger, those before the instance.
  UniqueInstance instance_;
  UniqueDebugMessenger messenger_;
  UniqueSurface surface_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  UniqueDevice device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  UniqueCommandPool pool_;
  DeviceInfo info_;
  bool validation_ = false;
  VkPhysicalDeviceMemoryProperties memory_{};
};

// The message shown when no Vulkan driver is installed (also used by tests).
inline constexpr const char* kNoDriverHint =
    "no Vulkan driver found: install the Debian package mesa-vulkan-drivers (software renderer) or your GPU's "
    "Vulkan driver";

}  // namespace orogen::render
