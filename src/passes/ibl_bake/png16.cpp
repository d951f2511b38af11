// PNG layout (ISO/IEC 15948): signature, IHDR, IDAT (a zlib stream, RFC 1950, of deflate stored blocks,
// RFC 1951 3.2.4), IEND. Each chunk: big-endian length, type, data, CRC-32 of type + data. Each scanline is
// prefixed with filter type 0 (none); 16-bit samples are big-endian.
#include "passes/ibl_bake/png16.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <string_view>
#include <vector>

namespace salamander::passes {

namespace {

using Bytes = std::vector<std::uint8_t>;

// CRC-32 with the reflected polynomial 0xEDB88320, as PNG specifies.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> entries{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t value = n;
      for (int bit = 0; bit < 8; ++bit) value = (value & 1u) ? 0xEDB88320u ^ (value >> 1) : value >> 1;
      entries[n] = value;
    }
    return entries;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t adler32(const Bytes& data) {
  constexpr std::uint32_t kModulus = 65521;
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (std::uint8_t byte : data) {
    a = (a + byte) % kModulus;
    b = (b + a) % kModulus;
  }
  return (b << 16) | a;
}

void appendBigEndian32(Bytes& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(value >> shift));
}

void appendChunk(Bytes& out, std::string_view type, const Bytes& data) {
  appendBigEndian32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t typeStart = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  appendBigEndian32(out, crc32(out.data() + typeStart, out.size() - typeStart));
}

// A zlib stream holding `raw` in stored (uncompressed) deflate blocks of at most 65535 bytes.
Bytes zlibStored(const Bytes& raw) {
  Bytes out{0x78, 0x01};  // deflate, 32 KiB window; header check bits make 0x7801 a multiple of 31
  constexpr std::size_t kMaxBlock = 65535;
  std::size_t offset = 0;
  do {
    const std::size_t length = std::min(kMaxBlock, raw.size() - offset);
    const bool final = offset + length == raw.size();
    out.push_back(final ? 0x01 : 0x00);  // BFINAL bit, BTYPE = 00 (stored)
    const auto length16 = static_cast<std::uint16_t>(length);
    const auto complement = static_cast<std::uint16_t>(~length16);
    out.push_back(static_cast<std::uint8_t>(length16 & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(length16 >> 8));
    out.push_back(static_cast<std::uint8_t>(complement & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(complement >> 8));
    out.insert(out.end(), raw.begin() + static_cast<std::ptrdiff_t>(offset),
               raw.begin() + static_cast<std::ptrdiff_t>(offset + length));
    offset += length;
  } while (offset < raw.size());
  appendBigEndian32(out, adler32(raw));
  return out;
}

}  // namespace

Status writePng16(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                  std::uint32_t channels, std::span<const std::uint16_t> samples) {
  static constexpr std::array<std::uint8_t, 5> kColorTypes{0, 0, 4, 2, 6};  // by channel count
  if (width == 0 || height == 0 || channels < 1 || channels > 4) {
    return makeError("writePng16 '{}': invalid size {}x{}x{}", path.string(), width, height, channels);
  }
  const std::size_t rowSamples = static_cast<std::size_t>(width) * channels;
  if (samples.size() != rowSamples * height) {
    return makeError("writePng16 '{}': {} samples for {}x{}x{}", path.string(), samples.size(), width, height,
                     channels);
  }
  Bytes raw;
  raw.reserve((rowSamples * 2 + 1) * height);
  for (std::uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (std::size_t i = 0; i < rowSamples; ++i) {
      const std::uint16_t sample = samples[y * rowSamples + i];
      raw.push_back(static_cast<std::uint8_t>(sample >> 8));
      raw.push_back(static_cast<std::uint8_t>(sample & 0xFFu));
    }
  }
  Bytes header;
  appendBigEndian32(header, width);
  appendBigEndian32(header, height);
  // Bit depth, colour type, compression (deflate), filter method, no interlace.
  header.insert(header.end(), {16, kColorTypes[channels], 0, 0, 0});

  Bytes file{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  appendChunk(file, "IHDR", header);
  appendChunk(file, "IDAT", zlibStored(raw));
  appendChunk(file, "IEND", {});

  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  if (!stream) return makeError("cannot open '{}' for writing", path.string());
  stream.write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  if (!stream) return makeError("failed to write '{}'", path.string());
  return success();
}

}  // namespace salamander::passes
