// What Debian 12's stb_image (2.27) needs done to a file before it sees it; each found by the fuzz_image
// target, with its input in tests/fuzz/regressions/image/:
// - JPEG: stbi__build_huffman writes one byte per code declared by a DHT table into a 257-byte array
//   without checking that the table declares at most 256 codes: such files are refused.
// - PNG: a zero-length first IDAT chunk makes stb memcpy 0 bytes to a null buffer (undefined behaviour);
//   zero-length IDAT chunks carry no data, so they are dropped from a copy that stb reads instead.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace salamander::scene {

// For bytes that start like a JPEG (FF D8): the first structural problem stb_image would not survive, or
// nullopt. Anything else that is malformed is left to stb_image, which rejects it safely.
std::optional<std::string> jpegStructureProblem(std::span<const std::uint8_t> bytes);

// For a PNG with zero-length IDAT chunks: the same file without them; otherwise nullopt (use the bytes as
// they are). Malformed chunk lists are copied as they are from the first bad chunk on (stb rejects them).
std::optional<std::vector<std::uint8_t>> pngWithoutEmptyDataChunks(std::span<const std::uint8_t> bytes);

}  // namespace salamander::scene
