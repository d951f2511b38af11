// Anti-aliasing building blocks (issue 16) on lavapipe, validation on:
//  - projection jitter: (0, 0) after jittered frames is the unjittered image byte for byte; a sharp
//    vertical edge placed 0.2 px off a pixel centre moves by the jitter (the first lit column follows
//    ceil(edge + jitter - 0.5) for sub-pixel jitters of both signs), a y jitter leaves it, and a jitter of
//    exactly one pixel shifts the whole image one column;
//  - supersampling (passes/accumulate, HeadlessSession::renderSupersampled's schedule) converges: against
//    the 128-sample image, PSNR rises strictly over 1, 4, 16 and 64 samples;
//  - FXAA (passes/fxaa) is closer to the 128-sample reference than no anti-aliasing (PSNR over the whole
//    image, linear output), and leaves flat regions unchanged;
//  - both G-buffer paths agree on a jittered frame;
//  - synchronization validation over FXAA and supersampling (both lighting and G-buffer paths), through a
//    resize.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class AntiAliasingTest : public GpuTest {};

bool sameBytes(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  return a.rgbaFloat.size() == b.rgbaFloat.size() &&
         std::memcmp(a.rgbaFloat.data(), b.rgbaFloat.data(), a.rgbaFloat.size() * sizeof(float)) == 0;
}

// PSNR over every pixel's linear RGB (peak 1: the outputs are tone-mapped and clamped to [0, 1]).
double psnr(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  double squared = 0.0;
  std::size_t count = 0;
  for (std::size_t index = 0; index < a.rgbaFloat.size(); ++index) {
    if (index % 4 == 3) continue;
    const double difference = double(a.rgbaFloat[index]) - b.rgbaFloat[index];
    squared += difference * difference;
    ++count;
  }
  return squared > 0.0 ? 10.0 * std::log10(double(count) / squared) : std::numeric_limits<double>::infinity();
}

// The edge scene: an emissive white box face filling the right of the view from column kEdgeColumn (a
// fraction of a pixel) on, black elsewhere, no other light. Unlit black base colour: every lit pixel is 1.
constexpr VkExtent2D kEdgeExtent{160, 90};
constexpr float kEdgeColumn = 80.3f;  // pixel units; pixel c's centre is c + 0.5
constexpr float kCameraDistance = 5.0f;
constexpr float kFaceZ = 0.01f;
constexpr float kYfov = 0.7853982f;

scene::CpuScene edgeScene(bool withEdge) {
  scene::CpuScene scene;
  scene.name = "Edge";
  scene::Material material;
  material.name = "emitter";
  material.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  material.metallicFactor = 0.0f;
  material.roughnessFactor = 1.0f;
  material.emissiveFactor = glm::vec3(1.0f);
  scene.materials.push_back(material);
  const int box = scene::addBoxMesh(scene, 0, glm::vec3(10.0f, 10.0f, kFaceZ));
  // The face's left edge projects to kEdgeColumn: x = ndc * aspect * tan(yfov / 2) * distance.
  const float aspect = float(kEdgeExtent.width) / float(kEdgeExtent.height);
  const float ndc = 2.0f * kEdgeColumn / float(kEdgeExtent.width) - 1.0f;
  const float edgeX = withEdge ? ndc * aspect * std::tan(kYfov * 0.5f) * (kCameraDistance - kFaceZ) : -20.0f;
  scene::addInstance(scene, box, glm::translate(glm::mat4(1.0f), glm::vec3(withEdge ? edgeX + 10.0f : 0.0f, 0.0f, 0.0f)), "box");
  return scene;
}

scene::HdrImage blackSky() {
  scene::HdrImage image;
  image.width = 16;
  image.height = 8;
  image.rgba.assign(std::size_t(16) * 8 * 4, 0.0f);
  return image;
}

renderer::CameraState edgeCamera() {
  renderer::CameraState camera;
  camera.eye = glm::vec3(0.0f, 0.0f, kCameraDistance);
  camera.target = glm::vec3(0.0f);
  camera.yfov = kYfov;
  camera.znear = 0.1f;
  camera.zfar = 100.0f;
  return camera;
}

renderer::RenderSettings edgeSettings() {
  renderer::RenderSettings settings = linearSettings();
  settings.sun.enabled = false;
  settings.shadows = false;
  settings.imageBasedLighting = false;
  return settings;
}

// The first column of row `y` whose red is above one half (-1: none).
int firstLitColumn(const output::ReadbackImage& image, std::uint32_t y) {
  for (std::uint32_t x = 0; x < image.width; ++x) {
    if (pixelLinear(image, x, y).r > 0.5f) return int(x);
  }
  return -1;
}

TEST_F(AntiAliasingTest, JitterZeroIsTodaysImageAndMovesAnEdgeBySubPixelAmounts) {
  const scene::CpuScene scene = edgeScene(true);
  TestRender render = prepareRender(context(), scene, blackSky(), kEdgeExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = edgeCamera();
  const renderer::RenderSettings settings = edgeSettings();
  const output::ReadbackImage unjittered = render.session->render(2, camera, settings);
  saveForInspection(unjittered, "antialiasing_edge_unjittered");
  const std::uint32_t row = kEdgeExtent.height / 2;
  ASSERT_EQ(firstLitColumn(unjittered, row), 80);
  EXPECT_NEAR(pixelLinear(unjittered, 100, row).r, 1.0f, 1e-3f);
  EXPECT_NEAR(pixelLinear(unjittered, 40, row).r, 0.0f, 1e-3f);

  for (const float jitter : {-0.9f, -0.4f, 0.3f, 0.6f, -0.1f}) {
    renderer::RenderSettings jittered = settings;
    jittered.jitterPixels = {jitter, 0.0f};
    const output::ReadbackImage image = render.session->render(1, camera, jittered);
    const int expected = int(std::ceil(kEdgeColumn + jitter - 0.5f));
    EXPECT_EQ(firstLitColumn(image, row), expected) << "jitter " << jitter;
    std::printf("jitter %+.2f px: first lit column %d (edge at %.2f)\n", jitter, firstLitColumn(image, row),
                kEdgeColumn + jitter);
  }
  renderer::RenderSettings vertical = settings;
  vertical.jitterPixels = {0.0f, 0.45f};
  EXPECT_EQ(firstLitColumn(render.session->render(1, camera, vertical), row), 80) << "a y jitter moved a vertical edge";

  // One whole pixel: the image shifted one column right (the new column 0 aside).
  renderer::RenderSettings onePixel = settings;
  onePixel.jitterPixels = {1.0f, 0.0f};
  const output::ReadbackImage shifted = render.session->render(1, camera, onePixel);
  int mismatches = 0;
  for (std::uint32_t y = 0; y < kEdgeExtent.height; ++y) {
    for (std::uint32_t x = 1; x < kEdgeExtent.width; ++x) {
      if (glm::length(pixelLinear(shifted, x, y) - pixelLinear(unjittered, x - 1, y)) > 1e-3f) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0) << "a one-pixel jitter is not a one-column shift";

  // Back to (0, 0): exactly the first image (nothing of the jitter stays behind).
  EXPECT_TRUE(sameBytes(render.session->render(2, camera, settings), unjittered));
}

TEST_F(AntiAliasingTest, JitterZeroLeavesTheDefaultSceneByteForByte) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  TestRender render = prepareRender(context(), scene, testSky(), {128, 72});
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  const renderer::RenderSettings settings;
  const output::ReadbackImage before = render.session->render(2, camera, settings);
  (void)render.session->renderSupersampled(3, camera, settings);
  renderer::RenderSettings fxaa = settings;
  fxaa.antiAliasing = renderer::AntiAliasing::Fxaa;
  (void)render.session->render(2, camera, fxaa);
  EXPECT_TRUE(sameBytes(render.session->render(2, camera, settings), before))
      << "after supersampled and FXAA frames, a plain frame must be the plain image again";
}

TEST_F(AntiAliasingTest, SupersamplingConvergesAndFxaaIsCloserToItThanNoAntiAliasing) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  constexpr VkExtent2D kExtent{160, 90};
  TestRender render = prepareRender(context(), scene, testSky(), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  const renderer::RenderSettings settings;

  const output::ReadbackImage plain = render.session->render(2, camera, settings);
  renderer::RenderSettings fxaaSettings = settings;
  fxaaSettings.antiAliasing = renderer::AntiAliasing::Fxaa;
  const output::ReadbackImage fxaa = render.session->render(2, camera, fxaaSettings);

  // renderSupersampled(N)'s schedule one frame at a time, reading back after 1, 4, 16, 64 and 128 samples.
  constexpr std::uint32_t kReference = 128;
  std::vector<output::ReadbackImage> partial;
  for (std::uint32_t index = 0; index < kReference; ++index) {
    renderer::RenderSettings frame = settings;
    frame.jitterPixels = renderer::haltonJitter(index);
    frame.accumulationFrame = std::int32_t(index);
    output::ReadbackImage image = render.session->render(1, camera, frame);
    if (index == 0 || index == 3 || index == 15 || index == 63) partial.push_back(std::move(image));
    if (index + 1 == kReference) partial.push_back(std::move(image));
  }
  const output::ReadbackImage& reference = partial.back();
  saveForInspection(reference, "antialiasing_default_scene_supersampled128");
  saveForInspection(plain, "antialiasing_default_scene_none");
  saveForInspection(fxaa, "antialiasing_default_scene_fxaa");

  const std::uint32_t samples[4] = {1, 4, 16, 64};
  double previous = 0.0;
  for (std::size_t step = 0; step < 4; ++step) {
    const double value = psnr(partial[step], reference);
    std::printf("supersample %3u vs %u: PSNR %.2f dB\n", samples[step], kReference, value);
    EXPECT_GT(value, previous) << samples[step] << " samples are not closer to the reference than fewer";
    previous = value;
  }
  const double none = psnr(plain, reference);
  const double antialiased = psnr(fxaa, reference);
  std::printf("against %u samples: --aa none %.2f dB, --aa fxaa %.2f dB\n", kReference, none, antialiased);
  EXPECT_GT(antialiased, none);
  EXPECT_FALSE(sameBytes(fxaa, plain)) << "FXAA changed nothing";
}

TEST_F(AntiAliasingTest, FxaaLeavesFlatRegionsUnchanged) {
  for (const bool withEdge : {false, true}) {
    const scene::CpuScene scene = edgeScene(withEdge);
    TestRender render = prepareRender(context(), scene, blackSky(), kEdgeExtent);
    ASSERT_TRUE(render.session);
    const renderer::RenderSettings settings = edgeSettings();
    renderer::RenderSettings fxaaSettings = settings;
    fxaaSettings.antiAliasing = renderer::AntiAliasing::Fxaa;
    const output::ReadbackImage plain = render.session->render(2, edgeCamera(), settings);
    const output::ReadbackImage fxaa = render.session->render(2, edgeCamera(), fxaaSettings);
    int changed = 0, changedAtEdge = 0;
    for (std::uint32_t y = 0; y < kEdgeExtent.height; ++y) {
      for (std::uint32_t x = 0; x < kEdgeExtent.width; ++x) {
        if (pixelLinear(plain, x, y) == pixelLinear(fxaa, x, y)) continue;
        // A straight pixel-aligned edge has no staircase: FXAA may only touch the two columns beside it.
        if (withEdge && (x == 79 || x == 80)) {
          ++changedAtEdge;
        } else {
          ++changed;
        }
      }
    }
    EXPECT_EQ(changed, 0) << (withEdge ? "pixels away from the edge changed" : "a flat image changed");
    std::printf("flat test (%s): %d pixels changed away from the edge, %d beside it\n", withEdge ? "edge" : "no edge",
                changed, changedAtEdge);
  }
}

// The visibility path rebuilds each pixel's triangle with the (jittered) viewProjection: a jittered frame
// must match the rasterized G-buffer's as the unjittered ones do (GBufferPathsTest: < 1/255 mean).
TEST_F(AntiAliasingTest, BothGBufferPathsAgreeOnAJitteredFrame) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  TestRender render = prepareRender(context(), scene, testSky(), {128, 72});
  ASSERT_TRUE(render.session);
  if (!render.session->renderer().visibilityAvailable()) GTEST_SKIP() << "no visibility path on this device";
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings;
  settings.jitterPixels = {0.37f, -0.29f};
  settings.gbuffer = renderer::GBufferPath::Raster;
  const output::ReadbackImage raster = render.session->render(2, camera, settings);
  settings.gbuffer = renderer::GBufferPath::Visibility;
  const output::ReadbackImage visibility = render.session->render(2, camera, settings);
  ASSERT_EQ(render.session->renderer().gbufferPath(), renderer::GBufferPath::Visibility);
  renderer::RenderSettings unjittered = settings;
  unjittered.jitterPixels = {0.0f, 0.0f};
  EXPECT_FALSE(sameBytes(render.session->render(2, camera, unjittered), visibility)) << "the jitter did nothing";
  double difference = 0.0;
  for (std::size_t index = 0; index < raster.rgbaFloat.size(); ++index) {
    if (index % 4 != 3) difference += std::abs(double(raster.rgbaFloat[index]) - visibility.rgbaFloat[index]);
  }
  const double mean = difference / (3.0 * raster.width * raster.height);
  std::printf("jittered frame, raster vs visibility G-buffer: mean difference %.5f\n", mean);
  EXPECT_LT(mean, 1.0 / 255.0);
}

class AntiAliasingSynchronizationTest : public GpuTest {
 protected:
  gpu::ContextOptions contextOptions() const override {
    return {.validation = true, .synchronizationValidation = true, .bestPractices = true};
  }
};

TEST_F(AntiAliasingSynchronizationTest, FxaaAndSupersamplingThroughAResize) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  TestRender render = prepareRender(context(), scene, testSky(), {96, 64});
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  const std::uint32_t errorsBefore = context_->validation().errors.load();
  const std::uint32_t warningsBefore = context_->validation().warnings.load();
  renderer::RenderSettings fxaa;
  fxaa.antiAliasing = renderer::AntiAliasing::Fxaa;
  renderer::RenderSettings both = fxaa;
  both.bloomStrength = 0.05f;
  for (const renderer::LightingPath lighting : {renderer::LightingPath::Compute, renderer::LightingPath::Fragment}) {
    for (const renderer::GBufferPath gbuffer : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
      fxaa.lighting = lighting;
      both.lighting = lighting;
      both.gbuffer = gbuffer;
      (void)render.session->render(3, camera, fxaa);
      (void)render.session->renderSupersampled(4, camera, both);
    }
  }
  // FXAA reads the automatic exposure's state buffer; with ambient occlusion too.
  renderer::RenderSettings automatic = fxaa;
  automatic.autoExposure = true;
  automatic.ambientOcclusion = true;
  (void)render.session->render(3, camera, automatic);
  ASSERT_TRUE(render.session->resize({61, 37}).ok());
  (void)render.session->render(2, camera, automatic);
  (void)render.session->renderSupersampled(3, camera, both);
  const output::ReadbackImage image = render.session->render(3, camera, fxaa);
  EXPECT_EQ(image.width, 61u);
  EXPECT_EQ(context_->validation().errors.load(), errorsBefore) << "validation errors (see the log above)";
  EXPECT_EQ(context_->validation().warnings.load(), warningsBefore) << "validation warnings not on the allow-list";
}

}  // namespace
}  // namespace salamander::test
