// Temporal anti-aliasing (issue 16: passes/motion_vectors, passes/taa) on lavapipe, validation on:
//  - a still camera: TAA after renderer::kTaaStillFrames (32) frames against --supersample 64 (linear output,
//    every pixel): >= 35 dB and >= 4 dB better than no anti-aliasing; FXAA better than none; the default
//    scene and a Sponza view (skipped without ../shared/assets) at 960x540;
//  - a camera panning at constant speed: frames of the pan against the supersampled render of the same
//    camera >= 30 dB (no smearing);
//  - a camera cut: the first frame after it is the first frame of a fresh history, bit for bit (no trace
//    of the previous view); supersampled frames ignore TAA;
//  - a translating box over a wall: the pixels it uncovered match the wall's supersampled render >= 30 dB
//    (no trail), on both G-buffer paths; the box's motion vectors are its translation in pixels;
//  - skinned vertices: RiggedSimple's root joint slid along the camera's right by w moves every pixel of the
//    skin by -|w| * focal / depth along x only (depth within the model's bounds), the background not at all,
//    and a pose held for a frame has no motion;
//  - motion vectors, analytic: a camera translation moves a wall parallel to the image plane by
//    translation * focal length / distance pixels, and the sky (at infinity) not at all;
//  - both G-buffer paths and both lighting paths give the same image with TAA on (mean < 1/255);
//  - synchronization validation over TAA and --view motion with moving draws, both paths, through a resize.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "support/animated_render.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

class AntiAliasingTemporalTest : public GpuTest {};

// PSNR over the linear RGB of the pixels `include` accepts (all by default), peak 1 (tone-mapped outputs).
double psnr(const output::ReadbackImage& a, const output::ReadbackImage& b,
            const std::function<bool(std::uint32_t, std::uint32_t)>& include = nullptr) {
  double squared = 0.0;
  std::size_t count = 0;
  for (std::uint32_t y = 0; y < a.height; ++y) {
    for (std::uint32_t x = 0; x < a.width; ++x) {
      if (include && !include(x, y)) continue;
      const glm::vec3 difference = pixelLinear(a, x, y) - pixelLinear(b, x, y);
      squared += double(glm::dot(difference, difference));
      count += 3;
    }
  }
  return squared > 0.0 ? 10.0 * std::log10(double(count) / squared) : std::numeric_limits<double>::infinity();
}

double meanDifference(const output::ReadbackImage& a, const output::ReadbackImage& b) {
  double sum = 0.0;
  for (std::size_t index = 0; index < a.rgbaFloat.size(); ++index) {
    if (index % 4 != 3) sum += std::abs(double(a.rgbaFloat[index]) - b.rgbaFloat[index]);
  }
  return sum / (3.0 * a.width * a.height);
}

renderer::RenderSettings withAntiAliasing(renderer::AntiAliasing mode, renderer::RenderSettings settings = {}) {
  settings.antiAliasing = mode;
  return settings;
}

// Still camera at 960x540: TAA after 32 frames, FXAA and no anti-aliasing against 64 supersamples.
void checkStillConvergence(gpu::GpuContext& context, const scene::CpuScene& scene, const renderer::CameraState& camera,
                           const std::string& name) {
  constexpr VkExtent2D kExtent{960, 540};
  TestRender render = prepareRender(context, scene, testSky(), kExtent);
  ASSERT_TRUE(render.session);
  const output::ReadbackImage reference = render.session->renderSupersampled(64, camera, {});
  const output::ReadbackImage none = render.session->render(1, camera, {});
  const output::ReadbackImage fxaa = render.session->render(1, camera, withAntiAliasing(renderer::AntiAliasing::Fxaa));
  const output::ReadbackImage taa =
      render.session->render(renderer::kTaaStillFrames, camera, withAntiAliasing(renderer::AntiAliasing::Taa));
  saveForInspection(reference, name + "_supersampled64");
  saveForInspection(none, name + "_none");
  saveForInspection(taa, name + "_taa32");
  const double nonePsnr = psnr(none, reference), fxaaPsnr = psnr(fxaa, reference), taaPsnr = psnr(taa, reference);
  std::printf("%s against 64 supersamples: none %.2f dB, fxaa %.2f dB, taa (32 frames) %.2f dB\n", name.c_str(),
              nonePsnr, fxaaPsnr, taaPsnr);
  EXPECT_GE(taaPsnr, 35.0);
  EXPECT_GE(taaPsnr, nonePsnr + 4.0);
  EXPECT_GT(fxaaPsnr, nonePsnr);
}

TEST_F(AntiAliasingTemporalTest, StillDefaultSceneConvergesToTheSupersampledImage) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  checkStillConvergence(context(), scene, renderer::fromSceneCamera(scene.cameras.front(), scene.bounds), "taa_default_scene");
}

TEST_F(AntiAliasingTemporalTest, StillSponzaConvergesToTheSupersampledImage) {
  renderer::CameraState camera;
  camera.eye = {-9.0f, 1.6f, -0.4f};
  camera.target = {4.0f, 3.2f, 0.3f};
  camera.yfov = glm::radians(60.0f);
  camera.znear = 0.05f;
  camera.zfar = 60.0f;
  withAssetScene("Sponza/glTF-Draco-decoded/Sponza.gltf", camera,
                 [&](const scene::CpuScene& scene, const renderer::CameraState& view) {
                   checkStillConvergence(context(), scene, view, "taa_sponza");
                 });
}

// The default scene's camera turned about +Y by `degrees` around its eye.
renderer::CameraState turned(const renderer::CameraState& camera, float degrees) {
  renderer::CameraState result = camera;
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f));
  result.target = camera.eye + glm::vec3(rotation * glm::vec4(camera.target - camera.eye, 0.0f));
  return result;
}

TEST_F(AntiAliasingTemporalTest, PanningCameraStaysCloseToTheSupersampledImageOfEachFrame) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  constexpr VkExtent2D kExtent{320, 180};
  TestRender render = prepareRender(context(), scene, testSky(), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState start = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  // 0.4 degrees a frame: about 1.8 pixels a frame at this size.
  constexpr float kDegreesPerFrame = 0.4f;
  constexpr std::uint32_t kFrames = 24;
  const std::vector<std::uint32_t> checked = {6, 15, 23};
  std::vector<output::ReadbackImage> frames;
  const renderer::RenderSettings taa = withAntiAliasing(renderer::AntiAliasing::Taa);
  for (std::uint32_t frame = 0; frame < kFrames; ++frame) {
    output::ReadbackImage image = render.session->render(1, turned(start, kDegreesPerFrame * float(frame)), taa);
    if (std::find(checked.begin(), checked.end(), frame) != checked.end()) frames.push_back(std::move(image));
  }
  for (std::size_t index = 0; index < checked.size(); ++index) {
    const renderer::CameraState camera = turned(start, kDegreesPerFrame * float(checked[index]));
    const output::ReadbackImage reference = render.session->renderSupersampled(32, camera, {});
    const output::ReadbackImage none = render.session->render(1, camera, {});
    const double value = psnr(frames[index], reference);
    std::printf("pan frame %u: taa %.2f dB, none %.2f dB against 32 supersamples\n", checked[index], value,
                psnr(none, reference));
    if (index + 1 == checked.size()) {
      saveForInspection(frames[index], "taa_pan_last");
      saveForInspection(reference, "taa_pan_last_supersampled");
    }
    EXPECT_GE(value, 30.0) << "pan frame " << checked[index];
  }
}

TEST_F(AntiAliasingTemporalTest, ACameraCutDropsTheHistory) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  TestRender render = prepareRender(context(), scene, testSky(), {160, 90});
  ASSERT_TRUE(render.session);
  const renderer::CameraState before = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  const renderer::CameraState after = turned(before, 120.0f);
  ASSERT_TRUE(renderer::isCameraCut(before, after, scene.bounds.radius()));
  const renderer::RenderSettings taa = withAntiAliasing(renderer::AntiAliasing::Taa);
  // The first TAA frame of a fresh history at `after` (the frames before it had no TAA).
  (void)render.session->render(1, after, {});
  const output::ReadbackImage fresh = render.session->render(1, after, taa);
  // 16 frames of the other view, then the cut.
  const output::ReadbackImage cut =
      render.session->render(17, [&](std::uint32_t frame) { return frame < 16 ? before : after; }, taa);
  EXPECT_EQ(meanDifference(cut, fresh), 0.0) << "the first frame after the cut shows something of the previous view";
  EXPECT_EQ(render.session->renderer().taaFramesSinceReset(), 1u);
  // A small turn is no cut: the history goes on.
  (void)render.session->render(1, turned(after, 0.5f), taa);
  EXPECT_EQ(render.session->renderer().taaFramesSinceReset(), 2u);
  // Supersampled frames jitter by their own schedule: TAA in their settings changes nothing.
  EXPECT_EQ(meanDifference(render.session->renderSupersampled(4, after, taa), render.session->renderSupersampled(4, after, {})),
            0.0);
}

// The moving-object scene: a lit wall at z = 0 facing +Z and a red emissive box in front of it.
struct WallScene {
  scene::CpuScene cpu;
  std::uint32_t box = 0;  // the box's instance
};

WallScene wallScene() {
  WallScene result;
  scene::CpuScene& scene = result.cpu;
  scene.name = "Wall";
  scene::Material wall;
  wall.name = "wall";
  wall.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  wall.metallicFactor = 0.0f;
  wall.roughnessFactor = 0.6f;
  scene.materials.push_back(wall);
  scene::Material box;
  box.name = "box";
  box.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  box.emissiveFactor = glm::vec3(1.0f, 0.1f, 0.05f);
  scene.materials.push_back(box);
  const int wallMesh = scene::addPlaneMesh(scene, 0, 6.0f, 6.0f);  // the xz plane: rotated to face +Z
  scene::addInstance(scene, wallMesh, glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f)),
                     "wall");
  const int boxMesh = scene::addBoxMesh(scene, 1, glm::vec3(0.4f));
  scene::addInstance(scene, boxMesh, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1.0f)), "box");
  result.box = static_cast<std::uint32_t>(scene.instances.size() - 1);
  scene.bounds = {glm::vec3(-6.0f, -6.0f, -1.0f), glm::vec3(6.0f, 6.0f, 2.0f)};
  return result;
}

renderer::CameraState wallCamera() {
  renderer::CameraState camera;
  camera.eye = {0.0f, 0.0f, 5.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.yfov = glm::radians(50.0f);
  camera.znear = 0.1f;
  camera.zfar = 50.0f;
  return camera;
}

renderer::RenderSettings wallSettings() {
  renderer::RenderSettings settings;
  settings.shadows = false;  // the box casts nothing on the wall: its uncovered pixels are the wall's alone
  return settings;
}

// The box's screen rectangle (pixels) with its centre at x = `centre`.
struct PixelRect {
  float left, top, right, bottom;
  [[nodiscard]] bool contains(float x, float y, float margin) const {
    return x >= left - margin && x <= right + margin && y >= top - margin && y <= bottom + margin;
  }
};

PixelRect boxRect(float centre, VkExtent2D extent) {
  const renderer::CameraState camera = wallCamera();
  const float aspect = float(extent.width) / float(extent.height);
  const glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
  PixelRect rect{1e9f, 1e9f, -1e9f, -1e9f};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 point(centre + ((corner & 1) ? 0.4f : -0.4f), (corner & 2) ? 0.4f : -0.4f, 1.0f + ((corner & 4) ? 0.4f : -0.4f));
    const glm::vec4 clip = viewProjection * glm::vec4(point, 1.0f);
    const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(extent.width, extent.height);
    rect = {std::min(rect.left, pixel.x), std::min(rect.top, pixel.y), std::max(rect.right, pixel.x),
            std::max(rect.bottom, pixel.y)};
  }
  return rect;
}

TEST_F(AntiAliasingTemporalTest, AMovingBoxLeavesNoTrailAndItsMotionVectorsAreItsTranslation) {
  WallScene wall = wallScene();
  constexpr VkExtent2D kExtent{320, 180};
  const std::vector<std::uint32_t> moving = {wall.box};
  TestRender render = prepareRender(context(), wall.cpu, testSky(), kExtent, VK_FORMAT_R32G32B32A32_SFLOAT,
                                    fastEnvironmentSettings(), {.movingInstances = moving});
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = wallCamera();
  // The box moves 0.04 m a frame to the right: 1.6 pixels at its depth (4 m from the eye, 180 px over 50 degrees).
  constexpr float kStep = 0.04f;
  constexpr std::uint32_t kFrames = 24;
  auto centreAt = [&](std::uint32_t frame) { return -1.0f + kStep * float(frame); };
  auto place = [&](float centre) {
    wall.cpu.instances[wall.box].world = glm::translate(glm::mat4(1.0f), glm::vec3(centre, 0.0f, 1.0f));
    render.scene->updateTransforms(wall.cpu);
  };

  // The wall alone: the box far out of the view.
  place(1000.0f);
  place(1000.0f);
  const output::ReadbackImage background = render.session->renderSupersampled(32, camera, wallSettings());
  saveForInspection(background, "taa_wall_background");

  const float focal = float(kExtent.height) * 0.5f / std::tan(camera.yfov * 0.5f);
  const float expectedMotion = -kStep * focal / 4.0f;  // the box's front face is 3.6 m away, its centre 4 m
  const PixelRect last = boxRect(centreAt(kFrames - 1), kExtent);
  const PixelRect trail = boxRect(centreAt(kFrames - 9), kExtent);  // where it was 8 frames before
  for (const renderer::GBufferPath path : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
    if (path == renderer::GBufferPath::Visibility && !render.session->renderer().visibilityAvailable()) continue;
    renderer::RenderSettings settings = withAntiAliasing(renderer::AntiAliasing::Taa, wallSettings());
    settings.gbuffer = path;
    place(centreAt(0));
    place(centreAt(0));
    (void)render.session->render(1, camera, renderer::RenderSettings{});  // no TAA: the next frame starts a history
    const output::ReadbackImage image =
        render.session->render(kFrames, [&](std::uint32_t) { return camera; }, settings,
                               [&](std::uint32_t frame) { place(centreAt(frame)); });
    saveForInspection(image, std::string("taa_moving_box_") + renderer::gbufferPathName(path));
    // The pixels the box covered up to 8 frames ago and has uncovered since (2 px from where it is now).
    std::size_t uncovered = 0;
    const double value = psnr(image, background, [&](std::uint32_t x, std::uint32_t y) {
      const float px = float(x) + 0.5f, py = float(y) + 0.5f;
      const bool inTrail = px >= trail.left && px < last.left - 2.0f && py >= trail.top + 2.0f && py <= trail.bottom - 2.0f;
      if (inTrail) ++uncovered;
      return inTrail;
    });
    std::printf("%s G-buffer: %zu uncovered pixels against the wall's supersampled render: %.2f dB\n",
                renderer::gbufferPathName(path), uncovered, value);
    EXPECT_GT(uncovered, 100u);
    EXPECT_GE(value, 30.0) << renderer::gbufferPathName(path);
    const glm::vec3 boxColour = pixelLinear(image, std::uint32_t((last.left + last.right) * 0.5f), kExtent.height / 2);
    EXPECT_GT(boxColour.r, 0.5f) << "the box is not where it should be";

    // Its motion vectors: one more frame moved by kStep, shown by --view motion.
    renderer::RenderSettings view = settings;
    view.debugView = shared::kViewMotion;
    const output::ReadbackImage motion = render.session->render(1, [&](std::uint32_t) { return camera; }, view,
                                                                [&](std::uint32_t) { place(centreAt(kFrames)); });
    saveForInspection(motion, std::string("taa_moving_box_motion_") + renderer::gbufferPathName(path));
    const glm::vec3 centre = pixelLinear(motion, std::uint32_t((last.left + last.right) * 0.5f + 1.6f), kExtent.height / 2);
    const glm::vec3 wallPixel = pixelLinear(motion, 20, 20);
    std::printf("  motion at the box %.3f, %.3f px (expected %.3f, 0), at the wall %.3f, %.3f\n", (centre.r - 0.5f) * 16.0f,
                (centre.g - 0.5f) * 16.0f, expectedMotion * 4.0f / 3.6f, (wallPixel.r - 0.5f) * 16.0f, (wallPixel.g - 0.5f) * 16.0f);
    // The front face is 3.6 m away: 4 / 3.6 of the centre's motion.
    EXPECT_NEAR((centre.r - 0.5f) * 16.0f, expectedMotion * 4.0f / 3.6f, 0.02f);
    EXPECT_NEAR((centre.g - 0.5f) * 16.0f, 0.0f, 0.02f);
    EXPECT_NEAR((wallPixel.r - 0.5f) * 16.0f, 0.0f, 1e-3f);
    EXPECT_NEAR((wallPixel.g - 0.5f) * 16.0f, 0.0f, 1e-3f);
  }
}

TEST_F(AntiAliasingTemporalTest, MotionVectorsOfACameraTranslationAreAnalytic) {
  WallScene wall = wallScene();
  wall.cpu.instances[wall.box].world = glm::translate(glm::mat4(1.0f), glm::vec3(1000.0f, 0.0f, 0.0f));
  constexpr VkExtent2D kExtent{160, 90};
  TestRender render = prepareRender(context(), wall.cpu, testSky(), kExtent);
  ASSERT_TRUE(render.session);
  renderer::CameraState camera = wallCamera();
  camera.zfar = 0.0f;  // infinite: the sky is at infinity
  camera.yfov = glm::radians(90.0f);  // the wall (6 m half size, 5 m away) and sky both in view
  renderer::RenderSettings settings;
  settings.debugView = shared::kViewMotion;
  // Two frames: the camera moves 0.1 m to the left and 0.05 m up between them (no cut).
  const glm::vec3 translation(-0.1f, 0.05f, 0.0f);
  const output::ReadbackImage motion = render.session->render(2, [&](std::uint32_t frame) {
    renderer::CameraState moved = camera;
    if (frame == 1) {
      moved.eye += translation;
      moved.target += translation;
    }
    return moved;
  }, settings);
  saveForInspection(motion, "taa_camera_translation_motion");
  // A wall point's previous pixel is current + motion: the camera moved left, so the wall moved right on
  // screen; back to where it was is to the left: x motion = translation.x * focal / 5 (y down: -translation.y).
  const float focal = float(kExtent.height) * 0.5f / std::tan(camera.yfov * 0.5f);
  const glm::vec2 expected(translation.x * focal / 5.0f, -translation.y * focal / 5.0f);
  const glm::vec3 wallPixel = pixelLinear(motion, kExtent.width / 2, kExtent.height / 2);
  const glm::vec2 measured((wallPixel.r - 0.5f) * 16.0f, (wallPixel.g - 0.5f) * 16.0f);
  // The sky: the top-left corner is beyond the wall (6 m half size at 5 m in a 90-degree view spans +-45 deg
  // vertically, and the 160x90 view is wider than that).
  const glm::vec3 skyPixel = pixelLinear(motion, 1, 1);
  std::printf("camera translation: wall motion %.4f, %.4f px (expected %.4f, %.4f); sky %.4f, %.4f\n", measured.x,
              measured.y, expected.x, expected.y, (skyPixel.r - 0.5f) * 16.0f, (skyPixel.g - 0.5f) * 16.0f);
  EXPECT_NEAR(measured.x, expected.x, 0.01f);
  EXPECT_NEAR(measured.y, expected.y, 0.01f);
  EXPECT_NEAR((skyPixel.r - 0.5f) * 16.0f, 0.0f, 0.01f);
  EXPECT_NEAR((skyPixel.g - 0.5f) * 16.0f, 0.0f, 0.01f);
  // A still camera: no motion anywhere.
  const output::ReadbackImage still = render.session->render(2, camera, settings);
  double largest = 0.0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      const glm::vec3 value = pixelLinear(still, x, y);
      largest = std::max({largest, double(std::abs(value.r - 0.5f)), double(std::abs(value.g - 0.5f))});
    }
  }
  EXPECT_EQ(largest, 0.0) << "a still camera has motion";
}

TEST_F(AntiAliasingTemporalTest, SkinnedVerticesCarryTheirMotion) {
  const std::string relative = "animation/RiggedSimple/glTF-Binary/RiggedSimple.glb";
  SKIP_WITHOUT_ASSET(assetPath(relative));
  auto loaded = scene::loadGltf(assetPath(relative), {.useTextureCache = false, .useGeometryCache = false});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->skins.size(), 1u);
  const std::uint32_t root = loaded->skins[0].joints[0];
  // The file gives the root bone as a matrix (a pure translation): as TRS, so that a channel can move it.
  scene::Node& bone = loaded->nodes[root];
  ASSERT_EQ(glm::mat3(bone.local), glm::mat3(1.0f));
  bone.hasMatrix = false;
  bone.transform = {.translation = glm::vec3(bone.local[3]), .rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f), .scale = glm::vec3(1.0f)};
  const renderer::CameraState camera = renderer::frameBounds(loaded->bounds, glm::radians(45.0f));
  // A slide of the root joint by `world` (3% of the bounds' radius along the camera's right) a second.
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const float radius = loaded->bounds.radius();
  const glm::vec3 world = right * (0.03f * radius);
  const int parent = loaded->nodes[root].parent;
  const glm::mat4 parentWorld = parent >= 0 ? loaded->nodes[static_cast<std::size_t>(parent)].world : glm::mat4(1.0f);
  const glm::vec3 local = glm::inverse(glm::mat3(parentWorld)) * world;
  scene::CpuScene sliding = *loaded;
  const glm::vec3 rest = sliding.nodes[root].transform.translation;
  scene::Animation slide;
  slide.name = "slide";
  slide.duration = 2.0f;
  slide.samplers.push_back(scene::AnimationSampler{.interpolation = scene::Interpolation::Linear,
                                                   .valuesPerKey = 3,
                                                   .times = {0.0f, 2.0f},  // t = 1 is mid-way (t wraps at 2)
                                                   .values = {rest.x, rest.y, rest.z, rest.x + 2.0f * local.x,
                                                              rest.y + 2.0f * local.y, rest.z + 2.0f * local.z}});
  slide.channels.push_back({.sampler = 0, .node = root, .path = scene::AnimationPath::Translation});
  sliding.animations = {slide};
  auto environment = passes::bakeEnvironment(context(), testSky(), fastEnvironmentSettings());
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  AnimatedRender render;
  ASSERT_NO_FATAL_FAILURE(prepare(context(), sliding, "all", 0.0, *environment, render, VK_FORMAT_R32G32B32A32_SFLOAT));
  ASSERT_TRUE(render.session->renderer().deforms());
  renderer::RenderSettings view;
  view.debugView = shared::kViewMotion;
  auto still = [&](std::uint32_t) { return camera; };
  (void)render.session->render(1, still, view, [&](std::uint32_t) { render.pose(0.0); });
  const output::ReadbackImage motion = render.session->render(1, still, view, [&](std::uint32_t) { render.pose(1.0); });
  const output::ReadbackImage held = render.session->render(1, still, view, [&](std::uint32_t) { render.pose(1.0); });
  saveForInspection(motion, "taa_skinned_motion");

  const float focal = float(kAnimatedExtent.height) * 0.5f / std::tan(camera.yfov * 0.5f);
  const float distance = glm::length(camera.eye - loaded->bounds.center());
  const float fastest = -glm::length(world) * focal / (distance - radius);
  const float slowest = -glm::length(world) * focal / (distance + radius);
  std::size_t moving = 0, wrong = 0;
  double largestHeld = 0.0;
  for (std::uint32_t y = 0; y < motion.height; ++y) {
    for (std::uint32_t x = 0; x < motion.width; ++x) {
      const glm::vec2 value = (glm::vec2(pixelLinear(motion, x, y)) - 0.5f) * 16.0f;
      const bool resting = std::abs(value.x) < 1e-3f && std::abs(value.y) < 1e-3f;
      const bool slid = value.x >= fastest - 0.02f && value.x <= slowest + 0.02f && std::abs(value.y) < 0.02f;
      if (!resting) ++moving;
      if (!resting && !slid) ++wrong;
      const glm::vec2 heldValue = glm::vec2(pixelLinear(held, x, y)) - 0.5f;
      largestHeld = std::max({largestHeld, double(std::abs(heldValue.x)), double(std::abs(heldValue.y))});
    }
  }
  std::printf("skinned slide: %zu moving pixels, %zu outside [%.3f, %.3f] px (x) or with y motion\n", moving, wrong,
              fastest, slowest);
  EXPECT_GT(moving, 200u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(largestHeld, 0.0) << "a held pose has motion";
}

TEST_F(AntiAliasingTemporalTest, BothGBufferAndLightingPathsGiveTheSameImage) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  TestRender render = prepareRender(context(), scene, testSky(), {160, 90});
  ASSERT_TRUE(render.session);
  const renderer::CameraState start = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  auto pan = [&](std::uint32_t frame) { return turned(start, 0.3f * float(frame)); };
  std::vector<output::ReadbackImage> images;
  for (const renderer::LightingPath lighting : {renderer::LightingPath::Compute, renderer::LightingPath::Fragment}) {
    for (const renderer::GBufferPath gbuffer : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
      if (gbuffer == renderer::GBufferPath::Visibility && !render.session->renderer().visibilityAvailable()) continue;
      renderer::RenderSettings settings = withAntiAliasing(renderer::AntiAliasing::Taa);
      settings.lighting = lighting;
      settings.gbuffer = gbuffer;
      (void)render.session->render(1, start, renderer::RenderSettings{});  // a fresh history for each
      images.push_back(render.session->render(12, pan, settings));
    }
  }
  ASSERT_GE(images.size(), 2u);
  for (std::size_t index = 1; index < images.size(); ++index) {
    const double mean = meanDifference(images[0], images[index]);
    std::printf("TAA, 12 panning frames: path combination %zu vs raster + compute: mean difference %.5f\n", index, mean);
    EXPECT_LT(mean, 1.0 / 255.0);
  }
}

class AntiAliasingTemporalSynchronizationTest : public GpuTest {
 protected:
  gpu::ContextOptions contextOptions() const override {
    return {.validation = true, .synchronizationValidation = true, .bestPractices = true};
  }
};

TEST_F(AntiAliasingTemporalSynchronizationTest, TaaAndMotionVectorsThroughAResize) {
  WallScene wall = wallScene();
  const std::vector<std::uint32_t> moving = {wall.box};
  TestRender render = prepareRender(context(), wall.cpu, testSky(), {96, 64}, VK_FORMAT_R32G32B32A32_SFLOAT,
                                    fastEnvironmentSettings(), {.movingInstances = moving});
  ASSERT_TRUE(render.session);
  const std::uint32_t errorsBefore = context_->validation().errors.load();
  const std::uint32_t warningsBefore = context_->validation().warnings.load();
  auto place = [&](std::uint32_t frame) {
    wall.cpu.instances[wall.box].world = glm::translate(glm::mat4(1.0f), glm::vec3(-1.0f + 0.05f * float(frame), 0.0f, 1.0f));
    render.scene->updateTransforms(wall.cpu);
  };
  auto camera = [&](std::uint32_t frame) {
    renderer::CameraState moved = wallCamera();
    moved.eye.x += 0.01f * float(frame);
    return moved;
  };
  for (const renderer::LightingPath lighting : {renderer::LightingPath::Compute, renderer::LightingPath::Fragment}) {
    for (const renderer::GBufferPath gbuffer : {renderer::GBufferPath::Raster, renderer::GBufferPath::Visibility}) {
      renderer::RenderSettings settings = withAntiAliasing(renderer::AntiAliasing::Taa);
      settings.lighting = lighting;
      settings.gbuffer = gbuffer;
      (void)render.session->render(4, camera, settings, place);
      settings.debugView = shared::kViewMotion;
      (void)render.session->render(2, camera, settings, place);
    }
  }
  renderer::RenderSettings everything = withAntiAliasing(renderer::AntiAliasing::Taa);
  everything.autoExposure = true;
  everything.ambientOcclusion = true;
  everything.bloomStrength = 0.05f;
  (void)render.session->render(3, camera, everything, place);
  ASSERT_TRUE(render.session->resize({61, 37}).ok());
  const output::ReadbackImage image = render.session->render(4, camera, everything, place);
  EXPECT_EQ(image.width, 61u);
  EXPECT_EQ(render.session->renderer().taaFramesSinceReset(), 4u) << "the resize did not restart the history";
  EXPECT_EQ(context_->validation().errors.load(), errorsBefore) << "validation errors (see the log above)";
  EXPECT_EQ(context_->validation().warnings.load(), warningsBefore) << "validation warnings not on the allow-list";
}

}  // namespace
}  // namespace salamander::test
