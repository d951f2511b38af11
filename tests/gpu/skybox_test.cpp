// The skybox on lavapipe: with an empty scene every pixel is background, and must show the panorama
// sampled along that pixel's view ray, looked up on the CPU with src/scene/equirect.h (bilinear, as the
// bake reads it). The panorama encodes its own direction (colour = 0.5 + 0.4 * d), smooth enough that
// the cube resampling error stays well under the tolerance yet any mirrored or turned axis shows at once.
// The environment rotation is checked against its documentation (render_settings.h, lighting.glsl
// environmentDirection): 90 degrees is the stored orientation; otherwise the lookup direction turns
// about +Y by (rotation - 90) degrees, counter-clockwise seen from above (+Z towards +X).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "scene/equirect.h"
#include "scene/hdr_image.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class SkyboxTest : public GpuTest {};

constexpr VkExtent2D kExtent{96, 96};

// Each texel holds 0.5 + 0.4 * (its direction): red grows towards +X, green towards +Y, blue towards +Z.
scene::HdrImage directionPanorama(std::uint32_t width, std::uint32_t height) {
  scene::HdrImage image{.width = width, .height = height, .rgba = std::vector<float>(width * height * 4)};
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const glm::vec3 direction = scene::equirectTexelDirection(x, y, width, height);
      const glm::vec3 color = 0.5f + 0.4f * direction;
      std::copy_n(&color.x, 3, &image.rgba[(y * width + x) * 4]);
      image.rgba[(y * width + x) * 4 + 3] = 1.0f;
    }
  }
  return image;
}

// Bilinear lookup with texel centres at (i + 0.5) / size, wrapping in u and clamping in v (the sampler
// the bake uses for panoramas).
glm::vec3 sampleBilinear(const scene::HdrImage& image, glm::vec2 uv) {
  const float fx = uv.x * static_cast<float>(image.width) - 0.5f;
  const float fy = std::clamp(uv.y * static_cast<float>(image.height) - 0.5f, 0.0f, static_cast<float>(image.height - 1));
  const int x0 = static_cast<int>(std::floor(fx));
  const int y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0);
  const float ty = fy - static_cast<float>(y0);
  auto at = [&](int x, int y) {
    const auto wrappedX = static_cast<std::uint32_t>((x % static_cast<int>(image.width) + image.width) % image.width);
    const auto clampedY = static_cast<std::uint32_t>(std::clamp(y, 0, static_cast<int>(image.height) - 1));
    return glm::vec3(image.texel(wrappedX, clampedY));
  };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), tx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), tx), ty);
}

// The unit view ray through pixel (x, y).
glm::vec3 viewRay(const renderer::CameraState& camera, std::uint32_t x, std::uint32_t y) {
  const float aspect = static_cast<float>(kExtent.width) / static_cast<float>(kExtent.height);
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection(aspect)) * glm::dmat4(camera.view()));
  const glm::dvec2 ndc{(x + 0.5) / kExtent.width * 2.0 - 1.0, (y + 0.5) / kExtent.height * 2.0 - 1.0};
  const glm::dvec4 onNearPlane = inverse * glm::dvec4(ndc, 1.0, 1.0);
  return glm::vec3(glm::normalize(glm::dvec3(onNearPlane) / onNearPlane.w - glm::dvec3(camera.eye)));
}

// The documented rotation: the stored panorama is looked up along Ry(rotation - 90 degrees) * direction.
glm::vec3 rotatedLookup(glm::vec3 direction, float rotationDegrees) {
  const float angle = glm::radians(rotationDegrees - 90.0f);
  const float s = std::sin(angle);
  const float c = std::cos(angle);
  return {c * direction.x + s * direction.z, direction.y, -s * direction.x + c * direction.z};
}

struct SkyComparison {
  double worst = 0.0;  // largest |rendered - expected| over channels, relative to the expected value
  glm::uvec2 worstPixel{0};
  glm::vec3 worstExpected{0.0f};
  glm::vec3 worstActual{0.0f};
};

SkyComparison compareSky(const output::ReadbackImage& image, const renderer::CameraState& camera,
                         const std::function<glm::vec3(glm::vec3)>& expectedAlong) {
  SkyComparison comparison;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 expected = expectedAlong(viewRay(camera, x, y));
      const glm::vec3 actual = pixelLinear(image, x, y);
      for (int channel = 0; channel < 3; ++channel) {
        const double error = std::abs(actual[channel] - expected[channel]) / expected[channel];
        if (error > comparison.worst) comparison = {error, {x, y}, expected, actual};
      }
    }
  }
  return comparison;
}

std::string describe(const SkyComparison& comparison) {
  return fmt::format("worst {:.2f}% at ({}, {}): expected ({:.4f}, {:.4f}, {:.4f}) got ({:.4f}, {:.4f}, {:.4f})",
                     comparison.worst * 100.0, comparison.worstPixel.x, comparison.worstPixel.y,
                     comparison.worstExpected.x, comparison.worstExpected.y, comparison.worstExpected.z,
                     comparison.worstActual.x, comparison.worstActual.y, comparison.worstActual.z);
}

TEST_F(SkyboxTest, BackgroundIsThePanoramaAlongTheViewRayAtEveryRotation) {
  const scene::HdrImage panorama = directionPanorama(256, 128);
  const scene::CpuScene empty;
  TestRender render = prepareRender(context(), empty, panorama, kExtent);
  ASSERT_TRUE(render.session);

  // Two views: one above the horizon towards +X/+Z (seeing the zenith's neighbourhood), one looking down.
  renderer::CameraState up;
  up.eye = {0.0f, 0.0f, 0.0f};
  up.target = {0.6f, 0.5f, 0.6f};
  up.yfov = glm::radians(90.0f);
  renderer::CameraState down = up;
  down.target = {-0.7f, -0.6f, 0.2f};

  for (const float rotation : {90.0f, 135.0f, 0.0f}) {
    renderer::RenderSettings settings = linearSettings();
    settings.environmentRotationDegrees = rotation;
    for (const renderer::CameraState* camera : {&up, &down}) {
      const output::ReadbackImage image = render.session->render(1, *camera, settings);
      const std::string name = fmt::format("skybox_rotation_{:.0f}_{}", rotation, camera == &up ? "up" : "down");
      saveForInspection(image, name);
      // Against the CPU lookup of the panorama (what the bake resamples into the cube)...
      const SkyComparison lookup = compareSky(image, *camera, [&](glm::vec3 direction) {
        return sampleBilinear(panorama, scene::directionToEquirect(rotatedLookup(direction, rotation)));
      });
      // ...and against the panorama's analytic content, which pins the orientation independently of equirect.h.
      const SkyComparison analytic = compareSky(image, *camera, [&](glm::vec3 direction) {
        return 0.5f + 0.4f * rotatedLookup(direction, rotation);
      });
      std::printf("[ %s ] vs CPU bilinear lookup: %s\n[ %s ] vs analytic direction colour: %s\n", name.c_str(),
                  describe(lookup).c_str(), name.c_str(), describe(analytic).c_str());
      EXPECT_LT(lookup.worst, 0.02) << name << ": " << describe(lookup);
      EXPECT_LT(analytic.worst, 0.02) << name << ": " << describe(analytic);
    }
  }

  // The sign of the rotation, stated without the formula: at 180 degrees the lookup has turned 90 degrees
  // counter-clockwise seen from above, so looking along -X shows what the stored panorama holds at +Z.
  renderer::CameraState alongMinusX;
  alongMinusX.eye = {0.0f, 0.0f, 0.0f};
  alongMinusX.target = {-1.0f, 0.0f, 0.0f};
  renderer::RenderSettings turned = linearSettings();
  turned.environmentRotationDegrees = 180.0f;
  const output::ReadbackImage image = render.session->render(1, alongMinusX, turned);
  const glm::vec3 centre = pixelLinear(image, kExtent.width / 2, kExtent.height / 2);
  std::printf("[ rotation 180 ] looking along -X shows (%.3f, %.3f, %.3f); stored +Z is (0.5, 0.5, 0.9)\n", centre.r,
              centre.g, centre.b);
  EXPECT_NEAR(centre.b, 0.9f, 0.02f) << "expected the stored +Z (blue) side";
  EXPECT_NEAR(centre.r, 0.5f, 0.02f);
}

}  // namespace
}  // namespace salamander::test
