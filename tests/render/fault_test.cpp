// Failure injection (render/vk_handle.hpp): the i-th Vulkan object creation fails as if the driver had
// returned an error, for every i until the run needs fewer creations than i. Each failure must come back as
// one error line naming the step, leave zero validation messages (the layer reports every object still alive
// at vkDestroyDevice / vkDestroyInstance, so any leak shows up) and not crash. Lavapipe, validation on.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/render_target.hpp"
#include "render/terrain_renderer.hpp"
#include "render/vk_handle.hpp"
#include "render_test_util.hpp"

namespace orogen::render::test {
namespace {

ContextOptions validatedOptions() {
  setenv("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  setenv("XDG_RUNTIME_DIR", OROGEN_TEST_XDG_DIR, 0);
  ContextOptions o;
  o.validation = true;
  o.log = [](const std::string&) {};
  return o;
}

// A Context made with the hook disarmed (for sweeps that start after it).
std::unique_ptr<Context> makeContext() {
  faultinject::failAt(0);
  auto r = Context::create(validatedOptions());
  if (!r) {
    ADD_FAILURE() << "cannot create a Vulkan context: " << r.error().describe();
    return nullptr;
  }
  return std::move(r.value());
}

RenderRequest smallRequest() {
  RenderRequest req;
  req.width = 32;
  req.height = 24;
  return req;
}

// One attempt with creation `failAt` failing: returns the error it reported, or nullopt when it succeeded.
// The attempt arms the hook itself (after any unarmed set-up) with faultinject::failAt(failAt) and must have
// destroyed every Vulkan object, its Context included, when it returns.
using Attempt = std::function<std::optional<std::string>(int failAt)>;

// Runs `attempt` for failAt = 1, 2, ... until one succeeds; checks each failure. Returns the number of
// failure points seen.
int sweep(const char* name, const Attempt& attempt) {
  int points = 0;
  for (int i = 1; i < 1000; ++i) {
    SCOPED_TRACE(std::string(name) + ": OROGEN_TEST_FAIL_AT=" + std::to_string(i));
    const int before = Context::validationMessageCount();
    const std::optional<std::string> error = attempt(i);
    const bool fired = faultinject::fired();
    faultinject::failAt(0);
    EXPECT_EQ(Context::validationMessageCount() - before, 0)
        << "validation messages after a failure at creation " << i << " (a leak?): see the 'vulkan:' lines";
    if (!fired) {
      EXPECT_FALSE(error.has_value()) << "no failure was injected but the attempt failed: " << *error;
      break;
    }
    ++points;
    if (error && std::getenv("OROGEN_TEST_VERBOSE")) std::printf("  %d: %s\n", i, error->c_str());
    if (!error) {
      ADD_FAILURE() << "creation " << i << " failed but the attempt reported success";
      continue;
    }
    EXPECT_FALSE(error->empty());
    EXPECT_EQ(error->find('\n'), std::string::npos) << "not one line: " << *error;
    EXPECT_NE(error->find("VK_ERROR_"), std::string::npos) << "does not name the result: " << *error;
    // Names the step: a Vulkan entry point (vkCreate*, vkAllocate*) or the window surface.
    EXPECT_TRUE(error->find("vkCreate") != std::string::npos || error->find("vkAllocate") != std::string::npos)
        << "does not name the failed step: " << *error;
  }
  std::printf("%s: %d failure points, each released everything\n", name, points);
  return points;
}

TEST(FaultInjection, ContextCreation) {
  const int points = sweep("Context::create", [](int failAt) -> std::optional<std::string> {
    faultinject::failAt(failAt);
    auto r = Context::create(validatedOptions());
    if (!r) return r.error().describe();
    return std::nullopt;
  });
  // instance, debug messenger, device, command pool
  EXPECT_GE(points, 4);
}

TEST(FaultInjection, OffscreenTarget) {
  const int points = sweep("OffscreenTarget", [](int failAt) -> std::optional<std::string> {
    auto ctx = makeContext();
    if (!ctx) return "no context";
    faultinject::failAt(failAt);
    try {
      OffscreenTarget target(*ctx, 16, 16);
      ctx->submitAndWait([&](VkCommandBuffer cmd) {  // a clear pass, so the colour image has its layout
        VkClearValue clears[2]{};
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo bi{};
        bi.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
        bi.renderPass = target.target().clearPass;
        bi.framebuffer = target.target().framebuffer;
        bi.renderArea = {{0, 0}, target.target().extent};
        bi.clearValueCount = 2;
        bi.pClearValues = clears;
        vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
        vkCmdEndRenderPass(cmd);
      });
      if (target.readback().size() != 16 * 16 * 4) return std::string("readback has the wrong size");
    } catch (const VulkanError& e) {
      return std::string(e.what());
    }
    return std::nullopt;
  });
  // colour and depth (image, memory, view each), two passes, the framebuffer, two submits, readback staging
  EXPECT_GE(points, 15);
}

TEST(FaultInjection, TerrainRendererAndPipelines) {
  const int points = sweep("TerrainRenderer", [](int failAt) -> std::optional<std::string> {
    auto ctx = makeContext();
    if (!ctx) return "no context";
    faultinject::failAt(failAt);
    try {
      TerrainRenderer r(*ctx);
      r.preparePipelines(VK_FORMAT_R8G8B8A8_UNORM, ctx->deviceInfo().depthFormat);
    } catch (const VulkanError& e) {
      return std::string(e.what());
    }
    return std::nullopt;
  });
  // set layout, pipeline layout, pool, set, two samplers, three modules, uniforms, compat pass, pipeline(s)
  EXPECT_GE(points, 12);
}

TEST(FaultInjection, WholeHeadlessRender) {
  // From the instance to the read-back picture: what `orogen render` does.
  const Heightmap map = syntheticTerrain(33);
  int succeeded = 0;
  const int points = sweep("Context + renderOffscreen", [&](int failAt) -> std::optional<std::string> {
    faultinject::failAt(failAt);
    auto r = Context::create(validatedOptions());
    if (!r) return r.error().describe();
    try {
      const RenderResult res = renderOffscreen(**r, map, smallRequest());
      if (res.image.rgba.size() == std::size_t(32) * 24 * 4) ++succeeded;
    } catch (const VulkanError& e) {
      return std::string(e.what());
    }
    return std::nullopt;
  });
  EXPECT_GE(points, 30);
  EXPECT_EQ(succeeded, 1) << "the run without a failure drew a picture";
}

TEST(FaultInjection, ByStepName) {
  auto ctx = makeContext();
  ASSERT_TRUE(ctx);
  const int before = Context::validationMessageCount();
  faultinject::failAtName("vkCreateGraphicsPipelines");
  std::string error;
  try {
    TerrainRenderer r(*ctx);
    r.preparePipelines(VK_FORMAT_R8G8B8A8_UNORM, ctx->deviceInfo().depthFormat);
  } catch (const VulkanError& e) {
    error = e.what();
  }
  EXPECT_TRUE(faultinject::fired());
  faultinject::failAt(0);
  EXPECT_NE(error.find("vkCreateGraphicsPipelines"), std::string::npos) << error;
  EXPECT_NE(error.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << error;
  ctx.reset();
  EXPECT_EQ(Context::validationMessageCount() - before, 0);
}

}  // namespace
}  // namespace orogen::render::test
