// Meshlets on the GPU (lavapipe, validation on): --view meshlets gives the same image on both G-buffer paths
// (the raster path's gbuffer_meshlets.frag looks the triangle up by firstIndex / 3 + gl_PrimitiveID, the
// visibility resolve by the id's primitive) and shows many meshlets; and the bench's flythrough, with the
// shadow cache on, renders all four cascades on every frame after the first (both of its shapes: the nave
// flight with a path camera and the orbit without one).
#include <gtest/gtest.h>

#include <set>

#include "passes/shadow/shadow_cache.h"
#include "renderer/camera.h"
#include "renderer/camera_path.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class MeshletViewTest : public GpuTest {
 protected:
  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }
  TestRender render_;
};

TEST_F(MeshletViewTest, BothGBufferPathsShowTheSameMeshlets) {
  scene::CpuScene scene = scene::makeDefaultScene();
  scene::ensureMeshlets(scene);
  ASSERT_GT(scene.meshlets.meshlets.size(), 20u);
  render_ = prepareRender(context(), scene, testSky(), {160, 90}, VK_FORMAT_R8G8B8A8_SRGB);
  ASSERT_TRUE(render_.session);
  renderer::Renderer& renderer = render_.session->renderer();
  if (!renderer.visibilityAvailable()) GTEST_SKIP() << "this device cannot run the visibility path";
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings;
  settings.debugView = shared::kViewMeshlets;
  settings.gbuffer = renderer::GBufferPath::Raster;
  const output::ReadbackImage raster = render_.session->render(1, camera, settings);
  settings.gbuffer = renderer::GBufferPath::Visibility;
  const output::ReadbackImage visibility = render_.session->render(1, camera, settings);
  ASSERT_EQ(renderer.gbufferPath(), renderer::GBufferPath::Visibility);
  settings.debugView = shared::kViewAlbedo;
  const output::ReadbackImage albedo = render_.session->render(1, camera, settings);
  saveForInspection(raster, "meshlets_raster");
  saveForInspection(visibility, "meshlets_visibility");

  double difference = 0.0;
  double fromAlbedo = 0.0;
  std::set<std::uint32_t> colors;
  for (std::size_t index = 0; index < raster.rgba8.size(); index += 4) {
    std::uint32_t color = 0;
    for (int channel = 0; channel < 3; ++channel) {
      difference += std::abs(int(raster.rgba8[index + channel]) - int(visibility.rgba8[index + channel]));
      fromAlbedo += std::abs(int(raster.rgba8[index + channel]) - int(albedo.rgba8[index + channel]));
      color = color << 8 | raster.rgba8[index + channel];
    }
    colors.insert(color);
  }
  const double samples = double(raster.width) * raster.height * 3.0;
  std::printf("meshlets: %zu meshlets, %zu colours on screen, mean |raster - visibility| %.4f, vs albedo %.2f (1/255)\n",
              scene.meshlets.meshlets.size(), colors.size(), difference / samples, fromAlbedo / samples);
  EXPECT_LT(difference / samples, 1.0);
  EXPECT_GT(fromAlbedo / samples, 10.0) << "the view must not be the albedo";
  EXPECT_GE(colors.size(), 10u) << "one colour per meshlet";
}

TEST_F(MeshletViewTest, FlythroughRendersEveryCascadeEveryFrame) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  render_ = prepareRender(context(), scene, testSky(), {64, 36}, VK_FORMAT_R8G8B8A8_SRGB);
  ASSERT_TRUE(render_.session);
  const renderer::CameraState base = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings;
  settings.shadowCache = true;
  for (const bool alongNave : {true, false}) {
    SCOPED_TRACE(alongNave ? "nave" : "orbit");
    for (std::uint32_t frame = 0; frame < 6; ++frame) {
      render_.session->render(1, renderer::flythroughCamera(base, scene.bounds, alongNave, frame), settings);
      if (frame > 0) {
        EXPECT_EQ(render_.session->renderer().cascadesRendered(), passes::ShadowCache::kAllCascades) << "frame " << frame;
      }
    }
  }
}

}  // namespace
}  // namespace salamander::test
