#include "render/context.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "render/vk_check.hpp"

namespace orogen::render {
namespace {

std::atomic<int> gValidationMessages{0};

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  gValidationMessages.fetch_add(1);
  std::string msg = data && data->pMessage ? data->pMessage : "(no message)";
  std::replace(msg.begin(), msg.end(), '\n', ' ');
  std::fprintf(stderr, "vulkan: %s\n", msg.c_str());
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo() {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debugCallback;
  return info;
}

bool envFlag(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::strcmp(v, "0") != 0;
}

const char* typeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

bool hasDeviceExtension(VkPhysicalDevice pd, const char* name) {
  std::uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());
  for (const auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

}  // namespace

std::string DeviceInfo::apiVersionString() const {
  return std::to_string(VK_API_VERSION_MAJOR(apiVersion)) + "." + std::to_string(VK_API_VERSION_MINOR(apiVersion)) +
         "." + std::to_string(VK_API_VERSION_PATCH(apiVersion));
}

int Context::validationMessageCount() { return gValidationMessages.load(); }

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  const auto log = options.log ? options.log : [](const std::string& s) { std::cerr << "orogen: " << s << "\n"; };
  ctx->validation_ = options.validation || envFlag("OROGEN_VALIDATION");

  // ---- instance
  std::uint32_t apiVersion = 0;
  if (vkEnumerateInstanceVersion(&apiVersion) != VK_SUCCESS || apiVersion < VK_API_VERSION_1_2)
    return Error(std::string(kNoDriverHint) + " (the Vulkan loader is older than 1.2)");
  std::vector<const char*> extensions;
  for (const auto& e : options.instanceExtensions) extensions.push_back(e.c_str());
  std::vector<const char*> layers;
  if (ctx->validation_) {
    std::uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> props(n);
    vkEnumerateInstanceLayerProperties(&n, props.data());
    const bool found = std::any_of(props.begin(), props.end(), [](const VkLayerProperties& p) {
      return std::strcmp(p.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    });
    if (!found)
      return Error("validation requested but VK_LAYER_KHRONOS_validation is not installed (Debian package "
                   "vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "orogen";
  app.pEngineName = "orogen";
  app.apiVersion = VK_API_VERSION_1_2;
  VkInstanceCreateInfo ici{};
  ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  ici.pApplicationInfo = &app;
  ici.enabledExtensionCount = std::uint32_t(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  ici.enabledLayerCount = std::uint32_t(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  VkDebugUtilsMessengerCreateInfoEXT dbg = messengerInfo();
  if (ctx->validation_) ici.pNext = &dbg;  // also covers vkCreateInstance / vkDestroyInstance
  const VkResult ir = vkCreateInstance(&ici, nullptr, &ctx->instance_);
  if (ir == VK_ERROR_INCOMPATIBLE_DRIVER) return Error(kNoDriverHint);
  if (ir == VK_ERROR_EXTENSION_NOT_PRESENT)
    return Error("the Vulkan driver lacks an instance extension this program needs (window system support?)");
  if (ir != VK_SUCCESS) return Error(std::string("vkCreateInstance failed: ") + vkResultName(ir));
  if (ctx->validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx->instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) VK_CHECK(create(ctx->instance_, &dbg, nullptr, &ctx->messenger_));
  }
  if (options.createSurface) {
    const VkResult sr = options.createSurface(ctx->instance_, &ctx->surface_);
    if (sr != VK_SUCCESS) return Error(std::string("could not create a window surface: ") + vkResultName(sr));
  }

  // ---- physical device
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(ctx->instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  if (count) vkEnumeratePhysicalDevices(ctx->instance_, &count, devices.data());
  if (devices.empty()) return Error(kNoDriverHint);

  int wanted = options.gpuIndex;
  if (wanted < 0) {
    if (const char* env = std::getenv("OROGEN_GPU"); env && *env) {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (*end != '\0' || v < 0) return Error::usage(std::string("OROGEN_GPU=") + env + ": expected a GPU index >= 0");
      wanted = int(v);
    }
  }
  if (wanted >= int(devices.size()))
    return Error::usage("--gpu " + std::to_string(wanted) + ": only " + std::to_string(devices.size()) +
                        " Vulkan device(s) present (0.." + std::to_string(devices.size() - 1) + ")");

  struct Candidate {
    int index;
    std::uint32_t family;
    int rank;
  };
  std::vector<Candidate> ok;
  std::string reasons;
  const bool wantSwapchain = ctx->surface_ != VK_NULL_HANDLE;
  for (int i = 0; i < int(devices.size()); ++i) {
    if (wanted >= 0 && i != wanted) continue;
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    VkPhysicalDeviceFeatures f;
    vkGetPhysicalDeviceFeatures(devices[i], &f);
    std::string why;
    if (p.apiVersion < VK_API_VERSION_1_2) why = "Vulkan 1.2 not supported";
    else if (!f.geometryShader) why = "no geometry shaders";
    else if (wantSwapchain && !hasDeviceExtension(devices[i], VK_KHR_SWAPCHAIN_EXTENSION_NAME)) why = "no VK_KHR_swapchain";
    std::uint32_t family = UINT32_MAX;
    if (why.empty()) {
      std::uint32_t nq = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &nq, nullptr);
      std::vector<VkQueueFamilyProperties> qs(nq);
      vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &nq, qs.data());
      for (std::uint32_t q = 0; q < nq && family == UINT32_MAX; ++q) {
        if (!(qs[q].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
        if (wantSwapchain) {
          VkBool32 present = VK_FALSE;
          vkGetPhysicalDeviceSurfaceSupportKHR(devices[i], q, ctx->surface_, &present);
          if (!present) continue;
        }
        family = q;
      }
      if (family == UINT32_MAX) why = wantSwapchain ? "no graphics queue that can present to the window" : "no graphics queue";
    }
    if (!why.empty()) {
      reasons += std::string(reasons.empty() ? "" : "; ") + "GPU " + std::to_string(i) + " '" + p.deviceName + "': " + why;
      continue;
    }
    ok.push_back({i, family, typeRank(p.deviceType)});
  }
  if (ok.empty()) return Error("no suitable Vulkan device: " + reasons);
  std::stable_sort(ok.begin(), ok.end(), [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
  const Candidate chosen = ok.front();
  ctx->physical_ = devices[std::size_t(chosen.index)];
  ctx->queueFamily_ = chosen.family;

  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(ctx->physical_, &props);
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(ctx->physical_, &supported);
  vkGetPhysicalDeviceMemoryProperties(ctx->physical_, &ctx->memory_);
  ctx->info_.name = props.deviceName;
  ctx->info_.type = typeName(props.deviceType);
  ctx->info_.apiVersion = props.apiVersion;
  ctx->info_.index = chosen.index;
  if (options.withoutFillModeNonSolid) supported.fillModeNonSolid = VK_FALSE;
  ctx->info_.fillModeNonSolid = supported.fillModeNonSolid == VK_TRUE;
  for (VkFormat f : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(ctx->physical_, f, &fp);
    if (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
      ctx->info_.depthFormat = f;
      break;
    }
  }
  log("using GPU " + std::to_string(chosen.index) + ": " + ctx->info_.name + " (" + ctx->info_.type + ", Vulkan " +
      ctx->info_.apiVersionString() + ")" + (ctx->validation_ ? ", validation on" : ""));

  // ---- device
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{};
  qci.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  qci.queueFamilyIndex = ctx->queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures features{};
  features.geometryShader = VK_TRUE;
  features.fillModeNonSolid = supported.fillModeNonSolid;
  std::vector<const char*> devExt;
  if (wantSwapchain) devExt.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkDeviceCreateInfo dci{};
  dci.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.pEnabledFeatures = &features;
  dci.enabledExtensionCount = std::uint32_t(devExt.size());
  dci.ppEnabledExtensionNames = devExt.data();
  const VkResult dr = vkCreateDevice(ctx->physical_, &dci, nullptr, &ctx->device_);
  if (dr != VK_SUCCESS) return Error(std::string("vkCreateDevice failed: ") + vkResultName(dr));
  vkGetDeviceQueue(ctx->device_, ctx->queueFamily_, 0, &ctx->queue_);
  VkCommandPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx->queueFamily_;
  VK_CHECK(vkCreateCommandPool(ctx->device_, &pci, nullptr, &ctx->pool_));
  return ctx;
}

Context::~Context() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (instance_) {
    if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    if (messenger_) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroy) destroy(instance_, messenger_, nullptr);
    }
    vkDestroyInstance(instance_, nullptr);
  }
}

void Context::waitIdle() const { VK_CHECK(vkQueueWaitIdle(queue_)); }

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
  VkCommandBufferAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fi{};
  fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &fi, nullptr, &fence));
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  const VkResult r = vkQueueSubmit(queue_, 1, &si, fence);
  const VkResult w = r == VK_SUCCESS ? vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX) : r;
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
  VK_CHECK(w);
}

std::uint32_t Context::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags props) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & props) == props) return i;
  throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no memory type with the requested properties", __FILE__, __LINE__);
}

}  // namespace orogen::render
