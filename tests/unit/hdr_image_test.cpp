#include "scene/hdr_image.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "scene/equirect.h"
#include "support/test_paths.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test for generated files.
fs::path scratchDirectory() { return test::scratchDirectory("salamander_hdr"); }

fs::path writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

std::string readBytes(const fs::path& path) {
  auto bytes = readBinaryFile(path);
  return bytes ? std::string(bytes->begin(), bytes->end()) : std::string{};
}

void expectErrorNamingFile(const Result<HdrImage>& result, const fs::path& path, const std::string& fragment) {
  ASSERT_FALSE(result.ok()) << "loaded " << path;
  EXPECT_NE(result.error().message.find(path.string()), std::string::npos) << result.error().message;
  EXPECT_NE(result.error().message.find(fragment), std::string::npos) << result.error().message;
}

glm::dvec3 meanRadiance(const HdrImage& image) {
  glm::dvec3 sum{0.0};
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) sum += glm::dvec3{image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
  return sum / static_cast<double>(std::size_t{image.width} * image.height);
}

TEST(HdrEquirect, KnownDirections) {
  const auto expectUv = [](glm::vec3 direction, glm::vec2 expected) {
    const glm::vec2 uv = directionToEquirect(direction);
    EXPECT_NEAR(uv.x, expected.x, 1e-6f) << direction.x << " " << direction.y << " " << direction.z;
    EXPECT_NEAR(uv.y, expected.y, 1e-6f) << direction.x << " " << direction.y << " " << direction.z;
  };
  expectUv({0, 0, 1}, {0.5f, 0.5f});    // the panorama's centre looks along +Z
  expectUv({1, 0, 0}, {0.25f, 0.5f});   // +X a quarter from the left
  expectUv({-1, 0, 0}, {0.75f, 0.5f});  // -X three quarters
  EXPECT_NEAR(directionToEquirect({0, 1, 0}).y, 0.0f, 1e-6f);   // zenith: top row
  EXPECT_NEAR(directionToEquirect({0, -1, 0}).y, 1.0f, 1e-6f);  // nadir: bottom row
  const glm::vec2 back = directionToEquirect({0, 0, -1});       // -Z: the left/right seam
  EXPECT_NEAR(std::min(back.x, 1.0f - back.x), 0.0f, 1e-6f);
}

TEST(HdrEquirect, RoundTripsUvToDirectionToUv) {
  for (int i = 1; i < 40; ++i) {
    for (int j = 1; j < 20; ++j) {
      const glm::vec2 uv{static_cast<float>(i) / 40.0f, static_cast<float>(j) / 20.0f};
      const glm::vec3 direction = equirectToDirection(uv);
      EXPECT_NEAR(glm::length(direction), 1.0f, 1e-5f);
      const glm::vec2 back = directionToEquirect(direction);
      EXPECT_NEAR(back.x, uv.x, 1e-5f);
      EXPECT_NEAR(back.y, uv.y, 1e-5f);
    }
  }
}

TEST(HdrEquirect, RoundTripsDirectionToUvToDirection) {
  for (int i = 0; i < 200; ++i) {
    const float a = static_cast<float>(i) * 2.399963f;  // golden-angle spiral over the sphere
    const float y = 1.0f - (static_cast<float>(i) + 0.5f) / 100.0f;
    const float radius = std::sqrt(std::max(0.0f, 1.0f - y * y));
    const glm::vec3 direction{radius * std::cos(a), y, radius * std::sin(a)};
    const glm::vec3 back = equirectToDirection(directionToEquirect(direction * 3.0f));
    EXPECT_NEAR(glm::distance(back, direction), 0.0f, 1e-5f) << i;
  }
}

TEST(HdrLoad, PolyHavenFilesLoadWithPositiveFiniteMeans) {
  const fs::path venice = test::assetPath("hdri/venice_sunset_1k.hdr");
  SKIP_WITHOUT_ASSET(venice);
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(venice.parent_path())) {
    if (entry.path().extension() != ".hdr") continue;
    auto image = loadHdr(entry.path());
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, 1024u) << entry.path();
    EXPECT_EQ(image->height, 512u) << entry.path();
    ASSERT_EQ(image->rgba.size(), 1024u * 512u * 4u);
    for (std::size_t i = 0; i < image->rgba.size(); ++i) {
      ASSERT_TRUE(std::isfinite(image->rgba[i]) && image->rgba[i] >= 0.0f) << entry.path() << " float " << i;
    }
    const glm::dvec3 mean = meanRadiance(*image);
    EXPECT_GT(mean.r, 0.0) << entry.path();
    EXPECT_GT(mean.g, 0.0) << entry.path();
    EXPECT_GT(mean.b, 0.0) << entry.path();
    EXPECT_EQ(image->texel(0, 0).a, 1.0f);
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

TEST(HdrLoad, TruncatedCopiesOfARealFileAreErrors) {
  const fs::path venice = test::assetPath("hdri/venice_sunset_1k.hdr");
  SKIP_WITHOUT_ASSET(venice);
  const std::string bytes = readBytes(venice);
  ASSERT_GT(bytes.size(), 1000u);
  const fs::path directory = scratchDirectory();
  // Halfway, one byte short, and just after the header: a decoder that reads zeros past the end (stb_image,
  // which once decoded these pixels) would accept all of these, or hang.
  for (const std::size_t length : {bytes.size() / 2, bytes.size() - 1, std::size_t{120}}) {
    const fs::path path = writeBytes(directory / ("truncated_" + std::to_string(length) + ".hdr"), bytes.substr(0, length));
    expectErrorNamingFile(loadHdr(path), path, "truncated");
  }
}

TEST(HdrLoad, BadInputsAreErrorsNamingTheFile) {
  const fs::path directory = scratchDirectory();
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
  expectErrorNamingFile(loadHdr(writeBytes(directory / "empty.hdr", "")), directory / "empty.hdr", "empty");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "header_only.hdr", header)), directory / "header_only.hdr",
                        "no resolution line");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "no_pixels.hdr", header + "-Y 4 +X 16\n")),
                        directory / "no_pixels.hdr", "truncated");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "magic.hdr", "\x89PNG\r\n\x1a\nrest of a png")),
                        directory / "magic.hdr", "not a Radiance");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "huge.hdr", header + "-Y 100000 +X 100000\n")),
                        directory / "huge.hdr", "out of range");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "zero.hdr", header + "-Y 0 +X 16\n")),
                        directory / "zero.hdr", "out of range");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "garbled.hdr", header + "-Y abc +X 16\n")),
                        directory / "garbled.hdr", "resolution");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\nabcd")),
                        directory / "xyze.hdr", "xyze");
  expectErrorNamingFile(loadHdr(writeBytes(directory / "endless.hdr", "#?RADIANCE\n" + std::string(70000, 'a'))),
                        directory / "endless.hdr", "never ends");
  expectErrorNamingFile(loadHdr(directory / "missing.hdr"), directory / "missing.hdr", "no such file");
  // A run-length scanline whose dump count is 0 would never finish decoding in a naive walker (stb_image's).
  std::string zeroDump = header + "-Y 1 +X 8\n";
  zeroDump += std::string("\x02\x02\x00\x08", 4) + std::string(1, '\0');
  expectErrorNamingFile(loadHdr(writeBytes(directory / "zero_dump.hdr", zeroDump)), directory / "zero_dump.hdr",
                        "corrupt");
}

TEST(HdrLoad, ExtraHeaderLinesAndCrlfAreTolerated) {
  const fs::path directory = scratchDirectory();
  // A flat (width < 8) 2x1 image: red 1.0 and green 0.5 exactly in RGBE (exponent 129: 2^(129-136) * 128 = 1).
  const std::string pixels{"\x80\x00\x00\x81\x00\x40\x00\x81", 8};
  const std::string text = "#?RGBE\r\n# made by hand\r\nEXPOSURE=1.0\r\nSOFTWARE=some tool\r\n\r\n-Y 1 +X 2\r\n" + pixels;
  auto image = loadHdr(writeBytes(directory / "crlf.hdr", text));
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->texel(0, 0), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(image->texel(1, 0), glm::vec4(0.0f, 0.5f, 0.0f, 1.0f));
}

std::vector<float> testPattern(std::uint32_t width, std::uint32_t height) {
  std::vector<float> rgba(std::size_t{width} * height * 4);
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      float* texel = rgba.data() + (std::size_t{y} * width + x) * 4;
      // Wide dynamic range, runs (constant stretches) and noise, to exercise both RLE record kinds.
      const bool flat = x < width / 3;
      texel[0] = flat ? 0.25f : std::exp2(static_cast<float>((x * 7 + y * 3) % 40) - 20.0f);
      texel[1] = flat ? 0.25f : static_cast<float>((x * 13 + y) % 17) * 0.3f;
      texel[2] = flat ? 0.0f : 1000.0f / static_cast<float>(x + 1);
      texel[3] = 1.0f;
    }
  }
  return rgba;
}

void expectRoundTrip(std::uint32_t width, std::uint32_t height) {
  const fs::path path = scratchDirectory() / ("round_trip_" + std::to_string(width) + ".hdr");
  const std::vector<float> rgba = testPattern(width, height);
  const Status written = writeHdr(path, width, height, rgba);
  ASSERT_TRUE(written.ok()) << written.error().message;
  auto image = loadHdr(path);
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->width, width);
  ASSERT_EQ(image->height, height);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    // RGBE shares one exponent: each channel is exact to half a step of the largest one's 8-bit mantissa.
    const float largest = std::max({rgba[i], rgba[i + 1], rgba[i + 2]});
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(image->rgba[i + c], rgba[i + c], largest / 200.0f) << i << " " << c;
    EXPECT_EQ(image->rgba[i + 3], 1.0f);
  }
}

TEST(HdrWrite, RoundTripsRunLengthEncoded) { expectRoundTrip(300, 7); }
TEST(HdrWrite, RoundTripsFlatForNarrowImages) { expectRoundTrip(5, 3); }

TEST(HdrWrite, RewritingARealFileIsLossless) {
  const fs::path venice = test::assetPath("hdri/venice_sunset_1k.hdr");
  SKIP_WITHOUT_ASSET(venice);
  auto original = loadHdr(venice);
  ASSERT_TRUE(original.ok()) << original.error().message;
  const fs::path path = scratchDirectory() / "rewritten.hdr";
  ASSERT_TRUE(writeHdr(path, original->width, original->height, original->rgba).ok());
  auto rewritten = loadHdr(path);
  ASSERT_TRUE(rewritten.ok()) << rewritten.error().message;
  EXPECT_EQ(rewritten->rgba, original->rgba);
  EXPECT_LT(fs::file_size(path), fs::file_size(venice) * 11 / 10);  // compressed like the original
}

TEST(HdrWrite, RefusesBadArguments) {
  const fs::path directory = scratchDirectory();
  EXPECT_FALSE(writeHdr(directory / "zero.hdr", 0, 4, {}).ok());
  EXPECT_FALSE(writeHdr(directory / "short.hdr", 4, 4, std::vector<float>(10)).ok());
  const Status unwritable = writeHdr(directory / "no_such_dir" / "x.hdr", 1, 1, {1, 1, 1, 1});
  ASSERT_FALSE(unwritable.ok());
  EXPECT_NE(unwritable.error().message.find("x.hdr"), std::string::npos);
}

TEST(HdrLoad, BottomUpAndRightToLeftFilesAreReoriented) {
  const fs::path directory = scratchDirectory();
  const std::uint32_t width = 16, height = 4;
  const std::vector<float> rgba = testPattern(width, height);
  const fs::path path = directory / "upright.hdr";
  ASSERT_TRUE(writeHdr(path, width, height, rgba).ok());
  auto upright = loadHdr(path);
  ASSERT_TRUE(upright.ok());
  std::string bytes = readBytes(path);
  const std::size_t line = bytes.find("-Y 4 +X 16");
  ASSERT_NE(line, std::string::npos);
  bytes.replace(line, 10, "+Y 4 -X 16");  // same stream, now declared bottom-up and right-to-left
  auto flipped = loadHdr(writeBytes(directory / "flipped.hdr", bytes));
  ASSERT_TRUE(flipped.ok()) << flipped.error().message;
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      EXPECT_EQ(flipped->texel(x, y), upright->texel(width - 1 - x, height - 1 - y)) << x << "," << y;
    }
  }
}

TEST(HdrProcedural, UniformEnvironmentIsUniform) {
  const HdrImage image = makeUniformEnvironment({0.5f, 1.0f, 2.0f}, 8, 4);
  ASSERT_EQ(image.rgba.size(), 8u * 4u * 4u);
  for (std::uint32_t y = 0; y < 4; ++y) {
    for (std::uint32_t x = 0; x < 8; ++x) EXPECT_EQ(image.texel(x, y), glm::vec4(0.5f, 1.0f, 2.0f, 1.0f));
  }
}

TEST(HdrProcedural, SkyHasBlueZenithBrightHorizonDarkGroundAndSunGlow) {
  const glm::vec3 towardsSun = glm::normalize(glm::vec3{0.5f, 0.6f, 0.6f});
  const HdrImage sky = makeProceduralSky(towardsSun, 256, 128);
  ASSERT_EQ(sky.rgba.size(), 256u * 128u * 4u);
  for (float value : sky.rgba) ASSERT_TRUE(std::isfinite(value) && value >= 0.0f);
  const auto at = [&](glm::vec3 direction) {
    const glm::vec2 uv = directionToEquirect(direction);
    return glm::vec3(sky.texel(static_cast<std::uint32_t>(uv.x * 256.0f), static_cast<std::uint32_t>(uv.y * 128.0f)));
  };
  const auto luminance = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
  const glm::vec3 awayFromSun = glm::normalize(glm::vec3{-towardsSun.x, 0.0f, -towardsSun.z});
  const glm::vec3 zenith = at({0, 1, 0});
  EXPECT_GT(zenith.b, zenith.r * 2.0f);  // blue
  const glm::vec3 horizon = at(awayFromSun + glm::vec3{0, 0.02f, 0});
  EXPECT_GT(luminance(horizon), luminance(zenith) * 1.5f);  // brighter
  EXPECT_LT(horizon.b / horizon.r, zenith.b / zenith.r);    // and whiter
  const glm::vec3 ground = at({awayFromSun.x, -0.7f, awayFromSun.z});
  EXPECT_LT(luminance(ground), 0.2f);
  EXPECT_GT(luminance(ground), 0.02f);
  EXPECT_GT(luminance(at(towardsSun)), luminance(at(glm::reflect(towardsSun, glm::vec3{1, 0, 0}))) * 1.5f);
  EXPECT_LT(luminance(at(towardsSun)), 20.0f);  // no disc: the sun is lit analytically
}

}  // namespace
}  // namespace salamander::scene
