// Cached shadow cascades (passes/shadow/shadow_cache.h) on lavapipe, validation on: a frame whose cascade
// matrices did not change renders no cascade, yet shows the same image as one that renders them all; a
// camera moved by a little keeps every cascade; moving the sun re-renders them; and the cached image at
// the moved pose matches the full-quality fit (every cascade every frame, single-texel snapping) within
// a small mean difference (the coarse snap moves texel edges, so shadow edges differ by a few codes); with
// shadows off the cleared layers are kept too.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

double meanDifference(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  double sum = 0.0;
  for (std::size_t index = 0; index < a.rgba8.size(); ++index) {
    if (index % 4 != 3) sum += std::abs(int(a.rgba8[index]) - int(b.rgba8[index]));
  }
  return sum / (double(a.width) * a.height * 3.0);
}

class ShadowCacheRenderTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    scene_ = scene::makeDefaultScene();
    render_ = prepareRender(context(), scene_, testSky(), {320, 180}, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render_.session);
    camera_ = renderer::fromSceneCamera(scene_.cameras.front(), scene_.bounds);
    settings_.exposureEv = -2.0f;
  }
  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }
  std::uint32_t rendered() { return render_.session->renderer().cascadesRendered(); }

  scene::CpuScene scene_;
  TestRender render_;
  renderer::CameraState camera_;
  renderer::RenderSettings settings_;
};

TEST_F(ShadowCacheRenderTest, UnchangedCascadesAreKeptAndLookTheSame) {
  const output::ReadbackImage first = render_.session->render(1, camera_, settings_);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades) << "the first frame renders every cascade";
  const output::ReadbackImage kept = render_.session->render(3, camera_, settings_);
  EXPECT_EQ(rendered(), 0u) << "a still camera and sun render no cascade";
  EXPECT_EQ(meanDifference(first, kept), 0.0) << "kept layers must show exactly what was rendered";

  renderer::CameraState moved = camera_;
  moved.eye += glm::vec3(0.002f, 0.0f, 0.001f);  // far below one 64-texel snap step of any cascade
  moved.target += glm::vec3(0.002f, 0.0f, 0.001f);
  const output::ReadbackImage cached = render_.session->render(1, moved, settings_);
  EXPECT_EQ(rendered(), 0u) << "a camera moved by 2 mm keeps every cascade";

  renderer::RenderSettings full = settings_;
  full.shadowCache = false;
  const output::ReadbackImage exact = render_.session->render(1, moved, full);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades);
  saveForInspection(cached, "shadow_cache_cached");
  saveForInspection(exact, "shadow_cache_exact");
  const double difference = meanDifference(cached, exact);
  std::printf("mean |cached - exact fit| = %.4f / 255\n", difference);
  EXPECT_LT(difference, 1.0);

  renderer::RenderSettings sunMoved = settings_;
  sunMoved.sun.azimuthDegrees += 5.0f;
  render_.session->render(1, moved, sunMoved);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades) << "a moved sun changes every cascade";
  render_.session->render(1, moved, sunMoved);
  EXPECT_EQ(rendered(), 0u);
}

// Shadows off: the layers are cleared once and kept while shadows stay off, and the image is the one an
// every-frame clear gives; turning shadows on again renders every cascade and shows the shadows again.
TEST_F(ShadowCacheRenderTest, ClearedLayersAreKeptWhileShadowsAreOff) {
  const output::ReadbackImage shadowed = render_.session->render(1, camera_, settings_);
  renderer::RenderSettings off = settings_;
  off.shadows = false;
  render_.session->render(1, camera_, off);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades) << "turning shadows off clears every layer once";
  const output::ReadbackImage kept = render_.session->render(2, camera_, off);
  EXPECT_EQ(rendered(), 0u) << "cleared layers need no clearing again while shadows stay off";
  renderer::RenderSettings offUncached = off;
  offUncached.shadowCache = false;
  const output::ReadbackImage clearedEveryFrame = render_.session->render(1, camera_, offUncached);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades);
  EXPECT_EQ(meanDifference(kept, clearedEveryFrame), 0.0);
  EXPECT_GT(meanDifference(kept, shadowed), 0.5) << "the default scene's shadows should show with shadows on";

  render_.session->render(1, camera_, off);  // the cache holds cleared layers again
  const output::ReadbackImage again = render_.session->render(1, camera_, settings_);
  EXPECT_EQ(rendered(), passes::ShadowCache::kAllCascades) << "shadows back on must render every cascade";
  EXPECT_EQ(meanDifference(again, shadowed), 0.0);
}

}  // namespace
}  // namespace salamander::test
