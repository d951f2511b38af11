// The texture cache (src/scene/texture_cache.h): entries round-trip bit-exactly with their mip chains, a
// changed source or a newly wanted colour space invalidates its entry, damaged entries of every kind (a
// damaged mip level too) are ignored (never a crash) and rewritten, the
// cache directory follows SALAMANDER_CACHE_DIR / XDG_CACHE_HOME / HOME, and loadGltf uses it (and not
// when disabled). Also here: tangents generated for a normal texture on TEXCOORD_1 follow that UV set
// (a loader fix made together with the cache; gltf_geometry.cpp, mesh_processing.cpp).
#include "scene/texture_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output/image_file.h"
#include "scene/gltf_loader.h"
#include "scene/mesh_processing.h"
#include "scene/mip_chain.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_texture_cache"); }

Bytes readBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& path, const Bytes& bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// A width x height image whose every byte depends on `seed` and its position.
Image patternImage(std::uint32_t width, std::uint32_t height, std::uint8_t seed) {
  Image image;
  image.name = "pattern";
  image.width = width;
  image.height = height;
  image.rgba8.resize(std::size_t{width} * height * 4);
  for (std::size_t index = 0; index < image.rgba8.size(); ++index) {
    image.rgba8[index] = static_cast<std::uint8_t>(index * 31 + seed * 7 + (index >> 7));
  }
  for (std::size_t alpha = 3; alpha < image.rgba8.size(); alpha += 4) image.rgba8[alpha] = 255;  // PNG-safe
  return image;
}

TextureCacheKey keyFor(const std::string& identity) {
  return {.identity = identity, .sourceSize = 1234, .sourceStamp = 987654321, .settled = true};
}

// Sets a file's time into the past: a source must have settled before the loader stores it.
void age(const fs::path& path, std::chrono::minutes by) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - by);
}

std::size_t entryCount(const fs::path& directory) {
  if (!fs::exists(directory)) return 0;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) count += entry.path().extension() == ".tex" ? 1 : 0;
  return count;
}

TEST(TextureCache, RoundTripIsBitExact) {
  const TextureCache cache(scratchDirectory() / "cache");
  const Image original = patternImage(37, 19, 1);  // odd sizes: no row padding may creep in
  std::string problem;
  ASSERT_TRUE(cache.write(keyFor("/a/b.png"), original, &problem)) << problem;
  Image loaded;
  ASSERT_EQ(cache.read(keyFor("/a/b.png"), loaded, &problem), TextureCacheLookup::Hit) << problem;
  EXPECT_EQ(loaded.width, 37u);
  EXPECT_EQ(loaded.height, 19u);
  EXPECT_EQ(loaded.rgba8, original.rgba8);
  EXPECT_FALSE(loaded.isFallback);
  // Another identity has no entry; rewriting replaces the entry (no leftover temporaries).
  EXPECT_EQ(cache.read(keyFor("/a/c.png"), loaded), TextureCacheLookup::Miss);
  const Image replacement = patternImage(8, 8, 2);
  ASSERT_TRUE(cache.write(keyFor("/a/b.png"), replacement));
  ASSERT_EQ(cache.read(keyFor("/a/b.png"), loaded), TextureCacheLookup::Hit);
  EXPECT_EQ(loaded.rgba8, replacement.rgba8);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(cache.directory())) ++files;
  EXPECT_EQ(files, 1u);
  // Larger than one read chunk (256 KiB), with a partial last chunk.
  const Image large = patternImage(301, 300, 3);
  ASSERT_TRUE(cache.write(keyFor("/a/large.png"), large));
  ASSERT_EQ(cache.read(keyFor("/a/large.png"), loaded, &problem), TextureCacheLookup::Hit) << problem;
  EXPECT_EQ(loaded.rgba8, large.rgba8);
}

TEST(TextureCache, AChangedSourceMakesTheEntryStale) {
  const TextureCache cache(scratchDirectory() / "cache");
  ASSERT_TRUE(cache.write(keyFor("/a/b.png"), patternImage(4, 4, 1)));
  Image loaded;
  TextureCacheKey resized = keyFor("/a/b.png");
  resized.sourceSize += 1;
  EXPECT_EQ(cache.read(resized, loaded), TextureCacheLookup::Stale);
  TextureCacheKey touched = keyFor("/a/b.png");
  touched.sourceStamp += 1;
  EXPECT_EQ(cache.read(touched, loaded), TextureCacheLookup::Stale);
  // An entry of another format version is stale too, not corrupt (its magic is intact).
  const fs::path entry = cache.entryPath("/a/b.png");
  Bytes bytes = readBytes(entry);
  bytes[8] ^= 0x40;
  writeBytes(entry, bytes);
  EXPECT_EQ(cache.read(keyFor("/a/b.png"), loaded), TextureCacheLookup::Stale);
  EXPECT_TRUE(loaded.rgba8.empty()) << "a failed lookup must not fill the image";
}

TEST(TextureCache, DamagedEntriesAreCorruptNeverACrash) {
  const TextureCache cache(scratchDirectory() / "cache");
  const TextureCacheKey key = keyFor("/scene/texture.png");
  const Image original = patternImage(16, 8, 3);
  ASSERT_TRUE(cache.write(key, original));
  const fs::path entry = cache.entryPath(key.identity);
  const Bytes good = readBytes(entry);
  ASSERT_EQ(good.size(), 64 + key.identity.size() + original.rgba8.size());

  struct Damage {
    const char* what;
    Bytes bytes;
  };
  std::vector<Damage> damages;
  for (const std::size_t length : {std::size_t{0}, std::size_t{7}, std::size_t{63}, std::size_t{68},
                                   good.size() / 2, good.size() - 1}) {
    damages.push_back({"truncated", Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(length))});
  }
  Bytes longer = good;
  longer.push_back(0);
  damages.push_back({"one byte too long", longer});
  Bytes magic = good;
  magic[0] = 'X';
  damages.push_back({"wrong magic", magic});
  Bytes headerFlip = good;
  headerFlip[33] ^= 0x01;  // the width
  damages.push_back({"header bit flip", headerFlip});
  Bytes identityFlip = good;
  identityFlip[68] ^= 0x01;
  damages.push_back({"identity bit flip", identityFlip});
  Bytes pixelFlip = good;
  pixelFlip[good.size() - 5] ^= 0x10;
  damages.push_back({"pixel bit flip", pixelFlip});
  Bytes hugeIdentity = good;
  hugeIdentity[14] = 0xFF;  // identityLength > 16 MiB
  damages.push_back({"huge identity length", hugeIdentity});
  Bytes unknownColorSpace = good;
  unknownColorSpace[40] |= 0x04;  // caught by the header checksum first; either way not a hit
  damages.push_back({"unknown colour space bit", unknownColorSpace});

  for (const Damage& damage : damages) {
    SCOPED_TRACE(damage.what);
    writeBytes(entry, damage.bytes);
    for (const TextureCacheRead mode : {TextureCacheRead::IntoMemory, TextureCacheRead::KeepOnDisk}) {
      Image loaded;
      std::string problem;
      EXPECT_EQ(cache.read(key, loaded, &problem, mode), TextureCacheLookup::Corrupt);
      EXPECT_FALSE(problem.empty());
      EXPECT_TRUE(loaded.rgba8.empty());
      EXPECT_FALSE(loaded.cachedPixels) << "a damaged entry must not be kept for the uploader";
    }
  }
  // A directory where the entry should be cannot be read either; still no crash.
  fs::remove(entry);
  fs::create_directories(entry);
  Image loaded;
  EXPECT_NE(cache.read(key, loaded), TextureCacheLookup::Hit);
}

TEST(TextureCache, ChecksumSeesEveryByteAndTheLength) {
  Bytes bytes(1000, 0);
  const std::uint64_t base = textureCacheChecksum(bytes);
  for (const std::size_t position : {std::size_t{0}, std::size_t{31}, std::size_t{32}, std::size_t{999}}) {
    Bytes changed = bytes;
    changed[position] = 1;
    EXPECT_NE(textureCacheChecksum(changed), base) << position;
  }
  EXPECT_NE(textureCacheChecksum(Bytes(999, 0)), base);
  EXPECT_NE(textureCacheChecksum(Bytes(1001, 0)), base);
}

// An image with both mip chains made, as the decoder makes them.
Image withChains(Image image) {
  generateMipChains(image, kAllColorSpaces);
  return image;
}

TEST(TextureCache, MipChainsRoundTripAndAMissingOneIsStale) {
  const TextureCache cache(scratchDirectory() / "cache");
  const Image original = withChains(patternImage(37, 19, 4));
  ASSERT_FALSE(original.mipChain(ColorSpace::Srgb).empty());
  ASSERT_NE(original.mipChain(ColorSpace::Srgb), original.mipChain(ColorSpace::Linear));
  TextureCacheKey both = keyFor("/a/both.png");
  both.colorSpaces = kAllColorSpaces;
  std::string problem;
  ASSERT_TRUE(cache.write(both, original, &problem)) << problem;
  EXPECT_EQ(fs::file_size(cache.entryPath(both.identity)),
            64 + both.identity.size() + original.rgba8.size() + 2 * mipChainBytes(37, 19));
  // Asking for one chain of an entry that holds both is a hit, with both chains bit-exact.
  TextureCacheKey srgbOnly = both;
  srgbOnly.colorSpaces = colorSpaceBit(ColorSpace::Srgb);
  Image loaded;
  ASSERT_EQ(cache.read(srgbOnly, loaded, &problem), TextureCacheLookup::Hit) << problem;
  EXPECT_EQ(loaded.rgba8, original.rgba8);
  EXPECT_EQ(loaded.mipChains, original.mipChains);

  // An entry written for sRGB only is stale for a key that also wants the linear chain.
  ASSERT_TRUE(cache.write(srgbOnly, original));
  Image partial;
  ASSERT_EQ(cache.read(srgbOnly, partial), TextureCacheLookup::Hit);
  EXPECT_EQ(partial.mipChain(ColorSpace::Srgb), original.mipChain(ColorSpace::Srgb));
  EXPECT_TRUE(partial.mipChain(ColorSpace::Linear).empty());
  Image stale;
  EXPECT_EQ(cache.read(both, stale), TextureCacheLookup::Stale);
  EXPECT_TRUE(stale.rgba8.empty());
  // write() refuses a key whose chains the image does not have.
  Image levelZeroOnly = patternImage(8, 8, 1);
  EXPECT_FALSE(cache.write(both, levelZeroOnly, &problem));
  // A 1x1 image has empty chains, which are its whole chains.
  TextureCacheKey tiny = keyFor("/a/tiny.png");
  tiny.colorSpaces = kAllColorSpaces;
  ASSERT_TRUE(cache.write(tiny, withChains(patternImage(1, 1, 2)), &problem)) << problem;
  EXPECT_EQ(cache.read(tiny, loaded), TextureCacheLookup::Hit);
}

TEST(TextureCache, ADamagedMipLevelIsCorrupt) {
  const TextureCache cache(scratchDirectory() / "cache");
  TextureCacheKey key = keyFor("/scene/mipped.png");
  key.colorSpaces = kAllColorSpaces;
  const Image original = withChains(patternImage(16, 8, 3));
  ASSERT_TRUE(cache.write(key, original));
  const fs::path entry = cache.entryPath(key.identity);
  const Bytes good = readBytes(entry);
  const std::size_t levelZeroEnd = 64 + key.identity.size() + original.rgba8.size();
  const std::size_t chainBytes = mipChainBytes(16, 8);
  ASSERT_EQ(good.size(), levelZeroEnd + 2 * chainBytes);
  // A bit in level 1 of the sRGB chain, in the last (1x1) level of the linear chain, and a chain cut short.
  for (const std::size_t position : {levelZeroEnd, levelZeroEnd + chainBytes + chainBytes - 2}) {
    SCOPED_TRACE(position);
    Bytes damaged = good;
    damaged[position] ^= 0x08;
    writeBytes(entry, damaged);
    Image loaded;
    std::string problem;
    EXPECT_EQ(cache.read(key, loaded, &problem), TextureCacheLookup::Corrupt);
    EXPECT_EQ(problem, "pixel checksum mismatch");
    EXPECT_TRUE(loaded.rgba8.empty());
    EXPECT_TRUE(loaded.mipChain(ColorSpace::Srgb).empty());
    EXPECT_EQ(cache.read(key, loaded, &problem, TextureCacheRead::KeepOnDisk), TextureCacheLookup::Corrupt);
    EXPECT_EQ(problem, "pixel checksum mismatch");
    EXPECT_FALSE(loaded.cachedPixels);
  }
  writeBytes(entry, Bytes(good.begin(), good.end() - 4));
  Image loaded;
  EXPECT_EQ(cache.read(key, loaded), TextureCacheLookup::Corrupt);
}

// Bytes of level 0 followed by one chain, as CachedPixels::readLevels gives them.
Bytes levelsOf(const Image& image, ColorSpace space) {
  Bytes levels = image.rgba8;
  levels.insert(levels.end(), image.mipChain(space).begin(), image.mipChain(space).end());
  return levels;
}

TEST(TextureCache, AHitKeptOnDiskReadsTheVerifiedEntry) {
  const TextureCache cache(scratchDirectory() / "cache");
  TextureCacheKey key = keyFor("/a/kept.png");
  key.colorSpaces = kAllColorSpaces;
  const Image original = withChains(patternImage(301, 300, 5));  // several read chunks
  ASSERT_TRUE(cache.write(key, original));
  Image kept;
  kept.name = "kept";
  std::string problem;
  ASSERT_EQ(cache.read(key, kept, &problem, TextureCacheRead::KeepOnDisk), TextureCacheLookup::Hit) << problem;
  ASSERT_TRUE(kept.cachedPixels);
  EXPECT_TRUE(kept.rgba8.empty());
  EXPECT_TRUE(kept.mipChain(ColorSpace::Srgb).empty());
  EXPECT_EQ(kept.width, 301u);
  EXPECT_EQ(kept.height, 300u);
  EXPECT_EQ(kept.name, "kept");
  const CachedPixels& pixels = *kept.cachedPixels;
  EXPECT_EQ(pixels.path(), cache.entryPath(key.identity));
  EXPECT_EQ(pixels.colorSpaces(), kAllColorSpaces);
  ASSERT_EQ(pixels.levelsBytes(), original.rgba8.size() + mipChainBytes(301, 300));
  for (const ColorSpace space : {ColorSpace::Srgb, ColorSpace::Linear}) {
    Bytes levels(pixels.levelsBytes());
    ASSERT_TRUE(pixels.readLevels(space, levels, problem)) << problem;
    EXPECT_EQ(levels, levelsOf(original, space));
  }
  Bytes wrongSize(pixels.levelsBytes() - 1);
  EXPECT_FALSE(pixels.readLevels(ColorSpace::Srgb, wrongSize, problem));

  // The entry replaced (a newer source) and then deleted (trimmed): the open entry still gives what
  // was verified, which is what the CpuScene describes.
  ASSERT_TRUE(cache.write(key, withChains(patternImage(301, 300, 6))));
  fs::remove(cache.entryPath(key.identity));
  Bytes levels(pixels.levelsBytes());
  ASSERT_TRUE(pixels.readLevels(ColorSpace::Linear, levels, problem)) << problem;
  EXPECT_EQ(levels, levelsOf(original, ColorSpace::Linear));
  // Into memory, as read() with IntoMemory gives it.
  Image loaded = kept;
  ASSERT_TRUE(pixels.load(loaded, problem)) << problem;
  EXPECT_FALSE(loaded.cachedPixels);
  EXPECT_EQ(loaded.name, "kept");
  EXPECT_EQ(loaded.rgba8, original.rgba8);
  EXPECT_EQ(loaded.mipChains, original.mipChains);

  // An entry shortened in place after it was verified (the one change an open file sees): an error
  // naming the entry, never a crash; load() leaves the image alone.
  ASSERT_TRUE(cache.write(key, original));
  Image shortened;
  ASSERT_EQ(cache.read(key, shortened, &problem, TextureCacheRead::KeepOnDisk), TextureCacheLookup::Hit);
  fs::resize_file(cache.entryPath(key.identity), 1000);
  EXPECT_FALSE(shortened.cachedPixels->readLevels(ColorSpace::Srgb, levels, problem));
  EXPECT_NE(problem.find(cache.entryPath(key.identity).string()), std::string::npos) << problem;
  EXPECT_FALSE(shortened.cachedPixels->load(shortened, problem));
  EXPECT_TRUE(shortened.cachedPixels);
}

TEST(TextureCache, TrimRemovesTheLeastRecentlyUsedEntries) {
  const TextureCache cache(scratchDirectory() / "cache");
  for (int index = 0; index < 4; ++index) {
    const std::string identity = "/image" + std::to_string(index);
    ASSERT_TRUE(cache.write(keyFor(identity), patternImage(16, 16, static_cast<std::uint8_t>(index))));
    age(cache.entryPath(identity), std::chrono::minutes(10 * (4 - index)));  // image0 is the oldest
  }
  // A hit refreshes an entry: image0 becomes the most recently used.
  Image loaded;
  ASSERT_EQ(cache.read(keyFor("/image0"), loaded), TextureCacheLookup::Hit);
  const std::uint64_t entryBytes = fs::file_size(cache.entryPath("/image0"));
  EXPECT_EQ(cache.trim(entryBytes * 2), entryBytes * 2);
  EXPECT_TRUE(fs::exists(cache.entryPath("/image0")));
  EXPECT_FALSE(fs::exists(cache.entryPath("/image1")));
  EXPECT_FALSE(fs::exists(cache.entryPath("/image2")));
  EXPECT_TRUE(fs::exists(cache.entryPath("/image3")));
  EXPECT_EQ(cache.trim(entryBytes * 2), 0u);
}

// Sets (or, for nullptr, unsets) an environment variable for one scope.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) previous_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (previous_) {
      ::setenv(name_, previous_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

TEST(TextureCache, DirectoryFollowsTheEnvironment) {
  {
    ScopedEnvironment override("SALAMANDER_CACHE_DIR", "/tmp/salamander-override");
    ScopedEnvironment xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(TextureCache::defaultDirectory(), fs::path("/tmp/salamander-override/textures"));
  }
  ScopedEnvironment noOverride("SALAMANDER_CACHE_DIR", nullptr);
  ScopedEnvironment home("HOME", "/home/someone");
  {
    ScopedEnvironment xdg("XDG_CACHE_HOME", "/tmp/xdg");
    EXPECT_EQ(TextureCache::defaultDirectory(), fs::path("/tmp/xdg/salamander/textures"));
  }
  {
    ScopedEnvironment relative("XDG_CACHE_HOME", "relative/cache");  // invalid per the XDG spec: ignored
    EXPECT_EQ(TextureCache::defaultDirectory(), fs::path("/home/someone/.cache/salamander/textures"));
  }
  ScopedEnvironment noXdg("XDG_CACHE_HOME", nullptr);
  EXPECT_EQ(TextureCache::defaultDirectory(), fs::path("/home/someone/.cache/salamander/textures"));
  ScopedEnvironment noHome("HOME", nullptr);
  EXPECT_TRUE(TextureCache::defaultDirectory().empty());
}

// --- through loadGltf

constexpr char kBase64Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const Bytes& bytes) {
  std::string text;
  for (std::size_t index = 0; index < bytes.size(); index += 3) {
    const std::size_t present = std::min<std::size_t>(3, bytes.size() - index);
    std::uint32_t chunk = 0;
    for (std::size_t byte = 0; byte < 3; ++byte) {
      chunk = (chunk << 8) | (byte < present ? bytes[index + byte] : 0u);
    }
    for (std::size_t digit = 0; digit < 4; ++digit) {
      text += digit <= present ? kBase64Alphabet[(chunk >> (18 - 6 * digit)) & 63] : '=';
    }
  }
  return text;
}

template <typename T>
void append(Bytes& bytes, const std::vector<T>& values) {
  const auto* begin = reinterpret_cast<const std::uint8_t*>(values.data());
  bytes.insert(bytes.end(), begin, begin + values.size() * sizeof(T));
}

// A textured quad facing +Z (positions, normals, two UV sets, u16 indices in a data-URI buffer) whose
// material samples `imageUri` as base colour and, with `normalOnUv1`, the same image as a normal texture
// on TEXCOORD_1. TEXCOORD_0 is TEXCOORD_1 turned by 90 degrees, so the two sets give different tangents.
Json quadDocument(const std::string& imageUri, bool normalOnUv1 = false) {
  const std::vector<float> positions{-1, 1, 0, -1, -1, 0, 1, -1, 0, 1, 1, 0};
  const std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<float> uv1{0, 0, 0, 1, 1, 1, 1, 0};  // u right, v down: the glTF way
  const std::vector<float> uv0{0, 1, 1, 1, 1, 0, 0, 0};  // u down the quad, v to the left
  const std::vector<std::uint16_t> indices{0, 1, 2, 0, 2, 3};
  Bytes buffer;
  append(buffer, positions);  // 0, 48 bytes
  append(buffer, normals);    // 48, 48
  append(buffer, uv0);        // 96, 32
  append(buffer, uv1);        // 128, 32
  append(buffer, indices);    // 160, 12
  Json document = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", Json::array({{{"nodes", {0}}}})},
      {"nodes", Json::array({{{"mesh", 0}}})},
      {"meshes", Json::array({{{"primitives", Json::array({{{"attributes",
                                                             {{"POSITION", 0},
                                                              {"NORMAL", 1},
                                                              {"TEXCOORD_0", 2},
                                                              {"TEXCOORD_1", 3}}},
                                                            {"indices", 4},
                                                            {"material", 0}}})}}})},
      {"materials", Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}})},
      {"textures", Json::array({{{"source", 0}}})},
      {"images", Json::array({{{"uri", imageUri}}})},
      {"buffers", Json::array({{{"byteLength", buffer.size()},
                                {"uri", "data:application/octet-stream;base64," + base64(buffer)}}})},
      {"bufferViews", Json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                                   {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
                                   {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
                                   {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 32}},
                                   {{"buffer", 0}, {"byteOffset", 160}, {"byteLength", 12}}})},
      {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                                  {"min", {-1, -1, 0}}, {"max", {1, 1, 0}}},
                                 {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                                 {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                                 {{"bufferView", 4}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}})},
  };
  if (normalOnUv1) document["materials"][0]["normalTexture"] = {{"index", 0}, {"texCoord", 1}};
  return document;
}

fs::path writeScene(const fs::path& directory, const Json& document, const std::string& name = "quad.gltf") {
  std::ofstream(directory / name) << document.dump();
  return directory / name;
}

void writeTexture(const fs::path& path, const Image& image, std::chrono::minutes age) {
  ASSERT_TRUE(output::writePng(path, image.width, image.height, image.rgba8).ok());
  fs::last_write_time(path, fs::file_time_type::clock::now() - age);
}

TEST(TextureCacheLoad, SecondLoadHitsInvalidatesOnChangeAndRepairsDamage) {
  const fs::path directory = scratchDirectory();
  const fs::path cacheDirectory = directory / "cache";
  const GltfLoadOptions options{.decodeThreads = 1, .textureCacheDirectory = cacheDirectory};
  const Image first = patternImage(24, 16, 5);
  writeTexture(directory / "texture.png", first, std::chrono::minutes(60));
  const fs::path scene = writeScene(directory, quadDocument("texture.png"));

  auto cold = loadGltf(scene, options);
  ASSERT_TRUE(cold.ok()) << cold.error().message;
  ASSERT_EQ(cold->images.size(), 1u);
  EXPECT_EQ(cold->images[0].rgba8, first.rgba8);
  // Sampled as base colour only: the sRGB chain is made at decode time, the linear one is not.
  const Bytes srgbChain = generateMipChain(24, 16, first.rgba8, ColorSpace::Srgb);
  EXPECT_EQ(cold->images[0].mipChain(ColorSpace::Srgb), srgbChain);
  EXPECT_TRUE(cold->images[0].mipChain(ColorSpace::Linear).empty());
  ASSERT_EQ(entryCount(cacheDirectory), 1u);
  const TextureCache cache(cacheDirectory);
  const fs::path entry = cache.entryPath(textureCacheKeyForFile(directory / "texture.png")->identity);
  ASSERT_TRUE(fs::exists(entry));

  // The second load reads the entry: read() refreshes its time, which we set into the past.
  age(entry, std::chrono::minutes(30));
  const auto agedTime = fs::last_write_time(entry);
  auto warm = loadGltf(scene, options);
  ASSERT_TRUE(warm.ok()) << warm.error().message;
  EXPECT_EQ(warm->images[0].rgba8, first.rgba8);
  EXPECT_EQ(warm->images[0].mipChains, cold->images[0].mipChains);
  EXPECT_EQ(warm->images[0].name, cold->images[0].name);
  EXPECT_GT(fs::last_write_time(entry), agedTime) << "the second load did not use the cache entry";
  EXPECT_TRUE(warm->warnings.empty());

  // A changed source (other pixels, other time) is decoded again and its entry rewritten in place.
  const Image second = patternImage(24, 16, 6);
  writeTexture(directory / "texture.png", second, std::chrono::minutes(50));
  auto changed = loadGltf(scene, options);
  ASSERT_TRUE(changed.ok()) << changed.error().message;
  EXPECT_EQ(changed->images[0].rgba8, second.rgba8);
  EXPECT_EQ(entryCount(cacheDirectory), 1u);
  Image cached;
  ASSERT_EQ(cache.read(*textureCacheKeyForFile(directory / "texture.png"), cached), TextureCacheLookup::Hit);
  EXPECT_EQ(cached.rgba8, second.rgba8);

  // A damaged entry: the load still gives the right pixels, without a scene warning, and repairs it.
  const Bytes good = readBytes(entry);
  writeBytes(entry, Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.size() / 3)));
  auto repaired = loadGltf(scene, options);
  ASSERT_TRUE(repaired.ok()) << repaired.error().message;
  EXPECT_EQ(repaired->images[0].rgba8, second.rgba8);
  EXPECT_TRUE(repaired->warnings.empty());
  EXPECT_EQ(readBytes(entry), good);
  // Garbage of the right length too.
  writeBytes(entry, Bytes(good.size(), 0xA5));
  auto garbage = loadGltf(scene, options);
  ASSERT_TRUE(garbage.ok()) << garbage.error().message;
  EXPECT_EQ(garbage->images[0].rgba8, second.rgba8);
  EXPECT_EQ(readBytes(entry), good);

  // The same image now also a normal map: the entry lacks the linear chain, so it is rewritten with both.
  auto both = loadGltf(writeScene(directory, quadDocument("texture.png", true), "both.gltf"), options);
  ASSERT_TRUE(both.ok()) << both.error().message;
  EXPECT_EQ(both->images[0].mipChain(ColorSpace::Srgb), generateMipChain(24, 16, second.rgba8, ColorSpace::Srgb));
  EXPECT_EQ(both->images[0].mipChain(ColorSpace::Linear), generateMipChain(24, 16, second.rgba8, ColorSpace::Linear));
  EXPECT_EQ(fs::file_size(entry), good.size() + mipChainBytes(24, 16));
  auto bothAgain = loadGltf(directory / "both.gltf", options);
  ASSERT_TRUE(bothAgain.ok()) << bothAgain.error().message;
  EXPECT_EQ(bothAgain->images[0].mipChains, both->images[0].mipChains);
}

TEST(TextureCacheLoad, HitsKeptOnDiskHoldTheSamePixelsAndPassValidation) {
  const fs::path directory = scratchDirectory();
  GltfLoadOptions options{.decodeThreads = 2, .textureCacheDirectory = directory / "cache", .keepCachedPixelsOnDisk = true};
  const Image first = patternImage(24, 16, 7);
  writeTexture(directory / "texture.png", first, std::chrono::minutes(60));
  const fs::path scene = writeScene(directory, quadDocument("texture.png", true));  // sRGB and linear

  auto cold = loadGltf(scene, options);
  ASSERT_TRUE(cold.ok()) << cold.error().message;
  EXPECT_FALSE(cold->images[0].cachedPixels) << "a miss decodes into memory";
  auto kept = loadGltf(scene, options);  // loadGltf runs validateScene on it
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  const Image& image = kept->images[0];
  ASSERT_TRUE(image.cachedPixels);
  EXPECT_TRUE(image.rgba8.empty());
  EXPECT_EQ(image.name, cold->images[0].name);
  EXPECT_EQ(image.cachedPixels->colorSpaces(), kAllColorSpaces);
  Image loaded = image;
  std::string problem;
  ASSERT_TRUE(image.cachedPixels->load(loaded, problem)) << problem;
  EXPECT_EQ(loaded.rgba8, first.rgba8);
  EXPECT_EQ(loaded.mipChains, cold->images[0].mipChains);
  EXPECT_TRUE(validateScene(*kept, &problem)) << problem;

  // Pixels in memory and on disk at once break the CpuScene invariant.
  kept->images[0].rgba8 = first.rgba8;
  EXPECT_FALSE(validateScene(*kept, &problem));
}

TEST(TextureCacheLoad, DisabledFreshAndBrokenSourcesStoreNothing) {
  const fs::path directory = scratchDirectory();
  const fs::path cacheDirectory = directory / "cache";
  writeTexture(directory / "texture.png", patternImage(8, 8, 1), std::chrono::minutes(60));
  const fs::path scene = writeScene(directory, quadDocument("texture.png"));
  auto disabled = loadGltf(scene, {.useTextureCache = false, .textureCacheDirectory = cacheDirectory});
  ASSERT_TRUE(disabled.ok()) << disabled.error().message;
  EXPECT_FALSE(fs::exists(cacheDirectory));

  // Just written: its time may not tell a same-size rewrite apart yet (TextureCacheKey::settled). Dated an
  // hour ahead of the clock, so that it is still unsettled when the load looks, however busy the machine.
  writeTexture(directory / "fresh.png", patternImage(8, 8, 2), std::chrono::minutes(-60));
  auto fresh = loadGltf(writeScene(directory, quadDocument("fresh.png"), "fresh.gltf"),
                        {.textureCacheDirectory = cacheDirectory});
  ASSERT_TRUE(fresh.ok()) << fresh.error().message;
  EXPECT_EQ(entryCount(cacheDirectory), 0u);

  // A missing or undecodable texture becomes the checker, which is never cached.
  writeBytes(directory / "broken.png", Bytes{0x89, 'P', 'N', 'G', 1, 2, 3});
  age(directory / "broken.png", std::chrono::minutes(60));
  for (const char* uri : {"broken.png", "missing.png"}) {
    auto broken = loadGltf(writeScene(directory, quadDocument(uri), "broken.gltf"),
                           {.textureCacheDirectory = cacheDirectory});
    ASSERT_TRUE(broken.ok()) << broken.error().message;
    EXPECT_TRUE(broken->images.at(0).isFallback);
    EXPECT_EQ(broken->warnings.size(), 1u);
  }
  EXPECT_EQ(entryCount(cacheDirectory), 0u);
}

TEST(TextureCacheLoad, EmbeddedImagesAreKeyedByTheirBytes) {
  const fs::path directory = scratchDirectory();
  const fs::path cacheDirectory = directory / "cache";
  const GltfLoadOptions options{.textureCacheDirectory = cacheDirectory};
  const Image image = patternImage(8, 4, 9);
  writeTexture(directory / "source.png", image, std::chrono::minutes(0));
  const std::string uri = "data:image/png;base64," + base64(readBytes(directory / "source.png"));
  const fs::path scene = writeScene(directory, quadDocument(uri));
  auto cold = loadGltf(scene, options);
  ASSERT_TRUE(cold.ok()) << cold.error().message;
  EXPECT_EQ(cold->images.at(0).rgba8, image.rgba8);
  EXPECT_EQ(entryCount(cacheDirectory), 1u) << "content-keyed entries need no settling time";
  auto warm = loadGltf(scene, options);
  ASSERT_TRUE(warm.ok()) << warm.error().message;
  EXPECT_EQ(warm->images.at(0).rgba8, image.rgba8);
  // Other embedded bytes under the same identity (same file, same image index): stale, re-decoded.
  const Image other = patternImage(8, 4, 10);
  writeTexture(directory / "source.png", other, std::chrono::minutes(0));
  writeScene(directory, quadDocument("data:image/png;base64," + base64(readBytes(directory / "source.png"))));
  auto changed = loadGltf(scene, options);
  ASSERT_TRUE(changed.ok()) << changed.error().message;
  EXPECT_EQ(changed->images.at(0).rgba8, other.rgba8);
  EXPECT_EQ(entryCount(cacheDirectory), 1u);
}

// --- generated tangents follow the normal texture's UV set

TEST(GeneratedTangents, FollowTheUvSetTheNormalTextureUses) {
  const fs::path directory = scratchDirectory();
  writeTexture(directory / "texture.png", patternImage(4, 4, 1), std::chrono::minutes(0));
  auto loaded = loadGltf(writeScene(directory, quadDocument("texture.png", true)), {.useTextureCache = false});
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->vertices.size(), 4u);
  // TEXCOORD_1 has u along +X and v down: tangent +X, w = +1 (as for any glTF-mapped quad).
  for (const Vertex& vertex : loaded->vertices) {
    EXPECT_NEAR(vertex.tangent.x, 1.0f, 1e-5f);
    EXPECT_NEAR(vertex.tangent.y, 0.0f, 1e-5f);
    EXPECT_NEAR(vertex.tangent.w, 1.0f, 1e-5f);
  }
  // Directly: the same quad's tangents for TEXCOORD_0 run along u0, i.e. down the quad (-Y).
  std::vector<Vertex> vertices = loaded->vertices;
  generateTangents(vertices, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, 0);
  for (const Vertex& vertex : vertices) EXPECT_NEAR(vertex.tangent.y, -1.0f, 1e-5f);
  generateTangents(vertices, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, 1);
  for (const Vertex& vertex : vertices) EXPECT_NEAR(vertex.tangent.x, 1.0f, 1e-5f);
}

}  // namespace
}  // namespace salamander::scene
