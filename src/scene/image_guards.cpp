#include "scene/image_guards.h"

#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

namespace salamander::scene {
namespace {

constexpr std::uint8_t kMarkerStart = 0xFF;
constexpr std::uint8_t kStartOfImage = 0xD8;
constexpr std::uint8_t kEndOfImage = 0xD9;
constexpr std::uint8_t kDefineHuffmanTables = 0xC4;
constexpr std::size_t kMaximumCodes = 256;  // symbols of one Huffman table (JPEG: 8-bit symbols)

bool isStandalone(std::uint8_t marker) {
  return marker == kStartOfImage || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7);
}

// A DHT segment read the way stb_image reads it (stbi__process_marker): while the declared length lasts,
// a class/id byte, 16 counts (the table is built from them at once: this is where more than 256 codes
// overflow) and then as many symbols, from the byte stream itself, not bounded by the segment (stb reads on
// into whatever follows, and reads 0 past the end of the file). `position` is the first byte after the
// length field; `remaining` the declared length minus the length field.
std::optional<std::string> checkHuffmanTables(std::span<const std::uint8_t> bytes, std::size_t position,
                                              std::ptrdiff_t remaining) {
  const auto byteAt = [&](std::size_t index) -> std::size_t { return index < bytes.size() ? bytes[index] : 0; };
  while (remaining > 0) {
    const std::size_t header = byteAt(position);
    if ((header >> 4) > 1 || (header & 15) > 3) return std::nullopt;  // stb_image refuses it ("bad DHT header")
    std::size_t codes = 0;
    for (std::size_t length = 0; length < 16; ++length) codes += byteAt(position + 1 + length);
    if (codes > kMaximumCodes) {
      return fmt::format("corrupt JPEG: a Huffman table at byte {} declares {} codes (at most {})", position, codes,
                         kMaximumCodes);
    }
    position += 17 + codes;
    remaining -= static_cast<std::ptrdiff_t>(17 + codes);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> jpegStructureProblem(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 2 || bytes[0] != kMarkerStart || bytes[1] != kStartOfImage) return std::nullopt;
  std::size_t position = 2;
  while (position + 1 < bytes.size()) {
    if (bytes[position] != kMarkerStart) {
      ++position;  // entropy-coded data (after a scan) or garbage: skip to the next marker
      continue;
    }
    const std::uint8_t marker = bytes[position + 1];
    if (marker == kMarkerStart) {  // fill byte
      ++position;
      continue;
    }
    if (marker == 0x00 || isStandalone(marker)) {  // stuffed byte or restart marker inside a scan
      position += 2;
      continue;
    }
    if (marker == kEndOfImage) return std::nullopt;
    if (position + 4 > bytes.size()) return std::nullopt;
    const std::size_t length = (std::size_t{bytes[position + 2]} << 8) | bytes[position + 3];
    // A DHT is checked even where its length runs past the end: stb_image builds its tables before it
    // notices. Any other segment that does is rejected by stb_image before harm.
    if (marker == kDefineHuffmanTables) {
      const auto remaining = static_cast<std::ptrdiff_t>(length) - 2;
      if (auto problem = checkHuffmanTables(bytes, position + 4, remaining)) return problem;
    }
    if (length < 2 || position + 2 + length > bytes.size()) return std::nullopt;
    // After a start-of-scan segment the entropy-coded data follows; the loop walks it to the next marker.
    position += 2 + length;
  }
  return std::nullopt;
}

std::optional<std::vector<std::uint8_t>> pngWithoutEmptyDataChunks(std::span<const std::uint8_t> bytes) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) return std::nullopt;
  // Chunk: 4-byte big-endian length, 4-byte type, data, 4-byte CRC.
  std::vector<std::uint8_t> cleaned(bytes.begin(), bytes.begin() + 8);
  bool dropped = false;
  std::size_t position = 8;
  while (position + 12 <= bytes.size()) {
    const std::uint64_t length = (std::uint64_t{bytes[position]} << 24) | (std::uint64_t{bytes[position + 1]} << 16) |
                                 (std::uint64_t{bytes[position + 2]} << 8) | bytes[position + 3];
    if (position + 12 + length > bytes.size()) break;
    if (length == 0 && std::equal(bytes.begin() + position + 4, bytes.begin() + position + 8, "IDAT")) {
      dropped = true;
    } else {
      cleaned.insert(cleaned.end(), bytes.begin() + position, bytes.begin() + position + 12 + length);
    }
    position += 12 + length;
  }
  if (!dropped) return std::nullopt;
  cleaned.insert(cleaned.end(), bytes.begin() + position, bytes.end());
  return cleaned;
}

}  // namespace salamander::scene
