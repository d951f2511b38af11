// Image comparison for the fidelity suite. Both images are 8-bit, gamma-2.2 encoded (the Sample Viewer's
// output convention, and Salamander's with RenderSettings::gammaOutput); they are compared in linear light,
// linear = (v / 255)^2.2, over the model's pixels only (the mask). Header-only (see reference_set.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "output/image_file.h"

namespace salamander::fidelity {

// Linear RGB, three floats per pixel, rows top to bottom.
struct LinearImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> rgb;
};

inline float decodeGamma(std::uint8_t value) { return std::pow(static_cast<float>(value) / 255.0f, 2.2f); }
inline std::uint8_t encodeGamma(float linear) {
  return static_cast<std::uint8_t>(std::lround(std::pow(std::clamp(linear, 0.0f, 1.0f), 1.0f / 2.2f) * 255.0f));
}

inline LinearImage decodeGamma(const output::ReadbackImage& image) {
  LinearImage linear{image.width, image.height, {}};
  linear.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t pixel = 0; pixel < static_cast<std::size_t>(image.width) * image.height; ++pixel) {
    for (std::size_t channel = 0; channel < 3; ++channel) {
      linear.rgb[pixel * 3 + channel] = decodeGamma(image.rgba8[pixel * 4 + channel]);
    }
  }
  return linear;
}

// The model's pixels: where the background-free reference is not black in any channel.
inline std::vector<bool> modelMask(const output::ReadbackImage& noBackground) {
  std::vector<bool> mask(static_cast<std::size_t>(noBackground.width) * noBackground.height);
  for (std::size_t pixel = 0; pixel < mask.size(); ++pixel) {
    const std::uint8_t* rgba = &noBackground.rgba8[pixel * 4];
    mask[pixel] = rgba[0] != 0 || rgba[1] != 0 || rgba[2] != 0;
  }
  return mask;
}

inline std::vector<bool> invertMask(const std::vector<bool>& mask) {
  std::vector<bool> inverted(mask.size());
  for (std::size_t pixel = 0; pixel < mask.size(); ++pixel) inverted[pixel] = !mask[pixel];
  return inverted;
}

struct ImageMetrics {
  std::size_t pixels = 0;           // pixels compared (the mask's)
  double psnr = 0.0;                // dB, 10 log10(1 / MSE), MSE over the pixels' linear RGB channels (peak 1)
  double meanAbsoluteError = 0.0;   // mean |ours - reference| over the same channels
  double worstPercentError = 0.0;   // mean per-pixel error (channel mean of |diff|) of the worst 1% of pixels
  double worstPixelError = 0.0;     // the single worst pixel's channel-mean |diff|
};

// Identical images give PSNR = +infinity. An empty mask gives pixels = 0 and NaN metrics.
inline ImageMetrics compareLinear(const LinearImage& ours, const LinearImage& reference, const std::vector<bool>& mask) {
  ImageMetrics metrics;
  double squared = 0.0;
  double absolute = 0.0;
  std::vector<float> perPixel;
  for (std::size_t pixel = 0; pixel < mask.size(); ++pixel) {
    if (!mask[pixel]) continue;
    double pixelError = 0.0;
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const double difference = static_cast<double>(ours.rgb[pixel * 3 + channel]) - reference.rgb[pixel * 3 + channel];
      squared += difference * difference;
      absolute += std::abs(difference);
      pixelError += std::abs(difference) / 3.0;
    }
    perPixel.push_back(static_cast<float>(pixelError));
  }
  metrics.pixels = perPixel.size();
  if (perPixel.empty()) {
    metrics.psnr = metrics.meanAbsoluteError = metrics.worstPercentError = std::numeric_limits<double>::quiet_NaN();
    return metrics;
  }
  const double channels = 3.0 * static_cast<double>(perPixel.size());
  const double meanSquared = squared / channels;
  metrics.psnr = meanSquared > 0.0 ? 10.0 * std::log10(1.0 / meanSquared) : std::numeric_limits<double>::infinity();
  metrics.meanAbsoluteError = absolute / channels;
  const std::size_t worstCount = std::max<std::size_t>(1, perPixel.size() / 100);
  std::nth_element(perPixel.begin(), perPixel.begin() + static_cast<std::ptrdiff_t>(worstCount - 1), perPixel.end(),
                   std::greater<>());
  double worstSum = 0.0;
  for (std::size_t index = 0; index < worstCount; ++index) worstSum += perPixel[index];
  metrics.worstPercentError = worstSum / static_cast<double>(worstCount);
  metrics.worstPixelError = *std::max_element(perPixel.begin(), perPixel.begin() + static_cast<std::ptrdiff_t>(worstCount));
  return metrics;
}

// |ours - reference| in linear light times `gain`, gamma-encoded for viewing; pixels outside the mask are
// shown at a quarter of that so that the model's outline stays visible.
inline output::ReadbackImage amplifiedDifference(const LinearImage& ours, const LinearImage& reference,
                                                 const std::vector<bool>& mask, float gain) {
  output::ReadbackImage image{.width = ours.width, .height = ours.height};
  image.rgba8.resize(static_cast<std::size_t>(ours.width) * ours.height * 4);
  for (std::size_t pixel = 0; pixel < mask.size(); ++pixel) {
    const float scale = mask[pixel] ? gain : gain * 0.25f;
    for (std::size_t channel = 0; channel < 3; ++channel) {
      const float difference = std::abs(ours.rgb[pixel * 3 + channel] - reference.rgb[pixel * 3 + channel]);
      image.rgba8[pixel * 4 + channel] = encodeGamma(difference * scale);
    }
    image.rgba8[pixel * 4 + 3] = 255;
  }
  return image;
}

// 2x2 box downscale in linear light (for the documentation's strips); odd edges drop their last row/column.
inline output::ReadbackImage halfSize(const output::ReadbackImage& image) {
  output::ReadbackImage half{.width = std::max(1u, image.width / 2), .height = std::max(1u, image.height / 2)};
  half.rgba8.resize(static_cast<std::size_t>(half.width) * half.height * 4);
  for (std::uint32_t y = 0; y < half.height; ++y) {
    for (std::uint32_t x = 0; x < half.width; ++x) {
      for (std::size_t channel = 0; channel < 4; ++channel) {
        float sum = 0.0f;
        for (std::uint32_t dy = 0; dy < 2; ++dy) {
          for (std::uint32_t dx = 0; dx < 2; ++dx) {
            const std::size_t source = (static_cast<std::size_t>(2 * y + dy) * image.width + 2 * x + dx) * 4 + channel;
            sum += channel == 3 ? image.rgba8[source] / 255.0f : decodeGamma(image.rgba8[source]);
          }
        }
        const std::size_t target = (static_cast<std::size_t>(y) * half.width + x) * 4 + channel;
        half.rgba8[target] = channel == 3 ? static_cast<std::uint8_t>(std::lround(sum / 4.0f * 255.0f))
                                          : encodeGamma(sum / 4.0f);
      }
    }
  }
  return half;
}

// Panels of equal height side by side, separated by `gap` black columns.
inline output::ReadbackImage sideBySide(const std::vector<output::ReadbackImage>& panels, std::uint32_t gap) {
  output::ReadbackImage strip;
  for (const output::ReadbackImage& panel : panels) {
    strip.width += panel.width;
    strip.height = std::max(strip.height, panel.height);
  }
  if (!panels.empty()) strip.width += gap * static_cast<std::uint32_t>(panels.size() - 1);
  strip.rgba8.assign(static_cast<std::size_t>(strip.width) * strip.height * 4, 0);
  for (std::size_t pixel = 0; pixel < static_cast<std::size_t>(strip.width) * strip.height; ++pixel) {
    strip.rgba8[pixel * 4 + 3] = 255;
  }
  std::uint32_t left = 0;
  for (const output::ReadbackImage& panel : panels) {
    for (std::uint32_t y = 0; y < panel.height; ++y) {
      std::copy_n(&panel.rgba8[static_cast<std::size_t>(y) * panel.width * 4], panel.width * 4,
                  &strip.rgba8[(static_cast<std::size_t>(y) * strip.width + left) * 4]);
    }
    left += panel.width + gap;
  }
  return strip;
}

}  // namespace salamander::fidelity
