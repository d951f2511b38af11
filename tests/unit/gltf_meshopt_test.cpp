// EXT_meshopt_compression on files made here with meshoptimizer's own encoder: every mode (ATTRIBUTES,
// TRIANGLES, INDICES) and filter (NONE, OCTAHEDRAL, QUATERNION, EXPONENTIAL) loads to exactly the scene of
// the same file stored uncompressed, and to the encoded values within the filters' precision; the
// fallback buffer is never needed (.glb and .gltf, flagged or not); malformed extension objects, corrupted
// and truncated streams and files that would decode to far more than they hold are errors naming the file
// and the bufferView, never a crash (this suite also runs under ASan+UBSan, see the Makefile).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "scene/gltf_loader.h"
#include "support/gltf_files.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test::Bytes;

constexpr std::uint32_t kVertices = 37;  // not a multiple of 16: the codec's last group is partial

// One bufferView: `plain` is what it holds once decoded (what the uncompressed file stores), `compressed`
// the meshopt bitstream.
struct View {
  Bytes plain;
  Bytes compressed;
  std::uint32_t stride = 0;
  std::uint32_t count = 0;
  std::string mode;
  std::string filter;
};

template <typename T>
Bytes bytesOf(const std::vector<T>& values) {
  Bytes bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

// `encoded`: the elements as the filter's encoder wrote them (or the plain data for NONE).
View attributeView(const Bytes& encoded, std::uint32_t stride, const char* filter) {
  View view;
  view.stride = stride;
  view.count = static_cast<std::uint32_t>(encoded.size() / stride);
  view.mode = "ATTRIBUTES";
  view.filter = filter;
  view.compressed.resize(meshopt_encodeVertexBufferBound(view.count, stride));
  view.compressed.resize(
      meshopt_encodeVertexBuffer(view.compressed.data(), view.compressed.size(), encoded.data(), view.count, stride));
  view.plain = encoded;
  const std::string name = filter;
  if (name == "OCTAHEDRAL") meshopt_decodeFilterOct(view.plain.data(), view.count, stride);
  if (name == "QUATERNION") meshopt_decodeFilterQuat(view.plain.data(), view.count, stride);
  if (name == "EXPONENTIAL") meshopt_decodeFilterExp(view.plain.data(), view.count, stride);
  return view;
}

// Triangle lists use TRIANGLES (whose encoder may rotate a triangle's corners: `plain` is the decoded
// list), other index data INDICES.
View indexView(const std::vector<std::uint32_t>& indices, std::uint32_t stride, bool triangles) {
  View view;
  view.stride = stride;
  view.count = static_cast<std::uint32_t>(indices.size());
  view.mode = triangles ? "TRIANGLES" : "INDICES";
  view.filter = "NONE";
  if (triangles) {
    view.compressed.resize(meshopt_encodeIndexBufferBound(indices.size(), kVertices));
    view.compressed.resize(
        meshopt_encodeIndexBuffer(view.compressed.data(), view.compressed.size(), indices.data(), indices.size()));
  } else {
    view.compressed.resize(meshopt_encodeIndexSequenceBound(indices.size(), kVertices));
    view.compressed.resize(
        meshopt_encodeIndexSequence(view.compressed.data(), view.compressed.size(), indices.data(), indices.size()));
  }
  view.plain.resize(std::size_t{view.count} * stride);
  const int code = triangles ? meshopt_decodeIndexBuffer(view.plain.data(), view.count, stride, view.compressed.data(),
                                                         view.compressed.size())
                             : meshopt_decodeIndexSequence(view.plain.data(), view.count, stride,
                                                           view.compressed.data(), view.compressed.size());
  EXPECT_EQ(code, 0);
  return view;
}

// A zigzag strip of kVertices vertices: primitive 0 draws it as a TRIANGLES list with every attribute,
// primitive 1 as a TRIANGLE_STRIP with positions and normals.
struct MeshoptModel {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents, quaternions;
  std::vector<std::array<std::uint8_t, 4>> colors;
  std::vector<std::uint32_t> triangles, strip;
  std::vector<View> views;  // positions, normals, tangents, quaternions (the UVs), colours, triangles, strip
  enum { kPositions, kNormals, kTangents, kQuaternions, kColors, kTriangles, kStrip };

  MeshoptModel() {
    for (std::uint32_t vertex = 0; vertex < kVertices; ++vertex) {
      const float t = static_cast<float>(vertex);
      positions.emplace_back(0.5f * static_cast<float>(vertex / 2), 0.7f * static_cast<float>(vertex % 2),
                             0.1f * std::sin(t));
      normals.push_back(glm::normalize(glm::vec3(std::sin(t), std::cos(0.7f * t), 1.5f - 0.1f * t)));
      const glm::vec3 tangent = glm::normalize(glm::cross(normals.back(), glm::vec3(0.0f, 1.0f, 0.2f)));
      tangents.emplace_back(tangent, vertex % 3 == 0 ? -1.0f : 1.0f);
      quaternions.push_back(glm::normalize(glm::vec4(std::sin(2.0f * t), 0.5f, std::cos(t), 0.3f * t - 4.0f)));
      colors.push_back({static_cast<std::uint8_t>(vertex * 7), static_cast<std::uint8_t>(255 - vertex),
                        static_cast<std::uint8_t>(vertex * vertex), 200});
      strip.push_back(vertex);
    }
    for (std::uint32_t first = 0; first + 2 < kVertices; ++first) {
      // The strip's triangles with its alternating winding, as a list.
      if (first % 2 == 0) {
        triangles.insert(triangles.end(), {first, first + 1, first + 2});
      } else {
        triangles.insert(triangles.end(), {first + 1, first, first + 2});
      }
    }

    std::vector<float> floats;
    for (const glm::vec3& position : positions) floats.insert(floats.end(), {position.x, position.y, position.z});
    Bytes encoded(floats.size() * 4);
    meshopt_encodeFilterExp(encoded.data(), kVertices, 12, 18, floats.data());
    views.push_back(attributeView(encoded, 12, "EXPONENTIAL"));

    floats.clear();
    for (const glm::vec3& normal : normals) floats.insert(floats.end(), {normal.x, normal.y, normal.z, 0.0f});
    encoded.assign(std::size_t{kVertices} * 4, 0);
    meshopt_encodeFilterOct(encoded.data(), kVertices, 4, 8, floats.data());
    views.push_back(attributeView(encoded, 4, "OCTAHEDRAL"));

    floats.clear();
    for (const glm::vec4& tangent : tangents) floats.insert(floats.end(), {tangent.x, tangent.y, tangent.z, tangent.w});
    encoded.assign(std::size_t{kVertices} * 8, 0);
    meshopt_encodeFilterOct(encoded.data(), kVertices, 8, 16, floats.data());
    views.push_back(attributeView(encoded, 8, "OCTAHEDRAL"));

    floats.clear();
    for (const glm::vec4& q : quaternions) floats.insert(floats.end(), {q.x, q.y, q.z, q.w});
    encoded.assign(std::size_t{kVertices} * 8, 0);
    meshopt_encodeFilterQuat(encoded.data(), kVertices, 8, 12, floats.data());
    views.push_back(attributeView(encoded, 8, "QUATERNION"));

    views.push_back(attributeView(bytesOf(colors), 4, "NONE"));
    views.push_back(indexView(triangles, 2, true));
    views.push_back(indexView(strip, 4, false));
  }

  // The document with compressed bufferViews (buffer 0: the compressed streams; buffer 1: the fallback
  // buffer, no uri), or with the plain data in buffer 0. `bin` receives buffer 0's bytes.
  Json document(bool compressed, Bytes& bin) const {
    Json bufferViews = Json::array();
    std::size_t fallbackLength = 0;
    bin.clear();
    for (std::size_t index = 0; index < views.size(); ++index) {
      const View& view = views[index];
      const bool attribute = view.mode == "ATTRIBUTES";
      Json entry = {{"buffer", compressed ? 1 : 0}, {"byteLength", view.plain.size()}};
      if (attribute) entry["byteStride"] = view.stride;
      if (compressed) {
        entry["byteOffset"] = fallbackLength;
        fallbackLength += (view.plain.size() + 3) / 4 * 4;
        entry["extensions"]["EXT_meshopt_compression"] = {
            {"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", view.compressed.size()},
            {"byteStride", view.stride}, {"count", view.count}, {"mode", view.mode}};
        if (view.filter != "NONE") entry["extensions"]["EXT_meshopt_compression"]["filter"] = view.filter;
        bin.insert(bin.end(), view.compressed.begin(), view.compressed.end());
      } else {
        entry["byteOffset"] = bin.size();
        bin.insert(bin.end(), view.plain.begin(), view.plain.end());
      }
      while (bin.size() % 4 != 0) bin.push_back(0);
      bufferViews.push_back(entry);
    }
    Json document = Json::parse(R"({
      "asset": {"version": "2.0"},
      "extensionsUsed": ["KHR_mesh_quantization"],
      "extensionsRequired": ["KHR_mesh_quantization"],
      "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"name": "zigzag", "primitives": [
        {"attributes": {"POSITION": 0, "NORMAL": 1, "TANGENT": 2, "TEXCOORD_0": 3, "TEXCOORD_1": 4, "COLOR_0": 5},
         "indices": 6},
        {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 7, "mode": 5}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 37, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5120, "normalized": true, "count": 37, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5122, "normalized": true, "count": 37, "type": "VEC4"},
        {"bufferView": 3, "componentType": 5122, "normalized": true, "count": 37, "type": "VEC2"},
        {"bufferView": 3, "byteOffset": 4, "componentType": 5122, "normalized": true, "count": 37, "type": "VEC2"},
        {"bufferView": 4, "componentType": 5121, "normalized": true, "count": 37, "type": "VEC4"},
        {"bufferView": 5, "componentType": 5123, "count": 105, "type": "SCALAR"},
        {"bufferView": 6, "componentType": 5125, "count": 37, "type": "SCALAR"}]
    })");
    document["bufferViews"] = bufferViews;
    document["buffers"] = Json::array({{{"byteLength", bin.size()}}});
    if (compressed) {
      document["extensionsUsed"].push_back("EXT_meshopt_compression");
      document["extensionsRequired"].push_back("EXT_meshopt_compression");
      document["buffers"].push_back(
          {{"byteLength", fallbackLength}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    }
    return document;
  }
};

const MeshoptModel& model() {
  static const MeshoptModel instance;
  return instance;
}

GltfLoadOptions uncached() {
  GltfLoadOptions options;
  options.useTextureCache = false;
  options.useGeometryCache = false;
  return options;
}

fs::path writeGlb(const fs::path& path, const Json& document, const Bytes& bin) {
  test::writeFile(path, test::makeGlb(document, bin));
  return path;
}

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

CpuScene plainScene() {
  static const CpuScene scene = [] {
    Bytes bin;
    const Json document = model().document(false, bin);
    const fs::path directory = fs::path(::testing::TempDir()) / "salamander_meshopt_plain";
    fs::create_directories(directory);
    return expectLoads(writeGlb(directory / "plain.glb", document, bin));
  }();
  return scene;
}

void expectSameGeometry(const CpuScene& actual, const CpuScene& expected) {
  ASSERT_EQ(actual.vertices.size(), expected.vertices.size());
  ASSERT_EQ(actual.indices, expected.indices);
  EXPECT_EQ(std::memcmp(actual.vertices.data(), expected.vertices.data(), actual.vertices.size() * sizeof(Vertex)), 0)
      << "the vertices differ";
  ASSERT_EQ(actual.meshes.size(), 1u);
  EXPECT_EQ(actual.meshes[0].primitives.size(), 2u);
}

TEST(GltfMeshopt, EveryModeAndFilterLoadsAsTheUncompressedFile) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  Bytes bin;
  const Json document = model().document(true, bin);
  const CpuScene compressed = expectLoads(writeGlb(directory / "compressed.glb", document, bin));
  EXPECT_TRUE(compressed.warnings.empty()) << compressed.warnings.front();
  expectSameGeometry(compressed, plainScene());

  // And the values are the encoded ones, to the precision of each filter.
  const MeshoptModel& source = model();
  const Primitive& list = compressed.meshes.at(0).primitives.at(0);
  ASSERT_EQ(list.vertexCount, kVertices);
  for (std::uint32_t index = 0; index < kVertices; ++index) {
    SCOPED_TRACE(index);
    const Vertex& vertex = compressed.vertices[list.vertexOffset + index];
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(vertex.position[axis], source.positions[index][axis], 2e-4f);     // 18-bit shared exponent
      EXPECT_NEAR(vertex.normal[axis], source.normals[index][axis], 0.02f);         // 8-bit octahedral
      EXPECT_NEAR(vertex.tangent[axis], source.tangents[index][axis], 1e-4f);       // 16-bit octahedral
    }
    EXPECT_EQ(vertex.tangent.w, source.tangents[index].w);
    const glm::vec4 quaternion(vertex.uv0x, vertex.uv0y, vertex.uv1.x, vertex.uv1.y);
    EXPECT_NEAR(std::abs(glm::dot(quaternion, source.quaternions[index])), 1.0f, 1e-3f);  // q and -q are one rotation
    for (int channel = 0; channel < 4; ++channel) {
      EXPECT_EQ(vertex.color[channel], static_cast<float>(source.colors[index][channel]) / 255.0f);
    }
  }
  // TRIANGLES may rotate a triangle's corners (the winding stays); INDICES is exact.
  ASSERT_EQ(list.indexCount, source.triangles.size());
  for (std::size_t triangle = 0; triangle < source.triangles.size() / 3; ++triangle) {
    const std::uint32_t* decoded = &compressed.indices[list.firstIndex + triangle * 3];
    const std::uint32_t* original = &source.triangles[triangle * 3];
    const bool rotated = (decoded[0] == original[0] && decoded[1] == original[1] && decoded[2] == original[2]) ||
                         (decoded[0] == original[1] && decoded[1] == original[2] && decoded[2] == original[0]) ||
                         (decoded[0] == original[2] && decoded[1] == original[0] && decoded[2] == original[1]);
    EXPECT_TRUE(rotated) << "triangle " << triangle;
  }
  const Primitive& strip = compressed.meshes.at(0).primitives.at(1);
  EXPECT_EQ(strip.indexCount, (kVertices - 2) * 3);
}

// The .gltf form: the compressed streams in a .bin, the fallback buffer without a uri (which tinygltf
// alone refuses), flagged as the extension says or only implied (no uri, only compressed views use it),
// or with a uri to a file that does not exist: it is never read.
TEST(GltfMeshopt, TheFallbackBufferIsNeverLoaded) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  Bytes bin;
  Json document = model().document(true, bin);
  test::writeFile(directory / "streams.bin", bin);
  document["buffers"][0]["uri"] = "streams.bin";
  test::writeFile(directory / "flagged.gltf", document.dump(1));
  expectSameGeometry(expectLoads(directory / "flagged.gltf"), plainScene());

  document["buffers"][1].erase("extensions");
  test::writeFile(directory / "implied.gltf", document.dump(1));
  expectSameGeometry(expectLoads(directory / "implied.gltf"), plainScene());
  // In a .glb, where tinygltf would fill a buffer without a uri from the BIN chunk.
  Json glbDocument = document;
  glbDocument["buffers"][0].erase("uri");
  expectSameGeometry(expectLoads(writeGlb(directory / "implied.glb", glbDocument, bin)), plainScene());

  document["buffers"][1]["uri"] = "missing-fallback.bin";
  document["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"] = true;
  test::writeFile(directory / "missing.gltf", document.dump(1));
  expectSameGeometry(expectLoads(directory / "missing.gltf"), plainScene());
}

// A malformed extension object or fallback buffer: an error naming the file and what is wrong, found
// before anything is decoded or allocated.
TEST(GltfMeshopt, MalformedExtensionObjectsAreErrors) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  Bytes bin;
  const Json valid = model().document(true, bin);
  const std::uint64_t huge = std::uint64_t{1} << 26;
  struct Case {
    const char* expected;
    std::function<void(Json&)> change;
  };
  auto extension = [](Json& document, int view) -> Json& {
    return document["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
  };
  const Case cases[] = {
      {"mode 'FAST'", [&](Json& d) { extension(d, 0)["mode"] = "FAST"; }},
      {"filter 'ZIGZAG'", [&](Json& d) { extension(d, 0)["filter"] = "ZIGZAG"; }},
      {"mode must be a string", [&](Json& d) { extension(d, 0)["mode"] = 0; }},
      {"are required", [&](Json& d) { extension(d, 0).erase("count"); }},
      {"byteOffset must be a non-negative integer", [&](Json& d) { extension(d, 0)["byteOffset"] = -4; }},
      {"divisible by 4", [&](Json& d) {
         extension(d, 4)["byteStride"] = 2;
         extension(d, 4)["count"] = 2 * kVertices;
         d["bufferViews"][4]["byteStride"] = 2;
       }},
      {"differs from the bufferView's", [&](Json& d) { d["bufferViews"][0]["byteStride"] = 16; }},
      {"count * byteStride", [&](Json& d) { extension(d, 0)["count"] = kVertices + 1; }},
      {"count 0 is not in", [&](Json& d) { extension(d, 0)["count"] = 0; }},
      {"is not in 1..67108864", [&](Json& d) {
         extension(d, 0)["count"] = huge + 1;
         d["bufferViews"][0]["byteLength"] = (huge + 1) * 12;
         d["buffers"][1]["byteLength"] = (huge + 1) * 12 + 4096;
       }},
      {"TRIANGLES allows no filter", [&](Json& d) { extension(d, 5)["filter"] = "OCTAHEDRAL"; }},
      {"divisible by 3", [&](Json& d) {
         extension(d, 5)["count"] = 104;
         d["bufferViews"][5]["byteLength"] = 208;
       }},
      {"needs a byteStride of 2 or 4", [&](Json& d) {
         extension(d, 6)["byteStride"] = 1;
         extension(d, 6)["count"] = 4 * kVertices;
       }},
      {"OCTAHEDRAL filter needs a byteStride of 4 or 8", [&](Json& d) { extension(d, 0)["filter"] = "OCTAHEDRAL"; }},
      {"QUATERNION filter needs a byteStride of 8", [&](Json& d) { extension(d, 1)["filter"] = "QUATERNION"; }},
      {"buffer 1 is a fallback buffer", [&](Json& d) { extension(d, 0)["buffer"] = 1; }},
      {"buffer 7 does not exist", [&](Json& d) { extension(d, 0)["buffer"] = 7; }},
      {"outside buffer 0", [&](Json& d) { extension(d, 6)["byteOffset"] = bin.size(); }},
      {"byteLength is 0", [&](Json& d) { extension(d, 0)["byteLength"] = 0; }},
      // A small file claiming 2^26 elements of 256 bytes (16 GiB): refused before anything is allocated.
      {"cannot decode from", [&](Json& d) {
         extension(d, 0)["count"] = huge;
         extension(d, 0)["byteStride"] = 256;
         d["bufferViews"][0].erase("byteStride");
         d["bufferViews"][0]["byteLength"] = huge * 256;
         d["buffers"][1]["byteLength"] = huge * 256 + 4096;
       }},
      {"a bufferView without the extension uses it", [&](Json& d) {
         d["bufferViews"][4]["extensions"].erase("EXT_meshopt_compression");
       }},
      {"images cannot be compressed that way", [&](Json& d) {
         d["images"] = Json::array({{{"bufferView", 4}, {"mimeType", "image/png"}}});
       }},
  };
  for (const Case& item : cases) {
    SCOPED_TRACE(item.expected);
    Json document = valid;
    item.change(document);
    const std::string message = expectError(writeGlb(directory / "bad.glb", document, bin));
    SALAMANDER_EXPECT_CONTAINS(message, "bad.glb");
    SALAMANDER_EXPECT_CONTAINS(message, item.expected);
  }
}

// Views may share compressed bytes, so a small file could make many views decode the same stream: all of
// them together may hold at most 64 times the loaded buffers.
TEST(GltfMeshopt, ManyViewsOfTheSameBytesAreRefused) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  Bytes bin;
  Json document = model().document(true, bin);
  const Json positions = document["bufferViews"][0];
  const std::size_t copies = 64 * bin.size() / model().views[0].plain.size() + 1;
  std::size_t fallbackLength = document["buffers"][1]["byteLength"].get<std::size_t>();
  for (std::size_t copy = 0; copy < copies; ++copy) {
    Json view = positions;
    view["byteOffset"] = fallbackLength;
    fallbackLength += (model().views[0].plain.size() + 3) / 4 * 4;
    document["bufferViews"].push_back(view);
  }
  document["buffers"][1]["byteLength"] = fallbackLength;
  const std::string message = expectError(writeGlb(directory / "shared.glb", document, bin));
  SALAMANDER_EXPECT_CONTAINS(message, "shared.glb");
  SALAMANDER_EXPECT_CONTAINS(message, "more than 64 times");
}

// Corrupted streams: a wrong header byte, a stream cut short or with bytes after its end are meshopt
// errors naming the file, the bufferView and the code; flipping any byte decodes or fails cleanly.
TEST(GltfMeshopt, CorruptStreamsAreErrorsNeverCrashes) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  Bytes bin;
  const Json valid = model().document(true, bin);
  const fs::path path = directory / "corrupt.glb";
  for (std::size_t view = 0; view < model().views.size(); ++view) {
    SCOPED_TRACE("bufferView " + std::to_string(view));
    const Json& extension = valid["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
    const std::size_t offset = extension["byteOffset"].get<std::size_t>();
    const std::size_t length = extension["byteLength"].get<std::size_t>();
    const std::string where = "bufferView " + std::to_string(view) + " EXT_meshopt_compression";

    Bytes header = bin;
    header[offset] ^= 0x5a;
    std::string message = expectError(writeGlb(path, valid, header));
    SALAMANDER_EXPECT_CONTAINS(message, "corrupt.glb");
    SALAMANDER_EXPECT_CONTAINS(message, where);
    SALAMANDER_EXPECT_CONTAINS(message, "failed with error");

    for (const std::size_t shorter : {std::size_t{1}, length / 2}) {
      Json truncated = valid;
      truncated["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]["byteLength"] = length - shorter;
      message = expectError(writeGlb(path, truncated, bin));
      SALAMANDER_EXPECT_CONTAINS(message, where);
      // Halved, an INDICES stream is refused before decoding: 4 bytes an index at most (gltf_internal.h).
      if (shorter == 1) SALAMANDER_EXPECT_CONTAINS(message, "failed with error");
    }
    Json longer = valid;
    longer["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]["byteLength"] = length + 2;
    message = expectError(writeGlb(path, longer, bin));
    SALAMANDER_EXPECT_CONTAINS(message, where);

    std::size_t failures = 0;
    for (std::size_t position = offset; position < offset + length; ++position) {
      Bytes flipped = bin;
      flipped[position] ^= 0xff;
      auto result = loadGltf(writeGlb(path, valid, flipped), uncached());
      if (result.ok()) {
        std::string problem;
        EXPECT_TRUE(validateScene(*result, &problem)) << problem;
      } else {
        ++failures;
        SALAMANDER_EXPECT_CONTAINS(result.error().message, "corrupt.glb");
      }
    }
    EXPECT_GT(failures, 0u);
  }
}

// The octahedral filter divides by each element's third component: a zero there is refused.
TEST(GltfMeshopt, OctahedralZeroIsAnError) {
  const fs::path directory = test::scratchDirectory("salamander_meshopt");
  MeshoptModel broken = model();
  Bytes encoded(std::size_t{kVertices} * 4, 0);
  for (std::uint32_t vertex = 0; vertex < kVertices; ++vertex) {
    encoded[vertex * 4 + 0] = 10;
    encoded[vertex * 4 + 2] = vertex == 20 ? 0 : 127;
  }
  broken.views[MeshoptModel::kNormals] = attributeView(encoded, 4, "NONE");
  broken.views[MeshoptModel::kNormals].filter = "OCTAHEDRAL";
  Bytes bin;
  const Json document = broken.document(true, bin);
  const std::string message = expectError(writeGlb(directory / "octahedral.glb", document, bin));
  SALAMANDER_EXPECT_CONTAINS(message, "bufferView 1 EXT_meshopt_compression");
  SALAMANDER_EXPECT_CONTAINS(message, "element 20");
}

}  // namespace
}  // namespace salamander::scene
