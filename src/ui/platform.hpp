// The editor's window (GLFW). platform_glfw.cpp is the only file that includes GLFW; everything else sees
// this small interface. Also owns the ImGui GLFW backend (input, cursor, clipboard).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace orogen::ui {

// Key codes for ImGui::IsKeyPressed with the GLFW backend (io.KeysDown is indexed by GLFW key codes, which
// are ASCII for letters and digits).
namespace key {
inline constexpr int kF = 'F', kN = 'N', kO = 'O', kS = 'S', kY = 'Y', kZ = 'Z', kQ = 'Q';
inline constexpr int kF12 = 301, kEscape = 256;
}  // namespace key

class Window {
 public:
  // Creates a resizable window without a GL context. Errors: no display, GLFW without Vulkan support.
  static Result<std::unique_ptr<Window>> create(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  static bool displayAvailable();  // DISPLAY or WAYLAND_DISPLAY set
  static std::vector<std::string> requiredInstanceExtensions();  // after create()
  VkResult createSurface(VkInstance instance, VkSurfaceKHR* surface) const;

  void initImGui();      // ImGui_ImplGlfw_InitForVulkan (after ImGui::CreateContext)
  void shutdownImGui();
  void newImGuiFrame();

  // Waits for input or for `timeoutSeconds` (< 0: forever; 0: just polls).
  void waitEvents(double timeoutSeconds);
  static void postEmptyEvent();  // wakes waitEvents() from any thread
  bool shouldClose() const;
  void setShouldClose(bool close);
  void setTitle(const std::string& title);
  void framebufferSize(int& width, int& height) const;  // pixels; 0x0 when minimised
  void windowSize(int& width, int& height) const;       // screen coordinates (saved in the settings)
  float contentScale() const;                           // HiDPI factor (1 on a normal screen)
  bool iconified() const;
  // The X11 Display* and Window of this window; false on other window systems.
  bool x11Handles(void*& display, unsigned long& window) const;

  // Test hook for the GUI tests (tests/ui/gui_resize.sh): with OROGEN_TEST_WINDOW_SIZES="WxH,WxH,..." in the
  // environment at create(), each call resizes the window to the next size in the list (screen
  // coordinates), printing "orogen: test resize to WxH" on stderr, until the list is used up. Without the
  // variable it does nothing. The WindowRenderer calls it at the start of each frame.
  void applyTestResize();
  // Test hook for tests/ui/gui_camera.sh: with OROGEN_TEST_INPUT="STEP; STEP; ..." at create(), each call
  // (once per frame) feeds the next step to the window as real X11 input, so it goes through GLFW, the ImGui
  // backend and the camera controller like a person's: "move X Y" (pointer to window pixel X,Y), "down B" /
  // "up B" (button 1 left, 2 middle, 3 right), "wheel N" (N notches, > 0 zooms in), "click2" (a
  // double-click of button 1), "key C" (a letter key, or an X keysym name: "key Delete"), "type WORD" (one key
  // per letter), "ctrl C" (the key with Control held), "wait" (nothing this frame). X11 only.
  void applyTestInput();
  bool testInputPending() const { return testInputNext_ < testInput_.size(); }

 private:
  Window() = default;
  void* handle_ = nullptr;  // GLFWwindow*
  bool imgui_ = false;
  std::vector<std::pair<int, int>> testSizes_;  // OROGEN_TEST_WINDOW_SIZES, next first
  std::size_t testSizeNext_ = 0;
  std::vector<std::string> testInput_;  // OROGEN_TEST_INPUT steps
  std::size_t testInputNext_ = 0;
};

}  // namespace orogen::ui
