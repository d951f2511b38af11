// Small glTF files made by unit tests: raw bytes to disk, a .glb from a JSON document and a BIN chunk.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_scratch.h"

namespace salamander::test {

using Bytes = std::vector<std::uint8_t>;

inline void writeFile(const std::filesystem::path& path, const void* data, std::size_t size) {
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}
inline void writeFile(const std::filesystem::path& path, const Bytes& bytes) {
  writeFile(path, bytes.data(), bytes.size());
}
inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  writeFile(path, text.data(), text.size());
}

// Appends `value`'s bytes.
template <typename T>
void append(Bytes& bytes, const T& value) {
  const std::size_t offset = bytes.size();
  bytes.resize(offset + sizeof(T));
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

// A .glb: `document` as its JSON chunk, `bin` (padded to 4 bytes) as its BIN chunk when not empty.
inline Bytes makeGlb(const nlohmann::json& document, Bytes bin) {
  std::string json = document.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  while (bin.size() % 4 != 0) bin.push_back(0);
  const auto total = static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size()));
  Bytes out = {'g', 'l', 'T', 'F'};
  append<std::uint32_t>(out, 2);
  append<std::uint32_t>(out, total);
  append<std::uint32_t>(out, static_cast<std::uint32_t>(json.size()));
  append<std::uint32_t>(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  if (!bin.empty()) {
    append<std::uint32_t>(out, static_cast<std::uint32_t>(bin.size()));
    append<std::uint32_t>(out, 0x004E4942);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}


// `text` contains `part` (gmock is not linked into unit_tests).
#define SALAMANDER_EXPECT_CONTAINS(text, part)                                                        \
  do {                                                                                                \
    const std::string containsText_ = (text);                                                         \
    EXPECT_NE(containsText_.find(part), std::string::npos) << '"' << containsText_ << "\" lacks \"" \
                                                           << (part) << '"';                          \
  } while (false)

}  // namespace salamander::test
