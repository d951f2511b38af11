// Encoded images made by the unit tests (scene/image_decoding.h's inputs): PNG through libspng's encoder or
// chunk by chunk (valid CRCs, any header), JPEG through TurboJPEG, lossless WebP through libwebp.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace salamander::test {

using Bytes = std::vector<std::uint8_t>;

// What encodePng writes. `samples` are the image's rows as PNG stores them (packed for bit depths below 8),
// except that 16-bit samples are given as host-endian std::uint16_t (libspng's SPNG_FMT_PNG).
struct PngDescription {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint8_t colorType = 0;  // 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
  std::uint8_t bitDepth = 8;
  bool interlaced = false;  // Adam7
  std::vector<std::array<std::uint8_t, 3>> palette;  // colour type 3
  // tRNS: for colour type 3 the alpha of the first entries; for 0 one grey and for 2 one RGB sample value
  // (16-bit for 16-bit images) that becomes fully transparent. Empty: no tRNS chunk.
  std::vector<std::uint16_t> transparency;
  int compressionLevel = 6;  // zlib's, 0-9
};
Bytes encodePng(const PngDescription& description, std::span<const std::uint8_t> samples);

// One PNG chunk: length, type, data, CRC.
Bytes pngChunk(std::string_view type, std::span<const std::uint8_t> data);
// A PNG signature, then an IHDR claiming width x height of `colorType`/`bitDepth` (with a valid CRC), then
// `rest` (chunks, e.g. from pngChunk), then IEND.
Bytes pngWithHeader(std::uint32_t width, std::uint32_t height, std::uint8_t colorType, std::uint8_t bitDepth,
                    std::span<const std::uint8_t> rest);
// zlib's compress2 at level 9.
Bytes deflate(std::span<const std::uint8_t> bytes);

// TurboJPEG's tjCompress2. `pixelFormat` and `subsampling` are TJPF_* and TJSAMP_* values; `pixels` holds
// width x height pixels of that format.
Bytes encodeJpeg(std::uint32_t width, std::uint32_t height, int pixelFormat, int subsampling, int quality,
                 bool progressive, std::span<const std::uint8_t> pixels);
// Offset of a JPEG's start-of-frame marker (FF C0 or FF C2), whose height and width follow at +5 and +7;
// 0 when there is none.
std::size_t jpegStartOfFrame(std::span<const std::uint8_t> jpeg);

// libwebp's WebPEncodeLosslessRGBA.
Bytes encodeLosslessWebp(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba8);

}  // namespace salamander::test
