// The only file that includes GLFW (docs/architecture.md: platform glue thin and in one place).
#include "ui/platform.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace orogen::ui {

namespace {
GLFWwindow* win(void* h) { return static_cast<GLFWwindow*>(h); }

std::string& lastGlfwError() {
  static std::string e;
  return e;
}
void onGlfwError(int code, const char* description) {
  lastGlfwError() = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}
}  // namespace

bool Window::displayAvailable() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

Result<std::unique_ptr<Window>> Window::create(int width, int height, const std::string& title) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) return Error("cannot open a window: " + lastGlfwError());
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    return Error("cannot open a window: GLFW found no Vulkan loader/driver (install mesa-vulkan-drivers)");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    glfwTerminate();
    return Error("cannot open a window: " + lastGlfwError());
  }
  std::unique_ptr<Window> window(new Window());
  window->handle_ = w;
  if (const char* sizes = std::getenv("OROGEN_TEST_WINDOW_SIZES")) {
    const char* p = sizes;
    while (*p) {
      int sw = 0, sh = 0, used = 0;
      if (std::sscanf(p, "%dx%d%n", &sw, &sh, &used) != 2 || sw <= 0 || sh <= 0) {
        std::fprintf(stderr, "orogen: warning: OROGEN_TEST_WINDOW_SIZES: cannot read \"%s\"\n", p);
        break;
      }
      window->testSizes_.emplace_back(sw, sh);
      p += used;
      if (*p == ',') ++p;
    }
  }
  return window;
}

Window::~Window() {
  if (imgui_) shutdownImGui();
  if (handle_) glfwDestroyWindow(win(handle_));
  glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
  std::uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  std::vector<std::string> out;
  for (std::uint32_t i = 0; i < n; ++i) out.emplace_back(names[i]);
  return out;
}

VkResult Window::createSurface(VkInstance instance, VkSurfaceKHR* surface) const {
  return glfwCreateWindowSurface(instance, win(handle_), nullptr, surface);
}

void Window::initImGui() {
  ImGui_ImplGlfw_InitForVulkan(win(handle_), true);
  imgui_ = true;
}

void Window::shutdownImGui() {
  if (!imgui_) return;
  ImGui_ImplGlfw_Shutdown();
  imgui_ = false;
}

void Window::newImGuiFrame() { ImGui_ImplGlfw_NewFrame(); }

void Window::waitEvents(double timeoutSeconds) {
  if (timeoutSeconds == 0.0)
    glfwPollEvents();
  else if (timeoutSeconds < 0.0)
    glfwWaitEvents();
  else
    glfwWaitEventsTimeout(timeoutSeconds);
}

void Window::postEmptyEvent() { glfwPostEmptyEvent(); }
bool Window::shouldClose() const { return glfwWindowShouldClose(win(handle_)); }
void Window::setShouldClose(bool close) { glfwSetWindowShouldClose(win(handle_), close ? GLFW_TRUE : GLFW_FALSE); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(win(handle_), title.c_str()); }
void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(win(handle_), &width, &height); }
void Window::windowSize(int& width, int& height) const { glfwGetWindowSize(win(handle_), &width, &height); }
bool Window::iconified() const { return glfwGetWindowAttrib(win(handle_), GLFW_ICONIFIED) != 0; }

void Window::applyTestResize() {
  if (testSizeNext_ >= testSizes_.size()) return;
  const auto [w, h] = testSizes_[testSizeNext_++];
  std::fprintf(stderr, "orogen: test resize to %dx%d\n", w, h);
  glfwSetWindowSize(win(handle_), w, h);  // X11: framebufferSize() asks the server, so it sees the new size
}

float Window::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(win(handle_), &x, &y);
  return x > 0.0f ? x : 1.0f;
}

bool Window::x11Handles(void*& display, unsigned long& window) const {
  display = glfwGetX11Display();
  window = display ? static_cast<unsigned long>(glfwGetX11Window(win(handle_))) : 0;
  return display && window;
}

}  // namespace orogen::ui
