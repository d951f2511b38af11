// scene/image_decoding.h and scene/image_format.h: every PNG colour type and bit depth (tRNS, 16-bit,
// Adam7), JPEG (baseline, progressive, grey, CMYK, damaged) and lossless WebP decode to the pixels they
// hold; formats glTF does not allow and sizes past the documented limits are refused with a message.
// The inputs are made here (tests/support/test_images.h). The loader-level behaviour (fallback checker,
// one warning, nothing allocated for a refused image) is in gltf_textures_test.cpp.
#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <string>

#include "scene/image_decoding.h"
#include "scene/image_format.h"
#include "support/test_images.h"
#include "unit/peak_resident.h"
#include "support/test_scratch.h"

namespace salamander::scene {
namespace {

using test::Bytes;
using Rgba = std::array<int, 4>;

Bytes bytesOf(std::string_view text) { return Bytes(text.begin(), text.end()); }

// Host-endian 16-bit samples as the bytes libspng's encoder takes.
Bytes samples16(std::initializer_list<std::uint16_t> values) {
  Bytes bytes(values.size() * 2);
  std::memcpy(bytes.data(), std::data(values), bytes.size());
  return bytes;
}

DecodedImage decoded(const Bytes& bytes, std::uint32_t width, std::uint32_t height) {
  Result<DecodedImage> result = decodeImage(bytes);
  EXPECT_TRUE(result.ok()) << result.error().message;
  if (!result) return {};
  EXPECT_EQ(result->width, width);
  EXPECT_EQ(result->height, height);
  EXPECT_EQ(result->rgba8.size(), std::size_t{width} * height * 4);
  EXPECT_EQ(result->note, "");
  return std::move(result).value();
}

std::string refusal(const Bytes& bytes) {
  Result<DecodedImage> result = decodeImage(bytes);
  EXPECT_FALSE(result.ok());
  return result.ok() ? std::string() : result.error().message;
}

std::vector<Rgba> texels(const DecodedImage& image) {
  std::vector<Rgba> out;
  for (std::size_t index = 0; index + 3 < image.rgba8.size(); index += 4) {
    out.push_back({image.rgba8[index], image.rgba8[index + 1], image.rgba8[index + 2], image.rgba8[index + 3]});
  }
  return out;
}

Bytes png(std::uint32_t width, std::uint32_t height, std::uint8_t colorType, std::uint8_t bitDepth,
          const Bytes& samples, std::vector<std::uint16_t> transparency = {},
          std::vector<std::array<std::uint8_t, 3>> palette = {}) {
  return test::encodePng({.width = width, .height = height, .colorType = colorType, .bitDepth = bitDepth,
                          .palette = std::move(palette), .transparency = std::move(transparency)},
                         samples);
}

TEST(ImageFormats, SignaturesMimeTypesAndExtensions) {
  const auto formatOf = [](std::string_view text) { return detectImageFormat(bytesOf(text)); };
  using namespace std::string_view_literals;
  EXPECT_EQ(formatOf("\x89PNG\r\n\x1A\n...."sv), ImageFormat::Png);
  EXPECT_EQ(formatOf("\x89PNG"sv), ImageFormat::Unknown);  // a signature cut short is nothing
  EXPECT_EQ(formatOf("\xFF\xD8\xFF\xE0"sv), ImageFormat::Jpeg);
  EXPECT_EQ(formatOf("RIFF\x10\0\0\0WEBPVP8L"sv), ImageFormat::Webp);
  EXPECT_EQ(formatOf("RIFF\x10\0\0\0WAVEfmt "sv), ImageFormat::Unknown);
  EXPECT_EQ(formatOf("GIF89a\x01\0\x01\0"sv), ImageFormat::Gif);
  EXPECT_EQ(formatOf("GIF87a"sv), ImageFormat::Gif);
  EXPECT_EQ(formatOf("BM\x36\0\0\0"sv), ImageFormat::Bmp);
  EXPECT_EQ(formatOf("8BPS\0\x01"sv), ImageFormat::Psd);
  EXPECT_EQ(formatOf("#?RADIANCE\n"sv), ImageFormat::RadianceHdr);
  EXPECT_EQ(formatOf("P6\n4 4\n255\n"sv), ImageFormat::Pnm);
  EXPECT_EQ(formatOf("\xABKTX 20\xBB\r\n\x1A\n"sv), ImageFormat::Ktx2);
  EXPECT_EQ(formatOf("\0\0\0\x1C" "ftypavif"sv), ImageFormat::Avif);
  EXPECT_EQ(formatOf("qoif"sv), ImageFormat::Qoi);
  EXPECT_EQ(formatOf("\0\0\x02\0\0\0\0\0"sv), ImageFormat::Unknown);  // a TGA: it has no signature
  EXPECT_EQ(detectImageFormat({}), ImageFormat::Unknown);
  EXPECT_EQ(imageFormatName(ImageFormat::Gif), "GIF");
  EXPECT_TRUE(isGltfImageFormat(ImageFormat::Webp));
  EXPECT_FALSE(isGltfImageFormat(ImageFormat::Gif));

  EXPECT_EQ(imageFormatOfMimeType("image/png"), ImageFormat::Png);
  EXPECT_EQ(imageFormatOfMimeType("IMAGE/JPEG"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatOfMimeType("image/webp"), ImageFormat::Webp);
  EXPECT_EQ(imageFormatOfMimeType("image/ktx2"), ImageFormat::Ktx2);
  EXPECT_EQ(imageFormatOfMimeType("application/octet-stream"), ImageFormat::Unknown);
  EXPECT_EQ(imageFormatOfExtension(".PNG"), ImageFormat::Png);
  EXPECT_EQ(imageFormatOfExtension(".jpeg"), ImageFormat::Jpeg);
  EXPECT_EQ(imageFormatOfExtension(".gif"), ImageFormat::Gif);
  EXPECT_EQ(imageFormatOfExtension(".bin"), ImageFormat::Unknown);
  EXPECT_EQ(imageFormatOfExtension(""), ImageFormat::Unknown);
}

TEST(ImageDecoding, OtherFormatsAreRefusedNamingThem) {
  EXPECT_CONTAINS(refusal(bytesOf(std::string("GIF89a\x01\0\x01\0\0\0\0;", 14))), "a GIF image");
  EXPECT_CONTAINS(refusal(bytesOf("BM\x36\0\0\0")), "a BMP image");
  EXPECT_CONTAINS(refusal(bytesOf("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n")), "a Radiance HDR image");
  EXPECT_CONTAINS(refusal(bytesOf("8BPS")), "glTF allows PNG, JPEG and WebP");
  EXPECT_CONTAINS(refusal(bytesOf("hello, world")), "first bytes 68 65 6C 6C 6F 2C 20 77");
  EXPECT_CONTAINS(refusal({}), "no image data");
}

TEST(ImageDecoding, TheLimits) {
  EXPECT_EQ(decodeBudgetBytes(0), kMinimumDecodeBudgetBytes);
  EXPECT_EQ(decodeBudgetBytes(1000), kMinimumDecodeBudgetBytes);  // 4128000 < 4 MiB
  EXPECT_EQ(decodeBudgetBytes(1u << 20), (1ull << 20) * 4128);
  // From a 10-byte file: 1024x1024 (exactly 4 MiB) is allowed, one row more is not.
  EXPECT_EQ(decodeLimitProblem(ImageFormat::Png, 1024, 1024, 10), std::nullopt);
  const auto tall = decodeLimitProblem(ImageFormat::Png, 1024, 1025, 10);
  ASSERT_TRUE(tall.has_value());
  EXPECT_CONTAINS(*tall, "the PNG claims 1024x1025 pixels (4.0 MiB as RGBA8) from 10 bytes of data");
  // The side limit holds whatever the file's size; 16384 x 16384 (1 GiB) needs a file of 260 KB.
  EXPECT_EQ(decodeLimitProblem(ImageFormat::Jpeg, 16384, 16384, 300'000), std::nullopt);
  EXPECT_TRUE(decodeLimitProblem(ImageFormat::Jpeg, 16384, 16384, 200'000).has_value());
  const auto wide = decodeLimitProblem(ImageFormat::Jpeg, 16385, 1, std::size_t{1} << 30);
  ASSERT_TRUE(wide.has_value());
  EXPECT_CONTAINS(*wide, "the JPEG claims 16385x1 pixels, more than 16384 per side");
  const auto empty = decodeLimitProblem(ImageFormat::Webp, 0, 5, 100);
  ASSERT_TRUE(empty.has_value());
  EXPECT_CONTAINS(*empty, "no image");
}

TEST(PngDecoding, GreyAtEveryBitDepthScalesToEightBits) {
  // 1 bit: 1 0 1 1 0 0 1 0; 2 bits: 0 1 2 3; 4 bits: 0 15 7 10; 8 bits as they are.
  EXPECT_EQ(texels(decoded(png(8, 1, 0, 1, {0b10110010}), 8, 1)),
            (std::vector<Rgba>{{255, 255, 255, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}, {255, 255, 255, 255},
                               {0, 0, 0, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}, {0, 0, 0, 255}}));
  EXPECT_EQ(texels(decoded(png(4, 1, 0, 2, {0x1B}), 4, 1)),
            (std::vector<Rgba>{{0, 0, 0, 255}, {85, 85, 85, 255}, {170, 170, 170, 255}, {255, 255, 255, 255}}));
  EXPECT_EQ(texels(decoded(png(4, 1, 0, 4, {0x0F, 0x7A}), 4, 1)),
            (std::vector<Rgba>{{0, 0, 0, 255}, {255, 255, 255, 255}, {119, 119, 119, 255}, {170, 170, 170, 255}}));
  EXPECT_EQ(texels(decoded(png(3, 1, 0, 8, {0, 128, 255}), 3, 1)),
            (std::vector<Rgba>{{0, 0, 0, 255}, {128, 128, 128, 255}, {255, 255, 255, 255}}));
  // 16 bits keep the high byte (0x12FF is 18, not the rounded 19), as libpng's strip_16 and stb_image did.
  EXPECT_EQ(texels(decoded(png(2, 1, 0, 16, samples16({0x12FF, 0xFF00})), 2, 1)),
            (std::vector<Rgba>{{0x12, 0x12, 0x12, 255}, {255, 255, 255, 255}}));
}

TEST(PngDecoding, GreyAlphaRgbAndRgbaAtEightAndSixteenBits) {
  EXPECT_EQ(texels(decoded(png(2, 1, 4, 8, {10, 20, 30, 40}), 2, 1)),
            (std::vector<Rgba>{{10, 10, 10, 20}, {30, 30, 30, 40}}));
  EXPECT_EQ(texels(decoded(png(1, 1, 4, 16, samples16({0xAB12, 0x34FF})), 1, 1)),
            (std::vector<Rgba>{{0xAB, 0xAB, 0xAB, 0x34}}));
  EXPECT_EQ(texels(decoded(png(2, 1, 2, 8, {1, 2, 3, 4, 5, 6}), 2, 1)),
            (std::vector<Rgba>{{1, 2, 3, 255}, {4, 5, 6, 255}}));
  EXPECT_EQ(texels(decoded(png(1, 1, 2, 16, samples16({0x1234, 0x5678, 0x9ABC})), 1, 1)),
            (std::vector<Rgba>{{0x12, 0x56, 0x9A, 255}}));
  EXPECT_EQ(texels(decoded(png(2, 1, 6, 8, {1, 2, 3, 4, 250, 251, 252, 0}), 2, 1)),
            (std::vector<Rgba>{{1, 2, 3, 4}, {250, 251, 252, 0}}));
  EXPECT_EQ(texels(decoded(png(1, 1, 6, 16, samples16({0x0102, 0x0304, 0x0506, 0x7F00})), 1, 1)),
            (std::vector<Rgba>{{1, 3, 5, 0x7F}}));
}

TEST(PngDecoding, PaletteAndTransparencyChunks) {
  const std::vector<std::array<std::uint8_t, 3>> palette = {{10, 20, 30}, {40, 50, 60}, {70, 80, 90}};
  // tRNS gives the first two entries' alpha; the third stays opaque.
  EXPECT_EQ(texels(decoded(png(3, 1, 3, 4, {0x01, 0x20}, {0, 128}, palette), 3, 1)),
            (std::vector<Rgba>{{10, 20, 30, 0}, {40, 50, 60, 128}, {70, 80, 90, 255}}));
  EXPECT_EQ(texels(decoded(png(3, 1, 3, 8, {2, 1, 0}, {}, palette), 3, 1)),
            (std::vector<Rgba>{{70, 80, 90, 255}, {40, 50, 60, 255}, {10, 20, 30, 255}}));
  EXPECT_EQ(texels(decoded(png(8, 1, 3, 1, {0b01000000}, {}, {palette[0], palette[1]}), 8, 1))[1],
            (Rgba{40, 50, 60, 255}));
  // Grey and RGB tRNS: the one sample value named becomes transparent (compared before scaling).
  EXPECT_EQ(texels(decoded(png(3, 1, 0, 8, {0, 128, 255}, {128}), 3, 1)),
            (std::vector<Rgba>{{0, 0, 0, 255}, {128, 128, 128, 0}, {255, 255, 255, 255}}));
  EXPECT_EQ(texels(decoded(png(4, 1, 0, 2, {0x1B}, {1}), 4, 1))[1], (Rgba{85, 85, 85, 0}));
  EXPECT_EQ(texels(decoded(png(2, 1, 2, 8, {1, 2, 3, 4, 5, 6}, {4, 5, 6}), 2, 1)),
            (std::vector<Rgba>{{1, 2, 3, 255}, {4, 5, 6, 0}}));
  EXPECT_EQ(texels(decoded(png(2, 1, 2, 16, samples16({1, 2, 3, 0x0400, 0x0500, 0x0600}), {1, 2, 3}), 2, 1)),
            (std::vector<Rgba>{{0, 0, 0, 0}, {4, 5, 6, 255}}));
}

TEST(PngDecoding, Adam7InterlacedGivesTheSamePixels) {
  constexpr std::uint32_t kWidth = 13;
  constexpr std::uint32_t kHeight = 7;
  Bytes pixels(kWidth * kHeight * 4);
  for (std::size_t index = 0; index < pixels.size(); ++index) {
    pixels[index] = static_cast<std::uint8_t>(index * 37 + 11);
  }
  const Bytes interlaced = test::encodePng(
      {.width = kWidth, .height = kHeight, .colorType = 6, .bitDepth = 8, .interlaced = true}, pixels);
  EXPECT_EQ(interlaced[28], 1);  // IHDR's interlace method
  EXPECT_EQ(decoded(interlaced, kWidth, kHeight).rgba8, pixels);
}

TEST(PngDecoding, DamagedFilesAreRefused) {
  const Bytes good = png(3, 1, 0, 8, {0, 128, 255});
  Bytes badCrc = good;
  badCrc[29] ^= 0xFF;  // IHDR's CRC
  EXPECT_CONTAINS(refusal(badCrc), "corrupt PNG");
  const Bytes cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.size() - 20));  // into IDAT
  EXPECT_CONTAINS(refusal(cut), "corrupt PNG");
  const Bytes noData = test::pngWithHeader(4, 4, 6, 8, {});
  EXPECT_CONTAINS(refusal(noData), "corrupt PNG");
  const Bytes badDepth = test::pngWithHeader(4, 4, 2, 3, {});  // RGB at 3 bits does not exist
  EXPECT_CONTAINS(refusal(badDepth), "corrupt PNG header");
}

// Why the budget is 4128:1 and not the 2048:1 one might guess from deflate's 1032:1: a uniform 8-bit grey
// PNG (an occlusion or mask texture) expands to 4 RGBA8 bytes per sample.
TEST(PngDecoding, AMaximallyCompressedGreyImageIsWithinTheBudget) {
  constexpr std::uint32_t kSide = 2048;
  const Bytes samples(std::size_t{kSide} * kSide, 200);
  const Bytes uniform = test::encodePng(
      {.width = kSide, .height = kSide, .colorType = 0, .bitDepth = 8, .compressionLevel = 9}, samples);
  const double ratio = static_cast<double>(kSide) * kSide * 4 / static_cast<double>(uniform.size());
  EXPECT_GT(ratio, 2048.0) << uniform.size() << " bytes";
  EXPECT_LT(ratio, static_cast<double>(kDecodeBudgetPerEncodedByte));
  const DecodedImage image = decoded(uniform, kSide, kSide);
  EXPECT_TRUE(std::all_of(image.rgba8.begin(), image.rgba8.end(),
                          [](std::uint8_t value) { return value == 200 || value == 255; }));
  EXPECT_EQ(texels(image).back(), (Rgba{200, 200, 200, 255}));
}

TEST(PngDecoding, AncillaryChunksPastTheLimitsFailTheImageWithoutInflatingThem) {
  // A zTXt chunk of a few KiB that inflates to 16 MiB, before the image data of a valid 4x4 PNG.
  Bytes text = bytesOf(std::string("Comment\0\0", 9));
  const Bytes inflated = test::deflate(Bytes(16u << 20, 'z'));
  text.insert(text.end(), inflated.begin(), inflated.end());
  const Bytes valid = png(4, 4, 0, 8, Bytes(16, 7));
  Bytes bomb(valid.begin(), valid.begin() + 33);  // signature + IHDR
  const Bytes chunk = test::pngChunk("zTXt", text);
  bomb.insert(bomb.end(), chunk.begin(), chunk.end());
  bomb.insert(bomb.end(), valid.begin() + 33, valid.end());
  EXPECT_EQ(texels(decoded(valid, 4, 4))[0], (Rgba{7, 7, 7, 255}));
  const std::uint64_t baseline = test::resetPeakResident();
  EXPECT_CONTAINS(refusal(bomb), "a PNG ancillary chunk (text, ICC profile, Exif) is larger than the decoder allows");
  EXPECT_LT(test::peakGrowthSince(baseline), 8u << 20);
}

// A smooth test picture (JPEG's error stays small on it): gradients in x and y, a diagonal in blue.
Bytes smoothRgb(std::uint32_t width, std::uint32_t height) {
  Bytes pixels(std::size_t{width} * height * 3);
  for (std::uint32_t y = 0; y < height; ++y) {
    for (std::uint32_t x = 0; x < width; ++x) {
      std::uint8_t* pixel = &pixels[(std::size_t{y} * width + x) * 3];
      pixel[0] = static_cast<std::uint8_t>(20 + x * 200 / width);
      pixel[1] = static_cast<std::uint8_t>(230 - y * 200 / height);
      pixel[2] = static_cast<std::uint8_t>(40 + (x + y) * 150 / (width + height));
    }
  }
  return pixels;
}

// Largest and mean absolute difference of the decoded RGB against `expected` (3 bytes a pixel), alpha 255.
struct Difference {
  int largest = 0;
  double mean = 0;
};
Difference compareRgb(const DecodedImage& image, const Bytes& expected) {
  Difference difference;
  std::size_t count = 0;
  for (std::size_t pixel = 0; pixel * 3 < expected.size() && pixel * 4 < image.rgba8.size(); ++pixel) {
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const int delta = std::abs(int{image.rgba8[pixel * 4 + channel]} - int{expected[pixel * 3 + channel]});
      difference.largest = std::max(difference.largest, delta);
      difference.mean += delta;
      ++count;
    }
    EXPECT_EQ(image.rgba8[pixel * 4 + 3], 255);
  }
  difference.mean /= static_cast<double>(std::max<std::size_t>(count, 1));
  return difference;
}

TEST(JpegDecoding, BaselineAndProgressiveMatchTheirSourceWithinJpegError) {
  constexpr std::uint32_t kWidth = 64;
  constexpr std::uint32_t kHeight = 48;
  const Bytes source = smoothRgb(kWidth, kHeight);
  for (const int subsampling : {TJSAMP_444, TJSAMP_420}) {
    for (const bool progressive : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "subsampling " << subsampling << ", progressive " << progressive);
      const Bytes jpeg = test::encodeJpeg(kWidth, kHeight, TJPF_RGB, subsampling, 95, progressive, source);
      ASSERT_NE(test::jpegStartOfFrame(jpeg), 0u);
      EXPECT_EQ(jpeg[test::jpegStartOfFrame(jpeg) + 1], progressive ? 0xC2 : 0xC0);
      const Difference difference = compareRgb(decoded(jpeg, kWidth, kHeight), source);
      // Measured with libjpeg-turbo 2.1.5: largest 3 (4:4:4) and 4 (4:2:0), mean 0.53 and 0.62.
      EXPECT_LE(difference.largest, 6);
      EXPECT_LE(difference.mean, 1.0);
    }
  }
}

TEST(JpegDecoding, GreyBecomesEqualChannels) {
  constexpr std::uint32_t kSide = 32;
  Bytes grey(kSide * kSide);
  for (std::size_t index = 0; index < grey.size(); ++index) grey[index] = static_cast<std::uint8_t>(30 + index / 8);
  const DecodedImage image =
      decoded(test::encodeJpeg(kSide, kSide, TJPF_GRAY, TJSAMP_GRAY, 95, false, grey), kSide, kSide);
  Bytes expected;
  for (const std::uint8_t value : grey) expected.insert(expected.end(), {value, value, value});
  const Difference difference = compareRgb(image, expected);
  EXPECT_LE(difference.largest, 2);  // measured: 0
  for (const Rgba& texel : texels(image)) {
    EXPECT_EQ(texel[0], texel[1]);
    EXPECT_EQ(texel[1], texel[2]);
  }
}

TEST(JpegDecoding, CmykIsConvertedAsAdobeInvertedCmyk) {
  constexpr std::uint32_t kSide = 32;
  Bytes cmyk(kSide * kSide * 4);
  Bytes expected;
  for (std::uint32_t y = 0; y < kSide; ++y) {
    for (std::uint32_t x = 0; x < kSide; ++x) {
      // Stored (inverted) values: 255 is no ink. K from 255 down to ~130 across the image.
      const std::array<int, 4> stored = {static_cast<int>(120 + x * 4), static_cast<int>(250 - y * 3), 200,
                                         static_cast<int>(255 - (x + y) * 2)};
      for (int channel = 0; channel < 4; ++channel) {
        cmyk[(y * kSide + x) * 4 + channel] = static_cast<std::uint8_t>(stored[channel]);
      }
      for (int channel = 0; channel < 3; ++channel) {
        expected.push_back(static_cast<std::uint8_t>((stored[channel] * stored[3] + 127) / 255));
      }
    }
  }
  const Bytes jpeg = test::encodeJpeg(kSide, kSide, TJPF_CMYK, TJSAMP_444, 95, false, cmyk);
  const Difference difference = compareRgb(decoded(jpeg, kSide, kSide), expected);
  EXPECT_LE(difference.largest, 5);  // measured: largest 2, mean 0.36
  EXPECT_LE(difference.mean, 1.0);
}

TEST(JpegDecoding, DamagedDataDecodesWithANoteAndBrokenHeadersAreRefused) {
  constexpr std::uint32_t kWidth = 64;
  constexpr std::uint32_t kHeight = 48;
  const Bytes jpeg = test::encodeJpeg(kWidth, kHeight, TJPF_RGB, TJSAMP_420, 90, false, smoothRgb(kWidth, kHeight));
  // Cut inside the scan: libjpeg fills the rest and warns; the image is kept with the warning as its note.
  const Bytes cut(jpeg.begin(), jpeg.begin() + static_cast<std::ptrdiff_t>(jpeg.size() * 2 / 3));
  Result<DecodedImage> damaged = decodeImage(cut);
  ASSERT_TRUE(damaged.ok()) << damaged.error().message;
  EXPECT_EQ(damaged->width, kWidth);
  EXPECT_CONTAINS(damaged->note, "damaged JPEG data (libjpeg-turbo: Premature end of JPEG file)");
  // Before the scan starts there is nothing to decode.
  const std::size_t frame = test::jpegStartOfFrame(jpeg);
  ASSERT_NE(frame, 0u);
  EXPECT_CONTAINS(refusal(Bytes(jpeg.begin(), jpeg.begin() + static_cast<std::ptrdiff_t>(frame + 6))),
                  "corrupt JPEG");
  Bytes noHeight = jpeg;
  noHeight[frame + 5] = 0;
  noHeight[frame + 6] = 0;
  EXPECT_CONTAINS(refusal(noHeight), "corrupt JPEG");
  // The header's size is checked before anything is allocated.
  Bytes huge = jpeg;
  huge[frame + 5] = 0x4E;  // 20000 = 0x4E20
  huge[frame + 6] = 0x20;
  huge[frame + 7] = 0x4E;
  huge[frame + 8] = 0x20;
  EXPECT_CONTAINS(refusal(huge), "the JPEG claims 20000x20000 pixels, more than 16384 per side");
}

TEST(WebpDecoding, LosslessIsExactAndDamageIsRefused) {
  constexpr std::uint32_t kWidth = 17;
  constexpr std::uint32_t kHeight = 9;
  Bytes pixels(kWidth * kHeight * 4);
  for (std::size_t index = 0; index < pixels.size(); ++index) pixels[index] = static_cast<std::uint8_t>(index * 29 + 3);
  const Bytes webp = test::encodeLosslessWebp(kWidth, kHeight, pixels);
  EXPECT_EQ(decoded(webp, kWidth, kHeight).rgba8, pixels);
  EXPECT_CONTAINS(refusal(Bytes(webp.begin(), webp.begin() + static_cast<std::ptrdiff_t>(webp.size() / 2))),
                  "corrupt WebP");
  EXPECT_CONTAINS(refusal(Bytes(webp.begin(), webp.begin() + 14)), "corrupt WebP header");
}

}  // namespace
}  // namespace salamander::scene
