// Direct lighting against analytic physics on lavapipe (validation on, tone mapping off, float readback):
// the sun on a rough dielectric plane, a point light's inverse-square falloff, a spot light's cone, the
// KHR_lights_punctual range window, and the sun's cascaded shadow (occluded floor dark, lit floor exact,
// the edge where the geometry puts it). Every expected value is the glTF 2.0 BRDF (Appendix B) evaluated
// in double precision for the exact floor point under each pixel centre, so a mismatch is the shader's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "passes/shadow/cascades.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr VkExtent2D kExtent{128, 128};
// tests/support/render_helpers.cpp creates every test session with 1024^2 shadow cascades.
constexpr std::uint32_t kShadowResolution = 1024;

class LightingPhysicsTest : public GpuTest {};
class ShadowTest : public GpuTest {};

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};

// The ray through the centre of pixel (x, y), from the same matrices the renderer builds (the lighting
// pass reconstructs its position at exactly that pixel centre).
Ray pixelRay(const renderer::CameraState& camera, VkExtent2D extent, std::uint32_t x, std::uint32_t y) {
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection(aspect)) * glm::dmat4(camera.view()));
  const glm::dvec2 ndc{(x + 0.5) / extent.width * 2.0 - 1.0, (y + 0.5) / extent.height * 2.0 - 1.0};
  const glm::dvec4 nearPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);  // reverse Z: depth 1 is the near plane
  const glm::dvec4 midPoint = inverse * glm::dvec4(ndc, 0.5, 1.0);
  const glm::dvec3 from = glm::dvec3(nearPoint) / nearPoint.w;
  const glm::dvec3 to = glm::dvec3(midPoint) / midPoint.w;
  return {glm::dvec3(camera.eye), glm::normalize(to - from)};
}

// Where the ray meets the floor y = 0 (the plane scenes' plane), if in front of the camera.
std::optional<glm::dvec3> floorHit(const Ray& ray) {
  if (ray.direction.y >= -1e-9) return std::nullopt;
  return ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
}

// Distance along the ray to an axis-aligned box, if it hits (slab method).
std::optional<double> boxHit(const Ray& ray, glm::dvec3 minimum, glm::dvec3 maximum) {
  double entry = 0.0;
  double exit = 1e300;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(ray.direction[axis]) < 1e-12) {
      if (ray.origin[axis] < minimum[axis] || ray.origin[axis] > maximum[axis]) return std::nullopt;
      continue;
    }
    double t0 = (minimum[axis] - ray.origin[axis]) / ray.direction[axis];
    double t1 = (maximum[axis] - ray.origin[axis]) / ray.direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    entry = std::max(entry, t0);
    exit = std::min(exit, t1);
  }
  if (entry > exit) return std::nullopt;
  return entry;
}

// The unit vector towards the sun, as SunSettings documents it (azimuth from +Z towards +X).
glm::dvec3 towardsSun(const renderer::SunSettings& sun) {
  const double azimuth = glm::radians(static_cast<double>(sun.azimuthDegrees));
  const double elevation = glm::radians(static_cast<double>(sun.elevationDegrees));
  return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth)};
}

// glTF 2.0 Appendix B, written in the specification's form: the dielectric is fresnel_mix(diffuse,
// specular) with F0 = 0.04, the metal is specular * conductor_fresnel(baseColor), mixed by metallic.
// Returns f(v, l) * irradiance * (n.l): the radiance towards v from light of irradiance E along l.
glm::dvec3 reflectedRadiance(glm::dvec3 n, glm::dvec3 v, glm::dvec3 l, glm::dvec3 baseColor, double metallic,
                             double roughness, double irradiance) {
  const double NdotL = glm::dot(n, l);
  if (NdotL <= 0.0) return glm::dvec3(0.0);
  const double NdotV = std::abs(glm::dot(n, v));
  const glm::dvec3 h = glm::normalize(l + v);
  const double NdotH = glm::dot(n, h);
  const double VdotH = glm::dot(v, h);
  const double alpha = roughness * roughness;
  const double alpha2 = alpha * alpha;
  const double distribution = alpha2 / (kPi * std::pow(NdotH * NdotH * (alpha2 - 1.0) + 1.0, 2.0));
  const double visibility = 0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2) +
                                   NdotV * std::sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2));
  const double specular = distribution * visibility;
  const double schlick = std::pow(1.0 - VdotH, 5.0);
  const double dielectricFresnel = 0.04 + 0.96 * schlick;
  const glm::dvec3 dielectric = (1.0 - dielectricFresnel) * baseColor / kPi + glm::dvec3(dielectricFresnel * specular);
  const glm::dvec3 metal = (baseColor + (1.0 - baseColor) * schlick) * specular;
  return glm::mix(dielectric, metal, metallic) * irradiance * NdotL;
}

// The plane scenes' floor material (scene::makePlaneScene): albedo given, roughness 1, metallic 0.
glm::dvec3 floorRadiance(glm::dvec3 albedo, glm::dvec3 point, glm::dvec3 eye, glm::dvec3 l, double irradiance) {
  return reflectedRadiance({0.0, 1.0, 0.0}, glm::normalize(eye - point), l, albedo, 0.0, 1.0, irradiance);
}

struct Comparison {
  std::uint32_t pixels = 0;
  double worstRelative = 0.0;
  glm::uvec2 worstPixel{0};
  glm::dvec3 worstExpected{0.0};
  glm::dvec3 worstActual{0.0};
};

// Compares every pixel for which `expected` returns a value, channel by channel: |actual - expected| /
// max(expected, floorValue), floorValue keeping near-zero expectations from dividing by zero.
Comparison comparePixels(const output::ReadbackImage& image, const std::function<std::optional<glm::dvec3>(
                                                                 std::uint32_t, std::uint32_t)>& expected,
                         double floorValue) {
  Comparison comparison;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::optional<glm::dvec3> value = expected(x, y);
      if (!value) continue;
      const glm::dvec3 actual = glm::dvec3(pixelLinear(image, x, y));
      ++comparison.pixels;
      for (int channel = 0; channel < 3; ++channel) {
        const double error = std::abs(actual[channel] - (*value)[channel]) / std::max((*value)[channel], floorValue);
        if (error > comparison.worstRelative) {
          comparison.worstRelative = error;
          comparison.worstPixel = {x, y};
          comparison.worstExpected = *value;
          comparison.worstActual = actual;
        }
      }
    }
  }
  return comparison;
}

std::string describe(const Comparison& comparison) {
  return fmt::format("{} pixels, worst {:.3f}% at ({}, {}): expected ({:.5f}, {:.5f}, {:.5f}) got ({:.5f}, {:.5f}, {:.5f})",
                     comparison.pixels, comparison.worstRelative * 100.0, comparison.worstPixel.x,
                     comparison.worstPixel.y, comparison.worstExpected.x, comparison.worstExpected.y,
                     comparison.worstExpected.z, comparison.worstActual.x, comparison.worstActual.y,
                     comparison.worstActual.z);
}

// Direct light only: no IBL, no sun unless a test turns it on.
renderer::RenderSettings directLightSettings() {
  renderer::RenderSettings settings = linearSettings();
  settings.imageBasedLighting = false;
  settings.sun.enabled = false;
  return settings;
}

// Looking straight down at the origin from `height` (screen up is -Z).
renderer::CameraState topDownCamera(float height) {
  renderer::CameraState camera;
  camera.eye = {0.0f, height, 0.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.up = {0.0f, 0.0f, -1.0f};
  return camera;
}

renderer::CameraState planeSceneCamera() {
  renderer::CameraState camera;  // makePlaneScene's camera: 8 m up, 8 m back, looking at the origin
  camera.eye = {0.0f, 8.0f, 8.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  return camera;
}

// The pixel whose centre ray lands nearest to `point` on the floor.
glm::uvec2 pixelNearest(const renderer::CameraState& camera, VkExtent2D extent, glm::dvec3 point) {
  glm::uvec2 best{0};
  double bestDistance = 1e300;
  for (std::uint32_t y = 0; y < extent.height; ++y) {
    for (std::uint32_t x = 0; x < extent.width; ++x) {
      const auto hit = floorHit(pixelRay(camera, extent, x, y));
      if (hit && glm::length(*hit - point) < bestDistance) {
        bestDistance = glm::length(*hit - point);
        best = {x, y};
      }
    }
  }
  return best;
}

constexpr glm::dvec3 kAlbedo{0.5, 0.5, 0.5};

TEST_F(LightingPhysicsTest, SunOnRoughDielectricPlaneMatchesTheAnalyticBrdf) {
  const scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), false);
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  renderer::RenderSettings settings = directLightSettings();
  settings.sun = {.enabled = true, .azimuthDegrees = 20.0f, .elevationDegrees = 60.0f, .illuminanceLux = 2.0f};
  settings.shadows = true;  // nothing casts: the shadow lookup must leave every floor pixel fully lit (no acne)
  const renderer::CameraState camera = planeSceneCamera();
  const output::ReadbackImage image = render.session->render(1, camera, settings);
  saveForInspection(image, "lighting_sun_plane");

  const glm::dvec3 l = towardsSun(settings.sun);
  double worstLambertOnly = 0.0;  // how far plain albedo / pi * E * cos(theta) is from the full BRDF
  const Comparison comparison = comparePixels(image, [&](std::uint32_t x, std::uint32_t y) -> std::optional<glm::dvec3> {
    const auto point = floorHit(pixelRay(camera, kExtent, x, y));
    if (!point) return std::nullopt;
    const glm::dvec3 expected = floorRadiance(kAlbedo, *point, glm::dvec3(camera.eye), l, settings.sun.illuminanceLux);
    const double lambert = kAlbedo.x / kPi * settings.sun.illuminanceLux * l.y;
    worstLambertOnly = std::max(worstLambertOnly, std::abs(lambert - expected.x) / expected.x);
    return expected;
  }, 1e-3);
  std::printf("[ sun on plane ] E = %.1f lx at %.0f deg elevation: %s; Lambert-only term differs by up to %.2f%%\n",
              settings.sun.illuminanceLux, settings.sun.elevationDegrees, describe(comparison).c_str(),
              worstLambertOnly * 100.0);
  EXPECT_GT(comparison.pixels, kExtent.width * kExtent.height / 2);
  EXPECT_LT(comparison.worstRelative, 0.02) << describe(comparison);
}

TEST_F(LightingPhysicsTest, PointLightFallsOffWithTheInverseSquareOfDistance) {
  scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), false);
  const double height = 2.0;
  const double candela = 4.0;
  scene.lights.push_back({.name = "point", .type = scene::LightType::Point, .intensity = static_cast<float>(candela),
                          .range = 0.0f, .position = {0.0f, static_cast<float>(height), 0.0f}});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = topDownCamera(6.0f);
  const output::ReadbackImage image = render.session->render(1, camera, directLightSettings());
  saveForInspection(image, "lighting_point_light");

  const glm::dvec3 lightPosition{0.0, height, 0.0};
  auto expectedAt = [&](glm::dvec3 point) {
    const glm::dvec3 toLight = lightPosition - point;
    const double distanceSquared = glm::dot(toLight, toLight);
    return floorRadiance(kAlbedo, point, glm::dvec3(camera.eye), toLight / std::sqrt(distanceSquared),
                         candela / distanceSquared);
  };
  const Comparison comparison = comparePixels(image, [&](std::uint32_t x, std::uint32_t y) -> std::optional<glm::dvec3> {
    const auto point = floorHit(pixelRay(camera, kExtent, x, y));
    return point ? std::optional(expectedAt(*point)) : std::nullopt;
  }, 1e-3);
  std::printf("[ point light ] %s\n", describe(comparison).c_str());
  EXPECT_LT(comparison.worstRelative, 0.02) << describe(comparison);

  // The ratio between the point under the light and one 2 m to the side: (d2/d1)^2 * cos1/cos2 = 2 * sqrt(2)
  // for a Lambertian surface; the full BRDF's view dependence changes it slightly, so the expectation uses it.
  const glm::uvec2 below = pixelNearest(camera, kExtent, {0.0, 0.0, 0.0});
  const glm::uvec2 aside = pixelNearest(camera, kExtent, {2.0, 0.0, 0.0});
  const glm::dvec3 belowPoint = *floorHit(pixelRay(camera, kExtent, below.x, below.y));
  const glm::dvec3 asidePoint = *floorHit(pixelRay(camera, kExtent, aside.x, aside.y));
  const double measuredRatio = pixelLinear(image, below.x, below.y).g / pixelLinear(image, aside.x, aside.y).g;
  const double expectedRatio = expectedAt(belowPoint).g / expectedAt(asidePoint).g;
  const double d1 = glm::length(lightPosition - belowPoint);
  const double d2 = glm::length(lightPosition - asidePoint);
  const double lambertRatio = (d2 / d1) * (d2 / d1) * (height / d1) / (height / d2);
  std::printf("[ point light ] radiance ratio below / 2 m aside: measured %.4f, BRDF %.4f, (d2/d1)^2 cos1/cos2 %.4f\n",
              measuredRatio, expectedRatio, lambertRatio);
  EXPECT_NEAR(measuredRatio / expectedRatio, 1.0, 0.02);
}

TEST_F(LightingPhysicsTest, SpotLightIsFullInsideTheInnerConeAndZeroOutsideTheOuter) {
  scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), false);
  const double height = 3.0;
  const double candela = 8.0;
  const double inner = glm::radians(15.0);
  const double outer = glm::radians(25.0);
  scene.lights.push_back({.name = "spot",
                          .type = scene::LightType::Spot,
                          .intensity = static_cast<float>(candela),
                          .range = 0.0f,
                          .innerConeAngle = static_cast<float>(inner),
                          .outerConeAngle = static_cast<float>(outer),
                          .position = {0.0f, static_cast<float>(height), 0.0f},
                          .direction = {0.0f, -1.0f, 0.0f}});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = topDownCamera(6.0f);
  const output::ReadbackImage image = render.session->render(1, camera, directLightSettings());
  saveForInspection(image, "lighting_spot_light");

  const glm::dvec3 lightPosition{0.0, height, 0.0};
  Comparison inside;
  Comparison between;
  double brightestOutside = 0.0;
  std::uint32_t outsidePixels = 0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      const glm::dvec3 point = *floorHit(pixelRay(camera, kExtent, x, y));
      const glm::dvec3 toLight = lightPosition - point;
      const double distanceSquared = glm::dot(toLight, toLight);
      const glm::dvec3 l = toLight / std::sqrt(distanceSquared);
      const double angle = std::acos(l.y);  // from the spot axis (straight down)
      const glm::dvec3 actual = glm::dvec3(pixelLinear(image, x, y));
      // KHR_lights_punctual: t = clamp((cos - cos_outer) / (cos_inner - cos_outer)), attenuation t^2.
      const double t = std::clamp((l.y - std::cos(outer)) / (std::cos(inner) - std::cos(outer)), 0.0, 1.0);
      const glm::dvec3 expected =
          floorRadiance(kAlbedo, point, glm::dvec3(camera.eye), l, candela / distanceSquared * t * t);
      if (angle > outer + 0.005) {
        brightestOutside = std::max(brightestOutside, std::max({actual.r, actual.g, actual.b}));
        ++outsidePixels;
        continue;
      }
      Comparison& bucket = angle < inner - 0.005 ? inside : between;
      ++bucket.pixels;
      const double error = std::abs(actual.g - expected.g) / std::max(expected.g, 0.01 * candela / (height * height));
      if (error > bucket.worstRelative) bucket = {bucket.pixels, error, {x, y}, expected, actual};
    }
  }
  std::printf("[ spot light ] inside the inner cone: %s\n", describe(inside).c_str());
  std::printf("[ spot light ] between the cones: %s\n", describe(between).c_str());
  std::printf("[ spot light ] outside the outer cone: %u pixels, brightest %.3g\n", outsidePixels, brightestOutside);
  EXPECT_GT(inside.pixels, 100u);
  EXPECT_GT(between.pixels, 100u);
  EXPECT_GT(outsidePixels, 1000u);
  EXPECT_LT(inside.worstRelative, 0.02) << describe(inside);
  EXPECT_LT(between.worstRelative, 0.02) << describe(between);
  EXPECT_EQ(brightestOutside, 0.0) << "light outside the outer cone";
}

TEST_F(LightingPhysicsTest, RangeWindowFadesToZeroAtTheLightsRange) {
  scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), false);
  const double height = 1.0;
  const double candela = 1.0;
  const double range = 2.0;
  scene.lights.push_back({.name = "ranged point", .type = scene::LightType::Point, .intensity = static_cast<float>(candela),
                          .range = static_cast<float>(range), .position = {0.0f, static_cast<float>(height), 0.0f}});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::CameraState camera = topDownCamera(6.0f);
  const output::ReadbackImage image = render.session->render(1, camera, directLightSettings());
  saveForInspection(image, "lighting_range_window");

  const glm::dvec3 lightPosition{0.0, height, 0.0};
  double brightestBeyond = 0.0;
  std::uint32_t beyondPixels = 0;
  const Comparison within = comparePixels(image, [&](std::uint32_t x, std::uint32_t y) -> std::optional<glm::dvec3> {
    const glm::dvec3 point = *floorHit(pixelRay(camera, kExtent, x, y));
    const glm::dvec3 toLight = lightPosition - point;
    const double distanceSquared = glm::dot(toLight, toLight);
    if (distanceSquared >= range * range) {
      brightestBeyond = std::max(brightestBeyond, static_cast<double>(pixelLinear(image, x, y).g));
      ++beyondPixels;
      return std::nullopt;
    }
    // KHR_lights_punctual's recommended window: clamp(1 - (d / range)^4, 0, 1)^2 / d^2.
    const double window = std::pow(std::clamp(1.0 - std::pow(distanceSquared / (range * range), 2.0), 0.0, 1.0), 2.0);
    return floorRadiance(kAlbedo, point, glm::dvec3(camera.eye), toLight / std::sqrt(distanceSquared),
                         candela * window / distanceSquared);
  }, 0.01 * candela / (height * height));  // errors relative to 1% of the peak where the window nears 0
  std::printf("[ range window ] within range: %s; beyond: %u pixels, brightest %.3g\n", describe(within).c_str(),
              beyondPixels, brightestBeyond);
  EXPECT_GT(beyondPixels, 1000u);
  EXPECT_LT(within.worstRelative, 0.02) << describe(within);
  EXPECT_EQ(brightestBeyond, 0.0) << "light beyond the range";
}

// --- Shadows. makePlaneScene's occluder: a 2 m cube centred 3 m above the origin.
const glm::dvec3 kOccluderMinimum{-1.0, 2.0, -1.0};
const glm::dvec3 kOccluderMaximum{1.0, 4.0, 1.0};
constexpr float kShadowDistance = 30.0f;
// How far from the geometric edge a pixel may be in penumbra: the PCF footprint (4x4 bilinear taps, up to
// 2.5 texels out, lightly weighted there) plus the normal offset's sideways shift of the lookup
// (lighting.glsl: (1 + 1.5 sin) texels along the normal, about 1 texel sideways at these sun angles).
constexpr double kShadowMarginTexels = 4.0;

// World units per shadow texel of the cascade that shades `point`, as the renderer fits them.
double cascadeTexelAt(const renderer::CameraState& camera, const renderer::RenderSettings& settings,
                      const scene::CpuScene& scene, glm::dvec3 point) {
  const glm::mat4 view = camera.view();
  const passes::Cascades cascades = passes::fitCascades({.view = view,
                                                         .yfov = camera.yfov,
                                                         .aspect = static_cast<float>(kExtent.width) / kExtent.height,
                                                         .znear = camera.znear,
                                                         .shadowDistance = settings.shadowDistance,
                                                         .towardsSun = glm::vec3(towardsSun(settings.sun)),
                                                         .sceneBounds = scene.bounds,
                                                         .resolution = kShadowResolution});
  const double viewDistance = -(glm::dmat4(view) * glm::dvec4(point, 1.0)).z;
  std::uint32_t cascade = 0;
  while (cascade + 1 < shared::kCascadeCount && viewDistance >= cascades.splitDistance[cascade]) ++cascade;
  return cascades.texelWorldSize[cascade];
}

struct ShadowCheck {
  Comparison lit;
  std::uint32_t shadowedPixels = 0;
  double brightestShadowed = 0.0;
  std::uint32_t penumbraPixels = 0;
};

// Classifies every floor pixel by a ray towards the sun against the occluder grown / shrunk by the margin:
// missing the grown box must be fully lit (no acne), hitting the shrunk box must be black (IBL is off).
ShadowCheck checkShadow(const output::ReadbackImage& image, const renderer::CameraState& camera,
                        const renderer::RenderSettings& settings, const scene::CpuScene& scene) {
  ShadowCheck check;
  const glm::dvec3 l = towardsSun(settings.sun);
  check.lit = comparePixels(image, [&](std::uint32_t x, std::uint32_t y) -> std::optional<glm::dvec3> {
    const Ray ray = pixelRay(camera, kExtent, x, y);
    const auto point = floorHit(ray);
    if (!point || boxHit(ray, kOccluderMinimum, kOccluderMaximum)) return std::nullopt;  // sky or occluder
    const glm::dvec3 margin(kShadowMarginTexels * cascadeTexelAt(camera, settings, scene, *point));
    const Ray towardsLight{*point, l};
    if (boxHit(towardsLight, kOccluderMinimum + margin, kOccluderMaximum - margin)) {
      ++check.shadowedPixels;
      check.brightestShadowed = std::max(check.brightestShadowed, static_cast<double>(pixelLinear(image, x, y).g));
      return std::nullopt;
    }
    if (boxHit(towardsLight, kOccluderMinimum - margin, kOccluderMaximum + margin)) {
      ++check.penumbraPixels;
      return std::nullopt;
    }
    return floorRadiance(kAlbedo, *point, glm::dvec3(camera.eye), l, settings.sun.illuminanceLux);
  }, 1e-3);
  return check;
}

renderer::RenderSettings shadowSettings(float azimuthDegrees, float elevationDegrees) {
  renderer::RenderSettings settings = directLightSettings();
  settings.sun = {.enabled = true, .azimuthDegrees = azimuthDegrees, .elevationDegrees = elevationDegrees,
                  .illuminanceLux = 2.0f};
  settings.shadows = true;
  settings.shadowDistance = kShadowDistance;
  return settings;
}

TEST_F(ShadowTest, OverheadSunCastsTheOccludersSquareWithItsEdgesInPlace) {
  const scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), true);
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const renderer::RenderSettings settings = shadowSettings(0.0f, 90.0f);
  // From the side (+X) so that the shadow on the floor is not hidden behind the cube.
  renderer::CameraState camera;
  camera.eye = {7.0f, 6.0f, 0.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  const output::ReadbackImage image = render.session->render(1, camera, settings);
  saveForInspection(image, "shadow_overhead_sun");

  const ShadowCheck check = checkShadow(image, camera, settings, scene);
  std::printf("[ overhead sun ] lit: %s\n[ overhead sun ] shadowed: %u pixels, brightest %.3g; penumbra %u pixels\n",
              describe(check.lit).c_str(), check.shadowedPixels, check.brightestShadowed, check.penumbraPixels);
  EXPECT_GT(check.shadowedPixels, 200u);
  EXPECT_LT(check.brightestShadowed, 1e-4) << "direct light leaks into the umbra";
  EXPECT_LT(check.lit.worstRelative, 0.02) << "lit floor is not fully lit (acne or a misplaced shadow): "
                                           << describe(check.lit);

  // The shadow's near edge (x = +1, facing the camera) along each image column (the camera looks along
  // -X, so a column runs across the floor in x): the floor x where the radiance crosses half the lit
  // value, against the geometry's x = 1, in shadow texels.
  double worstEdgeTexels = 0.0;
  std::uint32_t columns = 0;
  for (std::uint32_t x = 0; x < kExtent.width; ++x) {
    std::optional<glm::dvec3> previousPoint;
    double previousFraction = 0.0;
    for (std::uint32_t y = 0; y < kExtent.height; ++y) {
      const Ray ray = pixelRay(camera, kExtent, x, y);
      const auto point = floorHit(ray);
      if (!point || boxHit(ray, kOccluderMinimum, kOccluderMaximum) || std::abs(point->z) > 0.7 || point->x < 0.6 ||
          point->x > 1.4) {
        previousPoint.reset();
        continue;
      }
      const double lit = floorRadiance(kAlbedo, *point, glm::dvec3(camera.eye), {0, 1, 0}, settings.sun.illuminanceLux).g;
      const double fraction = pixelLinear(image, x, y).g / lit;
      if (previousPoint && (previousFraction - 0.5) * (fraction - 0.5) <= 0.0 && previousFraction != fraction) {
        const double s = (0.5 - previousFraction) / (fraction - previousFraction);
        const double edge = previousPoint->x + s * (point->x - previousPoint->x);
        const double texel = cascadeTexelAt(camera, settings, scene, *point);
        worstEdgeTexels = std::max(worstEdgeTexels, std::abs(edge - 1.0) / texel);
        ++columns;
      }
      previousPoint = point;
      previousFraction = fraction;
    }
  }
  std::printf("[ overhead sun ] shadow edge vs geometry over %u columns: worst %.2f texels\n", columns, worstEdgeTexels);
  EXPECT_GT(columns, 5u);
  EXPECT_LT(worstEdgeTexels, 2.0) << "the shadow edge is displaced (peter-panning or a wrong projection)";
}

TEST_F(ShadowTest, DefaultSunAngleHasNoAcneAndNoPeterPanning) {
  const scene::CpuScene scene = scene::makePlaneScene(glm::vec3(kAlbedo), true);
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  // The default sun's 40 degrees elevation, turned so that the shadow falls towards the camera, and lower
  // suns where acne is likeliest. At 10 degrees the light passes under the floating cube for 11 m and the
  // shadow falls outside the view: that view checks only that the open floor is fully lit.
  for (const float elevation : {40.0f, 20.0f, 10.0f}) {
    const renderer::RenderSettings settings = shadowSettings(150.0f, elevation);
    const renderer::CameraState camera = planeSceneCamera();
    const output::ReadbackImage image = render.session->render(1, camera, settings);
    saveForInspection(image, fmt::format("shadow_sun_elevation_{:.0f}", elevation));
    const ShadowCheck check = checkShadow(image, camera, settings, scene);
    std::printf("[ sun at %.0f deg ] lit: %s\n[ sun at %.0f deg ] shadowed: %u pixels, brightest %.3g; penumbra %u\n",
                elevation, describe(check.lit).c_str(), elevation, check.shadowedPixels, check.brightestShadowed,
                check.penumbraPixels);
    if (elevation > 15.0f) {
      EXPECT_GT(check.shadowedPixels, 200u) << elevation;
    }
    EXPECT_LT(check.brightestShadowed, 1e-4) << "direct light leaks into the umbra at " << elevation << " degrees";
    EXPECT_LT(check.lit.worstRelative, 0.02) << "acne or peter-panning at " << elevation
                                             << " degrees: " << describe(check.lit);
  }
}

}  // namespace
}  // namespace salamander::test
