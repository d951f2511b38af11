// Every complete model in ../shared/assets rendered headless on lavapipe through the real pipeline,
// validation on (the GpuTest fixture fails on any message). Each render must show the model: the normal
// debug view (never black on geometry, black on background) covers a plausible part of the frame, the
// final linear image is finite, non-negative and lit where the model is, and the GPU scene holds what the
// file has. The loader's counts against the files are in tests/unit/gltf_loader_test.cpp. Also here:
// values the READMEs state (emissive strength, filtering after sRGB decode, vertex colours); the pixel
// checks of UV origin, orientation, alpha modes and tangents are in asset_checks_test.cpp. Renders are
// saved to <build>/test-output/asset_*.png and value_*.png.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "output/image_file.h"
#include "renderer/camera.h"
#include "scene/gltf_loader.h"
#include "scene/hdr_image.h"
#include "support/gpu_test_support.h"
#include "support/render_helpers.h"
#include "support/test_paths.h"

namespace salamander::test {
namespace {

enum class Framing {
  Bounds,     // renderer::frameBounds: the Sample Viewer's default view, from +Z
  Manifest,   // glTF-Asset-Generator: the Manifest.json camera at `eye` looking at the origin, 0.8 rad fov
  Interior,   // inside a large scene (Sponza), looking along +X down the atrium
};

struct AssetCase {
  const char* path;  // under ../shared/assets
  Framing framing = Framing::Bounds;
  glm::vec3 eye{0.0f};  // Framing::Manifest
  float minimumCoverage = 0.05f;
  VkExtent2D extent{96, 72};
  std::size_t warnings = 0;  // expected load warnings (skipped non-triangle primitives)
};

const std::vector<AssetCase>& assetCases() {
  constexpr glm::vec3 kGeneratorEye{0.0f, 0.0f, 1.3f};
  static const std::vector<AssetCase> cases = {
      {"Box/glTF/Box.gltf"},
      {"Box/glTF-Binary/Box.glb"},
      {"Box/glTF-Embedded/Box.gltf"},
      {"BoxTextured/glTF/BoxTextured.gltf"},
      {"BoxTextured/glTF-Binary/BoxTextured.glb"},
      {"BoxTextured/glTF-Embedded/BoxTextured.gltf"},
      {"BoxTexturedNonPowerOfTwo/glTF/BoxTexturedNonPowerOfTwo.gltf"},
      {"BoxTexturedNonPowerOfTwo/glTF-Binary/BoxTexturedNonPowerOfTwo.glb"},
      {"BoxTexturedNonPowerOfTwo/glTF-Embedded/BoxTexturedNonPowerOfTwo.gltf"},
      {"DamagedHelmet/glTF/DamagedHelmet.gltf"},
      {"DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
      {"MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf"},
      {"MetalRoughSpheresNoTextures/glTF-Binary/MetalRoughSpheresNoTextures.glb"},
      {"NormalTangentTest/glTF/NormalTangentTest.gltf"},
      {"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf"},
      {"AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf"},
      {"TextureCoordinateTest/glTF/TextureCoordinateTest.gltf"},
      {"TextureCoordinateTest/glTF-Binary/TextureCoordinateTest.glb"},
      {"TextureCoordinateTest/glTF-Embedded/TextureCoordinateTest.gltf"},
      {"OrientationTest/glTF/OrientationTest.gltf"},
      {"OrientationTest/glTF-Binary/OrientationTest.glb"},
      {"OrientationTest/glTF-Embedded/OrientationTest.gltf"},
      {"TextureLinearInterpolationTest/glTF/TextureLinearInterpolationTest.gltf", Framing::Bounds, {}, 0.02f},
      {"TextureLinearInterpolationTest/glTF-Binary/TextureLinearInterpolationTest.glb", Framing::Bounds, {}, 0.02f},
      {"EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf", Framing::Bounds, {}, 0.02f},
      {"EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb", Framing::Bounds, {}, 0.02f},
      {"Triangle/glTF/Triangle.gltf"},
      {"Triangle/glTF-Embedded/Triangle.gltf"},
      {"TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf"},
      {"TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf"},
      {"SimpleMeshes/glTF/SimpleMeshes.gltf"},
      {"SimpleMeshes/glTF-Embedded/SimpleMeshes.gltf"},
      {"Sponza/glTF-Draco-decoded/Sponza.gltf", Framing::Interior, {}, 0.9f, {128, 72}},
      {"Sponza/glTF-Draco/sponza_cd.glb", Framing::Interior, {}, 0.9f, {128, 72}},
      // glTF-Asset-Generator: strips and fans (u8/u16/u32 indices), vertex colours, two materials per
      // mesh, UV sets, textured material, alpha mask and blend, double-sided, the spec-gloss fallback.
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_11.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_14.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_01.gltf", Framing::Manifest,
       kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_Primitives/Mesh_Primitives_00.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitivesUV/Mesh_PrimitivesUV_01.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Material/Material_07.gltf", Framing::Manifest, kGeneratorEye, 0.5f},
      {"glTF-Asset-Generator/Positive/Material_AlphaMask/Material_AlphaMask_01.gltf", Framing::Manifest, kGeneratorEye,
       0.1f},
      {"glTF-Asset-Generator/Positive/Material_AlphaBlend/Material_AlphaBlend_02.gltf", Framing::Manifest, kGeneratorEye,
       0.1f},
      {"glTF-Asset-Generator/Positive/Material_DoubleSided/Material_DoubleSided_01.gltf", Framing::Manifest,
       kGeneratorEye, 0.3f},
      // One warning: extensionsUsed lists KHR_materials_pbrSpecularGlossiness, which is not implemented.
      {"glTF-Asset-Generator/Positive/Material_Mixed/Material_Mixed_00.gltf", Framing::Manifest, kGeneratorEye, 0.3f,
       {96, 72}, 1},
      // gltfpack's EXT_meshopt_compression + KHR_mesh_quantization copies (compression_render_test.cpp
      // compares them with the originals).
      {"compression/DamagedHelmet-meshopt.glb"},
      // Skinned: posed at its rest pose (time 0) by the skinning pass.
      {"compression/CesiumMan-meshopt.glb", Framing::Bounds, {}, 0.05f, {96, 72}, 0},
  };
  return cases;
}

renderer::CameraState cameraFor(const AssetCase& asset, const scene::Bounds& bounds) {
  if (asset.framing == Framing::Manifest) {
    renderer::CameraState camera;
    camera.eye = asset.eye;
    camera.target = glm::vec3(0.0f);
    camera.yfov = 0.8f;  // Babylon.js's default, which rendered the generator's sample images
    camera.znear = 0.01f;
    return camera;
  }
  if (asset.framing == Framing::Interior) {
    const glm::vec3 size = bounds.maximum - bounds.minimum;
    renderer::CameraState camera;
    camera.eye = bounds.center() + glm::vec3(-0.38f * size.x, -0.3f * size.y, 0.0f);
    camera.target = bounds.center() + glm::vec3(0.4f * size.x, -0.2f * size.y, 0.0f);
    camera.yfov = glm::radians(60.0f);
    camera.znear = 0.05f;
    return camera;
  }
  return renderer::frameBounds(bounds, glm::radians(45.0f));
}

float luminance(glm::vec3 color) { return 0.2126f * color.r + 0.7152f * color.g + 0.0722f * color.b; }

class AssetRenderTest : public GpuTest, public ::testing::WithParamInterface<std::size_t> {};

TEST_P(AssetRenderTest, RendersTheModel) {
  const AssetCase& asset = assetCases()[GetParam()];
  const auto path = assetPath(asset.path);
  SKIP_WITHOUT_ASSET(path);
  auto loaded = scene::loadGltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const scene::CpuScene& scene = loaded.value();
  EXPECT_EQ(scene.warnings.size(), asset.warnings) << (scene.warnings.empty() ? "" : scene.warnings.front());
  for (const scene::Image& image : scene.images) EXPECT_FALSE(image.isFallback) << image.name;

  const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f));
  TestRender render = prepareRender(context(), scene, scene::makeProceduralSky(sun), asset.extent);
  ASSERT_TRUE(render.session);

  // The GPU scene holds what the file has: one draw per primitive per instance, all counts carried over.
  const upload::GpuScene& gpuScene = *render.scene;
  std::size_t expectedDraws = 0;
  for (const scene::MeshInstance& instance : scene.instances) {
    expectedDraws += scene.meshes.at(static_cast<std::size_t>(instance.mesh)).primitives.size();
  }
  EXPECT_EQ(gpuScene.opaqueDraws.size() + gpuScene.blendDraws.size() + gpuScene.transmissionDraws.size(),
            expectedDraws);
  EXPECT_EQ(gpuScene.statistics.triangles, scene.triangleCount());
  EXPECT_EQ(gpuScene.statistics.primitives, scene.primitiveCount());
  EXPECT_EQ(gpuScene.statistics.materials, scene.materials.size());
  EXPECT_EQ(gpuScene.statistics.textures, scene.textures.size());
  EXPECT_EQ(gpuScene.materialSets.size(), scene.materials.size() + 1) << "one set per material + the default";

  const renderer::CameraState camera = cameraFor(asset, scene.bounds);
  renderer::RenderSettings settings = linearSettings();
  const output::ReadbackImage final = render.session->render(2, camera, settings);
  settings.debugView = shared::kViewNormal;
  const output::ReadbackImage normals = render.session->render(1, camera, settings);
  std::string name = asset.path;
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  saveForInspection(final, "asset_" + name);
  saveForInspection(normals, "asset_" + name + "_normals");
  ASSERT_EQ(final.width, asset.extent.width);
  ASSERT_EQ(final.rgbaFloat.size(), std::size_t{asset.extent.width} * asset.extent.height * 4);

  for (const float value : final.rgbaFloat) {
    ASSERT_TRUE(std::isfinite(value));
    ASSERT_GE(value, 0.0f);
  }
  // Geometry is where the normal view is not black (n * 0.5 + 0.5 is never 0 for a unit normal).
  std::size_t covered = 0;
  double coveredLuminance = 0.0;
  for (std::uint32_t y = 0; y < final.height; ++y) {
    for (std::uint32_t x = 0; x < final.width; ++x) {
      const glm::vec3 normal = pixelLinear(normals, x, y);
      if (normal.r + normal.g + normal.b < 0.02f) continue;
      ++covered;
      coveredLuminance += luminance(pixelLinear(final, x, y));
    }
  }
  const double coverage = static_cast<double>(covered) / (final.width * final.height);
  EXPECT_GE(coverage, asset.minimumCoverage) << "the model is missing from the frame";
  ASSERT_GT(covered, 0u);
  EXPECT_GT(coveredLuminance / static_cast<double>(covered), 1e-3) << "the model renders black";
}

std::string caseName(const ::testing::TestParamInfo<std::size_t>& info) {
  std::string name = assetCases()[info.param].path;
  for (const char* prefix : {"glTF-Asset-Generator/Positive/"}) {
    if (name.rfind(prefix, 0) == 0) name = name.substr(std::string(prefix).size());
  }
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(SharedAssets, AssetRenderTest, ::testing::Range<std::size_t>(0, assetCases().size()),
                         caseName);

// --- Values the READMEs state, read from debug views at points projected from the models' geometry.

glm::vec3 valueAt(const output::ReadbackImage& image, const renderer::CameraState& camera, glm::vec3 world) {
  const float aspect = static_cast<float>(image.width) / static_cast<float>(image.height);
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const auto x = static_cast<std::uint32_t>(std::clamp((ndc.x * 0.5f + 0.5f) * image.width, 0.0f, image.width - 1.0f));
  const auto y = static_cast<std::uint32_t>(std::clamp((ndc.y * 0.5f + 0.5f) * image.height, 0.0f, image.height - 1.0f));
  return pixelLinear(image, x, y);
}

class AssetValueTest : public GpuTest {
 protected:
  output::ReadbackImage render(const scene::CpuScene& scene, VkExtent2D extent, const renderer::CameraState& camera,
                               std::uint32_t view, const std::string& name) {
    TestRender prepared = prepareRender(context(), scene, scene::makeProceduralSky(glm::vec3(0.0f, 1.0f, 0.0f)), extent);
    EXPECT_TRUE(prepared.session);
    if (!prepared.session) return {};
    renderer::RenderSettings settings = linearSettings();
    settings.debugView = view;
    output::ReadbackImage image = prepared.session->render(1, camera, settings);
    saveForInspection(image, "value_" + name);
    return image;
  }
};

renderer::CameraState frontCamera(glm::vec3 eye, float yfovDegrees) {
  renderer::CameraState camera;
  camera.eye = eye;
  camera.target = glm::vec3(eye.x, eye.y, 0.0f);
  camera.yfov = glm::radians(yfovDegrees);
  camera.znear = 0.05f;
  return camera;
}

// "The basic emissive color of all the cubes is [0.1, 0.5, 0.9] ... each subsequent cube doubles the
// strength (2x, 4x, 8x, and 16x)". Read in the final HDR image (the output is clamped to [0, 1], so at
// -5 EV), with no sun and no IBL: the black, non-metallic cubes then show their emission alone. The
// emissive G-buffer is B10G11R11 (5-6 mantissa bits), hence 4%.
TEST_F(AssetValueTest, EmissiveStrengthDoublesFromCubeToCube) {
  const auto path = assetPath("EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto scene = scene::loadGltf(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const renderer::CameraState camera = frontCamera({0.0f, 0.0f, 14.0f}, 30.0f);
  TestRender prepared = prepareRender(context(), *scene, scene::makeProceduralSky(glm::vec3(0.0f, 1.0f, 0.0f)), {256, 96});
  ASSERT_TRUE(prepared.session);
  renderer::RenderSettings settings = linearSettings();
  settings.exposureEv = -5.0f;
  settings.sun.enabled = false;
  settings.imageBasedLighting = false;
  const output::ReadbackImage image = prepared.session->render(1, camera, settings);
  saveForInspection(image, "value_emissive_strength");
  ASSERT_EQ(image.width, 256u);
  std::size_t cubes = 0;
  for (const scene::MeshInstance& instance : scene->instances) {
    const std::string& name = scene->nodes.at(static_cast<std::size_t>(instance.node)).name;
    if (name.rfind("Cube", 0) != 0) continue;
    const float strength = std::stof(name.substr(4));  // Cube1 .. Cube16
    const glm::vec3 expected = glm::vec3(0.1f, 0.5f, 0.9f) * strength;
    const glm::vec3 actual = valueAt(image, camera, glm::vec3(instance.world[3]) + glm::vec3(0.0f, 0.0f, 0.5f)) * 32.0f;
    for (int channel = 0; channel < 3; ++channel) {
      EXPECT_NEAR(actual[channel], expected[channel], 0.04f * expected[channel] + 0.01f) << name << " channel " << channel;
    }
    ++cubes;
  }
  EXPECT_EQ(cubes, 5u);
}

// glTF-Asset-Generator Material_AlphaMask: the same alpha texture under cutoffs 0, 0.4, 0.5 (default),
// 0.7 and 1.1, and with a 0.7 alpha factor under 0.4 and 0.6. The part of the quad that stays must be the
// part of the texture whose alpha * factor reaches the cutoff (1.1: nothing).
TEST_F(AssetValueTest, AlphaMaskKeepsTheTexelsAtOrAboveTheCutoff) {
  const auto folder = assetPath("glTF-Asset-Generator/Positive/Material_AlphaMask");
  SKIP_WITHOUT_ASSET(folder);
  for (const char* number : {"00", "01", "02", "03", "04", "05", "06"}) {
    SCOPED_TRACE(number);
    auto scene = scene::loadGltf(folder / (std::string("Material_AlphaMask_") + number + ".gltf"));
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    const scene::Material& material = scene->materials.at(0);
    const scene::Image& image = scene->images.at(
        static_cast<std::size_t>(scene->textures.at(static_cast<std::size_t>(material.baseColor.texture)).image));
    std::size_t kept = 0;
    for (std::size_t texel = 0; texel < std::size_t{image.width} * image.height; ++texel) {
      kept += image.rgba8[texel * 4 + 3] / 255.0f * material.baseColorFactor.a >= material.alphaCutoff ? 1 : 0;
    }
    const double expected = static_cast<double>(kept) / (std::size_t{image.width} * image.height);
    renderer::CameraState camera;
    camera.eye = {0.0f, 0.0f, 1.3f};
    camera.yfov = 0.8f;
    camera.znear = 0.01f;
    const output::ReadbackImage normals = render(*scene, {64, 64}, camera, shared::kViewNormal, std::string("alpha_mask_") + number);
    ASSERT_EQ(normals.width, 64u);
    // The quad spans (-0.5, -0.5)..(0.5, 0.5); count inside it, a pixel in from its edges.
    const glm::vec4 clip = camera.projection(1.0f) * camera.view() * glm::vec4(0.5f, 0.5f, 0.0f, 1.0f);
    const float half = clip.x / clip.w * 32.0f;
    std::size_t covered = 0;
    std::size_t inside = 0;
    for (int y = static_cast<int>(32.0f - half) + 1; y < static_cast<int>(32.0f + half) - 1; ++y) {
      for (int x = static_cast<int>(32.0f - half) + 1; x < static_cast<int>(32.0f + half) - 1; ++x) {
        const glm::vec3 normal = pixelLinear(normals, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
        covered += normal.r + normal.g + normal.b > 0.02f ? 1 : 0;
        ++inside;
      }
    }
    const double actual = static_cast<double>(covered) / static_cast<double>(inside);
    EXPECT_NEAR(actual, expected, 0.06) << "cutoff " << material.alphaCutoff << ", alpha factor " << material.baseColorFactor.a;
  }
}

// "When interpolation happens after sRGB decoding, the final emissive value should also be about 0.5
// green": the sphere sampling the middle of a 2x1 black/green sRGB texture matches the factor-only one.
// Interpolating the encoded values instead would give sRGB 0.5, i.e. 0.21 linear.
TEST_F(AssetValueTest, TextureFilteringHappensAfterSrgbDecoding) {
  const auto path = assetPath("TextureLinearInterpolationTest/glTF/TextureLinearInterpolationTest.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto scene = scene::loadGltf(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const renderer::CameraState camera = frontCamera({0.0f, -0.5f, 8.0f}, 40.0f);
  const output::ReadbackImage emissive = render(*scene, {160, 96}, camera, shared::kViewEmissive, "linear_interpolation");
  ASSERT_EQ(emissive.width, 160u);
  const glm::vec3 factorOnly = valueAt(emissive, camera, {-1.5f, -1.0f, 1.0f});
  const glm::vec3 textured = valueAt(emissive, camera, {1.5f, -1.0f, 1.0f});
  EXPECT_NEAR(factorOnly.g, 0.5f, 0.01f);
  EXPECT_NEAR(textured.g, 0.5f, 0.03f) << "filtering on sRGB-encoded values gives about 0.21";
  EXPECT_NEAR(textured.g, factorOnly.g, 0.03f);
  EXPECT_LT(textured.r + textured.b, 0.01f);
}

// glTF-Asset-Generator Mesh_PrimitiveVertexColor: COLOR_0 per corner. The albedo at each corner of the
// quad has the hue of the generator's sample image (Babylon.js, lit) at the same place, seen from the
// Manifest.json camera (0, 0, 1.3) with Babylon's 0.8 rad field of view.
TEST_F(AssetValueTest, VertexColoursMatchTheSampleImage) {
  const auto folder = assetPath("glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor");
  SKIP_WITHOUT_ASSET(folder);
  for (const char* number : {"00", "01", "02", "03", "04", "05"}) {
    SCOPED_TRACE(number);
    const std::string model = std::string("Mesh_PrimitiveVertexColor_") + number;
    auto scene = scene::loadGltf(folder / (model + ".gltf"));
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto sampleImage = output::readPng(folder / "Figures" / "SampleImages" / (model + ".png"));
    ASSERT_TRUE(sampleImage.ok()) << sampleImage.error().message;
    renderer::CameraState camera;
    camera.eye = {0.0f, 0.0f, 1.3f};
    camera.yfov = 0.8f;
    camera.znear = 0.01f;
    const output::ReadbackImage albedo = render(*scene, {64, 64}, camera, shared::kViewAlbedo, "vertex_color_" + std::string(number));
    ASSERT_EQ(albedo.width, 64u);
    // Which channels are at least half the brightest one: e.g. red+green (yellow) at the top-left.
    auto hue = [](glm::vec3 color) {
      const float peak = std::max({color.r, color.g, color.b});
      return glm::bvec3(color.r > 0.5f * peak, color.g > 0.5f * peak, color.b > 0.5f * peak);
    };
    for (const glm::vec2 corner : {glm::vec2(-0.4f, 0.4f), glm::vec2(0.4f, 0.4f), glm::vec2(-0.4f, -0.4f), glm::vec2(0.4f, -0.4f)}) {
      const glm::vec3 actual = valueAt(albedo, camera, {corner, 0.0f});
      // The same point in the sample image, by the same projection at the sample image's size.
      const glm::vec4 clip = camera.projection(1.0f) * camera.view() * glm::vec4(corner, 0.0f, 1.0f);
      const glm::vec2 ndc = glm::vec2(clip) / clip.w;
      const auto x = static_cast<std::uint32_t>((ndc.x * 0.5f + 0.5f) * sampleImage->width);
      const auto y = static_cast<std::uint32_t>((ndc.y * 0.5f + 0.5f) * sampleImage->height);
      const glm::vec3 expected = pixelFromSrgb(*sampleImage, x, y);
      EXPECT_EQ(hue(actual), hue(expected)) << "corner (" << corner.x << ", " << corner.y << "): render (" << actual.r
                                            << ", " << actual.g << ", " << actual.b << "), sample image (" << expected.r
                                            << ", " << expected.g << ", " << expected.b << ")";
    }
  }
}

}  // namespace
}  // namespace salamander::test
