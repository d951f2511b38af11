// Whole-file reads and writes that report failures as values naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/result.h"

namespace salamander {

Result<std::vector<std::uint8_t>> readBinaryFile(const std::filesystem::path& path);
Result<std::string> readTextFile(const std::filesystem::path& path);
Status writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace salamander
