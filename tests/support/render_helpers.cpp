#include "support/render_helpers.h"

#include <gtest/gtest.h>

#include "output/image_file.h"
#include "scene/gltf_loader.h"
#include "support/test_paths.h"

namespace salamander::test {

passes::EnvironmentSettings fastEnvironmentSettings() {
  passes::EnvironmentSettings settings;
  settings.cubeSize = 64;
  settings.irradianceSize = 16;
  settings.prefilteredSize = 32;
  settings.specularSamples = 64;
  settings.irradianceSamples = 128;
  settings.brdfLutSize = 64;
  settings.brdfSamples = 128;
  return settings;
}

TestRender prepareRender(gpu::GpuContext& context, const scene::CpuScene& scene, const scene::HdrImage& panorama,
                         VkExtent2D extent, VkFormat format, const passes::EnvironmentSettings& environment,
                         const upload::UploadOptions& upload) {
  TestRender render;
  auto gpuScene = upload::GpuScene::upload(context, scene, upload);
  EXPECT_TRUE(gpuScene.ok()) << (gpuScene.ok() ? "" : gpuScene.error().message);
  if (!gpuScene) return render;
  render.scene = std::make_unique<upload::GpuScene>(std::move(gpuScene).value());
  auto baked = passes::bakeEnvironment(context, panorama, environment);
  EXPECT_TRUE(baked.ok()) << (baked.ok() ? "" : baked.error().message);
  if (!baked) return render;
  render.environment = std::make_unique<passes::Environment>(std::move(baked).value());
  auto session = output::HeadlessSession::create(context, *render.scene, *render.environment,
                                                 {.extent = extent, .format = format, .shadowResolution = 1024});
  EXPECT_TRUE(session.ok()) << (session.ok() ? "" : session.error().message);
  if (!session) return render;
  render.session = std::move(session).value();
  return render;
}

glm::vec3 pixelLinear(const output::ReadbackImage& image, std::uint32_t x, std::uint32_t y) {
  const std::size_t index = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgbaFloat[index], image.rgbaFloat[index + 1], image.rgbaFloat[index + 2]};
}

glm::vec3 pixelFromSrgb(const output::ReadbackImage& image, std::uint32_t x, std::uint32_t y) {
  const std::size_t index = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {output::srgbToLinear(image.rgba8[index] / 255.0f), output::srgbToLinear(image.rgba8[index + 1] / 255.0f),
          output::srgbToLinear(image.rgba8[index + 2] / 255.0f)};
}

scene::HdrImage testSky() { return scene::makeProceduralSky(glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f))); }

void saveForInspection(const output::ReadbackImage& image, const std::string& name) {
  std::vector<std::uint8_t> bytes = image.rgba8;
  if (bytes.empty()) {
    bytes.resize(image.rgbaFloat.size());
    for (std::size_t index = 0; index < image.rgbaFloat.size(); ++index) {
      const float value = (index % 4 == 3) ? 1.0f : output::linearToSrgb(std::clamp(image.rgbaFloat[index], 0.0f, 1.0f));
      bytes[index] = static_cast<std::uint8_t>(value * 255.0f + 0.5f);
    }
  }
  (void)output::writePng(outputDirectory() / (name + ".png"), image.width, image.height, bytes);
}

void withAssetScene(const std::string& relative, const std::optional<renderer::CameraState>& camera,
                    const std::function<void(const scene::CpuScene&, const renderer::CameraState&)>& check) {
  const auto path = assetPath(relative);
  SKIP_WITHOUT_ASSET(path);
  auto scene = scene::loadGltf(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  check(*scene, camera ? *camera : renderer::frameBounds(scene->bounds, glm::radians(45.0f)));
}

renderer::RenderSettings linearSettings() {
  renderer::RenderSettings settings;
  settings.tonemapper = shared::kTonemapNone;
  settings.exposureEv = 0.0f;
  return settings;
}

}  // namespace salamander::test
