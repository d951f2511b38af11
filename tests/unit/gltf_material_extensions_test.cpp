// The KHR_materials_* shading extensions the loader reads (scene/gltf_materials.cpp): each one's factors
// and textures land in scene::MaterialExtensions; values outside their ranges are clamped with a warning
// naming the file and the material; a texture index beyond the file's textures fails the load with a message
// naming the file, the material and the slot.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_extensions.h"
#include "scene/gltf_loader.h"
#include "support/gltf_files.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test::Bytes;

GltfLoadOptions uncached() {
  GltfLoadOptions options;
  options.useTextureCache = false;
  options.useGeometryCache = false;
  return options;
}

// One triangle with material 0 and one texture (without image: no pixels needed); `extensions` goes into
// the material.
fs::path writeTriangle(const fs::path& directory, const Json& extensions, const std::string& name = "mat.gltf") {
  Json document = Json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "materials": [{"name": "coated"}],
    "textures": [{}],
    "buffers": [{"uri": "mat.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]
  })");
  document["materials"][0]["extensions"] = extensions;
  for (const auto& [key, value] : extensions.items()) document["extensionsUsed"].push_back(key);
  Bytes bin;
  for (const float value : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) test::append(bin, value);
  test::writeFile(directory / "mat.bin", bin);
  test::writeFile(directory / name, document.dump(1));
  return directory / name;
}

std::string allWarnings(const CpuScene& scene) {
  std::string text;
  for (const std::string& warning : scene.warnings) text += warning + "\n";
  return text;
}

TEST(GltfMaterialExtensions, AreImplemented) {
  for (const char* name : {"KHR_materials_unlit", "KHR_materials_ior", "KHR_materials_specular",
                           "KHR_materials_clearcoat", "KHR_materials_sheen", "KHR_materials_variants",
                           "KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_dispersion",
                           "KHR_materials_iridescence"}) {
    EXPECT_NE(findGltfExtension(name), nullptr) << name;
  }
}

TEST(GltfMaterialExtensions, FactorsAndTexturesAreRead) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({
    "KHR_materials_ior": {"ior": 1.33},
    "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1.0, 0.5, 0.25],
                               "specularTexture": {"index": 0},
                               "specularColorTexture": {"index": 0, "texCoord": 1}},
    "KHR_materials_clearcoat": {"clearcoatFactor": 0.75, "clearcoatRoughnessFactor": 0.25,
                                "clearcoatNormalTexture": {"index": 0, "scale": 0.5,
                                  "extensions": {"KHR_texture_transform": {"scale": [2.0, 3.0]}}}},
    "KHR_materials_sheen": {"sheenColorFactor": [0.5, 0.25, 1.5], "sheenRoughnessFactor": 0.5,
                            "sheenRoughnessTexture": {"index": 0}}
  })");
  auto scene = loadGltf(writeTriangle(directory, extensions), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->materials.size(), 1u);
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_TRUE(e.specular);
  EXPECT_TRUE(e.clearcoat);
  EXPECT_FALSE(e.unlit);
  EXPECT_FLOAT_EQ(e.ior, 1.33f);
  EXPECT_FLOAT_EQ(e.specularFactor, 0.5f);
  EXPECT_FLOAT_EQ(e.specularColorFactor.g, 0.5f);
  EXPECT_EQ(e.specularTexture.texture, 0);
  EXPECT_EQ(e.specularColorTexture.texCoord, 1);
  EXPECT_FLOAT_EQ(e.clearcoatFactor, 0.75f);
  EXPECT_FLOAT_EQ(e.clearcoatRoughnessFactor, 0.25f);
  EXPECT_EQ(e.clearcoatNormalTexture.texture, 0);
  EXPECT_FLOAT_EQ(e.clearcoatNormalScale, 0.5f);
  EXPECT_FLOAT_EQ(e.clearcoatNormalTexture.transform.scale.y, 3.0f);
  EXPECT_EQ(e.clearcoatTexture.texture, -1);
  EXPECT_TRUE(e.sheen);
  EXPECT_FLOAT_EQ(e.sheenColorFactor.g, 0.25f);
  EXPECT_FLOAT_EQ(e.sheenColorFactor.b, 1.0f) << "sheen colour clamped to 1";
  EXPECT_FLOAT_EQ(e.sheenRoughnessFactor, 0.5f);
  EXPECT_EQ(e.sheenRoughnessTexture.texture, 0);
  EXPECT_TRUE(e.any());
}

TEST(GltfMaterialExtensions, UnlitAloneIsUnlit) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  auto scene = loadGltf(writeTriangle(directory, Json::parse(R"({"KHR_materials_unlit": {}})")), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->materials[0].extensions.unlit);
  EXPECT_FALSE(scene->materials[0].extensions.clearcoat);
}

TEST(GltfMaterialExtensions, NoExtensionMeansNoLayer) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  auto scene = loadGltf(writeTriangle(directory, Json::object()), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FALSE(scene->materials[0].extensions.any());
}

TEST(GltfMaterialExtensions, OutOfRangeValuesAreClampedWithAWarningNamingFileAndMaterial) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({
    "KHR_materials_ior": {"ior": 0.5},
    "KHR_materials_specular": {"specularFactor": -1.0, "specularColorFactor": [-0.5, 2.0, 1.0]},
    "KHR_materials_clearcoat": {"clearcoatFactor": 1.5, "clearcoatRoughnessFactor": -0.25}
  })");
  auto scene = loadGltf(writeTriangle(directory, extensions, "clamped.gltf"), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_FLOAT_EQ(e.ior, 1.0f);
  EXPECT_FLOAT_EQ(e.specularFactor, 0.0f);
  EXPECT_FLOAT_EQ(e.specularColorFactor.r, 0.0f);
  EXPECT_FLOAT_EQ(e.specularColorFactor.g, 2.0f) << "specularColorFactor has no upper bound";
  EXPECT_FLOAT_EQ(e.clearcoatFactor, 1.0f);
  EXPECT_FLOAT_EQ(e.clearcoatRoughnessFactor, 0.0f);
  const std::string warnings = allWarnings(*scene);
  SALAMANDER_EXPECT_CONTAINS(warnings, "clamped.gltf");
  SALAMANDER_EXPECT_CONTAINS(warnings, "material 0 'coated': ior 0.5 is out of range [1, inf]; using 1");
  SALAMANDER_EXPECT_CONTAINS(warnings, "specularFactor -1 is out of range");
  SALAMANDER_EXPECT_CONTAINS(warnings, "clearcoatFactor 1.5 is out of range [0, 1]; using 1");
}

TEST(GltfMaterialExtensions, IorZeroIsClampedToOne) {
  // KHR_materials_ior's schema: minimum 1.0, so 0 is not a valid ior either.
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  auto scene = loadGltf(writeTriangle(directory, Json::parse(R"({"KHR_materials_ior": {"ior": 0}})")), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FLOAT_EQ(scene->materials[0].extensions.ior, 1.0f);
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "ior 0 is out of range");
}

TEST(GltfMaterialExtensions, ATextureBeyondTheTexturesFailsNamingFileMaterialAndSlot) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_clearcoat": {"clearcoatFactor": 1.0,
                                            "clearcoatRoughnessTexture": {"index": 7}}})");
  auto scene = loadGltf(writeTriangle(directory, extensions, "beyond.gltf"), uncached());
  ASSERT_FALSE(scene.ok());
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "beyond.gltf");
  SALAMANDER_EXPECT_CONTAINS(scene.error().message,
                             "material 0 'coated' clearcoatRoughnessTexture: texture 7 does not exist (1 textures)");
}

TEST(GltfMaterialExtensions, ANegativeOrFractionalTextureIndexFails) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  for (const char* index : {"-1", "0.5"}) {
    const Json extensions = Json::parse(std::string(R"({"KHR_materials_specular": {"specularTexture": {"index": )") +
                                        index + "}}}");
    auto scene = loadGltf(writeTriangle(directory, extensions), uncached());
    ASSERT_FALSE(scene.ok()) << index;
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "specularTexture: texture index");
  }
}

TEST(GltfMaterialExtensions, AnOverflowingFactorFails) {
  // 1e39 overflows a float to infinity: refused like a core factor that is not finite.
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_clearcoat": {"clearcoatFactor": 1e39}})");
  auto scene = loadGltf(writeTriangle(directory, extensions, "overflow.gltf"), uncached());
  ASSERT_FALSE(scene.ok());
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "overflow.gltf");
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "material 0 'coated': a factor is not finite");
}

// --- KHR_materials_transmission and KHR_materials_volume

TEST(GltfMaterialExtensions, TransmissionAndVolumeAreRead) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({
    "KHR_materials_transmission": {"transmissionFactor": 0.75, "transmissionTexture": {"index": 0}},
    "KHR_materials_volume": {"thicknessFactor": 2.5, "thicknessTexture": {"index": 0, "texCoord": 1},
                             "attenuationColor": [0.5, 0.25, 1.0], "attenuationDistance": 0.125}
  })");
  auto scene = loadGltf(writeTriangle(directory, extensions), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_TRUE(e.transmission);
  EXPECT_TRUE(e.volume);
  EXPECT_TRUE(e.any()) << "a transmissive material is drawn by the transmission pass";
  EXPECT_FLOAT_EQ(e.transmissionFactor, 0.75f);
  EXPECT_EQ(e.transmissionTexture.texture, 0);
  EXPECT_FLOAT_EQ(e.thicknessFactor, 2.5f);
  EXPECT_EQ(e.thicknessTexture.texture, 0);
  EXPECT_EQ(e.thicknessTexture.texCoord, 1);
  EXPECT_FLOAT_EQ(e.attenuationColor.g, 0.25f);
  EXPECT_FLOAT_EQ(e.attenuationDistance, 0.125f);
}

TEST(GltfMaterialExtensions, TransmissionDefaultsAreTheSpecifications) {
  // transmissionFactor 0, thicknessFactor 0 (thin-walled), attenuationColor white, attenuationDistance
  // infinity (stored as 0: no attenuation).
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_transmission": {}, "KHR_materials_volume": {}})");
  auto scene = loadGltf(writeTriangle(directory, extensions), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_TRUE(e.transmission);
  EXPECT_FLOAT_EQ(e.transmissionFactor, 0.0f);
  EXPECT_FLOAT_EQ(e.thicknessFactor, 0.0f);
  EXPECT_FLOAT_EQ(e.attenuationColor.b, 1.0f);
  EXPECT_FLOAT_EQ(e.attenuationDistance, 0.0f);
  EXPECT_TRUE(scene->warnings.empty() || allWarnings(*scene).find("transmission") == std::string::npos)
      << allWarnings(*scene);
}

TEST(GltfMaterialExtensions, OutOfRangeTransmissionAndVolumeAreClampedWithAWarning) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({
    "KHR_materials_transmission": {"transmissionFactor": 1.5},
    "KHR_materials_volume": {"thicknessFactor": -2.0, "attenuationColor": [1.5, -0.5, 0.5],
                             "attenuationDistance": -1.0}
  })");
  auto scene = loadGltf(writeTriangle(directory, extensions, "glass.gltf"), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_FLOAT_EQ(e.transmissionFactor, 1.0f);
  EXPECT_FLOAT_EQ(e.thicknessFactor, 0.0f);
  EXPECT_FLOAT_EQ(e.attenuationColor.r, 1.0f);
  EXPECT_FLOAT_EQ(e.attenuationColor.g, 0.0f);
  EXPECT_FLOAT_EQ(e.attenuationDistance, 0.0f) << "not above 0: no attenuation";
  const std::string warnings = allWarnings(*scene);
  SALAMANDER_EXPECT_CONTAINS(warnings, "glass.gltf");
  SALAMANDER_EXPECT_CONTAINS(warnings, "material 0 'coated': transmissionFactor 1.5 is out of range [0, 1]; using 1");
  SALAMANDER_EXPECT_CONTAINS(warnings, "thicknessFactor -2 is out of range [0, inf]; using 0");
  SALAMANDER_EXPECT_CONTAINS(warnings, "attenuationColor -0.5 is out of range [0, 1]; using 0");
  SALAMANDER_EXPECT_CONTAINS(warnings, "attenuationDistance -1 is not above 0");
}

TEST(GltfMaterialExtensions, VolumeWithoutTransmissionWarns) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  auto scene = loadGltf(writeTriangle(directory, Json::parse(R"({"KHR_materials_volume": {"thicknessFactor": 1}})")),
                        uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FALSE(scene->materials[0].extensions.any()) << "volume alone changes nothing";
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "KHR_materials_volume without KHR_materials_transmission");
}

TEST(GltfMaterialExtensions, ATransmissionOrThicknessTextureBeyondTheTexturesFails) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  for (const char* text : {R"({"KHR_materials_transmission": {"transmissionTexture": {"index": 3}}})",
                           R"({"KHR_materials_transmission": {}, "KHR_materials_volume": {"thicknessTexture": {"index": 3}}})"}) {
    auto scene = loadGltf(writeTriangle(directory, Json::parse(text), "beyond.gltf"), uncached());
    ASSERT_FALSE(scene.ok()) << text;
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "beyond.gltf");
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "texture 3 does not exist (1 textures)");
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "material 0 'coated'");
  }
}

TEST(GltfMaterialExtensions, AnOverflowingThicknessFails) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_transmission": {}, "KHR_materials_volume": {"thicknessFactor": 1e39}})");
  auto scene = loadGltf(writeTriangle(directory, extensions, "overflow.gltf"), uncached());
  ASSERT_FALSE(scene.ok());
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "material 0 'coated': a factor is not finite");
}

TEST(GltfMaterialExtensions, DispersionIsReadAndANegativeOneClamped) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json good = Json::parse(R"({"KHR_materials_transmission": {}, "KHR_materials_volume": {"thicknessFactor": 1},
                                    "KHR_materials_dispersion": {"dispersion": 0.75}})");
  auto scene = loadGltf(writeTriangle(directory, good), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FLOAT_EQ(scene->materials[0].extensions.dispersion, 0.75f);
  const Json negative = Json::parse(R"({"KHR_materials_transmission": {}, "KHR_materials_dispersion": {"dispersion": -3}})");
  scene = loadGltf(writeTriangle(directory, negative, "prism.gltf"), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FLOAT_EQ(scene->materials[0].extensions.dispersion, 0.0f);
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "prism.gltf");
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "dispersion -3 is out of range [0, inf]; using 0");
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "KHR_materials_dispersion without KHR_materials_volume");
}

// --- KHR_materials_iridescence

TEST(GltfMaterialExtensions, IridescenceIsReadWithItsDefaults) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_iridescence": {"iridescenceFactor": 0.5,
    "iridescenceThicknessTexture": {"index": 0, "texCoord": 1}}})");
  auto scene = loadGltf(writeTriangle(directory, extensions), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_TRUE(e.iridescence);
  EXPECT_TRUE(e.any()) << "iridescence alone sends the material through the forward materials pass";
  EXPECT_FLOAT_EQ(e.iridescenceFactor, 0.5f);
  EXPECT_FLOAT_EQ(e.iridescenceIor, 1.3f);
  EXPECT_FLOAT_EQ(e.iridescenceThicknessMinimum, 100.0f);
  EXPECT_FLOAT_EQ(e.iridescenceThicknessMaximum, 400.0f);
  EXPECT_EQ(e.iridescenceTexture.texture, -1);
  EXPECT_EQ(e.iridescenceThicknessTexture.texture, 0);
  EXPECT_EQ(e.iridescenceThicknessTexture.texCoord, 1);
  // (The texture without an image warns; nothing about the extension may.)
  EXPECT_EQ(allWarnings(*scene).find("'coated'"), std::string::npos) << allWarnings(*scene);
}

TEST(GltfMaterialExtensions, OutOfRangeIridescenceIsClampedWithAWarning) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  const Json extensions = Json::parse(R"({"KHR_materials_iridescence": {"iridescenceFactor": -0.5,
    "iridescenceIor": 0.8, "iridescenceThicknessMinimum": 500, "iridescenceThicknessMaximum": 300}})");
  auto scene = loadGltf(writeTriangle(directory, extensions, "bubble.gltf"), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const MaterialExtensions& e = scene->materials[0].extensions;
  EXPECT_FLOAT_EQ(e.iridescenceFactor, 0.0f);
  EXPECT_FLOAT_EQ(e.iridescenceIor, 1.0f);
  EXPECT_FLOAT_EQ(e.iridescenceThicknessMinimum, 300.0f) << "lowered to the maximum";
  EXPECT_FLOAT_EQ(e.iridescenceThicknessMaximum, 300.0f);
  const std::string warnings = allWarnings(*scene);
  SALAMANDER_EXPECT_CONTAINS(warnings, "bubble.gltf");
  SALAMANDER_EXPECT_CONTAINS(warnings, "material 0 'coated': iridescenceFactor -0.5 is out of range [0, 1]; using 0");
  SALAMANDER_EXPECT_CONTAINS(warnings, "iridescenceIor 0.8 is out of range [1, inf]; using 1");
  SALAMANDER_EXPECT_CONTAINS(
      warnings, "material 0 'coated': iridescenceThicknessMinimum 500 is above iridescenceThicknessMaximum 300; using 300");
  const Json negative = Json::parse(R"({"KHR_materials_iridescence": {"iridescenceThicknessMaximum": -10}})");
  scene = loadGltf(writeTriangle(directory, negative, "film.gltf"), uncached());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FLOAT_EQ(scene->materials[0].extensions.iridescenceThicknessMaximum, 0.0f);
  EXPECT_FLOAT_EQ(scene->materials[0].extensions.iridescenceThicknessMinimum, 0.0f);
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "film.gltf");
  SALAMANDER_EXPECT_CONTAINS(allWarnings(*scene), "iridescenceThicknessMaximum -10 is out of range [0, inf]; using 0");
}

TEST(GltfMaterialExtensions, AnIridescenceTextureBeyondTheTexturesFails) {
  const fs::path directory = test::scratchDirectory("salamander_material_extensions");
  for (const char* text : {R"({"KHR_materials_iridescence": {"iridescenceTexture": {"index": 4}}})",
                           R"({"KHR_materials_iridescence": {"iridescenceThicknessTexture": {"index": 4}}})"}) {
    auto scene = loadGltf(writeTriangle(directory, Json::parse(text), "beyond.gltf"), uncached());
    ASSERT_FALSE(scene.ok()) << text;
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "beyond.gltf");
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "material 0 'coated'");
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, "texture 4 does not exist (1 textures)");
    SALAMANDER_EXPECT_CONTAINS(scene.error().message, std::string(text).find("Thickness") != std::string::npos
                                                          ? "iridescenceThicknessTexture"
                                                          : "iridescenceTexture");
  }
}

// --- KHR_materials_variants

fs::path writeVariants(const fs::path& directory) {
  Json extensions = Json::object();
  const fs::path path = writeTriangle(directory, extensions, "variants.gltf");
  std::ifstream stream(path);
  Json document = Json::parse(stream);
  document["materials"].push_back({{"name", "blue"}});
  document["extensionsUsed"] = {"KHR_materials_variants"};
  document["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "red"}}, {{"name", "blue"}}};
  document["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"] = {
      {{"material", 1}, {"variants", {1}}}};
  test::writeFile(path, document.dump(1));
  return path;
}

TEST(GltfMaterialVariants, TheNamedVariantReplacesTheDefaultMaterial) {
  const fs::path directory = test::scratchDirectory("salamander_material_variants");
  const fs::path path = writeVariants(directory);
  GltfLoadOptions options = uncached();
  auto defaults = loadGltf(path, options);
  ASSERT_TRUE(defaults.ok()) << defaults.error().message;
  EXPECT_EQ(defaults->meshes[0].primitives[0].material, 0);
  options.variant = "blue";
  auto blue = loadGltf(path, options);
  ASSERT_TRUE(blue.ok()) << blue.error().message;
  EXPECT_EQ(blue->meshes[0].primitives[0].material, 1);
  options.variant = "red";  // no mapping for it: the default stays
  auto red = loadGltf(path, options);
  ASSERT_TRUE(red.ok()) << red.error().message;
  EXPECT_EQ(red->meshes[0].primitives[0].material, 0);
}

TEST(GltfMaterialVariants, AnUnknownVariantFailsListingTheFilesVariants) {
  const fs::path directory = test::scratchDirectory("salamander_material_variants");
  GltfLoadOptions options = uncached();
  options.variant = "green";
  auto scene = loadGltf(writeVariants(directory), options);
  ASSERT_FALSE(scene.ok());
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "variants.gltf");
  SALAMANDER_EXPECT_CONTAINS(scene.error().message, "--variant 'green': the file has the variants 'red', 'blue'");
}

}  // namespace
}  // namespace salamander::scene
