// The glTF loader on the sample models in ../shared/assets (skipped when absent): counts taken from the
// files (and the assets README), the scene invariants, and a few semantic facts per model.
#include "scene/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace salamander::scene {
namespace {

std::size_t countMaterials(const CpuScene& scene, AlphaMode mode) {
  return static_cast<std::size_t>(std::count_if(
      scene.materials.begin(), scene.materials.end(),
      [mode](const Material& material) { return material.alphaMode == mode; }));
}

// Every vertex of every primitive whose material has a normal map has a unit tangent with |w| == 1.
void expectTangentsOnNormalMappedPrimitives(const CpuScene& scene) {
  std::size_t checked = 0;
  for (const Mesh& mesh : scene.meshes) {
    for (const Primitive& primitive : mesh.primitives) {
      if (primitive.material < 0 || scene.materials[static_cast<std::size_t>(primitive.material)].normal.texture < 0) {
        continue;
      }
      for (std::uint32_t vertex = 0; vertex < primitive.vertexCount; ++vertex) {
        const glm::vec4& tangent = scene.vertices[primitive.vertexOffset + vertex].tangent;
        ASSERT_EQ(std::abs(tangent.w), 1.0f) << mesh.name << " vertex " << vertex;
        ASSERT_NEAR(glm::length(glm::vec3(tangent)), 1.0f, 1e-3f) << mesh.name << " vertex " << vertex;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0u);
}

void expectNoFallbackImages(const CpuScene& scene) {
  for (const Image& image : scene.images) {
    EXPECT_FALSE(image.isFallback) << image.name;
    EXPECT_GT(image.width, 0u) << image.name;
  }
}

struct SampleModel {
  const char* path;
  std::size_t nodes, meshes, primitives, triangles, materials, textures, images, instances, warnings;
  std::function<void(const CpuScene&)> check = nullptr;
};

void checkDamagedHelmet(const CpuScene& scene) {
  // No TANGENT in the file but a normal map: tangents are generated.
  expectTangentsOnNormalMappedPrimitives(scene);
  const Material& material = scene.materials.at(0);
  EXPECT_GE(material.baseColor.texture, 0);
  EXPECT_GE(material.metallicRoughness.texture, 0);
  EXPECT_GE(material.normal.texture, 0);
  EXPECT_GE(material.occlusion.texture, 0);
  EXPECT_GE(material.emissive.texture, 0);
  EXPECT_EQ(material.emissiveFactor, glm::vec3(1.0f));
  expectNoFallbackImages(scene);
  EXPECT_EQ(scene.images.at(0).width, 2048u);
}

void checkSponza(const CpuScene& scene) {
  EXPECT_EQ(countMaterials(scene, AlphaMode::Mask), 3u);
  EXPECT_EQ(countMaterials(scene, AlphaMode::Opaque), 22u);
  for (const Material& material : scene.materials) {
    if (material.alphaMode == AlphaMode::Mask) {
      EXPECT_TRUE(material.doubleSided) << material.name;
    }
  }
  expectTangentsOnNormalMappedPrimitives(scene);  // supplied, except primitive 50's (generated)
  expectNoFallbackImages(scene);
  EXPECT_NEAR(scene.bounds.radius(), 18.5f, 1.0f);  // the node scales the centimetre model by 0.008
}

void checkSponzaDraco(const CpuScene& scene) {
  checkSponza(scene);
  EXPECT_EQ(scene.vertices.size(), 192812u);  // per the assets README (Draco copy)
  EXPECT_EQ(scene.images.at(0).width, 512u);  // WebP textures of the Draco copy
}

void checkSimpleMeshes(const CpuScene& scene) {
  ASSERT_EQ(scene.instances.size(), 2u);
  EXPECT_EQ(scene.instances[0].mesh, 0);
  EXPECT_EQ(scene.instances[1].mesh, 0);
  EXPECT_NE(scene.instances[0].world, scene.instances[1].world);
  EXPECT_EQ(scene.meshes.at(0).primitives.at(0).material, -1);  // no material: the default one
}

void checkEmissiveStrength(const CpuScene& scene) {
  float strongest = 0.0f;
  for (const Material& material : scene.materials) strongest = std::max(strongest, material.emissiveStrength);
  EXPECT_GT(strongest, 1.0f);
}

void checkMetalRoughSweep(const CpuScene& scene) {
  float minimumMetallic = 1.0f, maximumMetallic = 0.0f, minimumRoughness = 1.0f, maximumRoughness = 0.0f;
  for (const Material& material : scene.materials) {
    minimumMetallic = std::min(minimumMetallic, material.metallicFactor);
    maximumMetallic = std::max(maximumMetallic, material.metallicFactor);
    minimumRoughness = std::min(minimumRoughness, material.roughnessFactor);
    maximumRoughness = std::max(maximumRoughness, material.roughnessFactor);
    EXPECT_TRUE(material.doubleSided) << material.name;
  }
  EXPECT_FLOAT_EQ(minimumMetallic, 0.0f);
  EXPECT_FLOAT_EQ(maximumMetallic, 1.0f);
  EXPECT_FLOAT_EQ(minimumRoughness, 0.0f);
  EXPECT_FLOAT_EQ(maximumRoughness, 1.0f);
}

void checkBoxTextured(const CpuScene& scene) {
  ASSERT_EQ(scene.samplers.size(), 1u);
  const Sampler& sampler = scene.samplers[0];  // magFilter LINEAR, minFilter NEAREST_MIPMAP_LINEAR
  EXPECT_EQ(sampler.magFilter, Filter::Linear);
  EXPECT_EQ(sampler.minFilter, Filter::Nearest);
  EXPECT_EQ(sampler.mipmapFilter, Filter::Linear);
  EXPECT_TRUE(sampler.useMipmaps);
  EXPECT_EQ(scene.materials.at(0).baseColor.texture, 0);
  expectNoFallbackImages(scene);
}

void checkAlphaBlendModes(const CpuScene& scene) {
  EXPECT_GE(countMaterials(scene, AlphaMode::Opaque), 1u);
  EXPECT_GE(countMaterials(scene, AlphaMode::Mask), 3u);
  EXPECT_GE(countMaterials(scene, AlphaMode::Blend), 1u);
  std::vector<float> cutoffs;
  for (const Material& material : scene.materials) {
    if (material.alphaMode == AlphaMode::Mask) cutoffs.push_back(material.alphaCutoff);
  }
  for (const float expected : {0.25f, 0.5f, 0.75f}) {
    EXPECT_NE(std::find(cutoffs.begin(), cutoffs.end(), expected), cutoffs.end()) << expected;
  }
}

void checkSuppliedMirroredTangents(const CpuScene& scene) {
  bool positive = false, negative = false;
  for (const Vertex& vertex : scene.vertices) {
    positive = positive || vertex.tangent.w > 0.0f;
    negative = negative || vertex.tangent.w < 0.0f;
  }
  EXPECT_TRUE(positive && negative);  // mirrored UVs: both handedness signs survive loading
  expectTangentsOnNormalMappedPrimitives(scene);
}

void checkTriangle(const CpuScene& scene) {
  EXPECT_EQ(scene.meshes.at(0).primitives.at(0).material, -1);
  for (const Vertex& vertex : scene.vertices) {
    EXPECT_EQ(vertex.color, glm::vec4(1.0f));
    EXPECT_NEAR(glm::distance(vertex.normal, glm::vec3(0, 0, 1)), 0.0f, 1e-5f);  // flat, counter-clockwise
    EXPECT_EQ(vertex.tangent, glm::vec4(0.0f));
  }
}

void checkVertexColors(const CpuScene& scene, bool opaque) {
  ASSERT_FALSE(scene.vertices.empty());
  bool coloured = false;
  for (const Vertex& vertex : scene.vertices) {
    for (int channel = 0; channel < 4; ++channel) {
      EXPECT_GE(vertex.color[channel], 0.0f);
      EXPECT_LE(vertex.color[channel], 1.0f);
    }
    if (opaque) {
      EXPECT_EQ(vertex.color.a, 1.0f);
    }
    coloured = coloured || glm::vec3(vertex.color) != glm::vec3(1.0f);
  }
  EXPECT_TRUE(coloured);
}

void checkSkippedLines(const CpuScene& scene) {
  ASSERT_FALSE(scene.warnings.empty());
  EXPECT_NE(scene.warnings[0].find("LINES"), std::string::npos) << scene.warnings[0];
}

// gltfpack's copies (KHR_mesh_quantization + EXT_meshopt_compression, see ../shared/assets/compression):
// positions are 14-bit integers under a dequantizing node transform, which must put the model where the
// original is, to the quantization step (largest extent / 16383; the tolerance allows two).
std::function<void(const CpuScene&)> matchesOriginalBounds(const char* original) {
  return [original](const CpuScene& scene) {
    auto reference = loadGltf(test::assetPath(original));
    ASSERT_TRUE(reference.ok()) << reference.error().message;
    const glm::vec3 size = reference->bounds.maximum - reference->bounds.minimum;
    const float tolerance = 2.0f * std::max({size.x, size.y, size.z}) / 16383.0f;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(scene.bounds.minimum[axis], reference->bounds.minimum[axis], tolerance) << "axis " << axis;
      EXPECT_NEAR(scene.bounds.maximum[axis], reference->bounds.maximum[axis], tolerance) << "axis " << axis;
    }
    EXPECT_EQ(scene.triangleCount(), reference->triangleCount());
  };
}

const std::vector<SampleModel>& sampleModels() {
  // nodes, meshes, primitives, triangles (over instances), materials, textures, images, instances, warnings
  static const std::vector<SampleModel> models = {
      {"Box/glTF/Box.gltf", 2, 1, 1, 12, 1, 0, 0, 1, 0},
      {"Box/glTF-Binary/Box.glb", 2, 1, 1, 12, 1, 0, 0, 1, 0},
      {"Box/glTF-Embedded/Box.gltf", 2, 1, 1, 12, 1, 0, 0, 1, 0},
      {"BoxTextured/glTF/BoxTextured.gltf", 2, 1, 1, 12, 1, 1, 1, 1, 0, checkBoxTextured},
      {"BoxTextured/glTF-Binary/BoxTextured.glb", 2, 1, 1, 12, 1, 1, 1, 1, 0, checkBoxTextured},
      {"BoxTextured/glTF-Embedded/BoxTextured.gltf", 2, 1, 1, 12, 1, 1, 1, 1, 0, checkBoxTextured},
      {"BoxTexturedNonPowerOfTwo/glTF/BoxTexturedNonPowerOfTwo.gltf", 2, 1, 1, 12, 1, 1, 1, 1, 0,
       expectNoFallbackImages},
      {"BoxTexturedNonPowerOfTwo/glTF-Binary/BoxTexturedNonPowerOfTwo.glb", 2, 1, 1, 12, 1, 1, 1, 1, 0,
       expectNoFallbackImages},
      {"BoxTexturedNonPowerOfTwo/glTF-Embedded/BoxTexturedNonPowerOfTwo.gltf", 2, 1, 1, 12, 1, 1, 1, 1, 0,
       expectNoFallbackImages},
      {"DamagedHelmet/glTF/DamagedHelmet.gltf", 1, 1, 1, 15452, 1, 5, 5, 1, 0, checkDamagedHelmet},
      {"DamagedHelmet/glTF-Binary/DamagedHelmet.glb", 1, 1, 1, 15452, 1, 5, 5, 1, 0, checkDamagedHelmet},
      {"MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf", 119, 102, 123, 1040409, 98, 0, 0, 102, 0,
       checkMetalRoughSweep},
      {"NormalTangentTest/glTF/NormalTangentTest.gltf", 2, 1, 1, 7774, 1, 3, 3, 1, 0,
       expectTangentsOnNormalMappedPrimitives},
      {"NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", 1, 1, 1, 5240, 1, 3, 3, 1, 0,
       checkSuppliedMirroredTangents},
      {"AlphaBlendModeTest/glTF/AlphaBlendModeTest.gltf", 9, 9, 9, 61, 6, 4, 4, 9, 0, checkAlphaBlendModes},
      {"TextureCoordinateTest/glTF/TextureCoordinateTest.gltf", 5, 5, 5, 10, 5, 1, 1, 5, 0},
      {"TextureCoordinateTest/glTF-Binary/TextureCoordinateTest.glb", 5, 5, 5, 10, 5, 1, 1, 5, 0},
      {"TextureCoordinateTest/glTF-Embedded/TextureCoordinateTest.gltf", 5, 5, 5, 10, 5, 1, 1, 5, 0},
      {"OrientationTest/glTF/OrientationTest.gltf", 13, 13, 13, 524, 7, 0, 0, 13, 0},
      {"OrientationTest/glTF-Binary/OrientationTest.glb", 13, 13, 13, 524, 7, 0, 0, 13, 0},
      {"OrientationTest/glTF-Embedded/OrientationTest.gltf", 13, 13, 13, 524, 7, 0, 0, 13, 0},
      {"TextureLinearInterpolationTest/glTF/TextureLinearInterpolationTest.gltf", 3, 3, 3, 642, 3, 2, 2, 3, 0},
      {"TextureLinearInterpolationTest/glTF-Binary/TextureLinearInterpolationTest.glb", 3, 3, 3, 642, 3, 2, 2, 3, 0},
      {"EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf", 6, 6, 6, 90, 6, 1, 1, 6, 0, checkEmissiveStrength},
      {"EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb", 6, 6, 6, 90, 6, 1, 1, 6, 0, checkEmissiveStrength},
      {"Triangle/glTF/Triangle.gltf", 1, 1, 1, 1, 0, 0, 0, 1, 0, checkTriangle},
      {"Triangle/glTF-Embedded/Triangle.gltf", 1, 1, 1, 1, 0, 0, 0, 1, 0, checkTriangle},
      {"TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf", 1, 1, 1, 1, 0, 0, 0, 1, 0, checkTriangle},
      {"TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf", 1, 1, 1, 1, 0, 0, 0, 1, 0, checkTriangle},
      {"SimpleMeshes/glTF/SimpleMeshes.gltf", 2, 1, 1, 2, 0, 0, 0, 2, 0, checkSimpleMeshes},
      {"SimpleMeshes/glTF-Embedded/SimpleMeshes.gltf", 2, 1, 1, 2, 0, 0, 0, 2, 0, checkSimpleMeshes},
      {"Sponza/glTF-Draco-decoded/Sponza.gltf", 1, 1, 103, 262267, 25, 69, 69, 1, 0, checkSponza},
      {"Sponza/glTF-Draco/sponza_cd.glb", 1, 1, 103, 262267, 25, 69, 69, 1, 0, checkSponzaDraco},
      // glTF-Asset-Generator: primitive modes (points and lines are skipped with a warning, plus the
      // "no triangles" one), index component types, vertex colours, materials.
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", 1, 1, 0, 0, 1, 0, 0, 1, 2},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", 1, 1, 0, 0, 1, 0, 0, 1, 2,
       checkSkippedLines},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_09.gltf", 1, 1, 0, 0, 1, 0, 0, 1, 2},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_11.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_13.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_14.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveMode/Mesh_PrimitiveMode_15.gltf", 1, 1, 1, 2, 1, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_00.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, true); }},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_01.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, true); }},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_02.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, true); }},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_03.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, false); }},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_04.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, false); }},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitiveVertexColor/Mesh_PrimitiveVertexColor_05.gltf", 1, 1, 1, 2, 0, 0,
       0, 1, 0, [](const CpuScene& scene) { checkVertexColors(scene, false); }},
      {"glTF-Asset-Generator/Positive/Mesh_Primitives/Mesh_Primitives_00.gltf", 1, 1, 2, 2, 2, 0, 0, 1, 0},
      {"glTF-Asset-Generator/Positive/Mesh_PrimitivesUV/Mesh_PrimitivesUV_01.gltf", 1, 1, 2, 2, 1, 2, 2, 1, 0},
      {"glTF-Asset-Generator/Positive/Material/Material_07.gltf", 1, 1, 1, 2, 1, 3, 3, 1, 0, expectNoFallbackImages},
      {"glTF-Asset-Generator/Positive/Material_AlphaMask/Material_AlphaMask_03.gltf", 1, 1, 1, 2, 1, 1, 1, 1, 0},
      // extensionsUsed lists KHR_materials_pbrSpecularGlossiness, which is not implemented: one warning.
      {"glTF-Asset-Generator/Positive/Material_Mixed/Material_Mixed_00.gltf", 1, 1, 2, 2, 2, 1, 1, 1, 1,
       [](const CpuScene& scene) {
         EXPECT_NE(scene.warnings.at(0).find("ignored: KHR_materials_pbrSpecularGlossiness"), std::string::npos)
             << scene.warnings.at(0);
       }},
      {"compression/DamagedHelmet-meshopt.glb", 1, 1, 1, 15452, 1, 5, 5, 1, 0,
       [](const CpuScene& scene) {
         checkDamagedHelmet(scene);
         matchesOriginalBounds("DamagedHelmet/glTF-Binary/DamagedHelmet.glb")(scene);
       }},
      // Skinned: its bounds are the joints' boxes at the rest pose, as the original's.
      {"compression/CesiumMan-meshopt.glb", 23, 1, 1, 4672, 1, 1, 1, 1, 0,
       [](const CpuScene& scene) {
         ASSERT_EQ(scene.skins.size(), 1u);
         EXPECT_EQ(scene.skins[0].joints.size(), 19u);
         EXPECT_TRUE(scene.instances.at(0).skinned());
         matchesOriginalBounds("animation/CesiumMan/glTF-Binary/CesiumMan.glb")(scene);
       }},
  };
  return models;
}

class GltfSampleModels : public ::testing::TestWithParam<std::size_t> {};

TEST_P(GltfSampleModels, LoadsWithTheFilesCounts) {
  const SampleModel& model = sampleModels()[GetParam()];
  const auto path = test::assetPath(model.path);
  SKIP_WITHOUT_ASSET(path);
  auto result = loadGltf(path);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const CpuScene& scene = result.value();
  EXPECT_EQ(scene.nodes.size(), model.nodes);
  EXPECT_EQ(scene.meshes.size(), model.meshes);
  EXPECT_EQ(scene.primitiveCount(), model.primitives);
  EXPECT_EQ(scene.triangleCount(), model.triangles);
  EXPECT_EQ(scene.materials.size(), model.materials);
  EXPECT_EQ(scene.textures.size(), model.textures);
  EXPECT_EQ(scene.images.size(), model.images);
  EXPECT_EQ(scene.instances.size(), model.instances);
  EXPECT_EQ(scene.warnings.size(), model.warnings) << (scene.warnings.empty() ? "" : scene.warnings[0]);
  std::string problem;
  EXPECT_TRUE(validateScene(scene, &problem)) << problem;
  if (model.triangles > 0) {
    EXPECT_TRUE(scene.bounds.valid());
  }
  if (model.check) model.check(scene);
}

std::string modelName(const ::testing::TestParamInfo<std::size_t>& info) {
  std::string name = sampleModels()[info.param].path;
  std::replace_if(
      name.begin(), name.end(), [](char character) { return !std::isalnum(static_cast<unsigned char>(character)); },
      '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(GltfAssets, GltfSampleModels, ::testing::Range<std::size_t>(0, sampleModels().size()),
                         modelName);

// Sponza/glTF and MetalRoughSpheres lack their .bin in ../shared (see the assets README): the load fails
// cleanly, naming the missing file.
TEST(GltfIncompleteAssets, MissingBinIsAnErrorNamingIt) {
  const struct {
    const char* gltf;
    const char* bin;
  } incomplete[] = {{"Sponza/glTF/Sponza.gltf", "Sponza.bin"},
                    {"MetalRoughSpheres/glTF/MetalRoughSpheres.gltf", "MetalRoughSpheres0.bin"}};
  for (const auto& asset : incomplete) {
    const auto path = test::assetPath(asset.gltf);
    SKIP_WITHOUT_ASSET(path);
    if (std::filesystem::exists(path.parent_path() / asset.bin)) GTEST_SKIP() << asset.bin << " was supplied";
    auto result = loadGltf(path);
    ASSERT_FALSE(result.ok()) << asset.gltf;
    EXPECT_NE(result.error().message.find(asset.bin), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find(path.filename().string()), std::string::npos) << result.error().message;
  }
}

TEST(GltfLoadOptions, DecodeThreadsDoNotChangeTheImagesAndTimingsAreFilled) {
  const auto path = test::assetPath("TextureLinearInterpolationTest/glTF/TextureLinearInterpolationTest.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto serial = loadGltf(path, GltfLoadOptions{.decodeThreads = 1});
  auto parallel = loadGltf(path, GltfLoadOptions{.decodeThreads = 4});
  ASSERT_TRUE(serial.ok() && parallel.ok());
  ASSERT_EQ(serial->images.size(), parallel->images.size());
  for (std::size_t index = 0; index < serial->images.size(); ++index) {
    EXPECT_EQ(serial->images[index].rgba8, parallel->images[index].rgba8) << index;
  }
  for (const CpuScene* scene : {&serial.value(), &parallel.value()}) {
    EXPECT_GT(scene->timings.parseMs, 0.0);
    EXPECT_GT(scene->timings.decodeMs, 0.0);
    EXPECT_GT(scene->timings.processMs, 0.0);
  }
}

TEST(GltfLoadOptions, SceneIndexOutOfRangeIsAnError) {
  const auto path = test::assetPath("Box/glTF/Box.gltf");
  SKIP_WITHOUT_ASSET(path);
  auto result = loadGltf(path, GltfLoadOptions{.sceneIndex = 5});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("scene 5"), std::string::npos) << result.error().message;
  EXPECT_TRUE(loadGltf(path, GltfLoadOptions{.sceneIndex = 0}).ok());
}

}  // namespace
}  // namespace salamander::scene
