// The JPEG structure check that guards stb_image (src/scene/jpeg_check.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "scene/jpeg_check.h"

namespace salamander::scene {
namespace {

using Bytes = std::vector<std::uint8_t>;

// SOI, one DHT segment with one table whose 16 counts add up to `codes` (symbols all zero), EOI.
Bytes jpegWithHuffmanTable(std::size_t codes) {
  Bytes counts(16, 0);
  std::size_t left = codes;
  for (std::size_t length = 0; length < 16 && left > 0; ++length) {
    counts[length] = static_cast<std::uint8_t>(std::min<std::size_t>(left, 255));
    left -= counts[length];
  }
  const std::size_t segmentLength = 2 + 1 + 16 + codes;
  Bytes bytes;
  bytes.reserve(segmentLength + 6);
  for (std::uint8_t byte : {0xFF, 0xD8, 0xFF, 0xC4}) bytes.push_back(byte);
  bytes.push_back(static_cast<std::uint8_t>(segmentLength >> 8));
  bytes.push_back(static_cast<std::uint8_t>(segmentLength & 0xFF));
  bytes.push_back(0x00);  // class 0 (DC), table 0
  for (std::uint8_t count : counts) bytes.push_back(count);
  bytes.resize(bytes.size() + codes, 0);
  bytes.push_back(0xFF);
  bytes.push_back(0xD9);
  return bytes;
}

TEST(JpegCheck, AHuffmanTableOfAtMost256CodesPasses) {
  EXPECT_EQ(jpegStructureProblem(jpegWithHuffmanTable(12)), std::nullopt);
  EXPECT_EQ(jpegStructureProblem(jpegWithHuffmanTable(256)), std::nullopt);
}

TEST(JpegCheck, AHuffmanTableOfMoreThan256CodesIsRefusedWithAReason) {
  const auto problem = jpegStructureProblem(jpegWithHuffmanTable(300));
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("300 codes"), std::string::npos) << *problem;
}

TEST(JpegCheck, OtherFormatsAndTruncatedFilesAreLeftToTheDecoder) {
  EXPECT_EQ(jpegStructureProblem(Bytes{}), std::nullopt);
  EXPECT_EQ(jpegStructureProblem(Bytes{0x89, 'P', 'N', 'G'}), std::nullopt);
  Bytes truncated = jpegWithHuffmanTable(300);
  truncated.resize(10);  // the segment runs past the end: not this check's business
  EXPECT_EQ(jpegStructureProblem(truncated), std::nullopt);
}

// The input the fuzz_image target found (an overflowing table inside a real JPEG).
TEST(JpegCheck, TheFuzzersInputIsRefused) {
  const std::filesystem::path input = std::filesystem::path(__FILE__).parent_path().parent_path() / "fuzz" /
                                      "regressions" / "image" / "jpeg-huffman-table-declares-over-256-codes";
  std::ifstream stream(input, std::ios::binary);
  ASSERT_TRUE(stream) << input;
  const Bytes bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(jpegStructureProblem(bytes).has_value());
}

}  // namespace
}  // namespace salamander::scene
