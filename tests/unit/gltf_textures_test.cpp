// The glTF loader's textures (scene/gltf_images.cpp over scene/image_decoding.h): a format glTF does not
// allow (the GIF whose 17000x17000 screen once made stb_image allocate 1.19 GB) and headers past the size
// limits become the fallback checker with exactly one warning naming the image and what was found, without
// the claimed pixels ever being allocated (peak resident memory); a declared type (mimeType, uri extension)
// that differs from the content decodes by content with one warning, and such images are not cached.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <turbojpeg.h>

#include "fuzz/fuzz_inputs.h"
#include "scene/gltf_loader.h"
#include "support/test_images.h"
#include "unit/peak_resident.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using test::Bytes;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_textures"); }

void writeBytes(const fs::path& path, const Bytes& bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::string base64(const Bytes& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t index = 0; index < bytes.size(); index += 3) {
    const std::uint32_t chunk = (std::uint32_t{bytes[index]} << 16) |
                                (index + 1 < bytes.size() ? std::uint32_t{bytes[index + 1]} << 8 : 0) |
                                (index + 2 < bytes.size() ? std::uint32_t{bytes[index + 2]} : 0);
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += index + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += index + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

// The fuzz harness's textured triangle with `image` (a glTF image object) as its base-colour texture.
fs::path writeScene(const fs::path& directory, const Json& image, const std::string& name = "textured.gltf") {
  Json document = Json::parse(fuzz::detail::texturedTriangleJson());
  document["images"][0] = image;
  std::ofstream(directory / name) << document.dump();
  return directory / name;
}

CpuScene load(const fs::path& scene,
              GltfLoadOptions options = {.decodeThreads = 1, .useTextureCache = false, .useGeometryCache = false}) {
  auto result = loadGltf(scene, options);
  EXPECT_TRUE(result.ok()) << "a texture failed the whole load: " << result.error().message;
  return result.ok() ? std::move(result).value() : CpuScene{};
}

// The scene's one image is the checker, with one warning that contains each of `parts`.
void expectFallbackWarning(const CpuScene& scene, const std::vector<std::string>& parts) {
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_TRUE(scene.images[0].isFallback);
  ASSERT_EQ(scene.warnings.size(), 1u);
  for (const std::string& part : parts) EXPECT_CONTAINS(scene.warnings[0], part);
  EXPECT_CONTAINS(scene.warnings[0], "checker");
}

// "GIF89a", a logical screen of width x height without a colour table, one 1x1 image (LZW: clear, 0, end).
Bytes gifWithLogicalScreen(std::uint16_t width, std::uint16_t height) {
  return {'G', 'I', 'F', '8', '9', 'a', static_cast<std::uint8_t>(width), static_cast<std::uint8_t>(width >> 8),
          static_cast<std::uint8_t>(height), static_cast<std::uint8_t>(height >> 8), 0, 0, 0,
          0x2C, 0, 0, 0, 0, 1, 0, 1, 0, 0, 2, 2, 0x44, 0x01, 0, 0x3B};
}

Bytes gradientRgba(std::uint32_t width, std::uint32_t height) {
  Bytes pixels(std::size_t{width} * height * 4);
  for (std::size_t index = 0; index < std::size_t{width} * height; ++index) {
    pixels[index * 4] = static_cast<std::uint8_t>(index * 3);
    pixels[index * 4 + 1] = static_cast<std::uint8_t>(255 - index);
    pixels[index * 4 + 2] = static_cast<std::uint8_t>(index * 7);
    pixels[index * 4 + 3] = 255;
  }
  return pixels;
}
Bytes smallPng() { return test::encodePng({.width = 16, .height = 16, .colorType = 6}, gradientRgba(16, 16)); }
Bytes smallJpeg() { return test::encodeJpeg(16, 16, TJPF_RGBA, TJSAMP_420, 90, false, gradientRgba(16, 16)); }

Bytes jpegClaiming(std::uint16_t width, std::uint16_t height) {
  Bytes jpeg = smallJpeg();
  const std::size_t frame = test::jpegStartOfFrame(jpeg);
  EXPECT_NE(frame, 0u);
  jpeg.at(frame + 5) = static_cast<std::uint8_t>(height >> 8);
  jpeg.at(frame + 6) = static_cast<std::uint8_t>(height);
  jpeg.at(frame + 7) = static_cast<std::uint8_t>(width >> 8);
  jpeg.at(frame + 8) = static_cast<std::uint8_t>(width);
  return jpeg;
}

// A PNG with a valid header (CRC included) claiming width x height RGBA8, and 1000 deflated zero bytes.
Bytes pngClaiming(std::uint32_t width, std::uint32_t height) {
  return test::pngWithHeader(width, height, 6, 8, test::pngChunk("IDAT", test::deflate(Bytes(1000, 0))));
}

TEST(GltfTextures, AGifBecomesTheCheckerWithOneWarningNamingIt) {
  const fs::path directory = scratchDirectory();
  // Named as a GIF, and as a PNG: either way the content decides and the warning says what it is.
  for (const std::string name : {"texture.gif", "texture.png"}) {
    SCOPED_TRACE(name);
    writeBytes(directory / name, gifWithLogicalScreen(17000, 17000));
    const CpuScene scene = load(writeScene(directory, {{"uri", name}}));
    expectFallbackWarning(scene, {name, "a GIF image: glTF allows PNG, JPEG and WebP (EXT_texture_webp) only"});
  }
  writeBytes(directory / "texture.bmp", Bytes{'B', 'M', 0x3A, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0});
  expectFallbackWarning(load(writeScene(directory, {{"uri", "texture.bmp"}})), {"texture.bmp", "a BMP image"});
}

TEST(GltfTextures, HugeHeadersAreRefusedBeforeAnyPixelIsAllocated) {
  const fs::path directory = scratchDirectory();
  // First a normal load, so that what a first load sets up once (threads, libraries, allocator arenas) is
  // not counted below.
  writeBytes(directory / "fine.png", smallPng());
  const CpuScene fine = load(writeScene(directory, {{"uri", "fine.png"}}));
  ASSERT_EQ(fine.images.size(), 1u);
  EXPECT_FALSE(fine.images[0].isFallback);

  struct Case {
    std::string name;
    Bytes bytes;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"huge.png", pngClaiming(20000, 20000), "the PNG claims 20000x20000 pixels, more than 16384 per side"},
      {"huge.jpg", jpegClaiming(20000, 20000), "the JPEG claims 20000x20000 pixels, more than 16384 per side"},
      // Within the side limit, but 64 MiB from a file of ~100 or ~700 bytes: past the decode budget.
      {"budget.png", pngClaiming(4096, 4096), "the PNG claims 4096x4096 pixels (64.0 MiB as RGBA8) from"},
      {"budget.jpg", jpegClaiming(4096, 4096), "the JPEG claims 4096x4096 pixels (64.0 MiB as RGBA8) from"},
      {"screen.gif", gifWithLogicalScreen(17000, 17000), "a GIF image"},
  };
  for (const Case& test : cases) {
    SCOPED_TRACE(test.name);
    ASSERT_LT(test.bytes.size(), 1024u);
    writeBytes(directory / test.name, test.bytes);
    const fs::path scene = writeScene(directory, {{"uri", test.name}});
    const std::uint64_t baseline = test::resetPeakResident();
    const CpuScene loaded = load(scene);
    const std::uint64_t growth = test::peakGrowthSince(baseline);
    EXPECT_LT(growth, 8u << 20) << "refusing a " << test.bytes.size() << "-byte image touched " << (growth >> 20)
                                << " MiB more";
    expectFallbackWarning(loaded, {test.name, test.expected});
  }
}

TEST(GltfTextures, ADeclaredTypeThatDiffersDecodesByContentWithOneWarning) {
  const fs::path directory = scratchDirectory();
  writeBytes(directory / "photo.png", smallJpeg());
  const CpuScene byExtension = load(writeScene(directory, {{"uri", "photo.png"}}));
  ASSERT_EQ(byExtension.images.size(), 1u);
  EXPECT_FALSE(byExtension.images[0].isFallback);
  EXPECT_EQ(byExtension.images[0].width, 16u);
  ASSERT_EQ(byExtension.warnings.size(), 1u);
  EXPECT_CONTAINS(byExtension.warnings[0], "photo.png");
  EXPECT_CONTAINS(byExtension.warnings[0], "the content is JPEG, its file extension .png says PNG; decoded as JPEG");

  // The mimeType, where given, is what the image is compared with (not the extension).
  writeBytes(directory / "photo.jpg", smallJpeg());
  const CpuScene byMimeType = load(writeScene(directory, {{"uri", "photo.jpg"}, {"mimeType", "image/png"}}));
  ASSERT_EQ(byMimeType.warnings.size(), 1u);
  EXPECT_CONTAINS(byMimeType.warnings[0], "the content is JPEG, its mimeType image/png says PNG");
  EXPECT_TRUE(load(writeScene(directory, {{"uri", "photo.jpg"}, {"mimeType", "image/jpeg"}})).warnings.empty());

  // A data URI's media type, when the image has no mimeType.
  const Json embedded = {{"uri", "data:image/jpeg;base64," + base64(smallPng())}};
  const CpuScene dataUri = load(writeScene(directory, embedded));
  ASSERT_EQ(dataUri.warnings.size(), 1u);
  EXPECT_CONTAINS(dataUri.warnings[0], "data URI");
  EXPECT_CONTAINS(dataUri.warnings[0], "the content is PNG, its mimeType image/jpeg says JPEG");

  // No declaration, or one naming no known format, is no warning.
  writeBytes(directory / "texture.bin", smallPng());
  EXPECT_TRUE(load(writeScene(directory, {{"uri", "texture.bin"}})).warnings.empty());
  EXPECT_TRUE(load(writeScene(directory, {{"uri", "texture.bin"}, {"mimeType", "application/x-thing"}}))
                  .warnings.empty());
}

TEST(GltfTextures, ADifferingTypeAndBrokenContentGiveOneWarningTogether) {
  const fs::path directory = scratchDirectory();
  const Bytes jpeg = smallJpeg();
  writeBytes(directory / "broken.png", Bytes(jpeg.begin(), jpeg.begin() + 40));
  expectFallbackWarning(load(writeScene(directory, {{"uri", "broken.png"}})),
                        {"broken.png", "corrupt JPEG", "the content is JPEG, its file extension .png says PNG"});
}

TEST(GltfTextures, DamagedJpegDataKeepsWhatDecodedWithOneWarning) {
  const fs::path directory = scratchDirectory();
  const Bytes jpeg = smallJpeg();
  writeBytes(directory / "cut.jpg", Bytes(jpeg.begin(), jpeg.end() - 30));
  const CpuScene scene = load(writeScene(directory, {{"uri", "cut.jpg"}}));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_FALSE(scene.images[0].isFallback);
  EXPECT_EQ(scene.images[0].width, 16u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_CONTAINS(scene.warnings[0], "cut.jpg");
  EXPECT_CONTAINS(scene.warnings[0], "damaged JPEG data (libjpeg-turbo: Premature end of JPEG file)");
}

std::size_t cacheEntries(const fs::path& directory) {
  if (!fs::exists(directory)) return 0;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) count += entry.path().extension() == ".tex" ? 1 : 0;
  return count;
}

void age(const fs::path& path) { fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::hours(1)); }

// An image with a warning is never stored, so that the warning comes again on every load.
TEST(GltfTextures, ImagesWithAWarningAreNotCached) {
  const fs::path directory = scratchDirectory();
  const fs::path cache = directory / "cache";
  const GltfLoadOptions options{.decodeThreads = 1, .textureCacheDirectory = cache, .useGeometryCache = false};
  writeBytes(directory / "plain.png", smallPng());
  writeBytes(directory / "photo.png", smallJpeg());
  age(directory / "plain.png");
  age(directory / "photo.png");
  EXPECT_TRUE(load(writeScene(directory, {{"uri", "plain.png"}}, "plain.gltf"), options).warnings.empty());
  EXPECT_EQ(cacheEntries(cache), 1u);  // the matching one is stored
  for (int pass = 0; pass < 2; ++pass) {
    SCOPED_TRACE(pass);
    const CpuScene scene = load(writeScene(directory, {{"uri", "photo.png"}}, "photo.gltf"), options);
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_CONTAINS(scene.warnings[0], "the content is JPEG");
    EXPECT_EQ(cacheEntries(cache), 1u);
  }
  // An embedded image stored while its mimeType matched is checked again when the mimeType changes: the
  // bytes, and so the entry's key, are the same.
  const std::string uri = "data:image/png;base64," + base64(smallPng());
  EXPECT_TRUE(load(writeScene(directory, {{"uri", uri}}, "embedded.gltf"), options).warnings.empty());
  EXPECT_EQ(cacheEntries(cache), 2u);
  const CpuScene relabelled = load(writeScene(directory, {{"uri", uri}, {"mimeType", "image/jpeg"}}, "embedded.gltf"),
                                   options);
  ASSERT_EQ(relabelled.warnings.size(), 1u);
  EXPECT_CONTAINS(relabelled.warnings[0], "its mimeType image/jpeg says JPEG");
}

}  // namespace
}  // namespace salamander::scene
