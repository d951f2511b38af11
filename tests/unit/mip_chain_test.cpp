// CPU mip chains (src/scene/mip_chain.h) against values worked out by hand: sRGB averaged in linear light,
// linear data averaged as bytes, odd sizes through footprint weights (5x3 -> 2x1 -> 1x1), the level sizes
// the GPU's blit path made, exact sRGB rounding, and which colour spaces the materials ask for.
#include "scene/mip_chain.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace salamander::scene {
namespace {

using Bytes = std::vector<std::uint8_t>;

// An RGBA8 image from one (r, g, b, a) per texel, row by row.
Bytes texels(std::initializer_list<std::array<std::uint8_t, 4>> values) {
  Bytes bytes;
  for (const auto& texel : values) bytes.insert(bytes.end(), texel.begin(), texel.end());
  return bytes;
}

TEST(MipChain, SizesHalveDownToOneLikeTheBlits) {
  EXPECT_EQ(mipLevelCount(1, 1), 1u);
  EXPECT_EQ(mipLevelCount(1024, 1024), 11u);
  EXPECT_EQ(mipLevelCount(1024, 512), 11u);
  EXPECT_EQ(mipLevelCount(5, 3), 3u);
  EXPECT_EQ(mipChainBytes(1, 1), 0u);
  const std::vector<MipLevel> odd = mipLevelsBelowZero(5, 3);
  ASSERT_EQ(odd.size(), 2u);
  EXPECT_EQ(odd[0].width, 2u);
  EXPECT_EQ(odd[0].height, 1u);
  EXPECT_EQ(odd[0].offset, 0u);
  EXPECT_EQ(odd[1].width, 1u);
  EXPECT_EQ(odd[1].height, 1u);
  EXPECT_EQ(odd[1].offset, 8u);
  EXPECT_EQ(mipChainBytes(5, 3), 12u);
  // Non-square: 1024x512 ends 2x1 -> 1x1; every level floor(previous / 2), at least 1.
  const std::vector<MipLevel> wide = mipLevelsBelowZero(1024, 512);
  ASSERT_EQ(wide.size(), 10u);
  EXPECT_EQ(wide[8].width, 2u);
  EXPECT_EQ(wide[8].height, 1u);
  EXPECT_EQ(wide[9].width, 1u);
  EXPECT_EQ(wide[9].height, 1u);
  EXPECT_EQ(mipChainBytes(1024, 512), (512u * 256 + 256 * 128 + 128 * 64 + 64 * 32 + 32 * 16 + 16 * 8 + 8 * 4 + 4 * 2 +
                                       2 * 1 + 1) * 4);
}

TEST(MipChain, SrgbAveragesInLinearLight) {
  // Black and white in a checker: half the light, which sRGB encodes as 188 (0.7354 * 255 = 187.5); a byte
  // average would give 128, visibly darker. Alpha is linear: 0 and 255 average to 127.5, rounded up.
  const Bytes image = texels({{0, 0, 0, 0}, {255, 255, 255, 255}, {255, 255, 255, 255}, {0, 0, 0, 0}});
  EXPECT_EQ(generateMipChain(2, 2, image, ColorSpace::Srgb), (Bytes{188, 188, 188, 128}));
  // Linear data (normals, metallic-roughness, occlusion): the bytes themselves.
  EXPECT_EQ(generateMipChain(2, 2, image, ColorSpace::Linear), (Bytes{128, 128, 128, 128}));
  // Mid grey in sRGB stays itself; one channel at a time.
  const Bytes mixed = texels({{10, 200, 50, 255}, {10, 200, 50, 255}, {10, 200, 50, 255}, {10, 200, 50, 255}});
  EXPECT_EQ(generateMipChain(2, 2, mixed, ColorSpace::Srgb), (Bytes{10, 200, 50, 255}));
}

TEST(MipChain, LinearDataAveragesBytesRoundingHalfUp) {
  const Bytes image = texels({{10, 0, 1, 2}, {20, 0, 0, 2}, {30, 255, 0, 2}, {41, 0, 0, 3}});
  // (10+20+30+41)/4 = 25.25 -> 25; 255/4 = 63.75 -> 64; 1/4 -> 0; 9/4 = 2.25 -> 2.
  EXPECT_EQ(generateMipChain(2, 2, image, ColorSpace::Linear), (Bytes{25, 64, 0, 2}));
  const Bytes half = texels({{0, 0, 0, 0}, {1, 2, 3, 6}, {1, 0, 0, 0}, {0, 0, 3, 0}});
  // 2/4 = 0.5 -> 1, 2/4 -> 1, 6/4 = 1.5 -> 2, 6/4 -> 2.
  EXPECT_EQ(generateMipChain(2, 2, half, ColorSpace::Linear), (Bytes{1, 1, 2, 2}));
}

TEST(MipChain, OddSizesWeighEveryTexelByItsFootprint) {
  // 5x3 -> 2x1: each destination texel covers 2.5 columns (weights 0.4, 0.4, 0.2 and 0.2, 0.4, 0.4) and
  // all 3 rows (1/3 each). Red is 10 * column, green 30 * row, blue 255 in the middle column only.
  Bytes image;
  for (std::uint8_t row = 0; row < 3; ++row) {
    for (std::uint8_t column = 0; column < 5; ++column) {
      image.insert(image.end(), {static_cast<std::uint8_t>(10 * column), static_cast<std::uint8_t>(30 * row),
                                 static_cast<std::uint8_t>(column == 2 ? 255 : 0), 255});
    }
  }
  const Bytes chain = generateMipChain(5, 3, image, ColorSpace::Linear);
  ASSERT_EQ(chain.size(), 12u);
  // Level 1: red 0.4*0 + 0.4*10 + 0.2*20 = 8 and 0.2*20 + 0.4*30 + 0.4*40 = 32; green (0+30+60)/3 = 30;
  // blue 0.2 * 255 = 51 on both sides (the middle column is shared, not dropped).
  EXPECT_EQ(Bytes(chain.begin(), chain.begin() + 8), (Bytes{8, 30, 51, 255, 32, 30, 51, 255}));
  // Level 2 (2x1 -> 1x1): the mean of the two, which is the mean of the whole image (red 20, blue 51).
  EXPECT_EQ(Bytes(chain.begin() + 8, chain.end()), (Bytes{20, 30, 51, 255}));

  // sRGB through the same weights, in linear light: 3x1 -> 1x1 of black, white, black is a third of the
  // light, encoded 156 (0.3333 linear = 0.6125 encoded = 156.2).
  const Bytes thirds = texels({{0, 0, 0, 255}, {255, 255, 255, 255}, {0, 0, 0, 255}});
  EXPECT_EQ(generateMipChain(3, 1, thirds, ColorSpace::Srgb), (Bytes{156, 156, 156, 255}));
  // A side already 1 stays 1 while the other halves: 4x1 -> 2x1 -> 1x1.
  const Bytes row = texels({{0, 0, 0, 0}, {2, 0, 0, 0}, {4, 0, 0, 0}, {6, 0, 0, 0}});
  EXPECT_EQ(generateMipChain(4, 1, row, ColorSpace::Linear), (Bytes{1, 0, 0, 0, 5, 0, 0, 0, 3, 0, 0, 0}));
}

TEST(MipChain, SrgbEncodingRoundsExactly) {
  for (int code = 0; code < 256; ++code) {
    EXPECT_EQ(linearToSrgb(srgbToLinear(static_cast<std::uint8_t>(code))), code);
  }
  // Against the transfer function in double precision, away from the exact half-way points.
  int compared = 0;
  for (int step = 0; step <= 100000; ++step) {
    const double linear = step / 100000.0;
    const double encoded = (linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055) * 255.0;
    if (std::abs(encoded - std::floor(encoded) - 0.5) < 1e-3) continue;
    EXPECT_EQ(linearToSrgb(static_cast<float>(linear)), static_cast<int>(std::lround(encoded))) << linear;
    ++compared;
  }
  EXPECT_GT(compared, 99000);
  EXPECT_EQ(linearToSrgb(-1.0f), 0);
  EXPECT_EQ(linearToSrgb(2.0f), 255);
  EXPECT_EQ(linearToSrgb(std::nanf("")), 0);
}

TEST(MipChain, GenerateMipChainsFillsOnlyWhatIsAskedAndMissing) {
  Image image{.name = "grey", .width = 4, .height = 4, .rgba8 = Bytes(64, 100)};
  generateMipChains(image, colorSpaceBit(ColorSpace::Linear));
  EXPECT_TRUE(image.mipChain(ColorSpace::Srgb).empty());
  EXPECT_EQ(image.mipChain(ColorSpace::Linear), Bytes(mipChainBytes(4, 4), 100));
  image.mipChain(ColorSpace::Linear)[0] = 7;  // already made: left alone
  generateMipChains(image, kAllColorSpaces);
  EXPECT_EQ(image.mipChain(ColorSpace::Linear)[0], 7);
  EXPECT_EQ(image.mipChain(ColorSpace::Srgb), Bytes(mipChainBytes(4, 4), 100));
}

TEST(MipChain, ColorSpacesFollowTheMaterialSlots) {
  // Image 0: base colour of one material, normal map of another (both colour spaces); image 1: emissive
  // (sRGB); image 2: occlusion and metallic-roughness (linear); image 3: unused; texture 4 has no image.
  const std::vector<Texture> textures{{.image = 0}, {.image = 1}, {.image = 2}, {.image = 0}, {.image = -1}};
  std::vector<Material> materials(3);
  materials[0].baseColor.texture = 0;
  materials[0].emissive.texture = 1;
  materials[1].normal.texture = 3;
  materials[1].occlusion.texture = 2;
  materials[2].metallicRoughness.texture = 2;
  materials[2].baseColor.texture = 4;
  materials[2].emissive.texture = 99;  // out of range: ignored here (validateScene reports it)
  const std::vector<ColorSpaces> spaces = imageColorSpaces(materials, textures, 4);
  ASSERT_EQ(spaces.size(), 4u);
  EXPECT_EQ(spaces[0], kAllColorSpaces);
  EXPECT_EQ(spaces[1], colorSpaceBit(ColorSpace::Srgb));
  EXPECT_EQ(spaces[2], colorSpaceBit(ColorSpace::Linear));
  EXPECT_EQ(spaces[3], 0);
}

}  // namespace
}  // namespace salamander::scene
