#include "render_test_util.hpp"

#include "io/export.hpp"

#include <cstdlib>
#include <filesystem>

namespace orogen::render::test {
namespace {

std::unique_ptr<Context>& holder() {
  static std::unique_ptr<Context> ctx;
  return ctx;
}

// Destroys the Context after the last test and fails the run on any validation message (leaks show at
// vkDestroyDevice / vkDestroyInstance).
class ValidationEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    holder().reset();
    EXPECT_EQ(Context::validationMessageCount(), 0) << "Vulkan validation messages were printed (see 'vulkan:' lines)";
  }
};

const bool kRegistered = [] {
  ::testing::AddGlobalTestEnvironment(new ValidationEnvironment);
  return true;
}();

}  // namespace

Context& context() {
  auto& ctx = holder();
  if (!ctx) {
    // Pin lavapipe and keep the loader quiet, unless the caller chose otherwise.
    setenv("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
    setenv("XDG_RUNTIME_DIR", OROGEN_TEST_XDG_DIR, 0);
    ContextOptions o;
    o.validation = true;
    o.log = [](const std::string&) {};
    auto r = Context::create(o);
    if (!r) {
      ADD_FAILURE() << "cannot create a Vulkan context: " << r.error().describe();
      std::abort();
    }
    ctx = std::move(r.value());
  }
  return *ctx;
}

Heightmap syntheticTerrain(int size, double sizeMetres, double maxHeightMetres) {
  Heightmap map(size, size, WorldExtent{sizeMetres, maxHeightMetres});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = double(x) / double(size - 1), v = double(y) / double(size - 1);
      double h = 0.35 + 0.25 * std::sin(u * 5.1 + 0.3) * std::cos(v * 4.3 - 0.2);
      double amp = 0.12, f = 11.0;
      for (int o = 0; o < 5; ++o) {
        h += amp * std::sin(u * f + 1.7 * o) * std::sin(v * f * 1.13 + 0.9 * o);
        amp *= 0.5;
        f *= 2.03;
      }
      const double ridge = 1.0 - std::fabs(std::sin((u + 0.4 * v) * 7.0));
      h += 0.25 * ridge * ridge * u;
      map.at(x, y) = float(h);
    }
  return map;
}

void maybeSave(const Image& img, const std::string& name) {
  const char* dir = std::getenv("OROGEN_TEST_OUTPUT");
  if (!dir || !*dir) return;
  std::filesystem::create_directories(dir);
  (void)io::writeRgbaPng(std::filesystem::path(dir) / (name + ".png"), int(img.width), int(img.height), img.rgba);
}

}  // namespace orogen::render::test
