// A generated bad-input corpus beyond gltf_bad_input_test.cpp and hdr_image_test.cpp (which cover malformed
// JSON, wrong magic, truncated .glb/.bin/.hdr, 2^31 buffer lengths, negative offsets, NaN/Inf, cycles and
// non-UTF-8 .gltf paths): broken textures (truncated and garbled PNG/JPEG made here with stb_image_write,
// 100000x100000 image headers; the decoders themselves are in image_decoding_test.cpp and
// gltf_textures_test.cpp), overflowing strides and huge counts, huge image bufferViews, non-UTF-8 texture and
// .hdr paths; then the `salamander` binary itself on bad files (exit status != 0 and a message
// naming the file, or the documented fallback with a warning); then the fuzzers' committed corpus and
// regression inputs (tests/fuzz), replayed so that every crash a fuzzer ever found stays fixed. This suite
// also runs under ASan+UBSan (build-asan, see the Makefile): none of these may crash, hang or allocate
// without bound.
#include <sys/wait.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#define STB_IMAGE_WRITE_STATIC  // private to this file: no clash with src/output/image_file.cpp
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include "fuzz/fuzz_inputs.h"
#include "unit/peak_resident.h"
#include "scene/gltf_loader.h"
#include "scene/hdr_image.h"
#include "support/test_images.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

fs::path scratchDirectory() { return test::scratchDirectory("salamander_corpus"); }

void writeBytes(const fs::path& path, const Bytes& bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
void writeText(const fs::path& path, const std::string& text) { writeBytes(path, Bytes(text.begin(), text.end())); }

using test::kBadInputPeakGrowthLimit;
using test::peakGrowthSince;
using test::resetPeakResident;

// Runs load() (which loads `path`) as the tests of this file load every bad input: the peak resident memory
// may grow by at most kBadInputPeakGrowthLimit while it does, whatever the file claims.
template <typename Load>
auto bounded(const fs::path& path, Load&& load) {
  const std::uint64_t baseline = resetPeakResident();
  auto result = load();
  const std::uint64_t growth = peakGrowthSince(baseline);
  EXPECT_LT(growth, kBadInputPeakGrowthLimit) << "loading " << path << " raised the peak resident memory by "
                                              << (growth >> 20) << " MiB";
  return result;
}
Result<CpuScene> loadBounded(const fs::path& path) {
  return bounded(path, [&] { return loadGltf(path, {.decodeThreads = 1}); });
}
Result<HdrImage> loadHdrBounded(const fs::path& path) {
  return bounded(path, [&] { return loadHdr(path); });
}

// --- images made here: a 16x16 gradient as PNG and as JPEG.
void appendTo(void* context, void* data, int size) {
  auto* bytes = static_cast<Bytes*>(context);
  bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
}
Bytes gradientPixels() {
  Bytes pixels(16 * 16 * 4);
  for (std::size_t index = 0; index < 16 * 16; ++index) {
    pixels[index * 4] = static_cast<std::uint8_t>(index);
    pixels[index * 4 + 1] = static_cast<std::uint8_t>(255 - index);
    pixels[index * 4 + 2] = static_cast<std::uint8_t>(index * 7);
    pixels[index * 4 + 3] = 255;
  }
  return pixels;
}
Bytes makePng() {
  Bytes out;
  const Bytes pixels = gradientPixels();
  EXPECT_NE(stbi_write_png_to_func(appendTo, &out, 16, 16, 4, pixels.data(), 16 * 4), 0);
  return out;
}
Bytes makeJpeg() {
  Bytes out;
  const Bytes pixels = gradientPixels();
  EXPECT_NE(stbi_write_jpg_to_func(appendTo, &out, 16, 16, 4, pixels.data(), 90), 0);
  return out;
}

void putBigEndian32(Bytes& bytes, std::size_t offset, std::uint32_t value) {
  for (int index = 0; index < 4; ++index) bytes.at(offset + index) = static_cast<std::uint8_t>(value >> (24 - 8 * index));
}
void putBigEndian16(Bytes& bytes, std::size_t offset, std::uint16_t value) {
  bytes.at(offset) = static_cast<std::uint8_t>(value >> 8);
  bytes.at(offset + 1) = static_cast<std::uint8_t>(value);
}

// A PNG whose IHDR claims width x height, with its CRC made to match (the data stays the 16x16 one).
Bytes pngClaiming(std::uint32_t width, std::uint32_t height) {
  Bytes png = makePng();
  putBigEndian32(png, 16, width);  // signature (8) + chunk length (4) + "IHDR" (4)
  putBigEndian32(png, 20, height);
  const Bytes header = test::pngChunk("IHDR", std::span<const std::uint8_t>(png).subspan(16, 13));
  std::copy(header.begin(), header.end(), png.begin() + 8);
  return png;
}

// Offset of a JPEG's baseline start-of-frame marker (FF C0); its height and width follow at +5 and +7.
std::size_t startOfFrame(const Bytes& jpeg) {
  for (std::size_t index = 2; index + 1 < jpeg.size(); ++index) {
    if (jpeg[index] == 0xFF && jpeg[index + 1] == 0xC0) return index;
  }
  ADD_FAILURE() << "no SOF0 marker in the JPEG stb_image_write made";
  return 0;
}

// Deterministic garbling: flips bytes from `begin` on, one in every `every`.
Bytes garbled(Bytes bytes, std::size_t begin, std::size_t every) {
  std::uint32_t state = 12345;
  for (std::size_t index = begin; index < bytes.size(); index += every) {
    state = state * 1664525u + 1013904223u;
    bytes[index] ^= static_cast<std::uint8_t>(1u + (state >> 24) % 255u);
  }
  return bytes;
}

Bytes prefix(const Bytes& bytes, std::size_t length) { return Bytes(bytes.begin(), bytes.begin() + length); }

// The textured triangle of the fuzz harness with its texture under `textureName` (a URI, percent-encoding
// allowed); returns the .gltf path.
fs::path writeTexturedScene(const fs::path& directory, const std::string& textureUri) {
  Json document = Json::parse(fuzz::detail::texturedTriangleJson());
  document["images"][0]["uri"] = textureUri;
  writeText(directory / "textured.gltf", document.dump());
  return directory / "textured.gltf";
}

// Loads the textured scene with `texture` as its image file: the load must succeed; the image must either
// decode to a consistent size (with at most one warning, naming the file: a declared type that differs, or
// damaged JPEG data), or be the fallback checker with one warning naming the file.
struct TextureOutcome {
  bool fallback = false;
  std::uint32_t width = 0;
  std::vector<std::string> warnings;
};
TextureOutcome loadWithTexture(const fs::path& directory, const std::string& fileName, const Bytes& texture) {
  writeBytes(directory / fileName, texture);
  auto result = loadBounded(writeTexturedScene(directory, fileName));
  EXPECT_TRUE(result.ok()) << "a broken texture failed the whole load: " << result.error().message;
  if (!result) return {};
  const CpuScene& scene = result.value();
  EXPECT_EQ(scene.images.size(), 1u);
  if (scene.images.size() != 1) return {};
  const Image& image = scene.images[0];
  EXPECT_EQ(image.rgba8.size(), std::size_t{image.width} * image.height * 4);
  if (image.isFallback) {
    EXPECT_EQ(scene.warnings.size(), 1u);
    if (!scene.warnings.empty()) EXPECT_CONTAINS(scene.warnings[0], fileName);
  } else {
    EXPECT_LE(scene.warnings.size(), 1u);
    if (!scene.warnings.empty()) EXPECT_CONTAINS(scene.warnings[0], fileName);
  }
  return {image.isFallback, image.width, scene.warnings};
}

TEST(BadTextures, TheGeneratedImagesDecode) {
  const fs::path directory = scratchDirectory();
  const TextureOutcome png = loadWithTexture(directory, "gradient.png", makePng());
  EXPECT_FALSE(png.fallback);
  EXPECT_TRUE(png.warnings.empty());
  const TextureOutcome jpeg = loadWithTexture(directory, "gradient.jpg", makeJpeg());
  EXPECT_FALSE(jpeg.fallback);
  EXPECT_EQ(jpeg.width, 16u);
  EXPECT_TRUE(jpeg.warnings.empty());
  // A .jpg that is really a PNG: images are decoded by content, not by name, with one warning saying so.
  const TextureOutcome mislabelled = loadWithTexture(directory, "actually_png.jpg", makePng());
  EXPECT_FALSE(mislabelled.fallback);
  ASSERT_EQ(mislabelled.warnings.size(), 1u);
  EXPECT_CONTAINS(mislabelled.warnings[0], "the content is PNG, its file extension .jpg says JPEG");
}

TEST(BadTextures, TruncatedPngFallsBack) {
  const fs::path directory = scratchDirectory();
  const Bytes png = makePng();
  ASSERT_GT(png.size(), 60u);
  // Inside the signature, inside IHDR, just after IHDR, inside IDAT.
  for (const std::size_t length : {std::size_t{4}, std::size_t{8}, std::size_t{20}, std::size_t{33},
                                   png.size() / 2}) {
    SCOPED_TRACE(length);
    EXPECT_TRUE(loadWithTexture(directory, "truncated.png", prefix(png, length)).fallback);
  }
  // Cut after the whole zlib stream of the pixels (inside the last IDAT's CRC, or IEND's): libspng stops
  // reading where the image data ends, which zlib's checksum has verified, so these decode (libpng too);
  // loadWithTexture checks that the result is consistent either way.
  (void)loadWithTexture(directory, "no_idat_crc.png", prefix(png, png.size() - 13));
  (void)loadWithTexture(directory, "no_iend_crc.png", prefix(png, png.size() - 4));
}

TEST(BadTextures, GarbledPngFallsBackOrDecodes) {
  const fs::path directory = scratchDirectory();
  const Bytes png = makePng();
  // Garbled compressed data: zlib's checks reject most of it; whatever decodes must be consistent.
  for (const std::size_t every : {std::size_t{1}, std::size_t{3}, std::size_t{17}}) {
    SCOPED_TRACE(every);
    (void)loadWithTexture(directory, "garbled.png", garbled(png, 41, every));
  }
  // A garbled IHDR: invalid bit depth, colour type, interlace method.
  for (const std::size_t field : {std::size_t{24}, std::size_t{25}, std::size_t{28}}) {
    Bytes broken = png;
    broken[field] = 77;
    SCOPED_TRACE(field);
    EXPECT_TRUE(loadWithTexture(directory, "bad_header.png", broken).fallback);
  }
}

TEST(BadTextures, HugeOrEmptyPngHeadersFallBackWithoutAllocating) {
  const fs::path directory = scratchDirectory();
  // 100000 x 100000 RGBA would be 40 GB: refused from the header, before any allocation, as are the sides
  // past 16384, the sides of 0 and 8192 x 8192 from a file of a few hundred bytes (the decode budget,
  // scene/image_decoding.h).
  for (const auto& [width, height] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {100000, 100000}, {0x7FFFFFFF, 1}, {1, 0x7FFFFFFF}, {0, 16}, {16, 0}, {8192, 8192}}) {
    SCOPED_TRACE(fmt::format("{}x{}", width, height));
    EXPECT_TRUE(loadWithTexture(directory, "huge.png", pngClaiming(width, height)).fallback);
  }
}

TEST(BadTextures, TruncatedAndGarbledJpegNeverCrash) {
  const fs::path directory = scratchDirectory();
  const Bytes jpeg = makeJpeg();
  const std::size_t frame = startOfFrame(jpeg);
  ASSERT_GT(frame, 0u);
  // Up to and into the frame header: nothing to decode, the checker replaces it.
  for (const std::size_t length : {std::size_t{2}, std::size_t{3}, frame, frame + 6}) {
    SCOPED_TRACE(length);
    EXPECT_TRUE(loadWithTexture(directory, "truncated.jpg", prefix(jpeg, length)).fallback);
  }
  // Inside the entropy-coded scan, libjpeg-turbo fills the rest and warns: the documented result is an
  // image of the right size (damaged) with one warning, not a failure. Either way, no crash.
  for (const std::size_t length : {jpeg.size() / 2, jpeg.size() - 2}) {
    SCOPED_TRACE(length);
    const TextureOutcome outcome = loadWithTexture(directory, "cut_scan.jpg", prefix(jpeg, length));
    if (!outcome.fallback) {
      EXPECT_EQ(outcome.width, 16u);
    }
  }
  for (const std::size_t every : {std::size_t{2}, std::size_t{11}, std::size_t{64}}) {
    SCOPED_TRACE(every);
    (void)loadWithTexture(directory, "garbled.jpg", garbled(jpeg, 2, every));
  }
}

TEST(BadTextures, HugeOrEmptyJpegHeadersFallBack) {
  const fs::path directory = scratchDirectory();
  const Bytes jpeg = makeJpeg();
  const std::size_t frame = startOfFrame(jpeg);
  ASSERT_GT(frame, 0u);
  for (const auto& [width, height] : std::vector<std::pair<std::uint16_t, std::uint16_t>>{
           {65535, 65535}, {0, 16}, {16, 0}, {40000, 40000}}) {
    Bytes broken = jpeg;
    putBigEndian16(broken, frame + 5, height);
    putBigEndian16(broken, frame + 7, width);
    SCOPED_TRACE(fmt::format("{}x{}", width, height));
    const TextureOutcome outcome = loadWithTexture(directory, "huge.jpg", broken);
    // 65535^2 and 40000^2 exceed the 16384-pixel side limit; a zero side is no image.
    EXPECT_TRUE(outcome.fallback);
  }
}

TEST(BadTextures, NonUtf8TextureNames) {
  const fs::path directory = scratchDirectory();
  // Present: "tex\xFF\xFE.png" through a percent-encoded URI loads.
  writeBytes(directory / std::string("tex\xFF\xFE.png"), makePng());
  auto present = loadGltf(writeTexturedScene(directory, "tex%FF%FE.png"), {.decodeThreads = 1});
  ASSERT_TRUE(present.ok()) << present.error().message;
  EXPECT_FALSE(present->images.at(0).isFallback);
  // Absent: the fallback, and the warning names it escaped so that it stays valid UTF-8.
  auto absent = loadGltf(writeTexturedScene(directory, "gone%E9.png"), {.decodeThreads = 1});
  ASSERT_TRUE(absent.ok()) << absent.error().message;
  EXPECT_TRUE(absent->images.at(0).isFallback);
  ASSERT_EQ(absent->warnings.size(), 1u);
  EXPECT_CONTAINS(absent->warnings[0], "gone\\xE9.png");
}

// --- glTF structure: strides, counts and image bufferViews beyond what gltf_bad_input_test.cpp covers.
// One triangle (positions at 0, u16 indices at 36) as a self-contained .gltf with a data-URI buffer.
Json triangleDocument() {
  Json document = Json::parse(fuzz::detail::texturedTriangleJson());
  for (const char* key : {"materials", "textures", "images"}) document.erase(key);
  document["meshes"][0]["primitives"][0].erase("material");
  return document;
}

std::string expectError(const fs::path& directory, const Json& document, const std::string& name = "broken.gltf") {
  writeText(directory / name, document.dump());
  auto result = loadBounded(directory / name);
  EXPECT_FALSE(result.ok()) << document.dump();
  if (result.ok()) return {};
  EXPECT_CONTAINS(result.error().message, name);
  return result.error().message;
}

TEST(BadGltf, TheBaseTriangleLoads) {
  const fs::path directory = scratchDirectory();
  writeText(directory / "triangle.gltf", triangleDocument().dump());
  auto result = loadGltf(directory / "triangle.gltf");
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->triangleCount(), 1u);
}

TEST(BadGltf, OverflowingAndInvalidStrides) {
  const fs::path directory = scratchDirectory();
  for (const std::int64_t stride : {std::int64_t{1} << 31, std::int64_t{1} << 32, std::int64_t{253},
                                    std::int64_t{-12}, std::int64_t{8}}) {
    // 8 is smaller than one VEC3 float (12 bytes): elements would overlap.
    Json document = triangleDocument();
    document["bufferViews"][0]["byteStride"] = stride;
    SCOPED_TRACE(stride);
    expectError(directory, document);
  }
  // The largest legal stride with a count whose (count - 1) * stride overflows 32 bits.
  Json document = triangleDocument();
  document["bufferViews"][0]["byteStride"] = 252;
  document["accessors"][0]["count"] = (std::uint64_t{1} << 32) / 252 + 2;
  EXPECT_CONTAINS(expectError(directory, document), "accessor 0");
}

TEST(BadGltf, HugeAndNegativeCounts) {
  const fs::path directory = scratchDirectory();
  for (const Json& count : {Json(std::uint64_t{1} << 31), Json(std::uint64_t{1} << 63), Json(-3)}) {
    Json document = triangleDocument();
    document["accessors"][2]["count"] = count;  // the index accessor
    SCOPED_TRACE(count.dump());
    expectError(directory, document);
  }
  {
    // No indices at all: the documented fallback, the primitive is skipped with a warning.
    Json document = triangleDocument();
    document["accessors"][2]["count"] = 0;
    writeText(directory / "no_indices.gltf", document.dump());
    auto result = loadGltf(directory / "no_indices.gltf");
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_EQ(result->triangleCount(), 0u);
    ASSERT_FALSE(result->warnings.empty());
    EXPECT_CONTAINS(result->warnings[0], "no triangles");
  }
  // A sparse accessor claiming 2^31 substitutions.
  Json document = triangleDocument();
  document["accessors"][0]["sparse"] = Json::parse(
      R"({"count": 2147483648, "indices": {"bufferView": 2, "componentType": 5123}, "values": {"bufferView": 0}})");
  expectError(directory, document);
  // An accessor byteOffset of 2^63, and one component type that does not exist.
  Json offset = triangleDocument();
  offset["accessors"][0]["byteOffset"] = std::uint64_t{1} << 63;
  expectError(directory, offset);
  Json component = triangleDocument();
  component["accessors"][0]["componentType"] = 5124;
  expectError(directory, component);
}

// An accessor count the file cannot back (2^26 VEC3 floats, 768 MiB, from a 36-byte bufferView) is refused
// before the reader allocates anything for it (src/scene/gltf_accessors.cpp checks every range first): the
// peak resident memory grows by far less than the 1 GiB of vec4 the count would ask for. Also an accessor
// with no bufferView (zeros) whose count is beyond the documented 2^20.
TEST(BadGltf, HugeCountsAreRejectedBeforeAllocating) {
  const fs::path directory = scratchDirectory();
  Json document = triangleDocument();
  document["accessors"][0]["count"] = std::uint64_t{1} << 26;  // 2^26 VEC3 floats from a 36-byte view
  writeText(directory / "huge_count.gltf", document.dump());
  const std::uint64_t baseline = resetPeakResident();
  EXPECT_FALSE(loadGltf(directory / "huge_count.gltf").ok());
  const std::uint64_t growth = peakGrowthSince(baseline);
  EXPECT_LT(growth, kBadInputPeakGrowthLimit) << "rejecting a 1 KB file touched " << (growth >> 20) << " MiB more";

  Json zeros = triangleDocument();
  zeros["accessors"][0].erase("bufferView");
  zeros["accessors"][0]["count"] = std::uint64_t{1} << 25;
  writeText(directory / "huge_zeros.gltf", zeros.dump());
  auto zerosResult = loadBounded(directory / "huge_zeros.gltf");
  ASSERT_FALSE(zerosResult.ok());
  EXPECT_CONTAINS(zerosResult.error().message, "without a bufferView");
}

TEST(BadGltf, DataUriShorterThanItsByteLength) {
  const fs::path directory = scratchDirectory();
  Json document = triangleDocument();
  document["buffers"][0]["byteLength"] = std::uint64_t{1} << 31;  // the URI decodes to 68 bytes
  expectError(directory, document);
}

// A .glb whose BIN chunk (buffer 0) holds only the image `texture`, as bufferView 3 of byteLength
// `viewLength`; the geometry stays in a data-URI buffer (buffer 1).
Bytes glbWithImage(const Bytes& texture, std::uint64_t viewLength) {
  Json document = Json::parse(fuzz::detail::texturedTriangleJson());
  const Json geometry = document["buffers"][0];
  document["buffers"] = Json::array({Json{{"byteLength", texture.size()}}, geometry});
  for (Json& view : document["bufferViews"]) view["buffer"] = 1;
  document["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", viewLength}});
  document["images"][0] = {{"bufferView", 3}, {"mimeType", "image/png"}};
  std::string json = document.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  Bytes chunk = texture;
  while (chunk.size() % 4 != 0) chunk.push_back(0);
  const auto le32 = [](Bytes& out, std::uint32_t value) {
    for (int index = 0; index < 4; ++index) out.push_back(static_cast<std::uint8_t>(value >> (8 * index)));
  };
  Bytes out = {'g', 'l', 'T', 'F'};
  le32(out, 2);
  le32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + chunk.size()));
  le32(out, static_cast<std::uint32_t>(json.size()));
  le32(out, 0x4E4F534A);
  out.insert(out.end(), json.begin(), json.end());
  le32(out, static_cast<std::uint32_t>(chunk.size()));
  le32(out, 0x004E4942);
  out.insert(out.end(), chunk.begin(), chunk.end());
  return out;
}

TEST(BadGltf, GlbImageBufferViews) {
  const fs::path directory = scratchDirectory();
  const Bytes png = makePng();
  writeBytes(directory / "image.glb", glbWithImage(png, png.size()));
  auto good = loadBounded(directory / "image.glb");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_FALSE(good->images.at(0).isFallback);
  // A view of 2^31 bytes over a chunk of a few hundred: an error before anything reads the bytes.
  writeBytes(directory / "huge_view.glb", glbWithImage(png, std::uint64_t{1} << 31));
  auto huge = loadBounded(directory / "huge_view.glb");
  ASSERT_FALSE(huge.ok());
  EXPECT_CONTAINS(huge.error().message, "huge_view.glb");
  // The embedded image claims 100000x100000: the fallback, not a 40 GB allocation.
  writeBytes(directory / "huge_image.glb", glbWithImage(pngClaiming(100000, 100000), png.size()));
  auto claims = loadBounded(directory / "huge_image.glb");
  ASSERT_TRUE(claims.ok()) << claims.error().message;
  EXPECT_TRUE(claims->images.at(0).isFallback);
}

// --- .hdr beyond hdr_image_test.cpp: non-UTF-8 paths, headers without their pixels at the size limits.
TEST(BadHdr, NonUtf8PathsAndHeadersAtTheSizeLimit) {
  const fs::path directory = scratchDirectory();
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
  const fs::path odd = directory / std::string("sky\xFF.hdr");
  auto missing = loadHdr(odd);
  ASSERT_FALSE(missing.ok());
  EXPECT_CONTAINS(missing.error().message, "sky");
  // 32768x32768 is the largest accepted size (16 GiB of floats): with no pixels it must be refused from the
  // file's length, before the image is allocated. Likewise with a valid first run-length scanline only.
  writeText(odd, header + "-Y 32768 +X 32768\n");
  auto limit = loadHdrBounded(odd);
  ASSERT_FALSE(limit.ok());
  EXPECT_CONTAINS(limit.error().message, "truncated");
  std::string scanline = "\x02\x02\x00\x08";
  for (int channel = 0; channel < 4; ++channel) scanline += std::string("\x88\x40", 2);  // a run of 8
  writeText(directory / "one_scanline.hdr", header + "-Y 32768 +X 8\n" + scanline);
  EXPECT_FALSE(loadHdrBounded(directory / "one_scanline.hdr").ok());
  // Only a header, with CRLF line ends and without the final newline.
  writeText(directory / "crlf_header.hdr", "#?RADIANCE\r\nFORMAT=32-bit_rle_rgbe\r\n\r\n-Y 2 +X 2");
  auto crlf = loadHdr(directory / "crlf_header.hdr");
  ASSERT_FALSE(crlf.ok());
  EXPECT_CONTAINS(crlf.error().message, "crlf_header.hdr");
}

// --- the `salamander` binary on bad files: a non-zero exit status and a message naming the file, or the
// documented fallback (exit 0 with a warning). It runs on lavapipe with no display (headless).
struct ProcessRun {
  int exitCode = -1;
  bool crashed = false;  // killed by a signal (abort, segfault) or by the timeout
  std::string output;    // stdout and stderr together
};

// The unit tests run as <build>/tests/unit_tests; the application is <build>/salamander. Absent in the
// sanitizer build, which builds the unit tests only: the tests below skip there.
fs::path salamanderBinary() {
  std::error_code code;
  const fs::path self = fs::read_symlink("/proc/self/exe", code);
  return code ? fs::path{} : self.parent_path().parent_path() / "salamander";
}

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char character : text) quoted += character == '\'' ? std::string("'\\''") : std::string(1, character);
  return quoted + "'";
}

ProcessRun runSalamander(const std::vector<std::string>& arguments) {
  std::string lavapipe;
  std::error_code code;
  for (const auto& entry : fs::directory_iterator("/usr/share/vulkan/icd.d", code)) {
    if (entry.path().filename().string().rfind("lvp_icd", 0) == 0) lavapipe = entry.path().string();
  }
  std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY LP_NUM_THREADS=2 ";
  if (!lavapipe.empty()) command += "VK_DRIVER_FILES=" + shellQuoted(lavapipe) + " ";
  command += "timeout 120 " + shellQuoted(salamanderBinary().string());
  for (const std::string& argument : arguments) command += " " + shellQuoted(argument);
  command += " 2>&1";
  ProcessRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  for (std::size_t read; (read = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) run.output.append(buffer, read);
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // `timeout` exits with 124 when time ran out and with 128 + N when the program died of signal N.
  run.crashed = !WIFEXITED(status) || run.exitCode == 124 || run.exitCode >= 128;
  return run;
}

#define SKIP_WITHOUT_SALAMANDER()                                                                  \
  do {                                                                                             \
    if (!fs::exists(salamanderBinary())) GTEST_SKIP() << "no salamander binary beside the tests"; \
  } while (false)

void expectCleanFailure(const ProcessRun& run, const std::string& named) {
  EXPECT_FALSE(run.crashed) << run.output;
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_CONTAINS(run.output, named);
}

const std::vector<std::string> kFastRender = {"--headless", "--size", "32x32", "--frames", "1", "--env-size", "16",
                                              "--shadow-resolution", "64"};

std::vector<std::string> fastRender(std::vector<std::string> arguments, const fs::path& output) {
  arguments.insert(arguments.end(), kFastRender.begin(), kFastRender.end());
  arguments.insert(arguments.end(), {"--out", output.string()});
  return arguments;
}

TEST(CommandLine, BadScenesExitNonZeroNamingTheFile) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  expectCleanFailure(runSalamander({(directory / "missing.gltf").string(), "--headless"}), "missing.gltf");
  expectCleanFailure(runSalamander({(directory / std::string("caf\xE9.glb")).string(), "--headless"}),
                     "caf\\xE9.glb");
  writeBytes(directory / "truncated.glb", prefix(glbWithImage(makePng(), 200), 40));
  expectCleanFailure(runSalamander({(directory / "truncated.glb").string(), "--headless"}), "truncated.glb");
  Json stride = triangleDocument();
  stride["bufferViews"][0]["byteStride"] = std::uint64_t{1} << 31;
  writeText(directory / "stride.gltf", stride.dump());
  expectCleanFailure(runSalamander({(directory / "stride.gltf").string(), "--headless"}), "stride.gltf");
  expectCleanFailure(runSalamander({directory.string(), "--headless"}), "directory");
}

TEST(CommandLine, BadEnvironmentsExitNonZeroNamingTheFile) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  writeText(directory / "header_only.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n");
  const std::string headerOnly = (directory / "header_only.hdr").string();
  expectCleanFailure(runSalamander(fastRender({"--env", headerOnly}, directory / "out.png")), "header_only.hdr");
  expectCleanFailure(runSalamander({"ibl", "--env", headerOnly, "--out", (directory / "ibl").string()}),
                     "header_only.hdr");
  expectCleanFailure(runSalamander(fastRender({"--env", (directory / std::string("sky\xFF.hdr")).string()},
                                              directory / "out.png")),
                     "sky");
}

TEST(CommandLine, BrokenTexturesAndEmptyScenesRenderWithAWarning) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  writeBytes(directory / "broken.png", pngClaiming(100000, 100000));
  const ProcessRun textured = runSalamander(fastRender({writeTexturedScene(directory, "broken.png").string()},
                                                directory / "textured.png"));
  EXPECT_EQ(textured.exitCode, 0) << textured.output;
  EXPECT_CONTAINS(textured.output, "broken.png");
  EXPECT_CONTAINS(textured.output, "checker");
  EXPECT_TRUE(fs::exists(directory / "textured.png"));
  Json empty = triangleDocument();
  empty["nodes"] = Json::parse(R"([{"name": "nothing here"}])");
  writeText(directory / "empty.gltf", empty.dump());
  const ProcessRun nothing = runSalamander(fastRender({(directory / "empty.gltf").string()}, directory / "empty.png"));
  EXPECT_EQ(nothing.exitCode, 0) << nothing.output;
  EXPECT_CONTAINS(nothing.output, "no triangles");
}

TEST(CommandLine, GpuMemoryExhaustionExitsWithAMessage) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  const ProcessRun run = runSalamander(fastRender({"--memory-cap-mb", "1"}, directory / "out.png"));
  EXPECT_FALSE(run.crashed) << run.output;
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_CONTAINS(run.output, "GPU memory exhausted");
}

// --animation is checked against the file's animations; --time must be finite; --stats reports the pose.
// Anti-aliasing options (issue 16): --supersample renders N accumulated frames headless and refuses what it
// cannot combine with (--aa taa among them); --aa takes taa, fxaa or none; TAA (the default) renders
// renderer::kTaaStillFrames frames headless without --frames and lists its passes in the statistics.
TEST(CommandLine, AntiAliasingOptions) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  const std::vector<std::string> small = {"--size", "32x32", "--env-size", "16", "--shadow-resolution", "64"};
  auto with = [&](std::vector<std::string> arguments) {
    arguments.insert(arguments.end(), small.begin(), small.end());
    arguments.insert(arguments.end(), {"--out", (directory / "out.png").string()});
    return arguments;
  };
  const ProcessRun supersampled = runSalamander(with({"--headless", "--supersample", "3", "--aa", "fxaa", "--sample-viewer"}));
  ASSERT_EQ(supersampled.exitCode, 0) << supersampled.output;
  EXPECT_CONTAINS(supersampled.output, "rendered 3 frames");
  EXPECT_CONTAINS(supersampled.output, "accumulate");
  EXPECT_CONTAINS(supersampled.output, "fxaa");
  EXPECT_TRUE(fs::exists(directory / "out.png"));
  expectCleanFailure(runSalamander(with({"--headless", "--supersample", "2", "--frames", "2"})), "--frames");
  expectCleanFailure(runSalamander(with({"--supersample", "2"})), "--headless");
  expectCleanFailure(runSalamander(with({"--headless", "--supersample", "0"})), "--supersample");
  expectCleanFailure(runSalamander(with({"--headless", "--aa", "smaa"})), "--aa smaa");
  expectCleanFailure(runSalamander(with({"--headless", "--supersample", "2", "--aa", "taa"})), "--aa taa");
  const ProcessRun temporal = runSalamander(with({"--headless"}));
  ASSERT_EQ(temporal.exitCode, 0) << temporal.output;
  EXPECT_CONTAINS(temporal.output, "rendered 32 frames");
  EXPECT_CONTAINS(temporal.output, "camera motion");
  EXPECT_CONTAINS(temporal.output, "taa");
  const ProcessRun viewer = runSalamander(with({"--headless", "--sample-viewer"}));
  ASSERT_EQ(viewer.exitCode, 0) << viewer.output;
  EXPECT_CONTAINS(viewer.output, "rendered 4 frames");  // --sample-viewer: no TAA, today's 4 frames
  EXPECT_EQ(viewer.output.find("camera motion"), std::string::npos) << viewer.output;
  const ProcessRun motion = runSalamander(with({"--headless", "--view", "motion", "--frames", "8"}));
  ASSERT_EQ(motion.exitCode, 0) << motion.output;
  EXPECT_CONTAINS(motion.output, "motion view");
}

TEST(CommandLine, AnimationOptions) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  const std::string scene = (fs::path(SALAMANDER_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "gltf" /
                             "animated_linear.gltf").string();
  const ProcessRun outOfRange = runSalamander(fastRender({scene, "--animation", "3"}, directory / "out.png"));
  expectCleanFailure(outOfRange, "animated_linear.gltf");
  EXPECT_CONTAINS(outOfRange.output, "index 3 is out of range (the scene has 1 animations: 0 'linear')");
  expectCleanFailure(runSalamander(fastRender({scene, "--animation", "walk"}, directory / "out.png")), "walk");
  expectCleanFailure(runSalamander(fastRender({scene, "--time", "inf"}, directory / "out.png")), "--time");
  const ProcessRun posed = runSalamander(fastRender(
      {scene, "--animation", "linear", "--time", "0.3", "--stats", (directory / "stats.json").string()}, directory / "out.png"));
  ASSERT_EQ(posed.exitCode, 0) << posed.output;
  const Json stats = Json::parse(std::ifstream(directory / "stats.json"));
  EXPECT_EQ(stats["animation"]["animatedNodes"], 2) << stats.dump();
  EXPECT_EQ(stats["animation"]["playing"], Json::array({0}));
  EXPECT_DOUBLE_EQ(stats["animation"]["time"].get<double>(), 0.3);
}

// A skinned and instanced file through the CLI: --stats counts the skin, its joints and the posed vertices
// and records the pose's CPU time.
TEST(CommandLine, SkinnedSceneStatistics) {
  SKIP_WITHOUT_SALAMANDER();
  const fs::path directory = scratchDirectory();
  const std::string scene = (fs::path(SALAMANDER_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "gltf" /
                             "skinned_instanced.glb").string();
  // Three frames: the first frames' timestamps are read back by the later ones.
  std::vector<std::string> arguments = fastRender({scene, "--time", "0.5", "--stats", (directory / "stats.json").string()},
                                                  directory / "out.png");
  const auto frames = std::find(arguments.begin(), arguments.end(), "--frames");
  ASSERT_NE(frames, arguments.end());
  *(frames + 1) = "3";
  const ProcessRun posed = runSalamander(arguments);
  ASSERT_EQ(posed.exitCode, 0) << posed.output;
  const Json stats = Json::parse(std::ifstream(directory / "stats.json"));
  const Json& animation = stats["animation"];
  EXPECT_EQ(animation["skins"], 1) << stats.dump();
  EXPECT_EQ(animation["joints"], 2);
  EXPECT_EQ(animation["skinnedInstances"], 1);
  EXPECT_EQ(animation["morphedInstances"], 0);
  EXPECT_EQ(animation["posedVertices"], 3);
  EXPECT_TRUE(animation["cpuPoseMs"].is_array());
  bool timed = false;
  for (const Json& pass : stats["gpuPassesMs"]) timed = timed || pass.value("name", "") == "skinning";
  EXPECT_TRUE(timed) << "the skinning pass is in the per-pass table";
}

// --- the fuzzers' committed inputs, replayed through the same harness the fuzz targets run.
TEST(FuzzRegressions, ReplayCommittedInputs) {
  const fs::path fuzzDirectory = fs::path(SALAMANDER_SOURCE_DIR) / "tests" / "fuzz";
  ASSERT_TRUE(fs::is_directory(fuzzDirectory / "corpus")) << fuzzDirectory;
  const fs::path directory = scratchDirectory();
  std::size_t replayed = 0;
  for (const fuzz::Target target : {fuzz::Target::Gltf, fuzz::Target::Image, fuzz::Target::Hdr}) {
    for (const char* kind : {"corpus", "regressions"}) {
      const fs::path inputs = fuzzDirectory / kind / fuzz::targetName(target);
      if (!fs::is_directory(inputs)) continue;
      for (const auto& entry : fs::directory_iterator(inputs)) {
        if (!entry.is_regular_file() || entry.path().extension() == ".md") continue;
        std::ifstream stream(entry.path(), std::ios::binary);
        const Bytes bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
        const std::uint64_t baseline = resetPeakResident();
        EXPECT_EQ(fuzz::runInput(target, bytes, directory), "") << entry.path();
        const std::uint64_t growth = peakGrowthSince(baseline);
        EXPECT_LT(growth, kBadInputPeakGrowthLimit)
            << entry.path() << " raised the peak resident memory by " << (growth >> 20) << " MiB";
        ++replayed;
      }
    }
  }
  EXPECT_GE(replayed, 10u);
}

}  // namespace
}  // namespace salamander::scene
