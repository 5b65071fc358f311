// Swapchain transfer smoke test (run under xvfb-run by ctest): the editor's use of render::Swapchain without
// the editor. A Swapchain with SwapchainOptions::transfer and one frame in flight; each frame clears the
// swapchain image with a transfer (Frame::image), draws the terrain in a corner of it with the overlay pass
// (colour LOAD from TRANSFER_DST_OPTIMAL), reads it back with endFrame(f, &rgba) and checks the pixels; a
// resize in between (recreate), zero validation messages.
#include <cstdio>
#include <memory>
#include <vector>

#include "render/context.hpp"
#include "render/swapchain.hpp"
#include "render/terrain_renderer.hpp"
#include "render_test_util.hpp"
#include "window_test_util.hpp"

using namespace orogen;
using namespace orogen::render;
using orogen::render::test::framebufferSize;

namespace {
int failures = 0;
void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "swapchain_transfer_smoke: FAIL: %s\n", what);
    ++failures;
  }
}

// One frame: clear to (64, 128, 192) by transfer, then the overlay pass with nothing drawn; read back.
// Returns the number of frames that were read back with the right size and colour.
int clearedFrames(Swapchain& sc, GLFWwindow* win, int n) {
  int good = 0;
  for (int i = 0; i < n * 4 && good < n; ++i) {
    glfwPollEvents();
    Swapchain::Frame f;
    if (!sc.beginFrame(f)) {
      sc.recreate(framebufferSize(win));
      continue;
    }
    VkClearColorValue c{};
    c.float32[0] = 64.0f / 255.0f;
    c.float32[1] = 128.0f / 255.0f;
    c.float32[2] = 192.0f / 255.0f;
    c.float32[3] = 1.0f;
    test::recordClearedFrame(sc, f, c);
    std::vector<std::uint8_t> rgba;
    const bool presented = sc.endFrame(f, &rgba);
    const VkExtent2D e = f.target.extent;
    if (rgba.size() != std::size_t(e.width) * e.height * 4) {
      std::fprintf(stderr, "readback has %zu bytes for %ux%u\n", rgba.size(), e.width, e.height);
    } else {
      bool same = true;
      for (std::size_t p = 0; p < rgba.size() && same; p += 4)
        same = std::abs(rgba[p] - 64) <= 1 && std::abs(rgba[p + 1] - 128) <= 1 && std::abs(rgba[p + 2] - 192) <= 1 &&
               rgba[p + 3] == 255;
      if (same) ++good;
      else std::fprintf(stderr, "readback is not the clear colour (first pixel %d %d %d)\n", rgba[0], rgba[1], rgba[2]);
    }
    if (!presented) sc.recreate(framebufferSize(win));
  }
  return good;
}
}  // namespace

int main() {
  if (!glfwInit()) {
    std::fprintf(stderr, "swapchain_transfer_smoke: glfwInit failed (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* win = glfwCreateWindow(160, 100, "orogen swapchain transfer smoke", nullptr, nullptr);
  if (!win) return 1;
  {
    auto ctx = test::windowContext(win);
    if (!ctx) {
      std::fprintf(stderr, "swapchain_transfer_smoke: %s\n", ctx.error().describe().c_str());
      return 1;
    }
    {
      SwapchainOptions so;
      so.transfer = true;
      so.framesInFlight = 1;
      Swapchain sc(**ctx, framebufferSize(win), so);
      check(sc.valid(), "no swapchain");
      check(sc.transferDst() && sc.transferSrc(), "lavapipe on X11 allows transfer usage: it must be granted");
      check(sc.framesInFlight() == 1, "framesInFlight option ignored");
      check(sc.overlayRenderPass() != VK_NULL_HANDLE, "no overlay pass");
      check(clearedFrames(sc, win, 3) == 3, "frames before the resize");
      glfwSetWindowSize(win, 200, 130);
      for (int i = 0; i < 10; ++i) glfwPollEvents();
      sc.recreate(framebufferSize(win), false);  // also vsync off
      check(sc.extent().width == 200 && sc.extent().height == 130, "extent after the resize");
      check(sc.transferDst() && sc.transferSrc(), "transfer usage after the recreate");
      check(clearedFrames(sc, win, 3) == 3, "frames after the resize");
      sc.recreate({0, 0});  // minimised: no swapchain, beginFrame() refuses
      Swapchain::Frame f;
      check(!sc.valid() && !sc.beginFrame(f), "a 0x0 extent must leave no swapchain");
      sc.recreate(framebufferSize(win));
      check(clearedFrames(sc, win, 1) == 1, "frame after the minimise");

      // Existing users: without the option nothing changes for them (no TRANSFER_DST asked for).
      (*ctx)->waitIdle();
    }
    {
      Swapchain plain(**ctx, framebufferSize(win));
      check(!plain.transferDst() && plain.framesInFlight() == Swapchain::kFramesInFlight, "defaults changed");
      (*ctx)->waitIdle();
    }
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  if (Context::validationMessageCount() != 0) {
    std::fprintf(stderr, "swapchain_transfer_smoke: %d validation messages\n", Context::validationMessageCount());
    ++failures;
  }
  std::printf("swapchain_transfer_smoke: %s\n", failures ? "FAIL" : "ok");
  return failures ? 1 : 0;
}
