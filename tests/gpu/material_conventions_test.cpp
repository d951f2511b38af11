// glTF material channel conventions, by pixels, on synthetic scenes (lavapipe, validation on, float
// readback): metallicRoughness G = roughness and B = metallic, base colour textures are sRGB, normal maps
// tilt along the tangent (+X red) and bitangent (+Y green = towards decreasing v), occlusion strength
// scales only indirect light, and KHR_materials_emissive_strength multiplies emission.
//
// Every scene is one 8 x 8 m plane at y = 0 (uv: u = x / 8 + 0.5, v = z / 8 + 0.5) seen straight down
// from 5 m, screen up = -Z; textures are 2 x 1 (left texel for x < 0, right for x > 0) or 1 x 1, sampled
// nearest without mips so that each half of the image shows exactly one texel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/default_scene.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"

namespace salamander::test {
namespace {

class ConventionsTest : public GpuTest {};

constexpr double kPi = 3.14159265358979323846;
constexpr VkExtent2D kExtent{64, 64};
constexpr float kPlaneHalfSize = 4.0f;

using Texel = std::array<std::uint8_t, 4>;

// The plane with one material (white, metallic 0, roughness 1 unless changed by the caller).
scene::CpuScene planeScene() {
  scene::CpuScene scene;
  scene.name = "Conventions";
  scene::Material material;
  material.name = "plane";
  material.metallicFactor = 0.0f;
  material.roughnessFactor = 1.0f;
  scene.materials.push_back(material);
  scene::addInstance(scene, scene::addPlaneMesh(scene, 0, kPlaneHalfSize, 1.0f), glm::mat4(1.0f), "plane");
  // One sampler for every texture: nearest, no mips, clamped, so each half of the plane shows one texel.
  scene.samplers.push_back({.magFilter = scene::Filter::Nearest,
                            .minFilter = scene::Filter::Nearest,
                            .mipmapFilter = scene::Filter::Nearest,
                            .useMipmaps = false,
                            .wrapS = scene::Wrap::ClampToEdge,
                            .wrapT = scene::Wrap::ClampToEdge});
  return scene;
}

// Adds a width x 1 texture from `texels` (left to right) and returns its index for a TextureSlot.
int addTexture(scene::CpuScene& scene, const std::vector<Texel>& texels) {
  scene::Image image{.name = fmt::format("texture {}", scene.images.size()),
                     .width = static_cast<std::uint32_t>(texels.size()),
                     .height = 1};
  for (const Texel& texel : texels) image.rgba8.insert(image.rgba8.end(), texel.begin(), texel.end());
  scene.images.push_back(std::move(image));
  scene.textures.push_back({.image = static_cast<int>(scene.images.size()) - 1, .sampler = 0});
  return static_cast<int>(scene.textures.size()) - 1;
}

renderer::CameraState topDownCamera() {
  renderer::CameraState camera;
  camera.eye = {0.0f, 5.0f, 0.0f};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.up = {0.0f, 0.0f, -1.0f};
  return camera;
}

// World x of the floor under pixel column `x` (the camera looks straight down, so rows do not matter).
double floorX(std::uint32_t x) {
  const double tanHalf = std::tan(topDownCamera().yfov * 0.5);
  const double ndc = (x + 0.5) / kExtent.width * 2.0 - 1.0;
  return ndc * tanHalf * topDownCamera().eye.y;
}

// Worst |pixel - expected| over channels and every pixel at least 0.2 m away from the texel boundary
// x = 0; `expected` gets the texel index (0: x < 0, 1: x > 0).
double worstDifference(const output::ReadbackImage& image, const std::function<glm::dvec3(int)>& expected) {
  double worst = 0.0;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const double worldX = floorX(x);
      if (std::abs(worldX) < 0.2) continue;
      const glm::dvec3 difference = glm::abs(glm::dvec3(pixelLinear(image, x, y)) - expected(worldX < 0.0 ? 0 : 1));
      worst = std::max({worst, difference.x, difference.y, difference.z});
    }
  }
  return worst;
}

renderer::RenderSettings debugView(std::uint32_t view) {
  renderer::RenderSettings settings = linearSettings();
  settings.debugView = view;
  return settings;
}

TEST_F(ConventionsTest, MetallicRoughnessTextureHasRoughnessInGreenAndMetallicInBlue) {
  scene::CpuScene scene = planeScene();
  scene.materials[0].metallicFactor = 1.0f;
  scene.materials[0].roughnessFactor = 1.0f;
  // Red and alpha are decoys: neither may leak into roughness or metallic.
  const std::array<Texel, 2> texels = {Texel{230, 64, 191, 17}, Texel{20, 204, 25, 240}};
  scene.materials[0].metallicRoughness.texture = addTexture(scene, {texels[0], texels[1]});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);

  const output::ReadbackImage roughness = render.session->render(1, topDownCamera(), debugView(shared::kViewRoughness));
  const output::ReadbackImage metallic = render.session->render(1, topDownCamera(), debugView(shared::kViewMetallic));
  saveForInspection(roughness, "conventions_roughness");
  saveForInspection(metallic, "conventions_metallic");
  const double roughnessError = worstDifference(roughness, [&](int texel) { return glm::dvec3(texels[texel][1] / 255.0); });
  const double metallicError = worstDifference(metallic, [&](int texel) { return glm::dvec3(texels[texel][2] / 255.0); });
  std::printf("[ metallicRoughness ] roughness view vs G/255: worst %.4f; metallic view vs B/255: worst %.4f\n",
              roughnessError, metallicError);
  EXPECT_LT(roughnessError, 1.5 / 255.0);
  EXPECT_LT(metallicError, 1.5 / 255.0);
}

TEST_F(ConventionsTest, BaseColorTextureIsDecodedAsSrgb) {
  scene::CpuScene scene = planeScene();
  const std::array<Texel, 2> texels = {Texel{128, 128, 128, 255}, Texel{255, 64, 10, 255}};
  scene.materials[0].baseColor.texture = addTexture(scene, {texels[0], texels[1]});
  scene.materials[0].baseColorFactor = {1.0f, 0.5f, 1.0f, 1.0f};  // linear factors multiply the decoded texel
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const output::ReadbackImage albedo = render.session->render(1, topDownCamera(), debugView(shared::kViewAlbedo));
  saveForInspection(albedo, "conventions_albedo");
  auto expected = [&](int texel) {
    glm::dvec3 linear;
    for (int channel = 0; channel < 3; ++channel) linear[channel] = output::srgbToLinear(texels[texel][channel] / 255.0f);
    return linear * glm::dvec3(1.0, 0.5, 1.0);
  };
  const double error = worstDifference(albedo, expected);
  const glm::vec3 grey = pixelLinear(albedo, kExtent.width / 4, kExtent.height / 2);
  std::printf("[ base colour ] texel 128 reads %.4f (sRGB decode 0.2159, as linear 0.5020); worst error %.4f\n", grey.r,
              error);
  // The G-buffer stores albedo as sRGB 8-bit again, so the decoded value survives to within one step.
  EXPECT_LT(error, 0.004);
  EXPECT_NEAR(grey.r, 0.2159f, 0.003f);
}

TEST_F(ConventionsTest, NormalMapTiltsAlongTangentAndBitangent) {
  scene::CpuScene scene = planeScene();
  // Tangent-space normals tilted 30 degrees: left texel towards +X (red), right texel towards +Y (green).
  const double sine = 0.5;
  const double cosine = std::sqrt(0.75);
  auto encode = [](double value) { return static_cast<std::uint8_t>(std::lround((value * 0.5 + 0.5) * 255.0)); };
  const Texel towardsTangent{encode(sine), encode(0.0), encode(cosine), 255};
  const Texel towardsBitangent{encode(0.0), encode(sine), encode(cosine), 255};
  scene.materials[0].normal.texture = addTexture(scene, {towardsTangent, towardsBitangent});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const output::ReadbackImage normals = render.session->render(1, topDownCamera(), debugView(shared::kViewNormal));
  saveForInspection(normals, "conventions_normal_map");
  // The plane: normal +Y, tangent +X (along u), bitangent = cross(normal, tangent) = -Z (towards
  // decreasing v, the image's up), so tangent-space (x, y, z) is world (x, z, -y).
  const std::array<glm::dvec3, 2> world = {glm::dvec3(sine, cosine, 0.0), glm::dvec3(0.0, cosine, -sine)};
  const double error = worstDifference(normals, [&](int texel) { return world[texel] * 0.5 + 0.5; });
  const glm::vec3 left = pixelLinear(normals, kExtent.width / 4, kExtent.height / 2) * 2.0f - 1.0f;
  const glm::vec3 right = pixelLinear(normals, 3 * kExtent.width / 4, kExtent.height / 2) * 2.0f - 1.0f;
  std::printf("[ normal map ] +X texel -> world (%.3f, %.3f, %.3f); +Y texel -> world (%.3f, %.3f, %.3f); worst %.4f\n",
              left.x, left.y, left.z, right.x, right.y, right.z, error);
  EXPECT_GT(left.x, 0.4f) << "a red-tilted normal must lean towards +X (the tangent)";
  EXPECT_LT(right.z, -0.4f) << "a green-tilted normal must lean towards -Z (decreasing v)";
  EXPECT_LT(error, 0.012);  // two 8-bit encodings (texture and G-buffer)
}

// Without vertex tangents the G-buffer builds the frame from screen-space derivatives; it must follow the
// uvs like a generated (MikkTSpace) frame would: tangent along +u, bitangent towards decreasing v, also
// where u is mirrored. Two tangent-less planes side by side: x < 0 with the usual uvs (u along +X), x > 0
// with u mirrored (u along -X); v runs along +Z on both, so the bitangent is -Z on both.
TEST_F(ConventionsTest, NormalMapWithoutTangentsFollowsTheUvsEvenWhenMirrored) {
  scene::CpuScene scene;
  scene.name = "Tangent-less planes";
  scene::Material material;
  material.metallicFactor = 0.0f;
  scene.materials.push_back(material);
  scene.samplers.push_back({.magFilter = scene::Filter::Nearest, .minFilter = scene::Filter::Nearest,
                            .mipmapFilter = scene::Filter::Nearest, .useMipmaps = false});
  // Tilted 30 degrees from the normal, halfway between the tangent (red) and bitangent (green) axes.
  const double tilt = 0.5 * std::sqrt(0.5);
  const double cosine = std::sqrt(0.75);
  auto encode = [](double value) { return static_cast<std::uint8_t>(std::lround((value * 0.5 + 0.5) * 255.0)); };
  scene.materials[0].normal.texture = addTexture(scene, {Texel{encode(tilt), encode(tilt), encode(cosine), 255}});
  for (const float side : {-1.0f, 1.0f}) {
    const auto firstVertex = scene.vertices.size();
    const int mesh = scene::addPlaneMesh(scene, 0, 2.5f, 1.0f);
    for (auto index = firstVertex; index < scene.vertices.size(); ++index) {
      scene.vertices[index].tangent = glm::vec4(0.0f);
      if (side > 0.0f) scene.vertices[index].uv0x = 1.0f - scene.vertices[index].uv0x;
    }
    scene::addInstance(scene, mesh, glm::translate(glm::mat4(1.0f), glm::vec3(2.5f * side, 0.0f, 0.0f)), "plane");
  }
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const output::ReadbackImage normals = render.session->render(1, topDownCamera(), debugView(shared::kViewNormal));
  saveForInspection(normals, "conventions_normal_map_without_tangents");
  // Tangent-space (x, y, z) is world x * T + y * (-Z) + z * (+Y), with T = +X on the left and -X on the right.
  const std::array<glm::dvec3, 2> world = {glm::dvec3(tilt, cosine, -tilt), glm::dvec3(-tilt, cosine, -tilt)};
  const double error = worstDifference(normals, [&](int side) { return world[side] * 0.5 + 0.5; });
  const glm::vec3 left = pixelLinear(normals, kExtent.width / 4, kExtent.height / 2) * 2.0f - 1.0f;
  const glm::vec3 right = pixelLinear(normals, 3 * kExtent.width / 4, kExtent.height / 2) * 2.0f - 1.0f;
  std::printf("[ derivative frame ] usual uvs -> (%.3f, %.3f, %.3f); mirrored u -> (%.3f, %.3f, %.3f); worst %.4f\n",
              left.x, left.y, left.z, right.x, right.y, right.z, error);
  EXPECT_LT(error, 0.012);
}

TEST_F(ConventionsTest, OcclusionStrengthScalesOnlyIndirectLight) {
  scene::CpuScene scene = planeScene();
  scene.materials[0].occlusion.texture = addTexture(scene, {Texel{128, 255, 255, 255}});  // R carries occlusion
  scene.materials[0].occlusionStrength = 0.5f;
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  const double occlusion = 1.0 + 0.5 * (128.0 / 255.0 - 1.0);  // glTF: 1 + strength * (sampled - 1)

  const output::ReadbackImage view = render.session->render(1, topDownCamera(), debugView(shared::kViewAmbientOcclusion));
  const double viewError = worstDifference(view, [&](int) { return glm::dvec3(occlusion); });

  // Indirect only: an albedo-1 plane in the uniform furnace reflects exactly 1 times its occlusion.
  renderer::RenderSettings indirect = linearSettings();
  indirect.sun.enabled = false;
  const output::ReadbackImage ambient = render.session->render(1, topDownCamera(), indirect);
  saveForInspection(ambient, "conventions_occluded_ambient");
  const double ambientError = worstDifference(ambient, [&](int) { return glm::dvec3(occlusion); });

  // Direct only: the sun straight above is not occluded. Expected: the glTF BRDF at roughness 1, F0 0.04.
  renderer::RenderSettings direct = linearSettings();
  direct.imageBasedLighting = false;
  direct.shadows = false;
  direct.sun = {.enabled = true, .azimuthDegrees = 0.0f, .elevationDegrees = 90.0f, .illuminanceLux = 1.0f};
  const output::ReadbackImage sunlit = render.session->render(1, topDownCamera(), direct);
  double worstDirect = 0.0;
  for (std::uint32_t x = 0; x < kExtent.width; ++x) {
    for (std::uint32_t y = 0; y < kExtent.height; ++y) {
      // v and l: from the floor point to the camera 5 m above the centre, and straight up.
      // Row 0 is the top of the image, which is -Z (the camera's up).
      const double worldZ = ((y + 0.5) / kExtent.height * 2.0 - 1.0) * std::tan(topDownCamera().yfov * 0.5) * 5.0;
      const glm::dvec3 v = glm::normalize(glm::dvec3(-floorX(x), 5.0, -worldZ));
      const glm::dvec3 h = glm::normalize(v + glm::dvec3(0, 1, 0));
      const double fresnel = 0.04 + 0.96 * std::pow(1.0 - glm::dot(v, h), 5.0);
      const double specular = (1.0 / kPi) * 0.5 / (1.0 + v.y);  // D = 1/pi and V = 0.5 / (NdotL + NdotV) at alpha 1
      const double expected = (1.0 - fresnel) / kPi + fresnel * specular;
      worstDirect = std::max(worstDirect, std::abs(pixelLinear(sunlit, x, y).g - expected) / expected);
    }
  }
  std::printf("[ occlusion ] expected %.4f: view worst %.4f, IBL-only worst %.4f; sun-only vs unoccluded BRDF %.2f%%\n",
              occlusion, viewError, ambientError, worstDirect * 100.0);
  EXPECT_LT(viewError, 1.5 / 255.0);
  EXPECT_LT(ambientError, 0.02 * occlusion);
  EXPECT_LT(worstDirect, 0.02) << "occlusion must not darken direct light";
}

TEST_F(ConventionsTest, EmissiveStrengthMultipliesEmission) {
  scene::CpuScene scene = planeScene();
  scene.materials[0].baseColorFactor = {0.0f, 0.0f, 0.0f, 1.0f};  // reflects nothing
  scene.materials[0].emissiveFactor = {0.25f, 0.5f, 1.0f};
  scene.materials[0].emissiveStrength = 4.0f;
  const Texel emissiveTexel{255, 128, 255, 255};  // sRGB like base colour: 128 decodes to 0.2159
  scene.materials[0].emissive.texture = addTexture(scene, {Texel{255, 255, 255, 255}, emissiveTexel});
  TestRender render = prepareRender(context(), scene, scene::makeUniformEnvironment(glm::vec3(1.0f)), kExtent);
  ASSERT_TRUE(render.session);
  renderer::RenderSettings settings = linearSettings();
  settings.imageBasedLighting = false;
  settings.sun.enabled = false;
  settings.exposureEv = -3.0f;  // radiance up to 4 would clamp at 1 in the output: scale by 1/8 exactly
  const output::ReadbackImage image = render.session->render(1, topDownCamera(), settings);
  saveForInspection(image, "conventions_emissive_strength");
  const glm::dvec3 emission = glm::dvec3(0.25, 0.5, 1.0) * 4.0;
  auto expected = [&](int texel) {
    const glm::dvec3 sampled = texel == 0 ? glm::dvec3(1.0) : glm::dvec3(1.0, output::srgbToLinear(128.0f / 255.0f), 1.0);
    return emission * sampled / 8.0;
  };
  double worstRelative = 0.0;
  for (std::uint32_t y = 0; y < kExtent.height; ++y) {
    for (std::uint32_t x = 0; x < kExtent.width; ++x) {
      if (std::abs(floorX(x)) < 0.2) continue;
      const glm::dvec3 wanted = expected(floorX(x) < 0.0 ? 0 : 1);
      const glm::dvec3 actual(pixelLinear(image, x, y));
      for (int channel = 0; channel < 3; ++channel) {
        worstRelative = std::max(worstRelative, std::abs(actual[channel] - wanted[channel]) / wanted[channel]);
      }
    }
  }
  const glm::vec3 left = pixelLinear(image, kExtent.width / 4, kExtent.height / 2) * 8.0f;
  std::printf("[ emissive strength ] factor (0.25, 0.5, 1) x strength 4 renders (%.3f, %.3f, %.3f); worst %.2f%%\n",
              left.r, left.g, left.b, worstRelative * 100.0);
  // The G-buffer's emission is B10G11R11 float: 6 (5 for blue) mantissa bits, so up to ~1.6% (3.1%) per value.
  EXPECT_LT(worstRelative, 0.035);
}

}  // namespace
}  // namespace salamander::test
