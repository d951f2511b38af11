// Decoding the image files glTF allows into RGBA8, each with a decoder made for untrusted input: PNG with
// libspng, JPEG with libjpeg-turbo's TurboJPEG API, WebP (EXT_texture_webp) with libwebp. The decoder is
// chosen by the file's signature (scene/image_format.h); every other format (GIF, BMP, PSD, TGA, HDR, ...)
// is refused, naming the format found.
//
// Limits, checked from the file's header before any pixel memory is allocated (a refused image becomes the
// glTF loader's fallback checker with one warning):
// - each side at most kMaximumImageSide (16384) pixels, the largest 2D image common desktop GPUs support;
// - decoded RGBA8 bytes at most max(kMinimumDecodeBudgetBytes (4 MiB), kDecodeBudgetPerEncodedByte (4128)
//   x the encoded file's bytes). Why: a header can claim any size, and some formats make huge images from
//   a few bytes (arithmetic-coded or progressive JPEG with long end-of-band runs, a uniform lossless WebP).
//   4128 is deflate's largest possible ratio (1032:1) times the 4 bytes of RGBA8 one 8-bit sample of a
//   grey or palette PNG becomes, so no valid 8-bit PNG is refused; a Huffman-coded JPEG spends at least one
//   bit per 8x8 block and stays below 2048:1. What is refused: 1/2/4-bit PNGs and arithmetic-coded JPEG or
//   lossless WebP compressed beyond that, e.g. a uniform 4096x4096 1-bit PNG of 2 KiB. So a 1 KiB file never
//   makes the loader allocate more than ~4 MiB of pixels (plus the mip chains made from them, a third more
//   per colour space).
// - PNG (libspng): the image limits set to 16384 too; each ancillary chunk (text, ICC profile, Exif), after
//   inflating, at most kPngChunkLimitBytes (1 MiB) and all of them together kPngChunkCacheLimitBytes
//   (4 MiB): a larger one (e.g. a zTXt chunk that inflates to 50 MB) fails the image. Image data (IDAT) is
//   not limited by these; libspng inflates it straight into the output, with a few scanline buffers (at most
//   ~0.5 MiB at 16384 pixels) and zlib's 32 KiB window beside it. CRCs are checked: a damaged critical chunk
//   fails the image, a damaged ancillary chunk is dropped (libspng's defaults, as libpng's). 16-bit samples
//   become 8-bit by keeping the high byte, and tRNS transparency is applied (grey, RGB and palette images).
// - JPEG (TurboJPEG): at most 500 progressive scans (TJFLAG_LIMITSCANS: a scan-count denial of service);
//   libjpeg-turbo's progressive decoder also keeps the whole image's coefficients (2 bytes per sample: at
//   most 2x the RGBA8 budget, for a 4:4:4 CMYK file). libjpeg warnings (a truncated scan, extraneous bytes)
//   do not fail the image: what was decoded is kept (grey where data was missing) with one warning, as
//   browsers show such files. CMYK and YCCK files are converted as Adobe's inverted CMYK (R = C x K / 255),
//   which is what Photoshop writes and browsers assume; 12-bit and lossless JPEG are refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "scene/image_format.h"

namespace salamander::scene {

inline constexpr std::uint32_t kMaximumImageSide = 16384;
inline constexpr std::uint64_t kMinimumDecodeBudgetBytes = 4ull << 20;
inline constexpr std::uint64_t kDecodeBudgetPerEncodedByte = 4 * 1032;
inline constexpr std::size_t kPngChunkLimitBytes = 1u << 20;
inline constexpr std::size_t kPngChunkCacheLimitBytes = 4u << 20;

// The most RGBA8 bytes an image encoded in `encodedBytes` bytes may decode to (see above).
std::uint64_t decodeBudgetBytes(std::size_t encodedBytes);

// Nothing when a width x height `format` image from `encodedBytes` bytes is within the limits above;
// otherwise why it is refused, e.g. "the PNG claims 20000x20000 pixels, more than 16384 per side".
std::optional<std::string> decodeLimitProblem(ImageFormat format, std::uint64_t width, std::uint64_t height,
                                              std::size_t encodedBytes);

struct DecodedImage {
  ImageFormat format = ImageFormat::Unknown;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba8;  // width x height x 4, rows top to bottom, not premultiplied
  // A problem the image was decoded despite (libjpeg's warning about damaged data), for one warning; empty
  // when there was none.
  std::string note;
};

// Decodes a whole encoded file. The error says what is wrong without naming the file (the caller does),
// e.g. "a GIF image: glTF allows PNG, JPEG and WebP (EXT_texture_webp) only" or "corrupt PNG (libspng:
// chunk CRC mismatch)". Safe on any bytes: never reads outside `bytes`, never allocates beyond the limits.
Result<DecodedImage> decodeImage(std::span<const std::uint8_t> bytes);

}  // namespace salamander::scene
