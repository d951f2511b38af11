// 4 OUTPUT (files): CPU-side images read back from the GPU and their PNG encoding.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/result.h"

namespace salamander::output {

// An RGBA image read back from the GPU. `rgba8` for 8-bit outputs; `rgbaFloat` (linear) for float outputs.
struct ReadbackImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba8;
  std::vector<float> rgbaFloat;
};

Status writePng(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                const std::vector<std::uint8_t>& rgba8);
Result<ReadbackImage> readPng(const std::filesystem::path& path);

// sRGB transfer functions (IEC 61966-2-1).
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

}  // namespace salamander::output
