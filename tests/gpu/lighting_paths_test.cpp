// The two lighting paths (fragment: every light at every pixel; compute: lights culled per 16x16 tile)
// render the default scene with 64 extra lights to the same image on lavapipe, validation on. Compared
// as the app shows it: tone-mapped (Khronos PBR Neutral, the default) into an 8-bit sRGB target; the
// mean absolute difference must stay under one code value (1/255) per channel. (With compute lighting the
// tone map runs in compute too, tonemap.comp, whose own sRGB encoding rounds a few pixels one code apart.) The light-count view
// shows that the compute path really culls (tiles see fewer lights than the frame has). The same fixture
// checks that the two G-buffer normal encodings (lib/packing.glsl) render alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class LightingPathsTest : public GpuTest {
 protected:
  // 320x180: the last tile row is partial (180 = 11 * 16 + 4), which the compute path must handle.
  static constexpr VkExtent2D kExtent{320, 180};
  static constexpr std::uint32_t kExtraLights = 64;

  void SetUp() override {
    GpuTest::SetUp();
    scene_ = scene::makeDefaultScene();
    render_ = prepareRender(context(), scene_, testSky(),
                            kExtent, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render_.session);
    render_.session->renderer().setExtraLights(kExtraLights, 1);
    ASSERT_FALSE(scene_.cameras.empty());
    camera_ = renderer::fromSceneCamera(scene_.cameras.front(), scene_.bounds);
  }
  // The render's GPU objects must go before GpuTest destroys the context.
  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }

  output::ReadbackImage renderWith(renderer::LightingPath path, std::uint32_t debugView = shared::kViewFinal) {
    renderer::RenderSettings settings;
    settings.exposureEv = -2.0f;  // the app's exposure for the built-in scene
    settings.lighting = path;
    settings.debugView = debugView;
    return render_.session->render(2, camera_, settings);
  }

  // `scene` (the built-in scene with changed materials) rendered by both lighting paths, with the sun,
  // shadows and the extra lights: the two images agree (mean < 1/255 a channel) and differ from the plain
  // scene's (mean > 1/255), so the change is seen by both. `tag` names the saved images and the output line.
  void expectBothPathsAgreeAndDifferFromThePlainScene(const scene::CpuScene& scene, const std::string& tag) {
    TestRender render = prepareRender(context(), scene, testSky(), kExtent, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(render.session);
    render.session->renderer().setExtraLights(kExtraLights, 1);
    const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
    auto renderPath = [&](renderer::LightingPath path) {
      renderer::RenderSettings settings;
      settings.exposureEv = -2.0f;
      settings.lighting = path;
      return render.session->render(2, camera, settings);
    };
    const output::ReadbackImage fragment = renderPath(renderer::LightingPath::Fragment);
    const output::ReadbackImage compute = renderPath(renderer::LightingPath::Compute);
    const output::ReadbackImage plain = renderWith(renderer::LightingPath::Fragment);
    saveForInspection(fragment, "lighting_paths_" + tag + "_fragment");
    saveForInspection(compute, "lighting_paths_" + tag + "_compute");
    double difference[3] = {0.0, 0.0, 0.0};
    double fromPlain = 0.0;
    for (std::size_t index = 0; index < fragment.rgba8.size(); ++index) {
      if (index % 4 == 3) continue;
      difference[index % 4] += std::abs(int(fragment.rgba8[index]) - int(compute.rgba8[index]));
      fromPlain += std::abs(int(fragment.rgba8[index]) - int(plain.rgba8[index]));
    }
    const double pixels = double(kExtent.width) * kExtent.height;
    for (int channel = 0; channel < 3; ++channel) {
      EXPECT_LT(difference[channel] / pixels, 1.0) << tag << ", channel " << channel
                                                   << ": mean |fragment - compute| in 1/255";
    }
    EXPECT_GT(fromPlain / (pixels * 3.0), 1.0) << tag << " should change the image";
    std::printf("%s: mean |fragment - compute| (1/255): %.4f %.4f %.4f; from the plain scene %.2f\n", tag.c_str(),
                difference[0] / pixels, difference[1] / pixels, difference[2] / pixels, fromPlain / (pixels * 3.0));
  }

  scene::CpuScene scene_;
  TestRender render_;
  renderer::CameraState camera_;
};

TEST_F(LightingPathsTest, FragmentAndComputeProduceTheSameImage) {
  const output::ReadbackImage fragment = renderWith(renderer::LightingPath::Fragment);
  const output::ReadbackImage compute = renderWith(renderer::LightingPath::Compute);
  saveForInspection(fragment, "lighting_paths_fragment");
  saveForInspection(compute, "lighting_paths_compute");
  ASSERT_EQ(fragment.rgba8.size(), compute.rgba8.size());
  ASSERT_EQ(fragment.rgba8.size(), std::size_t{kExtent.width} * kExtent.height * 4);

  double difference[3] = {0.0, 0.0, 0.0};
  int largest = 0;
  double fragmentSum = 0.0;
  for (std::size_t index = 0; index < fragment.rgba8.size(); ++index) {
    if (index % 4 == 3) continue;
    const int delta = std::abs(int(fragment.rgba8[index]) - int(compute.rgba8[index]));
    difference[index % 4] += delta;
    largest = std::max(largest, delta);
    fragmentSum += fragment.rgba8[index];
  }
  const double pixels = double(kExtent.width) * kExtent.height;
  EXPECT_GT(fragmentSum / (pixels * 3.0), 20.0) << "the image should not be black";
  for (int channel = 0; channel < 3; ++channel) {
    EXPECT_LT(difference[channel] / pixels, 1.0) << "channel " << channel << ": mean |fragment - compute| in 1/255";
  }
  RecordProperty("largestDifference", largest);
  std::printf("mean |fragment - compute| (1/255): %.4f %.4f %.4f, largest %d\n", difference[0] / pixels,
              difference[1] / pixels, difference[2] / pixels, largest);
}

// Materials with KHR_materials_* layers (clear coat on every other material, specular on the rest, every
// fourth one blended) are redrawn by the forward materials pass after either lighting path (the blended
// ones by forward blend's layered pipeline), with the sun, shadows and the same 64 extra lights: the two
// paths still give the same image.
TEST_F(LightingPathsTest, MaterialExtensionsGiveTheSameImageOnBothPaths) {
  scene::CpuScene scene = scene::makeDefaultScene();
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    scene::MaterialExtensions& extensions = scene.materials[index].extensions;
    if (index % 2 == 0) {
      extensions.clearcoat = true;
      extensions.clearcoatFactor = 1.0f;
      extensions.clearcoatRoughnessFactor = 0.1f;
    } else {
      extensions.specular = true;
      extensions.specularFactor = 0.5f;
      extensions.specularColorFactor = glm::vec3(1.0f, 0.5f, 0.25f);
    }
    if (index % 4 == 3) {  // some blended ones too: forward blend's layered pipeline
      scene.materials[index].alphaMode = scene::AlphaMode::Blend;
      scene.materials[index].baseColorFactor.a = 0.6f;
    }
  }
  expectBothPathsAgreeAndDifferFromThePlainScene(scene, "extensions");
}

// KHR_materials_transmission / _volume on the sphere grid (thin-walled on every other sphere, a 0.6 m
// volume with a blue attenuation on the rest, ior 1.5), with the sun, shadows and the 64 extra lights:
// the scene copy is made from either lighting path's image (the compute path writes the background
// itself), so both paths give the same image.
TEST_F(LightingPathsTest, TransmissionGivesTheSameImageOnBothPaths) {
  scene::CpuScene scene = scene::makeDefaultScene();
  std::size_t transmissive = 0;
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    if (scene.materials[index].name.rfind("sphere", 0) != 0) continue;
    scene::MaterialExtensions& extensions = scene.materials[index].extensions;
    extensions.transmission = true;
    extensions.transmissionFactor = 1.0f;
    if (index % 2 == 0) {
      extensions.volume = true;
      extensions.thicknessFactor = 0.6f;
      extensions.attenuationColor = glm::vec3(0.3f, 0.5f, 0.9f);
      extensions.attenuationDistance = 0.5f;
    }
    ++transmissive;
  }
  ASSERT_GT(transmissive, 0u);
  expectBothPathsAgreeAndDifferFromThePlainScene(scene, "transmission");
}

// KHR_materials_iridescence on the sphere grid (films of 200 to 700 nm, ior 1.3 and 1.8, on the metals and
// the dielectrics alike), with the sun, shadows and the 64 extra lights: the forward materials pass
// redraws them over either lighting path, so both paths give the same image.
TEST_F(LightingPathsTest, IridescenceGivesTheSameImageOnBothPaths) {
  scene::CpuScene scene = scene::makeDefaultScene();
  std::size_t iridescent = 0;
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    if (scene.materials[index].name.rfind("sphere", 0) != 0) continue;
    scene::MaterialExtensions& extensions = scene.materials[index].extensions;
    extensions.iridescence = true;
    extensions.iridescenceFactor = 1.0f;
    extensions.iridescenceIor = index % 2 == 0 ? 1.3f : 1.8f;
    extensions.iridescenceThicknessMaximum = 200.0f + 100.0f * static_cast<float>(index % 6);
    ++iridescent;
  }
  ASSERT_GT(iridescent, 0u);
  expectBothPathsAgreeAndDifferFromThePlainScene(scene, "iridescence");
}

// The background: the fragment path's skybox pass and the compute path's own background writes
// (lib/background.glsl) show the same sky, with the plain view ray and with the Sample Viewer's projection.
TEST_F(LightingPathsTest, BothPathsShowTheSameBackground) {
  renderer::CameraState up = camera_;
  up.target = up.eye + glm::vec3(0.3f, 1.0f, 0.2f);  // mostly sky, some of the scene at the bottom edge
  auto renderSky = [&](renderer::LightingPath path, bool sampleViewerBackground) {
    renderer::RenderSettings settings;
    settings.exposureEv = -2.0f;
    settings.lighting = path;
    settings.sampleViewerBackground = sampleViewerBackground;
    return render_.session->render(2, up, settings);
  };
  auto meanDifference = [](const output::ReadbackImage& a, const output::ReadbackImage& b) {
    double sum = 0.0;
    for (std::size_t index = 0; index < a.rgba8.size(); ++index) {
      if (index % 4 != 3) sum += std::abs(int(a.rgba8[index]) - int(b.rgba8[index]));
    }
    return sum / (double(a.width) * a.height * 3.0);
  };
  for (const bool sampleViewer : {false, true}) {
    SCOPED_TRACE(sampleViewer ? "Sample Viewer background" : "view-ray background");
    const output::ReadbackImage fragment = renderSky(renderer::LightingPath::Fragment, sampleViewer);
    const output::ReadbackImage compute = renderSky(renderer::LightingPath::Compute, sampleViewer);
    saveForInspection(compute, sampleViewer ? "lighting_paths_sky_sample_viewer" : "lighting_paths_sky");
    EXPECT_LT(meanDifference(fragment, compute), 0.5) << "mean |fragment - compute| in 1/255";
  }
  EXPECT_GT(meanDifference(renderSky(renderer::LightingPath::Compute, false), renderSky(renderer::LightingPath::Compute, true)),
            0.5)
      << "the Sample Viewer's projection should move the sky";
}

TEST_F(LightingPathsTest, LightCountViewShowsPerTileCulling) {
  const std::size_t frameLights = render_.session->renderer().lightCount();
  ASSERT_GE(frameLights, kExtraLights);
  // The fragment path shades every light everywhere: one colour on every surface pixel.
  const output::ReadbackImage fragment = renderWith(renderer::LightingPath::Fragment, shared::kViewLightCount);
  const output::ReadbackImage compute = renderWith(renderer::LightingPath::Compute, shared::kViewLightCount);
  saveForInspection(compute, "lighting_paths_light_count");
  // Pixels near the bottom are floor (a surface) in the default scene's camera.
  const std::uint32_t y = kExtent.height - 4;
  std::size_t differing = 0;
  for (std::uint32_t x = 0; x < kExtent.width; ++x) {
    const std::size_t index = (std::size_t{y} * kExtent.width + x) * 4;
    const int delta = std::abs(int(fragment.rgba8[index]) - int(compute.rgba8[index])) +
                      std::abs(int(fragment.rgba8[index + 1]) - int(compute.rgba8[index + 1])) +
                      std::abs(int(fragment.rgba8[index + 2]) - int(compute.rgba8[index + 2]));
    if (delta > 8) ++differing;
  }
  EXPECT_GT(differing, kExtent.width / 4) << "tiles should see fewer lights than the frame's " << frameLights;
}

// Octahedral with 16 bits a coordinate (default) and the seed's n * 0.5 + 0.5 in 8 bits a component
// (--normal-encoding seed) decode to the same normals: the scene, lit and in the normal view, differs by
// less than one code value on average. (What the finer rounding buys shows on smooth metals:
// docs/FIDELITY.md, NormalTangentTest.)
TEST_F(LightingPathsTest, BothNormalEncodingsGiveTheSameImage) {
  for (std::uint32_t view : {shared::kViewFinal, shared::kViewNormal}) {
    SCOPED_TRACE(view);
    renderer::RenderSettings settings;
    settings.exposureEv = -2.0f;
    settings.debugView = view;
    settings.octahedralNormals = true;
    const output::ReadbackImage octahedral = render_.session->render(2, camera_, settings);
    settings.octahedralNormals = false;
    const output::ReadbackImage seed = render_.session->render(2, camera_, settings);
    ASSERT_EQ(octahedral.rgba8.size(), seed.rgba8.size());
    double sum = 0.0;
    for (std::size_t index = 0; index < seed.rgba8.size(); ++index) {
      if (index % 4 != 3) sum += std::abs(int(octahedral.rgba8[index]) - int(seed.rgba8[index]));
    }
    const double difference = sum / (double(kExtent.width) * kExtent.height * 3.0);
    std::printf("view %u: mean |octahedral - seed| %.4f / 255\n", view, difference);
    EXPECT_LT(difference, 1.0);
  }
}

}  // namespace
}  // namespace salamander::test
