// The guards that stand between image files and stb_image (src/scene/image_guards.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "scene/image_guards.h"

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
  Bytes truncated = jpegWithHuffmanTable(12);
  truncated.resize(10);  // the segment runs past the end: stb_image rejects the file, safely
  EXPECT_EQ(jpegStructureProblem(truncated), std::nullopt);
}

// Truncated inside a table's counts that already add up to more than 256: stb_image reads 0 past the end
// and builds the table all the same, so this is refused too.
TEST(JpegCheck, ATruncatedTableOfTooManyCodesIsRefused) {
  Bytes truncated = jpegWithHuffmanTable(300);
  truncated.resize(10);  // counts 255 and 45 are in, the rest is missing
  EXPECT_TRUE(jpegStructureProblem(truncated).has_value());
}

Bytes readInput(const char* name) {
  const std::filesystem::path input =
      std::filesystem::path(__FILE__).parent_path().parent_path() / "fuzz" / "regressions" / "image" / name;
  std::ifstream stream(input, std::ios::binary);
  EXPECT_TRUE(stream) << input;
  return Bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
}

// stb_image reads a table's counts on past its segment when the segment's length is too short: the
// check reads them the same way.
TEST(JpegCheck, ATableReadPastAShortSegmentIsCheckedToo) {
  Bytes bytes = jpegWithHuffmanTable(300);
  bytes[4] = 0;  // the segment claims 5 bytes of tables (length 2 + 5); stb reads the whole table anyway
  bytes[5] = 2 + 5;
  const auto problem = jpegStructureProblem(bytes);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("300 codes"), std::string::npos) << *problem;
}

// The inputs the fuzz_image target found (overflowing tables inside real JPEGs).
TEST(JpegCheck, TheFuzzersInputsAreRefused) {
  EXPECT_TRUE(jpegStructureProblem(readInput("jpeg-huffman-table-declares-over-256-codes")).has_value());
  EXPECT_TRUE(jpegStructureProblem(readInput("jpeg-huffman-table-read-past-its-segment")).has_value());
}

// Chunk list of a PNG: (type, length) in order.
std::vector<std::pair<std::string, std::uint32_t>> chunks(const Bytes& png) {
  std::vector<std::pair<std::string, std::uint32_t>> list;
  for (std::size_t position = 8; position + 12 <= png.size();) {
    const std::uint32_t length = (std::uint32_t{png[position]} << 24) | (std::uint32_t{png[position + 1]} << 16) |
                                 (std::uint32_t{png[position + 2]} << 8) | png[position + 3];
    list.emplace_back(std::string(png.begin() + position + 4, png.begin() + position + 8), length);
    position += 12 + std::size_t{length};
  }
  return list;
}

TEST(PngGuard, EmptyDataChunksAreDroppedAndNothingElse) {
  const Bytes original = readInput("png-first-data-chunk-empty");
  const auto cleaned = pngWithoutEmptyDataChunks(original);
  ASSERT_TRUE(cleaned.has_value()) << "the fuzzer's input starts its image data with an empty IDAT";
  auto before = chunks(original);
  std::erase_if(before, [](const auto& chunk) { return chunk.first == "IDAT" && chunk.second == 0; });
  EXPECT_EQ(chunks(*cleaned), before);
  EXPECT_EQ(pngWithoutEmptyDataChunks(*cleaned), std::nullopt) << "nothing left to drop";
}

TEST(PngGuard, OrdinaryPngsAndOtherFilesAreLeftAlone) {
  Bytes png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A,  // signature
               0, 0, 0, 1, 'I', 'D', 'A', 'T', 0x78, 0, 0, 0, 0,  // a 1-byte IDAT
               0, 0, 0, 0, 'I', 'E', 'N', 'D', 0, 0, 0, 0};
  EXPECT_EQ(pngWithoutEmptyDataChunks(png), std::nullopt);
  EXPECT_EQ(pngWithoutEmptyDataChunks(jpegWithHuffmanTable(4)), std::nullopt);
  EXPECT_EQ(pngWithoutEmptyDataChunks(Bytes{}), std::nullopt);
}

}  // namespace
}  // namespace salamander::scene
