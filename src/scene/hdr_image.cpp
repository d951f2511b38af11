// Radiance .hdr reading and writing, entirely here: the header is parsed, then the whole pixel stream is
// walked and checked (flat RGBE, or the "new" per-channel run-length encoding) before the image is
// allocated, so a truncated or malformed file is an error naming it, never black pixels or a huge
// allocation from a header alone; then the same walk decodes it.
#include "scene/hdr_image.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/files.h"

namespace salamander::scene {
namespace {

constexpr std::uint32_t kMaxSide = 32768;
// A real header is a few hundred bytes; a file with no blank line this early is not a Radiance file.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

struct HdrLayout {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  bool flipVertically = false;    // "+Y": the first scanline is the bottom row
  bool flipHorizontally = false;  // "-X": each scanline runs right to left
  std::size_t pixelOffset = 0;    // first byte after the resolution line
};

std::string_view trimLine(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  return line;
}

// Reads the next '\n'-terminated line starting at `offset`; nullopt when no newline follows in range.
std::optional<std::string_view> nextLine(std::span<const std::uint8_t> bytes, std::size_t& offset) {
  const std::size_t limit = std::min(bytes.size(), kMaxHeaderBytes);
  for (std::size_t end = offset; end < limit; ++end) {
    if (bytes[end] != '\n') continue;
    std::string_view line(reinterpret_cast<const char*>(bytes.data()) + offset, end - offset);
    offset = end + 1;
    return trimLine(line);
  }
  return std::nullopt;
}

// Parses one "<sign><axis> <number>" pair of the resolution line, e.g. "-Y 512".
bool parseAxis(std::string_view& rest, char& sign, char& axis, std::uint64_t& size) {
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  if (rest.size() < 3 || (rest[0] != '-' && rest[0] != '+') || (rest[1] != 'X' && rest[1] != 'Y') || rest[2] != ' ') {
    return false;
  }
  sign = rest[0];
  axis = rest[1];
  rest.remove_prefix(3);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  const auto [end, code] = std::from_chars(rest.data(), rest.data() + rest.size(), size);
  if (code != std::errc{} || end == rest.data()) return false;
  rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
  return true;
}

Result<HdrLayout> parseHeader(std::span<const std::uint8_t> bytes, const std::string& name) {
  std::size_t offset = 0;
  const auto magic = nextLine(bytes, offset);
  // "#?RADIANCE" and "#?RGBE" are the usual magics; Radiance itself writes "#?<program name>".
  if (!magic || magic->substr(0, 2) != "#?") return makeError("{}: not a Radiance .hdr file (no '#?' magic)", name);

  for (;;) {
    const auto line = nextLine(bytes, offset);
    if (!line) return makeError("{}: the .hdr header never ends (no blank line before the pixels)", name);
    if (line->empty()) break;
    // Other lines (comments, EXPOSURE=, GAMMA=, PRIMARIES=, software names) do not change decoding.
    if (line->substr(0, 7) == "FORMAT=" && line->substr(7) != "32-bit_rle_rgbe") {
      return makeError("{}: unsupported .hdr pixel format '{}' (only 32-bit_rle_rgbe)", name, line->substr(7));
    }
  }

  const auto resolution = nextLine(bytes, offset);
  if (!resolution) return makeError("{}: the .hdr file has a header but no resolution line or pixels", name);
  std::string_view rest = *resolution;
  char firstSign = 0, firstAxis = 0, secondSign = 0, secondAxis = 0;
  std::uint64_t firstSize = 0, secondSize = 0;
  if (!parseAxis(rest, firstSign, firstAxis, firstSize) || !parseAxis(rest, secondSign, secondAxis, secondSize) ||
      !trimLine(rest).empty()) {
    return makeError("{}: malformed .hdr resolution line '{}'", name, *resolution);
  }
  if (firstAxis != 'Y' || secondAxis != 'X') {
    return makeError("{}: unsupported .hdr orientation '{}' (column-major files are not supported)", name,
                     *resolution);
  }
  // Checked before anything is allocated: a forged header must not become a giant allocation.
  if (firstSize == 0 || secondSize == 0 || firstSize > kMaxSide || secondSize > kMaxSide) {
    return makeError("{}: .hdr size {}x{} is out of range (each side must be 1..{})", name, secondSize, firstSize,
                     kMaxSide);
  }
  HdrLayout layout;
  layout.height = static_cast<std::uint32_t>(firstSize);
  layout.width = static_cast<std::uint32_t>(secondSize);
  layout.flipVertically = firstSign == '+';
  layout.flipHorizontally = secondSign == '-';
  layout.pixelOffset = offset;
  return layout;
}

// Walks the pixel stream and returns its length in bytes, or an Error for truncated or malformed data.
// Widths of 8..32767 use the "new" per-channel run-length encoding when the scanline starts with the
// 2,2,hi,lo marker; a first scanline without the marker means a flat file (RGBE quadruples). With `rgbe`
// (width x height x 4 bytes, only for a stream this walk has already accepted) it also writes each pixel's
// R, G, B and exponent bytes there, in file order.
Result<std::size_t> walkPixelStream(std::span<const std::uint8_t> data, const HdrLayout& layout,
                                    const std::string& name, std::uint8_t* rgbe = nullptr) {
  const std::size_t width = layout.width;
  const std::size_t flatBytes = width * layout.height * 4;
  const auto truncated = [&](std::size_t row) {
    return makeError("{}: truncated .hdr pixel data (ends in scanline {} of {})", name, row, layout.height);
  };
  const bool runLengthPossible = width >= 8 && width < 32768;
  if (!runLengthPossible || data.size() < 4 || data[0] != 2 || data[1] != 2 || (data[2] & 0x80) != 0) {
    if (data.size() < flatBytes) return truncated(data.size() / (width * 4));
    if (rgbe != nullptr) std::memcpy(rgbe, data.data(), flatBytes);
    return flatBytes;
  }
  std::size_t position = 0;
  for (std::size_t row = 0; row < layout.height; ++row) {
    if (data.size() - position < 4) return truncated(row);
    if (data[position] != 2 || data[position + 1] != 2 || (data[position + 2] & 0x80) != 0) {
      return makeError("{}: .hdr scanline {} is not run-length encoded although the first one is (unsupported)",
                       name, row);
    }
    const std::size_t length = (std::size_t{data[position + 2]} << 8) | data[position + 3];
    if (length != width) {
      return makeError("{}: corrupt .hdr: scanline {} claims {} pixels, the image is {} wide", name, row, length,
                       width);
    }
    position += 4;
    std::uint8_t* scanline = rgbe != nullptr ? rgbe + row * width * 4 : nullptr;
    for (std::size_t channel = 0; channel < 4; ++channel) {
      for (std::size_t filled = 0; filled < width;) {
        if (position >= data.size()) return truncated(row);
        std::size_t count = data[position++];
        const bool isRun = count > 128;
        if (isRun) count -= 128;
        if (count == 0 || count > width - filled) {
          return makeError("{}: corrupt .hdr run-length data in scanline {}", name, row);
        }
        const std::size_t payload = isRun ? 1 : count;
        if (data.size() - position < payload) return truncated(row);
        if (scanline != nullptr) {
          for (std::size_t index = 0; index < count; ++index) {
            scanline[(filled + index) * 4 + channel] = data[position + (isRun ? 0 : index)];
          }
        }
        position += payload;
        filled += count;
      }
    }
  }
  return position;
}

// Radiance's RGBE to linear floats: mantissa bytes m with exponent byte e give m * 2^(e - 136); e = 0 is
// black. Alpha is 1.
void rgbeToFloats(std::span<const std::uint8_t> rgbe, std::vector<float>& rgba) {
  for (std::size_t pixel = 0; pixel * 4 < rgbe.size(); ++pixel) {
    const std::uint8_t* in = rgbe.data() + pixel * 4;
    float* out = rgba.data() + pixel * 4;
    const float scale = in[3] == 0 ? 0.0f : std::ldexp(1.0f, int{in[3]} - 136);
    out[0] = float(in[0]) * scale;
    out[1] = float(in[1]) * scale;
    out[2] = float(in[2]) * scale;
    out[3] = 1.0f;
  }
}

void reorient(HdrImage& image, bool flipVertically, bool flipHorizontally) {
  const std::size_t rowFloats = std::size_t{image.width} * 4;
  if (flipVertically) {
    for (std::size_t top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
      std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(top * rowFloats),
                       image.rgba.begin() + static_cast<std::ptrdiff_t>((top + 1) * rowFloats),
                       image.rgba.begin() + static_cast<std::ptrdiff_t>(bottom * rowFloats));
    }
  }
  if (flipHorizontally) {
    for (std::size_t y = 0; y < image.height; ++y) {
      float* row = image.rgba.data() + y * rowFloats;
      for (std::size_t left = 0, right = image.width - 1; left < right; ++left, --right) {
        std::swap_ranges(row + left * 4, row + left * 4 + 4, row + right * 4);
      }
    }
  }
}

// RGBE with round-to-nearest mantissas (rgbeToFloats decodes a byte m with exponent e as m * 2^(e - 136)).
std::array<std::uint8_t, 4> toRgbe(float red, float green, float blue) {
  const auto sanitize = [](float value) {
    // NaN and negatives have no RGBE encoding; clamp to the largest finite RGBE value (255/256 * 2^127).
    return std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.6e38f);
  };
  red = sanitize(red);
  green = sanitize(green);
  blue = sanitize(blue);
  const float largest = std::max({red, green, blue});
  if (largest < 1e-38f) return {0, 0, 0, 0};
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest = mantissa * 2^exponent, mantissa in [0.5, 1)
  if (std::lround(std::ldexp(largest, 8 - exponent)) > 255) ++exponent;  // rounding would overflow a byte
  const auto quantize = [&](float value) {
    return static_cast<std::uint8_t>(std::min<long>(255, std::lround(std::ldexp(value, 8 - exponent))));
  };
  const int biased = std::clamp(exponent + 128, 1, 255);
  return {quantize(red), quantize(green), quantize(blue), static_cast<std::uint8_t>(biased)};
}

// One channel of a scanline in Radiance's run-length encoding: runs of 4+ equal bytes become
// (128 + count, value) with count <= 127; everything else is dumped as (count, bytes...) with count <= 128.
void encodeChannel(const std::vector<std::uint8_t>& values, std::string& out) {
  constexpr std::size_t kMinRun = 4;
  const std::size_t size = values.size();
  const auto runAt = [&](std::size_t start, std::size_t limit) {
    std::size_t length = 1;
    while (start + length < size && length < limit && values[start + length] == values[start]) ++length;
    return length;
  };
  for (std::size_t i = 0; i < size;) {
    const std::size_t run = runAt(i, 127);
    if (run >= kMinRun) {
      out.push_back(static_cast<char>(128 + run));
      out.push_back(static_cast<char>(values[i]));
      i += run;
      continue;
    }
    const std::size_t start = i;
    while (i < size && i - start < 128 && runAt(i, kMinRun) < kMinRun) ++i;
    out.push_back(static_cast<char>(i - start));
    out.append(reinterpret_cast<const char*>(values.data()) + start, i - start);
  }
}

}  // namespace

glm::vec4 HdrImage::texel(std::uint32_t x, std::uint32_t y) const {
  if (width == 0 || height == 0 || rgba.size() < std::size_t{width} * height * 4) return glm::vec4{0.0f};
  const std::size_t index = (std::size_t{std::min(y, height - 1)} * width + std::min(x, width - 1)) * 4;
  return {rgba[index], rgba[index + 1], rgba[index + 2], rgba[index + 3]};
}

Result<HdrImage> loadHdr(const std::filesystem::path& path) {
  const std::string name = path.string();
  auto bytes = readBinaryFile(path);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return makeError("{}: empty file, not a Radiance .hdr", name);

  auto layout = parseHeader(*bytes, name);
  if (!layout) return layout.error();
  const std::span<const std::uint8_t> pixels = std::span<const std::uint8_t>(*bytes).subspan(layout->pixelOffset);
  auto streamBytes = walkPixelStream(pixels, *layout, name);
  if (!streamBytes) return streamBytes.error();

  // The stream is complete and well formed: only now is the image allocated, then decoded by the same walk.
  HdrImage image;
  try {
    const std::size_t pixelCount = std::size_t{layout->width} * layout->height;
    std::vector<std::uint8_t> rgbe(pixelCount * 4);
    auto decoded = walkPixelStream(pixels, *layout, name, rgbe.data());
    if (!decoded) return decoded.error();
    image.width = layout->width;
    image.height = layout->height;
    image.rgba.resize(pixelCount * 4);
    rgbeToFloats(rgbe, image.rgba);
  } catch (const std::bad_alloc&) {
    return makeError("{}: out of memory decoding a {}x{} .hdr", name, layout->width, layout->height);
  }
  reorient(image, layout->flipVertically, layout->flipHorizontally);
  return image;
}

Status writeHdr(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                const std::vector<float>& rgba) {
  const std::string name = path.string();
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    return makeError("{}: cannot write a {}x{} .hdr (each side must be 1..{})", name, width, height, kMaxSide);
  }
  if (rgba.size() < std::size_t{width} * height * 4) {
    return makeError("{}: {} floats given for a {}x{} RGBA image", name, rgba.size(), width, height);
  }
  std::string out = "#?RADIANCE\n# Written by Salamander\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) +
                    " +X " + std::to_string(width) + "\n";
  const bool runLength = width >= 8 && width < 32768;  // the only widths the new RLE can describe
  std::vector<std::uint8_t> channels[4];
  for (auto& channel : channels) channel.resize(width);
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      const float* texel = rgba.data() + (y * width + x) * 4;
      const auto rgbe = toRgbe(texel[0], texel[1], texel[2]);
      for (int c = 0; c < 4; ++c) channels[c][x] = rgbe[static_cast<std::size_t>(c)];
    }
    if (runLength) {
      out.push_back(2);
      out.push_back(2);
      out.push_back(static_cast<char>(width >> 8));
      out.push_back(static_cast<char>(width & 0xff));
      for (const auto& channel : channels) encodeChannel(channel, out);
    } else {
      for (std::size_t x = 0; x < width; ++x) {
        for (const auto& channel : channels) out.push_back(static_cast<char>(channel[x]));
      }
    }
  }
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  if (!stream) return makeError("{}: cannot open for writing: {}", name, std::strerror(errno));
  stream.write(out.data(), static_cast<std::streamsize>(out.size()));
  stream.close();
  if (!stream) return makeError("{}: write failed", name);
  return success();
}

}  // namespace salamander::scene
