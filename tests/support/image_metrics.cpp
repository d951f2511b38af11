#include "support/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/check.h"
#include "output/image_file.h"

namespace salamander::test {

LinearImage fromSrgb8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba8) {
  LinearImage image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 3)};
  for (std::size_t pixel = 0; pixel < static_cast<std::size_t>(width) * height; ++pixel) {
    for (int channel = 0; channel < 3; ++channel) {
      image.rgb[pixel * 3 + channel] = output::srgbToLinear(rgba8[pixel * 4 + channel] / 255.0f);
    }
  }
  return image;
}

LinearImage fromGamma8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba8, float gamma) {
  LinearImage image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 3)};
  for (std::size_t pixel = 0; pixel < static_cast<std::size_t>(width) * height; ++pixel) {
    for (int channel = 0; channel < 3; ++channel) {
      image.rgb[pixel * 3 + channel] = std::pow(rgba8[pixel * 4 + channel] / 255.0f, gamma);
    }
  }
  return image;
}

namespace {

std::vector<float> lumaOf(const LinearImage& image) {
  std::vector<float> luma(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t pixel = 0; pixel < luma.size(); ++pixel) {
    const float r = output::linearToSrgb(std::clamp(image.rgb[pixel * 3], 0.0f, 1.0f));
    const float g = output::linearToSrgb(std::clamp(image.rgb[pixel * 3 + 1], 0.0f, 1.0f));
    const float b = output::linearToSrgb(std::clamp(image.rgb[pixel * 3 + 2], 0.0f, 1.0f));
    luma[pixel] = 0.299f * r + 0.587f * g + 0.114f * b;
  }
  return luma;
}

// Separable Gaussian blur (11 taps, sigma 1.5), clamped at the borders.
std::vector<float> blur(const std::vector<float>& input, std::uint32_t width, std::uint32_t height) {
  constexpr int kRadius = 5;
  float weights[2 * kRadius + 1];
  float sum = 0.0f;
  for (int offset = -kRadius; offset <= kRadius; ++offset) {
    weights[offset + kRadius] = std::exp(-(offset * offset) / (2.0f * 1.5f * 1.5f));
    sum += weights[offset + kRadius];
  }
  for (float& weight : weights) weight /= sum;
  std::vector<float> horizontal(input.size());
  std::vector<float> output(input.size());
  const int w = static_cast<int>(width);
  const int h = static_cast<int>(height);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float value = 0.0f;
      for (int offset = -kRadius; offset <= kRadius; ++offset) {
        value += weights[offset + kRadius] * input[static_cast<std::size_t>(y * w + std::clamp(x + offset, 0, w - 1))];
      }
      horizontal[static_cast<std::size_t>(y * w + x)] = value;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float value = 0.0f;
      for (int offset = -kRadius; offset <= kRadius; ++offset) {
        value += weights[offset + kRadius] * horizontal[static_cast<std::size_t>(std::clamp(y + offset, 0, h - 1) * w + x)];
      }
      output[static_cast<std::size_t>(y * w + x)] = value;
    }
  }
  return output;
}

}  // namespace

double structuralSimilarity(const LinearImage& a, const LinearImage& b) {
  SALAMANDER_CHECK(a.width == b.width && a.height == b.height, "SSIM needs images of one size");
  const std::vector<float> x = lumaOf(a);
  const std::vector<float> y = lumaOf(b);
  std::vector<float> xx(x.size()), yy(x.size()), xy(x.size());
  for (std::size_t index = 0; index < x.size(); ++index) {
    xx[index] = x[index] * x[index];
    yy[index] = y[index] * y[index];
    xy[index] = x[index] * y[index];
  }
  const auto meanX = blur(x, a.width, a.height);
  const auto meanY = blur(y, a.width, a.height);
  const auto meanXX = blur(xx, a.width, a.height);
  const auto meanYY = blur(yy, a.width, a.height);
  const auto meanXY = blur(xy, a.width, a.height);
  constexpr double c1 = 0.01 * 0.01;
  constexpr double c2 = 0.03 * 0.03;
  double total = 0.0;
  for (std::size_t index = 0; index < x.size(); ++index) {
    const double mx = meanX[index], my = meanY[index];
    const double varianceX = meanXX[index] - mx * mx;
    const double varianceY = meanYY[index] - my * my;
    const double covariance = meanXY[index] - mx * my;
    total += ((2 * mx * my + c1) * (2 * covariance + c2)) / ((mx * mx + my * my + c1) * (varianceX + varianceY + c2));
  }
  return total / static_cast<double>(x.size());
}

ErrorStatistics compareLinear(const LinearImage& a, const LinearImage& b, const std::vector<bool>& mask) {
  SALAMANDER_CHECK(a.width == b.width && a.height == b.height, "comparison needs images of one size");
  ErrorStatistics statistics;
  std::vector<double> pixelErrors;
  double squared = 0.0;
  double absolute = 0.0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    if (!mask.empty() && !mask[pixel]) continue;
    double pixelError = 0.0;
    for (int channel = 0; channel < 3; ++channel) {
      const double difference = std::clamp(a.rgb[pixel * 3 + channel], 0.0f, 1.0f) - std::clamp(b.rgb[pixel * 3 + channel], 0.0f, 1.0f);
      squared += difference * difference;
      absolute += std::abs(difference);
      pixelError += std::abs(difference) / 3.0;
    }
    pixelErrors.push_back(pixelError);
  }
  statistics.pixels = pixelErrors.size();
  if (pixelErrors.empty()) return statistics;
  const double samples = static_cast<double>(pixelErrors.size() * 3);
  const double meanSquared = squared / samples;
  statistics.psnr = meanSquared <= 1e-12 ? 120.0 : 10.0 * std::log10(1.0 / meanSquared);
  statistics.meanAbsoluteError = absolute / samples;
  std::sort(pixelErrors.begin(), pixelErrors.end(), std::greater<>());
  const std::size_t worst = std::max<std::size_t>(1, pixelErrors.size() / 100);
  statistics.worstPercentError =
      std::accumulate(pixelErrors.begin(), pixelErrors.begin() + static_cast<std::ptrdiff_t>(worst), 0.0) /
      static_cast<double>(worst);
  return statistics;
}

}  // namespace salamander::test
