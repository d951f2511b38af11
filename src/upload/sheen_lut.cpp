#include "upload/sheen_lut.h"

#include <algorithm>
#include <cmath>

namespace salamander::upload {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The sheen BRDF's terms as lib/layered_material.glsl evaluates them (alphaG = roughness^2).
double sheenLambdaHelper(double x, double alphaG) {
  const double oneMinusAlphaSquared = (1.0 - alphaG) * (1.0 - alphaG);
  const double a = 21.5473 + (25.3245 - 21.5473) * oneMinusAlphaSquared;
  const double b = 3.82987 + (3.32435 - 3.82987) * oneMinusAlphaSquared;
  const double c = 0.19823 + (0.16801 - 0.19823) * oneMinusAlphaSquared;
  const double d = -1.97760 + (-1.27393 + 1.97760) * oneMinusAlphaSquared;
  const double e = -4.32054 + (-4.85967 + 4.32054) * oneMinusAlphaSquared;
  return a / (1.0 + b * std::pow(x, c)) + d * x + e;
}

double sheenLambda(double cosine, double alphaG) {
  if (std::abs(cosine) < 0.5) return std::exp(sheenLambdaHelper(cosine, alphaG));
  return std::exp(2.0 * sheenLambdaHelper(0.5, alphaG) - sheenLambdaHelper(1.0 - cosine, alphaG));
}

double sheenVisibility(double NdotL, double NdotV, double roughness) {
  const double alphaG = std::max(roughness, 1e-6) * std::max(roughness, 1e-6);
  const double value = 1.0 / ((1.0 + sheenLambda(NdotV, alphaG) + sheenLambda(NdotL, alphaG)) * (4.0 * NdotV * NdotL));
  return std::clamp(value, 0.0, 1.0);
}

// `inverse`: 1 / alphaG of the BRDF; the Sample Viewer's LUT passes 1 / roughness instead.
double charlie(double inverse, double NdotH) {
  const double sin2h = std::max(1.0 - NdotH * NdotH, 0.0);
  return (2.0 + inverse) * std::pow(sin2h, inverse * 0.5) / (2.0 * kPi);
}

double radicalInverse(std::uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<double>(bits) * 2.3283064365386963e-10;
}

// The Sample Viewer's Charlie LUT entry (ibl_filtering.frag, LUT(), distribution Charlie): Charlie-sampled
// half vectors (alpha = roughness^2), summed V_Ashikhmin * D * NdotL * VdotH, times 8 pi / N.
double viewerCharlieLut(double NdotV, double roughness) {
  constexpr std::uint32_t kSamples = 512;
  const glm::dvec3 v(std::sqrt(std::max(1.0 - NdotV * NdotV, 0.0)), 0.0, NdotV);
  const double alpha = roughness * roughness;
  double sum = 0.0;
  for (std::uint32_t index = 0; index < kSamples; ++index) {
    const double xi0 = static_cast<double>(index) / kSamples;
    const double xi1 = radicalInverse(index);
    const double sinTheta = std::pow(xi1, alpha / (2.0 * alpha + 1.0));
    const double cosTheta = std::sqrt(std::max(1.0 - sinTheta * sinTheta, 0.0));
    const double phi = 2.0 * kPi * xi0;
    const glm::dvec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
    const glm::dvec3 l = glm::normalize(2.0 * glm::dot(v, h) * h - v);
    const double NdotL = std::clamp(l.z, 0.0, 1.0);
    const double NdotH = std::clamp(h.z, 0.0, 1.0);
    const double VdotH = std::clamp(glm::dot(v, h), 0.0, 1.0);
    if (NdotL <= 0.0) continue;
    const double ashikhmin = std::clamp(1.0 / (4.0 * (NdotL + NdotV - NdotL * NdotV)), 0.0, 1.0);
    sum += ashikhmin * charlie(1.0 / std::max(roughness, 1e-6), NdotH) * NdotL * VdotH;
  }
  return 8.0 * kPi * sum / kSamples;
}

}  // namespace

float sheenDirectionalAlbedo(float cosine, float roughness) {
  // Quadrature over the hemisphere of l: theta by the midpoint rule in cos (uniform in solid angle per
  // ring), phi over [0, pi] (the integrand is symmetric), weight 2 pi / (rings * segments) * 2 / 2.
  constexpr int kRings = 64;
  constexpr int kSegments = 32;
  const double NdotV = std::clamp(static_cast<double>(cosine), 1e-4, 1.0);
  const glm::dvec3 v(std::sqrt(1.0 - NdotV * NdotV), 0.0, NdotV);
  const double alphaG = std::max<double>(roughness, 1e-6) * std::max<double>(roughness, 1e-6);
  double sum = 0.0;
  for (int ring = 0; ring < kRings; ++ring) {
    const double NdotL = (ring + 0.5) / kRings;
    const double sinL = std::sqrt(1.0 - NdotL * NdotL);
    for (int segment = 0; segment < kSegments; ++segment) {
      const double phi = kPi * (segment + 0.5) / kSegments;
      const glm::dvec3 l(sinL * std::cos(phi), sinL * std::sin(phi), NdotL);
      const glm::dvec3 h = glm::normalize(l + v);
      const double f = charlie(1.0 / alphaG, h.z) * sheenVisibility(NdotL, NdotV, roughness);
      sum += f * NdotL;
    }
  }
  // d(omega) = d(cos) d(phi): each sample covers (1 / rings) * (pi / segments), doubled for phi in [pi, 2 pi].
  return static_cast<float>(sum * (1.0 / kRings) * (kPi / kSegments) * 2.0);
}

float viewerSheenAlbedoScaling(float cosine, float roughness) {
  constexpr float kViewerMinimumRoughness = 0.25f;
  return std::min(sheenDirectionalAlbedo(cosine, std::max(roughness, kViewerMinimumRoughness)), 1.0f);
}

std::vector<glm::vec2> sheenLookupTable(std::uint32_t size, SheenConvention convention) {
  std::vector<glm::vec2> table(std::size_t{size} * size);
  for (std::uint32_t y = 0; y < size; ++y) {
    const double roughness = (y + 0.5) / size;
    for (std::uint32_t x = 0; x < size; ++x) {
      const double cosine = (x + 0.5) / size;
      if (convention == SheenConvention::SampleViewer) {
        table[std::size_t{y} * size + x] = glm::vec2(0.0f, static_cast<float>(viewerCharlieLut(cosine, roughness)));
      } else {
        const float albedo =
            std::min(sheenDirectionalAlbedo(static_cast<float>(cosine), static_cast<float>(roughness)), 1.0f);
        table[std::size_t{y} * size + x] = glm::vec2(albedo, albedo);
      }
    }
  }
  return table;
}

}  // namespace salamander::upload
