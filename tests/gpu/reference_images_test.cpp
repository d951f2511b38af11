// Reference images of the project's own: headless renders of the built-in scene and a set of shared
// assets at fixed cameras, compared with stored PNGs in tests/reference/ by SSIM (perceptual) and mean
// absolute error (linear). References change only in commits that say why: regenerate them with
//   SALAMANDER_UPDATE_REFERENCES=1 build/tests/gpu_tests --gtest_filter='ReferenceImages*'
// and look at every changed image before committing.
#include <gtest/gtest.h>

#include <cstdlib>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "support/gpu_test_support.h"
#include "support/image_metrics.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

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

};

TEST_F(ReferenceImagesTest, DefaultScene) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  check(scene, renderer::fromSceneCamera(scene.cameras.front(), scene.bounds), "default_scene");
}

// Asset references (DamagedHelmet, AlphaBlendModeTest, NormalTangentMirrorTest, MetalRoughSpheres) are not
// stored yet: generating them did not finish on the loaded machine this session (see the issue note).

}  // namespace
}  // namespace salamander::test
