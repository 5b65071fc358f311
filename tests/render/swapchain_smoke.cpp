// Swapchain smoke test (run under xvfb-run by ctest): a GLFW window, a Context with its surface, a few frames
// of the terrain, a resize (recreate), more frames, clean shutdown with zero validation messages.
#include <cstdio>
#include <memory>

#include "render/context.hpp"
#include "render/swapchain.hpp"
#include "render/terrain_renderer.hpp"
#include "render_test_util.hpp"
#include "window_test_util.hpp"

using namespace orogen;
using namespace orogen::render;
using orogen::render::test::framebufferSize;

namespace {
int drawFrames(Swapchain& sc, TerrainRenderer& r, GLFWwindow* win, int n) {
  int presented = 0;
  for (int i = 0; i < n * 4 && presented < n; ++i) {
    glfwPollEvents();
    Swapchain::Frame f;
    if (!sc.beginFrame(f)) {
      sc.recreate(framebufferSize(win));
      continue;
    }
    r.record(f.cmd, f.target, ViewSettings{});
    if (sc.endFrame(f)) ++presented;
    else sc.recreate(framebufferSize(win));
  }
  return presented;
}
}  // namespace

int main() {
  if (!glfwInit()) {
    std::fprintf(stderr, "swapchain_smoke: glfwInit failed (no display?)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* win = glfwCreateWindow(320, 200, "orogen swapchain smoke", nullptr, nullptr);
  if (!win) return 1;
  int result = 0;
  {
    auto ctx = test::windowContext(win);
    if (!ctx) {
      std::fprintf(stderr, "swapchain_smoke: %s\n", ctx.error().describe().c_str());
      return 1;
    }
    {
      Swapchain sc(**ctx, framebufferSize(win));
      TerrainRenderer r(**ctx);
      r.setTerrain(test::syntheticTerrain(65), MeshOptions{}, 1.0f);
      const int a = drawFrames(sc, r, win, 3);
      glfwSetWindowSize(win, 400, 260);
      for (int i = 0; i < 10; ++i) glfwPollEvents();
      sc.recreate(framebufferSize(win));
      const int b = drawFrames(sc, r, win, 3);
      std::printf("presented %d + %d frames, extent now %ux%u\n", a, b, sc.extent().width, sc.extent().height);
      if (a != 3 || b != 3) result = 1;
      (*ctx)->waitIdle();
    }
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  if (Context::validationMessageCount() != 0) {
    std::fprintf(stderr, "swapchain_smoke: %d validation messages\n", Context::validationMessageCount());
    result = 1;
  }
  return result;
}
