// The loader's extension handling on files made here: extensions it does not implement are one warning
// when only used and an error when required (scene/gltf_extensions.h holds the one list); KHR_texture_basisu
// samples the PNG/JPEG fallback with one warning, and without a fallback fails when required or shows the
// checker with a warning naming the extension; every KHR_mesh_quantization attribute type reads as the
// extension defines, under the dequantizing node transform gltfpack writes.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output/image_file.h"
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

// One triangle (positions only) in tri.bin; the document is for the test to extend.
struct Triangle {
  Json document = Json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"uri": "tri.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]
  })");

  fs::path write(const fs::path& directory, const char* name = "tri.gltf") const {
    Bytes bin;
    for (const float value : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) test::append(bin, value);
    test::writeFile(directory / "tri.bin", bin);
    test::writeFile(directory / name, document.dump(1));
    return directory / name;
  }
};

CpuScene expectLoads(const fs::path& path) {
  auto result = loadGltf(path, uncached());
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? std::move(result).value() : CpuScene{};
}

std::string expectError(const fs::path& path) {
  auto result = loadGltf(path, uncached());
  EXPECT_FALSE(result.ok()) << path;
  return result.ok() ? std::string{} : result.error().message;
}

TEST(GltfExtensions, UnimplementedUsedExtensionsAreOneWarning) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  Triangle file;
  file.document["extensionsUsed"] = {"KHR_materials_anisotropy", "KHR_lights_punctual", "KHR_xmp",
                                     "KHR_materials_anisotropy"};
  const CpuScene scene = expectLoads(file.write(directory));
  EXPECT_EQ(scene.triangleCount(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  SALAMANDER_EXPECT_CONTAINS(scene.warnings[0], "tri.gltf");
  SALAMANDER_EXPECT_CONTAINS(scene.warnings[0], "ignored: KHR_materials_anisotropy, KHR_xmp (");
  EXPECT_EQ(scene.warnings[0].find("KHR_lights_punctual"), std::string::npos) << scene.warnings[0];
}

TEST(GltfExtensions, UnimplementedRequiredExtensionsAreAnError) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  Triangle file;
  file.document["extensionsUsed"] = {"KHR_materials_diffuse_transmission", "KHR_texture_transform", "KHR_materials_anisotropy"};
  file.document["extensionsRequired"] = {"KHR_materials_diffuse_transmission", "KHR_texture_transform", "KHR_materials_anisotropy"};
  const std::string message = expectError(file.write(directory));
  SALAMANDER_EXPECT_CONTAINS(message, "tri.gltf");
  SALAMANDER_EXPECT_CONTAINS(message, "requires the extensions KHR_materials_diffuse_transmission, KHR_materials_anisotropy");
  SALAMANDER_EXPECT_CONTAINS(message, "does not implement");
}

// Every extension of the list may be used and required without a word.
TEST(GltfExtensions, EveryImplementedExtensionLoadsSilently) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  Triangle file;
  file.document["extensionsUsed"] = Json::array();
  for (const GltfExtension& extension : kGltfExtensions) {
    file.document["extensionsUsed"].push_back(std::string(extension.name));
  }
  file.document["extensionsRequired"] = file.document["extensionsUsed"];
  const CpuScene scene = expectLoads(file.write(directory));
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  EXPECT_NE(findGltfExtension("EXT_meshopt_compression"), nullptr);
  EXPECT_EQ(findGltfExtension("KHR_materials_anisotropy"), nullptr);
}

// --- KHR_texture_basisu

void writePng(const fs::path& path, std::uint8_t red) {
  const std::vector<std::uint8_t> pixels = {red, 10, 20, 255, red, 10, 20, 255, red, 10, 20, 255, red, 10, 20, 255};
  ASSERT_TRUE(output::writePng(path, 2, 2, pixels).ok());
}

// Textures 0 and 1 each have a KTX2 image (images 2 and 3, files that do not exist: they must not be read)
// and, when `fallbacks`, a PNG `source` (images 0 and 1).
Triangle basisuTriangle(bool fallbacks, bool required) {
  Triangle file;
  file.document["extensionsUsed"] = {"KHR_texture_basisu"};
  if (required) file.document["extensionsRequired"] = {"KHR_texture_basisu"};
  file.document["meshes"][0]["primitives"][0]["material"] = 0;
  file.document["materials"] = Json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                  "metallicRoughnessTexture": {"index": 1}}}])");
  file.document["images"] = Json::parse(R"([{"uri": "first.png"}, {"uri": "second.png"},
                                             {"uri": "missing-first.ktx2", "mimeType": "image/ktx2"},
                                             {"uri": "missing-second.ktx2", "mimeType": "image/ktx2"}])");
  file.document["textures"] = Json::array();
  for (int texture = 0; texture < 2; ++texture) {
    Json entry = {{"extensions", {{"KHR_texture_basisu", {{"source", 2 + texture}}}}}};
    if (fallbacks) entry["source"] = texture;
    file.document["textures"].push_back(entry);
  }
  return file;
}

TEST(GltfExtensions, BasisuTexturesSampleTheirFallbackWithOneWarning) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  writePng(directory / "first.png", 100);
  writePng(directory / "second.png", 200);
  for (const bool required : {false, true}) {
    SCOPED_TRACE(required ? "required" : "used");
    const CpuScene scene = expectLoads(basisuTriangle(true, required).write(directory));
    ASSERT_EQ(scene.warnings.size(), 1u) << scene.warnings.back();
    SALAMANDER_EXPECT_CONTAINS(scene.warnings[0], "tri.gltf: KHR_texture_basisu: 2 textures sample their");
    ASSERT_EQ(scene.textures.size(), 2u);
    EXPECT_EQ(scene.textures[0].image, 0);
    EXPECT_EQ(scene.textures[1].image, 1);
    ASSERT_EQ(scene.images.size(), 4u);
    EXPECT_EQ(scene.images[0].rgba8.at(0), 100);
    EXPECT_EQ(scene.images[1].rgba8.at(0), 200);
    for (const std::size_t ktx2 : {2u, 3u}) {  // not decoded (not even read): a 1x1 white placeholder
      EXPECT_FALSE(scene.images[ktx2].isFallback);
      EXPECT_EQ(scene.images[ktx2].width, 1u);
      EXPECT_EQ(scene.images[ktx2].rgba8, (std::vector<std::uint8_t>{255, 255, 255, 255}));
    }
  }
}

TEST(GltfExtensions, RequiredBasisuWithoutFallbackIsAnError) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  const std::string message = expectError(basisuTriangle(false, true).write(directory));
  SALAMANDER_EXPECT_CONTAINS(message, "tri.gltf");
  SALAMANDER_EXPECT_CONTAINS(message, "requires the extension KHR_texture_basisu");
  SALAMANDER_EXPECT_CONTAINS(message, "texture 0 has only its KTX2 image");
}

// Only used, without a fallback: a file a viewer without the extension cannot show right either. The
// texture samples the checker, with a warning naming the extension: never a silent magenta.
TEST(GltfExtensions, UsedBasisuWithoutFallbackIsACheckerWithAWarning) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  writePng(directory / "first.png", 100);
  writePng(directory / "second.png", 200);
  const CpuScene scene = expectLoads(basisuTriangle(false, false).write(directory));
  EXPECT_EQ(scene.textures.at(0).image, 2);
  EXPECT_EQ(scene.textures.at(1).image, 3);
  ASSERT_EQ(scene.images.size(), 4u);
  EXPECT_TRUE(scene.images[2].isFallback);
  EXPECT_TRUE(scene.images[3].isFallback);
  ASSERT_EQ(scene.warnings.size(), 2u);
  for (const std::string& warning : scene.warnings) {
    SALAMANDER_EXPECT_CONTAINS(warning, "KHR_texture_basisu (KTX2) image cannot be decoded");
    SALAMANDER_EXPECT_CONTAINS(warning, "magenta/black checker");
  }
}

// --- KHR_mesh_quantization: every attribute type it allows.

struct QuantizedAttribute {
  const char* name;
  int componentType;
  bool normalized;
  const char* type;
  std::vector<double> raw;  // the stored integers, 3 elements of `components` each
  int components;
};

int componentSize(int componentType) {
  return componentType == 5120 || componentType == 5121 ? 1 : componentType == 5126 ? 4 : 2;
}

double maximumOf(int componentType) {
  switch (componentType) {
    case 5120: return 127.0;
    case 5121: return 255.0;
    case 5122: return 32767.0;
    case 5123: return 65535.0;
    default: return 1.0;
  }
}

void appendComponent(Bytes& bin, int componentType, double value) {
  switch (componentType) {
    case 5120: test::append(bin, static_cast<std::int8_t>(value)); break;
    case 5121: test::append(bin, static_cast<std::uint8_t>(value)); break;
    case 5122: test::append(bin, static_cast<std::int16_t>(value)); break;
    case 5123: test::append(bin, static_cast<std::uint16_t>(value)); break;
    default: test::append(bin, static_cast<float>(value)); break;
  }
}

// glTF's rules: normalised unsigned c / max, signed max(c / max, -1); others as they are.
float expected(const QuantizedAttribute& attribute, std::size_t index) {
  const double raw = attribute.raw[index];
  if (!attribute.normalized) return static_cast<float>(raw);
  return static_cast<float>(std::max(raw / maximumOf(attribute.componentType), -1.0));
}

TEST(GltfExtensions, EveryMeshQuantizationTypeReadsAsDefined) {
  const fs::path directory = test::scratchDirectory("salamander_extensions");
  const std::vector<double> signedPositions = {-100, 0, 7, 100, -128, 3, 0, 127, -1};
  const std::vector<double> unsignedPositions = {0, 0, 7, 100, 255, 3, 0, 127, 1};
  const std::vector<double> signedShorts = {-1000, 0, 7, 30000, -32768, 3, 0, 32767, -1};
  const std::vector<double> unsignedShorts = {0, 0, 7, 30000, 65535, 3, 0, 32767, 1};
  const std::vector<double> normals8 = {127, 0, 0, 0, -127, 0, 0, 0, 127};
  const std::vector<double> normals16 = {32767, 0, 0, 0, -32767, 0, 0, 0, 32767};
  const std::vector<double> tangents8 = {0, 127, 0, 127, 127, 0, 0, -127, 0, 0, 127, 127};
  const std::vector<double> tangents16 = {0, 32767, 0, 32767, 32767, 0, 0, -32767, 0, 0, 32767, 32767};
  const std::vector<double> uvs8 = {0, 0, 100, 7, 127, 50};
  const std::vector<double> uvs16 = {0, 0, 1000, 7, 32767, 50};
  std::vector<QuantizedAttribute> positions, others;
  for (const bool normalized : {false, true}) {
    positions.push_back({"POSITION", 5120, normalized, "VEC3", signedPositions, 3});
    positions.push_back({"POSITION", 5121, normalized, "VEC3", unsignedPositions, 3});
    positions.push_back({"POSITION", 5122, normalized, "VEC3", signedShorts, 3});
    positions.push_back({"POSITION", 5123, normalized, "VEC3", unsignedShorts, 3});
    others.push_back({"TEXCOORD_0", 5120, normalized, "VEC2", uvs8, 2});
    others.push_back({"TEXCOORD_0", 5121, normalized, "VEC2", uvs8, 2});
    others.push_back({"TEXCOORD_0", 5122, normalized, "VEC2", uvs16, 2});
    others.push_back({"TEXCOORD_0", 5123, normalized, "VEC2", uvs16, 2});
  }
  others.push_back({"NORMAL", 5120, true, "VEC3", normals8, 3});
  others.push_back({"NORMAL", 5122, true, "VEC3", normals16, 3});
  others.push_back({"TANGENT", 5120, true, "VEC4", tangents8, 4});
  others.push_back({"TANGENT", 5122, true, "VEC4", tangents16, 4});

  // Each position type with each other attribute in turn. Without NORMAL the loader makes flat normals and
  // ignores TANGENT (as glTF says), so the others come with a float +Z NORMAL.
  for (const QuantizedAttribute& position : positions) {
    for (const QuantizedAttribute& other : others) {
      SCOPED_TRACE(std::string(position.name) + " " + std::to_string(position.componentType) +
                   (position.normalized ? " normalized, " : ", ") + other.name + " " +
                   std::to_string(other.componentType) + (other.normalized ? " normalized" : ""));
      Json document = Json::parse(R"({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "extensionsUsed": ["KHR_mesh_quantization"], "extensionsRequired": ["KHR_mesh_quantization"],
        "nodes": [{"mesh": 0, "translation": [-0.5, 2.0, 0.25], "scale": [0.01, 0.01, 0.01]}],
        "meshes": [{"primitives": [{"attributes": {}}]}],
        "buffers": [], "bufferViews": [], "accessors": []})");
      Bytes bin;
      const QuantizedAttribute plusZ{"NORMAL", 5126, false, "VEC3", {0, 0, 1, 0, 0, 1, 0, 0, 1}, 3};
      std::vector<const QuantizedAttribute*> attributes = {&position, &other};
      if (std::string(other.name) != "NORMAL") attributes.push_back(&plusZ);
      for (const QuantizedAttribute* attribute : attributes) {
        const int elementSize = attribute->components * componentSize(attribute->componentType);
        const int stride = (elementSize + 3) / 4 * 4;  // vertex attributes are 4-byte aligned
        const std::size_t offset = bin.size();
        for (int element = 0; element < 3; ++element) {
          for (int component = 0; component < attribute->components; ++component) {
            appendComponent(bin, attribute->componentType,
                            attribute->raw[static_cast<std::size_t>(element * attribute->components + component)]);
          }
          while ((bin.size() - offset) % static_cast<std::size_t>(stride) != 0) bin.push_back(0);
        }
        const int index = static_cast<int>(document["accessors"].size());
        document["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}, {"byteStride", stride}});
        Json accessor = {{"bufferView", index}, {"componentType", attribute->componentType}, {"count", 3},
                         {"type", attribute->type}};
        if (attribute->normalized) accessor["normalized"] = true;
        document["accessors"].push_back(accessor);
        document["meshes"][0]["primitives"][0]["attributes"][attribute->name] = index;
      }
      document["buffers"].push_back({{"uri", "quantized.bin"}, {"byteLength", bin.size()}});
      test::writeFile(directory / "quantized.bin", bin);
      test::writeFile(directory / "quantized.gltf", document.dump(1));

      const CpuScene scene = expectLoads(directory / "quantized.gltf");
      ASSERT_EQ(scene.vertices.size(), 3u);
      ASSERT_EQ(scene.instances.size(), 1u);
      const glm::mat4& world = scene.instances[0].world;
      for (std::size_t vertex = 0; vertex < 3; ++vertex) {
        const Vertex& loaded = scene.vertices[vertex];
        glm::vec3 expectedPosition;
        for (int axis = 0; axis < 3; ++axis) {
          expectedPosition[axis] = expected(position, vertex * 3 + static_cast<std::size_t>(axis));
          EXPECT_EQ(loaded.position[axis], expectedPosition[axis]) << "vertex " << vertex;
        }
        // The dequantizing node transform.
        const glm::vec3 placed = glm::vec3(world * glm::vec4(loaded.position, 1.0f));
        const glm::vec3 wanted = expectedPosition * 0.01f + glm::vec3(-0.5f, 2.0f, 0.25f);
        for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(placed[axis], wanted[axis], 1e-5f);
        const std::size_t first = vertex * static_cast<std::size_t>(other.components);
        const std::string name = other.name;
        if (name == "NORMAL") {
          for (int axis = 0; axis < 3; ++axis) {
            EXPECT_EQ(loaded.normal[axis], expected(other, first + static_cast<std::size_t>(axis)));
          }
        } else if (name == "TANGENT") {
          for (int axis = 0; axis < 4; ++axis) {
            EXPECT_EQ(loaded.tangent[axis], expected(other, first + static_cast<std::size_t>(axis)));
          }
        } else {
          EXPECT_EQ(loaded.uv0x, expected(other, first));
          EXPECT_EQ(loaded.uv0y, expected(other, first + 1));
        }
      }
    }
  }
}

}  // namespace
}  // namespace salamander::scene
