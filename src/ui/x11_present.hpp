// ShmPresenter: shows CPU-side pixels in an X11 window through MIT-SHM.
//
// Why: with a software Vulkan device (lavapipe) the picture is in host memory anyway, and Mesa 22's X11
// present for software devices sends every frame through the X socket while faulting the image memory in
// again (about 20 ms per 1600x900 frame here). Putting the same pixels from a shared-memory segment costs
// about 1.5 ms. WindowRenderer uses this for CPU devices on X11 and the Vulkan swapchain everywhere else.
//
// This is the only file that includes Xlib. Threads: the thread that runs the GLFW event loop (it shares
// GLFW's Display connection).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace orogen::ui {

class ShmPresenter {
 public:
  // `display`: the X Display* (glfwGetX11Display()), `window`: the X Window. Returns null and sets `why`
  // when the window's visual is not 24-bit BGRX TrueColor, the server has no MIT-SHM, or the segment cannot
  // be attached (e.g. a remote display).
  static std::unique_ptr<ShmPresenter> create(void* display, unsigned long window, std::string& why);
  ~ShmPresenter();
  ShmPresenter(const ShmPresenter&) = delete;
  ShmPresenter& operator=(const ShmPresenter&) = delete;

  // Pixels to fill for a width x height frame: rows of width * 4 bytes, B G R X in memory (the layout of
  // VK_FORMAT_B8G8R8A8_UNORM). Waits until the server has read the previous frame. Null if the segment for
  // this size cannot be made (the reason goes to stderr once).
  std::uint8_t* pixels(std::uint32_t width, std::uint32_t height);
  // Puts the frame filled through pixels() into the window (asynchronous; returns at once).
  void present();

 private:
  ShmPresenter() = default;
  bool allocate(std::uint32_t width, std::uint32_t height);
  void release();

  void* display_ = nullptr;  // Display*
  unsigned long window_ = 0;
  void* visual_ = nullptr;  // Visual*
  int depth_ = 24;
  void* gc_ = nullptr;     // GC
  void* image_ = nullptr;  // XImage*
  struct Segment;
  std::unique_ptr<Segment> segment_;
  std::uint32_t width_ = 0, height_ = 0;
  bool pending_ = false;  // a put was sent that the server may still be reading
};

}  // namespace orogen::ui
