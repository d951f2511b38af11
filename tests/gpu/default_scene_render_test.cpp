// The built-in default scene through the whole pipeline on lavapipe, validation on: the image has the
// content the scene promises (sky above, lit floor, shadows, spheres), not just "a file exists", with
// either lighting path.
#include <gtest/gtest.h>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class DefaultSceneRenderTest : public GpuTest {};

float luminance(glm::vec3 color) { return 0.2126f * color.r + 0.7152f * color.g + 0.0722f * color.b; }

TEST_F(DefaultSceneRenderTest, RendersSkyFloorSpheresAndShadows) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f));
  TestRender render = prepareRender(context(), scene, scene::makeProceduralSky(sun), {320, 180});
  ASSERT_TRUE(render.session);
  ASSERT_FALSE(scene.cameras.empty());
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  // Both lighting paths; the compute path writes the background itself, without the skybox pass. Compute
  // first: a frame's timestamps are read when its slot comes round again, so the statistics of a render
  // can hold the last frames of the one before it.
  for (const renderer::LightingPath path : {renderer::LightingPath::Compute, renderer::LightingPath::Fragment}) {
    const bool compute = path == renderer::LightingPath::Compute;
    SCOPED_TRACE(compute ? "compute lighting" : "fragment lighting");
    renderer::RenderSettings settings = linearSettings();
    settings.lighting = path;
    render.session->statistics().clear();
    const output::ReadbackImage image = render.session->render(3, camera, settings);
    saveForInspection(image, compute ? "default_scene_linear_compute" : "default_scene_linear");
    ASSERT_EQ(image.width, 320u);

    // Sky at the top-left corner: blue dominates, positive radiance.
    const glm::vec3 sky = pixelLinear(image, 4, 2);
    EXPECT_GT(sky.b, sky.r) << "sky should be bluish";
    EXPECT_GT(luminance(sky), 0.05f);

    // Every pixel is finite and non-negative.
    for (float value : image.rgbaFloat) {
      ASSERT_TRUE(std::isfinite(value));
      ASSERT_GE(value, 0.0f);
    }
    // The bottom rows are floor: lit, and brighter on average than the darkest (shadowed) floor pixels.
    float brightest = 0.0f;
    float darkest = 1e9f;
    for (std::uint32_t x = 0; x < image.width; x += 2) {
      const float value = luminance(pixelLinear(image, x, image.height - 4));
      brightest = std::max(brightest, value);
      darkest = std::min(darkest, value);
    }
    EXPECT_GT(brightest, 0.2f) << "the floor is lit by the sun";
    EXPECT_LT(darkest, brightest * 0.7f) << "boxes and spheres cast shadows onto the floor";

    // The frame recorded every pass with a GPU time.
    const auto passes = render.session->statistics().passSummaries();
    std::vector<std::string> names;
    for (const auto& [name, summary] : passes) names.push_back(name);
    for (const char* expected : {"shadow cascades", "depth prepass", "gbuffer", "lighting", "tonemap"}) {
      EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << "pass missing: " << expected;
    }
    EXPECT_EQ(std::find(names.begin(), names.end(), "skybox") != names.end(), !compute)
        << "the skybox pass runs after fragment lighting only";
  }
}

}  // namespace
}  // namespace salamander::test
