// Screen-space ambient occlusion (passes/ambient_occlusion) on lavapipe, validation on:
//  - an open plane is unoccluded: the computed visibility (--view ssao) averages >= 0.98 over its pixels;
//  - the floor at the foot of a 90-degree wall sees a quarter space: the cosine-weighted visibility 0.5,
//    within 0.05 (the wall is in the upper half of every direction towards it: exactly half the
//    cosine-weighted hemisphere, at any distance well inside the search radius);
//  - off, the image is byte for byte the one without the setting, also after frames with it on;
//  - it darkens only the indirect light: with image-based lighting off, AO on changes nothing;
//  - both lighting paths and both G-buffer paths give the same image with it on (mean < 1/255).
// The white furnace with AO off (its default) is furnace_test.cpp, unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class AmbientOcclusionTest : public GpuTest {
 protected:
  void TearDown() override {
    render_ = {};
    GpuTest::TearDown();
  }
  TestRender render_;
};

// Where the centre ray of pixel (x, y) meets the plane y = 0, if it does in front of the camera.
std::optional<glm::dvec3> floorPoint(const renderer::CameraState& camera, VkExtent2D extent, std::uint32_t x,
                                     std::uint32_t y) {
  const double aspect = double(extent.width) / extent.height;
  const glm::dmat4 inverse =
      glm::inverse(glm::dmat4(camera.projection(float(aspect))) * glm::dmat4(camera.view()));
  const glm::dvec2 ndc{(x + 0.5) / extent.width * 2.0 - 1.0, (y + 0.5) / extent.height * 2.0 - 1.0};
  const glm::dvec4 onNearPlane = inverse * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 origin(camera.eye);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(onNearPlane) / onNearPlane.w - origin);
  if (direction.y >= -1e-6) return std::nullopt;
  return origin + direction * (-origin.y / direction.y);
}

renderer::RenderSettings occlusionView(float radius) {
  renderer::RenderSettings settings = linearSettings();
  settings.debugView = shared::kViewScreenSpaceAmbientOcclusion;
  settings.ambientOcclusion = true;
  settings.ambientOcclusionRadius = radius;
  return settings;
}

TEST_F(AmbientOcclusionTest, OpenPlaneIsUnoccluded) {
  const scene::CpuScene scene = scene::makePlaneScene(glm::vec3(0.5f), false);
  constexpr VkExtent2D kExtent{256, 192};
  render_ = prepareRender(context(), scene, testSky(), kExtent);
  ASSERT_TRUE(render_.session);
  ASSERT_TRUE(render_.session->renderer().ambientOcclusionAvailable());
  renderer::CameraState camera;
  camera.eye = {0.0f, 1.7f, 4.0f};
  camera.target = {0.0f, 0.0f, -2.0f};
  const output::ReadbackImage image = render_.session->render(1, camera, occlusionView(1.0f));
  saveForInspection(image, "ambient_occlusion_open_plane_ssao");
  double sum = 0.0, lowest = 1.0;
  int pixels = 0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      const std::optional<glm::dvec3> point = floorPoint(camera, kExtent, x, y);
      if (!point || std::abs(point->x) > 40.0 || std::abs(point->z) > 40.0) continue;  // the 100 m plane's inside
      const double visibility = pixelLinear(image, x, y).g;
      sum += visibility;
      lowest = std::min(lowest, visibility);
      ++pixels;
    }
  }
  ASSERT_GT(pixels, int(kExtent.width * kExtent.height / 3));
  const double mean = sum / pixels;
  EXPECT_GE(mean, 0.98);
  EXPECT_GE(lowest, 0.9);
  RecordProperty("meanVisibility", std::to_string(mean));
  std::printf("open plane: mean visibility %.4f, lowest %.4f over %d pixels\n", mean, lowest, pixels);
}

TEST_F(AmbientOcclusionTest, FootOfAWallSeesAQuarterSpace) {
  // The plane scene's floor and a wall through the origin facing +Z (the plane mesh turned up about X).
  scene::CpuScene scene = scene::makePlaneScene(glm::vec3(0.5f), false);
  const int wall = scene::addPlaneMesh(scene, 0, 50.0f, 50.0f);
  scene::addInstance(scene, wall, glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)), "wall");
  constexpr VkExtent2D kExtent{512, 512};
  render_ = prepareRender(context(), scene, testSky(), kExtent);
  ASSERT_TRUE(render_.session);
  renderer::CameraState camera;
  camera.eye = {0.0f, 2.5f, 2.5f};
  camera.target = {0.0f, 0.0f, 0.0f};
  constexpr float kRadius = 1.0f;
  const output::ReadbackImage image = render_.session->render(1, camera, occlusionView(kRadius));
  saveForInspection(image, "ambient_occlusion_wall_ssao");
  // Floor pixels 0.5 to 2.5 cm in front of the wall (about 2 pixel rows), within a metre of the view's centre
  // line: at most 2.5% of the radius away from the corner.
  double sum = 0.0;
  int pixels = 0;
  double farSum = 0.0;
  int farPixels = 0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      const std::optional<glm::dvec3> point = floorPoint(camera, kExtent, x, y);
      if (!point || std::abs(point->x) > 1.0) continue;
      const double visibility = pixelLinear(image, x, y).g;
      if (point->z >= 0.005 && point->z <= 0.025) {
        sum += visibility;
        ++pixels;
      } else if (point->z >= 1.1 * kRadius && point->z <= 1.4 * kRadius) {  // beyond the radius: open floor
        farSum += visibility;
        ++farPixels;
      }
    }
  }
  ASSERT_GT(pixels, 100);
  ASSERT_GT(farPixels, 100);
  const double mean = sum / pixels;
  EXPECT_NEAR(mean, 0.5, 0.05) << "the cosine-weighted visibility of a quarter space";
  EXPECT_GE(farSum / farPixels, 0.98) << "the floor beyond the radius is open";
  RecordProperty("cornerVisibility", std::to_string(mean));
  std::printf("foot of a wall (0.5..2.5 cm, radius %.1f m): mean visibility %.4f over %d pixels; open floor %.4f\n",
              kRadius, mean, pixels, farSum / farPixels);
}

TEST_F(AmbientOcclusionTest, OffIsTodaysImageAndOnDarkensOnlyIndirectLight) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  render_ = prepareRender(context(), scene, testSky(), {256, 144}, VK_FORMAT_R8G8B8A8_SRGB);
  ASSERT_TRUE(render_.session);
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings;
  settings.exposureEv = -2.0f;
  const output::ReadbackImage before = render_.session->render(2, camera, settings);
  renderer::RenderSettings on = settings;
  on.ambientOcclusion = true;
  const output::ReadbackImage withOcclusion = render_.session->render(2, camera, on);
  const output::ReadbackImage after = render_.session->render(2, camera, settings);
  saveForInspection(withOcclusion, "ambient_occlusion_default_scene_on");
  ASSERT_EQ(before.rgba8.size(), after.rgba8.size());
  EXPECT_EQ(std::memcmp(before.rgba8.data(), after.rgba8.data(), before.rgba8.size()), 0)
      << "AO off must leave the image exactly as it was";
  // Darker only: compared without tone mapping (Khronos PBR Neutral's offset couples the channels, so a
  // darker channel can brighten the others by a code).
  renderer::RenderSettings linear = linearSettings();
  linear.exposureEv = -2.0f;
  const output::ReadbackImage linearOff = render_.session->render(2, camera, linear);
  linear.ambientOcclusion = true;
  const output::ReadbackImage linearOn = render_.session->render(2, camera, linear);
  long darker = 0, brighter = 0;
  for (std::size_t index = 0; index < linearOff.rgba8.size(); ++index) {
    if (index % 4 == 3) continue;
    darker += linearOn.rgba8[index] < linearOff.rgba8[index];
    brighter += linearOn.rgba8[index] > linearOff.rgba8[index];
  }
  EXPECT_GT(darker, long(before.rgba8.size() / 100)) << "AO on should darken the contact regions";
  EXPECT_EQ(brighter, 0) << "occlusion never adds light";

  // Without image-based light there is no indirect light to occlude: AO on changes nothing.
  renderer::RenderSettings direct = settings;
  direct.imageBasedLighting = false;
  const output::ReadbackImage directOff = render_.session->render(2, camera, direct);
  direct.ambientOcclusion = true;
  const output::ReadbackImage directOn = render_.session->render(2, camera, direct);
  EXPECT_EQ(std::memcmp(directOff.rgba8.data(), directOn.rgba8.data(), directOff.rgba8.size()), 0)
      << "AO must darken only the indirect (image-based) light";
  std::printf("default scene, AO on: %ld of %zu channel values darker, %ld brighter\n", darker,
              before.rgba8.size() / 4 * 3, brighter);
}

TEST_F(AmbientOcclusionTest, BothLightingPathsAndBothGBufferPathsAgree) {
  const scene::CpuScene scene = scene::makeDefaultScene();
  constexpr VkExtent2D kExtent{320, 180};
  render_ = prepareRender(context(), scene, testSky(), kExtent, VK_FORMAT_R8G8B8A8_SRGB);
  ASSERT_TRUE(render_.session);
  ASSERT_TRUE(render_.session->renderer().visibilityAvailable()) << "lavapipe runs the visibility path";
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  auto renderWith = [&](renderer::LightingPath lighting, renderer::GBufferPath gbuffer, std::uint32_t view) {
    renderer::RenderSettings settings;
    settings.exposureEv = -2.0f;
    settings.ambientOcclusion = true;
    settings.lighting = lighting;
    settings.gbuffer = gbuffer;
    settings.debugView = view;
    return render_.session->render(2, camera, settings);
  };
  for (const std::uint32_t view : {shared::kViewFinal, shared::kViewScreenSpaceAmbientOcclusion}) {
    const output::ReadbackImage reference =
        renderWith(renderer::LightingPath::Fragment, renderer::GBufferPath::Raster, view);
    const struct {
      renderer::LightingPath lighting;
      renderer::GBufferPath gbuffer;
      const char* name;
    } variants[] = {{renderer::LightingPath::Compute, renderer::GBufferPath::Raster, "compute lighting, raster"},
                    {renderer::LightingPath::Fragment, renderer::GBufferPath::Visibility, "fragment lighting, visibility"},
                    {renderer::LightingPath::Compute, renderer::GBufferPath::Visibility, "compute lighting, visibility"}};
    for (const auto& variant : variants) {
      const output::ReadbackImage image = renderWith(variant.lighting, variant.gbuffer, view);
      ASSERT_EQ(image.rgba8.size(), reference.rgba8.size());
      double difference[3] = {0.0, 0.0, 0.0};
      int largest = 0;
      for (std::size_t index = 0; index < image.rgba8.size(); ++index) {
        if (index % 4 == 3) continue;
        const int delta = std::abs(int(image.rgba8[index]) - int(reference.rgba8[index]));
        difference[index % 4] += delta;
        largest = std::max(largest, delta);
      }
      const double pixels = double(kExtent.width) * kExtent.height;
      for (int channel = 0; channel < 3; ++channel) {
        EXPECT_LT(difference[channel] / pixels, 1.0) << variant.name << ", view " << view << ", channel " << channel;
      }
      std::printf("AO on, view %s, %s vs fragment lighting, raster: mean |difference| (1/255) %.4f %.4f %.4f, largest %d\n",
                  renderer::debugViewName(view), variant.name, difference[0] / pixels, difference[1] / pixels,
                  difference[2] / pixels, largest);
    }
  }
}

}  // namespace
}  // namespace salamander::test
