// The only file that includes GLFW (docs/architecture.md: platform glue thin and in one place).
#include "ui/platform.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>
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
  if (const char* steps = std::getenv("OROGEN_TEST_INPUT")) {
    std::string all = steps, step;
    for (std::size_t a = 0; a <= all.size(); ++a) {
      if (a == all.size() || all[a] == ';') {
        const auto b = step.find_first_not_of(' '), e = step.find_last_not_of(' ');
        if (b != std::string::npos) {
          // A key press or a double-click spans frames (ImGui reads key and button state once per frame).
          const std::string one = step.substr(b, e - b + 1);
          if (one == "click2") {
            for (const char* s2 : {"down 1", "up 1", "down 1", "up 1"}) window->testInput_.push_back(s2);
          } else if (one.rfind("type ", 0) == 0) {  // "type terrace": one key press per letter
            for (char ch : one.substr(5)) {
              window->testInput_.push_back(std::string("keydown ") + ch);
              window->testInput_.push_back(std::string("keyup ") + ch);
            }
          } else if (one.rfind("key ", 0) == 0) {
            window->testInput_.push_back("keydown " + one.substr(4));
            window->testInput_.push_back("keyup " + one.substr(4));
          } else if (one.rfind("ctrl ", 0) == 0) {  // "ctrl z": the key with Control held
            for (const std::string& s2 : {std::string("ctrldown"), "keydown " + one.substr(5), "keyup " + one.substr(5),
                                          std::string("ctrlup")})
              window->testInput_.push_back(s2);
          } else {
            window->testInput_.push_back(one);
          }
        }
        step.clear();
      } else {
        step += all[a];
      }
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

namespace {
// Sends one synthetic button event (press or release) to `w` at the pointer's position.
void sendButton(Display* d, ::Window w, unsigned button, bool press) {
  ::Window root = 0, child = 0;
  int rx = 0, ry = 0, x = 0, y = 0;
  unsigned mask = 0;
  XQueryPointer(d, w, &root, &child, &rx, &ry, &x, &y, &mask);
  XEvent ev{};
  ev.xbutton.type = press ? ButtonPress : ButtonRelease;
  ev.xbutton.display = d;
  ev.xbutton.window = w;
  ev.xbutton.root = root;
  ev.xbutton.time = CurrentTime;
  ev.xbutton.x = x;
  ev.xbutton.y = y;
  ev.xbutton.x_root = rx;
  ev.xbutton.y_root = ry;
  ev.xbutton.button = button;
  ev.xbutton.same_screen = True;
  XSendEvent(d, w, True, press ? ButtonPressMask : ButtonReleaseMask, &ev);
}
void sendKey(Display* d, ::Window w, KeySym sym, bool press) {
  XEvent ev{};
  ev.xkey.type = press ? KeyPress : KeyRelease;
  ev.xkey.display = d;
  ev.xkey.window = w;
  ev.xkey.root = DefaultRootWindow(d);
  ev.xkey.time = CurrentTime;
  ev.xkey.keycode = XKeysymToKeycode(d, sym);
  ev.xkey.same_screen = True;
  XSendEvent(d, w, True, press ? KeyPressMask : KeyReleaseMask, &ev);
}
}  // namespace

void Window::applyTestInput() {
  if (testInputNext_ >= testInput_.size()) return;
  const std::string step = testInput_[testInputNext_++];
  Display* d = glfwGetX11Display();
  const ::Window w = d ? glfwGetX11Window(win(handle_)) : 0;
  if (!w) {
    std::fprintf(stderr, "orogen: warning: OROGEN_TEST_INPUT needs an X11 window\n");
    testInputNext_ = testInput_.size();
    return;
  }
  int a = 0, b = 0;
  char c = 0;
  if (std::sscanf(step.c_str(), "move %d %d", &a, &b) == 2) {
    XWarpPointer(d, None, w, 0, 0, 0, 0, a, b);  // the server moves the pointer: MotionNotify + XQueryPointer
  } else if (std::sscanf(step.c_str(), "down %d", &a) == 1 && a >= 1 && a <= 3) {
    sendButton(d, w, unsigned(a), true);
  } else if (std::sscanf(step.c_str(), "up %d", &a) == 1 && a >= 1 && a <= 3) {
    sendButton(d, w, unsigned(a), false);
  } else if (std::sscanf(step.c_str(), "wheel %d", &a) == 1) {
    for (int i = 0; i < std::abs(a); ++i) {  // X11 wheel: buttons 4 (up, zoom in) and 5 (down)
      sendButton(d, w, a > 0 ? 4u : 5u, true);
      sendButton(d, w, a > 0 ? 4u : 5u, false);
    }
  } else if (step == "ctrldown" || step == "ctrlup") {
    sendKey(d, w, XK_Control_L, step == "ctrldown");
  } else if ((std::sscanf(step.c_str(), "keydown %c", &c) == 1 || std::sscanf(step.c_str(), "keyup %c", &c) == 1) &&
             std::isalpha(static_cast<unsigned char>(c))) {
    // A letter, or an X keysym name: "key Delete", "key Return".
    const std::string name = step.substr(step.find(' ') + 1);
    const KeySym sym = XStringToKeysym(name.size() == 1 ? std::string(1, char(std::tolower(c))).c_str() : name.c_str());
    if (sym == NoSymbol) std::fprintf(stderr, "orogen: warning: OROGEN_TEST_INPUT: no key \"%s\"\n", name.c_str());
    else sendKey(d, w, sym, step.rfind("keydown", 0) == 0);
  } else if (step != "wait") {
    std::fprintf(stderr, "orogen: warning: OROGEN_TEST_INPUT: cannot read step \"%s\"\n", step.c_str());
  }
  XFlush(d);
  std::fprintf(stderr, "orogen: test input %s\n", step.c_str());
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
