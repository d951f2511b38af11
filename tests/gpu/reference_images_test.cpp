// Reference images of the project's own: headless renders of the built-in scene and a set of shared
// assets at fixed cameras, compared with stored PNGs in tests/reference/ by SSIM (perceptual) and mean
// absolute error (linear). References change only in commits that say why: regenerate them with
//   SALAMANDER_UPDATE_REFERENCES=1 build/tests/gpu_tests --gtest_filter='ReferenceImages*'
// and look at every changed image before committing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/image_metrics.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

constexpr VkExtent2D kExtent{192, 128};
constexpr double kMinimumSimilarity = 0.97;
constexpr double kMaximumMeanError = 0.01;

std::filesystem::path referencePath(const std::string& name) {
  return std::filesystem::path(SALAMANDER_SOURCE_DIR) / "tests" / "reference" / (name + ".png");
}

class ReferenceImagesTest : public GpuTest {
 protected:
  void check(const scene::CpuScene& scene, const renderer::CameraState& camera, const std::string& name) {
    const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f));
    TestRender render = prepareRender(context(), scene, scene::makeProceduralSky(sun), kExtent, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render.session);
    renderer::RenderSettings settings;
    settings.exposureEv = -1.0f;
    const output::ReadbackImage image = render.session->render(2, camera, settings);
    saveForInspection(image, "reference_" + name);
    const auto path = referencePath(name);
    if (std::getenv("SALAMANDER_UPDATE_REFERENCES")) {
      ASSERT_TRUE(output::writePng(path, image.width, image.height, image.rgba8).ok());
      GTEST_SKIP() << "reference written: " << path;
    }
    auto reference = output::readPng(path);
    ASSERT_TRUE(reference.ok()) << reference.error().message << " (generate with SALAMANDER_UPDATE_REFERENCES=1)";
    ASSERT_EQ(reference->width, image.width);
    ASSERT_EQ(reference->height, image.height);
    const LinearImage expected = fromSrgb8(reference->width, reference->height, reference->rgba8);
    const LinearImage actual = fromSrgb8(image.width, image.height, image.rgba8);
    const double similarity = structuralSimilarity(expected, actual);
    const ErrorStatistics errors = compareLinear(expected, actual);
    std::printf("%s: SSIM %.4f, mean abs error %.4f, worst 1%% %.4f\n", name.c_str(), similarity,
                errors.meanAbsoluteError, errors.worstPercentError);
    EXPECT_GE(similarity, kMinimumSimilarity) << name;
    EXPECT_LE(errors.meanAbsoluteError, kMaximumMeanError) << name;
  }

  // `camera`: nullopt frames the model's bounds.
  void checkAsset(const std::string& relative, const std::string& name,
                  std::optional<renderer::CameraState> camera = std::nullopt) {
    withAssetScene(relative, camera, [&](const scene::CpuScene& scene, const renderer::CameraState& view) {
      check(scene, view, name);
    });
  }
};

TEST_F(ReferenceImagesTest, DefaultScene) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  check(scene, renderer::fromSceneCamera(scene.cameras.front(), scene.bounds), "default_scene");
}

TEST_F(ReferenceImagesTest, DamagedHelmet) { checkAsset("DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "damaged_helmet"); }
TEST_F(ReferenceImagesTest, AlphaBlendModeTest) { checkAsset("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf", "alpha_blend_mode"); }
TEST_F(ReferenceImagesTest, NormalTangentMirrorTest) {
  checkAsset("NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", "normal_tangent_mirror");
}
TEST_F(ReferenceImagesTest, MetalRoughSpheresNoTextures) {
  checkAsset("MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", "metal_rough_spheres");
}
// Inside the atrium, down the nave: alpha-masked foliage, many materials, sun shadows through the roof.
TEST_F(ReferenceImagesTest, SponzaInterior) {
  renderer::CameraState camera;
  camera.eye = {-9.0f, 1.8f, -0.4f};
  camera.target = {4.0f, 3.2f, 0.3f};
  camera.yfov = glm::radians(60.0f);
  camera.znear = 0.05f;
  camera.zfar = 60.0f;
  checkAsset("Sponza/glTF-Draco-decoded/Sponza.gltf", "sponza_interior", camera);
}

}  // namespace
}  // namespace salamander::test
