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
  // The boundary of the renderer's error scheme for the Context: Vulkan failures (VulkanError) become an
  // Error here; whatever was created before is destroyed by its owner (ctx) during unwinding.
  try {
    return createImpl(options);
  } catch (const VulkanError& e) {
    return Error(e.what());
  }
}

Result<std::unique_ptr<Context>> Context::createImpl(const ContextOptions& options) {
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
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult ir = tryCreate("vkCreateInstance", [&] { return vkCreateInstance(&ici, nullptr, &instance); },
                                VK_ERROR_INITIALIZATION_FAILED);
  if (ir == VK_ERROR_INCOMPATIBLE_DRIVER) return Error(kNoDriverHint);
  if (ir == VK_ERROR_EXTENSION_NOT_PRESENT)
    return Error("the Vulkan driver lacks an instance extension this program needs (window system support?)");
  if (ir != VK_SUCCESS) return Error(std::string("vkCreateInstance failed: ") + vkResultName(ir));
  ctx->instance_ = UniqueInstance(nullptr, instance);
  if (ctx->validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (create)
      ctx->messenger_ = createHandle<UniqueDebugMessenger>(
          instance, "vkCreateDebugUtilsMessengerEXT",
          [&](VkDebugUtilsMessengerEXT* out) { return create(instance, &dbg, nullptr, out); });
  }
  if (options.createSurface) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult sr = tryCreate("window surface", [&] { return options.createSurface(instance, &surface); },
                                  VK_ERROR_INITIALIZATION_FAILED);
    if (sr != VK_SUCCESS) return Error(std::string("could not create a window surface: ") + vkResultName(sr));
    ctx->surface_ = UniqueSurface(instance, surface);
  }

  // ---- physical device
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  if (count) vkEnumeratePhysicalDevices(instance, &count, devices.data());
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
  const bool wantSwapchain = bool(ctx->surface_);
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
          vkGetPhysicalDeviceSurfaceSupportKHR(devices[i], q, ctx->surface_.get(), &present);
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
  ctx->device_ = createHandle<UniqueDevice>(
      nullptr, "vkCreateDevice", [&](VkDevice* out) { return vkCreateDevice(ctx->physical_, &dci, nullptr, out); },
      VK_ERROR_INITIALIZATION_FAILED);
  const VkDevice device = ctx->device_.get();
  vkGetDeviceQueue(device, ctx->queueFamily_, 0, &ctx->queue_);
  VkCommandPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = ctx->queueFamily_;
  ctx->pool_ = createDeviceHandle<UniqueCommandPool>(device, vkCreateCommandPool, pci, "vkCreateCommandPool (context)");
  return ctx;
}

Context::~Context() {
  // The members destroy themselves (pool, device, surface, messenger, instance); only wait for the GPU here.
  if (device_) vkDeviceWaitIdle(device_.get());
}

void Context::waitIdle() const { VK_CHECK(vkQueueWaitIdle(queue_)); }

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) const {
  const VkDevice device = device_.get();
  const UniqueCommandBuffer owned = allocateCommandBuffer(device, pool_.get(), "vkAllocateCommandBuffers (submitAndWait)");
  const VkCommandBuffer cmd = owned.get();
  VkCommandBufferBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fi{};
  fi.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  const UniqueFence fence = createDeviceHandle<UniqueFence>(device, vkCreateFence, fi, "vkCreateFence (submitAndWait)");
  VkSubmitInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VK_CHECK(vkQueueSubmit(queue_, 1, &si, fence.get()));
  VK_CHECK(vkWaitForFences(device, 1, fence.address(), VK_TRUE, UINT64_MAX));
}

std::uint32_t Context::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags props) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & props) == props) return i;
  throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no memory type with the requested properties", __FILE__, __LINE__);
}

}  // namespace orogen::render
