// Image comparison metrics used by the reference-image and fidelity tests.
//  - SSIM (Wang et al. 2004) on luma with an 11x11 Gaussian window (sigma 1.5): a perceptual measure of
//    structural similarity, 1 = identical. Luma is computed from sRGB-encoded values, as SSIM was designed.
//  - PSNR and mean absolute error on linear values, optionally under a mask.
#pragma once

#include <cstdint>
#include <vector>

namespace salamander::test {

// An RGB image of linear values in [0, 1+], row-major, 3 floats per pixel.
struct LinearImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> rgb;
};

LinearImage fromSrgb8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba8);
LinearImage fromGamma8(std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& rgba8, float gamma);

// Mean SSIM over the image (both the same size).
double structuralSimilarity(const LinearImage& a, const LinearImage& b);

struct ErrorStatistics {
  double psnr = 0.0;                 // dB, over masked pixels and channels, peak 1
  double meanAbsoluteError = 0.0;    // per channel
  double worstPercentError = 0.0;    // mean absolute error of the worst 1% of masked pixels
  std::size_t pixels = 0;
};

// `mask` (width*height, may be empty = all pixels) selects the pixels compared.
ErrorStatistics compareLinear(const LinearImage& a, const LinearImage& b, const std::vector<bool>& mask = {});

}  // namespace salamander::test
