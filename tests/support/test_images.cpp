#include "support/test_images.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include <spng.h>
#include <turbojpeg.h>
#include <webp/encode.h>
#include <zlib.h>

namespace salamander::test {
namespace {

void putBigEndian32(Bytes& out, std::size_t offset, std::uint32_t value) {
  for (std::size_t index = 0; index < 4; ++index) {
    out[offset + index] = static_cast<std::uint8_t>(value >> (24 - 8 * index));
  }
}

void check(int error, const char* what) {
  if (error != 0) throw std::runtime_error(std::string(what) + ": " + spng_strerror(error));
}

}  // namespace

Bytes encodePng(const PngDescription& description, std::span<const std::uint8_t> samples) {
  spng_ctx* context = spng_ctx_new(SPNG_CTX_ENCODER);
  if (context == nullptr) throw std::runtime_error("spng_ctx_new failed");
  struct Free {
    spng_ctx* context;
    ~Free() { spng_ctx_free(context); }
  } owner{context};
  check(spng_set_option(context, SPNG_ENCODE_TO_BUFFER, 1), "SPNG_ENCODE_TO_BUFFER");
  check(spng_set_option(context, SPNG_IMG_COMPRESSION_LEVEL, description.compressionLevel), "compression level");
  spng_ihdr header{};
  header.width = description.width;
  header.height = description.height;
  header.bit_depth = description.bitDepth;
  header.color_type = description.colorType;
  header.interlace_method = description.interlaced ? 1 : 0;
  check(spng_set_ihdr(context, &header), "spng_set_ihdr");
  if (!description.palette.empty()) {
    spng_plte palette{};
    palette.n_entries = static_cast<std::uint32_t>(description.palette.size());
    for (std::size_t index = 0; index < description.palette.size(); ++index) {
      palette.entries[index] = {description.palette[index][0], description.palette[index][1],
                                description.palette[index][2], 0};
    }
    check(spng_set_plte(context, &palette), "spng_set_plte");
  }
  if (!description.transparency.empty()) {
    spng_trns transparency{};
    const std::vector<std::uint16_t>& values = description.transparency;
    if (description.colorType == 3) {
      transparency.n_type3_entries = static_cast<std::uint32_t>(values.size());
      for (std::size_t index = 0; index < values.size(); ++index) {
        transparency.type3_alpha[index] = static_cast<std::uint8_t>(values[index]);
      }
    } else if (description.colorType == 0) {
      transparency.gray = values.at(0);
    } else {
      transparency.red = values.at(0);
      transparency.green = values.at(1);
      transparency.blue = values.at(2);
    }
    check(spng_set_trns(context, &transparency), "spng_set_trns");
  }
  check(spng_encode_image(context, samples.data(), samples.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE),
        "spng_encode_image");
  std::size_t length = 0;
  int error = 0;
  void* png = spng_get_png_buffer(context, &length, &error);
  check(error, "spng_get_png_buffer");
  Bytes out(static_cast<std::uint8_t*>(png), static_cast<std::uint8_t*>(png) + length);
  std::free(png);
  return out;
}

Bytes pngChunk(std::string_view type, std::span<const std::uint8_t> data) {
  // Sized first and written in place (GCC 12 reports false overreads for inserts into a growing vector).
  Bytes chunk(12 + data.size());
  putBigEndian32(chunk, 0, static_cast<std::uint32_t>(data.size()));
  for (std::size_t index = 0; index < 4 && index < type.size(); ++index) {
    chunk[4 + index] = static_cast<std::uint8_t>(type[index]);
  }
  if (!data.empty()) std::memcpy(chunk.data() + 8, data.data(), data.size());
  const auto crc = static_cast<std::uint32_t>(crc32(0, chunk.data() + 4, static_cast<uInt>(4 + data.size())));
  putBigEndian32(chunk, 8 + data.size(), crc);
  return chunk;
}

Bytes pngWithHeader(std::uint32_t width, std::uint32_t height, std::uint8_t colorType, std::uint8_t bitDepth,
                    std::span<const std::uint8_t> rest) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  Bytes header(13, 0);
  putBigEndian32(header, 0, width);
  putBigEndian32(header, 4, height);
  header[8] = bitDepth;
  header[9] = colorType;
  const Bytes ihdr = pngChunk("IHDR", header);
  const Bytes iend = pngChunk("IEND", {});
  Bytes png(sizeof kSignature + ihdr.size() + rest.size() + iend.size());
  std::memcpy(png.data(), kSignature, sizeof kSignature);
  std::memcpy(png.data() + 8, ihdr.data(), ihdr.size());
  if (!rest.empty()) std::memcpy(png.data() + 8 + ihdr.size(), rest.data(), rest.size());
  std::memcpy(png.data() + 8 + ihdr.size() + rest.size(), iend.data(), iend.size());
  return png;
}

Bytes deflate(std::span<const std::uint8_t> bytes) {
  uLongf length = compressBound(static_cast<uLong>(bytes.size()));
  Bytes out(length);
  if (compress2(out.data(), &length, bytes.data(), static_cast<uLong>(bytes.size()), 9) != Z_OK) {
    throw std::runtime_error("compress2 failed");
  }
  out.resize(length);
  return out;
}

Bytes encodeJpeg(std::uint32_t width, std::uint32_t height, int pixelFormat, int subsampling, int quality,
                 bool progressive, std::span<const std::uint8_t> pixels) {
  tjhandle handle = tjInitCompress();
  if (handle == nullptr) throw std::runtime_error("tjInitCompress failed");
  unsigned char* jpeg = nullptr;
  unsigned long size = 0;
  const int result = tjCompress2(handle, pixels.data(), static_cast<int>(width), 0, static_cast<int>(height),
                                 pixelFormat, &jpeg, &size, subsampling, quality,
                                 TJFLAG_ACCURATEDCT | (progressive ? TJFLAG_PROGRESSIVE : 0));
  const std::string problem = result != 0 ? tjGetErrorStr2(handle) : "";
  tjDestroy(handle);
  if (result != 0) {
    tjFree(jpeg);
    throw std::runtime_error("tjCompress2: " + problem);
  }
  Bytes out(jpeg, jpeg + size);
  tjFree(jpeg);
  return out;
}

std::size_t jpegStartOfFrame(std::span<const std::uint8_t> jpeg) {
  for (std::size_t index = 2; index + 1 < jpeg.size(); ++index) {
    if (jpeg[index] == 0xFF && (jpeg[index + 1] == 0xC0 || jpeg[index + 1] == 0xC2)) return index;
  }
  return 0;
}

Bytes encodeLosslessWebp(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba8) {
  std::uint8_t* webp = nullptr;
  const std::size_t size = WebPEncodeLosslessRGBA(rgba8.data(), static_cast<int>(width), static_cast<int>(height),
                                                  static_cast<int>(width * 4), &webp);
  if (size == 0) throw std::runtime_error("WebPEncodeLosslessRGBA failed");
  Bytes out(webp, webp + size);
  WebPFree(webp);
  return out;
}

}  // namespace salamander::test
