// The IBL bake on lavapipe: white furnace (uniform radiance stays 1 through every filter), the BRDF LUT
// against an independent CPU quadrature, the cube orientation against src/scene/equirect.h, and the
// `salamander ibl` files. Settings are small so that each bake takes well under a second.
#include <spng.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "passes/ibl_bake/environment.h"
#include "passes/ibl_bake/readback.h"
#include "scene/equirect.h"
#include "scene/hdr_image.h"
#include "support/gpu_test_support.h"
#include "support/test_paths.h"

namespace salamander {
namespace {

// Synchronization validation too: every barrier of the bake comes from the render graph, so this checks
// that the declared uses (per-mip imports, final uses) are complete.
class IblBakeTest : public test::GpuTest {
 protected:
  gpu::ContextOptions contextOptions() const override {
    return {.validation = true, .synchronizationValidation = true};
  }
};

constexpr double kPi = 3.14159265358979323846;

passes::EnvironmentSettings smallSettings() {
  return {.cubeSize = 64,
          .irradianceSize = 16,
          .prefilteredSize = 32,
          .prefilteredMips = 6,
          .specularSamples = 64,
          .irradianceSamples = 64,
          .brdfLutSize = 32,
          .brdfSamples = 512};
}

Result<passes::Environment> bakeUniform(gpu::GpuContext& context) {
  return passes::bakeEnvironment(context, scene::makeUniformEnvironment(glm::vec3(1.0f)), smallSettings());
}

// The C++ twin of ibl_common.glsl's cubeTexelDirection (Vulkan face order and (s, t) conventions).
glm::vec3 cubeTexelDirection(std::uint32_t x, std::uint32_t y, std::uint32_t face, std::uint32_t size) {
  const float a = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(size) - 1.0f;
  const float b = 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(size) - 1.0f;
  const std::array<glm::vec3, 6> directions{glm::vec3(1, -b, -a), glm::vec3(-1, -b, a), glm::vec3(a, 1, b),
                                            glm::vec3(a, -1, -b), glm::vec3(a, -b, 1), glm::vec3(-a, -b, -1)};
  return glm::normalize(directions[face]);
}

passes::ImageReadback readAll(gpu::GpuContext& context, const gpu::Image& image, std::uint32_t mip) {
  auto readback = passes::readImage(context, image, mip, 0, image.layers());
  EXPECT_TRUE(readback.ok()) << (readback.ok() ? "" : readback.error().message);
  return readback.ok() ? std::move(readback).value() : passes::ImageReadback{};
}

// Largest |value - expected| / expected over the RGB channels of every texel.
double maxRelativeError(const passes::ImageReadback& image, double expected) {
  double worst = 0.0;
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    if (image.channels == 4 && i % 4 == 3) continue;
    worst = std::max(worst, std::abs(image.values[i] - expected) / expected);
  }
  return worst;
}

TEST_F(IblBakeTest, UniformEnvironmentStaysOneThroughEveryFilter) {
  auto environment = bakeUniform(context());
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  EXPECT_EQ(environment->prefilteredMips, 6u);
  EXPECT_GT(environment->timings.cubeMs, 0.0);
  EXPECT_GT(environment->timings.prefilterMs, 0.0);

  for (std::uint32_t mip = 0; mip < environment->environmentCube.mipLevels(); ++mip) {
    EXPECT_LT(maxRelativeError(readAll(context(), environment->environmentCube, mip), 1.0), 0.02) << "mip " << mip;
  }
  const passes::ImageReadback irradiance = readAll(context(), environment->irradianceCube, 0);
  EXPECT_EQ(irradiance.width, 16u);
  EXPECT_LT(maxRelativeError(irradiance, 1.0), 0.02);
  for (std::uint32_t mip = 0; mip < environment->prefilteredCube.mipLevels(); ++mip) {
    const passes::ImageReadback level = readAll(context(), environment->prefilteredCube, mip);
    EXPECT_EQ(level.width, std::max(1u, 32u >> mip));
    EXPECT_LT(maxRelativeError(level, 1.0), 0.02) << "prefiltered mip " << mip;
  }
}

// A sky dome of radiance L(w) = max(w.y, 0) has closed-form cosine convolutions: E(n) / pi is
// (1/pi) integral max(w.y, 0) max(w.n, 0) dw = 2/3 for n = +Y, 2 / (3 pi) for a horizontal n, 0 for -Y.
TEST_F(IblBakeTest, IrradianceOfSkyDomeMatchesClosedForm) {
  scene::HdrImage panorama{.width = 256, .height = 128};
  panorama.rgba.resize(std::size_t{256} * 128 * 4);
  for (std::uint32_t y = 0; y < panorama.height; ++y) {
    for (std::uint32_t x = 0; x < panorama.width; ++x) {
      const float radiance = std::max(scene::equirectTexelDirection(x, y, panorama.width, panorama.height).y, 0.0f);
      float* texel = panorama.rgba.data() + (std::size_t{y} * panorama.width + x) * 4;
      texel[0] = texel[1] = texel[2] = radiance;
      texel[3] = 1.0f;
    }
  }
  passes::EnvironmentSettings settings = smallSettings();
  settings.irradianceSamples = 256;
  auto environment = passes::bakeEnvironment(context(), panorama, settings);
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  const passes::ImageReadback irradiance = readAll(context(), environment->irradianceCube, 0);
  // The mean of the four texels around each face centre (normals within 5 degrees of the face axis).
  auto centre = [&](std::uint32_t face) {
    const std::uint32_t half = irradiance.width / 2;
    return (irradiance.at(face, half - 1, half - 1, 1) + irradiance.at(face, half, half - 1, 1) +
            irradiance.at(face, half - 1, half, 1) + irradiance.at(face, half, half, 1)) / 4.0;
  };
  // Tolerances allow for the Sample Viewer's mip selection, which reads blurrier mips than the samples'
  // solid angles call for: the horizon's kink leaks downwards (+Y -5%, sides +4%, -Y 0.013 measured).
  EXPECT_NEAR(centre(2), 2.0 / 3.0, 0.08 * 2.0 / 3.0) << "+Y";
  EXPECT_NEAR(centre(3), 0.0, 0.025) << "-Y";
  for (std::uint32_t face : {0u, 1u, 4u, 5u}) {
    EXPECT_NEAR(centre(face), 2.0 / (3.0 * kPi), 0.07 * 2.0 / (3.0 * kPi)) << "face " << face;
  }
}

// Independent reference for the LUT: midpoint quadrature over the hemisphere of l (no importance
// sampling) of f(v,l) (n.l) with the Fresnel split, f = D V (glTF BRDF, alpha = roughness^2).
glm::dvec2 referenceBrdf(double NdotV, double roughness) {
  const double alpha = roughness * roughness;
  const double alpha2 = alpha * alpha;
  const glm::dvec3 v(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
  constexpr int kTheta = 1024;
  constexpr int kPhi = 512;
  glm::dvec2 sum(0.0);
  for (int i = 0; i < kTheta; ++i) {
    const double theta = (i + 0.5) / kTheta * (kPi / 2.0);
    for (int j = 0; j < kPhi; ++j) {
      const double phi = (j + 0.5) / kPhi * 2.0 * kPi;
      const glm::dvec3 l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const glm::dvec3 h = glm::normalize(l + v);
      const double NdotL = l.z;
      const double NdotH = h.z;
      const double VdotH = glm::dot(v, h);
      const double f = NdotH * NdotH * (alpha2 - 1.0) + 1.0;
      const double distribution = alpha2 / (kPi * f * f);
      const double ggxV = NdotL * std::sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2);
      const double ggxL = NdotV * std::sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2);
      const double visibility = 0.5 / (ggxV + ggxL);
      const double fresnel = std::pow(1.0 - VdotH, 5.0);
      const double weight = distribution * visibility * NdotL * std::sin(theta);  // dl = sin(theta) dtheta dphi
      sum += glm::dvec2((1.0 - fresnel) * weight, fresnel * weight);
    }
  }
  return sum * ((kPi / 2.0) / kTheta) * (2.0 * kPi / kPhi);
}

TEST_F(IblBakeTest, BrdfLutMatchesReference) {
  auto environment = bakeUniform(context());
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  const passes::ImageReadback lut = readAll(context(), environment->brdfLut, 0);
  ASSERT_EQ(lut.width, 32u);
  ASSERT_EQ(lut.channels, 2u);
  // Roughness ~0 is a mirror: scale + bias = 1 whatever the angle.
  for (std::uint32_t x = 0; x < lut.width; ++x) {
    EXPECT_NEAR(lut.at(0, x, 0, 0) + lut.at(0, x, 0, 1), 1.0, 0.03) << "NdotV column " << x;
  }
  // Texel (i, j) is (NdotV, roughness) = ((i + 0.5) / 32, (j + 0.5) / 32).
  for (const auto& [i, j] : {std::pair{4u, 10u}, {16u, 16u}, {28u, 24u}, {10u, 31u}}) {
    const glm::dvec2 expected = referenceBrdf((i + 0.5) / 32.0, (j + 0.5) / 32.0);
    const double scale = lut.at(0, i, j, 0);
    const double bias = lut.at(0, i, j, 1);
    EXPECT_NEAR(scale, expected.x, 0.02 * expected.x + 2e-3) << "texel " << i << "," << j;
    EXPECT_NEAR(bias, expected.y, 0.02 * expected.y + 2e-3) << "texel " << i << "," << j;
  }
}

// Three small spots in different channels: red around +Z (the panorama's centre), green around +X and
// blue around an off-axis direction. Each channel's brightest cube texel must look at its spot.
TEST_F(IblBakeTest, CubeOrientationFollowsEquirectConvention) {
  const std::array<glm::vec3, 3> spots{glm::vec3(0, 0, 1), glm::vec3(1, 0, 0),
                                       glm::normalize(glm::vec3(-0.5f, 0.6f, -0.6f))};
  scene::HdrImage panorama{.width = 256, .height = 128};
  panorama.rgba.assign(std::size_t{256} * 128 * 4, 0.0f);
  for (std::uint32_t y = 0; y < panorama.height; ++y) {
    for (std::uint32_t x = 0; x < panorama.width; ++x) {
      const glm::vec3 direction = scene::equirectTexelDirection(x, y, panorama.width, panorama.height);
      float* texel = panorama.rgba.data() + (std::size_t{y} * panorama.width + x) * 4;
      for (std::size_t channel = 0; channel < spots.size(); ++channel) {
        if (glm::dot(direction, spots[channel]) > std::cos(glm::radians(8.0f))) texel[channel] = 50.0f;
      }
      texel[3] = 1.0f;
    }
  }
  auto environment = passes::bakeEnvironment(context(), panorama, smallSettings());
  ASSERT_TRUE(environment.ok()) << environment.error().message;

  for (const auto& [image, name] : {std::pair{&environment->environmentCube, "environment"},
                                    {&environment->irradianceCube, "irradiance"},
                                    {&environment->prefilteredCube, "prefiltered mip 0"}}) {
    const passes::ImageReadback cube = readAll(context(), *image, 0);
    for (std::uint32_t channel = 0; channel < spots.size(); ++channel) {
      float brightest = -1.0f;
      std::uint32_t brightestFace = 0;
      glm::vec3 brightestDirection(0.0f);
      for (std::uint32_t face = 0; face < 6; ++face) {
        for (std::uint32_t y = 0; y < cube.height; ++y) {
          for (std::uint32_t x = 0; x < cube.width; ++x) {
            if (cube.at(face, x, y, channel) > brightest) {
              brightest = cube.at(face, x, y, channel);
              brightestFace = face;
              brightestDirection = cubeTexelDirection(x, y, face, cube.width);
            }
          }
        }
      }
      // The irradiance lobe is flat near its peak (cos 25 deg = 0.9) and its 16-texel faces are coarse.
      const float minimumCosine = image == &environment->irradianceCube ? 0.85f : 0.97f;
      EXPECT_GT(glm::dot(brightestDirection, spots[channel]), minimumCosine) << name << " channel " << channel;
      if (channel == 0) {
        EXPECT_EQ(brightestFace, 4u) << name << ": +Z must land on face 4";
      }
      if (channel == 1) {
        EXPECT_EQ(brightestFace, 0u) << name << ": +X must land on face 0";
      }
    }
  }
}

TEST_F(IblBakeTest, WriteEnvironmentWritesEveryFile) {
  auto environment = bakeUniform(context());
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  const std::filesystem::path directory = test::outputDirectory() / "ibl_bake";
  std::filesystem::remove_all(directory);
  const Status written = passes::writeEnvironment(context(), *environment, directory);
  ASSERT_TRUE(written.ok()) << written.error().message;

  for (std::uint32_t face = 0; face < 6; ++face) {
    EXPECT_TRUE(std::filesystem::exists(directory / fmt::format("environment_face{}.hdr", face)));
    EXPECT_TRUE(std::filesystem::exists(directory / fmt::format("irradiance_face{}.hdr", face)));
    for (std::uint32_t mip = 0; mip < 6; ++mip) {
      EXPECT_TRUE(std::filesystem::exists(directory / fmt::format("prefiltered_mip{}_face{}.hdr", mip, face)));
    }
  }
  auto face = scene::loadHdr(directory / "irradiance_face2.hdr");
  ASSERT_TRUE(face.ok()) << face.error().message;
  EXPECT_EQ(face->width, 16u);
  EXPECT_NEAR(face->texel(3, 5).g, 1.0f, 0.02f);

  // The LUT's PNG: 16-bit RGB, read back with libspng as host-endian 16-bit RGBA.
  std::ifstream file(directory / "brdf_lut.png", std::ios::binary);
  const std::vector<char> encoded((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  spng_ctx* decoder = spng_ctx_new(0);
  ASSERT_NE(decoder, nullptr);
  ASSERT_EQ(spng_set_png_buffer(decoder, encoded.data(), encoded.size()), 0);
  spng_ihdr header{};
  ASSERT_EQ(spng_get_ihdr(decoder, &header), 0);
  std::size_t decodedBytes = 0;
  ASSERT_EQ(spng_decoded_image_size(decoder, SPNG_FMT_RGBA16, &decodedBytes), 0);
  std::vector<std::uint16_t> rgba(decodedBytes / 2);
  ASSERT_EQ(spng_decode_image(decoder, rgba.data(), decodedBytes, SPNG_FMT_RGBA16, 0), 0);
  spng_ctx_free(decoder);
  const int width = static_cast<int>(header.width);
  const int height = static_cast<int>(header.height);
  EXPECT_EQ(width, 32);
  EXPECT_EQ(height, 32);
  EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR);
  EXPECT_EQ(header.bit_depth, 16);
  std::vector<std::uint16_t> pixels(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t index = 0; index * 3 < pixels.size(); ++index) {
    for (std::size_t channel = 0; channel < 3; ++channel) pixels[index * 3 + channel] = rgba[index * 4 + channel];
  }
  // Row 0 is roughness ~0, the last column NdotV ~1: scale ~1, bias ~0.
  const std::uint16_t* mirror = pixels.data() + (31 * 3);
  EXPECT_NEAR(mirror[0], 65535, 0.02 * 65535);
  EXPECT_LT(mirror[1], 0.01 * 65535);
  EXPECT_EQ(mirror[2], 0);
  // Every pixel matches the LUT read back directly, to the 16-bit quantization.
  const passes::ImageReadback lut = readAll(context(), environment->brdfLut, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int channel = 0; channel < 2; ++channel) {
        const double expected = std::clamp(lut.at(0, x, y, channel), 0.0f, 1.0f) * 65535.0;
        ASSERT_NEAR(pixels[(y * width + x) * 3 + channel], expected, 1.0) << x << "," << y;
      }
    }
  }
}

TEST_F(IblBakeTest, RejectsInvalidInputAndClampsMips) {
  EXPECT_FALSE(passes::bakeEnvironment(context(), scene::HdrImage{}, smallSettings()).ok());
  passes::EnvironmentSettings settings = smallSettings();
  settings.specularSamples = 0;
  EXPECT_FALSE(passes::bakeEnvironment(context(), scene::makeUniformEnvironment(glm::vec3(1.0f)), settings).ok());
  // A 4-texel prefiltered cube has 3 mips, whatever was asked for.
  settings = smallSettings();
  settings.prefilteredSize = 4;
  auto environment = passes::bakeEnvironment(context(), scene::makeUniformEnvironment(glm::vec3(1.0f)), settings);
  ASSERT_TRUE(environment.ok()) << environment.error().message;
  EXPECT_EQ(environment->prefilteredMips, 3u);
  EXPECT_EQ(environment->prefilteredCube.mipLevels(), 3u);
  EXPECT_LT(maxRelativeError(readAll(context(), environment->prefilteredCube, 2), 1.0), 0.02);
}

}  // namespace
}  // namespace salamander
