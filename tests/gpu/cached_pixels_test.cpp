// Texture cache hits left on disk (GltfLoadOptions::keepCachedPixelsOnDisk, what the app does): the
// uploader reads them from the verified entries straight into staging. On lavapipe, validation on:
// DamagedHelmet (sRGB and linear textures) renders exactly as when the same entries are read into memory;
// an entry shortened in place after the load (the one change its open file cannot hide) gives magenta
// textures and a warning, never a crash or a failed upload.
#include <gtest/gtest.h>

#include <filesystem>

#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "scene/texture_cache.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

namespace fs = std::filesystem;

class CachedPixelsRenderTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    cache_ = fs::path(::testing::TempDir()) / "salamander_cached_pixels" / info->name();
    fs::remove_all(cache_);
  }

  scene::GltfLoadOptions options(bool keepOnDisk) const {
    return {.textureCacheDirectory = cache_ / "textures",
            .keepCachedPixelsOnDisk = keepOnDisk,
            .geometryCacheDirectory = cache_ / "geometry"};
  }

  output::ReadbackImage render(const scene::CpuScene& scene, std::uint32_t view, const std::string& name) {
    TestRender prepared = prepareRender(context(), scene, testSky(), {96, 96}, VK_FORMAT_R8G8B8A8_SRGB);
    EXPECT_TRUE(prepared.session);
    if (!prepared.session) return {};
    renderer::RenderSettings settings;
    settings.debugView = view;
    const renderer::CameraState camera = renderer::frameBounds(scene.bounds, glm::radians(45.0f));
    output::ReadbackImage image = prepared.session->render(1, camera, settings);
    saveForInspection(image, "cached_pixels_" + name);
    return image;
  }

  fs::path cache_;
};

std::size_t imagesOnDisk(const scene::CpuScene& scene) {
  std::size_t count = 0;
  for (const scene::Image& image : scene.images) count += image.cachedPixels ? 1 : 0;
  return count;
}

TEST_F(CachedPixelsRenderTest, DamagedHelmetRendersTheSameFromDiskAsFromMemory) {
  const fs::path path = assetPath("DamagedHelmet/glTF/DamagedHelmet.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto cold = scene::loadGltf(path, options(true));  // decodes and fills the cache
  ASSERT_TRUE(cold.ok()) << cold.error().message;
  EXPECT_EQ(imagesOnDisk(*cold), 0u) << "a miss has its pixels in memory";

  auto onDisk = scene::loadGltf(path, options(true));
  ASSERT_TRUE(onDisk.ok()) << onDisk.error().message;
  ASSERT_EQ(onDisk->images.size(), 5u);
  EXPECT_EQ(imagesOnDisk(*onDisk), onDisk->images.size());
  for (const scene::Image& image : onDisk->images) {
    EXPECT_TRUE(image.rgba8.empty()) << image.name;
    EXPECT_GT(image.cachedPixels->colorSpaces(), 0u) << image.name;
  }
  auto inMemory = scene::loadGltf(path, options(false));
  ASSERT_TRUE(inMemory.ok()) << inMemory.error().message;
  EXPECT_EQ(imagesOnDisk(*inMemory), 0u);

  for (const auto& [view, name] : {std::pair{shared::kViewFinal, "final"}, {shared::kViewAlbedo, "albedo"},
                                   {shared::kViewNormal, "normal"}, {shared::kViewEmissive, "emissive"}}) {
    const output::ReadbackImage fromDisk = render(*onDisk, view, std::string("disk_") + name);
    const output::ReadbackImage fromMemory = render(*inMemory, view, std::string("memory_") + name);
    ASSERT_FALSE(fromDisk.rgba8.empty());
    EXPECT_EQ(fromDisk.rgba8, fromMemory.rgba8) << "the " << name << " view differs";
    // And the cold load's decoded pixels give that image too.
    EXPECT_EQ(render(*cold, view, std::string("cold_") + name).rgba8, fromMemory.rgba8) << name;
  }
}

TEST_F(CachedPixelsRenderTest, AnEntryShortenedAfterTheLoadShowsMagentaAndTheUploadGoesOn) {
  const fs::path path = assetPath("BoxTextured/glTF/BoxTextured.gltf");
  SKIP_WITHOUT_ASSET(path);
  ASSERT_TRUE(scene::loadGltf(path, options(true)).ok());
  auto scene = scene::loadGltf(path, options(true));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->images.size(), 1u);
  ASSERT_TRUE(scene->images[0].cachedPixels);
  const output::ReadbackImage before = render(*scene, shared::kViewAlbedo, "before_damage");

  // Shortened in place: the open file sees it (a replacement by rename would not be seen, by design).
  fs::resize_file(scene->images[0].cachedPixels->path(), 100);
  const output::ReadbackImage after = render(*scene, shared::kViewAlbedo, "after_damage");
  ASSERT_EQ(after.rgba8.size(), before.rgba8.size());
  std::size_t magenta = 0;
  std::size_t covered = 0;
  for (std::size_t index = 0; index < after.rgba8.size(); index += 4) {
    const bool background = before.rgba8[index] == after.rgba8[index] && before.rgba8[index + 1] == after.rgba8[index + 1] &&
                            before.rgba8[index + 2] == after.rgba8[index + 2];
    if (background) continue;
    ++covered;
    magenta += after.rgba8[index] == 255 && after.rgba8[index + 1] == 0 && after.rgba8[index + 2] == 255 ? 1 : 0;
  }
  EXPECT_GT(covered, after.rgba8.size() / 4 / 10) << "the box should cover a tenth of the frame";
  EXPECT_EQ(magenta, covered) << "every changed albedo pixel should be the magenta of a broken texture";
}

}  // namespace
}  // namespace salamander::test
