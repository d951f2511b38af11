// Synchronization validation and best-practices checks (on top of the core validation every GPU test has)
// over every pass the renderer can record: the IBL bake, shadow cascades, depth prepass, G-buffer, both
// lighting paths, skybox, forward blend, tone mapping, the readback, across frames in flight and a resize,
// for the default scene and real assets. Any validation error fails the variant that caused it (checked
// after each one, so the failure names it) and any warning not on the allow-list in src/gpu/context.cpp
// fails the test; the fixture's TearDown then destroys the context and counts again, which catches every
// Vulkan object still alive at vkDestroyDevice (the layer reports each as an error).
#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "gpu/resources.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/scene_animation.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

class SynchronizationValidationTest : public GpuTest {
 protected:
  gpu::ContextOptions contextOptions() const override {
    return {.validation = true, .synchronizationValidation = true, .bestPractices = true};
  }

  // Counts of the messages so far; each variant must add none.
  struct Counts {
    std::uint32_t errors = 0;
    std::uint32_t warnings = 0;
  };
  Counts counts() const { return {context_->validation().errors.load(), context_->validation().warnings.load()}; }
  void expectNoNewMessages(const Counts& before, const std::string& variant) const {
    const Counts now = counts();
    EXPECT_EQ(now.errors, before.errors) << variant << ": validation errors (see the log above)";
    EXPECT_EQ(now.warnings, before.warnings) << variant << ": validation warnings not on the allow-list";
  }

  // Uploads `scene`, bakes the environment and renders every variant of the frame for 3 frames each (with 2
  // frames in flight, so slot reuse and cross-frame hazards are covered), then resizes and renders again.
  void renderEveryVariant(const scene::CpuScene& scene, VkExtent2D extent, VkFormat format) {
    const auto start = Clock::now();
    Counts before = counts();
    TestRender render = prepareRender(context(), scene, testSky(),
                                      extent, format);
    ASSERT_TRUE(render.session);
    expectNoNewMessages(before, "upload and IBL bake");
    const renderer::CameraState camera = scene.cameras.empty()
                                             ? renderer::frameBounds(scene.bounds, glm::radians(45.0f))
                                             : renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
    struct Variant {
      const char* name;
      renderer::RenderSettings settings;
      std::uint32_t extraLights;
    };
    renderer::RenderSettings compute;
    renderer::RenderSettings fragment;
    fragment.lighting = renderer::LightingPath::Fragment;
    renderer::RenderSettings bare;  // the passes' "off" branches: no shadows, no IBL, no sun
    bare.shadows = false;
    bare.imageBasedLighting = false;
    bare.sun.enabled = false;
    renderer::RenderSettings debugView;
    debugView.debugView = shared::kViewShadowCascades;
    renderer::RenderSettings lightCountView = fragment;
    lightCountView.debugView = shared::kViewLightCount;
    renderer::RenderSettings visibility;  // the visibility G-buffer path (passes/visibility)
    visibility.gbuffer = renderer::GBufferPath::Visibility;
    renderer::RenderSettings visibilityFragment = visibility;
    visibilityFragment.lighting = renderer::LightingPath::Fragment;
    visibilityFragment.shadowCache = false;
    renderer::RenderSettings bloom;  // passes/bloom: its chain, then hdr read-write before the tone map
    bloom.bloomStrength = 0.3f;
    renderer::RenderSettings bloomFragment = bloom;
    bloomFragment.lighting = renderer::LightingPath::Fragment;
    // passes/ambient_occlusion and passes/exposure: the AO target between its passes and the lighting, the
    // histogram and exposure state carried from frame to frame, read by either tone map.
    renderer::RenderSettings occlusionExposure;
    occlusionExposure.ambientOcclusion = true;
    occlusionExposure.autoExposure = true;
    renderer::RenderSettings occlusionExposureFragment = occlusionExposure;
    occlusionExposureFragment.lighting = renderer::LightingPath::Fragment;
    occlusionExposureFragment.gbuffer = renderer::GBufferPath::Visibility;
    const Variant variants[] = {
        {"compute lighting", compute, 0},
        {"fragment lighting", fragment, 0},
        {"no shadows, no IBL, no sun", bare, 0},
        {"shadow cascade view", debugView, 0},
        {"compute lighting with 200 point lights", compute, 200},
        {"fragment lighting, light count view, 200 point lights", lightCountView, 200},
        {"visibility G-buffer", visibility, 0},
        {"visibility G-buffer, fragment lighting, no shadow cache, 200 point lights", visibilityFragment, 200},
        {"bloom, compute lighting", bloom, 0},
        {"bloom, fragment lighting (fragment tone map)", bloomFragment, 0},
        {"ambient occlusion + automatic exposure, compute lighting", occlusionExposure, 0},
        {"ambient occlusion + automatic exposure, fragment lighting, visibility G-buffer", occlusionExposureFragment, 0},
    };
    std::printf("%s: upload and bake %.1f s\n", scene.name.c_str(), secondsSince(start));
    for (const Variant& variant : variants) {
      const auto variantStart = Clock::now();
      before = counts();
      render.session->renderer().setExtraLights(variant.extraLights, 3);
      (void)render.session->render(3, camera, variant.settings);
      expectNoNewMessages(before, variant.name);
      std::printf("  %s: %.1f s\n", variant.name, secondsSince(variantStart));
    }
    before = counts();
    const VkExtent2D resized{extent.width / 2 + 3, extent.height / 2 + 1};  // odd sizes: partial tiles
    ASSERT_TRUE(render.session->resize(resized).ok());
    const output::ReadbackImage image = render.session->render(3, camera, compute);
    (void)render.session->render(2, camera, occlusionExposure);  // the AO targets resized with the others
    EXPECT_EQ(image.width, resized.width);
    (void)render.session->render(2, camera, visibility);  // the tile list resized with the targets
    (void)render.session->render(2, camera, bloom);       // the bloom levels reallocated for odd sizes
    expectNoNewMessages(before, "after a resize");
    std::printf("%s: %zu triangles, everything in %.1f s\n", scene.name.c_str(),
                static_cast<std::size_t>(scene.triangleCount()), secondsSince(start));
  }

  void renderAnimated(const char* relative);

  void renderAsset(const std::string& relative, VkExtent2D extent) {
    const std::filesystem::path path = assetPath(relative);
    SKIP_WITHOUT_ASSET(path);
    auto scene = scene::loadGltf(path);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    renderEveryVariant(*scene, extent, VK_FORMAT_R8G8B8A8_SRGB);
  }
};

TEST_F(SynchronizationValidationTest, DefaultSceneEveryPassAndVariant) {
  renderEveryVariant(scene::makeDefaultScene(), {96, 64}, VK_FORMAT_R8G8B8A8_SRGB);
}

TEST_F(SynchronizationValidationTest, DefaultSceneFloatOutput) {
  // The tests' linear float target: a different tone-map pipeline and readback size.
  renderEveryVariant(scene::makeDefaultScene(), {64, 48}, VK_FORMAT_R32G32B32A32_SFLOAT);
}

TEST_F(SynchronizationValidationTest, DamagedHelmet) { renderAsset("DamagedHelmet/glTF-Binary/DamagedHelmet.glb", {96, 96}); }

TEST_F(SynchronizationValidationTest, AlphaBlendModeTest) {
  // Blended materials: the forward blend pass has draws to record.
  renderAsset("AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf", {96, 64});
}

TEST_F(SynchronizationValidationTest, MaterialExtensions) {
  // KHR_materials_* (clearcoat, sheen, unlit, iridescence): the forward materials pass and forward blend's
  // layered pipeline have draws to record.
  scene::CpuScene scene = scene::makeDefaultScene();
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    scene::Material& material = scene.materials[index];
    material.extensions.clearcoat = index % 2 == 0;
    material.extensions.clearcoatFactor = 1.0f;
    material.extensions.sheen = index % 3 == 0;
    material.extensions.sheenColorFactor = glm::vec3(0.5f);
    material.extensions.sheenRoughnessFactor = 0.5f;
    material.extensions.unlit = index % 7 == 1;
    material.extensions.iridescence = index % 5 == 2;  // set 3's iridescence bindings (11, 12)
    material.extensions.iridescenceFactor = 1.0f;
    if (index % 4 == 3) {
      material.alphaMode = scene::AlphaMode::Blend;
      material.baseColorFactor.a = 0.5f;
    }
  }
  renderEveryVariant(scene, {96, 64}, VK_FORMAT_R8G8B8A8_SRGB);
}

TEST_F(SynchronizationValidationTest, Transmission) {
  // KHR_materials_transmission / _volume: the scene copy's compute chain (one graph resource per level), the
  // transmission pass sampling every level and writing the depth, then forward blend, in every variant and
  // after a resize (the copy reallocated at odd sizes).
  scene::CpuScene scene = scene::makeDefaultScene();
  for (std::size_t index = 0; index < scene.materials.size(); ++index) {
    scene::Material& material = scene.materials[index];
    if (index % 3 != 1) continue;
    material.extensions.transmission = true;
    material.extensions.transmissionFactor = 1.0f;
    material.extensions.volume = index % 2 == 0;
    material.extensions.thicknessFactor = 0.5f;
    material.extensions.clearcoat = index % 5 == 0;
    material.extensions.clearcoatFactor = 1.0f;
  }
  scene.materials.back().alphaMode = scene::AlphaMode::Blend;  // forward blend after the transmission pass
  scene.materials.back().baseColorFactor.a = 0.5f;
  renderEveryVariant(scene, {96, 64}, VK_FORMAT_R8G8B8A8_SRGB);
}

TEST_F(SynchronizationValidationTest, Sponza) {
  // Many draws, textures and materials.
  renderAsset("Sponza/glTF-Draco-decoded/Sponza.gltf", {96, 64});
}

// Synchronization validation itself is on and works: two transfer writes to one buffer with no barrier
// between them are a write-after-write hazard, reported as an error. (The suite above relies on this.)
// Node animation (issue 14): every frame poses the scene anew (frames in flight), so the visibility path
// copies its draw table from a per-slot staging buffer each frame and the shadow cache is invalidated.
// An animated model posed every frame, two frames in flight, through both G-buffer paths: node transforms,
// the visibility draw table's copies and, for skins and morph targets, the skinning pass writing the vertex
// buffer that the previous frame's passes read.
void SynchronizationValidationTest::renderAnimated(const char* relative) {
  const std::filesystem::path path = assetPath(relative);
  SKIP_WITHOUT_ASSET(path);
  auto loaded = scene::loadGltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  scene::CpuScene& cpu = *loaded;
  auto all = scene::selectAnimations(cpu.animations, "all");
  ASSERT_TRUE(all.ok());
  scene::SceneAnimator animator = scene::SceneAnimator::create(cpu, std::move(all).value());
  Counts before = counts();
  auto gpuScene = upload::GpuScene::upload(context(), cpu, {.movingInstances = animator.movingInstances(),
                                                            .deformation = &animator.deformationFrame()});
  ASSERT_TRUE(gpuScene.ok()) << gpuScene.error().message;
  auto environment = passes::bakeEnvironment(context(), testSky(), fastEnvironmentSettings());
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  auto session = output::HeadlessSession::create(context(), *gpuScene, *environment,
                                                 {.extent = {96, 64}, .shadowResolution = 512});
  ASSERT_TRUE(session.ok()) << session.error().message;
  expectNoNewMessages(before, "upload and IBL bake");
  const renderer::CameraState camera = renderer::frameBounds(cpu.bounds, glm::radians(45.0f));
  std::uint32_t frames = 0;
  auto pose = [&](std::uint32_t) {
    animator.apply(cpu, 0.1 * ++frames);
    gpuScene->updateTransforms(cpu);
    if (!animator.deformationLayout().empty()) gpuScene->updateDeformation(animator.deformationFrame());
  };
  renderer::RenderSettings visibility;
  visibility.gbuffer = renderer::GBufferPath::Visibility;
  renderer::RenderSettings raster;
  raster.lighting = renderer::LightingPath::Fragment;
  for (const auto& [name, settings] : {std::pair{"visibility G-buffer, shadow cache", visibility},
                                       std::pair{"raster G-buffer, fragment lighting", raster},
                                       std::pair{"visibility G-buffer again", visibility}}) {
    before = counts();
    (void)(*session)->render(4, [&](std::uint32_t) { return camera; }, settings, pose);
    expectNoNewMessages(before, name);
  }
  before = counts();
  (void)(*session)->render(2, camera, visibility);  // still frames after moving ones: no table copy
  expectNoNewMessages(before, "still frames after moving ones");
}

TEST_F(SynchronizationValidationTest, AnimatedSceneMovingEveryFrame) {
  renderAnimated("animation/InterpolationTest/glTF-Binary/InterpolationTest.glb");
}

TEST_F(SynchronizationValidationTest, SkinnedSceneMovingEveryFrame) {
  renderAnimated("animation/CesiumMan/glTF-Binary/CesiumMan.glb");
}

TEST_F(SynchronizationValidationTest, MorphedSceneMovingEveryFrame) {
  renderAnimated("animation/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb");
}

TEST(SynchronizationValidationControl, AMissingBarrierIsReported) {
  auto created = gpu::GpuContext::create({.validation = true, .synchronizationValidation = true});
  ASSERT_TRUE(created.ok()) << created.error().message;
  std::unique_ptr<gpu::GpuContext> context = std::move(created).value();
  const auto counters = context->validationCounters();
  auto buffer = gpu::Buffer::create(*context, {.size = 256,
                                               .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               .name = "hazard target (expected SYNC-HAZARD error below)"});
  ASSERT_TRUE(buffer.ok()) << buffer.error().message;
  context->immediateSubmit(
      [&](VkCommandBuffer commandBuffer) {
        vkCmdFillBuffer(commandBuffer, buffer->handle(), 0, 256, 1u);
        vkCmdFillBuffer(commandBuffer, buffer->handle(), 0, 256, 2u);  // no barrier: WAW
      },
      "deliberate hazard");
  EXPECT_GE(counters->errors.load(), 1u) << "synchronization validation did not report the missing barrier";
  buffer->reset();
  context.reset();
}

// The leak check itself works: an object left alive at shutdown is reported as a validation error when the
// device is destroyed. (Every GpuTest relies on this in TearDown.)
TEST(ShutdownLeakCheck, AnObjectLeftAliveIsReportedAtDeviceDestruction) {
  auto created = gpu::GpuContext::create({.validation = true});
  ASSERT_TRUE(created.ok()) << created.error().message;
  std::unique_ptr<gpu::GpuContext> context = std::move(created).value();
  const auto counters = context->validationCounters();
  VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO, .maxLod = 1.0f};
  VkSampler sampler = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateSampler(context->device(), &info, nullptr, &sampler), VK_SUCCESS);
  context->setName(sampler, VK_OBJECT_TYPE_SAMPLER, "deliberately leaked sampler (expected error below)");
  ASSERT_EQ(counters->errors.load(), 0u);
  context.reset();  // the sampler is never destroyed
  EXPECT_GE(counters->errors.load(), 1u) << "the validation layer did not report the leaked sampler";
}

}  // namespace
}  // namespace salamander::test
