// Window-path failure injection (run under xvfb-run by ctest): a windowed Context (instance, messenger,
// surface, device, pool), a transfer-capable Swapchain (passes, frame slots, swapchain, depth image, views,
// framebuffers, semaphores) and one frame with a readback, with the i-th Vulkan object creation failing
// (render/vk_handle.hpp) for i = 1, 2, ... until the run succeeds. Each failure: one error line naming the
// step, zero validation messages (leaks are reported at vkDestroyDevice / vkDestroyInstance), no crash.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/context.hpp"
#include "render/swapchain.hpp"
#include "render/vk_handle.hpp"
#include "render_test_util.hpp"
#include "window_test_util.hpp"

using namespace orogen;
using namespace orogen::render;
using orogen::render::test::framebufferSize;

namespace {
int failures = 0;
void fail(int at, const std::string& what) {
  std::fprintf(stderr, "swapchain_fault_smoke: FAIL at OROGEN_TEST_FAIL_AT=%d: %s\n", at, what.c_str());
  ++failures;
}

// One frame cleared by transfer and read back; false when the swapchain wanted recreating.
bool oneFrame(Swapchain& sc) {
  Swapchain::Frame f;
  if (!sc.beginFrame(f)) return false;
  test::recordClearedFrame(sc, f, VkClearColorValue{});
  std::vector<std::uint8_t> rgba;
  return sc.endFrame(f, &rgba) && !rgba.empty();
}

// The error reported with creation `at` failing, or nullopt on success.
std::optional<std::string> attempt(GLFWwindow* win, int at) {
  faultinject::failAt(at);
  auto ctx = test::windowContext(win);
  if (!ctx) return ctx.error().describe();
  try {
    SwapchainOptions so;
    so.transfer = true;
    so.framesInFlight = 1;
    Swapchain sc(**ctx, framebufferSize(win), so);
    for (int i = 0; i < 4 && !oneFrame(sc); ++i) sc.recreate(framebufferSize(win));
    (*ctx)->waitIdle();
  } catch (const VulkanError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}
}  // namespace

int main() {
  if (!glfwInit()) {
    std::fprintf(stderr, "swapchain_fault_smoke: glfwInit failed (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* win = glfwCreateWindow(96, 64, "orogen swapchain fault smoke", nullptr, nullptr);
  if (!win) return 1;
  int points = 0;
  bool succeeded = false;
  for (int at = 1; at < 200 && !succeeded; ++at) {
    const int before = Context::validationMessageCount();
    const std::optional<std::string> error = attempt(win, at);
    const bool fired = faultinject::fired();
    faultinject::failAt(0);
    if (Context::validationMessageCount() != before) fail(at, "validation messages (a leak?): see the 'vulkan:' lines");
    if (!fired) {
      if (error) fail(at, "nothing was injected but the run failed: " + *error);
      succeeded = true;
      break;
    }
    ++points;
    if (!error) {
      fail(at, "the failure was not reported");
      continue;
    }
    if (error->find('\n') != std::string::npos) fail(at, "not one line: " + *error);
    if (error->find("VK_ERROR_") == std::string::npos) fail(at, "does not name the VkResult: " + *error);
    if (error->find("vkCreate") == std::string::npos && error->find("vkAllocate") == std::string::npos &&
        error->find("window surface") == std::string::npos)
      fail(at, "does not name the failed step: " + *error);
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  if (!succeeded) fail(0, "no run succeeded");
  // instance, messenger, surface, device, pool; 3 passes, cmd/fence/semaphore x2, swapchain, depth (3), and
  // per image a view, a framebuffer and a semaphore; the readback buffer (2)
  if (points < 20) fail(0, "only " + std::to_string(points) + " failure points");
  std::printf("swapchain_fault_smoke: %d failure points, %s\n", points, failures ? "FAIL" : "ok");
  return failures ? 1 : 0;
}
