// Checks of JPEG structure that Debian 12's stb_image (2.27) does not make before trusting a file.
// stbi__build_huffman writes one byte per code declared by a DHT table into a 257-byte array without
// checking that the table declares at most 256 codes: a corrupt file overflows it (found by the fuzz_image
// target; the input is in tests/fuzz/regressions/image/). Such files are refused here, before stb sees them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace salamander::scene {

// For bytes that start like a JPEG (FF D8): the first structural problem stb_image would not survive, or
// nullopt. Anything else that is malformed is left to stb_image, which rejects it safely.
std::optional<std::string> jpegStructureProblem(std::span<const std::uint8_t> bytes);

}  // namespace salamander::scene
