// The white furnace on lavapipe: albedo-1 spheres (roughness 0..1, metallic 0 and 1) inside a uniform
// environment of radiance 1, sun off, no punctual lights. A surface that absorbs nothing must reflect
// exactly the radiance around it, so every sphere pixel must read 1. The uniform environment makes the
// (small) test bake exact, so what remains is the shading model's energy balance: multi-scatter must hold
// it at every roughness; the single-scatter split sum loses energy on rough metals, as it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class FurnaceTest : public GpuTest {};

constexpr int kColumns = 6;  // roughness 0, 0.2, .. 1
constexpr float kSphereRadius = 0.4f;  // makeFurnaceScene's spheres
constexpr VkExtent2D kExtent{192, 192};
// The output is clamped to [0, 1], which would hide any energy gain: render at half exposure (exact for
// floats) and scale back.
constexpr float kExposureEv = -1.0f;
constexpr float kExposureScale = 2.0f;

// Which furnace sphere (row * kColumns + column) the centre ray of pixel (x, y) hits, if any. Only rays that
// hit a slightly smaller sphere count, so that tessellation never turns a counted pixel into background.
std::optional<int> sphereAt(const renderer::CameraState& camera, std::uint32_t x, std::uint32_t y) {
  const float aspect = static_cast<float>(kExtent.width) / static_cast<float>(kExtent.height);
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.projection(aspect)) * glm::dmat4(camera.view()));
  const glm::dvec2 ndc{(x + 0.5) / kExtent.width * 2.0 - 1.0, (y + 0.5) / kExtent.height * 2.0 - 1.0};
  const glm::dvec4 onNearPlane = inverse * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 origin(camera.eye);
  const glm::dvec3 direction = glm::normalize(glm::dvec3(onNearPlane) / onNearPlane.w - origin);
  std::optional<int> nearest;
  double nearestDistance = 1e300;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < kColumns; ++column) {
      const glm::dvec3 centre{column - (kColumns - 1) * 0.5, row, 0.0};
      const double radius = kSphereRadius * 0.97;
      const glm::dvec3 offset = origin - centre;
      const double b = glm::dot(offset, direction);
      const double discriminant = b * b - (glm::dot(offset, offset) - radius * radius);
      if (discriminant < 0.0) continue;
      const double distance = -b - std::sqrt(discriminant);
      if (distance > 0.0 && distance < nearestDistance) {
        nearestDistance = distance;
        nearest = row * kColumns + column;
      }
    }
  }
  return nearest;
}

struct SphereErrors {
  std::array<double, 2 * kColumns> worst{};  // largest |value - 1| over each sphere's pixels and channels
  std::array<double, 2 * kColumns> mean{};   // mean of the green channel
  std::array<int, 2 * kColumns> pixels{};
};

SphereErrors measure(const output::ReadbackImage& image, const renderer::CameraState& camera) {
  SphereErrors errors;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const std::optional<int> sphere = sphereAt(camera, x, y);
      if (!sphere) continue;
      const glm::vec3 value = pixelLinear(image, x, y) * kExposureScale;
      for (int channel = 0; channel < 3; ++channel) {
        errors.worst[*sphere] = std::max(errors.worst[*sphere], std::abs(static_cast<double>(value[channel]) - 1.0));
      }
      errors.mean[*sphere] += value.g;
      ++errors.pixels[*sphere];
    }
  }
  for (int sphere = 0; sphere < 2 * kColumns; ++sphere) errors.mean[sphere] /= std::max(errors.pixels[sphere], 1);
  return errors;
}

void report(const char* label, const SphereErrors& errors) {
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < kColumns; ++column) {
      const int sphere = row * kColumns + column;
      std::printf("[ furnace %s ] metallic %d roughness %.1f: worst error %.2f%%, mean %.4f (%d pixels)\n", label, row,
                  static_cast<double>(column) / (kColumns - 1), errors.worst[sphere] * 100.0, errors.mean[sphere],
                  errors.pixels[sphere]);
    }
  }
}

TEST_F(FurnaceTest, AlbedoOneSpheresReflectExactlyTheUniformEnvironment) {
  const scene::CpuScene scene = scene::makeFurnaceScene(kColumns);
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  ASSERT_FALSE(scene.cameras.empty());
  const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
  renderer::RenderSettings settings = linearSettings();
  settings.sun.enabled = false;
  settings.imageBasedLighting = true;
  settings.exposureEv = kExposureEv;

  settings.multiScatter = true;
  const output::ReadbackImage multiScatter = render.session->render(1, camera, settings);
  saveForInspection(multiScatter, "furnace_multi_scatter");
  const SphereErrors multi = measure(multiScatter, camera);
  report("multi-scatter", multi);
  for (int sphere = 0; sphere < 2 * kColumns; ++sphere) {
    EXPECT_GT(multi.pixels[sphere], 50) << "sphere " << sphere << " is not in view";
    // The uniform environment makes the bake exact; what is left is the half-float HDR target (one step at
    // 0.5 is 0.1% of 1). The bar is far tighter than a few percent on purpose: an energy term with a wrong
    // sign (a dielectric gaining 2 * FmsEms, ~0.3%) must fail it.
    const double roughness = static_cast<double>(sphere % kColumns) / (kColumns - 1);
    EXPECT_LT(multi.worst[sphere], 0.003) << "metallic " << sphere / kColumns << " roughness " << roughness;
    EXPECT_NEAR(multi.mean[sphere], 1.0, 0.001) << "metallic " << sphere / kColumns << " roughness " << roughness;
  }

  // Single scattering: dielectrics still balance (what the specular lobe does not reflect, the diffuse
  // lobe does), metals lose the energy of multiple bounces, increasingly with roughness and never gain.
  settings.multiScatter = false;
  const output::ReadbackImage singleScatter = render.session->render(1, camera, settings);
  saveForInspection(singleScatter, "furnace_single_scatter");
  const SphereErrors single = measure(singleScatter, camera);
  report("single-scatter", single);
  for (int column = 0; column < kColumns; ++column) {
    EXPECT_LT(single.worst[column], 0.01) << "dielectric, roughness " << static_cast<double>(column) / (kColumns - 1);
    EXPECT_LT(single.mean[kColumns + column], 1.005) << "a single-scatter metal gains energy";
  }
  EXPECT_LT(single.mean[2 * kColumns - 1], 0.95) << "a rough single-scatter metal should visibly lose energy";
  EXPECT_GT(single.mean[kColumns], 0.99) << "a mirror metal should lose nothing";
}

// The KHR_materials_* layers in the same furnace (passes/forward_materials): a clear coat (its Fresnel mixes
// the coat's reflection of the uniform environment over the base, both 1), a weighted and coloured specular
// (the dielectric's Fresnel mixes its specular over its diffuse, both 1), a sheen (its IBL reflects colour * E,
// what the albedo scaling takes from the base: upload/sheen_lut.h, the physical convention), and them
// together, at several roughness values: every sphere must still read 1 within the bounds above.
struct LayerCase {
  const char* name;
  bool clearcoat;
  bool specular;
  bool sheen = false;
};

TEST_F(FurnaceTest, MaterialLayersKeepTheBalance) {
  const scene::CpuScene base = scene::makeFurnaceScene(kColumns);
  for (const LayerCase layer : {LayerCase{"clearcoat", true, false}, LayerCase{"specular", false, true},
                                LayerCase{"clearcoat+specular", true, true}, LayerCase{"sheen", false, false, true},
                                LayerCase{"clearcoat+specular+sheen", true, true, true}}) {
    scene::CpuScene scene = base;
    for (std::size_t index = 0; index < scene.materials.size(); ++index) {
      scene::MaterialExtensions& extensions = scene.materials[index].extensions;
      if (layer.clearcoat) {
        extensions.clearcoat = true;
        extensions.clearcoatFactor = 1.0f;
        extensions.clearcoatRoughnessFactor = 1.0f - scene.materials[index].roughnessFactor;
      }
      if (layer.sheen) {
        // Grey sheen (the scaling takes max(colour) * E from every channel), roughness 0.25 .. 1 across the
        // columns (the Charlie cube's mip 0, roughness 0, is black, as the viewer's is).
        extensions.sheen = true;
        extensions.sheenColorFactor = glm::vec3(0.8f);
        extensions.sheenRoughnessFactor = 0.25f + 0.75f * scene.materials[index].roughnessFactor;
      }
      if (layer.specular) {
        extensions.specular = true;
        extensions.ior = 1.8f;
        extensions.specularFactor = 0.6f;
        extensions.specularColorFactor = glm::vec3(0.5f, 1.0f, 2.0f);
      }
    }
    TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
    ASSERT_TRUE(render.session);
    const renderer::CameraState camera = renderer::fromSceneCamera(scene.cameras.front(), scene.bounds);
    renderer::RenderSettings settings = linearSettings();
    settings.sun.enabled = false;
    settings.imageBasedLighting = true;
    settings.exposureEv = kExposureEv;
    settings.multiScatter = true;
    const output::ReadbackImage image = render.session->render(1, camera, settings);
    saveForInspection(image, std::string("furnace_layers_") + layer.name);
    const SphereErrors errors = measure(image, camera);
    report(layer.name, errors);
    for (int sphere = 0; sphere < 2 * kColumns; ++sphere) {
      const double roughness = static_cast<double>(sphere % kColumns) / (kColumns - 1);
      EXPECT_GT(errors.pixels[sphere], 50) << layer.name << ": sphere " << sphere << " is not in view";
      EXPECT_LT(errors.worst[sphere], 0.003) << layer.name << ": metallic " << sphere / kColumns << " roughness "
                                             << roughness;
      EXPECT_NEAR(errors.mean[sphere], 1.0, 0.001) << layer.name << ": metallic " << sphere / kColumns
                                                   << " roughness " << roughness;
    }
  }
}

}  // namespace
}  // namespace salamander::test
