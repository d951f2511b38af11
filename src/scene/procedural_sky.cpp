// Procedural environments (declared in hdr_image.h): a uniform one for the white-furnace test and the
// default sky used when no --env is given. Both are equirectangular in the convention of equirect.h.
#include <algorithm>
#include <cmath>

#include "scene/equirect.h"
#include "scene/hdr_image.h"

namespace salamander::scene {
namespace {

// Linear radiance (the same units as a Radiance file) of the sky's parts. The zenith is a saturated blue,
// the horizon a brighter haze (Rayleigh scattering through more air), the ground a dark warm grey.
constexpr glm::vec3 kZenith{0.3f, 0.5f, 1.0f};
constexpr glm::vec3 kHorizon{1.0f, 1.05f, 1.1f};
constexpr glm::vec3 kGround{0.1f, 0.09f, 0.075f};

float smoothStep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 skyRadiance(const glm::vec3& direction, const glm::vec3& towardsSun) {
  const float up = direction.y;
  // Horizon haze falls off exponentially with elevation, normalised so that the zenith is exactly kZenith.
  const float falloff = 4.0f;
  const float hazeWeight = (std::exp(-falloff * std::max(up, 0.0f)) - std::exp(-falloff)) / (1.0f - std::exp(-falloff));
  const glm::vec3 sky = glm::mix(kZenith, kHorizon, hazeWeight);
  // A short blend below the horizon instead of a hard edge, which would ring in the prefiltered maps.
  const float groundWeight = smoothStep(0.0f, 0.08f, -up);
  glm::vec3 radiance = glm::mix(sky, kGround, groundWeight);

  // The glow around the sun: a broad lobe (Mie forward scattering) plus a tighter aureole. The sun's tint
  // reddens as it approaches the horizon; below it the glow fades out.
  const float cosine = std::max(glm::dot(direction, towardsSun), 0.0f);
  const glm::vec3 tint = glm::mix(glm::vec3{1.0f, 0.55f, 0.3f}, glm::vec3{1.0f, 0.93f, 0.85f},
                                  smoothStep(-0.05f, 0.45f, towardsSun.y));
  const float glow = 0.6f * std::pow(cosine, 8.0f) + 2.5f * std::pow(cosine, 200.0f);
  const float daylight = smoothStep(-0.2f, 0.05f, towardsSun.y);
  radiance += tint * glow * daylight * glm::mix(1.0f, 0.15f, groundWeight);
  return radiance;
}

}  // namespace

HdrImage makeUniformEnvironment(glm::vec3 radiance, std::uint32_t width, std::uint32_t height) {
  HdrImage image;
  image.width = std::max(width, 1u);
  image.height = std::max(height, 1u);
  image.rgba.resize(std::size_t{image.width} * image.height * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = radiance.r;
    image.rgba[i + 1] = radiance.g;
    image.rgba[i + 2] = radiance.b;
    image.rgba[i + 3] = 1.0f;
  }
  return image;
}

// sunDirection points from the scene towards the sun (the opposite of the directional Light::direction).
// There is deliberately no sun disc: the renderer lights the sun analytically (with shadows), so a disc
// in the environment would light everything a second time through IBL, and a 0.5 degree disc is smaller
// than one texel of a 512-wide panorama (0.7 degrees), so it would only add aliasing and fireflies to
// the prefiltered maps. The glow is broad and dim enough (peak ~3x the horizon) to be sampled well.
HdrImage makeProceduralSky(glm::vec3 sunDirection, std::uint32_t width, std::uint32_t height) {
  const float length = glm::length(sunDirection);
  const glm::vec3 towardsSun = (std::isfinite(length) && length > 1e-6f)
                                   ? sunDirection / length
                                   : glm::normalize(glm::vec3{0.44f, 0.64f, 0.63f});
  HdrImage image;
  image.width = std::max(width, 1u);
  image.height = std::max(height, 1u);
  image.rgba.resize(std::size_t{image.width} * image.height * 4);
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const glm::vec3 radiance = skyRadiance(equirectTexelDirection(x, y, image.width, image.height), towardsSun);
      float* texel = image.rgba.data() + (std::size_t{y} * image.width + x) * 4;
      texel[0] = radiance.r;
      texel[1] = radiance.g;
      texel[2] = radiance.b;
      texel[3] = 1.0f;
    }
  }
  return image;
}

}  // namespace salamander::scene
