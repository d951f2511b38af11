// The geometry cache (src/scene/geometry_cache.h): entries round-trip bit-exactly (vertices, indices,
// meshes, primitive bounds, warnings), a changed source makes an entry stale, damaged entries (every byte
// flipped, truncated, lengthened) are corrupt and never a crash, and loadGltf stores the processed meshes
// of a settled scene, reads them back on the next load (same scene, same warnings), re-processes when the
// .bin changes and repairs a damaged entry.
#include "scene/geometry_cache.h"

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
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
using Bytes = std::vector<std::uint8_t>;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_geometry_cache"); }

Bytes readBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& path, const Bytes& bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void age(const fs::path& path) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::minutes(5));
}

GeometryCacheKey keyFor(std::uint64_t stamp) {
  return {.identity = "/scene/a.gltf",
          .sources = {{"/scene/a.gltf", 100, stamp}, {"/scene/a.bin", 200, 7}},
          .settled = true};
}

CachedGeometry sampleGeometry() {
  CachedGeometry geometry;
  for (int index = 0; index < 7; ++index) {
    Vertex vertex{};
    vertex.position = glm::vec3(float(index), float(index) * 0.5f, -1.0f);
    vertex.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    vertex.tangent = glm::vec4(1.0f, 0.0f, 0.0f, index % 2 == 0 ? 1.0f : -1.0f);
    vertex.color = glm::vec4(1.0f);
    vertex.uv0x = float(index) / 7.0f;
    vertex.uv0y = 0.25f;
    vertex.uv1 = glm::vec2(0.5f, float(index));
    geometry.vertices.push_back(vertex);
  }
  geometry.indices = {0, 1, 2, 2, 3, 0, 0, 1, 2};
  Primitive first{.firstIndex = 0, .indexCount = 6, .vertexOffset = 0, .vertexCount = 4, .material = 2};
  first.bounds.extend(glm::vec3(0.0f));
  first.bounds.extend(glm::vec3(3.0f, 1.5f, -1.0f));
  Primitive second{.firstIndex = 6, .indexCount = 3, .vertexOffset = 4, .vertexCount = 3, .material = -1};
  geometry.meshes = {{"first", {first, second}}, {"", {}}};
  geometry.warnings = {"mesh 1 '' primitive 0: mode POINTS is not drawn (only triangles are); primitive skipped"};
  CpuScene scene;  // the meshlets as the loader builds them
  scene.vertices = geometry.vertices;
  scene.indices = geometry.indices;
  scene.meshes = geometry.meshes;
  buildMeshlets(scene);
  geometry.meshes = scene.meshes;
  geometry.meshlets = scene.meshlets;
  return geometry;
}

bool write(const GeometryCache& cache, const GeometryCacheKey& key, const CachedGeometry& geometry) {
  return cache.write(key, geometry.vertices, geometry.indices, geometry.meshes, geometry.warnings, geometry.meshlets);
}

void expectSame(const CachedGeometry& a, const CachedGeometry& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)), 0);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t mesh = 0; mesh < a.meshes.size(); ++mesh) {
    EXPECT_EQ(a.meshes[mesh].name, b.meshes[mesh].name);
    ASSERT_EQ(a.meshes[mesh].primitives.size(), b.meshes[mesh].primitives.size());
    for (std::size_t index = 0; index < a.meshes[mesh].primitives.size(); ++index) {
      const Primitive& p = a.meshes[mesh].primitives[index];
      const Primitive& q = b.meshes[mesh].primitives[index];
      EXPECT_EQ(p.firstIndex, q.firstIndex);
      EXPECT_EQ(p.indexCount, q.indexCount);
      EXPECT_EQ(p.vertexOffset, q.vertexOffset);
      EXPECT_EQ(p.vertexCount, q.vertexCount);
      EXPECT_EQ(p.material, q.material);
      EXPECT_EQ(p.bounds.minimum, q.bounds.minimum);
      EXPECT_EQ(p.bounds.maximum, q.bounds.maximum);
      EXPECT_EQ(p.firstMeshlet, q.firstMeshlet);
      EXPECT_EQ(p.meshletCount, q.meshletCount);
    }
  }
  ASSERT_EQ(a.meshlets.meshlets.size(), b.meshlets.meshlets.size());
  EXPECT_EQ(std::memcmp(a.meshlets.meshlets.data(), b.meshlets.meshlets.data(),
                        a.meshlets.meshlets.size() * sizeof(Meshlet)),
            0);
  EXPECT_EQ(a.meshlets.vertices, b.meshlets.vertices);
  EXPECT_EQ(a.meshlets.triangles, b.meshlets.triangles);
  EXPECT_EQ(a.meshlets.triangleMeshlets, b.meshlets.triangleMeshlets);
}

TEST(GeometryCache, RoundTripIsBitExact) {
  const GeometryCache cache(scratchDirectory() / "geometry");
  const CachedGeometry original = sampleGeometry();
  ASSERT_TRUE(write(cache, keyFor(1), original));
  CachedGeometry read;
  std::string problem;
  ASSERT_EQ(cache.read(keyFor(1), read, &problem), GeometryCacheLookup::Hit) << problem;
  expectSame(read, original);
  EXPECT_EQ(read.meshlets.meshlets.size(), 2u) << "one meshlet per primitive of the sample";
  EXPECT_EQ(read.meshlets.triangleMeshlets, (std::vector<std::uint32_t>{0, 0, 1}));
}

// Meshlets that disagree with the meshes (checksums intact: write() stores what it is given) are a corrupt
// entry, as is a meshlet count no triangle count allows; neither is a crash nor a large allocation.
TEST(GeometryCache, InconsistentMeshletsAreCorrupt) {
  const GeometryCache cache(scratchDirectory() / "geometry");
  CachedGeometry read;
  std::string problem;
  CachedGeometry outOfRange = sampleGeometry();
  outOfRange.meshlets.triangleMeshlets[2] = 7;  // no meshlet 7
  ASSERT_TRUE(write(cache, keyFor(1), outOfRange));
  EXPECT_EQ(cache.read(keyFor(1), read, &problem), GeometryCacheLookup::Corrupt);
  EXPECT_NE(problem.find("meshlets"), std::string::npos) << problem;
  CachedGeometry wrongPrimitive = sampleGeometry();
  wrongPrimitive.meshlets.triangleMeshlets[0] = 1;  // the second primitive's meshlet
  ASSERT_TRUE(write(cache, keyFor(1), wrongPrimitive));
  EXPECT_EQ(cache.read(keyFor(1), read), GeometryCacheLookup::Corrupt);
  CachedGeometry tooMany = sampleGeometry();
  tooMany.meshes[0].primitives[1].meshletCount = 5;
  ASSERT_TRUE(write(cache, keyFor(1), tooMany));
  EXPECT_EQ(cache.read(keyFor(1), read), GeometryCacheLookup::Corrupt);
  EXPECT_TRUE(read.vertices.empty());
  // The sound entry reads again once rewritten.
  ASSERT_TRUE(write(cache, keyFor(1), sampleGeometry()));
  EXPECT_EQ(cache.read(keyFor(1), read), GeometryCacheLookup::Hit);
}

TEST(GeometryCache, MissAndAChangedSourceIsStale) {
  const GeometryCache cache(scratchDirectory() / "geometry");
  CachedGeometry read;
  EXPECT_EQ(cache.read(keyFor(1), read), GeometryCacheLookup::Miss);
  ASSERT_TRUE(write(cache, keyFor(1), sampleGeometry()));
  EXPECT_EQ(cache.read(keyFor(2), read), GeometryCacheLookup::Stale);
  GeometryCacheKey moreSources = keyFor(1);
  moreSources.sources.push_back({"/scene/b.bin", 1, 1});
  EXPECT_EQ(cache.read(moreSources, read), GeometryCacheLookup::Stale);
  EXPECT_TRUE(read.vertices.empty()) << "a failed lookup must leave the output alone";
}

TEST(GeometryCache, DamagedEntriesAreCorruptNeverACrash) {
  const GeometryCache cache(scratchDirectory() / "geometry");
  const GeometryCacheKey key = keyFor(1);
  ASSERT_TRUE(write(cache, key, sampleGeometry()));
  const fs::path entry = cache.entryPath(key.identity);
  const Bytes good = readBytes(entry);
  std::vector<Bytes> damaged;
  for (std::size_t length : {std::size_t{0}, std::size_t{7}, std::size_t{63}, std::size_t{64}, std::size_t{100},
                             good.size() / 2, good.size() - 1}) {
    damaged.emplace_back(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(length));
  }
  Bytes longer = good;
  longer.push_back(0);
  damaged.push_back(longer);
  // Every byte flipped in turn except the version field (another version is stale, not corrupt).
  for (std::size_t offset = 0; offset < good.size(); ++offset) {
    if (offset >= 8 && offset < 12) continue;
    Bytes flipped = good;
    flipped[offset] ^= 0x5a;
    damaged.push_back(std::move(flipped));
  }
  for (std::size_t index = 0; index < damaged.size(); ++index) {
    writeBytes(entry, damaged[index]);
    CachedGeometry read;
    std::string problem;
    const GeometryCacheLookup lookup = cache.read(key, read, &problem);
    // A flipped key byte may also read as an entry for other sources (stale): never a hit.
    EXPECT_TRUE(lookup == GeometryCacheLookup::Corrupt || lookup == GeometryCacheLookup::Stale) << "damage " << index;
    EXPECT_TRUE(read.vertices.empty() && read.meshes.empty()) << "damage " << index;
  }
  Bytes version = good;
  version[8] ^= 1;
  writeBytes(entry, version);
  CachedGeometry read;
  EXPECT_EQ(cache.read(key, read), GeometryCacheLookup::Stale);
}

// A .gltf with positions only (normals are generated, the process step the cache saves) in a .bin, one
// triangle mesh and one POINTS primitive (skipped with a warning).
fs::path writeTriangleScene(const fs::path& directory, float z) {
  const float positions[9] = {0, 0, z, 1, 0, z, 0, 1, z};
  Bytes bin(sizeof(positions));
  std::memcpy(bin.data(), positions, sizeof(positions));
  writeBytes(directory / "triangle.bin", bin);
  const Json document = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"uri", "triangle.bin"}, {"byteLength", bin.size()}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", bin.size()}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, z}},
         {"max", {1, 1, z}}}}},
      {"meshes",
       {{{"name", "triangle"},
         {"primitives", {{{"attributes", {{"POSITION", 0}}}}, {{"attributes", {{"POSITION", 0}}}, {"mode", 0}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  std::ofstream(directory / "triangle.gltf") << document.dump();
  age(directory / "triangle.bin");
  age(directory / "triangle.gltf");
  return directory / "triangle.gltf";
}

std::size_t entryCount(const fs::path& directory) {
  if (!fs::exists(directory)) return 0;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) count += entry.path().extension() == ".geo" ? 1 : 0;
  return count;
}

TEST(GeometryCacheLoad, SecondLoadHitsInvalidatesOnChangeAndRepairsDamage) {
  const fs::path directory = scratchDirectory();
  const fs::path cacheDirectory = directory / "geometry";
  const GltfLoadOptions options{.useTextureCache = false, .geometryCacheDirectory = cacheDirectory};
  const fs::path scene = writeTriangleScene(directory, 0.0f);
  auto first = loadGltf(scene, options);
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_EQ(entryCount(cacheDirectory), 1u);
  auto uncached = loadGltf(scene, {.useTextureCache = false, .useGeometryCache = false});
  ASSERT_TRUE(uncached.ok());

  auto compare = [](const CpuScene& a, const CpuScene& b) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)), 0);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.warnings, b.warnings);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    EXPECT_EQ(a.triangleCount(), b.triangleCount());
    EXPECT_EQ(a.bounds.minimum, b.bounds.minimum);
    EXPECT_EQ(a.bounds.maximum, b.bounds.maximum);
  };
  // The entry holds exactly what processing makes: corrupt it and the hit would show.
  const GeometryCache cache(cacheDirectory);
  const auto key = geometryCacheKeyForFiles(scene, std::vector<fs::path>{directory / "triangle.bin"});
  ASSERT_TRUE(key.has_value());
  CachedGeometry cached;
  ASSERT_EQ(cache.read(*key, cached), GeometryCacheLookup::Hit);
  EXPECT_EQ(cached.warnings.size(), 1u);

  auto second = loadGltf(scene, options);
  ASSERT_TRUE(second.ok());
  compare(*second, *uncached);
  compare(*first, *uncached);

  // A changed .bin (other positions, same size) is seen: the geometry is processed again.
  writeTriangleScene(directory, 2.0f);
  auto changed = loadGltf(scene, options);
  ASSERT_TRUE(changed.ok());
  EXPECT_EQ(changed->vertices.front().position.z, 2.0f);
  const auto changedKey = geometryCacheKeyForFiles(scene, std::vector<fs::path>{directory / "triangle.bin"});
  ASSERT_EQ(cache.read(*changedKey, cached), GeometryCacheLookup::Hit) << "the entry was not rewritten";

  // A damaged entry: the load succeeds with the right geometry and the entry is repaired.
  const fs::path entry = cache.entryPath(changedKey->identity);
  Bytes bytes = readBytes(entry);
  bytes[bytes.size() - 5] ^= 0xff;
  writeBytes(entry, bytes);
  auto repaired = loadGltf(scene, options);
  ASSERT_TRUE(repaired.ok());
  compare(*repaired, *changed);
  EXPECT_EQ(cache.read(*changedKey, cached), GeometryCacheLookup::Hit);
  writeBytes(entry, Bytes{1, 2, 3});
  ASSERT_TRUE(loadGltf(scene, options).ok());
  EXPECT_EQ(cache.read(*changedKey, cached), GeometryCacheLookup::Hit);
}

TEST(GeometryCacheLoad, FreshSourcesAndDisabledStoreNothing) {
  const fs::path directory = scratchDirectory();
  const fs::path cacheDirectory = directory / "geometry";
  const fs::path scene = writeTriangleScene(directory, 0.0f);
  ASSERT_TRUE(loadGltf(scene, {.useTextureCache = false, .useGeometryCache = false,
                               .geometryCacheDirectory = cacheDirectory}).ok());
  EXPECT_EQ(entryCount(cacheDirectory), 0u);
  // "Just now" as a time that stays unsettled however slowly this machine gets to the load: ahead of the clock.
  fs::last_write_time(directory / "triangle.bin", fs::file_time_type::clock::now() + std::chrono::hours(1));
  ASSERT_TRUE(loadGltf(scene, {.useTextureCache = false, .geometryCacheDirectory = cacheDirectory}).ok());
  EXPECT_EQ(entryCount(cacheDirectory), 0u) << "a source modified just now must not be stored";
}

}  // namespace
}  // namespace salamander::scene
