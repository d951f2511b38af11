#include "scene/image_decoding.h"

#include <algorithm>
#include <memory>

#include <fmt/format.h>
#include <spng.h>
#include <turbojpeg.h>
#include <webp/decode.h>

#include "scene/fresh_memory.h"

namespace salamander::scene {
namespace {

std::string byteCount(std::uint64_t bytes) {
  if (bytes >= (1ull << 30)) return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30));
  if (bytes >= (1ull << 20)) return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1ull << 20));
  if (bytes >= (1ull << 10)) return fmt::format("{:.1f} KiB", static_cast<double>(bytes) / (1ull << 10));
  return fmt::format("{} bytes", bytes);
}

std::uint32_t bigEndian32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  if (bytes.size() < offset + 4) return 0;
  return (std::uint32_t{bytes[offset]} << 24) | (std::uint32_t{bytes[offset + 1]} << 16) |
         (std::uint32_t{bytes[offset + 2]} << 8) | bytes[offset + 3];
}

// The pixels of a checked width x height image, allocated only now (the limits hold), for the decoder to
// write straight into (no copy).
DecodedImage allocate(ImageFormat format, std::uint32_t width, std::uint32_t height) {
  DecodedImage image;
  image.format = format;
  image.width = width;
  image.height = height;
  image.rgba8 = freshBytes(std::size_t{width} * height * 4);
  return image;
}

// --- PNG (libspng)

struct SpngContextDeleter {
  void operator()(spng_ctx* context) const { spng_ctx_free(context); }
};

Result<DecodedImage> decodePng(std::span<const std::uint8_t> bytes) {
  const std::unique_ptr<spng_ctx, SpngContextDeleter> context(spng_ctx_new(0));
  if (!context) return makeError("the PNG decoder could not be created (out of memory)");
  spng_ctx* png = context.get();
  // Our own limit is checked below with a message naming the size; libspng's is the same, as a backstop.
  if (spng_set_image_limits(png, kMaximumImageSide, kMaximumImageSide) != 0 ||
      spng_set_chunk_limits(png, kPngChunkLimitBytes, kPngChunkCacheLimitBytes) != 0 ||
      spng_set_png_buffer(png, bytes.data(), bytes.size()) != 0) {
    return makeError("the PNG decoder could not be set up");
  }
  spng_ihdr header{};
  if (const int error = spng_get_ihdr(png, &header); error != 0) {
    if (error == SPNG_EUSER_WIDTH || error == SPNG_EUSER_HEIGHT) {
      // libspng read a valid header and refused its size: name it (IHDR's width and height at bytes 16, 20).
      if (auto problem = decodeLimitProblem(ImageFormat::Png, bigEndian32(bytes, 16), bigEndian32(bytes, 20),
                                            bytes.size())) {
        return Error{*problem};
      }
    }
    return makeError("corrupt PNG header (libspng: {})", spng_strerror(error));
  }
  if (auto problem = decodeLimitProblem(ImageFormat::Png, header.width, header.height, bytes.size())) {
    return Error{*problem};
  }
  std::size_t size = 0;
  if (const int error = spng_decoded_image_size(png, SPNG_FMT_RGBA8, &size); error != 0) {
    return makeError("corrupt PNG (libspng: {})", spng_strerror(error));
  }
  if (size != std::size_t{header.width} * header.height * 4) {
    return makeError("corrupt PNG (libspng gives {} bytes for {}x{} pixels)", size, header.width, header.height);
  }
  DecodedImage image = allocate(ImageFormat::Png, header.width, header.height);
  // SPNG_DECODE_TRNS: tRNS transparency into alpha. No gamma (glTF ignores gAMA, as browsers' WebGL does).
  if (const int error = spng_decode_image(png, image.rgba8.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
      error != 0) {
    if (error == SPNG_ECHUNK_LIMITS) {
      return makeError("a PNG ancillary chunk (text, ICC profile, Exif) is larger than the decoder allows ({} each, "
                       "{} in all; libspng: {})",
                       byteCount(kPngChunkLimitBytes), byteCount(kPngChunkCacheLimitBytes), spng_strerror(error));
    }
    return makeError("corrupt PNG (libspng: {})", spng_strerror(error));
  }
  return image;
}

// --- JPEG (TurboJPEG)

struct TurboJpegDeleter {
  void operator()(void* handle) const { tjDestroy(handle); }
};

// Adobe's inverted CMYK (what Photoshop writes, and libjpeg gives back as stored) to RGB, in place.
void convertInvertedCmykToRgba(std::vector<std::uint8_t>& pixels) {
  for (std::size_t texel = 0; texel + 3 < pixels.size(); texel += 4) {
    const unsigned key = pixels[texel + 3];
    for (std::size_t channel = 0; channel < 3; ++channel) {
      pixels[texel + channel] = static_cast<std::uint8_t>((pixels[texel + channel] * key + 127) / 255);
    }
    pixels[texel + 3] = 255;
  }
}

Result<DecodedImage> decodeJpeg(std::span<const std::uint8_t> bytes) {
  const std::unique_ptr<void, TurboJpegDeleter> handle(tjInitDecompress());
  if (!handle) return makeError("the JPEG decoder could not be created ({})", tjGetErrorStr2(nullptr));
  const auto size = static_cast<unsigned long>(bytes.size());
  int width = 0;
  int height = 0;
  int subsampling = 0;
  int colorspace = 0;
  // A warning while reading the header (extraneous bytes before a marker) still gives a usable header; the
  // decompression below repeats it and keeps it as the note.
  if (tjDecompressHeader3(handle.get(), bytes.data(), size, &width, &height, &subsampling, &colorspace) != 0 &&
      (tjGetErrorCode(handle.get()) != TJERR_WARNING || width <= 0 || height <= 0)) {
    return makeError("corrupt JPEG (libjpeg-turbo: {})", tjGetErrorStr2(handle.get()));
  }
  if (width <= 0 || height <= 0) return makeError("corrupt JPEG (the data ends before its frame header)");
  if (auto problem = decodeLimitProblem(ImageFormat::Jpeg, static_cast<std::uint64_t>(std::max(width, 0)),
                                        static_cast<std::uint64_t>(std::max(height, 0)), bytes.size())) {
    return Error{*problem};
  }
  const bool cmyk = colorspace == TJCS_CMYK || colorspace == TJCS_YCCK;
  DecodedImage image =
      allocate(ImageFormat::Jpeg, static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height));
  // TurboJPEG's defaults when decompressing: the accurate integer IDCT and smooth ("fancy") chroma upsampling,
  // what browsers use too. It converts grey and YCbCr to RGBA itself, but not CMYK.
  if (tjDecompress2(handle.get(), bytes.data(), size, image.rgba8.data(), width, width * 4, height,
                    cmyk ? TJPF_CMYK : TJPF_RGBA, TJFLAG_LIMITSCANS) != 0) {
    if (tjGetErrorCode(handle.get()) != TJERR_WARNING) {
      return makeError("corrupt JPEG (libjpeg-turbo: {})", tjGetErrorStr2(handle.get()));
    }
    image.note = fmt::format("damaged JPEG data (libjpeg-turbo: {}); kept what decoded, which may be incomplete",
                             tjGetErrorStr2(handle.get()));
  }
  if (cmyk) convertInvertedCmykToRgba(image.rgba8);
  return image;
}

// --- WebP (libwebp)

std::string_view webpStatusText(VP8StatusCode status) {
  switch (status) {
    case VP8_STATUS_OK: return "ok";
    case VP8_STATUS_OUT_OF_MEMORY: return "out of memory";
    case VP8_STATUS_INVALID_PARAM: return "invalid parameter";
    case VP8_STATUS_BITSTREAM_ERROR: return "bitstream error";
    case VP8_STATUS_UNSUPPORTED_FEATURE: return "unsupported feature";
    case VP8_STATUS_SUSPENDED: return "suspended";
    case VP8_STATUS_USER_ABORT: return "aborted";
    case VP8_STATUS_NOT_ENOUGH_DATA: return "not enough data";
  }
  return "unknown status";
}

Result<DecodedImage> decodeWebp(std::span<const std::uint8_t> bytes) {
  WebPDecoderConfig config;
  if (!WebPInitDecoderConfig(&config)) return makeError("the WebP decoder could not be set up (libwebp version)");
  if (const VP8StatusCode status = WebPGetFeatures(bytes.data(), bytes.size(), &config.input);
      status != VP8_STATUS_OK) {
    return makeError("corrupt WebP header (libwebp: {})", webpStatusText(status));
  }
  if (config.input.has_animation) return makeError("an animated WebP: glTF textures are still images");
  const int width = config.input.width;
  const int height = config.input.height;
  if (auto problem = decodeLimitProblem(ImageFormat::Webp, static_cast<std::uint64_t>(std::max(width, 0)),
                                        static_cast<std::uint64_t>(std::max(height, 0)), bytes.size())) {
    return Error{*problem};
  }
  DecodedImage image =
      allocate(ImageFormat::Webp, static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height));
  config.output.colorspace = MODE_RGBA;  // not premultiplied
  config.output.is_external_memory = 1;
  config.output.u.RGBA.rgba = image.rgba8.data();
  config.output.u.RGBA.stride = width * 4;
  config.output.u.RGBA.size = image.rgba8.size();
  const VP8StatusCode status = WebPDecode(bytes.data(), bytes.size(), &config);
  WebPFreeDecBuffer(&config.output);  // frees nothing of ours (external memory); the call is the API's contract
  if (status != VP8_STATUS_OK) return makeError("corrupt WebP (libwebp: {})", webpStatusText(status));
  return image;
}

}  // namespace

std::uint64_t decodeBudgetBytes(std::size_t encodedBytes) {
  const std::uint64_t relative = std::uint64_t{encodedBytes} * kDecodeBudgetPerEncodedByte;  // no overflow below 2^51
  return std::max(kMinimumDecodeBudgetBytes, relative);
}

std::optional<std::string> decodeLimitProblem(ImageFormat format, std::uint64_t width, std::uint64_t height,
                                              std::size_t encodedBytes) {
  const std::string_view name = imageFormatName(format);
  if (width == 0 || height == 0) return fmt::format("the {} is {}x{} pixels: no image", name, width, height);
  if (width > kMaximumImageSide || height > kMaximumImageSide) {
    return fmt::format("the {} claims {}x{} pixels, more than {} per side", name, width, height, kMaximumImageSide);
  }
  const std::uint64_t decoded = width * height * 4;
  if (decoded > decodeBudgetBytes(encodedBytes)) {
    return fmt::format(
        "the {} claims {}x{} pixels ({} as RGBA8) from {} of data, more than the decoder allows ({}:1, at least {}; "
        "see scene/image_decoding.h)",
        name, width, height, byteCount(decoded), byteCount(encodedBytes), kDecodeBudgetPerEncodedByte,
        byteCount(kMinimumDecodeBudgetBytes));
  }
  return std::nullopt;
}

Result<DecodedImage> decodeImage(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return makeError("no image data");
  const ImageFormat format = detectImageFormat(bytes);
  switch (format) {
    case ImageFormat::Png: return decodePng(bytes);
    case ImageFormat::Jpeg: return decodeJpeg(bytes);
    case ImageFormat::Webp: return decodeWebp(bytes);
    case ImageFormat::Unknown: {
      std::string first;
      for (std::size_t index = 0; index < std::min<std::size_t>(bytes.size(), 8); ++index) {
        first += fmt::format("{}{:02X}", index == 0 ? "" : " ", bytes[index]);
      }
      return makeError("not a PNG, JPEG or WebP image (unrecognised content, first bytes {})", first);
    }
    default:
      return makeError("a {} image: glTF allows PNG, JPEG and WebP (EXT_texture_webp) only", imageFormatName(format));
  }
}

}  // namespace salamander::scene
