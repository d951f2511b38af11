// The glTF loader against generated files: every malformed input is an Error naming the file and the problem
// (never a crash or a hang); broken textures load with a checker and one warning. Also the accessor features
// (interleaving, sparse, normalised integers, strips) on tiny hand-made files, where the expected values are
// known exactly.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_gltf"); }

void writeBytes(const fs::path& path, const void* data, std::size_t size) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}
void writeBytes(const fs::path& path, const std::string& bytes) { writeBytes(path, bytes.data(), bytes.size()); }
void writeBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  writeBytes(path, bytes.data(), bytes.size());
}

// A string literal's bytes, embedded NULs included, without the terminator.
template <std::size_t N>
std::string literalBytes(const char (&text)[N]) {
  return std::string(text, N - 1);
}

template <typename T>
void put(std::vector<std::uint8_t>& bytes, std::size_t offset, T value) {
  if (bytes.size() < offset + sizeof(T)) bytes.resize(offset + sizeof(T));
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

// One triangle: positions (3 x VEC3 float) at 0, u16 indices at 36, 2 bytes of padding: 44 bytes.
struct TriangleFile {
  Json document;
  std::vector<std::uint8_t> bin;

  TriangleFile() {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    for (int index = 0; index < 9; ++index) put(bin, static_cast<std::size_t>(index) * 4, positions[index]);
    const std::uint16_t indices[3] = {0, 1, 2};
    for (int index = 0; index < 3; ++index) put(bin, 36 + static_cast<std::size_t>(index) * 2, indices[index]);
    put<std::uint16_t>(bin, 42, 0);
    document = Json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"uri": "tri.bin", "byteLength": 44}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]},
                    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
    })");
  }

  // Writes tri.gltf + tri.bin into `directory`; returns the .gltf path.
  fs::path write(const fs::path& directory, const std::string& name = "tri.gltf") const {
    writeBytes(directory / "tri.bin", bin);
    writeBytes(directory / name, document.dump(2));
    return directory / name;
  }

  // The same as a .glb with the buffer in its BIN chunk.
  std::vector<std::uint8_t> glb() const {
    Json embedded = document;
    embedded["buffers"][0].erase("uri");
    std::string json = embedded.dump();
    while (json.size() % 4 != 0) json.push_back(' ');
    std::vector<std::uint8_t> chunk = bin;
    while (chunk.size() % 4 != 0) chunk.push_back(0);
    std::vector<std::uint8_t> out;
    const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + chunk.size());
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    put<std::uint32_t>(out, 4, 2);
    put<std::uint32_t>(out, 8, total);
    put<std::uint32_t>(out, 12, static_cast<std::uint32_t>(json.size()));
    put<std::uint32_t>(out, 16, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    const std::size_t binHeader = out.size();
    put<std::uint32_t>(out, binHeader, static_cast<std::uint32_t>(chunk.size()));
    put<std::uint32_t>(out, binHeader + 4, 0x004E4942);
    out.insert(out.end(), chunk.begin(), chunk.end());
    return out;
  }
};

// Loads and expects failure; returns the message.
std::string expectError(const fs::path& path) {
  auto result = loadGltf(path);
  EXPECT_FALSE(result.ok()) << path;
  return result.ok() ? std::string{} : result.error().message;
}

CpuScene expectLoads(const fs::path& path) {
  auto result = loadGltf(path);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? std::move(result).value() : CpuScene{};
}

TEST(GltfBadInput, TheBaseFileLoads) {
  const fs::path directory = scratchDirectory();
  const CpuScene scene = expectLoads(TriangleFile().write(directory));
  EXPECT_EQ(scene.triangleCount(), 1u);
  EXPECT_TRUE(scene.warnings.empty());
  writeBytes(directory / "tri.glb", TriangleFile().glb());
  EXPECT_EQ(expectLoads(directory / "tri.glb").triangleCount(), 1u);
}

TEST(GltfBadInput, MissingFile) {
  const std::string message = expectError(scratchDirectory() / "absent.gltf");
  EXPECT_CONTAINS(message, "absent.gltf");
  EXPECT_CONTAINS(message, "not found");
}

TEST(GltfBadInput, EmptyFile) {
  const fs::path path = scratchDirectory() / "empty.gltf";
  writeBytes(path, std::string{});
  const std::string message = expectError(path);
  EXPECT_CONTAINS(message, "empty.gltf");
  EXPECT_CONTAINS(message, "empty file");
}

TEST(GltfBadInput, MalformedJson) {
  const fs::path path = scratchDirectory() / "broken.gltf";
  writeBytes(path, std::string(R"({"asset": {"version": "2.0"}, "nodes": [)"));
  const std::string message = expectError(path);
  EXPECT_CONTAINS(message, "broken.gltf");
  EXPECT_CONTAINS(message, "tinygltf");
}

TEST(GltfBadInput, NotGltfAtAll) {
  const fs::path path = scratchDirectory() / "picture.gltf";
  writeBytes(path, literalBytes("\x89PNG\r\n\x1a\n not json at all"));
  EXPECT_CONTAINS(expectError(path), "picture.gltf");
}

TEST(GltfBadInput, WrongGlbMagic) {
  const fs::path path = scratchDirectory() / "magic.glb";
  std::vector<std::uint8_t> glb = TriangleFile().glb();
  glb[3] = 'X';
  writeBytes(path, glb);
  const std::string message = expectError(path);
  EXPECT_CONTAINS(message, "magic.glb");
  EXPECT_CONTAINS(message, "magic");
}

TEST(GltfBadInput, TruncatedGlb) {
  const fs::path directory = scratchDirectory();
  std::vector<std::uint8_t> glb = TriangleFile().glb();
  for (const std::size_t keep : {glb.size() - 8, glb.size() / 2, std::size_t{19}}) {
    std::vector<std::uint8_t> truncated(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(keep));
    writeBytes(directory / "cut.glb", truncated);
    SCOPED_TRACE(keep);
    EXPECT_CONTAINS(expectError(directory / "cut.glb"), "cut.glb");
  }
}

TEST(GltfBadInput, TruncatedBin) {
  const fs::path directory = scratchDirectory();
  TriangleFile file;
  file.bin.resize(30);
  const std::string message = expectError(file.write(directory));
  EXPECT_CONTAINS(message, "tri.gltf");
  EXPECT_CONTAINS(message, "tri.bin");
}

TEST(GltfBadInput, MissingBin) {
  const fs::path directory = scratchDirectory();
  const fs::path path = TriangleFile().write(directory);
  fs::remove(directory / "tri.bin");
  EXPECT_CONTAINS(expectError(path), "tri.bin");
}

TEST(GltfBadInput, AccessorOutsideItsBufferView) {
  TriangleFile file;
  file.document["accessors"][0]["count"] = 4;  // 48 bytes from a 36-byte view
  const std::string message = expectError(file.write(scratchDirectory()));
  EXPECT_CONTAINS(message, "tri.gltf");
  EXPECT_CONTAINS(message, "mesh 0 'tri' primitive 0 POSITION (accessor 0)");
  EXPECT_CONTAINS(message, "bufferView 0");

  TriangleFile offset;
  offset.document["accessors"][1]["byteOffset"] = 2;  // 6 index bytes from offset 2 of a 6-byte view
  EXPECT_CONTAINS(expectError(offset.write(scratchDirectory())), "accessor 1");
}

TEST(GltfBadInput, BufferViewOutsideItsBuffer) {
  TriangleFile file;
  file.document["bufferViews"][1]["byteOffset"] = 40;  // [40, 46) of a 44-byte buffer
  const std::string message = expectError(file.write(scratchDirectory()));
  EXPECT_CONTAINS(message, "bufferView 1");
  EXPECT_CONTAINS(message, "buffer 0 of 44 bytes");
}

TEST(GltfBadInput, HugeLengths) {
  const fs::path directory = scratchDirectory();
  {
    TriangleFile file;  // a 2^31-byte buffer backed by a 44-byte file
    file.document["buffers"][0]["byteLength"] = std::uint64_t{1} << 31;
    EXPECT_CONTAINS(expectError(file.write(directory)), "tri.bin");
  }
  {
    TriangleFile file;  // the same inside a .glb
    file.document["buffers"][0]["byteLength"] = std::uint64_t{1} << 31;
    writeBytes(directory / "huge.glb", file.glb());
    EXPECT_CONTAINS(expectError(directory / "huge.glb"), "huge.glb");
  }
  {
    TriangleFile file;  // a bufferView far beyond its buffer, and one whose end overflows 64 bits
    file.document["bufferViews"][0]["byteLength"] = std::uint64_t{1} << 31;
    EXPECT_CONTAINS(expectError(file.write(directory)), "bufferView 0");
    file.document["bufferViews"][0]["byteLength"] = 36;
    file.document["bufferViews"][0]["byteOffset"] = std::numeric_limits<std::uint64_t>::max() - 8;
    EXPECT_CONTAINS(expectError(file.write(directory)), "bufferView 0");
  }
  {
    TriangleFile file;  // an accessor count whose byte size overflows 32 bits
    file.document["accessors"][0]["count"] = std::uint64_t{1} << 40;
    EXPECT_CONTAINS(expectError(file.write(directory)), "accessor 0");
  }
}

TEST(GltfBadInput, NegativeOffsets) {
  const fs::path directory = scratchDirectory();
  TriangleFile view;
  view.document["bufferViews"][0]["byteOffset"] = -4;
  std::string message = expectError(view.write(directory));
  EXPECT_CONTAINS(message, "bufferView 0");
  EXPECT_CONTAINS(message, "non-negative");

  TriangleFile accessor;
  accessor.document["accessors"][0]["byteOffset"] = -12;
  message = expectError(accessor.write(directory));
  EXPECT_CONTAINS(message, "accessor 0");
  EXPECT_CONTAINS(message, "-12");
}

TEST(GltfBadInput, IndexBeyondVertexCount) {
  TriangleFile file;
  put<std::uint16_t>(file.bin, 40, 7);
  const std::string message = expectError(file.write(scratchDirectory()));
  EXPECT_CONTAINS(message, "mesh 0 'tri'");
  EXPECT_CONTAINS(message, "index 7");
}

TEST(GltfBadInput, NanPosition) {
  TriangleFile file;
  put(file.bin, 16, std::numeric_limits<float>::quiet_NaN());
  std::string message = expectError(file.write(scratchDirectory()));
  EXPECT_CONTAINS(message, "mesh 0 'tri'");
  EXPECT_CONTAINS(message, "POSITION");
  put(file.bin, 16, std::numeric_limits<float>::infinity());
  EXPECT_CONTAINS(expectError(file.write(scratchDirectory())), "not finite");
}

Json withLight(Json light) {
  TriangleFile file;
  file.document["extensionsUsed"] = {"KHR_lights_punctual"};
  file.document["extensions"]["KHR_lights_punctual"]["lights"] = Json::array({light});
  file.document["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  file.document["scenes"][0]["nodes"].push_back(1);
  return file.document;
}

TEST(GltfBadInput, NonFiniteLight) {
  // JSON has no NaN literal; a double beyond float range becomes +inf once converted.
  const fs::path directory = scratchDirectory();
  TriangleFile file;
  file.document = withLight({{"name", "lamp"}, {"type", "point"}, {"intensity", 1e300}});
  std::string message = expectError(file.write(directory));
  EXPECT_CONTAINS(message, "light 0 'lamp'");
  EXPECT_CONTAINS(message, "intensity");
  file.document = withLight({{"name", "lamp"}, {"type", "spot"}, {"color", {1, -1e300, 1}}, {"spot", Json::object()}});
  EXPECT_CONTAINS(expectError(file.write(directory)), "light 0 'lamp'");
}

TEST(GltfBadInput, CyclicOrSharedNodes) {
  const fs::path directory = scratchDirectory();
  TriangleFile cycle;
  cycle.document["nodes"] = Json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [2]}, {"children": [1]}])");
  std::string message = expectError(cycle.write(directory));
  EXPECT_CONTAINS(message, "node 1");
  EXPECT_CONTAINS(message, "two parents");

  TriangleFile loop;  // no node outside the loop: no root at all
  loop.document["nodes"] = Json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
  EXPECT_CONTAINS(expectError(loop.write(directory)), "cyclic");

  TriangleFile self;
  self.document["nodes"] = Json::parse(R"([{"mesh": 0, "children": [0]}])");
  EXPECT_CONTAINS(expectError(self.write(directory)), "cyclic");

  TriangleFile outOfRange;
  outOfRange.document["nodes"][0]["children"] = {5};
  EXPECT_CONTAINS(expectError(outOfRange.write(directory)), "child 5");
}

TEST(GltfBadInput, UnsupportedRequiredExtension) {
  const fs::path directory = scratchDirectory();
  TriangleFile file;
  file.document["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
  file.document["extensionsRequired"] = {"KHR_materials_pbrSpecularGlossiness"};
  const std::string message = expectError(file.write(directory));
  EXPECT_CONTAINS(message, "tri.gltf");
  EXPECT_CONTAINS(message, "KHR_materials_pbrSpecularGlossiness");

  file.document["extensionsUsed"] = {"KHR_texture_transform", "KHR_mesh_quantization"};
  file.document["extensionsRequired"] = {"KHR_texture_transform", "KHR_mesh_quantization"};
  expectLoads(file.write(directory));
}

// The triangle with a base-colour texture whose image is `image`.
TriangleFile texturedTriangle(const Json& image) {
  TriangleFile file;
  file.document["materials"] = Json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])");
  file.document["textures"] = Json::parse(R"([{"source": 0}])");
  file.document["images"] = Json::array({image});
  file.document["meshes"][0]["primitives"][0]["material"] = 0;
  return file;
}

void expectSingleFallback(const CpuScene& scene, const std::string& named) {
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_TRUE(scene.images[0].isFallback);
  EXPECT_EQ(scene.images[0].width, 8u);
  EXPECT_EQ(scene.images[0].height, 8u);
  ASSERT_EQ(scene.images[0].rgba8.size(), 8u * 8u * 4u);
  EXPECT_EQ(scene.images[0].rgba8[0], 255);  // magenta first texel
  EXPECT_EQ(scene.images[0].rgba8[4], 0);    // black second
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_CONTAINS(scene.warnings[0], named);
  EXPECT_EQ(scene.materials.at(0).baseColor.texture, 0);
}

TEST(GltfBadInput, MissingTextureImageFallsBack) {
  const fs::path directory = scratchDirectory();
  const CpuScene scene = expectLoads(texturedTriangle({{"uri", "missing.png"}}).write(directory));
  expectSingleFallback(scene, "missing.png");
  EXPECT_CONTAINS(scene.warnings[0], "not found");
}

TEST(GltfBadInput, GarbageImagesFallBack) {
  const fs::path directory = scratchDirectory();
  writeBytes(directory / "garbage.png", literalBytes("\x89PNG\r\n\x1a\n this is not really a PNG"));
  expectSingleFallback(expectLoads(texturedTriangle({{"uri", "garbage.png"}}).write(directory)), "garbage.png");

  writeBytes(directory / "empty.png", std::string{});
  expectSingleFallback(expectLoads(texturedTriangle({{"uri", "empty.png"}}).write(directory)), "empty.png");

  // Data URIs tinygltf cannot decode itself (WebP, bad base64) must not fail the load either.
  expectSingleFallback(
      expectLoads(texturedTriangle({{"uri", "data:image/webp;base64,UklGRgAAAABXRUJQ"}}).write(directory)),
      "data URI");
  expectSingleFallback(expectLoads(texturedTriangle({{"uri", "data:image/png;base64,@@@"}}).write(directory)),
                       "invalid base64");
}

TEST(GltfBadInput, ZeroTriangleSceneLoadsWithWarning) {
  const fs::path directory = scratchDirectory();
  TriangleFile file;
  file.document["nodes"] = Json::parse(R"([{"name": "empty"}])");
  const CpuScene scene = expectLoads(file.write(directory));
  EXPECT_TRUE(scene.instances.empty());
  EXPECT_EQ(scene.triangleCount(), 0u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_CONTAINS(scene.warnings[0], "no triangles");
}

TEST(GltfBadInput, NonUtf8Paths) {
  const fs::path directory = scratchDirectory();
  const fs::path absent = directory / std::string("caf\xE9-\xFF.gltf");
  const std::string message = expectError(absent);
  EXPECT_CONTAINS(message, "caf\\xE9-\\xFF.gltf");  // escaped, so the message stays valid UTF-8

  const fs::path odd = directory / std::string("d\xE9j\xE0");
  fs::create_directories(odd);
  EXPECT_EQ(expectLoads(TriangleFile().write(odd, std::string("tri\xFE.gltf"))).triangleCount(), 1u);
}

TEST(GltfBadInput, MalformedDraco) {
  TriangleFile file;
  file.document["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  file.document["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  file.document["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"] =
      Json::parse(R"({"bufferView": 0, "attributes": {"POSITION": 0}})");
  std::string message = expectError(file.write(scratchDirectory()));
  EXPECT_CONTAINS(message, "mesh 0 'tri' primitive 0 KHR_draco_mesh_compression");

  file.document["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 9;
  EXPECT_CONTAINS(expectError(file.write(scratchDirectory())), "bufferView 9");
}

TEST(GltfBadInput, OtherOutOfRangeIndices) {
  const fs::path directory = scratchDirectory();
  TriangleFile material;
  material.document["meshes"][0]["primitives"][0]["material"] = 3;
  EXPECT_CONTAINS(expectError(material.write(directory)), "material 3");

  TriangleFile mesh;
  mesh.document["nodes"][0]["mesh"] = 2;
  EXPECT_CONTAINS(expectError(mesh.write(directory)), "mesh 2");

  TriangleFile texture = texturedTriangle({{"uri", "missing.png"}});
  texture.document["textures"][0]["source"] = 4;
  EXPECT_CONTAINS(expectError(texture.write(directory)), "image 4");

  TriangleFile scene;
  scene.document["scenes"][0]["nodes"] = {7};
  EXPECT_CONTAINS(expectError(scene.write(directory)), "node 7");

  TriangleFile attribute;
  attribute.document["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 9;
  EXPECT_CONTAINS(expectError(attribute.write(directory)), "NORMAL (accessor 9)");

  TriangleFile noPosition;
  noPosition.document["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
  EXPECT_CONTAINS(expectError(noPosition.write(directory)), "no POSITION");
}

// --- accessor features, on files whose decoded values are known exactly

TEST(GltfAccessors, InterleavedNormalizedAndSparse) {
  // 3 vertices interleaved: position (3 floats) + uv (2 normalised u16) + pad = stride 20.
  TriangleFile file;
  std::vector<std::uint8_t> bin;
  const float positions[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const std::uint16_t uvs[3][2] = {{0, 0}, {65535, 0}, {0, 32768}};
  for (int vertex = 0; vertex < 3; ++vertex) {
    for (int axis = 0; axis < 3; ++axis) put(bin, vertex * 20 + axis * 4, positions[vertex][axis]);
    put(bin, vertex * 20 + 12, uvs[vertex][0]);
    put(bin, vertex * 20 + 14, uvs[vertex][1]);
    put<std::uint32_t>(bin, vertex * 20 + 16, 0);
  }
  // Sparse substitution for POSITION: vertex 2 becomes (0, 0, 5).
  put<std::uint32_t>(bin, 60, 2);
  put(bin, 64, 0.0f);
  put(bin, 68, 0.0f);
  put(bin, 72, 5.0f);
  file.bin = bin;
  file.document["buffers"][0]["byteLength"] = bin.size();
  file.document["bufferViews"] = Json::parse(R"([{"buffer": 0, "byteOffset": 0, "byteLength": 60, "byteStride": 20},
                                                 {"buffer": 0, "byteOffset": 60, "byteLength": 16}])");
  file.document["accessors"] = Json::parse(R"([
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5125},
                "values": {"bufferView": 1, "byteOffset": 4}}},
    {"bufferView": 0, "byteOffset": 12, "componentType": 5123, "normalized": true, "count": 3, "type": "VEC2"}])");
  file.document["meshes"][0]["primitives"][0] = Json::parse(R"({"attributes": {"POSITION": 0, "TEXCOORD_0": 1}})");
  const CpuScene scene = expectLoads(file.write(scratchDirectory()));
  ASSERT_EQ(scene.primitiveCount(), 1u);
  // No NORMAL: unwelded (3 vertices anyway) with a flat normal; no TANGENT and no normal map: zero tangent.
  ASSERT_EQ(scene.vertices.size(), 3u);
  EXPECT_EQ(scene.vertices[1].position, glm::vec3(2, 0, 0));
  EXPECT_EQ(scene.vertices[2].position, glm::vec3(0, 0, 5));
  EXPECT_FLOAT_EQ(scene.vertices[1].uv0x, 1.0f);
  EXPECT_NEAR(scene.vertices[2].uv0y, 32768.0f / 65535.0f, 1e-6f);
  EXPECT_EQ(scene.vertices[0].tangent, glm::vec4(0.0f));
  EXPECT_EQ(scene.vertices[0].color, glm::vec4(1.0f));
  EXPECT_NEAR(std::abs(glm::dot(scene.vertices[0].normal, glm::vec3(0, -1, 0))), 1.0f, 1e-5f);

  // A sparse index beyond the accessor count is an error.
  put<std::uint32_t>(file.bin, 60, 3);
  EXPECT_CONTAINS(expectError(file.write(scratchDirectory())), "sparse index 3");
}

TEST(GltfAccessors, StripsFansAndNonIndexed) {
  const fs::path directory = scratchDirectory();
  TriangleFile file;  // 4 vertices of a quad, no indices
  std::vector<std::uint8_t> bin;
  const float positions[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  for (int index = 0; index < 12; ++index) put(bin, static_cast<std::size_t>(index) * 4, positions[index]);
  file.bin = bin;
  file.document["buffers"][0]["byteLength"] = bin.size();
  file.document["bufferViews"] = Json::parse(R"([{"buffer": 0, "byteLength": 48}])");
  file.document["accessors"] = Json::parse(R"([{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}])");
  for (const int mode : {5, 6}) {
    file.document["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}}}, {"mode", mode}};
    const CpuScene scene = expectLoads(file.write(directory));
    EXPECT_EQ(scene.triangleCount(), 2u) << "mode " << mode;
  }
  file.document["meshes"][0]["primitives"][0] = {{"attributes", {{"POSITION", 0}}}, {"mode", 1}};
  const CpuScene lines = expectLoads(file.write(directory));
  EXPECT_EQ(lines.primitiveCount(), 0u);
  ASSERT_EQ(lines.warnings.size(), 2u);  // the skipped primitive, and the empty scene
  EXPECT_CONTAINS(lines.warnings[0], "LINES");
}

TEST(GltfNodes, TransformsLightsCamerasAndMirroring) {
  TriangleFile file;
  file.document = withLight({{"name", "sun"}, {"type", "directional"}, {"intensity", 3.0}, {"color", {1, 0.5, 0.25}}});
  // Node 1 (the light): translated and turned 90 degrees about +Y, so -Z becomes -X.
  const float half = std::sqrt(0.5f);
  file.document["nodes"][1]["translation"] = {1, 2, 3};
  file.document["nodes"][1]["rotation"] = {0, half, 0, half};
  file.document["nodes"][1]["camera"] = 0;
  file.document["nodes"][1]["name"] = "eye";
  file.document["cameras"] = Json::parse(R"([{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}])");
  // Node 0 (the mesh): mirrored, with a child sharing the same mesh.
  file.document["nodes"][0]["scale"] = {-1, 1, 1};
  file.document["nodes"][0]["children"] = {2};
  file.document["nodes"].push_back({{"mesh", 0}, {"translation", {10, 0, 0}}});
  const CpuScene scene = expectLoads(file.write(scratchDirectory()));

  ASSERT_EQ(scene.lights.size(), 1u);
  const Light& light = scene.lights[0];
  EXPECT_EQ(light.type, LightType::Directional);
  EXPECT_FLOAT_EQ(light.intensity, 3.0f);
  EXPECT_EQ(light.color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_NEAR(glm::distance(light.position, glm::vec3(1, 2, 3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(light.direction, glm::vec3(-1, 0, 0)), 0.0f, 1e-5f);
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_FLOAT_EQ(scene.cameras[0].yfov, 0.5f);
  EXPECT_EQ(scene.cameras[0].name, "eye");  // the camera has no name of its own
  EXPECT_NEAR(scene.cameras[0].world[3].x, 1.0f, 1e-6f);
  EXPECT_EQ(scene.nodes[1].light, 0);
  EXPECT_EQ(scene.nodes[1].camera, 0);

  ASSERT_EQ(scene.instances.size(), 2u);
  EXPECT_TRUE(scene.instances[0].mirrored);
  EXPECT_TRUE(scene.instances[1].mirrored);  // inherits the parent's negative scale
  EXPECT_EQ(scene.instances[0].mesh, scene.instances[1].mesh);
  // The child's world translation is the parent's mirror of (10, 0, 0).
  EXPECT_NEAR(scene.instances[1].world[3].x, -10.0f, 1e-5f);
  EXPECT_EQ(scene.triangleCount(), 2u);
  EXPECT_NEAR(scene.bounds.minimum.x, -11.0f, 1e-5f);
  EXPECT_NEAR(scene.bounds.maximum.x, 0.0f, 1e-5f);
}

TEST(GltfMaterials, FactorsTransformsAndSamplers) {
  TriangleFile file = texturedTriangle({{"uri", "missing.png"}});
  file.document["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
  file.document["samplers"] =
      Json::parse(R"([{"magFilter": 9728, "minFilter": 9729, "wrapS": 33071, "wrapT": 33648}])");
  file.document["textures"][0]["sampler"] = 0;
  file.document["materials"][0] = Json::parse(R"({
    "name": "shiny",
    "pbrMetallicRoughness": {
      "baseColorFactor": [0.5, 0.25, 1, 0.75], "metallicFactor": 0.2, "roughnessFactor": 0.3,
      "baseColorTexture": {"index": 0, "texCoord": 1},
      "metallicRoughnessTexture": {"index": 0, "extensions": {"KHR_texture_transform":
          {"offset": [0.5, 0.25], "scale": [2, 3], "rotation": 1.5707963, "texCoord": 1}}}},
    "normalTexture": {"index": 0, "scale": 0.6},
    "occlusionTexture": {"index": 0, "strength": 0.4},
    "emissiveTexture": {"index": 0},
    "emissiveFactor": [1, 0.5, 0],
    "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}},
    "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true})");
  const CpuScene scene = expectLoads(file.write(scratchDirectory()));
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& material = scene.materials[0];
  EXPECT_EQ(material.name, "shiny");
  EXPECT_EQ(material.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_FLOAT_EQ(material.metallicFactor, 0.2f);
  EXPECT_FLOAT_EQ(material.roughnessFactor, 0.3f);
  EXPECT_EQ(material.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.0f));
  EXPECT_FLOAT_EQ(material.emissiveStrength, 4.0f);
  EXPECT_FLOAT_EQ(material.normalScale, 0.6f);
  EXPECT_FLOAT_EQ(material.occlusionStrength, 0.4f);
  EXPECT_EQ(material.alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(material.alphaCutoff, 0.3f);
  EXPECT_TRUE(material.doubleSided);
  EXPECT_EQ(material.baseColor.texCoord, 1);
  EXPECT_EQ(material.normal.texture, 0);
  EXPECT_EQ(material.metallicRoughness.texCoord, 1);  // the transform's override
  EXPECT_EQ(material.metallicRoughness.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(material.metallicRoughness.transform.scale, glm::vec2(2.0f, 3.0f));
  // Rotation by pi/2 turns u into -v (counter-clockwise in u-right, v-down UV space), then scale and offset.
  const glm::vec3 uv = material.metallicRoughness.transform.matrix() * glm::vec3(1.0f, 0.0f, 1.0f);
  EXPECT_NEAR(uv.x, 0.5f, 1e-5f);
  EXPECT_NEAR(uv.y, 0.25f - 2.0f, 1e-5f);
  const glm::vec3 identity = material.baseColor.transform.matrix() * glm::vec3(0.3f, 0.7f, 1.0f);
  EXPECT_NEAR(glm::distance(identity, glm::vec3(0.3f, 0.7f, 1.0f)), 0.0f, 1e-6f);

  ASSERT_EQ(scene.samplers.size(), 1u);
  const Sampler& sampler = scene.samplers[0];
  EXPECT_EQ(sampler.magFilter, Filter::Nearest);
  EXPECT_EQ(sampler.minFilter, Filter::Linear);
  EXPECT_FALSE(sampler.useMipmaps);
  EXPECT_EQ(sampler.wrapS, Wrap::ClampToEdge);
  EXPECT_EQ(sampler.wrapT, Wrap::MirroredRepeat);
  EXPECT_EQ(scene.textures.at(0).sampler, 0);
}

TEST(GltfMaterials, PrimitiveWithoutMaterialUsesTheDefault) {
  const CpuScene scene = expectLoads(TriangleFile().write(scratchDirectory()));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].primitives.at(0).material, -1);
  EXPECT_TRUE(scene.materials.empty());
}

}  // namespace
}  // namespace salamander::scene
