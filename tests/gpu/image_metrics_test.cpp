// The project's perceptual metric (SSIM) and error statistics on synthetic images (no GPU needed).
#include <gtest/gtest.h>

#include <random>

#include "support/image_metrics.h"

namespace salamander::test {
namespace {

LinearImage gradient(std::uint32_t size) {
  LinearImage image{size, size, std::vector<float>(size * size * 3)};
  for (std::uint32_t y = 0; y < size; ++y) {
    for (std::uint32_t x = 0; x < size; ++x) {
      for (int channel = 0; channel < 3; ++channel) {
        image.rgb[(y * size + x) * 3 + channel] = static_cast<float>(x + y * channel) / static_cast<float>(size * 3);
      }
    }
  }
  return image;
}

TEST(ImageMetrics, IdenticalImagesAreSimilarAndHaveNoError) {
  const LinearImage image = gradient(64);
  EXPECT_NEAR(structuralSimilarity(image, image), 1.0, 1e-9);
  const ErrorStatistics statistics = compareLinear(image, image);
  EXPECT_EQ(statistics.meanAbsoluteError, 0.0);
  EXPECT_GE(statistics.psnr, 100.0);
}

TEST(ImageMetrics, NoiseLowersSimilarityAndPsnrInOrder) {
  const LinearImage image = gradient(64);
  std::mt19937 random(7);
  auto noisy = [&](float amplitude) {
    LinearImage copy = image;
    std::uniform_real_distribution<float> noise(-amplitude, amplitude);
    for (float& value : copy.rgb) value = std::clamp(value + noise(random), 0.0f, 1.0f);
    return copy;
  };
  const LinearImage slight = noisy(0.01f);
  const LinearImage strong = noisy(0.2f);
  EXPECT_GT(structuralSimilarity(image, slight), structuralSimilarity(image, strong));
  EXPECT_LT(structuralSimilarity(image, strong), 0.8);
  EXPECT_GT(compareLinear(image, slight).psnr, compareLinear(image, strong).psnr);
  // PSNR of uniform noise of amplitude a is about 10 log10(3 / a^2).
  EXPECT_NEAR(compareLinear(image, strong).psnr, 10.0 * std::log10(3.0 / (0.2 * 0.2)), 1.5);
}

TEST(ImageMetrics, MaskRestrictsTheComparedPixels) {
  LinearImage a = gradient(16);
  LinearImage b = a;
  for (std::size_t index = 0; index < 8 * 3; ++index) b.rgb[index] = 1.0f;  // first 8 pixels differ
  std::vector<bool> mask(16 * 16, true);
  for (std::size_t pixel = 0; pixel < 8; ++pixel) mask[pixel] = false;
  EXPECT_EQ(compareLinear(a, b, mask).meanAbsoluteError, 0.0);
  EXPECT_GT(compareLinear(a, b).meanAbsoluteError, 0.0);
  EXPECT_GT(compareLinear(a, b).worstPercentError, compareLinear(a, b).meanAbsoluteError);
}

}  // namespace
}  // namespace salamander::test
