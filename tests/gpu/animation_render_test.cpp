// Node animation through the real pipeline on lavapipe, validation on (issue 14): a scene posed frame by
// frame (SceneAnimator -> GpuScene::updateTransforms, frames in flight) renders exactly what a fresh upload of
// the same pose renders, on both G-buffer paths; an animated cube lands on the pixels its evaluated world
// matrix projects to; a time before the first key is the first key; the shadow of a moving box moves with
// it although the shadow cache keeps unchanged cascades; both G-buffer and both lighting paths agree on an
// animated frame. Skins and morph targets: tests/gpu/skinning_render_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/scene_animation.h"
#include "support/gpu_test_support.h"
#include "support/animated_render.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

constexpr VkExtent2D kExtent = kAnimatedExtent;
const char* const kInterpolationTest = "animation/InterpolationTest/glTF-Binary/InterpolationTest.glb";

class AnimationRenderTest : public AnimatedSceneTest {};

Result<scene::CpuScene> loadAsset(const std::string& relative) {
  return scene::loadGltf(assetPath(relative), {.useTextureCache = false, .useGeometryCache = false});
}

renderer::RenderSettings settingsFor(renderer::GBufferPath gbuffer, renderer::LightingPath lighting) {
  renderer::RenderSettings settings;
  settings.gbuffer = gbuffer;
  settings.lighting = lighting;
  settings.shadowCache = true;
  return settings;
}

TEST_F(AnimationRenderTest, PosingFrameByFrameRendersWhatAFreshUploadOfThePoseRenders) {
  SKIP_WITHOUT_ASSET(assetPath(kInterpolationTest));
  auto loaded = loadAsset(kInterpolationTest);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  for (const renderer::GBufferPath path : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
    const renderer::RenderSettings settings = settingsFor(path, renderer::LightingPath::Fragment);
    const char* name = renderer::gbufferPathName(path);
    AnimatedRender& moving = newRender();
    ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 0.3, environment(), moving));
    if (path == renderer::GBufferPath::Visibility) {
      ASSERT_TRUE(moving.session->renderer().visibilityAvailable());
    }
    const output::ReadbackImage first = moving.session->render(2, camera, settings);
    // Five frames, two in flight, each at another time (the visibility path's draw table goes through a
    // staging copy per slot), ending at 0.9 s.
    const double times[] = {1.2, 0.05, 1.6, 0.45, 0.9};
    const output::ReadbackImage last = moving.session->render(
        5, [&](std::uint32_t) { return camera; }, settings, [&](std::uint32_t frame) { moving.pose(times[frame]); });
    EXPECT_EQ(moving.session->renderer().gbufferPath(), path);

    AnimatedRender& fresh = newRender();
    ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 0.9, environment(), fresh));
    const output::ReadbackImage expected = fresh.session->render(1, camera, settings);
    saveForInspection(last, std::string("animation_posed_") + name);
    saveForInspection(expected, std::string("animation_fresh_") + name);
    EXPECT_TRUE(sameBytes(last, expected)) << name << ": posed frame by frame differs from a fresh upload (mean "
                                          << meanDifference(last, expected) << " code values)";
    EXPECT_GT(meanDifference(first, last), 0.5) << name << ": the cubes did not move between 0.3 s and 0.9 s";
  }
}

// Projects a world-space box to the pixel rectangle it covers (Vulkan: y down).
struct PixelBox {
  float minimumX = 1e9f, minimumY = 1e9f, maximumX = -1e9f, maximumY = -1e9f;
  void extend(float x, float y) {
    minimumX = std::min(minimumX, x);
    minimumY = std::min(minimumY, y);
    maximumX = std::max(maximumX, x);
    maximumY = std::max(maximumY, y);
  }
};

PixelBox project(const scene::Bounds& box, const glm::mat4& viewProjection) {
  PixelBox pixels;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 point((corner & 1) ? box.maximum.x : box.minimum.x, (corner & 2) ? box.maximum.y : box.minimum.y,
                          (corner & 4) ? box.maximum.z : box.minimum.z);
    const glm::vec4 clip = viewProjection * glm::vec4(point, 1.0f);
    pixels.extend((clip.x / clip.w * 0.5f + 0.5f) * kExtent.width, (clip.y / clip.w * 0.5f + 0.5f) * kExtent.height);
  }
  return pixels;
}

// The pixels where two renders differ.
PixelBox changedPixels(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  PixelBox pixels;
  for (std::uint32_t y = 0; y < a.height; ++y) {
    for (std::uint32_t x = 0; x < a.width; ++x) {
      const std::size_t index = (std::size_t{y} * a.width + x) * 4;
      int difference = 0;
      for (int channel = 0; channel < 3; ++channel) difference += std::abs(int(a.rgba8[index + channel]) - int(b.rgba8[index + channel]));
      if (difference > 6) pixels.extend(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
    }
  }
  return pixels;
}

TEST_F(AnimationRenderTest, AnAnimatedCubeLandsWhereItsEvaluatedMatrixProjects) {
  SKIP_WITHOUT_ASSET(assetPath(kInterpolationTest));
  auto loaded = loadAsset(kInterpolationTest);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  // Animation 8, "Linear Translation", moves one cube up from y = 6.6 to 10 over 0.42 s and back down.
  ASSERT_EQ(loaded->animations[8].name, "Linear Translation");
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  const glm::mat4 viewProjection =
      camera.projection(static_cast<float>(kExtent.width) / static_cast<float>(kExtent.height)) * camera.view();
  renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);
  settings.shadows = false;  // the cube's shadow would move too: only the cube's own pixels are compared

  AnimatedRender& rest = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "none", 0.0, environment(), rest));
  const output::ReadbackImage still = rest.session->render(1, camera, settings);
  AnimatedRender& moving = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "8", 0.0, environment(), moving));
  ASSERT_EQ(moving.animator.movingInstances().size(), 1u);
  const std::uint32_t instance = moving.animator.movingInstances()[0];
  const scene::Bounds objectBounds =
      moving.cpu.meshes[static_cast<std::size_t>(moving.cpu.instances[instance].mesh)].primitives[0].bounds;
  const scene::Bounds restBounds = objectBounds.transformed(loaded->instances[instance].world);

  for (const double seconds : {0.12, 0.22}) {
    moving.pose(seconds);
    const output::ReadbackImage image = moving.session->render(1, camera, settings);
    saveForInspection(image, "animation_linear_translation_" + std::to_string(static_cast<int>(seconds * 100)));
    // The cube is at rest in `still` and at its animated place here: the pixels that changed span both.
    PixelBox expected = project(restBounds, viewProjection);
    const PixelBox posed = project(objectBounds.transformed(moving.cpu.instances[instance].world), viewProjection);
    expected.extend(posed.minimumX, posed.minimumY);
    expected.extend(posed.maximumX, posed.maximumY);
    const PixelBox changed = changedPixels(still, image);
    // The projected box bounds the cube's silhouette; the silhouette reaches it within a pixel or two (the
    // cube is seen almost face on).
    EXPECT_NEAR(changed.minimumX, expected.minimumX, 2.5f) << seconds << " s";
    EXPECT_NEAR(changed.maximumX, expected.maximumX, 2.5f) << seconds << " s";
    EXPECT_NEAR(changed.minimumY, expected.minimumY, 2.5f) << seconds << " s";
    EXPECT_NEAR(changed.maximumY, expected.maximumY, 2.5f) << seconds << " s";
    EXPECT_LT(posed.minimumY, project(restBounds, viewProjection).minimumY - 5.0f) << "the cube rose on screen";
  }
}

TEST_F(AnimationRenderTest, ATimeBeforeTheFirstKeyRendersTheFirstKey) {
  SKIP_WITHOUT_ASSET(assetPath(kInterpolationTest));
  auto loaded = loadAsset(kInterpolationTest);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  // Animations 0..2 scale three cubes with keys from 1/24 s; before it they hold the first key.
  const float firstKey = loaded->animations[0].samplers[0].times.front();
  ASSERT_GT(firstKey, 0.04f);
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  const renderer::RenderSettings settings = settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment);
  AnimatedRender& render = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "0,1,2", 0.0, environment(), render));
  const output::ReadbackImage before = render.session->render(1, camera, settings);
  render.pose(firstKey);
  const output::ReadbackImage atFirstKey = render.session->render(1, camera, settings);
  render.pose(0.6);
  const output::ReadbackImage later = render.session->render(1, camera, settings);
  EXPECT_TRUE(sameBytes(before, atFirstKey)) << "0 s and the first key differ by " << meanDifference(before, atFirstKey);
  EXPECT_GT(meanDifference(before, later), 0.1) << "the cubes did not scale by 0.6 s";
}

// A box over a plane, lit from straight above, that an animation carries from x = -3 to x = +3 in 1 s.
scene::CpuScene movingOccluder() {
  scene::CpuScene cpu = scene::makePlaneScene(glm::vec3(0.8f), /*withOccluder=*/true);
  scene::Node& box = cpu.nodes[1];
  box.hasMatrix = false;
  box.transform.translation = glm::vec3(0.0f, 3.0f, 0.0f);
  box.local = box.world = box.transform.matrix();
  scene::Animation slide;
  slide.name = "slide";
  slide.duration = 1.0f;
  slide.samplers.push_back({.interpolation = scene::Interpolation::Linear,
                            .valuesPerKey = 3,
                            .times = {0.0f, 1.0f},
                            .values = {-3.0f, 3.0f, 0.0f, 3.0f, 3.0f, 0.0f}});
  slide.channels.push_back({.sampler = 0, .node = 1, .path = scene::AnimationPath::Translation});
  cpu.animations.push_back(slide);
  return cpu;
}

TEST_F(AnimationRenderTest, TheShadowOfAMovingBoxMovesWithItThroughTheShadowCache) {
  scene::CpuScene cpu = movingOccluder();
  std::string problem;
  ASSERT_TRUE(scene::validateScene(cpu, &problem)) << problem;
  const renderer::CameraState camera = renderer::fromSceneCamera(cpu.cameras.front(), cpu.bounds);
  const glm::mat4 viewProjection =
      camera.projection(static_cast<float>(kExtent.width) / static_cast<float>(kExtent.height)) * camera.view();
  auto pixelOf = [&](glm::vec3 point) {
    const glm::vec4 clip = viewProjection * glm::vec4(point, 1.0f);
    return glm::uvec2(static_cast<std::uint32_t>((clip.x / clip.w * 0.5f + 0.5f) * kExtent.width),
                      static_cast<std::uint32_t>((clip.y / clip.w * 0.5f + 0.5f) * kExtent.height));
  };
  renderer::RenderSettings settings = linearSettings();
  settings.sun = {.enabled = true, .azimuthDegrees = 0.0f, .elevationDegrees = 89.0f, .illuminanceLux = 100.0f};
  settings.shadowCache = true;
  settings.exposureEv = -3.0f;  // the lit ground stays below 1, where tone mapping "none" clamps
  auto groundAt = [&](const output::ReadbackImage& image, float x) {
    const glm::uvec2 pixel = pixelOf(glm::vec3(x, 0.0f, 0.0f));
    return glm::dot(pixelLinear(image, pixel.x, pixel.y), glm::vec3(0.2126f, 0.7152f, 0.0722f));
  };

  AnimatedRender& moving = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), cpu, "all", 0.0, environment(), moving, VK_FORMAT_R32G32B32A32_SFLOAT));
  const output::ReadbackImage start = moving.session->render(3, camera, settings);  // the cache holds every cascade now
  EXPECT_EQ(moving.session->renderer().cascadesRendered(), 0u) << "a still frame re-rendered cascades";
  moving.pose(0.75);  // the box at x = 1.5
  const output::ReadbackImage moved = moving.session->render(1, camera, settings);
  EXPECT_NE(moving.session->renderer().cascadesRendered(), 0u) << "the box moved but no cascade was rendered";
  saveForInspection(start, "animation_shadow_start");
  saveForInspection(moved, "animation_shadow_moved");

  EXPECT_LT(groundAt(start, -3.0f), 0.5f * groundAt(start, 1.5f)) << "at 0 s the shadow lies under x = -3";
  EXPECT_LT(groundAt(moved, 1.5f), 0.5f * groundAt(moved, -3.0f)) << "at 0.75 s the shadow lies under x = 1.5";

  AnimatedRender& fresh = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), cpu, "all", 0.75, environment(), fresh, VK_FORMAT_R32G32B32A32_SFLOAT));
  EXPECT_TRUE(sameBytes(moved, fresh.session->render(1, camera, settings)))
      << "the moved frame differs from a fresh upload of the same pose";
}

TEST_F(AnimationRenderTest, BothGBufferAndBothLightingPathsRenderTheSameAnimatedFrame) {
  SKIP_WITHOUT_ASSET(assetPath(kInterpolationTest));
  auto loaded = loadAsset(kInterpolationTest);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  AnimatedRender& render = newRender();
  ASSERT_NO_FATAL_FAILURE(prepare(context(), *loaded, "all", 0.0, environment(), render));
  ASSERT_TRUE(render.session->renderer().visibilityAvailable());
  render.pose(1.1);
  const output::ReadbackImage reference =
      render.session->render(1, camera, settingsFor(renderer::GBufferPath::Raster, renderer::LightingPath::Fragment));
  for (const auto& [gbuffer, lighting] :
       {std::pair{renderer::GBufferPath::Visibility, renderer::LightingPath::Fragment},
        std::pair{renderer::GBufferPath::Raster, renderer::LightingPath::Compute},
        std::pair{renderer::GBufferPath::Visibility, renderer::LightingPath::Compute}}) {
    const output::ReadbackImage image = render.session->render(1, camera, settingsFor(gbuffer, lighting));
    EXPECT_LT(meanDifference(reference, image), 1.0)
        << renderer::gbufferPathName(gbuffer) << " G-buffer, "
        << (lighting == renderer::LightingPath::Compute ? "compute" : "fragment") << " lighting";
  }
}

}  // namespace
}  // namespace salamander::test
