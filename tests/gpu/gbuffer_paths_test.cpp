// The two G-buffer paths (raster: depth prepass + gbuffer.frag; visibility: ids rasterized, materials
// resolved in compute, passes/visibility) render the same images on lavapipe, validation on: the final
// tone-mapped 8-bit output and every G-buffer debug view differ by less than one code value (1/255) on
// average per channel (the meshlet view included: both paths find each triangle's meshlet). The scenes cover what the resolve rebuilds by hand: base colour / normal /
// occlusion / emissive textures and tangent frames (DamagedHelmet), alpha-masked cut-offs
// (AlphaBlendModeTest), mirrored instances (NormalTangentMirrorTest), and many materials with triangles
// crossing the near plane (a Sponza interior: the floor runs under the camera), and the KHR_materials_*
// models, which the forward materials pass redraws over either path.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "passes/visibility/visibility_pass.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

struct Difference {
  double mean[3] = {0.0, 0.0, 0.0};  // per channel, in code values
  int largest = 0;
  double brightness = 0.0;  // mean code value of the raster image
};

Difference compare(const output::ReadbackImage& raster, const output::ReadbackImage& visibility) {
  Difference difference;
  const double pixels = double(raster.width) * raster.height;
  for (std::size_t index = 0; index < raster.rgba8.size(); ++index) {
    if (index % 4 == 3) continue;
    const int delta = std::abs(int(raster.rgba8[index]) - int(visibility.rgba8[index]));
    difference.mean[index % 4] += delta / pixels;
    difference.largest = std::max(difference.largest, delta);
    difference.brightness += raster.rgba8[index] / (pixels * 3.0);
  }
  return difference;
}

class GBufferPathsTest : public GpuTest {
 protected:
  static constexpr VkExtent2D kExtent{320, 180};

  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }

  void checkScene(const scene::CpuScene& scene, const renderer::CameraState& camera, const std::string& name,
                  float exposureEv = 0.0f, bool extensionViews = false) {
    render_ = prepareRender(context(), scene, testSky(), kExtent, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render_.session);
    renderer::Renderer& renderer = render_.session->renderer();
    if (!renderer.visibilityAvailable()) {
      ASSERT_FALSE(context().capabilities().isLavapipe) << "lavapipe supports the visibility path";
      GTEST_SKIP() << "this device cannot run the visibility path";
    }
    const std::uint32_t views[] = {shared::kViewFinal,     shared::kViewAlbedo,   shared::kViewNormal,
                                   shared::kViewRoughness, shared::kViewMetallic, shared::kViewAmbientOcclusion,
                                   shared::kViewEmissive,  shared::kViewMeshlets};
    std::vector<std::uint32_t> allViews(std::begin(views), std::end(views));
    if (extensionViews) {
      allViews.insert(allViews.end(), {shared::kViewClearcoat, shared::kViewClearcoatRoughness,
                                       shared::kViewClearcoatNormal, shared::kViewSpecular,
                                       shared::kViewTransmission, shared::kViewThickness});
    }
    for (std::uint32_t view : allViews) {
      SCOPED_TRACE(name + ", view " + std::to_string(view));
      renderer::RenderSettings settings;
      settings.exposureEv = exposureEv;
      settings.debugView = view;
      settings.gbuffer = renderer::GBufferPath::Raster;
      const output::ReadbackImage raster = render_.session->render(2, camera, settings);
      ASSERT_EQ(renderer.gbufferPath(), renderer::GBufferPath::Raster);
      settings.gbuffer = renderer::GBufferPath::Visibility;
      const output::ReadbackImage visibility = render_.session->render(2, camera, settings);
      ASSERT_EQ(renderer.gbufferPath(), renderer::GBufferPath::Visibility);
      ASSERT_EQ(raster.rgba8.size(), visibility.rgba8.size());
      if (view == shared::kViewFinal) {
        saveForInspection(raster, "gbuffer_paths_" + name + "_raster");
        saveForInspection(visibility, "gbuffer_paths_" + name + "_visibility");
      }
      const Difference difference = compare(raster, visibility);
      if (view == shared::kViewFinal) {
        EXPECT_GT(difference.brightness, 10.0) << "the image should not be black";
      }
      for (int channel = 0; channel < 3; ++channel) {
        EXPECT_LT(difference.mean[channel], 1.0) << "channel " << channel << ": mean |raster - visibility| in 1/255";
      }
      std::printf("%s view %u: mean |raster - visibility| (1/255) %.4f %.4f %.4f, largest %d\n", name.c_str(), view,
                  difference.mean[0], difference.mean[1], difference.mean[2], difference.largest);
    }
  }

  void checkAsset(const std::string& relative, const std::string& name,
                  std::optional<renderer::CameraState> camera = std::nullopt, bool extensionViews = false) {
    withAssetScene(relative, camera, [&](const scene::CpuScene& scene, const renderer::CameraState& view) {
      checkScene(scene, view, name, 0.0f, extensionViews);
    });
  }

  TestRender render_;
};

TEST_F(GBufferPathsTest, DefaultScene) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  checkScene(scene, renderer::fromSceneCamera(scene.cameras.front(), scene.bounds), "default_scene", -2.0f);
}
TEST_F(GBufferPathsTest, DamagedHelmet) { checkAsset("DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "damaged_helmet"); }
TEST_F(GBufferPathsTest, AlphaBlendModeTest) { checkAsset("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf", "alpha_blend_mode"); }
TEST_F(GBufferPathsTest, NormalTangentMirrorTest) {
  checkAsset("NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", "normal_tangent_mirror");
}
TEST_F(GBufferPathsTest, SponzaInterior) {
  renderer::CameraState camera;
  camera.eye = {-9.0f, 0.4f, -0.4f};  // low, so that floor triangles cross the near plane
  camera.target = {4.0f, 3.2f, 0.3f};
  camera.yfov = glm::radians(60.0f);
  camera.znear = 0.05f;
  camera.zfar = 60.0f;
  checkAsset("Sponza/glTF-Draco-decoded/Sponza.gltf", "sponza_interior", camera);
}

// KHR_materials_* (passes/forward_materials redraws these materials over either G-buffer path's lighting,
// depth EQUAL against the prepass or the visibility pass): the final image and the extension views.
TEST_F(GBufferPathsTest, ClearCoatTest) {
  checkAsset("materials/ClearCoatTest/glTF-Binary/ClearCoatTest.glb", "clearcoat_test", std::nullopt, true);
}
TEST_F(GBufferPathsTest, SpecularTest) {
  checkAsset("materials/SpecularTest/glTF-Binary/SpecularTest.glb", "specular_test", std::nullopt, true);
}
// KHR_materials_transmission / _volume: absent from either G-buffer, drawn over the scene copy of either.
TEST_F(GBufferPathsTest, TransmissionTest) {
  checkAsset("materials/TransmissionTest/glTF-Binary/TransmissionTest.glb", "transmission_test", std::nullopt, true);
}
TEST_F(GBufferPathsTest, AttenuationTest) {
  checkAsset("materials/AttenuationTest/glTF-Binary/AttenuationTest.glb", "attenuation_test", std::nullopt, true);
}
// KHR_materials_iridescence: an opaque film (forward materials) and one over transmission + volume.
TEST_F(GBufferPathsTest, IridescenceLamp) {
  checkAsset("materials/IridescenceLamp/glTF/IridescenceLamp.gltf", "iridescence_lamp", std::nullopt, true);
}
TEST_F(GBufferPathsTest, UnlitTest) {
  checkAsset("materials/UnlitTest/glTF-Binary/UnlitTest.glb", "unlit_test", std::nullopt, true);
}

// The id layout: the draw index takes just enough bits that no id can equal kVisibilityNone; scenes whose
// ids cannot fit are refused (the renderer then rasterizes the G-buffer).
TEST(VisibilityIdLayoutTest, SplitsThirtyTwoBitsBetweenDrawsAndPrimitives) {
  upload::GpuScene scene;
  auto layout = passes::visibilityIdLayout(scene);
  ASSERT_TRUE(layout.ok());
  EXPECT_EQ(layout->primitiveBits, 31u);  // no draws: still one draw bit
  scene.opaqueDraws.resize(3, upload::GpuDraw{.indexCount = 300});
  layout = passes::visibilityIdLayout(scene);
  ASSERT_TRUE(layout.ok());
  EXPECT_EQ(layout->primitiveBits, 30u);  // draws 0..2 in 2 bits; index 3 (all ones) stays unused
  scene.opaqueDraws.resize(4, upload::GpuDraw{.indexCount = 300});
  EXPECT_EQ(passes::visibilityIdLayout(scene)->primitiveBits, 29u);
  scene.opaqueDraws.front().indexCount = 0xFFFFFFFFu;  // 1.4 billion triangles > 2^29
  EXPECT_FALSE(passes::visibilityIdLayout(scene).ok());
}

}  // namespace
}  // namespace salamander::test
