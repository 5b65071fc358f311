// WindowRenderer: the editor window's frames and the ImGui Vulkan backend, one frame in flight.
//
// Frame: beginFrame() waits for the previous frame and opens a command buffer (the caller records its
// offscreen 3D passes into it); endFrame() puts the cached 3D view image into the viewport rectangle (a copy
// when size and format match, else a blit; ImGui 1.86's Vulkan backend cannot sample user textures, so the
// viewport window is transparent and the picture goes underneath), draws ImGui on top and shows the frame.
// A minimised window (0x0) skips frames.
//
// Two ways to show a frame:
//   - the Vulkan swapchain (render::Swapchain, overlay pass; out-of-date, suboptimal or resized swapchains
//     are recreated at the next beginFrame()). Swapchain images without TRANSFER_DST: the UI is drawn on a
//     cleared window without the 3D view, with a warning on stderr;
//   - for software devices (lavapipe) on X11: the frame is drawn into a host image, read back and put into
//     the window through MIT-SHM (x11_present.hpp), about 15x cheaper there than Mesa 22's software
//     swapchain present. OROGEN_PRESENT=swapchain|shm overrides the choice; without MIT-SHM (e.g. a remote
//     display) the swapchain is used. vsync does not apply to this path (X11 has no vblank to wait for).
//
// Everything Vulkan-generic (swapchain, render passes, readback) is render's; this file is editor glue.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "render/context.hpp"
#include "render/gpu_resources.hpp"
#include "render/headless.hpp"
#include "render/swapchain.hpp"
#include "render/vk_handle.hpp"

struct ImDrawData;

namespace orogen::ui {

class Window;
class ShmPresenter;

struct ViewportBlit {
  const render::GpuImage* image = nullptr;  // colour image in SHADER_READ_ONLY_OPTIMAL (OffscreenTarget)
  std::int32_t x = 0, y = 0, width = 0, height = 0;  // destination rectangle in framebuffer pixels
  bool coversRest = false;  // the UI draws opaque panels over everything outside the rectangle (no clear)
};

class WindowRenderer {
 public:
  // Throws render::VulkanError (the editor's top level reports it); nothing created before a failure leaks.
  WindowRenderer(const render::Context& ctx, Window& window, bool vsync);
  ~WindowRenderer();
  WindowRenderer(const WindowRenderer&) = delete;
  WindowRenderer& operator=(const WindowRenderer&) = delete;

  // Null when no frame can be drawn now (minimised, swapchain being recreated): skip this frame.
  VkCommandBuffer beginFrame();
  // Finishes the frame begun by beginFrame(). With `screenshot`, waits and copies the presented picture
  // (the whole window, UI included) into it. `second`: another picture beside the first (the comparison's
  // side-by-side view).
  void endFrame(ImDrawData* drawData, const ViewportBlit& blit, const float clearColor[3],
                render::Image* screenshot = nullptr, const ViewportBlit* second = nullptr);

  VkExtent2D extent() const;
  // The window's colour format: render the viewport image in it so endFrame() copies instead of blitting.
  VkFormat colorFormat() const;
  void setVsync(bool vsync);
  // Milliseconds beginFrame() waited for the previous frame's GPU work (Info panel).
  double lastGpuMilliseconds() const { return lastGpuMs_; }
  // True when frames go through MIT-SHM instead of a Vulkan swapchain.
  bool softwarePresent() const { return shm_ != nullptr; }

 private:
  void recordViewportBlit(VkCommandBuffer cmd, VkImage target, VkExtent2D extent, VkFormat format,
                          const ViewportBlit& blit, const float clearColor[3], const ViewportBlit* second);
  void recordCopy(VkCommandBuffer cmd, VkImage target, VkExtent2D extent, VkFormat format, const ViewportBlit& blit);
  void ensureSoftwareTarget(VkExtent2D extent);
  void destroySoftwareTarget();
  void presentSoftware(render::Image* screenshot);
  void warmUpScaledBlit();

  const render::Context& ctx_;
  Window& window_;
  bool vsync_;
  std::unique_ptr<ShmPresenter> shm_;          // software present; null: the swapchain
  std::unique_ptr<render::Swapchain> swapchain_;
  render::Swapchain::Frame frame_;
  VkExtent2D requested_{0, 0};  // framebuffer size the swapchain was last made for
  // Software present: the window's picture (colour + depth), its pass and a host copy of it (owners, destroyed
  // in reverse order).
  struct Software {
    render::GpuImage color, depth;
    render::UniqueRenderPass pass;  // overlay: colour LOAD from TRANSFER_DST, ends in TRANSFER_SRC
    render::UniqueFramebuffer framebuffer;
    render::GpuBuffer pixels;  // host-visible readback, B G R A rows
    render::UniqueCommandBuffer cmd;
    render::UniqueFence fence;
    VkExtent2D extent{0, 0};
  } sw_;
  render::UniqueDescriptorPool imguiPool_;
  // ImGui_ImplVulkan_Shutdown() once initialised; declared after the pool so it runs before the pool goes.
  struct ImGuiBackend {
    bool ready = false;
    ImGuiBackend() = default;
    ImGuiBackend(const ImGuiBackend&) = delete;
    ImGuiBackend& operator=(const ImGuiBackend&) = delete;
    ~ImGuiBackend();
  } imgui_;
  bool recreate_ = false;
  bool frameOpen_ = false;
  double lastGpuMs_ = 0.0;
};

}  // namespace orogen::ui
