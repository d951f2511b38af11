// Tone mapping on lavapipe against C++ ports of the reference formulas, within 1/255, over a ramp of known
// HDR values: a skybox-only scene whose panorama spans ~14 stops (2^-9 .. 2^5) with a hue that varies, so
// that channel mixing (ACES, AgX matrices) and Khronos PBR Neutral's min-channel offset and desaturation
// are exercised. The HDR input each pixel carries is read back from a linear render at an exposure of
// 2^-6 (the output is clamped to [0, 1], and a power-of-two exposure scales floats exactly).
//
// References: Khronos PBR Neutral from its specification (github.com/KhronosGroup/ToneMapping,
// PBR_Neutral/README.md), written here in the specification's own form; ACES as Stephen Hill's RRT+ODT fit
// with its published row-major matrices; AgX as the common minimal implementation (inset matrix, log2
// encoding over [-12.47393, 4.026069] EV, 6th-order contrast polynomial, outset matrix, 2.2 power to linear);
// Reinhard x / (1 + x).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "scene/equirect.h"
#include "scene/hdr_image.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class TonemapTest : public GpuTest {};

using Color = glm::dvec3;
using Rows = double[3][3];

constexpr VkExtent2D kExtent{64, 64};
constexpr float kInputExposureEv = -6.0f;

Color multiplyRows(const Rows& rows, Color c) {
  return {rows[0][0] * c.r + rows[0][1] * c.g + rows[0][2] * c.b, rows[1][0] * c.r + rows[1][1] * c.g + rows[1][2] * c.b,
          rows[2][0] * c.r + rows[2][1] * c.g + rows[2][2] * c.b};
}

Color acesHill(Color c) {
  static constexpr Rows input = {{0.59719, 0.35458, 0.04823}, {0.07600, 0.90834, 0.01566}, {0.02840, 0.13383, 0.83777}};
  static constexpr Rows output = {
      {1.60475, -0.53108, -0.07367}, {-0.10208, 1.10813, -0.00605}, {-0.00327, -0.07276, 1.07602}};
  c = multiplyRows(input, c);
  for (int i = 0; i < 3; ++i) {
    const double v = c[i];
    c[i] = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
  }
  return glm::clamp(multiplyRows(output, c), 0.0, 1.0);
}

// The specification's formulation: f, p, p_n, g and the two cases of c_out.
Color khronosPbrNeutral(Color c) {
  const double f90 = 0.04;
  const double ks = 0.8 - f90;
  const double kd = 0.15;
  const double x = std::min({c.r, c.g, c.b});
  const double f = x <= 2.0 * f90 ? x - x * x / (4.0 * f90) : f90;
  const double p = std::max({c.r - f, c.g - f, c.b - f});
  if (p <= ks) return c - f;
  const double pn = 1.0 - (1.0 - ks) * (1.0 - ks) / (p + 1.0 - 2.0 * ks);
  const double g = 1.0 / (kd * (p - pn) + 1.0);
  return (c - f) * (pn / p) * g + Color(pn) * (1.0 - g);
}

Color agx(Color c) {
  static constexpr Rows inset = {{0.842479062253094, 0.0784335999999992, 0.0792237451477643},
                                 {0.0423282422610123, 0.878468636469772, 0.0791661274605434},
                                 {0.0423756549057051, 0.0784336, 0.879142973793104}};
  static constexpr Rows outset = {{1.19687900512017, -0.0980208811401368, -0.0990297440797205},
                                  {-0.0528968517574562, 1.15190312990417, -0.0989611768448433},
                                  {-0.0529716355144438, -0.0980434501171241, 1.15107367264116}};
  const double minimumEv = -12.47393;
  const double maximumEv = 4.026069;
  c = multiplyRows(inset, c);
  for (int i = 0; i < 3; ++i) {
    const double ev = std::clamp(std::log2(std::max(c[i], 1e-10)), minimumEv, maximumEv);
    const double t = (ev - minimumEv) / (maximumEv - minimumEv);
    c[i] = 15.5 * std::pow(t, 6) - 40.14 * std::pow(t, 5) + 31.96 * std::pow(t, 4) - 6.868 * std::pow(t, 3) +
           0.4298 * t * t + 0.1191 * t - 0.00232;
  }
  c = multiplyRows(outset, c);
  for (int i = 0; i < 3; ++i) c[i] = std::pow(std::max(c[i], 0.0), 2.2);
  return c;
}

Color reinhard(Color c) { return c / (1.0 + c); }

// Radiance 2^(-2 + 9 x) along direction (x, y, z): ~14 stops across the view; hue from orange (below) to
// blue (above).
scene::HdrImage rampPanorama(std::uint32_t width, std::uint32_t height) {
  scene::HdrImage image{.width = width, .height = height, .rgba = std::vector<float>(width * height * 4)};
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      const glm::vec3 direction = scene::equirectTexelDirection(x, y, width, height);
      const glm::vec3 tint = glm::mix(glm::vec3(1.0f, 0.5f, 0.2f), glm::vec3(0.25f, 0.6f, 1.0f), 0.5f + 0.5f * direction.y);
      const glm::vec3 radiance = tint * std::exp2(-2.0f + 9.0f * direction.x);
      std::copy_n(&radiance.x, 3, &image.rgba[(y * width + x) * 4]);
      image.rgba[(y * width + x) * 4 + 3] = 1.0f;
    }
  }
  return image;
}

struct Operator {
  const char* name;
  std::uint32_t tonemapper;
  std::function<Color(Color)> reference;
};

TEST_F(TonemapTest, OperatorsMatchTheirReferenceFormulasOnAnHdrRamp) {
  const scene::CpuScene empty;
  TestRender render = prepareRender(context(), empty, rampPanorama(256, 128), kExtent);
  ASSERT_TRUE(render.session);
  renderer::CameraState camera;
  camera.eye = {0.0f, 0.0f, 0.0f};
  camera.target = {0.0f, 0.0f, 1.0f};  // +X to the left, so x spans about +-0.77 at a 100 degree field of view
  camera.yfov = glm::radians(100.0f);

  renderer::RenderSettings settings = linearSettings();
  settings.exposureEv = kInputExposureEv;
  const output::ReadbackImage linear = render.session->render(1, camera, settings);
  std::vector<Color> hdr(kExtent.width * kExtent.height);
  double smallest = 1e30;
  double largest = 0.0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      const glm::vec3 value = pixelLinear(linear, x, y);
      ASSERT_LT(std::max({value.r, value.g, value.b}), 0.999f) << "the linear readback clipped; lower the exposure";
      const Color input = Color(value) * std::exp2(-static_cast<double>(kInputExposureEv));
      hdr[y * kExtent.width + x] = input;
      smallest = std::min({smallest, input.r, input.g, input.b});
      largest = std::max({largest, input.r, input.g, input.b});
    }
  }
  std::printf("[ tone mapping ] HDR input ramp spans %.4g .. %.4g\n", smallest, largest);
  EXPECT_LT(smallest, 0.01);
  EXPECT_GT(largest, 16.0);

  const Operator operators[] = {
      {"none", shared::kTonemapNone, [](Color c) { return glm::clamp(c, 0.0, 1.0); }},
      {"aces", shared::kTonemapAces, acesHill},
      {"khronos-pbr-neutral", shared::kTonemapKhronosPbrNeutral, khronosPbrNeutral},
      {"agx", shared::kTonemapAgx, agx},
      {"reinhard", shared::kTonemapReinhard, reinhard},
  };
  for (const Operator& op : operators) {
    for (const float exposureEv : {0.0f, 1.0f}) {
      settings.tonemapper = op.tonemapper;
      settings.exposureEv = exposureEv;
      const output::ReadbackImage mapped = render.session->render(1, camera, settings);
      if (exposureEv == 0.0f) saveForInspection(mapped, std::string("tonemap_") + op.name);
      double worst = 0.0;
      Color worstInput(0.0);
      for (std::uint32_t y = 0; y < kExtent.height; ++y) {
        for (std::uint32_t x = 0; x < kExtent.width; ++x) {
          const Color input = hdr[y * kExtent.width + x] * std::exp2(static_cast<double>(exposureEv));
          // The tone-map pass clamps every output to [0, 1] before writing it.
          const Color expected = glm::clamp(op.reference(input), 0.0, 1.0);
          const Color actual(pixelLinear(mapped, x, y));
          const double error = std::max({std::abs(actual.r - expected.r), std::abs(actual.g - expected.g),
                                         std::abs(actual.b - expected.b)});
          if (error > worst) {
            worst = error;
            worstInput = input;
          }
        }
      }
      std::printf("[ tone mapping ] %-20s exposure %+.0f EV: worst error %.5f (%.2f/255) at input (%.4g, %.4g, %.4g)\n",
                  op.name, exposureEv, worst, worst * 255.0, worstInput.r, worstInput.g, worstInput.b);
      EXPECT_LE(worst, 1.0 / 255.0) << op.name << " at exposure " << exposureEv;
    }
  }
}

// Properties of Khronos PBR Neutral that the specification promises, checked on the reference port so that
// the port itself is trustworthy: below the compression start it only subtracts the offset, and a bright
// grey maps to a grey below 1.
TEST(TonemapReference, KhronosPbrNeutralKeepsLowValuesAndCompressesHighOnes) {
  EXPECT_NEAR(khronosPbrNeutral(Color(0.18)).g, 0.14, 1e-12);  // offset 0.04 above x = 0.08
  EXPECT_NEAR(khronosPbrNeutral(Color(0.5, 0.3, 0.2)).r, 0.46, 1e-12);
  EXPECT_NEAR(khronosPbrNeutral(Color(0.02)).g, 0.02 * 0.02 * 6.25, 1e-12);  // x - (x - x^2 / 0.16) = 6.25 x^2
  const Color bright = khronosPbrNeutral(Color(100.0));
  EXPECT_LT(bright.g, 1.0);
  EXPECT_GT(bright.g, 0.99);
  EXPECT_NEAR(bright.r, bright.b, 1e-12);
}

}  // namespace
}  // namespace salamander::test
