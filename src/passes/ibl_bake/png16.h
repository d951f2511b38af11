// A minimal 16-bit-per-channel PNG writer (stb_image_write only writes 8-bit PNGs). The image data is
// stored in uncompressed deflate blocks: the files are small (the BRDF LUT) and exactness matters more
// than size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "core/result.h"

namespace salamander::passes {

// `samples` holds width * height * channels values, rows top to bottom, channels interleaved.
// channels: 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA).
Status writePng16(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                  std::uint32_t channels, std::span<const std::uint16_t> samples);

}  // namespace salamander::passes
