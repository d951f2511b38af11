#include "scene/image_format.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace salamander::scene {
namespace {

bool startsWith(std::span<const std::uint8_t> bytes, std::string_view signature, std::size_t offset = 0) {
  return bytes.size() >= offset + signature.size() &&
         std::equal(signature.begin(), signature.end(), bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                    [](char expected, std::uint8_t actual) { return static_cast<std::uint8_t>(expected) == actual; });
}

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char character) { return static_cast<char>(std::tolower(character)); });
  return result;
}

// ISO base media files (AVIF, HEIF): a box of type "ftyp" first, whose major brand names the format.
ImageFormat isoMediaFormat(std::span<const std::uint8_t> bytes) {
  if (!startsWith(bytes, "ftyp", 4) || bytes.size() < 12) return ImageFormat::Unknown;
  const std::string_view brand(reinterpret_cast<const char*>(bytes.data()) + 8, 4);
  if (brand == "avif" || brand == "avis") return ImageFormat::Avif;
  for (std::string_view heif : {"heic", "heix", "heim", "heis", "hevc", "hevx", "mif1", "msf1"}) {
    if (brand == heif) return ImageFormat::Heif;
  }
  return ImageFormat::Unknown;
}

}  // namespace

ImageFormat detectImageFormat(std::span<const std::uint8_t> bytes) {
  using namespace std::string_view_literals;
  if (startsWith(bytes, "\x89PNG\r\n\x1A\n"sv)) return ImageFormat::Png;
  if (startsWith(bytes, "\xFF\xD8\xFF"sv)) return ImageFormat::Jpeg;
  if (startsWith(bytes, "RIFF"sv) && startsWith(bytes, "WEBP"sv, 8)) return ImageFormat::Webp;
  if (startsWith(bytes, "GIF87a"sv) || startsWith(bytes, "GIF89a"sv)) return ImageFormat::Gif;
  if (startsWith(bytes, "BM"sv)) return ImageFormat::Bmp;
  if (startsWith(bytes, "II*\0"sv) || startsWith(bytes, "MM\0*"sv)) return ImageFormat::Tiff;
  if (startsWith(bytes, "8BPS"sv)) return ImageFormat::Psd;
  if (startsWith(bytes, "#?RADIANCE"sv) || startsWith(bytes, "#?RGBE"sv)) return ImageFormat::RadianceHdr;
  if (bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7' && std::isspace(bytes[2])) {
    return ImageFormat::Pnm;
  }
  if (startsWith(bytes, "\x53\x80\xF6\x34"sv)) return ImageFormat::SoftimagePic;
  if (startsWith(bytes, "\xABKTX 11\xBB\r\n\x1A\n"sv)) return ImageFormat::Ktx;
  if (startsWith(bytes, "\xABKTX 20\xBB\r\n\x1A\n"sv)) return ImageFormat::Ktx2;
  if (startsWith(bytes, "DDS "sv)) return ImageFormat::Dds;
  if (startsWith(bytes, "qoif"sv)) return ImageFormat::Qoi;
  if (startsWith(bytes, "\xFF\x0A"sv) || startsWith(bytes, "\0\0\0\x0CJXL \r\n\x87\n"sv)) return ImageFormat::JpegXl;
  if (startsWith(bytes, "\x76\x2F\x31\x01"sv)) return ImageFormat::OpenExr;
  return isoMediaFormat(bytes);
}

std::string_view imageFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Unknown: return "unknown";
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Webp: return "WebP";
    case ImageFormat::Gif: return "GIF";
    case ImageFormat::Bmp: return "BMP";
    case ImageFormat::Tiff: return "TIFF";
    case ImageFormat::Psd: return "PSD";
    case ImageFormat::RadianceHdr: return "Radiance HDR";
    case ImageFormat::Pnm: return "PNM";
    case ImageFormat::SoftimagePic: return "Softimage PIC";
    case ImageFormat::Ktx: return "KTX";
    case ImageFormat::Ktx2: return "KTX2";
    case ImageFormat::Dds: return "DDS";
    case ImageFormat::Qoi: return "QOI";
    case ImageFormat::Avif: return "AVIF";
    case ImageFormat::Heif: return "HEIF";
    case ImageFormat::JpegXl: return "JPEG XL";
    case ImageFormat::OpenExr: return "OpenEXR";
  }
  return "unknown";
}

bool isGltfImageFormat(ImageFormat format) {
  return format == ImageFormat::Png || format == ImageFormat::Jpeg || format == ImageFormat::Webp;
}

ImageFormat imageFormatOfMimeType(std::string_view mimeType) {
  struct Entry {
    std::string_view mimeType;
    ImageFormat format;
  };
  static constexpr std::array kTypes = {
      Entry{"image/png", ImageFormat::Png},       Entry{"image/jpeg", ImageFormat::Jpeg},
      Entry{"image/jpg", ImageFormat::Jpeg},      Entry{"image/webp", ImageFormat::Webp},
      Entry{"image/gif", ImageFormat::Gif},       Entry{"image/bmp", ImageFormat::Bmp},
      Entry{"image/tiff", ImageFormat::Tiff},     Entry{"image/vnd.adobe.photoshop", ImageFormat::Psd},
      Entry{"image/vnd.radiance", ImageFormat::RadianceHdr}, Entry{"image/ktx", ImageFormat::Ktx},
      Entry{"image/ktx2", ImageFormat::Ktx2},     Entry{"image/vnd-ms.dds", ImageFormat::Dds},
      Entry{"image/avif", ImageFormat::Avif},     Entry{"image/heif", ImageFormat::Heif},
      Entry{"image/heic", ImageFormat::Heif},     Entry{"image/jxl", ImageFormat::JpegXl},
  };
  const std::string lower = lowercase(mimeType);
  for (const Entry& entry : kTypes) {
    if (entry.mimeType == lower) return entry.format;
  }
  return ImageFormat::Unknown;
}

ImageFormat imageFormatOfExtension(std::string_view extension) {
  struct Entry {
    std::string_view extension;
    ImageFormat format;
  };
  static constexpr std::array kExtensions = {
      Entry{".png", ImageFormat::Png},   Entry{".jpg", ImageFormat::Jpeg},  Entry{".jpeg", ImageFormat::Jpeg},
      Entry{".jpe", ImageFormat::Jpeg},  Entry{".webp", ImageFormat::Webp}, Entry{".gif", ImageFormat::Gif},
      Entry{".bmp", ImageFormat::Bmp},   Entry{".tif", ImageFormat::Tiff},  Entry{".tiff", ImageFormat::Tiff},
      Entry{".psd", ImageFormat::Psd},   Entry{".hdr", ImageFormat::RadianceHdr}, Entry{".pbm", ImageFormat::Pnm},
      Entry{".pgm", ImageFormat::Pnm},   Entry{".ppm", ImageFormat::Pnm},   Entry{".pam", ImageFormat::Pnm},
      Entry{".pic", ImageFormat::SoftimagePic}, Entry{".ktx", ImageFormat::Ktx}, Entry{".ktx2", ImageFormat::Ktx2},
      Entry{".dds", ImageFormat::Dds},   Entry{".qoi", ImageFormat::Qoi},   Entry{".avif", ImageFormat::Avif},
      Entry{".heic", ImageFormat::Heif}, Entry{".heif", ImageFormat::Heif}, Entry{".jxl", ImageFormat::JpegXl},
      Entry{".exr", ImageFormat::OpenExr},
  };
  const std::string lower = lowercase(extension);
  for (const Entry& entry : kExtensions) {
    if (entry.extension == lower) return entry.format;
  }
  return ImageFormat::Unknown;
}

}  // namespace salamander::scene
